"""The yaw authority of a vehicle and the default design of the yaw-moment heading laws from it
(``auv_control.yaw_authority``), against hand numbers from the vehicles' YAML."""

from __future__ import annotations

import math

import pytest

from auv_control.smflc import DesignModel, FuzzyMap, balanced_g_psi, check_design, make_partition
from auv_control.yaw_authority import LAYER_MAX, YawAuthority, rudder_authority, thrust_authority
from auv_dynamics.design import ThrustYawModel, YawDerivatives
from auv_dynamics.vehicle import Limits


def test_the_nps_auv2_rudder_at_its_design_speed() -> None:
    """n_δ = -991.89 kg, n_r = -6470.19 kg·m (config/vehicles/nps_auv2.yaml through the yaw model),
    the rudder ±60° at 20°/s, U = 1.5 m/s: N_max = 991.89 · 2.25 · π/3 = 2337.1 N·m, Ṅ_max =
    991.89 · 2.25 · π/9 = 779.0 N·m/s, r_max = 2337.1 / (6470.19 · 1.5) = 0.2408 rad/s, and with
    λ = 0.7 the layer Φ = 0.7 · 0.2408 · 2337.1 / 779.0 = 0.5057 rad (28.97°)."""
    rudder = YawDerivatives(inertia=20874.06, n_r=-6470.194, n_delta=-991.893, joint='rudder')
    a = rudder_authority(rudder, 1.5, Limits.symmetric(math.radians(60.0), math.radians(20.0)))
    assert a.moment == pytest.approx(2337.09, abs=0.01)
    assert a.moment_rate == pytest.approx(779.03, abs=0.01)
    assert a.turn_rate == pytest.approx(0.24081, abs=1e-5)
    assert math.degrees(a.layer(0.7)) == pytest.approx(28.97, abs=0.01)


def test_the_auv_hm1_thrusters() -> None:
    """Two thrusters at ±0.4 m, each in [-100, 150] N at 300 N/s, d_r = 318.716 N·m·s²: N_max =
    0.4 (150 + 100) = 100 N·m either way, Ṅ_max = 0.4 · 600 = 240 N·m/s, r_max = √(100/318.716)
    = 0.5601 rad/s, Φ(0.7) = 0.7 · 0.5601 · 100 / 240 = 0.1634 rad (9.36°)."""
    model = ThrustYawModel(inertia=236.634, damping=318.716, arm=0.4, surge_drag=144.9,
                           joints=('thruster_port', 'thruster_starboard'))
    each = Limits(-100.0, 150.0, -300.0, 300.0)
    a = thrust_authority(model, each, each)
    assert (a.moment, a.moment_rate) == pytest.approx((100.0, 240.0))
    assert a.turn_rate == pytest.approx(0.56014, abs=1e-5)
    assert math.degrees(a.layer(0.7)) == pytest.approx(9.36, abs=0.01)
    weaker = thrust_authority(model, each, Limits(-50.0, 150.0, -300.0, 300.0))   # the lesser sense
    assert weaker.moment == pytest.approx(0.4 * min(150.0 + 50.0, 150.0 + 100.0))
    with pytest.raises(ValueError, match='damping d_r > 0'):
        thrust_authority(ThrustYawModel(1.0, 0.0, 0.4, 1.0, ('a', 'b')), each, each)


def test_a_layer_is_at_most_a_right_angle() -> None:
    assert YawAuthority(1000.0, 1.0, 1.0).layer(0.7) == LAYER_MAX


def test_the_balanced_g_psi_meets_the_bound_23_exactly() -> None:
    fuzzy = FuzzyMap(make_partition('shrinking', 2, 1.0), make_partition('shrinking', 2, 1.0))
    g_psi = balanced_g_psi(fuzzy.slope_at_origin(), 80.0, 0.7, 100.0)
    check = check_design(fuzzy, DesignModel(80.0, 0.0, 0.7, g_psi, 100.0))
    assert check.balance_ratio == pytest.approx(1.0)
