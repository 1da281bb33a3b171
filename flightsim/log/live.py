"""A run served live over the Foxglove WebSocket protocol, and the SDK's MCAP writer, through the
``foxglove-sdk`` package (its server and its writer; no protocol code here).

:class:`SdkSink` is a :class:`~flightsim.log.sink.LogSink` that encodes each record once
(``orjson.dumps``, the bytes :class:`~flightsim.log.mcap_sink.McapSink` writes for it) and logs
those bytes on a ``foxglove.Channel`` per topic (schema name and JSON schema of the log contract,
:func:`flightsim.log.contract.schema_for`; log time ``t0_ns`` + sim time, as in the file). The
channels belong to one ``foxglove.Context``, whose sinks receive them:

- ``flightsim run --live``: the context's WebSocket server (:class:`LiveServer`), and the same
  bytes go to the run's :class:`McapSink` (``inner``, :meth:`McapSink.write_encoded`), which
  writes the file as without ``--live`` (byte for byte the same log);
- ``flightsim bench --writer sdk``: the SDK's own MCAP writer (``foxglove.open_mcap``) writes the
  file, measured against the project's writer (docs/performance.md).

Pacing: with ``realtime`` > 0 the sink holds the loop, at each new sim time, until
``realtime`` x the wall time since the first record has reached it (a tick is never hurried:
a loop slower than that runs as fast as it can). 0 means no pacing. The server never holds the loop:
the SDK queues each client's messages (``message_backlog_size``) and drops the oldest when a client
is slow, and logging on a channel no client subscribes to sends nothing.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import orjson

from flightsim.errors import FlightsimError
from flightsim.log.contract import schema_for
from flightsim.log.sink import LogSink

#: The WebSocket server's defaults (``flightsim run --live``): the loopback address only.
DEFAULT_HOST, DEFAULT_PORT = "127.0.0.1", 8765
#: Messages queued per client before the server drops the oldest (about 0.7 s of a 3-UAV run).
BACKLOG_MESSAGES = 1 << 14


def _foxglove() -> Any:
    try:
        import foxglove
    except ImportError as e:  # pragma: no cover - foxglove-sdk is a dependency
        raise FlightsimError(f"the foxglove-sdk package is needed here ({e}); pip install foxglove-sdk") from None
    return foxglove


class LiveServer:
    """The SDK's Foxglove WebSocket server on its own ``foxglove.Context`` (only this run's channels),
    bound to ``host``:``port`` (port 0: any free port, see :attr:`port`). Raises FlightsimError naming
    the address when it cannot listen there. :meth:`stop` is idempotent."""

    def __init__(self, host: str = DEFAULT_HOST, port: int = DEFAULT_PORT, name: str = "flightsim") -> None:
        fg = _foxglove()
        if not 0 <= port <= 65535:
            raise FlightsimError(f"--port: expected 0..65535, got {port}")
        self.host = host
        self.context = fg.Context()
        try:
            self._server = fg.start_server(
                name=name, host=host, port=port, context=self.context, message_backlog_size=BACKLOG_MESSAGES
            )
        except Exception as e:  # the SDK raises RuntimeError (address in use, unknown host, ...)
            raise FlightsimError(f"--live: cannot serve on {host}:{port}: {e}") from None
        self.port: int = self._server.port
        self._stopped = False

    @property
    def url(self) -> str:
        """The address to open in Foxglove (Open connection -> Foxglove WebSocket)."""
        host = "localhost" if self.host in ("127.0.0.1", "::1", "localhost") else self.host
        return f"ws://{host}:{self.port}"

    def stop(self) -> None:
        if not self._stopped:
            self._stopped = True
            self._server.stop()


class SdkSink(LogSink):
    """Records to ``foxglove.Channel`` s of ``context`` (module docstring), each encoded once.

    ``inner``: a sink with ``write_encoded(topic, t, record, data)`` (:class:`McapSink`) that gets
    the same bytes, and the metadata and attachments; else ``mcap``, the SDK's MCAP writer of the
    context (``foxglove.open_mcap``), gets the metadata and attachments. ``server``: a
    :class:`LiveServer` stopped at :meth:`close` (after the file is finished, in every case).
    ``realtime``: the pacing factor (0: none); ``clock``/``sleep``: the wall clock (s) and the wait."""

    def __init__(
        self,
        context: Any,
        t0_ns: int,
        *,
        inner: Any = None,
        mcap: Any = None,
        server: LiveServer | None = None,
        realtime: float = 0.0,
        clock: Callable[[], float] = time.perf_counter,
        sleep: Callable[[float], None] = time.sleep,
    ) -> None:
        if inner is not None and mcap is not None:
            raise ValueError("SdkSink: give inner (a McapSink) or mcap (the SDK's writer), not both")
        if not realtime >= 0.0:
            raise FlightsimError(f"--realtime: expected a factor >= 0 (0: as fast as possible), got {realtime:g}")
        self._fg = _foxglove()
        self.context = context
        self.t0_ns = t0_ns
        self.inner, self.mcap, self.server = inner, mcap, server
        self._inner_write = inner.write_encoded if inner is not None else None
        self.realtime = float(realtime)
        self._clock, self._sleep = clock, sleep
        self._wall0: float | None = None  # the wall time of sim time 0 (s, clock), set at the first record
        self._t = float("nan")
        self._channels: dict[str, Any] = {}
        self._closed = False

    def _channel(self, topic: str, record: dict) -> Any:
        name, schema = schema_for(topic, record)
        fg = self._fg
        ch = fg.Channel(
            topic,
            schema=fg.Schema(name=name, encoding="jsonschema", data=json.dumps(schema).encode()),
            message_encoding="json",
            context=self.context,
        )
        self._channels[topic] = ch
        return ch

    def _pace(self, t: float) -> None:
        """Hold until the wall clock has reached sim time ``t`` at the pacing factor."""
        now = self._clock()
        if self._wall0 is None:
            self._wall0 = now - t / self.realtime
            return
        wait = self._wall0 + t / self.realtime - now
        if wait > 1e-3:
            self._sleep(wait)

    def write(self, topic: str, t: float, record: dict) -> None:
        if t != self._t:
            self._t = t
            if self.realtime:
                self._pace(t)
        ch = self._channels.get(topic)
        if ch is None:
            ch = self._channel(topic, record)
        data = orjson.dumps(record)
        if self._inner_write is not None:
            self._inner_write(topic, t, record, data)
        ch.log(data, log_time=self.t0_ns + int(round(t * 1e9)))  # log_time_ns inline, as the file's

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        self.write(topic, t, dict(zip(fields, values, strict=True)))

    def metadata(self, name: str, data: dict[str, str]) -> None:
        data = {k: str(v) for k, v in data.items()}
        if self.inner is not None:
            self.inner.metadata(name, data)
        elif self.mcap is not None:
            self.mcap.write_metadata(name, data)

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        if self.inner is not None:
            self.inner.attach(name, data, media_type)
        elif self.mcap is not None:
            self.mcap.attach(
                log_time=self.t0_ns, create_time=self.t0_ns, name=name, media_type=media_type, data=bytes(data)
            )

    def close(self) -> None:
        """Finish the file (the inner sink or the SDK's writer), then stop the server. Idempotent."""
        if self._closed:
            return
        self._closed = True
        try:
            if self.inner is not None:
                self.inner.close()
            elif self.mcap is not None:
                self.mcap.close()
        finally:
            if self.server is not None:
                self.server.stop()


def sdk_mcap_sink(path: str | Path, t0_ns: int) -> SdkSink:
    """An :class:`SdkSink` writing ``path`` with the SDK's MCAP writer (zstd, 1 MiB chunks, as the
    project's writer; ``flightsim bench --writer sdk``)."""
    fg = _foxglove()
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    ctx = fg.Context()
    opts = fg.mcap.MCAPWriteOptions(compression=fg.mcap.MCAPCompression.Zstd, chunk_size=1 << 20)
    writer = fg.open_mcap(p, allow_overwrite=True, context=ctx, writer_options=opts)
    return SdkSink(ctx, t0_ns, mcap=writer)
