"""The compiled kernels (``auv_dynamics.jit``): compiled and interpreted runs of the same source
agree, the NPS AUV II right-hand side and the wave loads equal the formulations they replaced
(read from the last commit that had them), and the vectorised sine, cosine and exponential stay
within an ulp of libm."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import types

import numpy as np
import pytest
from repo_paths import ROOT

from auv_config.scenario import load_scenario
from auv_config.vehicles import load_vehicle
from auv_dynamics import nps_auv2
from auv_dynamics.jit import COMPILED, interpreted
from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.vecmath import EXP_LIMIT, REDUCTION_LIMIT, exp, sincos
from auv_dynamics.wave_loads import HullInWaves
from auv_dynamics.waves import WaveField, WaveParams
from auv_sim.headless import run_headless

#: the last commit with the closure-folded NPS AUV II right-hand side and the numpy wave loads
PREVIOUS = '97e238b73451b807ae32792025de697b3b014ea0'
SEAS = ('waves', 'current')
SECONDS = 20.0
#: a 20 s S-route per sea, run by the interpreter (numba disabled) in a subprocess
INTERPRETED_RUN = f'''
import sys
import numpy as np
from auv_config.scenario import load_scenario
from auv_dynamics.jit import COMPILED
from auv_sim.headless import run_headless
assert not COMPILED
np.savez(sys.argv[1], **{{sea: run_headless(load_scenario('gao2012_s_route', sea=sea, seed=1), {SECONDS}).x
                         for sea in {SEAS!r}}})
'''

compiled_only = pytest.mark.skipif(not COMPILED, reason='numba absent or disabled: nothing runs compiled')


def _previous(module: str) -> types.ModuleType:
    """``auv_dynamics.<module>`` as it was at ``PREVIOUS`` (skips without the git history)."""
    try:
        source = subprocess.run(['git', 'show', f'{PREVIOUS}:auv_dynamics/{module}.py'], cwd=ROOT, check=True,
                                capture_output=True, text=True).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip(f'the git history with {PREVIOUS[:7]} is not available')
    previous = types.ModuleType(f'previous_{module}')
    exec(compile(source, f'{PREVIOUS[:7]}:{module}.py', 'exec'), previous.__dict__)
    return previous


@pytest.fixture(scope='module')
def interpreted_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[str, np.ndarray]:
    out = tmp_path_factory.mktemp('interpreted') / 'runs.npz'
    subprocess.run([sys.executable, '-c', INTERPRETED_RUN, str(out)], check=True, timeout=300,
                   env={**os.environ, 'NUMBA_DISABLE_JIT': '1'})
    with np.load(out) as runs:
        return {sea: runs[sea] for sea in SEAS}


@pytest.mark.slow
@compiled_only
@pytest.mark.parametrize('sea', SEAS)
def test_compiled_run_equals_the_interpreted_one(sea: str, interpreted_runs: dict[str, np.ndarray]) -> None:
    """The same S-route, compiled here and interpreted in a subprocess: the same trajectory to 1e-9 m."""
    compiled = run_headless(load_scenario('gao2012_s_route', sea=sea, seed=1), SECONDS).x
    reference = interpreted_runs[sea]
    assert compiled.shape == reference.shape == (round(SECONDS / 0.05) + 1, 12)
    assert np.abs(compiled[:, 6:9] - reference[:, 6:9]).max() <= 1e-9
    assert np.allclose(compiled, reference, rtol=0.0, atol=1e-9)


def _random_inputs(rng: np.random.Generator) -> tuple[list[float], list[float], tuple[float, ...], tuple[float, ...]]:
    """A state (slow and fast through the water, every angle), fin and propeller positions, a
    current and an external load."""
    x = [*rng.uniform(-2.0, 2.0, 3), *rng.uniform(-0.5, 0.5, 3), *rng.uniform(-100.0, 100.0, 3),
         *rng.uniform(-1.0, 1.0, 2), rng.uniform(-math.pi, math.pi)]
    delta = [*rng.uniform(-0.4, 0.4, 3), rng.uniform(-160.0, 160.0)]
    return x, delta, tuple(rng.uniform(-0.5, 0.5, 3)), tuple(rng.uniform(-500.0, 500.0, 6))


def test_kernel_rhs_equals_the_previous_formulation() -> None:
    """At random states, the compiled kernel's ẋ equals the closure-folded right-hand side it
    replaced bit for bit (the same arithmetic in the same order), also with 24 cross-flow stations."""
    previous = _previous('nps_auv2')
    vehicle = load_vehicle('nps_auv2')
    rng = np.random.default_rng(11)
    for stations in (3, 24):
        reference = previous.make_dynamics(vehicle, stations)
        kernel = nps_auv2.make_dynamics(vehicle, stations).kernel
        assert kernel is not None
        for _ in range(200):
            x, delta, current, tau = _random_inputs(rng)
            want = reference.derivatives(x, delta, current, tau)
            out = np.empty(12)
            kernel.derivatives(np.array(x), np.array(delta), (*current, *tau, 1.0), kernel.coefficients, out)
            assert out.tolist() == list(want)


def test_wave_loads_equal_the_previous_formulation() -> None:
    """The wave kernel (per-station sums, the vectorised sine, cosine and exponential) gives the
    numpy formulation's water velocity, τ_w and wetted fraction, deep and near the surface
    (stations above the still-water level), to rounding."""
    previous = _previous('wave_loads')
    field = WaveField(WaveParams(hs=3.2, tp=9.7, direction=0.4), np.random.default_rng(5))
    added_mass = nps_auv2.added_mass(load_vehicle('nps_auv2'))
    hull = HullInWaves(field, 5.3, 5.31, 1025.0, 9.81, added_mass)
    reference = previous.HullInWaves(field, 5.3, 5.31, 1025.0, 9.81, added_mass)
    rng = np.random.default_rng(3)
    for depth in (30.0, 6.0, 1.0, 0.2):
        for _ in range(50):
            pos = (*rng.uniform(-300.0, 300.0, 2), depth)
            rot = rotation_matrix(*rng.uniform(-0.3, 0.3, 2), rng.uniform(-math.pi, math.pi))
            vel, t = tuple(rng.uniform(-2.0, 2.0, 3)), rng.uniform(0.0, 2000.0)
            got, want = hull.forcing(pos, rot, vel, t), reference.forcing(pos, rot, vel, t)
            assert got.velocity_ned == pytest.approx(want.velocity_ned, rel=1e-9, abs=1e-12)
            assert got.tau == pytest.approx(want.tau, rel=1e-9, abs=1e-7)
            assert got.wetted == pytest.approx(want.wetted, rel=1e-12)


def _ulps(got: np.ndarray, want: np.ndarray) -> float:
    return float(np.max(np.abs(got - want) / np.spacing(np.maximum(np.abs(want), np.finfo(float).tiny))))


def test_vector_sincos_and_exp_are_within_an_ulp_of_libm() -> None:
    """Where their reductions are exact (beyond, an array goes to ``math`` whole): one ulp, and
    absolutely within half an ulp of 1 for the sine and cosine near their zeros."""
    rng = np.random.default_rng(2)
    for limit in (1.0, 100.0, 1e4, 0.5 * REDUCTION_LIMIT, 10.0 * REDUCTION_LIMIT):
        x = rng.uniform(-limit, limit, 20000)
        s, c = np.empty_like(x), np.empty_like(x)
        sincos(x, s, c)
        for got, fn in ((s, math.sin), (c, math.cos)):
            want = np.array([fn(v) for v in x])
            assert np.all(np.abs(got - want) <= np.spacing(1.0) / 2.0)
            assert limit > REDUCTION_LIMIT or _ulps(got[np.abs(want) > 1e-3], want[np.abs(want) > 1e-3]) <= 1.0
    for low, high in ((-1.0, 1.0), (-80.0, 0.0), (-EXP_LIMIT, EXP_LIMIT), (-800.0, 0.0)):
        x = rng.uniform(low, high, 20000)
        out = np.empty_like(x)
        exp(x, out)
        assert _ulps(out, np.array([math.exp(v) for v in x])) <= 1.0


@compiled_only
def test_interpreted_kernel_equals_the_compiled_one() -> None:
    """``jit.interpreted`` (``Dynamics.derivatives``) runs the kernel's source, its callees' too,
    without numba: bit for bit the compiled ẋ."""
    dynamics = nps_auv2.make_dynamics(load_vehicle('nps_auv2'))
    kernel = dynamics.kernel
    assert kernel is not None and interpreted(nps_auv2.derivatives) is not nps_auv2.derivatives.py_func
    rng = np.random.default_rng(4)
    for _ in range(50):
        x, delta, current, tau = _random_inputs(rng)
        out = np.empty(12)
        kernel.derivatives(np.array(x), np.array(delta), (*current, *tau, 1.0), kernel.coefficients, out)
        assert dynamics.derivatives(x, delta, current, tau) == tuple(out.tolist())


@pytest.mark.slow
def test_loading_a_scenario_does_not_start_numba() -> None:
    """Every node of a graph loads its scenario (the vehicle check evaluates ẋ): that runs the
    kernel interpreted, so only the plant's process pays numba's start-up."""
    probe = ('import sys\nfrom auv_config.scenario import load_scenario\n'
             "load_scenario('gao2012_s_route', sea='waves')\nprint('numba.np.arraymath' in sys.modules)")
    out = subprocess.run([sys.executable, '-c', probe], check=True, capture_output=True, text=True).stdout
    assert out.strip() == 'False'
