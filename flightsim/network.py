"""The communication network between UAVs.

Each tick every UAV broadcasts a :class:`~flightsim.control.Message`; the network delivers it to
the sender's graph neighbours. A receiver always holds the last message received from each
neighbour (what its controller uses), and its age is logged (``/uav{i}/network``).

Per directed link (sender j -> receiver i) the scenario can set (``network.links``):

- a delay of d ticks: a message sent during tick k is received at the start of tick k + d
  (d = 1 is the ideal network's next tick; the loop reads every inbox before any UAV sends, so a
  delay below one tick does not exist here);
- a loss probability p: each message is lost with probability p, drawn from the link's own
  generator, ``numpy.random.default_rng([seed, 7919, j, i])``: one draw per message sent, whether
  or not the link is down, so the same seed loses the same messages on a link whatever the other
  links, windows or delays are;
- down windows (start_s, end_s]: a message sent at a time t inside one is lost (a message already
  on its way still arrives).

With no link faults every message arrives after one tick, exactly as with
:class:`NextTickNetwork`.

Those three are the link's own fields. An effect of a user's package on a link's messages (a burst-loss
model, ...) is an entry of the link-effect table :data:`LINK_EFFECTS` (none ships), named in the
scenario's ``network.links[k].effects`` with its ``params``: a :class:`LinkEffect` per directed link,
asked per message sent on the link whether it is lost (after the link's own loss draw and down
windows, every effect each time, so that each effect's draws do not depend on the others), with its own
generator ``numpy.random.default_rng([seed, 7919, j, i, crc32(name)])``.
"""

from __future__ import annotations

import zlib
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

import numpy as np
from pydantic import BaseModel, ConfigDict

from flightsim.registry import Registry

if TYPE_CHECKING:  # (the message type only: flightsim.control loads the trim's scipy, which the scenario's
    # check of the link effects does not need)
    from flightsim.control import Message

#: A constant mixed into every link's seed (keeps the link streams apart from other seeded draws).
LINK_SEED_TAG = 7919
#: Loss draws are taken from the generator in blocks of this size (the stream is the same).
_BLOCK = 4096


class Network(Protocol):
    def send(self, tick: int, msg: Message) -> None:
        """UAV ``msg.sender`` broadcasts ``msg`` during tick ``tick``."""
        ...

    def inbox(self, tick: int, receiver: int) -> Mapping[int, Message]:
        """Last message received by ``receiver`` from each neighbour, as of the start of ``tick``."""
        ...

    def ages(self, tick: int, receiver: int) -> dict[int, int]:
        """Age in ticks of the held message from each neighbour (neighbours not heard yet are absent)."""
        ...

    def record(self, tick: int, receiver: int) -> dict[str, float | None]:
        """The ``/uav{i}/network`` fields of ``receiver`` at ``tick`` (see LinkNetwork.record)."""
        ...


class NoParams(BaseModel):
    """An effect without parameters of its own (``params`` must be empty)."""

    model_config = ConfigDict(extra="forbid", strict=True, frozen=True)


class LinkEffect:
    """One effect of a user's on the messages of one directed link (module docstring), registered in
    :data:`LINK_EFFECTS` (``@register_link_effect("name")``, or a user's package under the entry-point
    group ``flightsim.link_effects``). One instance per directed link of a run, made with its validated
    ``params`` (the pydantic model ``Params``), its own seeded generator ``rng`` and the tick ``dt`` (s).
    ``doc``: one line."""

    name: ClassVar[str] = ""
    doc: ClassVar[str] = ""
    Params: ClassVar[type[BaseModel]] = NoParams

    def __init__(self, params: Any, rng: np.random.Generator, dt: float) -> None:
        self.params, self.rng, self.dt = params, rng, dt

    def lose(self, t: float) -> bool:
        """Whether the message sent at t (s) is lost; called once per message sent on the link."""
        return False

    def is_up(self, t: float) -> bool:
        """Whether the link carries messages sent at t (s) (``/uav{i}/network`` ``link_from_{j}_up``)."""
        return True


