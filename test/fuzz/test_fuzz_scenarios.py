"""No scenario input, however mangled, gives a traceback.

Each example takes a shipped scenario (config/scenarios/) and, optionally, a copy of its vehicle
and of a sea (inline, as a file the scenario names, or as ``--sea FILE``), mutates them — a leaf
or subtree replaced by a wrong type, a non-finite, huge, tiny or negative number, a scaled copy
of itself, an empty container, deep nesting or another part of the document; a key deleted; an
unknown key added; and at the text level a key repeated, the file cut short or replaced by
bytes that are not text — writes them to a fresh directory and runs ``auv-sim check`` in-process.
It must exit 0 (the scenario is valid: then the headless pipeline runs 0.5 s to finite states)
or 2 with exactly one line naming the field, and write nothing anywhere.
"""

from __future__ import annotations

import copy
import io
import math
import os
import re
import tempfile
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from document_paths import Path_, nested, walk
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from repo_paths import CONFIG

from auv_config.errors import ConfigError
from auv_config.scenario import load_scenario
from auv_sim.cli import main
from auv_sim.headless import run_headless

pytestmark = pytest.mark.slow

SHIPPED = sorted((CONFIG / 'scenarios').glob('*.yaml'))
VEHICLE = yaml.safe_load((CONFIG / 'vehicles' / 'nps_auv2.yaml').read_text())
NAMED_SEAS = yaml.safe_load((CONFIG / 'seas.yaml').read_text())
#: a sea with every field: the named current and waves together
SEA = {'current': NAMED_SEAS['current']['current'], 'waves': NAMED_SEAS['waves']['waves']}
#: placeholders for the absolute paths of the vehicle and sea files, filled in when written
VEHICLE_REF, SEA_REF = '@VEHICLE@', '@SEA@'
#: ``auv-sim check`` refusing input: one line, the dotted path of a field (or the file) first
REFUSED = re.compile(r'auv-sim: (scenario|vehicle|sea)\b[^\n]*?: [^\n]+\n')
VALID = re.compile(r'[^\n]+: valid \([^\n]+\)\n')

Change = tuple[str, Path_, str]

# --- values a leaf or subtree is replaced with -------------------------------------------------

HUGE = 10**400
NUMBERS = (math.nan, math.inf, -math.inf, HUGE, -HUGE, 1e308, -1e308, 1e300, 5e-324, -5e-324, 1e-300, 0, 0.0,
           -1, -0.5, 2**63, 2**64 + 1)
FACTORS = (-1.0, 0.0, 1e-12, 1e-6, 1e-3, 0.5, 0.99, 1.01, 2.0, 10.0, 1e3, 1e6, 1e12)


LEAVES = st.one_of(
    st.sampled_from(NUMBERS),
    st.floats(),                                  # NaN and ±inf included
    st.integers(),
    st.text(max_size=12),
    st.booleans(),
    st.none(),
    st.sampled_from(([], {}, '', [[]], {'': None}, 'nps_auv2', 'calm', '1.5')),
)
VALUES = st.one_of(
    LEAVES,
    st.lists(LEAVES, max_size=4),
    st.dictionaries(st.text(max_size=6), LEAVES, max_size=3),
    st.integers(2, 60).map(nested),
)

# --- documents and their mutation --------------------------------------------------------------


def at(doc: Any, path: Path_) -> Any:
    """The node at ``path``."""
    for key in path:
        doc = doc[key]
    return doc


def is_number(value: Any) -> bool:
    """A YAML number (not a bool)."""
    return isinstance(value, int | float) and not isinstance(value, bool)


