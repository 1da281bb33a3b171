"""The speeds aerosonde-hifi's published propulsion holds: the numbers behind the speed ranges of
flightsim/data/distributions/aerosonde-hifi.yaml (docs/benchmark.md, "The aerosonde-hifi families").

Per airspeed V, at the families' middle height (300 m, ISA density): the thrust a level trim needs
and the one a +5 deg pitch reference (a climb step of the families; gamma = 5 deg - alpha) needs
(flightsim.trim on the hifi airframe, and on it with mass and C_Dp scaled by 1.2: an uncertain
plant of the uncertainty family's middle level), against the steady thrust of mavsim's motor and
propeller at full throttle (flightsim.plants.thrust.PropellerMotor), and the acceleration the
difference gives in level flight. Also the lowest level-trim speed (on a 0.5 m/s grid), the floor
under the speed bound.

    python -m flightsim.studies.hifi_envelope
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from flightsim.airframe import Airframe, load_airframe
from flightsim.atmosphere import isa_density
from flightsim.uncertainty import apply

AIRCRAFT = "aerosonde-hifi"
#: The families' middle height (their 200-400 m), m.
HEIGHT_M = 300.0
#: The families' largest pitch step (climb_deg), deg.
CLIMB_DEG = 5.0
#: Mass and C_Dp factors of the uncertain plant shown: both 20 % up (inside every level of the
#: uncertainty family, L 0.2-0.4).
UNCERTAIN = {"mass": 1.2, "coefficients.C_Dp": 1.2}
SPEEDS_MPS = (18.0, 20.0, 24.0, 28.0, 30.0, 31.0, 32.0)


@dataclass(frozen=True)
class Point:
    """One airspeed (m/s): thrusts in N (None: no trim with positive thrust there), acceleration m/s^2."""

    V_mps: float
    full_throttle_n: float
    level_n: float
    climb_n: float | None
    uncertain_level_n: float
    uncertain_climb_n: float | None
    level_excess_mps2: float


def _thrust(af: Airframe, V: float, rho: float, theta: float | None = None) -> float | None:
    from flightsim.trim import TrimError, trim

    try:
        return trim(af, V, rho, theta=theta).thrust if theta is not None else trim(af, V, rho).thrust
    except TrimError:
        return None


def envelope(speeds: tuple[float, ...] = SPEEDS_MPS, height_m: float = HEIGHT_M) -> list[Point]:
    """The table's rows."""
    af = load_airframe(AIRCRAFT)
    unc = apply(af, UNCERTAIN)
    rho = isa_density(height_m)
    th = math.radians(CLIMB_DEG)
    out = []
    for V in speeds:
        full = af.propulsion.motor.thrust_torque(1.0, V, rho)[0]
        lv = _thrust(af, V, rho)
        out.append(Point(V, full, lv, _thrust(af, V, rho, th), _thrust(unc, V, rho), _thrust(unc, V, rho, th),
                         (full - lv) / af.mass_kg))  # fmt: skip
    return out


def lowest_level_speed(height_m: float = HEIGHT_M, step: float = 0.5) -> float:
    """The lowest airspeed on a ``step`` grid at which a level trim exists inside the actuator limits."""
    af = load_airframe(AIRCRAFT)
    rho = isa_density(height_m)
    V = 5.0
    while _thrust(af, V, rho) is None:
        V += step
    return V


def main() -> None:
    def f(x: float | None) -> str:
        return "-" if x is None else f"{x:.1f}"

    print(f"{AIRCRAFT} at {HEIGHT_M:g} m (rho {isa_density(HEIGHT_M):.4f} kg/m^3); climb: pitch +{CLIMB_DEG:g} deg; "
          f"uncertain: {UNCERTAIN}")  # fmt: skip
    print("| V (m/s) | full throttle (N) | level (N) | +5 deg pitch (N) | uncertain level (N) | uncertain +5 deg (N) | "
          "level excess (m/s^2) |")  # fmt: skip
    print("|---|---|---|---|---|---|---|")
    for p in envelope():
        print(f"| {p.V_mps:g} | {f(p.full_throttle_n)} | {f(p.level_n)} | {f(p.climb_n)} | {f(p.uncertain_level_n)} | "
              f"{f(p.uncertain_climb_n)} | {p.level_excess_mps2:.2f} |")  # fmt: skip
    print(f"lowest level trim: {lowest_level_speed():g} m/s")


if __name__ == "__main__":
    main()