def _effect_problem(obj: object) -> str | None:
    if not (isinstance(obj, type) and issubclass(obj, LinkEffect)):
        return f"{getattr(obj, '__qualname__', obj)!r} is not a flightsim.network.LinkEffect subclass"
    return None


#: The link effects of users' packages: name -> :class:`LinkEffect` subclass (none ships).
LINK_EFFECTS: Registry[type[LinkEffect]] = Registry("link effect", "flightsim.link_effects", _effect_problem)


def register_link_effect(name: str):
    """Class decorator: register a :class:`LinkEffect` subclass as ``name`` (sets its ``name``)."""

    def deco(cls: type[LinkEffect]) -> type[LinkEffect]:
        cls.name = name
        return LINK_EFFECTS.register(name, cls)

    return deco


def effect_seed_tag(name: str) -> int:
    """The number that keeps an effect's generator apart from the link's loss draws and other effects'."""
    return zlib.crc32(name.encode())


@dataclass
class LinkSpec:
    """Faults of one directed link: delay (ticks, >= 1), loss probability, down windows (s, (start, end]),
    and a user's effects (``effects``: (kind, validated params) pairs of :data:`LINK_EFFECTS`)."""

    delay_ticks: int = 1
    loss_probability: float = 0.0
    down: Sequence[tuple[float, float]] = ()
    effects: Sequence[tuple[type[LinkEffect], Any]] = ()

    def is_down(self, t: float) -> bool:
        return any(a < t <= b for a, b in self.down)


@dataclass
class _Link:
    spec: LinkSpec
    rng: np.random.Generator | None
    queue: deque = field(default_factory=deque)  # (deliver tick, sent tick, message)
    draws: np.ndarray | None = None
    pos: int = 0
    lost: int = 0
    effects: tuple[LinkEffect, ...] = ()
    ideal: bool = field(init=False, default=False)  # delay 1, no loss, no down window, no effect

    def __post_init__(self) -> None:
        s = self.spec
        self.ideal = self.rng is None and not s.down and s.delay_ticks == 1 and not self.effects

    def lose(self, t: float) -> bool:
        lost = False
        if self.rng is not None:  # one draw per message, always (module docstring)
            if self.draws is None or self.pos == len(self.draws):
                self.draws = self.rng.random(_BLOCK)
                self.pos = 0
            lost = bool(self.draws[self.pos] < self.spec.loss_probability)
            self.pos += 1
        if self.spec.down and self.spec.is_down(t):
            lost = True
        for e in self.effects:  # every effect each time (module docstring)
            if e.lose(t):
                lost = True
        if lost:
            self.lost += 1
        return lost