@dataclass
class Case:
    """The files of one example: name → YAML data, or raw text/bytes after a text mutation."""

    files: dict[str, Any]
    sea_option: bool = False                      # pass sea.yaml as ``--sea``
    raw: dict[str, str | bytes] = field(default_factory=dict)
    #: what was changed: (file, path, what), for the failure report
    changes: list[Change] = field(default_factory=list)

    def write(self, directory: Path) -> list[str]:
        """Write every file into ``directory``; the ``auv-sim check`` arguments."""
        refs = {VEHICLE_REF: str(directory / 'vehicle.yaml'), SEA_REF: str(directory / 'sea.yaml')}
        for name, data in self.files.items():
            content = self.raw.get(name, dump(data))
            if isinstance(content, str):
                for ref, path in refs.items():
                    content = content.replace(ref, path)
                content = content.encode('utf-8', 'surrogatepass')
            (directory / name).write_bytes(content)
        return ['check', str(directory / 'scenario.yaml'), *(['--sea', refs[SEA_REF]] if self.sea_option else [])]


def dump(data: Any) -> str:
    """YAML text of ``data``."""
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True)


@st.composite
def mutate(draw: st.DrawFn, doc: Any, under: Path_, log: list[tuple[Path_, str]]) -> Any:
    """``doc`` with one change somewhere under ``under`` (logged as (path, what)); returns the
    (possibly new) root."""
    paths = [p for p in walk(doc) if p[:len(under)] == under]
    if not paths:
        return doc
    path = draw(st.sampled_from(paths))
    node = at(doc, path)
    ops = ['replace', 'borrow']
    if path:
        ops.append('delete')
    if isinstance(node, dict):
        ops.append('add')
    if is_number(node) and abs(node) < 10**300:      # a float can scale it (not a 400-digit integer)
        ops += ['scale', 'scale']
    op = draw(st.sampled_from(ops))
    if op == 'add':
        key = draw(st.one_of(st.text(max_size=8), st.sampled_from([f'{k}x' for k in node] or ['x'])))
        node[key] = copy.deepcopy(draw(VALUES))   # sampled constants are shared: never mutate them
        log.append(((*path, key), f'add {node[key]!r}'))
        return doc
    if op == 'delete':
        parent = at(doc, path[:-1])
        del parent[path[-1]]
        log.append((path, 'delete'))
        return doc
    if op == 'scale':
        value: Any = node * draw(st.sampled_from(FACTORS))
    elif op == 'borrow':
        value = copy.deepcopy(at(doc, draw(st.sampled_from(list(walk(doc))))))
    else:
        value = copy.deepcopy(draw(VALUES))
    log.append((path, f'{op}: {value!r}'[:200]))
    if not path:
        return value
    at(doc, path[:-1])[path[-1]] = value
    return doc


@st.composite
def text_mutation(draw: st.DrawFn, text: str) -> str | bytes:
    """The YAML text with one key line repeated, cut short, or replaced by binary junk."""
    op = draw(st.sampled_from(['duplicate', 'truncate', 'binary', 'bom']))
    lines = text.splitlines(keepends=True)
    keys = [i for i, line in enumerate(lines) if re.match(r'\s*[\w.]+:', line)]
    if op == 'duplicate' and keys:
        i = draw(st.sampled_from(keys))
        return ''.join([*lines[:i + 1], lines[i], *lines[i + 1:]])
    if op == 'truncate':
        return text[:draw(st.integers(0, len(text)))]
    if op == 'bom':
        return '\ufeff' + text
    return draw(st.binary(min_size=1, max_size=64))


