"""How a new vehicle and a new controller are added, shown on a toy: a 3-DOF surge/sway/yaw
vehicle with a rudder and a force-commanded thruster, steered by a PD heading law — both
registered here, in the test only (a model module + one ``register`` line; a controller module
+ one ``register`` line). The toy then runs the unchanged pipeline: waypoint switcher, Gao's
LOS/CTE guidance, truth navigation, the command stage, headless and as a node graph."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pytest
import yaml

from auv_config.controllers import CONTROLLERS
from auv_config.fields import Fields
from auv_config.registry import BuildContext, ControllerEntry
from auv_config.scenario import load_scenario
from auv_control.control_output import ControlOutput
from auv_dynamics.dynamics import Dynamics
from auv_dynamics.models import MODELS, ModelClass, StateLayout, register
from auv_dynamics.vehicle import VehicleParams
from auv_msgs_py.frames import wrap_angle
from auv_msgs_py.joints import ActuatorKind, Quantity
from auv_msgs_py.types import GuidanceOutput
from auv_sim.headless import headless_metrics, run_headless

pytestmark = pytest.mark.slow

# --- the vehicle: state [u v r N E ψ], 6-DOF view with zeros in heave, roll and pitch ------------


def _view(x: Sequence[float]) -> list[float]:
    u, v, r, n, e, psi = x
    return [u, v, 0.0, 0.0, 0.0, r, n, e, 0.0, 0.0, 0.0, psi]


def _from_view(view: Sequence[float]) -> list[float]:
    return [view[0], view[1], view[5], view[6], view[7], view[11]]


def _dynamics(params: VehicleParams) -> Dynamics:
    """m u̇ = T - X u|u|,  m v̇ = -Y v,  I ṙ = -N r + K u² δ;  Ṅ, Ė, ψ̇ by the planar kinematics."""
    d = params.data['toy']
    m, inertia = params.rigid_body.mass, params.rigid_body.inertia[2]

    def forcing(delta: Sequence[float], current: Sequence[float], tau: Sequence[float]) -> tuple[float, ...]:
        return (delta[0], delta[1])

    def rhs(x: Sequence[float], f: tuple[float, ...]) -> tuple[float, ...]:
        u, v, r, _, _, psi = x
        rudder, thrust = f
        c, s = math.cos(psi), math.sin(psi)
        return ((thrust - d['x_uu'] * u * abs(u)) / m, -d['y_v'] * v / m,
                (-d['n_r'] * r + d['n_delta'] * u * u * rudder) / inertia, u * c - v * s, u * s + v * c, r)

    return Dynamics(forcing, rhs)


TOY = ModelClass(name='toy3dof',
                 actuators=(('rudder', ActuatorKind.FIN, Quantity.ANGLE),
                            ('thrust', ActuatorKind.THRUSTER, Quantity.FORCE)),
                 required_data={'toy': ('x_uu', 'y_v', 'n_r', 'n_delta')},
                 make_dynamics=_dynamics,
                 state=StateLayout(('u', 'v', 'r', 'north', 'east', 'yaw'), _view, _from_view))

# --- the controller: δ = -k_p (ψ - ψ_d) - k_d r, ψ_d the path heading corrected by atan(e / Δ) ---


class PdHeading:
    def __init__(self, params: tuple[float, float, float]) -> None:
        self.kp, self.kd, self.lookahead = params

    def __call__(self, x: Sequence[float], g: GuidanceOutput) -> ControlOutput:
        desired = g.path_heading - math.atan2(g.cross_track_error, self.lookahead)
        return ControlOutput({'rudder': -self.kp * wrap_angle(x[11] - desired) - self.kd * x[5]})


def _parse(f: Fields, ctx: BuildContext) -> tuple[float, float, float]:
    f.only(('type', 'kp', 'kd', 'lookahead'))
    return f.positive('kp'), f.number('kd', 0.0, low=0.0), f.positive('lookahead', 10.0)


PD = ControllerEntry(name='toy_pd_heading', planes=('heading',), parse=_parse,
                     build=lambda params, _ctx: PdHeading(params), drives=lambda _p, _c: ('rudder',))

VEHICLE = {
    'name': 'toy', 'model': 'toy3dof',
    'rigid_body': {'length': 2.0, 'mass': 100.0, 'buoyancy': 981.0, 'rho': 1025.0, 'g': 9.81,
                   'r_g': [0, 0, 0], 'r_b': [0, 0, 0],
                   'inertia': {'ixx': 10.0, 'iyy': 50.0, 'izz': 50.0, 'ixy': 0.0, 'iyz': 0.0, 'ixz': 0.0}},
    'actuators': {
        'rudder': {'kind': 'fin', 'time_constant': 0.1, 'limits': {'max_deg': 30.0, 'rate_max_deg': 40.0},
                   'hard_limits': {'max_deg': 35.0, 'rate_max_deg': 60.0}},
        'thrust': {'kind': 'thruster', 'time_constant': 0.2,
                   'limits': {'min': -20.0, 'max': 60.0, 'rate_max': 100.0},
                   'hard_limits': {'min': -30.0, 'max': 80.0, 'rate_max': 150.0}},
    },
    'toy': {'x_uu': 40.0, 'y_v': 200.0, 'n_r': 100.0, 'n_delta': 150.0},
}


@pytest.fixture
def toy_scenario(tmp_path: Path):
    register(TOY)
    CONTROLLERS.register(PD)
    vehicle = tmp_path / 'toy.yaml'
    vehicle.write_text(yaml.safe_dump(VEHICLE))
    scenario = {
        'name': 'toy_route', 'vehicle': str(vehicle), 'seed': 1, 'time_limit': 200.0,
        'initial': {'velocity': [1.0, 0, 0, 0, 0, 0], 'actuators': {'thrust': 40.0}},
        'command_source': {
            'type': 'gnc', 'duration': 180.0, 'navigation': {'type': 'truth'},
            'route': {'waypoints': [[0, 0], [60, 0], [60, 60]], 'switching': {'rule': 'circle', 'threshold': 4.0}},
            'guidance': {'type': 'gao2012_los_cte'},
            'controllers': {'heading': {'type': 'toy_pd_heading', 'kp': 1.0, 'kd': 1.0}},
            'fixed': {'thrust': 40.0},
        },
    }
    path = tmp_path / 'toy_route.yaml'
    path.write_text(yaml.safe_dump(scenario))
    yield path
    CONTROLLERS.unregister(PD.name)
    del MODELS[TOY.name]


def test_a_registered_toy_vehicle_and_controller_fly_the_route_headless(toy_scenario: Path) -> None:
    sc = load_scenario(str(toy_scenario))
    assert sc.nodes == ('plant', 'navigator', 'waypoint_switcher', 'guidance', 'heading_controller', 'limiter',
                        'recorder')
    assert sc.gnc is not None and sc.gnc.driven == {'heading': ('rudder',)} and sc.sensors == ()
    res = run_headless(sc)
    m = headless_metrics(res, sc).route
    assert res.complete and m.reached == (1, 2)
    assert res.x[-1, 6] == pytest.approx(60.0, abs=4.0) and res.x[-1, 7] == pytest.approx(56.0, abs=4.0)
    assert m.legs[0].max < 0.5                        # the first leg is straight: no cross-track error to speak of
    assert np.all(res.x[:, [2, 3, 4, 8, 9, 10]] == 0.0)  # the 3-DOF view: no heave, roll, pitch or depth
    u = res.x[-200:, 0]
    assert u.mean() == pytest.approx(math.sqrt(40.0 / 40.0), rel=0.05)   # T = X u|u| at 40 N
    assert np.nanmax(np.abs(res.commands[:, 0])) <= math.radians(30.0) + 1e-12


def test_a_controller_that_does_not_fit_the_vehicle_is_refused(toy_scenario: Path) -> None:
    data = yaml.safe_load(toy_scenario.read_text())
    data['command_source']['controllers']['heading'] = {'type': 'gao2012_heading_smc'}
    toy_scenario.write_text(yaml.safe_dump(data))
    from auv_config.errors import ConfigError

    with pytest.raises(ConfigError, match=r'controllers\.heading\.type: gao2012_heading_smc needs a yaw design model'):
        load_scenario(str(toy_scenario))


@pytest.mark.graph
def test_the_toy_flies_the_same_as_a_node_graph(toy_scenario: Path, tmp_path: Path) -> None:
    from auv_bag.reader import read_bag
    from auv_sim.launcher import RunOptions, run_in_process

    sc = load_scenario(str(toy_scenario))
    res = run_headless(sc)
    result = run_in_process(sc, RunOptions(str(toy_scenario), None, None, 'lockstep', tmp_path / 'bag', True,
                                           quiet=True))
    assert result.ok, result.reason
    truth = read_bag(tmp_path / 'bag').truth
    n = len(res.t)
    np.testing.assert_allclose(truth.values[:n, 6:8], res.x[:n, 6:8], rtol=0, atol=1e-6)


def test_a_model_class_whose_actuator_commands_the_wrong_quantity_is_refused() -> None:
    with pytest.raises(ValueError, match='rudder is a fin, which commands angle, not force'):
        ModelClass(name='bad', actuators=(('rudder', ActuatorKind.FIN, Quantity.FORCE),), required_data={},
                   make_dynamics=_dynamics)
