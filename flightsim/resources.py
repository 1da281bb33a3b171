"""The data shipped beside the ``flightsim`` package: ``aircraft/``, ``scenarios/`` and ``sweeps/``.

Each is a data-only package installed next to ``flightsim`` (the same folders in a source tree, an
editable and a regular install), found through ``flightsim``'s own location and never by importing
it first, so a folder of the same name in the working directory cannot shadow it.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

#: The shipped data folders.
SHIPPED = ("aircraft", "scenarios", "sweeps")


def shipped_dir(name: str) -> Path:
    """Folder of the shipped data package ``name`` (one of :data:`SHIPPED`)."""
    if name not in SHIPPED:
        raise ValueError(f"shipped data: expected one of {', '.join(SHIPPED)}, got {name!r}")
    here = Path(__file__).resolve().parent.parent / name
    if (here / "__init__.py").is_file():
        return here
    return Path(str(files(name)))  # unusual layouts: fall back to the import system
