"""Exceptions of flightsim. Each subclasses a built-in type so callers can catch broadly."""


class FlightsimError(Exception):
    """Base class of all errors raised on purpose by flightsim."""


class ScenarioError(FlightsimError, ValueError):
    """A scenario (or airframe) file is invalid. The message names file, field path and expectation."""


class AircraftError(FlightsimError, ValueError):
    """An aircraft could not be found or loaded."""


class ConstraintViolation(FlightsimError, ArithmeticError):
    """A state reached a constraint boundary where a scaling function is undefined."""
