"""The thrust interface of a propeller aircraft: the controllers command the thrust force T_x of the
paper's (2)/(12) in N; a :class:`ThrustMap` turns it into the aircraft's throttle.

- :class:`PropellerMotor`: the published DC motor and propeller model of Beard & McLain's mavsim
  (randybeard/mavsim_public, ``mavsim_python/parameters/aerosonde_parameters.py``, the 2nd edition's
  chapter 4): the motor input voltage is ``throttle * V_max``, the steady propeller speed solves the
  torque balance K_Q ((V_in - K_V Omega) / R - i0) = Q_prop(Omega) (a quadratic in Omega), and
  T = rho n^2 D^4 C_T(J), Q = rho n^2 D^5 C_Q(J) with n = Omega / (2 pi) (rev/s) and the advance ratio
  J = V / (n D). Steady state only: no rotor inertia.
- :class:`ThrustMap`: a steady-state thrust table T(V, throttle) at a reference density, scaled
  linearly with density (T is proportional to rho at fixed J and Omega), interpolated bilinearly and
  inverted monotonically in throttle. Its constructor takes plain arrays, so a table identified from
  any aircraft (a JSBSim model the project did not write) fits as well as one computed from
  :class:`PropellerMotor` (:meth:`ThrustMap.from_motor`).

The map is the controller-side model of the propulsion: its error against the plant's real
propulsion (rotor spin-up, the advance ratio on the body-x air velocity, density) is part of the
paper's Delta F. The limits of the inversion are reported (:class:`ThrottleCommand`), never hidden.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections.abc import Sequence
from dataclasses import dataclass
from typing import NamedTuple

#: Fields a propeller aircraft adds to ``/uav{i}/actuator`` (the JSBSim plant's ``propulsion_row``):
#: throttle command and throttle reaching the motor (0..1), propeller speed (rad/s), motor shaft
#: torque (N m; its reaction on the airframe is -sense times it about body x), motor current (A).
PROPULSION_FIELDS = ("throttle_cmd", "throttle", "propeller_speed_radps", "motor_torque_nm", "motor_current_a")

#: 1 rpm/V as a back-EMF constant in V s/rad is 60 / (2 pi) / KV_rpm_per_V.
_RPM_PER_RADPS = 60.0 / (2.0 * math.pi)


@dataclass(frozen=True, slots=True)
class PropellerMotor:
    """A DC motor driving a fixed-pitch propeller (mavsim's model; SI).

    ``kv_rpm_per_v``: motor speed constant (rpm/V); K_V = K_Q = 60 / (2 pi kv) in V s/rad (N m/A).
    ``resistance_ohm``, ``no_load_current_a``, ``battery_v`` (the voltage at throttle 1);
    ``diameter_m``; ``c_t`` and ``c_q``: polynomial coefficients (c0, c1, c2) of C_T(J) and C_Q(J).
    """

    diameter_m: float
    kv_rpm_per_v: float
    resistance_ohm: float
    no_load_current_a: float
    battery_v: float
    c_t: tuple[float, float, float]
    c_q: tuple[float, float, float]

    @property
    def k_v(self) -> float:
        """Back-EMF constant K_V = torque constant K_Q (V s/rad = N m/A)."""
        return _RPM_PER_RADPS / self.kv_rpm_per_v

    def thrust_coefficient(self, J: float) -> float:
        c0, c1, c2 = self.c_t
        return c0 + c1 * J + c2 * J * J

    def torque_coefficient(self, J: float) -> float:
        c0, c1, c2 = self.c_q
        return c0 + c1 * J + c2 * J * J

    def omega_steady(self, throttle: float, V_mps: float, rho_kgpm3: float) -> float:
        """Steady propeller speed (rad/s) at ``throttle`` (0..1), airspeed and density: the positive
        root of a Omega^2 + b Omega + c = 0 (motor torque = propeller torque)."""
        D, k, R = self.diameter_m, self.k_v, self.resistance_ohm
        c0, c1, c2 = self.c_q
        two_pi = 2.0 * math.pi
        a = rho_kgpm3 * D**5 * c0 / two_pi**2
        b = rho_kgpm3 * D**4 * c1 * V_mps / two_pi + k * k / R
        c = rho_kgpm3 * D**3 * c2 * V_mps**2 - k * throttle * self.battery_v / R + k * self.no_load_current_a
        return (-b + math.sqrt(b * b - 4.0 * a * c)) / (2.0 * a)

    def thrust_torque(self, throttle: float, V_mps: float, rho_kgpm3: float) -> tuple[float, float, float]:
        """Steady thrust (N), propeller torque (N m) and propeller speed (rad/s)."""
        om = self.omega_steady(throttle, V_mps, rho_kgpm3)
        return (*self.thrust_torque_at(om, V_mps, rho_kgpm3), om)

    def thrust_torque_at(self, omega_radps: float, V_mps: float, rho_kgpm3: float) -> tuple[float, float]:
        """Propeller thrust (N) and torque (N m) at a given propeller speed (rad/s)."""
        D = self.diameter_m
        n = omega_radps / (2.0 * math.pi)
        J = V_mps / (n * D)
        q = rho_kgpm3 * n * n * D**4
        return q * self.thrust_coefficient(J), q * D * self.torque_coefficient(J)

    def motor_torque(self, throttle: float, omega_radps: float) -> float:
        """Motor shaft torque (N m): K_Q ((throttle V_max - K_V Omega) / R - i0)."""
        k = self.k_v
        return k * ((throttle * self.battery_v - k * omega_radps) / self.resistance_ohm - self.no_load_current_a)


class ThrottleCommand(NamedTuple):
    """An inverted thrust command: the throttle (0..1), and where the inversion hit a limit:
    ``limit`` is -1 when the command is below the thrust at the lowest throttle (the throttle then
    sits there), +1 above the thrust at the highest throttle, 0 inside; ``thrust_n`` is the thrust
    the map predicts for that throttle (N, at the given speed and density)."""

    throttle: float
    limit: int
    thrust_n: float


class ThrustMap:
    """Steady-state thrust T(V, throttle) in N at ``rho_ref_kgpm3``, scaled by rho / rho_ref.

    ``speeds_mps`` (strictly increasing), ``throttles`` (strictly increasing; the first and last are
    the throttle limits), ``thrust_n[i][j]`` the thrust at speeds_mps[i] and throttles[j], non-decreasing
    in throttle on every row (so that the inversion is unique up to flat stretches, where it takes the
    stretch's highest throttle). Between speeds the rows are interpolated linearly (which keeps them monotone);
    outside the speed range the end row is used (:attr:`speed_range_mps`).
    """

    def __init__(
        self,
        speeds_mps: Sequence[float],
        throttles: Sequence[float],
        thrust_n: Sequence[Sequence[float]],
        rho_ref_kgpm3: float,
    ) -> None:
        V = [float(x) for x in speeds_mps]
        d = [float(x) for x in throttles]
        T = [[float(x) for x in row] for row in thrust_n]
        if len(V) < 1 or len(d) < 2:
            raise ValueError("ThrustMap: need at least one speed and two throttles")
        if any(b <= a for a, b in zip(V, V[1:])) or any(b <= a for a, b in zip(d, d[1:])):
            raise ValueError("ThrustMap: speeds and throttles must be strictly increasing")
        if len(T) != len(V) or any(len(row) != len(d) for row in T):
            raise ValueError(f"ThrustMap: thrust_n must be {len(V)} rows of {len(d)} values")
        if not all(math.isfinite(x) for row in T for x in row):
            raise ValueError("ThrustMap: thrust values must be finite")
        for i, row in enumerate(T):
            for j in range(1, len(row)):
                if row[j] < row[j - 1]:
                    raise ValueError(
                        f"ThrustMap: thrust decreases with throttle at V = {V[i]:g} m/s between throttle "
                        f"{d[j - 1]:g} and {d[j]:g} ({row[j - 1]:g} -> {row[j]:g} N); no monotone inverse"
                    )
        if not (rho_ref_kgpm3 > 0 and math.isfinite(rho_ref_kgpm3)):
            raise ValueError("ThrustMap: rho_ref_kgpm3 must be > 0")
        self.speeds_mps = tuple(V)
        self.throttles = tuple(d)
        self.thrust_n = tuple(tuple(row) for row in T)
        self.rho_ref_kgpm3 = float(rho_ref_kgpm3)

    @property
    def throttle_limits(self) -> tuple[float, float]:
        return self.throttles[0], self.throttles[-1]

    @property
    def speed_range_mps(self) -> tuple[float, float]:
        return self.speeds_mps[0], self.speeds_mps[-1]

    @classmethod
    def from_motor(
        cls,
        motor: PropellerMotor,
        speeds_mps: Sequence[float],
        throttles: Sequence[float],
        rho_ref_kgpm3: float = 1.225,
    ) -> ThrustMap:
        """The steady-state table of a :class:`PropellerMotor` on the given grid, made monotone: at low
        throttle in forward flight the windmilling propeller's drag first grows with throttle (by up
        to 0.8 N at 80 m/s, below throttle 0.26), so each row is its running maximum over throttle
        (the inversion then never picks a throttle in that dip; commands below the thrust at the
        lowest throttle are reported as at the limit)."""
        rows = []
        for V in speeds_mps:
            row, top = [], -math.inf
            for dt in throttles:
                top = max(top, motor.thrust_torque(dt, V, rho_ref_kgpm3)[0])
                row.append(top)
            rows.append(row)
        return cls(speeds_mps, throttles, rows, rho_ref_kgpm3)

    def _row(self, V_mps: float) -> list[float] | tuple[float, ...]:
        """The thrust row (N, at rho_ref) at airspeed V, linear between the tabulated speeds."""
        V = self.speeds_mps
        if V_mps <= V[0]:
            return self.thrust_n[0]
        if V_mps >= V[-1]:
            return self.thrust_n[-1]
        i = bisect_right(V, V_mps) - 1
        w = (V_mps - V[i]) / (V[i + 1] - V[i])
        a, b = self.thrust_n[i], self.thrust_n[i + 1]
        return [x + w * (y - x) for x, y in zip(a, b)]

    def thrust(self, throttle: float, V_mps: float, rho_kgpm3: float) -> float:
        """Steady thrust (N) at ``throttle`` (clipped to the limits), airspeed and density."""
        row = self._row(V_mps)
        d = self.throttles
        x = min(max(throttle, d[0]), d[-1])
        j = min(bisect_right(d, x) - 1, len(d) - 2)
        w = (x - d[j]) / (d[j + 1] - d[j])
        return (row[j] + w * (row[j + 1] - row[j])) * (rho_kgpm3 / self.rho_ref_kgpm3)

    def throttle(self, thrust_cmd_n: float, V_mps: float, rho_kgpm3: float) -> ThrottleCommand:
        """The throttle that gives ``thrust_cmd_n`` (N) in steady state at airspeed V and density rho,
        and whether the command lay outside what the throttle range gives (:class:`ThrottleCommand`)."""
        s = rho_kgpm3 / self.rho_ref_kgpm3
        row = self._row(V_mps)
        d = self.throttles
        target = thrust_cmd_n / s  # the command at the reference density
        if not target > row[0]:  # (also a NaN command: the lowest throttle, reported)
            return ThrottleCommand(d[0], -1 if not target == row[0] else 0, row[0] * s)
        if target > row[-1]:
            return ThrottleCommand(d[-1], 1, row[-1] * s)
        j = bisect_right(row, target) - 1  # row[j] <= target < row[j + 1] (row is non-decreasing)
        j = min(j, len(d) - 2)
        lo, hi = row[j], row[j + 1]
        w = 0.0 if hi == lo else (target - lo) / (hi - lo)
        return ThrottleCommand(d[j] + w * (d[j + 1] - d[j]), 0, thrust_cmd_n)
