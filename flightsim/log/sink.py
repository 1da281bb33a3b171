"""Log sinks: where the loop writes records. One interface, several implementations."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections import defaultdict
from collections.abc import Callable, Sequence


class LogSink(ABC):
    """A destination for run records.

    ``write(topic, t, record)`` stores one record (a flat mapping of JSON-able values) stamped with
    simulation time ``t`` (s); calls come in non-decreasing t. ``metadata`` stores a named string map;
    ``attach`` a named file; ``close`` finishes the log so it can be read even after an error.

    The hooks, each with a default a sink may replace:

    - ``write_row(topic, t, fields, values)``: the same record as ``write(topic, t, dict(zip(fields,
      values)))`` for records of floats with a fixed set of fields (the loop's per-tick topics:
      state, reference, command, applied, margins, actuator, and a controller's telemetry when it
      gives a row), as a tuple of names (the same for every row of a topic) and a sequence of floats.
      Default: builds the dict. :class:`McapSink` packs the floats and leaves the JSON to its writer.
    - ``row_writer_for(topic)``: a writer for the rows of that topic only, called like
      ``write_row``. Default: ``write_row``. (A wrapper that adds nothing to a topic hands out its
      inner sink's writer, so the loop's per-tick rows skip a call.)
    - ``derived_writer(topic, factory, args)``: a function ``emit(t)`` that makes ``topic``'s record
      from the last state row in the writer (the Foxglove tf and fix over an :class:`McapSink`), or
      None when the sink cannot (the default): then the record comes through ``write``.

    - ``t0_ns``: the log epoch (ns since the Unix epoch) of a sink that stamps log times itself,
      else None (the default). A wrapper derives records through ``derived_writer`` only when its
      own epoch is the inner sink's.

    The loop asks for writers through :func:`row_writer`.
    """

    t0_ns: int | None = None

    @abstractmethod
    def write(self, topic: str, t: float, record: dict) -> None: ...

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        self.write(topic, t, dict(zip(fields, values, strict=True)))

    def row_writer_for(self, topic: str) -> RowWriter:
        return self.write_row

    def derived_writer(self, topic: str, factory: str, args: tuple) -> Callable[[float], None] | None:
        return None

    @abstractmethod
    def metadata(self, name: str, data: dict[str, str]) -> None: ...

    @abstractmethod
    def attach(self, name: str, data: bytes, media_type: str) -> None: ...

    @abstractmethod
    def close(self) -> None: ...


RowWriter = Callable[[str, float, tuple[str, ...], Sequence[float]], None]


def row_writer(sink: LogSink, topic: str | None = None) -> RowWriter:
    """The writer of ``sink``'s rows: ``sink.row_writer_for(topic)`` for one topic's rows (a wrapper
    that adds nothing to a topic hands out its inner sink's writer, so the loop's per-tick rows skip
    a call), ``sink.write_row`` without a topic; both called like ``write_row``."""
    return sink.row_writer_for(topic) if topic is not None else sink.write_row


class NullSink(LogSink):
    """Discards everything (benchmarks of the bare loop)."""

    def write(self, topic: str, t: float, record: dict) -> None:
        pass

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        pass

    def metadata(self, name: str, data: dict[str, str]) -> None:
        pass

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        pass

    def close(self) -> None:
        pass


class MemorySink(LogSink):
    """Keeps every record in memory (tests): ``records[topic]`` is a list of (t, record)."""

    def __init__(self) -> None:
        self.records: dict[str, list[tuple[float, dict]]] = defaultdict(list)
        self.meta: dict[str, dict[str, str]] = {}
        self.attachments: dict[str, bytes] = {}
        self.closed = False

    def write(self, topic: str, t: float, record: dict) -> None:
        self.records[topic].append((t, dict(record)))

    def metadata(self, name: str, data: dict[str, str]) -> None:
        self.meta[name] = dict(data)

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        self.attachments[name] = data

    def close(self) -> None:
        self.closed = True

    def series(self, topic: str, field: str) -> list[float]:
        return [r[field] for _, r in self.records[topic]]


class TeeSink(LogSink):
    """Writes every record to each of ``sinks`` in turn (e.g. an MCAP file and an in-memory
    :class:`flightsim.log.reader.RunLogSink`); ``close`` closes them all."""

    def __init__(self, *sinks: LogSink) -> None:
        self.sinks = sinks

    def write(self, topic: str, t: float, record: dict) -> None:
        for s in self.sinks:
            s.write(topic, t, record)

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        for s in self.sinks:
            row_writer(s)(topic, t, fields, values)

    def row_writer_for(self, topic: str) -> RowWriter:
        """Each sink's writer for ``topic`` (:func:`row_writer`), called in turn."""
        writers = [row_writer(s, topic) for s in self.sinks]

        def write_row(topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
            for w in writers:
                w(topic, t, fields, values)

        return write_row

    def metadata(self, name: str, data: dict[str, str]) -> None:
        for s in self.sinks:
            s.metadata(name, data)

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        for s in self.sinks:
            s.attach(name, data, media_type)

    def close(self) -> None:
        errors = []
        for s in self.sinks:
            try:
                s.close()
            except Exception as e:  # close the others, then report the first failure
                errors.append(e)
        if errors:
            raise errors[0]