@st.composite
def cases(draw: st.DrawFn) -> Case:
    """A shipped scenario, maybe with a vehicle and sea file of its own, mutated 0-3 times."""
    source = draw(st.sampled_from(SHIPPED))
    scenario = yaml.safe_load(source.read_text())
    files: dict[str, Any] = {'scenario.yaml': scenario}
    targets: list[tuple[str, Path_]] = [('scenario.yaml', ())]
    if draw(st.booleans()):
        files['vehicle.yaml'] = copy.deepcopy(VEHICLE)
        scenario['vehicle'] = VEHICLE_REF
        targets.append(('vehicle.yaml', ()))
    sea = draw(st.sampled_from(['shipped', 'inline', 'file', 'option']))
    if sea == 'inline':
        scenario['sea'] = copy.deepcopy(SEA)
        targets.append(('scenario.yaml', ('sea',)))
    elif sea in ('file', 'option'):
        files['sea.yaml'] = copy.deepcopy(SEA)
        if sea == 'file':
            scenario['sea'] = SEA_REF
        targets.append(('sea.yaml', ()))
    case = Case(files, sea_option=sea == 'option', changes=[(source.name, (), f'sea {sea}')])
    for _ in range(draw(st.integers(0 if len(targets) > 1 else 1, 3))):
        name, under = draw(st.sampled_from(targets))
        log: list[tuple[Path_, str]] = []
        files[name] = draw(mutate(files[name], under, log))
        case.changes += [(name, path, what) for path, what in log]
    if draw(st.integers(0, 5)) == 0:
        name = draw(st.sampled_from(sorted(files)))
        case.raw[name] = draw(text_mutation(dump(files[name])))
        case.changes.append((name, (), 'text mutated'))
    return case


# --- the property ------------------------------------------------------------------------------

def check(case: Case, directory: Path) -> str:
    """``auv-sim check`` on the case: exit 0 or 2, one line, no file written; a valid scenario
    flies 0.5 s headless to finite states. Returns the line."""
    args = case.write(directory)
    before = sorted(directory.iterdir())
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(args)
    assert code in (0, 2)
    if code == 2:
        assert out.getvalue() == '' and REFUSED.fullmatch(err.getvalue()), err.getvalue()
    else:
        assert err.getvalue() == '' and VALID.fullmatch(out.getvalue()), out.getvalue()
    assert sorted(directory.iterdir()) == before
    assert not any(Path.cwd().iterdir()), 'something was written to the working directory'
    if code == 0:
        scenario = load_scenario(args[1], sea=args[3] if case.sea_option else None)
        res = run_headless(scenario, duration=0.5)
        assert np.isfinite(res.x).all() and np.isfinite(res.actuators).all()
    return out.getvalue() + err.getvalue()


@pytest.fixture
def workdir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty working directory (which must stay empty); the examples' files go elsewhere."""
    cwd = tmp_path / 'cwd'
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    return tmp_path


def _fuzz(n: int) -> settings:
    return settings(max_examples=n, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow,
                                           HealthCheck.data_too_large])


@_fuzz(1000)
@given(case=cases())
def test_mutated_scenarios_are_valid_or_refused_in_one_line(case: Case, workdir: Path) -> None:
    check(case, Path(tempfile.mkdtemp(dir=workdir)))


@pytest.mark.slow
@_fuzz(1500)
@given(case=cases())
def test_mutated_scenarios_extended(case: Case, workdir: Path) -> None:
    check(case, Path(tempfile.mkdtemp(dir=workdir)))


# --- the known cases ---------------------------------------------------------------------------

TURNING = (CONFIG / 'scenarios' / 'turning_circle.yaml').read_text()


