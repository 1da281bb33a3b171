"""A run served live over the Foxglove WebSocket protocol, and the SDK's MCAP writer, through the
``foxglove-sdk`` package (its server and its writer) and a front on the ``websockets`` package that
answers both names of the protocol.

The protocol has two names: ``foxglove.websocket.v1``, under which it was published (offered by
Foxglove Studio 1.x and Lichtblick), and ``foxglove.sdk.v1``, the only one the SDK's server (0.30)
accepts (it answers a client offering only the older name with HTTP 400). Both carry the same
messages (JSON serverInfo, advertise, subscribe, unsubscribe; binary message data 0x01 and time
0x02). :class:`LiveServer` therefore runs the SDK's server on a loopback port of its own and, on the
address the user asked for, a front (``websockets``, in a thread of its own) that accepts either
name, answers each client in the one it chose (``foxglove.sdk.v1`` when it offers both), opens a
``foxglove.sdk.v1`` connection to the SDK's server for it and relays the frames unchanged both
ways. The protocol stays the SDK's: the front parses no message and adds one, a time message
of the current sim time right after the server info, before the advertisements, because Foxglove
Studio 1.x takes the start of its timeline from its clock at the first advertisement (without a
time message by then, it starts at 0, the Unix epoch, and its plots span the decades since 1970).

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

Live, every channel is advertised before any record is sent: the topics with a fixed schema
(``declare``: ``/events``, ``/scene``, ``/uav{i}/tf``, ``/uav{i}/fix``) when the sink is made, before
the loop starts; the others, whose schema is that of their first record (a controller's internals,
the neighbours of ``/uav{i}/network``, the actuator's channels), as tick 0 writes them. Tick 0's
records go to the file at once but are held back from the server until tick 0 is complete (the
first record of the next tick, or the end of the run); then, with ``wait_for_client``, the run
waits until one client has subscribed to /events and /scene (:data:`WAIT_TOPICS`; or the timeout
passes, and it runs anyway), and sends tick 0. A client that subscribed by then gets every record
of those topics from t = 0. A topic first written after tick 0 (a controller whose internals are
empty at first) is advertised at its first record. The SDK's server (0.30.3) may refuse
("Unknown channel ID") a subscription that arrives within moments of a channel's advertisement
(seen for 1 of 20 channels made while a client was connected, in 1 of 3 trials straight to its
port; 0 of 3 through the front): a client that connects during the ``wait_for_client`` wait, when
every channel exists, is not exposed to it; one connected before tick 0 is, for those channels.

Time: the server has the ``time`` capability; a time message (log time of the sim time, the log's
time base, flightsim.log.clock) is sent at each new sim time, before its records are logged, so the
app's clock and plots follow the run, not the wall clock. (The SDK queues time messages apart from
message data, so on the wire a record may come just before or after the time message of its tick.)

Pacing: with ``realtime`` > 0 the sink holds the loop, at each new sim time, until
``realtime`` x the wall time since the first record sent has reached it (a tick is never hurried:
a loop slower than that runs as fast as it can). 0 means no pacing. The server never holds the loop
(``--wait-for-client`` aside):
the SDK queues each client's messages (``message_backlog_size``) and drops the oldest when a client
is slow (the front relays a client's frames as fast as it reads them, so a slow client backs up into
that queue), and logging on a channel no client subscribes to sends nothing.
"""

from __future__ import annotations

import asyncio
import json
import math
import signal
import struct
import threading
import time
from collections.abc import Callable, Iterable, Sequence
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
#: The protocol's names the front accepts, in the order it prefers them when a client offers both.
SUBPROTOCOLS = ("foxglove.sdk.v1", "foxglove.websocket.v1")
#: The SDK server's name of the protocol (the front's connection to it).
SDK_SUBPROTOCOL = "foxglove.sdk.v1"
#: The opcode of a binary time message (followed by the time, u64 little-endian ns).
TIME_OPCODE = b"\x02"
#: ``--wait-for-client``: the topics one client must have subscribed to before the run goes on.
WAIT_TOPICS = ("/events", "/scene")
#: After they are subscribed, the wait lasts this much longer (s): for the client's other
#: subscriptions, sent with them or just after, to reach the server before tick 0 is sent, and
#: because the SDK (0.30) calls ``on_subscribe`` before the subscription takes effect, so that a
#: record logged at once could still miss the client (foxglove/foxglove-sdk pull request 533).
SETTLE_S = 0.25


