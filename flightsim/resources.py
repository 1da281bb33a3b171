"""The files shipped inside the ``flightsim`` package, found through :mod:`importlib.resources`.

Four folders, all package data of ``flightsim`` (pyproject.toml ``[tool.setuptools]``):

- ``aircraft``, ``scenarios``, ``sweeps``: the data packages ``flightsim.aircraft``,
  ``flightsim.scenarios`` and ``flightsim.sweeps``, the repository's top-level ``aircraft/``,
  ``scenarios/`` and ``sweeps/`` installed inside the namespace (``package-dir``);
- ``data``: ``flightsim/data/`` (the CI bands, the claims study's numbers, the Foxglove layout).

The same calls work in a regular install (site-packages/flightsim/...) and an editable one (the
repository's folders); they never read the working directory, and a folder of the same name there
cannot shadow them.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

#: The shipped data folders.
SHIPPED = ("aircraft", "scenarios", "sweeps", "data")


def shipped_dir(name: str) -> Path:
    """Folder of the shipped data ``name`` (one of :data:`SHIPPED`) on disk."""
    if name not in SHIPPED:
        raise ValueError(f"shipped data: expected one of {', '.join(SHIPPED)}, got {name!r}")
    res = files("flightsim") / "data" if name == "data" else files(f"flightsim.{name}")
    path = Path(str(res))
    if not path.is_dir():
        raise FileNotFoundError(f"shipped data {name!r}: {path} is not a folder (flightsim installed from a zip?)")
    return path


def data_file(name: str) -> Path:
    """Path of the file ``name`` in ``flightsim/data/`` (it need not exist: a study writes its own)."""
    return shipped_dir("data") / name
