"""The users' derived log topics (flightsim.log.contract.LOG_TOPICS) written beside the loop's: a sink
wrapper that hands each record of a source topic to the topics derived from it. With none registered
the loop's sink is used as it is (:func:`with_derived_topics`), so the log is byte for byte the same."""

from __future__ import annotations

from collections.abc import Sequence

from flightsim.log.contract import LOG_TOPICS, UAV_TOPIC_RE, DerivedTopic
from flightsim.log.sink import LogSink, RowWriter, row_writer


def with_derived_topics(sink: LogSink) -> LogSink:
    """``sink`` itself when no derived topic is registered, else a :class:`DerivedTopicsSink` over it."""
    names = LOG_TOPICS.names()
    return DerivedTopicsSink(sink, [LOG_TOPICS.get(n) for n in names]) if names else sink


class DerivedTopicsSink(LogSink):
    """Every record goes to ``inner``; a record of ``/uav{i}/<source>`` is then given to each derived topic
    of that source (one instance per UAV, made on its first record), whose record goes to ``inner`` at the
    same sim time. The topics of no derived topic get ``inner``'s own row writers."""

    def __init__(self, inner: LogSink, topics: Sequence[type[DerivedTopic]]) -> None:
        self.inner = inner
        self.t0_ns = inner.t0_ns
        self._by_source: dict[str, list[type[DerivedTopic]]] = {}
        for kind in topics:
            self._by_source.setdefault(kind.source, []).append(kind)
        self._instances: dict[str, list[tuple[str, DerivedTopic]]] = {}

    def _derived(self, topic: str) -> list[tuple[str, DerivedTopic]]:
        """The (topic, instance) pairs derived from ``topic`` (empty for most)."""
        out = self._instances.get(topic)
        if out is None:
            m = UAV_TOPIC_RE.match(topic)
            kinds = self._by_source.get(m.group(2), []) if m else []
            out = self._instances[topic] = [(f"/uav{m.group(1)}/{k.name}", k(int(m.group(1)))) for k in kinds]
        return out

    def _derive(self, topic: str, t: float, record: dict) -> None:
        for name, inst in self._derived(topic):
            self.inner.write(name, t, inst.derive(record))

    def write(self, topic: str, t: float, record: dict) -> None:
        self.inner.write(topic, t, record)
        if self._derived(topic):
            self._derive(topic, t, record)

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        row_writer(self.inner)(topic, t, fields, values)
        if self._derived(topic):
            self._derive(topic, t, dict(zip(fields, values, strict=True)))

    def row_writer_for(self, topic: str) -> RowWriter:
        if not self._derived(topic):
            return row_writer(self.inner, topic)
        inner = row_writer(self.inner, topic)

        def write_row(topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
            inner(topic, t, fields, values)
            self._derive(topic, t, dict(zip(fields, values, strict=True)))

        return write_row

    def metadata(self, name: str, data: dict[str, str]) -> None:
        self.inner.metadata(name, data)

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        self.inner.attach(name, data, media_type)

    def close(self) -> None:
        self.inner.close()