def _foxglove() -> Any:
    try:
        import foxglove
    except ImportError as e:  # pragma: no cover - foxglove-sdk is a dependency
        raise FlightsimError(f"the foxglove-sdk package is needed here ({e}); pip install foxglove-sdk") from None
    return foxglove


class _Subscriptions:
    """The SDK server's listener (``foxglove.websocket.ServerListener``): the topics each client has
    subscribed to, by client id (called on the SDK's threads)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._topics: dict[int, set[str]] = {}
        self.changed = threading.Event()

    def on_subscribe(self, client: Any, channel: Any) -> None:
        with self._lock:
            self._topics.setdefault(client.id, set()).add(channel.topic)
        self.changed.set()

    def on_unsubscribe(self, client: Any, channel: Any) -> None:  # also when the client disconnects
        with self._lock:
            self._topics.get(client.id, set()).discard(channel.topic)

    def one_client_has(self, topics: Iterable[str]) -> bool:
        """Whether one client is subscribed to every topic of ``topics``."""
        want = set(topics)
        with self._lock:
            return any(want <= got for got in self._topics.values())


class _Front:
    """The ``websockets`` server on the user's address (module docstring): per client, a
    ``foxglove.sdk.v1`` connection to the SDK's server at ``upstream`` and the frames relayed
    unchanged both ways until either side closes. Runs an asyncio loop in a daemon thread."""

    def __init__(self, host: str, port: int, upstream: str, now_ns: Callable[[], int | None]) -> None:
        self.upstream = upstream
        self.now_ns = now_ns
        self._loop = asyncio.new_event_loop()
        self._server: Any = None
        started: list[BaseException | int] = []
        ready = threading.Event()

        def run() -> None:
            asyncio.set_event_loop(self._loop)
            try:
                self._server = self._loop.run_until_complete(self._serve(host, port))
                started.append(self._server.sockets[0].getsockname()[1])
            except BaseException as e:  # the address is in use, the host unknown, ...
                started.append(e)
                ready.set()
                self._loop.close()
                return
            ready.set()
            try:
                self._loop.run_forever()
            finally:
                self._loop.close()

        self._thread = threading.Thread(target=run, name="flightsim-live-front", daemon=True)
        self._thread.start()
        ready.wait()
        if isinstance(started[0], BaseException):
            raise started[0]
        self.port: int = started[0]

    async def _serve(self, host: str, port: int) -> Any:
        from websockets.asyncio.server import serve

        # no compression (the SDK's server offers none; deflating every frame would cost the CPU the
        # run needs), no frame size limit (a scene or schema may be large); at the end of a run a
        # client that does not answer the closing handshake is dropped after 2 s
        return await serve(
            self._relay,
            host,
            port,
            subprotocols=list(SUBPROTOCOLS),
            compression=None,
            max_size=None,
            close_timeout=2,
        )

    async def _relay(self, client: Any) -> None:
        from websockets.asyncio.client import connect
        from websockets.exceptions import ConnectionClosed, WebSocketException

        async def pump(src: Any, dst: Any) -> None:
            async for frame in src:  # ends when src closes normally
                await dst.send(frame)

        async def from_sdk(sdk: Any) -> None:
            await client.send(await sdk.recv())  # serverInfo
            ns = self.now_ns()
            if ns is not None:  # the clock before the advertisements (module docstring)
                await client.send(TIME_OPCODE + struct.pack("<Q", ns))
            await pump(sdk, client)

        try:
            async with connect(
                self.upstream,
                subprotocols=[SDK_SUBPROTOCOL],
                compression=None,
                max_size=None,
                ping_interval=None,
                open_timeout=10,
            ) as sdk:
                tasks = [asyncio.ensure_future(pump(client, sdk)), asyncio.ensure_future(from_sdk(sdk))]
                done, pending = await asyncio.wait(tasks, return_when=asyncio.FIRST_COMPLETED)
                for task in pending:
                    task.cancel()
                await asyncio.gather(*pending, return_exceptions=True)
                for task in done:
                    e = task.exception()
                    if e is not None and not isinstance(e, ConnectionClosed):
                        raise e
        except (OSError, TimeoutError, WebSocketException):
            pass  # the SDK's server has stopped (the run ended) or the client went: this client is done

    def stop(self) -> None:
        async def close() -> None:
            self._server.close()
            await self._server.wait_closed()

        if self._loop.is_closed():
            return
        try:
            asyncio.run_coroutine_threadsafe(close(), self._loop).result(timeout=10)
        except Exception:  # pragma: no cover - a connection that would not close within 10 s
            pass
        finally:
            self._loop.call_soon_threadsafe(self._loop.stop)
            self._thread.join(timeout=10)


class LiveServer:
    """The SDK's Foxglove WebSocket server on its own ``foxglove.Context`` (only this run's channels),
    with the ``time`` capability, behind a front that answers both names of the protocol (module
    docstring), bound to ``host``:``port`` (port 0: any free port, see :attr:`port`). Raises
    FlightsimError naming the address when it cannot listen there. :meth:`stop` is idempotent.
    ``wait_for_client``: ``--wait-for-client``, how long (s; inf: no limit) the run waits before
    sending tick 0 for a client subscribed to :data:`WAIT_TOPICS` (None: it does not wait);
    ``notify`` gets the lines that say it waits and how the wait ended."""

    def __init__(
        self,
        host: str = DEFAULT_HOST,
        port: int = DEFAULT_PORT,
        name: str = "flightsim",
        wait_for_client: float | None = None,
        notify: Callable[[str], None] = lambda line: None,
    ) -> None:
        fg = _foxglove()
        if not 0 <= port <= 65535:
            raise FlightsimError(f"--port: expected 0..65535, got {port}")
        if wait_for_client is not None and not wait_for_client >= 0.0:
            raise FlightsimError(f"--wait-for-client: expected SECONDS >= 0, got {wait_for_client:g}")
        self.wait_for_client = wait_for_client
        self._notify = notify
        self.host = host
        self.context = fg.Context()
        self.subscriptions = _Subscriptions()
        try:
            self._server = fg.start_server(
                name=name,
                host="127.0.0.1",
                port=0,
                context=self.context,
                message_backlog_size=BACKLOG_MESSAGES,
                capabilities=[fg.websocket.Capability.Time],
                server_listener=self.subscriptions,
            )
        except Exception as e:  # the SDK raises RuntimeError
            raise FlightsimError(f"--live: cannot start the Foxglove server: {e}") from None
        self._broadcast_time: Callable[[int], None] = self._server.broadcast_time
        self.now_ns: int | None = None  # the last time sent (ns since the Unix epoch)
        try:
            self._front = _Front(host, port, f"ws://127.0.0.1:{self._server.port}", lambda: self.now_ns)
        except Exception as e:  # OSError: address in use, unknown host, ...
            self._server.stop()
            raise FlightsimError(f"--live: cannot serve on {host}:{port}: {e}") from None
        self.port: int = self._front.port
        self._stopped = False

    @property
    def url(self) -> str:
        """The address to open in Foxglove (Open connection -> Foxglove WebSocket)."""
        host = "localhost" if self.host in ("127.0.0.1", "::1", "localhost") else self.host
        return f"ws://{host}:{self.port}"

    def time(self, ns: int) -> None:
        """Send a time message (``ns`` since the Unix epoch, the log's time base) to every client; a
        client that connects later gets the last one right after the server info."""
        self.now_ns = ns
        self._broadcast_time(ns)

    def wait_for_client_now(self) -> bool:
        """``--wait-for-client``: :meth:`wait_for_subscribers` of :data:`WAIT_TOPICS` for
        :attr:`wait_for_client` s, saying through ``notify`` that it waits and how the wait ended."""
        limit_s = math.inf if self.wait_for_client is None else self.wait_for_client
        topics = " and ".join(WAIT_TOPICS)
        limit = "no time limit" if math.isinf(limit_s) else f"at most {limit_s:g} s"
        ok = self.wait_for_subscribers(
            WAIT_TOPICS,
            limit_s,
            lambda: self._notify(f"waiting for a client to subscribe to {topics} ({limit}; Ctrl-C stops)"),
        )
        if ok:
            self._notify(f"a client subscribed to {topics}: the run goes on")
        else:
            self._notify(f"no client subscribed to {topics} within {limit_s:g} s: running anyway")
        return ok

    def wait_for_subscribers(
        self, topics: Sequence[str], timeout_s: float, on_waiting: Callable[[], None] | None = None
    ) -> bool:
        """Hold until one client has subscribed to every topic of ``topics`` (then :data:`SETTLE_S`
        longer), or ``timeout_s`` (s; inf: no limit) has passed; whether it had. Ctrl-C stops the wait
        (KeyboardInterrupt) when called on the main thread; ``on_waiting`` is called once Ctrl-C does
        (so that a Ctrl-C sent on its announcement cannot reach the handler the wait replaces)."""
        deadline = time.monotonic() + timeout_s
        subs = self.subscriptions
        old = None
        if threading.current_thread() is threading.main_thread():

            def on_sigint(signum: int, frame: object) -> None:
                raise KeyboardInterrupt

            old = signal.signal(signal.SIGINT, on_sigint)
        try:
            if on_waiting is not None:
                on_waiting()
            while not subs.one_client_has(topics):
                left = deadline - time.monotonic()
                if left <= 0.0:
                    return False
                subs.changed.clear()
                if not subs.one_client_has(topics):
                    subs.changed.wait(min(left, 0.1))
            time.sleep(SETTLE_S)
            return True
        finally:
            if old is not None:
                signal.signal(signal.SIGINT, old)

    def stop(self) -> None:
        """Stop the SDK's server (its connections close, so the front's relays end), then the front."""
        if not self._stopped:
            self._stopped = True
            try:
                self._server.stop()
            finally:
                self._front.stop()


class SdkSink(LogSink):
    """Records to ``foxglove.Channel`` s of ``context`` (module docstring), each encoded once.

    ``inner``: a sink with ``write_encoded(topic, t, record, data)`` (:class:`McapSink`) that gets
    the same bytes, and the metadata and attachments; else ``mcap``, the SDK's MCAP writer of the
    context (``foxglove.open_mcap``), gets the metadata and attachments. ``server``: a
    :class:`LiveServer`, sent time messages, sent tick 0 only when it is complete, and stopped at
    :meth:`close` (after the file is finished, in every case); its ``wait_for_client`` says whether
    and how long to wait before sending tick 0. ``declare``: topics with a fixed schema, advertised
    now. ``realtime``: the pacing factor (0: none);
    ``clock``/``sleep``: the wall clock (s) and the wait."""

    def __init__(
        self,
        context: Any,
        t0_ns: int,
        *,
        inner: Any = None,
        mcap: Any = None,
        server: LiveServer | None = None,
        declare: Iterable[str] = (),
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
        self._wall0: float | None = None  # the wall time of sim time 0 (s, clock), set at the first record sent
        self._t = float("nan")
        self._channels: dict[str, Any] = {}
        self._closed = False
        # live: tick 0's (channel, payload, log time ns), sent when tick 0 is complete; None once sent
        self._held: list[tuple[Any, bytes, int]] | None = [] if server is not None else None
        self._time = server.time if server is not None else None
        for topic in declare:
            self._channel(topic, {})
        if server is not None:  # the app's clock at sim time 0 until the run starts
            server.time(t0_ns)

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

    def _send_held(self, wait: bool = True) -> None:
        """Tick 0 is complete, every channel it needs advertised: wait for a client if asked (and
        ``wait``), then send its time message and its records."""
        held, self._held = self._held, None
        assert held is not None and self.server is not None
        if wait and self.server.wait_for_client is not None:
            self.server.wait_for_client_now()
        self._wall0 = None  # pacing counts from now
        if held:
            self._time(held[0][2])  # type: ignore[misc]
        for ch, data, ns in held:
            ch.log(data, log_time=ns)

    def write(self, topic: str, t: float, record: dict) -> None:
        if t != self._t:
            if self._held is not None and self._t == self._t:  # the first record after tick 0
                self._send_held()
            self._t = t
            if self.realtime:
                self._pace(t)
            if self._held is None and self._time is not None:
                self._time(self.t0_ns + int(round(t * 1e9)))  # log_time_ns: the clock of the app
        ch = self._channels.get(topic)
        if ch is None:
            ch = self._channel(topic, record)
        data = orjson.dumps(record)
        if self._inner_write is not None:
            self._inner_write(topic, t, record, data)
        if self._held is not None:
            self._held.append((ch, data, self.t0_ns + int(round(t * 1e9))))
        else:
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
            if self._held is not None:  # a run that ended within tick 0: sent, without a wait
                self._send_held(wait=False)
        finally:
            self._finish()

    def _finish(self) -> None:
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
