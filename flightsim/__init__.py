"""flightsim: co-simulation of distributed fault-tolerant flight control of fixed-wing UAV teams.

Units are SI with angles in radians inside the package; degrees appear only at the boundary
(scenario files, plots). Frames: NED for positions, body FRD for body quantities; ENU only at the
Foxglove log boundary.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("flightsim")
except PackageNotFoundError:  # running from a source tree that was not installed
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