def _refused(path: Path, *args: str) -> str:
    """The one-line error of ``auv-sim check path``."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(['check', str(path), *args])
    assert code == 2 and out.getvalue() == '' and REFUSED.fullmatch(err.getvalue()), (code, err.getvalue())
    return err.getvalue()


def _scenario(tmp_path: Path, content: str | bytes, name: str = 's.yaml') -> Path:
    path = tmp_path / name
    path.write_bytes(content.encode() if isinstance(content, str) else content)
    return path


@pytest.mark.parametrize(('content', 'message'), [
    (bytes(range(256)) * 4, r'auv-sim: scenario: .*s\.yaml is not UTF-8 text \(byte 128: 0x80\)'),
    (b'name: x\x00\n', r'auv-sim: scenario: invalid YAML in .*: unacceptable character #x0000'),
    ('[' * 100_000, r'auv-sim: scenario: invalid YAML in .*: line 1, column 33: nested too deeply \(more than 32'),
    ('a: ' + '{b: ' * 50_000, r'nested too deeply'),
    (TURNING.replace('time_limit: 400.0', 'time_limit: 1' + '0' * 400),
     r'auv-sim: scenario\.time_limit: must be a finite number > 0, got <an integer of 401 digits>'),
    (TURNING.replace('time_limit: 400.0', 'time_limit: 0x' + 'f' * 5000),
     r'auv-sim: scenario\.time_limit: must be a finite number > 0, got <an integer of about 6021 digits>'),
    (TURNING.replace('time_limit: 400.0', 'time_limit: ' + '9' * 5000),
     r"line 9, column 13: cannot read '9999.*9999' as tag:yaml\.org,2002:int"),
    (TURNING.replace('seed: 1', 'seed: 1\nseed: 2'),
     r"auv-sim: scenario: invalid YAML in .*: line 9, column 1: duplicate key 'seed' \(first at line 8\)"),
    (TURNING.replace('timing: {dt: 0.01,', 'timing: {dt: 0.01, dt: 0.02,'),
     r"line 10, column 20: duplicate key 'dt' \(first at line 10\)"),
    (TURNING.replace('time_limit: 400.0', 'time_limit: !!float abc'), r"cannot read 'abc' as tag:yaml.org,2002:float"),
    (TURNING.replace('seed: 1', 'seed: !!timestamp x'), r'cannot read .x. as tag:yaml\.org,2002:timestamp'),
    (TURNING.replace('seed: 1', 'seed: !!bool maybe'), r'cannot read .maybe. as tag:yaml\.org,2002:bool'),
    (TURNING + '"bad\\nkey": 1\n', r"auv-sim: scenario\.'bad\\nkey': unknown field; allowed: name"),
    (TURNING + 'x: &a [&b [*b]]\n', r'nested too deeply through aliases'),
    ('a: &a ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]\n'
     + ''.join(f'{c}: &{c} [{", ".join([f"*{p}"] * 10)}]\n' for p, c in zip('abcdefgh', 'bcdefghi', strict=True)),
     r'aliases expand the document to more than 1000000 nodes'),
    ('name: [unclosed', r'auv-sim: scenario: invalid YAML in .*: line 1, column 16: while parsing a flow sequence: '
                        r"expected ',' or '\]', but got '<stream end>'"),
])
def test_known_bad_files_are_refused_in_one_line(tmp_path: Path, content: str | bytes, message: str) -> None:
    assert re.search(message, _refused(_scenario(tmp_path, content)))


def test_a_file_larger_than_10_mb_is_refused(tmp_path: Path) -> None:
    path = _scenario(tmp_path, TURNING + '#' * (10 * 1024 * 1024) + '\n')
    assert re.match(r'auv-sim: scenario: .*s\.yaml is larger than 10 MB', _refused(path))


def test_yaml_anchors_and_merge_keys_still_work(tmp_path: Path) -> None:
    """Aliases are allowed (only their expansion is bounded), and a merge key's values may be
    overridden without counting as duplicates."""
    vehicle = dump({k: v for k, v in VEHICLE.items() if k != 'actuators'}) + (
        'actuators:\n'
        '  rudder: &fin\n'
        '    kind: fin\n'
        '    time_constant: 0.1\n'
        '    limits: &fin_limits {max_deg: 60.0, rate_max_deg: 20.0}\n'
        '    hard_limits: *fin_limits\n'
        '  stern_plane: {<<: *fin, time_constant: 0.2}\n'
        '  bow_plane: *fin\n'
        '  propeller: {kind: thruster, time_constant: 0.5, limits: &n {max: 157.08, rate_max: 50.0},\n'
        '              hard_limits: *n}\n')
    vehicle_path = _scenario(tmp_path, vehicle, 'v.yaml')
    path = _scenario(tmp_path, TURNING.replace('vehicle: nps_auv2', f'vehicle: {vehicle_path}'))
    assert load_scenario(str(path)).vehicle.actuator('stern_plane').time_constant == 0.2


@pytest.mark.parametrize(('where', 'value', 'message'), [
    ('command_source.controllers.heading.lam', 1e308,
     r'scenario\.command_source\.controllers\.heading\.lam: must be a finite number > 0 and <= 10, got 1e\+308'),
    ('command_source.controllers.heading.eta1', HUGE, r'heading\.eta1: must be a finite number > 0 and <= '),
    ('command_source.navigation.stale_timeout', 1e300, r'navigation\.stale_timeout: must be a finite number > 0 and'),
    ('command_source.guidance.lookahead', 1e308, r'guidance\.lookahead: must be a finite number > 0 and <= '),
    ('command_source.route.waypoints', [[0, 0], [1e300, 0]],
     r'route\.waypoints\[1\]\[0\]: must be a finite number in \[-1e\+07, 1e\+07\], got 1e\+300'),
])
def test_huge_gains_and_distances_are_refused(tmp_path: Path, where: str, value: Any, message: str) -> None:
    data = yaml.safe_load((CONFIG / 'scenarios' / 'gao2012_s_route.yaml').read_text())
    *parents, key = where.split('.')
    at(data, tuple(parents))[key] = value
    with pytest.raises(ConfigError, match=message):
        load_scenario(str(_scenario(tmp_path, dump(data))))


@pytest.mark.parametrize(('where', 'value', 'message'), [
    ('rigid_body.inertia.ixy', 7000.0, r'rigid_body\.inertia: the inertia tensor must be positive definite'),
    ('rigid_body.buoyancy', 1e9, r'rigid_body\.buoyancy: must be a finite number in \[26700, 106800\], got 1e\+09'),
    ('rigid_body.r_b', [10.0, 0.0, 0.0], r'rigid_body\.r_b\[0\]: must be a finite number in \[-2\.65, 2\.65\]'),
    ('hydrodynamics.Zw', 1e6, r'hydrodynamics\.Zw: must be a finite number in \[-1, 1\], got 1e\+06'),
    ('hydrodynamics.Kvdot', 0.3, r'vehicle .*v\.yaml: the inertia of model nps_auv2 .* must be positive definite'),
    ('propulsion.ct_scale', 0.0, r'propulsion\.ct_scale: must be a finite number in \[1e-06, 1\], got 0'),
    ('hydrodynamics.Ndr', 0.0, r'scenario\.command_source\.controllers\.heading\.type: gao2012_heading_smc needs '
                               r'.* a rudder that turns the vehicle'),
    ('sensors.imu.rate', 5e-324, r'sensors\.imu\.rate: must be a finite number in \[0\.001, 1000\], got 4\.94'),
    ('sensors.preset', 'cheap', r'sensors\.preset: must be one of low_cost, nav_grade, tactical; got \'cheap\''),
    ('actuators.propeller.limits.max', 1e308, r'propeller\.limits\.max: must be a finite number in \(0, 10000\]'),
])
def test_a_vehicle_that_would_overflow_or_diverge_is_refused(tmp_path: Path, where: str, value: Any,
                                                             message: str) -> None:
    vehicle = copy.deepcopy(VEHICLE)
    *parents, key = where.split('.')
    at(vehicle, tuple(parents))[key] = value
    data = yaml.safe_load((CONFIG / 'scenarios' / 'gao2012_3d.yaml').read_text())
    data['vehicle'] = str(_scenario(tmp_path, dump(vehicle), 'v.yaml'))
    with pytest.raises(ConfigError, match=message):
        load_scenario(str(_scenario(tmp_path, dump(data))))


@pytest.mark.parametrize(('sea', 'message'), [
    ({'waves': {'hs': 1e6, 'tp': 9.7}}, r'waves\.hs: must be > 0 and <= 21 m, the breaking limit'),
    ({'waves': {'hs': 1.0, 'tp': 5e-324}}, r'waves\.tp: must be a finite number in \[1, 30\], got 4\.9'),
    ({'current': {'speed': 0.5, 'speed_max': 1e308}}, r'current\.speed_max: must be a finite number > 0 and <= 10'),
    ({'current': {'speed': 0.5, 'beta_deg': 1e6}}, r'current\.beta_deg: must be a finite number in \[-360, 360\]'),
])
def test_a_sea_that_would_overflow_is_refused(tmp_path: Path, sea: dict, message: str) -> None:
    path = _scenario(tmp_path, dump(sea), 'sea.yaml')
    with pytest.raises(ConfigError, match=message):
        load_scenario('turning_circle', sea=str(path))


@pytest.mark.parametrize('vehicle', ['nps\x00auv2', 'x' * 5000 + '.yaml', '../seas', 'a/b\x00.yaml'])
def test_odd_vehicle_names_are_unknown_vehicles(tmp_path: Path, vehicle: str) -> None:
    data = yaml.safe_load(TURNING)
    data['vehicle'] = vehicle
    assert _refused(_scenario(tmp_path, dump(data))).startswith('auv-sim: scenario.vehicle: unknown vehicle')


def test_nothing_is_written_and_cwd_is_kept(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    path = _scenario(tmp_path, TURNING)
    out = io.StringIO()
    with redirect_stdout(out):
        assert main(['check', str(path)]) == 0
    assert os.listdir(tmp_path) == ['s.yaml'] and Path.cwd() == tmp_path


# --- the scenario's own bounds ---------------------------------------------------------------


@pytest.mark.parametrize(('where', 'value', 'message'), [
    ('timing.dt', 5e-324, r'scenario\.timing\.dt: must be >= control_period / 1000'),
    ('timing.dt', 1e-9, r'scenario\.timing\.dt: must be >= control_period / 1000'),
    ('initial.velocity', [750.0, 0.0, 0.0, 0.0, 0.0, 0.0],
     r'scenario\.initial\.velocity\[0\]: must be a finite number in \[-20, 20\], got 750'),
    ('initial.velocity', [1.5, 0.0, 0.0, 0.0, 10.0, 0.0],
     r'scenario\.initial\.velocity\[4\]: must be a finite number in \[-2, 2\], got 10'),
    ('initial.attitude_deg', [0.0, 0.0, 1e6], r'initial\.attitude_deg\[2\]: must be a finite number in \[-360, 360\]'),
    ('initial.position', [1e300, 0.0, 30.0], r'initial\.position\[0\]: must be a finite number in \[-1e\+07, 1e\+07\]'),
    ('initial.position', [0.0, 0.0, 1e6], r'initial\.position: depth \(third, NED down\) must be >= 0 and <= 11000'),
])
def test_scenario_py_bounds(tmp_path: Path, where: str, value: Any, message: str) -> None:
    data = yaml.safe_load(TURNING)
    *parents, key = where.split('.')
    at(data, tuple(parents))[key] = value
    with pytest.raises(ConfigError, match=message):
        load_scenario(str(_scenario(tmp_path, dump(data))))


def test_a_node_list_with_a_huge_integer_is_refused(tmp_path: Path) -> None:
    path = _scenario(tmp_path, TURNING + 'nodes: [0x' + 'f' * 5000 + ']\n')
    with pytest.raises(ConfigError, match=r'scenario\.nodes: must be a list of node kinds'):
        load_scenario(str(path))


def test_a_scenario_name_too_long_for_a_path_is_unknown() -> None:
    with pytest.raises(ConfigError, match=r'^scenario: unknown scenario'):
        load_scenario('x' * 5000)
