"""Parametric uncertainty of the plant (scenario ``uncertainty:`` and ``uavs[k].uncertainty``).

The factors multiply the plant's mass, inertia entries, aerodynamic coefficients (any field of
airframe.yaml's ``aero``, by name) and thrust; the controllers' nominal model is never touched (the
paper's Delta F, Delta M, Delta J of (2)-(5), (17)-(18)). A factor is a number or a seeded draw
(``{uniform: [lo, hi]}``, ``{normal: {mean, std}}``). Per UAV the scenario's block and the UAV's own
are merged (the UAV's entries win) and drawn in the sorted order of their names from a generator
seeded by the scenario seed and the UAV id, so a scenario and seed always give the same plant.
"""

from __future__ import annotations

import dataclasses
import math
import random
from typing import Any

from flightsim.airframe import Aero, Airframe, aircraft_folder, aircraft_root, load_airframe

AERO_NAMES = frozenset(f.name for f in dataclasses.fields(Aero))
#: The aerodynamic derivatives ``level`` draws (the shape parameters of the polar and the stall
#: blend, oswald_e, stall_M, stall_alpha0_rad, are left alone).
DERIVATIVES = tuple(sorted(AERO_NAMES - {"oswald_e", "stall_M", "stall_alpha0_rad"}))


#: The range of a factor (given, a uniform range's ends, a normal's mean, every drawn value): a plant
#: parameter scaled by more than 100 (or its sign flipped and scaled so) is no longer an uncertainty, and
#: 1e300 overflows the trim.
FACTOR_RANGE = (-100.0, 100.0)


def _range_problem(spec: Any) -> str | None:
    """Why a factor's spec lies outside :data:`FACTOR_RANGE` (None when inside)."""
    lo, hi = FACTOR_RANGE
    given = (
        [float(spec)]
        if isinstance(spec, int | float)
        else list(spec.uniform)
        if hasattr(spec, "uniform")
        else [spec.normal.mean]
        if hasattr(spec, "normal")
        else []
    )
    if hasattr(spec, "normal") and not spec.normal.std <= hi - lo:
        return (
            f"expected a normal std of at most {hi - lo:g} (factors lie in [{lo:g}, {hi:g}]), got {spec.normal.std:g}"
        )
    bad = [v for v in given if not lo <= v <= hi]
    return f"expected a factor in [{lo:g}, {hi:g}], got {bad[0]:g}" if bad else None


@dataclasses.dataclass(frozen=True)
class _Uniform:
    uniform: tuple[float, float]


def _flatten(block: Any) -> dict[str, Any]:
    """The block's factors by name: ``mass``, ``inertia`` (the whole tensor) or ``inertia.Jx`` ...,
    ``coefficients.C_La``, ``thrust``."""
    if block is None:
        return {}
    out: dict[str, Any] = {}
    if block.mass is not None:
        out["mass"] = block.mass
    if not hasattr(block.inertia, "Jx"):  # one factor on the whole tensor
        out["inertia"] = block.inertia
    else:
        for k in ("Jx", "Jy", "Jz", "Jxz"):
            v = getattr(block.inertia, k)
            if v is not None:
                out[f"inertia.{k}"] = v
    for k, v in block.coefficients.items():
        out[f"coefficients.{k}"] = v
    if block.thrust is not None:
        out["thrust"] = block.thrust
    if block.level:  # the defaults for every parameter the block does not name
        u = _Uniform((1.0 - block.level, 1.0 + block.level))
        out.setdefault("mass", u)
        if not any(k.startswith("inertia") for k in out):
            out["inertia"] = u
        for name in DERIVATIVES:
            out.setdefault(f"coefficients.{name}", u)
    return out


def _value(spec: Any, rng: random.Random) -> float:
    if isinstance(spec, int | float):
        return float(spec)
    if hasattr(spec, "uniform"):
        lo, hi = spec.uniform
        return rng.uniform(lo, hi)
    return rng.gauss(spec.normal.mean, spec.normal.std)


def draw(sc: Any, uav: int) -> dict[str, float]:
    """The factors of UAV ``uav`` (1-based) of scenario ``sc``, by name (empty: no uncertainty)."""
    specs = {**_flatten(sc.uncertainty), **_flatten(sc.uavs[uav - 1].uncertainty)}
    rng = random.Random(f"flightsim-uncertainty:{sc.seed}:{uav}")
    return {name: _value(specs[name], rng) for name in sorted(specs)}


