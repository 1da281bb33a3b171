"""Control laws, found by name from a scenario (``controller.name``).

A controller is a subclass of :class:`flightsim.control.Controller` decorated with
:func:`register`. Every module of this package is imported on first lookup, so a researcher adds a
controller by dropping a module here; other packages can register through the entry-point group
``flightsim.controllers``.
"""

from __future__ import annotations

import importlib
import pkgutil
from importlib.metadata import entry_points

from flightsim.control import Controller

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
    for mod in pkgutil.iter_modules(__path__):
        if not mod.name.startswith("_"):
            importlib.import_module(f"{__name__}.{mod.name}")
    for ep in entry_points(group="flightsim.controllers"):
        ep.load()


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
