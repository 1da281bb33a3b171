"""External disturbances d_v and d_w of (2) and (4), per UAV a sum of windowed terms.

Each scenario entry ``disturbances[k]`` is one term on its window (start_s, end_s]; its ``kind`` (default
``expression``: ``dv_mps2`` and ``dw_radps2``, numbers or restricted expressions of t) is an entry of the
disturbance-kind table :data:`DISTURBANCE_KINDS`, which gives the term's function of t, its scenario
checks and its ``/events`` text. A kind other than ``expression`` takes its parameters in ``params``
(checked against its ``Params`` model).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from typing import Any, ClassVar, Protocol

from pydantic import BaseModel, ConfigDict

from flightsim.expressions import ExpressionError, first_failure, parse_expression, parse_expressions
from flightsim.plants.base import ZERO_DISTURBANCE, Disturbance
from flightsim.registry import Registry
from flightsim.yaml_input import clip

#: ``f(t) -> (dv_x, dv_y, dv_z, dw_x, dw_y, dw_z)``: one term of a UAV's disturbance (m/s^2, rad/s^2, body).
Term = Callable[[float], tuple[float, ...]]


class NoParams(BaseModel):
    """A kind without parameters of its own (``params`` must be empty)."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class DisturbanceKind:
    """One disturbance kind (module docstring), registered in :data:`DISTURBANCE_KINDS`
    (``@register_disturbance_kind("name")``, or a user's package under the entry-point group
    ``flightsim.disturbance_kinds``). ``Params``: the pydantic model of its ``params`` (validated when
    the scenario is loaded); ``doc``: one line. ``spec`` below is the scenario's entry
    (flightsim.scenario.DisturbanceSpec) and ``params`` its validated ``Params``."""

    name: ClassVar[str] = ""
    doc: ClassVar[str] = ""
    Params: ClassVar[type[BaseModel]] = NoParams

    @classmethod
    def term(cls, spec: Any, params: BaseModel) -> Term:
        """The term's function of t (s), in force on the entry's window."""
        raise NotImplementedError

    @classmethod
    def problems(cls, spec: Any, params: BaseModel, times: Callable[[float, float], Sequence[float]],
                 t1: float) -> list[tuple[str, str]]:  # fmt: skip
        """What is wrong with the entry beyond its schema, as (field below the entry, message) pairs;
        ``times(t0, t1)`` gives the instants to sample a function of t at over the window [start_s, t1]."""
        return []

    @classmethod
    def describe(cls, spec: Any, params: BaseModel) -> str:
        """The ``/events`` text of the entry's onset (after "uav{i} disturbance begins: ")."""
        return cls.name


def _kind_problem(obj: object) -> str | None:
    if not (isinstance(obj, type) and issubclass(obj, DisturbanceKind)):
        return f"{getattr(obj, '__qualname__', obj)!r} is not a flightsim.disturbances.DisturbanceKind subclass"
    return None


#: The disturbance kinds: name -> :class:`DisturbanceKind` subclass (``expression`` ships).
DISTURBANCE_KINDS: Registry[type[DisturbanceKind]] = Registry(
    "disturbance kind", "flightsim.disturbance_kinds", _kind_problem
)


def register_disturbance_kind(name: str):
    """Class decorator: register a :class:`DisturbanceKind` subclass as ``name`` (sets its ``name``)."""

    def deco(cls: type[DisturbanceKind]) -> type[DisturbanceKind]:
        cls.name = name
        return DISTURBANCE_KINDS.register(name, cls)

    return deco


@register_disturbance_kind("expression")
class ExpressionDisturbance(DisturbanceKind):
    """``dv_mps2`` and ``dw_radps2``: three components each, a number or a restricted expression of t
    (flightsim.expressions), compiled into one function."""

    doc = "d_v (m/s^2) and d_w (rad/s^2), body axes: numbers or restricted expressions of t"

    @classmethod
    def term(cls, spec: Any, params: BaseModel) -> Term:
        return parse_expressions([*spec.dv_mps2, *spec.dw_radps2], restricted=True)  # (dv, dw) in one call

    @classmethod
    def problems(cls, spec: Any, params: BaseModel, times: Callable[[float, float], Sequence[float]],
                 t1: float) -> list[tuple[str, str]]:  # fmt: skip
        out = []
        for fld in ("dv_mps2", "dw_radps2"):
            for j, ex in enumerate(getattr(spec, fld)):
                why = _expression_problem(ex, spec.start_s, t1, times)
                if why is not None:
                    out.append((f"{fld}[{j}]", why))
        return out

    @classmethod
    def describe(cls, spec: Any, params: BaseModel) -> str:
        return f"d_v = {list(spec.dv_mps2)} m/s^2, d_w = {list(spec.dw_radps2)} rad/s^2"


@functools.lru_cache(maxsize=4096)  # (a dense file repeats its terms: each compiled and sampled once)
def _expression_problem(ex: float | str, t0: float, t1: float, times: Callable[[float, float], Sequence[float]]
                        ) -> str | None:  # fmt: skip
    """What is wrong with one disturbance term on its window [t0, t1] (s): outside the restricted
    set, or not finite at a sampled time; None when it is fine."""
    if isinstance(ex, float):
        return None if math.isfinite(ex) else f"expected a finite number, got {ex!r}"
    try:
        f = parse_expression(ex, restricted=True)
    except ExpressionError as e:
        return str(e)
    fail = first_failure(f, times(t0, max(t1, t0)))
    if fail is None:
        return None
    return (f"{clip(repr(ex))} is not finite at t = {fail[0]:g} s ({fail[1]}); expected a disturbance finite over "
            f"its window [{t0:g}, {t1:g}] s")  # fmt: skip


class DisturbanceModel(Protocol):
    def sample(self, t: float) -> Disturbance:
        """d_v (m/s^2, body) and d_w (rad/s^2, body) at time t (s)."""
        ...


class NoDisturbance:
    """Do-nothing default."""

    def sample(self, t: float) -> Disturbance:
        return ZERO_DISTURBANCE


class WindowedDisturbance:
    """A sum of terms, each (start_s, end_s, f) with ``f(t) = (dv_x, dv_y, dv_z, dw_x, dw_y, dw_z)``
    (one compiled function per term, flightsim.expressions.parse_expressions), active on (start, end].
    Each component is 0.0 plus the active terms' values, added in term order."""

    def __init__(self, terms: list[tuple[float, float, Callable[[float], tuple[float, ...]]]]) -> None:
        self.terms = terms
        self._single = terms[0] if len(terms) == 1 else None

    def sample(self, t: float) -> Disturbance:
        single = self._single
        if single is not None:  # the common case, written out
            t0, t1, f = single
            if not t0 < t <= t1:
                return ZERO_DISTURBANCE
            a0, a1, a2, a3, a4, a5 = f(t)
            return Disturbance((0.0 + a0, 0.0 + a1, 0.0 + a2), (0.0 + a3, 0.0 + a4, 0.0 + a5))
        acc = None
        for t0, t1, f in self.terms:
            if t0 < t <= t1:
                acc = [0.0 + x for x in f(t)] if acc is None else [a + x for a, x in zip(acc, f(t))]
        if acc is None:
            return ZERO_DISTURBANCE
        return Disturbance((acc[0], acc[1], acc[2]), (acc[3], acc[4], acc[5]))
