"""Where JSBSim's files are: the jsbsim package's data folder, its aircraft, and a model named by a
user (a path to an aircraft XML file or the name of a packaged aircraft)."""

from __future__ import annotations

from pathlib import Path

import jsbsim

from flightsim.errors import AircraftError


def jsbsim_root() -> Path:
    """The jsbsim package's data folder (its ``aircraft/``, ``engine/``, ``systems/``)."""
    return Path(jsbsim.get_default_root_dir())


def packaged_aircraft() -> list[str]:
    """Names of the aircraft shipped in the jsbsim package."""
    d = jsbsim_root() / "aircraft"
    return sorted(p.name for p in d.iterdir() if (p / f"{p.name}.xml").is_file())


def resolve_model(model: str | Path, base: Path | None = None) -> Path:
    """The XML file of ``model``: a path to a JSBSim aircraft file (relative paths against ``base``,
    else the working directory, as a user types them) or the name of an aircraft in the jsbsim
    package. Raises :class:`AircraftError` saying which it tried."""
    s = str(model)
    p = Path(s)
    if not p.is_absolute() and base is not None:
        p = base / p
    if s.endswith(".xml") or p.is_file() or "/" in s or "\\" in s:
        if not p.is_file():
            raise AircraftError(f"{p}: no such JSBSim aircraft file")
        return p.resolve()
    cand = jsbsim_root() / "aircraft" / s / f"{s}.xml"
    if cand.is_file():
        return cand
    known = packaged_aircraft()
    raise AircraftError(
        f"no such model {s!r}: not a file, and not an aircraft of the jsbsim package ({jsbsim_root() / 'aircraft'}); "
        f"known: {', '.join(known)}"
    )
