"""Plants: the analytic 6-DOF model of the paper and JSBSim, behind one interface."""

from flightsim.plants.base import Command, Disturbance, InitialCondition, Plant, State

__all__ = ["Command", "Disturbance", "InitialCondition", "Plant", "State", "make_plant"]


def make_plant(kind: str, **kwargs) -> Plant:
    """Create a plant by name: ``analytic`` or ``jsbsim``."""
    if kind == "analytic":
        from flightsim.plants.analytic import AnalyticPlant

        return AnalyticPlant(**kwargs)
    if kind == "jsbsim":
        from flightsim.aircraft_interface import interface_of

        af = kwargs.get("airframe")
        iface = interface_of(af.path) if af is not None else None
        if iface is not None:  # a model flightsim did not generate: driven through its interface file
            from flightsim.plants.jsbsim_external import InterfacedJSBSimPlant

            return InterfacedJSBSimPlant(interface=iface, **kwargs)
        from flightsim.plants.jsbsim_plant import JSBSimPlant

        return JSBSimPlant(**kwargs)
    raise ValueError(f"unknown plant {kind!r}; expected 'analytic' or 'jsbsim'")
