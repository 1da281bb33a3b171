"""International Standard Atmosphere (troposphere, below 11 km), as the analytic plant uses it.

JSBSim uses the 1976 US Standard Atmosphere, which is identical below 11 km.
"""

from __future__ import annotations

G0 = 9.80665  # m/s^2, standard gravity (flat-Earth analytic plant)
R_AIR = 287.05287  # J/(kg K)
T0 = 288.15  # K
P0 = 101325.0  # Pa
LAPSE = -0.0065  # K/m
_EXP = -G0 / (LAPSE * R_AIR)  # ~5.2559


def isa_density(altitude_m: float) -> float:
    """Air density (kg/m^3) at ``altitude_m`` (m above mean sea level). The ISA formula is in
    geopotential altitude; geometric altitude is passed (the difference is 0.016 % of the height,
    under 0.2 m below 1 km, negligible for density)."""
    T = T0 + LAPSE * altitude_m
    return P0 * (T / T0) ** _EXP / (R_AIR * T)


def isa_temperature(altitude_m: float) -> float:
    """Temperature (K) at altitude (m)."""
    return T0 + LAPSE * altitude_m
