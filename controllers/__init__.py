"""Control laws, found by name from a scenario (``controller.name``): the package
``flightsim.controllers`` (the repository's ``controllers/``, installed inside ``flightsim``).

A controller is a subclass of :class:`flightsim.control.Controller` registered under a name. On
first lookup every module of this package is imported (each registers its classes with
:func:`register`), then every entry point of the group ``flightsim.controllers`` is loaded: this is
how a user's own package adds a controller, without writing into the installed tree. In the user's
``pyproject.toml``::

    [project.entry-points."flightsim.controllers"]
    my-law = "mypkg.laws:MyLaw"

The entry point names either a Controller subclass, registered under the entry point's name
(``my-law``) unless it registered itself, or a module whose import calls :func:`register`.
"""

from __future__ import annotations

import importlib
import pkgutil
from importlib.metadata import EntryPoint, entry_points

from flightsim.control import Controller
from flightsim.errors import FlightsimError

_REGISTRY: dict[str, type[Controller]] = {}
_loaded = False


def register(name: str):
    """Class decorator registering a controller under ``name``."""

    def deco(cls: type[Controller]) -> type[Controller]:
        if name in _REGISTRY and _REGISTRY[name] is not cls:
            raise ValueError(f"controller {name!r} registered twice")
        cls.name = name
        _REGISTRY[name] = cls
        return cls

    return deco


def _load_all() -> None:
    global _loaded
    if _loaded:
        return
    _loaded = True
    try:
        for mod in pkgutil.iter_modules(__path__):
            if not mod.name.startswith("_"):
                importlib.import_module(f"{__name__}.{mod.name}")
        for ep in entry_points(group="flightsim.controllers"):
            _load_entry_point(ep)
    except BaseException:
        _loaded = False  # the next lookup tries again and fails the same way
        raise


def _load_entry_point(ep: EntryPoint) -> None:
    """Load one entry point of the group ``flightsim.controllers`` (module docstring); a failure is one
    error naming the entry point and its distribution."""
    where = f"entry point {ep.name} = {ep.value!r} (group flightsim.controllers, from {_dist_name(ep)})"
    try:
        obj = ep.load()
    except Exception as e:
        raise FlightsimError(f"{where}: cannot be loaded: {type(e).__name__}: {e}") from e
    if isinstance(obj, type):
        if not issubclass(obj, Controller):
            raise FlightsimError(f"{where}: {obj.__qualname__} is not a flightsim.control.Controller subclass")
        if obj not in _REGISTRY.values():
            register(ep.name)(obj)


def _dist_name(ep: EntryPoint) -> str:
    dist = getattr(ep, "dist", None)
    return dist.name if dist is not None else "an unknown distribution"


def available() -> list[str]:
    """Names of all registered controllers."""
    _load_all()
    return sorted(_REGISTRY)


def get(name: str) -> type[Controller]:
    """The controller class registered as ``name``; KeyError lists the known names."""
    _load_all()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise KeyError(f"unknown controller {name!r}; known: {', '.join(sorted(_REGISTRY))}") from None
