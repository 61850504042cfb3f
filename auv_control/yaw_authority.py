"""What a vehicle can do in yaw, and the default design of a yaw-moment heading law from it.

A heading law of Guo et al. 2003 commands a yaw moment u (their eq. (1)) that an allocation makes
(``auv_control.yaw_allocation``). The paper's gains are the AUV-HM1's (G_u = 93.16 N·m, Φ = 4.6°);
on another vehicle they are a mismatch, not a design: 93 N·m is 2.4° of rudder on the NPS AUV II
at 1.5 m/s. Its defaults are therefore computed from the vehicle, at the allocation's design point:

* N_max, the largest yaw moment the allocation can make within the actuators' amplitude limits:
  a rudder |n_δ| U² δ_max (Fossen 2021 §7.1, the linear yaw model), two thrusters at ±l
  l (T_max - T_min) (Fossen 2021 §11.2, τ_N = l (T_p - T_s)), the lesser of the two senses;
* Ṅ_max, the fastest that moment can change within their rate limits (|n_δ| U² δ̇_max,
  l (Ṫ_p,max + Ṫ_s,max));
* r_max, the steady turn rate N_max buys: N_max / |n_r U| on the linear yaw model,
  √(N_max / d_r) on the thrusters' quadratic one.

The gain is the whole authority, G_u = K = N_max (eq. (5), (20)), and the boundary layer is the
narrowest one whose slope the actuators can follow: turning at r_max moves SE = (1-λ) r_e + λ ψ_e
at λ r_max, which moves u = K SE/Φ at K λ r_max / Φ; that rate is Ṅ_max for

    Φ = λ r_max N_max / Ṅ_max          (SE units, rad; the SMFLC's layer ε = ε* G_ψ is the same Φ)

A narrower layer chatters on the rate limit (the NPS AUV II with the paper's 4.6°: rudder
saturated 17 % of the S-route against 2 % with its own Φ of 29°).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from auv_dynamics.design import ThrustYawModel, YawDerivatives
from auv_dynamics.vehicle import Limits

#: the widest default layer, rad: a layer wider than a right angle would leave the law linear over
#: every heading error it meets
LAYER_MAX = math.pi / 2.0


@dataclass(frozen=True)
class YawAuthority:
    """N_max (N·m), Ṅ_max (N·m/s) and r_max (rad/s) of an allocation at its design point."""

    moment: float
    moment_rate: float
    turn_rate: float

    def layer(self, lam: float) -> float:
        """Φ = λ r_max N_max / Ṅ_max (rad), at most ``LAYER_MAX``."""
        return min(LAYER_MAX, lam * self.turn_rate * self.moment / self.moment_rate)


def rudder_authority(derivatives: YawDerivatives, speed: float, limits: Limits) -> YawAuthority:
    """A fin on the linear yaw model (I_z - N_ṙ) ṙ = n_r U r + n_δ U² δ at ``speed`` (m/s)."""
    per_rad = abs(derivatives.n_delta) * speed * speed
    moment = per_rad * min(-limits.low, limits.high)
    return YawAuthority(moment, per_rad * min(-limits.rate_low, limits.rate_high),
                        moment / abs(derivatives.n_r * speed))


def thrust_moment(arm: float, port: Limits, starboard: Limits) -> float:
    """N_max = l min(T_p,max - T_s,min, T_s,max - T_p,min) of two thrusters at ±``arm`` (m): the
    largest yaw moment (N·m) they make in either sense."""
    return arm * min(port.high - starboard.low, starboard.high - port.low)


def thrust_surge(port: Limits, starboard: Limits) -> float:
    """X_max = min(T_p,max + T_s,max, -(T_p,min + T_s,min)): the largest surge force (N) the two
    make ahead and astern alike."""
    return min(port.high + starboard.high, -(port.low + starboard.low))


def thrust_authority(model: ThrustYawModel, port: Limits, starboard: Limits) -> YawAuthority:
    """Two thrusters on I ṙ + d_r r|r| = l (T_p - T_s), d_r > 0 (a ValueError otherwise)."""
    if not model.damping > 0.0:
        msg = f'the thrusters\' yaw model needs a damping d_r > 0 for its turn rate, got {model.damping}'
        raise ValueError(msg)
    moment = thrust_moment(model.arm, port, starboard)
    moment_rate = model.arm * (min(-port.rate_low, port.rate_high) + min(-starboard.rate_low, starboard.rate_high))
    return YawAuthority(moment, moment_rate, math.sqrt(moment / model.damping))