class LinkNetwork:
    """Links with delay, seeded loss and down windows (module docstring).

    ``neighbours[i]`` lists the ids j with a_ij > 0 (1-based ids); ``links[(j, i)]`` the faults of
    the link from j to i (absent: ideal); ``seed`` the scenario seed; ``dt`` the tick (s).
    """

    def __init__(
        self,
        neighbours: Mapping[int, list[int]],
        links: Mapping[tuple[int, int], LinkSpec] | None = None,
        seed: int = 0,
        dt: float = 0.002,
    ) -> None:
        self.neighbours = {i: list(js) for i, js in neighbours.items()}
        self.dt = dt
        links = dict(links or {})
        for j, i in links:
            if j not in self.neighbours.get(i, ()):
                raise ValueError(f"link {j} -> {i} is not an edge of the graph")
        self._out: dict[int, list[tuple[int, _Link]]] = {}
        self._links: dict[tuple[int, int], _Link] = {}
        for i, js in self.neighbours.items():
            for j in js:
                spec = links.get((j, i), LinkSpec())
                rng = np.random.default_rng([seed, LINK_SEED_TAG, j, i]) if spec.loss_probability > 0 else None
                effects = tuple(
                    kind(params, np.random.default_rng([seed, LINK_SEED_TAG, j, i, effect_seed_tag(kind.name)]), dt)
                    for kind, params in spec.effects
                )
                lk = _Link(spec, rng, effects=effects)
                self._links[(j, i)] = lk
                self._out.setdefault(j, []).append((i, lk))
        self._held: dict[int, dict[int, tuple[int, Message]]] = {i: {} for i in self.neighbours}
        # per receiver: the same messages without their send tick (what inbox copies)
        self._msgs: dict[int, dict[int, Message]] = {i: {} for i in self.neighbours}
        # per receiver, what inbox needs in one look-up: held, msgs and its incoming links' queues in
        # neighbour order; and what record needs: per neighbour its field names and its link
        self._rx = {
            i: (self._held[i], self._msgs[i], tuple((j, self._links[(j, i)].queue) for j in js))
            for i, js in self.neighbours.items()
        }
        self._record_keys = {
            i: [(j, f"age_from_{j}_ticks", f"age_from_{j}_s", f"link_from_{j}_up", f"lost_from_{j}", self._links[j, i])
                for j in js]
            for i, js in self.neighbours.items()
        }  # fmt: skip
        # per sender: the appends of its ideal links' queues (no loss draw, no down window: lose()
        # would say False) and its other links. Each link has its own queue and generator, so
        # handling the ideal ones first changes nothing.
        self._tx: dict[int, tuple[tuple, tuple]] = {
            j: (tuple(lk.queue.append for _, lk in out if lk.ideal), tuple(lk for _, lk in out if not lk.ideal))
            for j, out in self._out.items()
        }

    def send(self, tick: int, msg: Message) -> None:
        tx = self._tx.get(msg.sender)
        if tx is None:
            return
        ideal, other = tx
        if ideal:
            item = (tick + 1, tick, msg)
            for append in ideal:
                append(item)
        if other:
            t = tick * self.dt
            for lk in other:
                if not lk.lose(t):
                    lk.queue.append((tick + lk.spec.delay_ticks, tick, msg))

    def inbox(self, tick: int, receiver: int) -> Mapping[int, Message]:
        held, msgs, incoming = self._rx[receiver]
        for j, q in incoming:  # deliver what is due by tick (a queue is in deliver-tick order)
            while q and q[0][0] <= tick:
                _, sent, m = q.popleft()
                held[j] = (sent, m)
                msgs[j] = m
        return msgs.copy()  # a copy: the caller's mapping does not change later

    def ages(self, tick: int, receiver: int) -> dict[int, int]:
        return {j: tick - k for j, (k, _) in self._held[receiver].items()}

    def lost(self, sender: int, receiver: int) -> int:
        """Messages lost so far on the link from ``sender`` to ``receiver``."""
        return self._links[(sender, receiver)].lost

    def is_up(self, sender: int, receiver: int, t: float) -> bool:
        """Whether the link from ``sender`` to ``receiver`` carries messages sent at t (s)."""
        lk = self._links[(sender, receiver)]
        return not lk.spec.is_down(t) and all(e.is_up(t) for e in lk.effects)

    def record(self, tick: int, receiver: int) -> dict[str, float]:
        """The ``/uav{i}/network`` fields (without t) of ``receiver`` at ``tick``: per neighbour j
        ``age_from_{j}_ticks``, ``age_from_{j}_s`` (both left out before the first message,
        flightsim.log.contract), ``link_from_{j}_up`` (1/0) and ``lost_from_{j}`` (messages lost so far)."""
        held = self._held[receiver]
        out: dict[str, float] = {}
        t = tick * self.dt
        for j, k_ticks, k_s, k_up, k_lost, lk in self._record_keys[receiver]:
            h = held.get(j)
            if h is not None:
                age = tick - h[0]
                out[k_ticks] = age
                out[k_s] = age * self.dt
            down = lk.spec.is_down(t) or (lk.effects and not all(e.is_up(t) for e in lk.effects))
            out[k_up] = 0.0 if down else 1.0  # is_up
            out[k_lost] = lk.lost
        return out


class NextTickNetwork(LinkNetwork):
    """Ideal links: a message sent in tick k is received at the start of tick k + 1."""

    def __init__(self, neighbours: Mapping[int, list[int]], dt: float = 0.002) -> None:
        super().__init__(neighbours, None, 0, dt)