def inertia_problem(Jx: float, Jy: float, Jz: float, Jxz: float) -> str | None:
    """Why the tensor J = [[Jx, 0, -Jxz], [0, Jy, 0], [-Jxz, 0, Jz]] (paper (5)) is not a rigid body's
    inertia, or None: it must be positive definite and its principal moments must satisfy the
    triangle inequality (each at most the sum of the other two)."""
    if not (Jx > 0 and Jy > 0 and Jz > 0 and Jx * Jz - Jxz * Jxz > 0):
        return "not positive definite (expected Jx, Jy, Jz > 0 and Jx Jz > Jxz^2)"
    mid, rad = 0.5 * (Jx + Jz), math.hypot(0.5 * (Jx - Jz), Jxz)
    p = sorted((mid - rad, mid + rad, Jy))
    if p[2] > p[0] + p[1]:
        return f"principal moments {p[0]:.4g}, {p[1]:.4g}, {p[2]:.4g} kg m^2 break the triangle inequality"
    return None


def apply(af: Airframe, factors: dict[str, float]) -> Airframe:
    """``af`` with the factors applied (``thrust`` is not an airframe parameter: see
    :func:`thrust_factor`); raises ValueError naming the factor when the result is not a physical
    airframe (mass <= 0, an invalid inertia tensor)."""
    if not factors:
        return af
    f = factors.get
    mass = af.mass_kg * f("mass", 1.0)
    if not mass > 0:
        raise ValueError(f"mass: factor {f('mass')!r} gives mass {mass:.4g} kg, expected > 0")
    J = {k: getattr(af, k) * f("inertia", 1.0) * f(f"inertia.{k}", 1.0) for k in ("Jx", "Jy", "Jz", "Jxz")}
    why = inertia_problem(J["Jx"], J["Jy"], J["Jz"], J["Jxz"])
    if why:
        drawn = ", ".join(f"{k} {v:.4g}" for k, v in J.items())
        raise ValueError(f"inertia: the scaled tensor ({drawn} kg m^2) is {why}")
    aero = {k[len("coefficients.") :]: v for k, v in factors.items() if k.startswith("coefficients.")}
    new_aero = dataclasses.replace(af.aero, **{k: getattr(af.aero, k) * v for k, v in aero.items()})
    return dataclasses.replace(af, mass_kg=mass, aero=new_aero, **J)


def thrust_factor(factors: dict[str, float]) -> float:
    """The factor on the thrust command reaching the plant's actuator (1 without one)."""
    return factors.get("thrust", 1.0)


def check_uncertainty(sc: Any, bad: Any) -> None:
    """Scenario checks (flightsim.scenario): coefficient names are airframe.yaml's, uniform ranges
    ordered, and every UAV's drawn plant physical (its mass and inertia tensor)."""
    blocks = [("uncertainty", sc.uncertainty)] + [
        (f"uavs[{k}].uncertainty", u.uncertainty) for k, u in enumerate(sc.uavs)
    ]
    ok = True
    for path, block in blocks:
        if block is None:
            continue
        for name in block.coefficients:
            if name not in AERO_NAMES:
                bad(f"{path}.coefficients.{name}", f"unknown coefficient; expected a name of airframe.yaml's aero: "
                                                   f"{', '.join(sorted(AERO_NAMES))}")  # fmt: skip
                ok = False
        for name, spec in _flatten(block).items():
            if hasattr(spec, "uniform") and not spec.uniform[0] <= spec.uniform[1]:
                bad(f"{path}.{name}.uniform", f"expected [lo, hi] with lo <= hi, got {spec.uniform}")
                ok = False
            elif (why := _range_problem(spec)) is not None:
                bad(f"{path}.{name}", why)
                ok = False
    if not ok or (sc.uncertainty is None and all(u.uncertainty is None for u in sc.uavs)):
        return
    if aircraft_folder(sc.aircraft, aircraft_root()) is None:
        return  # an unknown aircraft is reported by the aircraft check
    af = load_airframe(sc.aircraft)
    lo, hi = FACTOR_RANGE
    for i in range(1, len(sc.uavs) + 1):
        factors = draw(sc, i)
        where = f"uavs[{i - 1}].uncertainty" if sc.uavs[i - 1].uncertainty is not None else "uncertainty"
        out = [k for k, v in factors.items() if not lo <= v <= hi]  # a normal's tail
        if out:
            bad(f"{where}.{out[0]}", f"uav {i} (seed {sc.seed}) draws {factors[out[0]]:.6g}; expected a factor in "
                                     f"[{lo:g}, {hi:g}] (a narrower distribution)")  # fmt: skip
            continue
        try:
            apply(af, factors)
        except ValueError as e:
            where = f"uavs[{i - 1}].uncertainty" if sc.uavs[i - 1].uncertainty is not None else "uncertainty"
            bad(where, f"uav {i} (seed {sc.seed}): {e}")
