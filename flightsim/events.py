"""The ``/events`` topic: one foxglove.Log entry per fault onset or end, disturbance window start or
end, link down or up, and one at the end of the run with its end reason.

An entry is stamped at the first tick at which the change is in effect: windows are (start, end],
so a change scheduled at T shows from the first tick k with k dt > T. ``timestamp`` is the run's log
epoch (``log.start_time_utc``) plus that sim time, as every other topic's log time; ``name`` is the
scenario field that caused it (``faults[0]``), ``file`` the scenario file and ``line`` the line of
that entry in it (0 when unknown).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import yaml

from flightsim.disturbances import DISTURBANCE_KINDS
from flightsim.faults import fault_kind
from flightsim.log.clock import log_time_ns, stamp
from flightsim.scenario import Fault, Scenario

#: foxglove.Log levels.
DEBUG, INFO, WARNING, ERROR, FATAL = 1, 2, 3, 4, 5

TOPIC = "/events"
# The payload's JSON schema is the official foxglove.Log, vendored in flightsim/log/schemas/
# (flightsim.log.contract.foxglove_schema): the MCAP channel carries that one.


def log_entry(t0_ns: int, t: float, level: int, message: str, name: str, file: str = "", line: int = 0) -> dict:
    """A foxglove.Log payload at sim time ``t`` (s) for a log epoch ``t0_ns`` (ns since 1970)."""
    return {
        "timestamp": stamp(log_time_ns(t0_ns, t)),
        "level": level,
        "message": message,
        "name": name,
        "file": file,
        "line": line,
    }


@dataclass(frozen=True, slots=True)
class Event:
    """A scheduled change: from ``tick`` on (the first tick with tick dt > the scheduled time)."""

    tick: int
    level: int
    message: str
    name: str
    line: int = 0


def first_tick_after(T: float, dt: float) -> int:
    """The smallest k with k * dt > T (the same comparison as the windows' ``start < t``)."""
    k = max(int(math.floor(T / dt)), 0)
    while k * dt <= T:
        k += 1
    while k > 0 and (k - 1) * dt > T:
        k -= 1
    return k


def entry_lines(text: str) -> dict[str, int]:
    """1-based line of each list entry under ``faults``, ``disturbances`` and ``network.links``
    (keys ``faults[0]``, ``network.links[1]``...) in the scenario text; empty when it has none."""
    out: dict[str, int] = {}
    try:
        root = yaml.compose(text) if text else None
    except yaml.YAMLError:
        return out

    def mapping(node: object) -> dict[str, yaml.Node]:
        if not isinstance(node, yaml.MappingNode):
            return {}
        return {k.value: v for k, v in node.value if isinstance(k, yaml.ScalarNode)}

    top = mapping(root)
    seqs = {"faults": top.get("faults"), "disturbances": top.get("disturbances")}
    seqs["network.links"] = mapping(top.get("network")).get("links")
    for key, seq in seqs.items():
        if isinstance(seq, yaml.SequenceNode):
            for k, item in enumerate(seq.value):
                out[f"{key}[{k}]"] = item.start_mark.line + 1
    return out


def _window(start: float, end: float | None) -> str:
    return f"({start:g}, {'end' if end is None else format(end, 'g')}] s"


def _fault_text(f: Fault) -> str:
    """What a fault does, in its ``/events`` entry: its kind's text (flightsim.faults.FaultKind.describe),
    where it acts and its ramp."""
    what = fault_kind(f.kind).describe(f, "deg" if f.channel != "thrust" else "N")
    ramp = f", ramp {f.ramp_s:g} s" if f.ramp_s > 0 else ""
    return f"{what} at the {f.at}{ramp}"


def scheduled_events(sc: Scenario, dt: float, lines: dict[str, int] | None = None) -> list[Event]:
    """Every fault, disturbance and link change of the scenario, sorted by tick (then scenario order)."""
    lines = lines or {}
    ev: list[tuple[int, int, Event]] = []

    def add(T: float, level: int, msg: str, name: str) -> None:
        k = first_tick_after(T, dt)
        ev.append((k, len(ev), Event(k, level, msg, name, lines.get(name, 0))))

    for k, f in enumerate(sc.faults):
        name, win = f"faults[{k}]", _window(f.start_s, f.end_s)
        add(f.start_s, WARNING, f"uav{f.uav} {f.channel} fault begins: {_fault_text(f)}, on {win}", name)
        if f.end_s is not None:
            add(f.end_s, INFO, f"uav{f.uav} {f.channel} fault ends ({f.kind}, on {win})", name)
    for k, d in enumerate(sc.disturbances):
        name, win = f"disturbances[{k}]", _window(d.start_s, d.end_s)
        what = DISTURBANCE_KINDS.get(d.kind).describe(d, d.kind_params())  # (flightsim.disturbances)
        add(d.start_s, INFO, f"uav{d.uav} disturbance begins: {what}, on {win}", name)
        if d.end_s is not None:
            add(d.end_s, INFO, f"uav{d.uav} disturbance ends (on {win})", name)
    for k, lk in enumerate(sc.network.links):
        name = f"network.links[{k}]"
        i, j = lk.between
        arrow = "->" if lk.one_way else "<->"
        for w in lk.down:
            win = _window(w.start_s, w.end_s)
            add(w.start_s, WARNING, f"link uav{i} {arrow} uav{j} down (messages sent on {win} are lost)", name)
            if w.end_s is not None:
                add(w.end_s, INFO, f"link uav{i} {arrow} uav{j} up (after the window {win})", name)
    ev.sort(key=lambda x: (x[0], x[1]))
    return [e for _, _, e in ev]
