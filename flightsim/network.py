"""The communication network between UAVs.

Each tick every UAV broadcasts a :class:`~flightsim.control.Message`; the network delivers it to
the sender's graph neighbours. The default network delivers each message on the next tick; a
receiver always holds the last message received from each neighbour.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol

from flightsim.control import Message


class Network(Protocol):
    def send(self, tick: int, msg: Message) -> None:
        """UAV ``msg.sender`` broadcasts ``msg`` during tick ``tick``."""
        ...

    def inbox(self, tick: int, receiver: int) -> Mapping[int, Message]:
        """Last message received by ``receiver`` from each neighbour, as of the start of ``tick``."""
        ...

    def ages(self, tick: int, receiver: int) -> dict[int, int]:
        """Age in ticks of the held message from each neighbour."""
        ...


class NextTickNetwork:
    """Ideal links: a message sent in tick k is received at the start of tick k + 1.

    ``neighbours[i]`` lists the ids j with a_ij > 0 (1-based ids).
    """

    def __init__(self, neighbours: Mapping[int, list[int]]) -> None:
        self.neighbours = {i: list(js) for i, js in neighbours.items()}
        self._sent: dict[int, tuple[int, Message]] = {}
        self._held: dict[int, dict[int, tuple[int, Message]]] = {i: {} for i in self.neighbours}

    def send(self, tick: int, msg: Message) -> None:
        self._sent[msg.sender] = (tick, msg)

    def _deliver(self, tick: int, receiver: int) -> None:
        held = self._held[receiver]
        for j in self.neighbours[receiver]:
            s = self._sent.get(j)
            if s is not None and s[0] < tick:
                held[j] = s

    def inbox(self, tick: int, receiver: int) -> Mapping[int, Message]:
        self._deliver(tick, receiver)
        return {j: m for j, (_, m) in self._held[receiver].items()}

    def ages(self, tick: int, receiver: int) -> dict[int, int]:
        return {j: tick - k for j, (k, _) in self._held[receiver].items()}
