"""Plants: the analytic 6-DOF model of the paper and JSBSim, behind one interface, found by name in the
plant-kind table :data:`PLANT_KINDS` (the scenario's ``plant``, ``flightsim run --plant``).

A plant kind is a :class:`PlantKind`: how to build one UAV's plant from the loop's keywords (every kind
is given the same ones, :func:`make_plant`) and what it can fly (turbulence, split surfaces, an
aircraft's own JSBSim model). The scenario checks, the assembly, the CLI and the API ask the table; a
user's package adds a kind under the entry-point group ``flightsim.plants``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from flightsim.plants.base import Command, Disturbance, InitialCondition, Plant, State
from flightsim.registry import Registry

__all__ = [
    "PLANT_KINDS",
    "Command",
    "Disturbance",
    "InitialCondition",
    "Plant",
    "PlantKind",
    "State",
    "make_plant",
    "plant_kind",
]


@dataclass(frozen=True)
class PlantKind:
    """One plant kind. ``build(**keywords) -> Plant`` makes one UAV's plant from the loop's keywords
    (:func:`make_plant`; a kind takes those it uses and refuses unknown ones); ``doc`` one line.
    What it flies: ``turbulence`` (the scenario's ``environment.turbulence`` Dryden model),
    ``split_surfaces`` (``split_surface_faults`` of an aircraft with split surfaces),
    ``interfaced_models`` (an aircraft's own JSBSim model through its ``interface.yaml``, which flightsim
    does not generate: no plant uncertainty there), ``needs_airframe_yaml`` (an aircraft without an
    ``airframe.yaml`` flies the nominal aircraft instead)."""

    build: Callable[..., Plant]
    doc: str
    turbulence: bool = False
    split_surfaces: bool = False
    interfaced_models: bool = False
    needs_airframe_yaml: bool = False


def _plant_kind_problem(obj: object) -> str | None:
    return None if isinstance(obj, PlantKind) else f"{obj!r} is not a flightsim.plants.PlantKind"


#: The plant kinds: name -> :class:`PlantKind`, in registration order (the shipped ones below).
PLANT_KINDS: Registry[PlantKind] = Registry("plant", "flightsim.plants", _plant_kind_problem)


def plant_kind(name: str) -> PlantKind:
    """The kind registered as ``name`` (KeyError names the known ones)."""
    return PLANT_KINDS.get(name)


def make_plant(kind: str, **kwargs) -> Plant:
    """Create a plant by name (a kind of :data:`PLANT_KINDS`: ``analytic``, ``jsbsim``, ...)."""
    if kind not in PLANT_KINDS:
        raise ValueError(f"unknown plant {kind!r}; expected {' or '.join(map(repr, PLANT_KINDS.names()))}")
    return PLANT_KINDS.get(kind).build(**kwargs)


def _jsbsim(**kwargs) -> Plant:
    from flightsim.aircraft_interface import interface_of

    af = kwargs.get("airframe")
    iface = interface_of(af.path) if af is not None else None
    if iface is not None:  # a model flightsim did not generate: driven through its interface file
        from flightsim.plants.jsbsim_external import InterfacedJSBSimPlant

        return InterfacedJSBSimPlant(interface=iface, **kwargs)
    from flightsim.plants.jsbsim_plant import JSBSimPlant

    return JSBSimPlant(**kwargs)


def _analytic(**kwargs) -> Plant:
    from flightsim.plants.analytic import AnalyticPlant

    return AnalyticPlant(**kwargs)


# (the modules are imported when a plant is built, so that naming the kinds loads neither JSBSim nor numpy)
PLANT_KINDS.register(
    "jsbsim",
    PlantKind(
        _jsbsim,
        "JSBSim: the generated model of an airframe.yaml, or an aircraft's own model through its interface.yaml",
        turbulence=True,
        split_surfaces=True,
        interfaced_models=True,
    ),
)
PLANT_KINDS.register(
    "analytic",
    PlantKind(_analytic, "the paper's analytic 6-DOF model of an airframe.yaml", needs_airframe_yaml=True),
)
