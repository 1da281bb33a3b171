"""flightsim: co-simulation of distributed fault-tolerant flight control of fixed-wing UAV teams.

Units are SI with angles in radians inside the package; degrees appear only at the boundary
(scenario files, plots). Frames: NED for positions, body FRD for body quantities; ENU only at the
Foxglove log boundary.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("flightsim")
except PackageNotFoundError:  # a source tree that was not installed (refused below)
    __version__ = "0.0.0+unknown"


def _require_installed() -> None:
    """Raise one ImportError naming the fix when this ``flightsim`` is a source tree that is not the
    installed package: ``flightsim.controllers``, ``.aircraft``, ``.scenarios`` and ``.sweeps`` are the
    repository's top-level folders, mapped into the package only by an install (pyproject.toml
    ``package-dir``), so a bare source tree on ``sys.path`` would fail later, deep inside."""
    from importlib.util import find_spec

    if find_spec(f"{__name__}.controllers") is not None:
        return
    raise ImportError(
        f"flightsim was imported from {__path__[0]}, a source tree that is not the installed package (not "
        "installed, or shadowed by a folder before site-packages on sys.path, usually the working directory): its "
        "controllers/, aircraft/, scenarios/ and sweeps/ become flightsim.controllers, ... only when installed. "
        "Run `pip install -e .` in the repository (with a regular install, run the tests as `pytest` or "
        "`python -P -m pytest`, which leave the working directory off sys.path)."
    )


_require_installed()

__all__ = ["__version__"]
