"""The plant core: a vehicle model in its environment, integrated by fixed-step RK4.

One ``Plant`` owns the model's state x (for a 6-DOF model the 12-state x = [ν; η], Fossen
2021 eq. (2.53) ordering ν first; any model gives its 6-DOF view through its state layout),
the actuator servos, the current and the sea. ``advance(command, steps)`` holds the command
(zero-order hold) over ``steps`` integration steps of ``dt``. Per step the state is
integrated by classical RK4 with the actuator positions held, then the servos move towards
the command. The current is held over the call and then advances (its Gauss-Markov time
constant is minutes). The water's velocity at the hull (current plus the waves' particle
velocity) and the wave load τ_w (``auv_dynamics.wave_loads``) are evaluated once per step at its
midpoint, t + h/2 and the state x + (h/2) ẋ predicted with the last step's final slope, and held
over the four stages: second-order accurate forcing (the midpoint rule) for one evaluation per
step (why not the step's start: docs/models/water-and-waves.md). A model with a compiled kernel
(``auv_dynamics.dynamics.Kernel``, the NPS AUV II) runs the whole of ``advance`` in one
compiled call; the others run the same scheme here in Python, with the environment from the
same compiled kernel (``auv_dynamics.environment``). No rclpy here: the plant node and the
headless runner drive the same object.

In waves the initial velocity is taken through the wave motion: the hull starts moving with
the water particles around it (plus the scenario's velocity), as a vehicle that has been in
that sea does. A hull more than 5 % out of the water (``BROACH_WETTED``) has broken the surface,
where its submerged model no longer holds: ``advance`` raises ``BroachError`` at the first step
that finds it so, before integrating on.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from auv_dynamics.actuators import ActuatorBank
from auv_dynamics.current import Current
from auv_dynamics.disturbance import Disturbance
from auv_dynamics.environment import NO_WAVES, NOTHING, Environment, water_and_load
from auv_dynamics.errors import BroachError, DivergenceError
from auv_dynamics.kinematics import Matrix3, rotation_matrix
from auv_dynamics.models import model_class
from auv_dynamics.vehicle import VehicleParams
from auv_dynamics.wave_loads import BROACH_WETTED, HullInWaves
from auv_dynamics.waves import WaveField
from auv_msgs_py.state import View

_ZERO3 = (0.0, 0.0, 0.0)
_ZERO6 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
_NORTH, _EAST, _DOWN, _ROLL, _PITCH, _YAW = map(int, (View.NORTH, View.EAST, View.DOWN, View.ROLL, View.PITCH,
                                                   View.YAW))


@dataclass(frozen=True)
class InitialState:
    """Initial pose (NED position m, Euler angles rad), body velocity and actuator positions."""

    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    attitude: tuple[float, float, float] = (0.0, 0.0, 0.0)
    velocity: tuple[float, float, float, float, float, float] = _ZERO6
    actuators: Sequence[float] = ()


class Plant:
    """Vehicle + environment, stepped in fixed RK4 steps of ``dt`` seconds."""

    def __init__(
        self,
        vehicle: VehicleParams,
        dt: float,
        initial: InitialState,
        current: Current | None = None,
        waves: WaveField | None = None,
        disturbance: Disturbance | None = None,
    ) -> None:
        model = model_class(vehicle)
        self.layout = model.state
        self.vehicle = vehicle
        self.dt = dt
        self.current = current
        self.waves = waves
        self.disturbance = disturbance
        body = vehicle.rigid_body
        self.hull = (HullInWaves(waves, body.length, body.displaced_volume, body.rho, body.g,
                                 model.added_mass_matrix(vehicle)) if waves is not None else None)
        #: the sea and the disturbance as the environment kernel takes them
        self._sea = (waves.components if waves is not None else NO_WAVES,
                     self.hull.params if self.hull is not None else NOTHING,
                     disturbance.array if disturbance is not None else NOTHING)
        self._dynamics = model.make_dynamics(vehicle)
        self._kernel = self._dynamics.kernel
        assert self._kernel is None or self.layout.view is None   # a kernel integrates the 6-DOF view
        self.actuators = ActuatorBank(vehicle.actuators, dt)
        if initial.actuators:
            self.actuators.reset(initial.actuators)
        self.step_count = 0
        velocity = list(initial.velocity)
        if self.hull is not None:
            rot = rotation_matrix(*initial.attitude)
            water = self.hull.forcing(initial.position, rot, _ZERO3, 0.0)
            wn, we, wd = water.velocity_ned
            for i in range(3):
                velocity[i] += rot[0][i] * wn + rot[1][i] * we + rot[2][i] * wd
        #: the state (a list of floats; the kernel integrates ``_state``, its array)
        self.x: list[float] = self.layout.initial([*velocity, *initial.position, *initial.attitude])
        self._state = np.array(self.x, dtype=float)
        #: the forcing changes within a control period: evaluated per integration step
        self._varying = self.hull is not None or disturbance is not None
        #: ẋ at the end of the last step: the predictor of the next step's midpoint (varying forcing only)
        self._rate = np.array(self.derivatives() if self._varying else np.zeros(len(self.x)), dtype=float)

    @property
    def time(self) -> float:
        """Simulation time, s (step count × dt, so it never accumulates rounding)."""
        return self.step_count * self.dt

    @property
    def current_ned(self) -> tuple[float, float, float]:
        """Water velocity at the vehicle, NED, m/s."""
        return self.current.velocity_ned if self.current is not None else (0.0, 0.0, 0.0)

    def view(self) -> Sequence[float]:
        """The 6-DOF view [u v w p q r N E D φ θ ψ] of the state (the state itself for 6 DOF)."""
        return self.layout.to_view(self.x)

    def rotation(self) -> Matrix3:
        """R_b^n at the current attitude."""
        x = self.view()
        return rotation_matrix(x[_ROLL], x[_PITCH], x[_YAW])

    def wave_elevation(self) -> float:
        """Sea-surface elevation above the vehicle, m (0 in calm water)."""
        if self.waves is None:
            return 0.0
        x = self.view()
        return self.waves.elevation(x[_NORTH], x[_EAST], self.time)

    def _environment(self, x: Sequence[float] | np.ndarray, t: float) -> Environment:
        """The environment kernel's values (``auv_dynamics.environment``) at state x (a list, or
        the kernel's array of a 6-DOF state), time t."""
        current = self.current_ned
        if not self._varying:
            return (*current, *_ZERO6, 1.0)
        view = x if isinstance(x, np.ndarray) else np.array(self.layout.to_view(x), dtype=float)
        return water_and_load(view, float(t), current, *self._sea)

    def environment(self, x: Sequence[float], t: float) -> tuple[Sequence[float], Sequence[float], float]:
        """The water's velocity (NED), the external load (the waves' τ_w plus the prescribed
        disturbance τ_e, body) and the hull's wetted fraction at state x, time t."""
        env = self._environment(x, t)
        return env[0:3], env[3:9], env[9]

    def derivatives(self) -> Sequence[float]:
        """ẋ at the present state, actuator positions and environment."""
        kernel = self._kernel
        if kernel is None:
            env = self._environment(self.x, self.time)
            return self._dynamics.derivatives(self.x, self.actuators.positions, env[0:3], env[3:9])
        out = np.empty(self._state.size)
        kernel.derivatives(self._state, self.actuators.values, self._environment(self._state, self.time),
                           kernel.coefficients, out)
        return out.tolist()

    def view_derivatives(self) -> Sequence[float]:
        """The time derivative of the 6-DOF view (the layout's map is linear)."""
        return self.layout.to_view(self.derivatives())

    def _broached(self, wetted: float) -> None:
        v = self.view()
        raise BroachError(f'broached at t = {self.time:.2f} s: the hull is {1.0 - wetted:.0%} out of the water '
                          f'(depth {v[_DOWN]:.2f} m, sea surface {self.wave_elevation():+.2f} m)')

    def advance(self, command: Sequence[float], steps: int) -> None:
        """Hold ``command`` (vehicle joint order) for ``steps`` integration steps."""
        bank = self.actuators
        if self._kernel is not None:
            kernel = self._kernel
            wetted = kernel.advance(self._state, self._rate, bank.values, bank.command(command),
                                    bank.servos, kernel.coefficients, self.current_ned, *self._sea, self.step_count,
                                    self.dt, steps)
            if wetted < BROACH_WETTED:
                self._broached(wetted)
            self.x = x = self._state.tolist()
        else:
            x = self._advance_python(bank.clip(command), steps)
        self.step_count += steps
        if self.current is not None:
            self.current.step()
        if not all(map(math.isfinite, x)):
            msg = f'plant state diverged at t = {self.time:.3f} s: ' + ', '.join(f'{v:.3g}' for v in x)
            raise DivergenceError(msg)

    def _advance_python(self, target: np.ndarray, steps: int) -> list[float]:
        """``advance`` for a model without a kernel: the same scheme with its Python forcing and rhs."""
        forcing, rhs = self._dynamics.forcing, self._dynamics.rhs
        assert forcing is not None and rhs is not None
        h = self.dt
        h2, h6 = h / 2.0, h / 6.0
        bank = self.actuators
        x, rate = self.x, self._rate.tolist()
        water, tau = self.current_ned, _ZERO6
        for i in range(steps):
            if self._varying:
                t = (self.step_count + i) * h
                env = self._environment([a + h2 * b for a, b in zip(x, rate)], t + h2)
                if i == 0 and env[9] < BROACH_WETTED:
                    self._broached(env[9])
                water, tau = env[0:3], env[3:9]
            f = forcing(bank.positions, water, tau)
            k1 = rhs(x, f)
            k2 = rhs([a + h2 * b for a, b in zip(x, k1)], f)
            k3 = rhs([a + h2 * b for a, b in zip(x, k2)], f)
            rate = rhs([a + h * b for a, b in zip(x, k3)], f)
            x = [a + h6 * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, rate)]
            bank.step(target)
        self._rate[:] = rate
        self.x = x
        return x
