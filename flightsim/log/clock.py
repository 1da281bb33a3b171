"""The log's clock, in one place: a run's log epoch is the scenario's ``log.start_time_utc``; the
log time of sim time ``t`` (s) is ``epoch + round(t * 1e9)`` ns since the Unix epoch (UTC). Every
writer and reader of a log stamps and reads times through these functions (the sinks' per-record
paths write the same expression inline, marked ``log_time_ns``)."""

from __future__ import annotations

from datetime import datetime

NS_PER_S = 1_000_000_000


def epoch_ns(start_time_utc: str) -> int:
    """Parse an ISO-8601 UTC time (``2000-01-01T12:00:00Z``) to ns since the Unix epoch (whole s)."""
    dt = datetime.fromisoformat(start_time_utc.replace("Z", "+00:00"))
    if dt.tzinfo is None:
        raise ValueError(f"start time {start_time_utc!r} needs a time zone (e.g. a trailing Z)")
    return int(round(dt.timestamp())) * NS_PER_S


def log_time_ns(t0_ns: int, t: float) -> int:
    """Log time (ns since the Unix epoch) of sim time ``t`` (s) for the epoch ``t0_ns`` (ns)."""
    return t0_ns + int(round(t * 1e9))


def sim_time_s(t0_ns: int, log_time: int) -> float:
    """Sim time (s) of a log time (ns since the Unix epoch) for the epoch ``t0_ns`` (ns)."""
    return (log_time - t0_ns) / 1e9


def stamp(ns: int) -> dict[str, int]:
    """A Foxglove time ``{"sec", "nsec"}`` from ns since the Unix epoch."""
    return {"sec": ns // NS_PER_S, "nsec": ns % NS_PER_S}
