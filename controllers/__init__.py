"""Control laws, found by name from a scenario (``controller.name``): the package
``flightsim.controllers`` (the repository's ``controllers/``, installed inside ``flightsim``).

A controller is a subclass of :class:`flightsim.control.Controller` registered under a name in the
controller table :data:`CONTROLLERS` (a flightsim.registry.Registry, as every extension point's). On
first lookup every module of this package whose name does not start with ``_`` is imported (each
registers its classes with :func:`register`), then every entry point of the group
``flightsim.controllers`` is loaded: this is how a user's own package adds a controller, without writing
into the installed tree (docs/adding-a-controller.md; the template ``_template.py`` is not registered).
In the user's ``pyproject.toml``::

    [project.entry-points."flightsim.controllers"]
    my-law = "mypkg.laws:MyLaw"

The entry point names either a Controller subclass, registered under the entry point's name
(``my-law``) unless it registered itself, or a module whose import calls :func:`register`.
"""

from __future__ import annotations

import importlib
import pkgutil

from flightsim.control import Controller
from flightsim.registry import Registry


def _import_modules() -> None:
    """Import this package's modules (not the ``_`` ones): each registers its laws."""
    for mod in pkgutil.iter_modules(__path__):
        if not mod.name.startswith("_"):
            importlib.import_module(f"{__name__}.{mod.name}")


def _problem(obj: object) -> str | None:
    if isinstance(obj, type) and issubclass(obj, Controller):
        return None
    return f"{getattr(obj, '__qualname__', obj)} is not a flightsim.control.Controller subclass"


def _named(name: str, cls: type[Controller]) -> None:
    cls.name = name


#: The controllers: name -> :class:`flightsim.control.Controller` subclass.
CONTROLLERS: Registry[type[Controller]] = Registry(
    "controller", "flightsim.controllers", _problem, discover=_import_modules, named=_named
)


def register(name: str):
    """Class decorator registering a controller under ``name`` (sets its ``name``)."""
    return CONTROLLERS.register(name)


def available() -> list[str]:
    """Names of all registered controllers, sorted."""
    return sorted(CONTROLLERS.names())


def get(name: str) -> type[Controller]:
    """The controller class registered as ``name``; KeyError lists the known names."""
    if name not in CONTROLLERS:
        raise KeyError(f"unknown controller {name!r}; known: {', '.join(available())}")
    return CONTROLLERS.get(name)
