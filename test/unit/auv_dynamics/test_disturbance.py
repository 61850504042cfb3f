"""The prescribed external disturbance τ_e (``auv_dynamics.disturbance``, scenario ``disturbance:``):
its time law, its frames, its effect on a hull and its validation."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from auv_config.errors import ConfigError
from auv_config.files import config_dir
from auv_config.scenario import load_scenario
from auv_config.vehicles import load_vehicle
from auv_dynamics.disturbance import Disturbance, DisturbanceParams
from auv_dynamics.kinematics import rotation_matrix
from auv_dynamics.plant import InitialState, Plant

ZERO = (0.0,) * 6


def test_a_sine_about_a_constant() -> None:
    d = Disturbance(DisturbanceParams((1.0, 0, 0, 0, 0, -2.0), (2.0, 0, -1.0, 0, 2.0, 0), 20.0, math.pi / 2, 'body'))
    assert d.at(0.0) == pytest.approx([3.0, 0.0, -1.0, 0.0, 2.0, -2.0])
    assert d.at(10.0) == pytest.approx([-1.0, 0.0, 1.0, 0.0, -2.0, -2.0])


def test_a_ned_load_is_taken_into_the_body_by_the_transposed_rotation() -> None:
    """On a hull heading east a northward force pushes it to port (body −y), and a moment about
    east (NED y) is a moment about its own x axis (roll)."""
    d = Disturbance(DisturbanceParams((10.0, 0.0, 0.0, 0.0, 3.0, 0.0), ZERO, 20.0, 0.0, 'ned'))
    tau = d.body(0.0, rotation_matrix(0.0, 0.0, math.pi / 2))
    assert tau == pytest.approx([0.0, -10.0, 0.0, 3.0, 0.0, 0.0], abs=1e-12)


def test_a_constant_surge_force_drives_the_hull_to_its_drag_balance() -> None:
    """AUV-HM1 in still water, thrusters at zero, 20 N pushing forward: m11 u̇ = 20 − 144.9 u|u|
    settles at u = √(20/144.9) = 0.3715 m/s."""
    vehicle = load_vehicle('auv_hm1')
    push = Disturbance(DisturbanceParams((20.0, 0, 0, 0, 0, 0), ZERO, 20.0, 0.0, 'body'))
    plant = Plant(vehicle, 0.01, InitialState((0.0, 0.0, 2.0)), disturbance=push)
    for _ in range(120):
        plant.advance((0.0, 0.0), 100)
    assert plant.view()[0] == pytest.approx(math.sqrt(20.0 / 144.9), rel=1e-3)


def test_a_bad_disturbance_is_one_error_naming_the_field(tmp_path: Path) -> None:
    data = yaml.safe_load((config_dir() / 'scenarios' / 'guo2003_square.yaml').read_text())
    for bad, match in (({'frame': 'earth'}, r'disturbance\.frame: must be one of'),
                       ({'period': 0.0}, r'disturbance\.period: must be'),
                       ({'sine_force': [1.0, 2.0]}, r'disturbance\.sine_force: ')):
        data['disturbance'] = bad
        path = tmp_path / 'bad.yaml'
        path.write_text(yaml.safe_dump(data))
        with pytest.raises(ConfigError, match=match):
            load_scenario(str(path))
