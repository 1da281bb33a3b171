"""MCAP log file sink: streaming, chunked, zstd-compressed JSON messages with a JSON schema per
channel. log_time = publish_time = epoch + sim time (ns), written in non-decreasing order.

Payloads are encoded with orjson (compact JSON, NaN and infinities written as null, floats in their
shortest round-trip form), about ten times faster than the standard library's encoder on these
records (docs/performance.md).

Two halves, so that a run can use the machine's second core for its log. On the loop's thread,
:meth:`McapSink.write` does only the per-message part: ``orjson.dumps`` of the record, appended to a
batch with its channel id (and the log time once per new sim time). Every :data:`BATCH_MESSAGES`
messages (and before any schema, channel, metadata or attachment, which keeps the order of the calls)
the batch goes to the writer, :class:`flightsim.log.mcap_writer.McapWriter`, which frames the
MESSAGE records (``add_json_messages``: sequence numbers per channel, log times) and does the rest:
chunks, message indexes, zstd, CRCs, statistics, the summary and the file I/O.

Rows (:meth:`McapSink.write_row`) travel as floats and the writer encodes their JSON; a derived
topic (:meth:`McapSink.derived_writer`: the Foxglove tf and fix) travels as nothing but its channel
id, and the writer makes its payload from the row just before it. Either way the bytes are those of
:meth:`McapSink.write` of the same records.

``writer="process"`` (the default) runs the writer in a child process (``python -c``, its own
session so that a Ctrl-C meant for the run does not stop it) and sends it the batches as raw bytes
through a pipe: no pickling per message. ``writer="inline"`` runs the same writer on the loop's
thread. Both give the same file, byte for byte (tests/test_mcap_sink.py). :meth:`McapSink.close`
sends what is pending, waits for the writer to finish the file and raises if the writer failed; if
the writer process dies, the next batch or ``close`` raises with its error. If the run's own process
dies without closing the sink, the writer process sees the pipe close, finishes the file with what it
received and exits, so the log still opens.

The file is written beside its path (flightsim.log.files: a hidden temporary file) and renamed into
place when the sink closes (or, if the run's process died, when the writer process finishes it):
no reader sees half a file at the log's path. ``exists`` says what happens to a file already there
(``replace``, ``keep``, ``rotate``); :attr:`McapSink.path` is where the log went once closed. A write
that fails (disk full, a bad device) is raised as a :class:`WriterError` naming the path and the OS
error at the next batch; the writer keeps what it wrote readable (flightsim.log.mcap_writer), takes
the run's last metadata (its ``result``) if it still can, and the file is still renamed into place.
"""

from __future__ import annotations

import json
import os
import pickle
import select
import struct
import subprocess
import sys
from array import array
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import BinaryIO

import orjson

from flightsim.log import files
from flightsim.log.clock import epoch_ns, log_time_ns  # noqa: F401 (the sink's clock, importable from here)
from flightsim.log.contract import schema_for
from flightsim.log.mcap_writer import HEADER, MAGIC, McapWriter
from flightsim.log.sink import LogSink

#: Messages per batch handed to the writer (about 100-400 kB of records on the shipped topics).
BATCH_MESSAGES = 1024
#: Writer choices of :class:`McapSink`.
WRITERS = ("process", "inline")

# frames on the pipe to the writer process: tag (1 byte), payload length (8 bytes), payload
_FRAME = struct.Struct("<BQ")
_F_MESSAGES, _F_CALL, _F_FINISH, _F_BATCH, _F_ROWS, _F_DERIVED = 1, 2, 3, 4, 5, 6
# a batch (_F_BATCH): message count n, mark count m, float count v, then the channel ids (n x uint16;
# ROW_FLAG set for a row message), the marks (m x (message index, log time ns), int64), the v floats
# of the row messages (float64, one row after the other) and the JSON payloads of the other messages,
# each followed by b"\n" (JSON as orjson writes it never holds a raw newline: control characters in
# strings are escaped)
_BATCH_HEAD = struct.Struct("<III")
#: Set in a batch's channel id for a message sent as a row of floats (``McapSink.write_row``).
ROW_FLAG = 0x8000
#: Set in a batch's channel id for a message the writer derives from the row just before it
#: (``McapSink.derived_writer``). Channel ids stay below it.
DERIVED_FLAG = 0x4000
_NEWLINE = orjson.OPT_APPEND_NEWLINE
_PIPE_BYTES = 1 << 20  # asked for with F_SETPIPE_SZ, so the loop rarely waits while the writer compresses


def _decode_batch(payload: bytes) -> tuple[array, array, array, bytes]:
    """The channel ids, marks, row floats and joined JSON payloads of an _F_BATCH frame (its layout
    above)."""
    n, m, v = _BATCH_HEAD.unpack_from(payload)
    o = _BATCH_HEAD.size
    cids = array("H")
    cids.frombytes(payload[o : o + 2 * n])
    o += 2 * n
    marks = array("q")
    marks.frombytes(payload[o : o + 16 * m])
    o += 16 * m
    vals = array("d")
    vals.frombytes(payload[o : o + 8 * v])
    o += 8 * v
    return cids, marks, vals, payload[o:]


def _split(data: bytes, n: int) -> list[bytes]:
    """The n payloads of a batch, each ended by b"\n"."""
    parts = data.split(b"\n")
    if len(parts) != n + 1 or parts.pop():
        raise ValueError(f"batch: {len(parts)} payloads for {n} messages")
    return parts


class _BatchDecoder:
    """The writer's side of the rows and derived messages: the field names of each row channel, the
    encoder of each derived channel, and the last row (its channel's fields, its floats) and log time,
    kept from batch to batch."""

    def __init__(self) -> None:
        self.rows: dict[int, tuple[str, ...]] = {}
        self.derived: dict[int, Callable[[tuple[str, ...], Sequence[float], int], bytes]] = {}
        self._last: tuple[tuple[str, ...], list[float]] | None = None
        self._ts = 0  # the log time (ns) of the last message of the last batch

    def add_derived(self, cid: int, factory: str, args: tuple) -> None:
        """Channel ``cid``'s payloads are made by ``module:function(*args)``, an encoder called as
        ``encoder(fields, floats, log_time_ns)`` with the row just before each of its messages."""
        import importlib

        module, _, name = factory.partition(":")
        self.derived[cid] = getattr(importlib.import_module(module), name)(*args)

    def payloads(self, cids: array, marks: array, vals: array, joined: bytes) -> tuple[array, list[bytes]]:
        """The channel ids and JSON payloads of a batch's messages in order: a row message (ROW_FLAG in
        its id) is encoded here as ``orjson.dumps(dict(zip(fields, its floats)))``, the same bytes as
        :meth:`McapSink.write` of that dict; a derived one (DERIVED_FLAG) by its channel's encoder from
        the last row and the message's log time; the others are taken from ``joined``."""
        rows = self.rows
        if not vals and not self.derived:
            return cids, _split(joined, len(cids))
        plain = _split(joined, sum(1 for c in cids if not c & (ROW_FLAG | DERIVED_FLAG)))
        out_c, out = array("H"), []
        flt = vals.tolist()
        dumps = orjson.dumps
        vi = pi = 0
        ts, mi, nm = self._ts, 0, len(marks)
        at = marks[0] if nm else -1
        for k, c in enumerate(cids):
            if k == at:  # the log time, as McapWriter.add_json_messages follows it
                ts = marks[mi + 1]
                mi += 2
                at = marks[mi] if mi < nm else -1
            if c & ROW_FLAG:
                c ^= ROW_FLAG
                f = rows[c]
                n = len(f)
                row = flt[vi : vi + n]
                out.append(dumps(dict(zip(f, row))))
                self._last = (f, row)
                vi += n
            elif c & DERIVED_FLAG:
                c ^= DERIVED_FLAG
                if self._last is None:
                    raise ValueError(f"batch: a derived message on channel {c} before any row")
                out.append(self.derived[c](self._last[0], self._last[1], ts))
            else:
                out.append(plain[pi])
                pi += 1
            out_c.append(c)
        if vi != len(flt):
            raise ValueError(f"batch: {len(flt)} floats for rows of {vi}")
        self._ts = ts
        return out_c, out


class WriterError(RuntimeError):
    """The MCAP writer (process) failed; the message carries its error."""


def _why(err: OSError | str) -> str:
    return f"{err.strerror or err} (errno {err.errno})" if isinstance(err, OSError) else err


def _os_failure(path: Path, err: OSError | str) -> WriterError:
    return WriterError(f"{path}: cannot write the log: {_why(err)}; what was written before stays readable")


def holds_an_mcap_start(path: Path) -> bool:
    """Whether a file the writer cut back after a failed write still begins with the MCAP magic and a
    complete header record (the writer cuts back to whole records): a reader opens it. A file that
    does not (the disk was full from its first bytes: 0 bytes, or the magic alone) is no log."""
    try:
        with path.open("rb") as f:
            return f.read(len(MAGIC) + 1) == MAGIC + bytes([HEADER])
    except OSError:
        return False


def _call_failed(w: McapWriter, name: str, args: tuple) -> None:
    """A metadata or attachment call after a failed write: tried, its OSError dropped (the first
    failure is the one reported)."""
    try:
        getattr(w, name)(*args)
    except OSError:
        pass


class _InlineWriter:
    """The writer on the caller's thread."""

    def __init__(self, f: BinaryIO, chunk_size: int) -> None:
        self._f = f
        self._w = McapWriter(f, chunk_size=chunk_size, profile="", library="flightsim")
        self._dec = _BatchDecoder()

    def failure(self) -> OSError | None:
        """The OSError of the first write that failed (None while all went well)."""
        return self._w.failed

    def messages(self, batch: bytes) -> None:
        try:
            self._w.add_messages(batch)
        except OSError:
            pass  # McapWriter.failed holds it; McapSink reports it

    def batch(self, cids: array, marks: array, vals: bytes, payloads: bytearray) -> None:
        floats = array("d")
        floats.frombytes(vals)
        c, p = self._dec.payloads(cids, marks, floats, bytes(payloads))
        try:
            self._w.add_json_messages(c, marks, p)
        except OSError:
            pass  # as in messages

    def row_fields(self, cid: int, fields: tuple[str, ...]) -> None:
        self._dec.rows[cid] = fields

    def derived(self, cid: int, factory: str, args: tuple) -> None:
        self._dec.add_derived(cid, factory, args)

    def call(self, name: str, *args: object) -> None:
        _call_failed(self._w, name, args)

    def close(self) -> None:
        try:
            self._w.finish()
        except OSError:
            pass  # McapWriter.failed holds it
        finally:
            self._f.close()


class _ProcessWriter:
    """The writer in a child process fed through a pipe (module docstring). The parent opens the
    file (so that a bad path fails here, at once) and hands the child its descriptor."""

    def __init__(self, f: BinaryIO, chunk_size: int, path: Path, publish: tuple[str, str, str] | None = None) -> None:
        self._f = f
        self.path = path
        root = str(Path(__file__).resolve().parents[2])  # the folder holding the flightsim package
        code = (
            "import sys; sys.path.insert(0, sys.argv[1]); "
            "from flightsim.log.mcap_sink import _writer_main; _writer_main()"
        )
        fd = f.fileno()
        self._oserror: OSError | None = None
        self._early = b""  # output read by failure() that close() still has to see
        self._proc = subprocess.Popen(
            [sys.executable, "-c", code, root, str(fd), str(int(chunk_size)), *(publish or ())],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            pass_fds=(fd,),
            start_new_session=True,  # no SIGINT from the terminal: the loop stops, then closes the log
        )
        assert self._proc.stdin is not None
        self._pipe = self._proc.stdin
        try:
            import fcntl

            fcntl.fcntl(self._pipe.fileno(), fcntl.F_SETPIPE_SZ, _PIPE_BYTES)
        except (ImportError, AttributeError, OSError):  # pragma: no cover - not Linux, or not allowed
            pass
        self._broken = False

    def _send(self, tag: int, *payload: bytes | bytearray) -> None:
        """One frame whose payload is the parts ``payload`` (written one after the other, not joined)."""
        if self._broken:
            raise self._failure("the pipe to it is closed")
        try:
            self._pipe.write(_FRAME.pack(tag, sum(len(p) for p in payload)))
            for p in payload:
                self._pipe.write(p)
            self._pipe.flush()
        except BrokenPipeError:
            self._broken = True
            raise self._failure("it stopped reading") from None
        except BaseException:  # e.g. a second Ctrl-C inside write: the frame may be cut, send no more
            self._broken = True
            raise

    def failure(self) -> OSError | None:
        """The OSError the writer process reported for a write that failed (it prints the line
        ``oserror <errno> <message>`` at once and goes on), else None. One poll of its output."""
        if self._oserror is None and self._proc.stdout is not None:
            try:
                ready = select.select([self._proc.stdout], [], [], 0)[0]
            except (OSError, ValueError):  # pragma: no cover - a closed pipe: close() reads the rest
                ready = []
            if ready:
                line = self._proc.stdout.readline()
                self._oserror = _parse_oserror(line)
                if self._oserror is None:
                    self._early += line
        return self._oserror

    def messages(self, batch: bytes) -> None:
        self._send(_F_MESSAGES, batch)

    def batch(self, cids: array, marks: array, vals: bytes, payloads: bytearray) -> None:
        head = _BATCH_HEAD.pack(len(cids), len(marks) // 2, len(vals) // 8)
        self._send(_F_BATCH, head, cids.tobytes(), marks.tobytes(), vals, payloads)

    def row_fields(self, cid: int, fields: tuple[str, ...]) -> None:
        self._send(_F_ROWS, pickle.dumps((cid, fields), protocol=pickle.HIGHEST_PROTOCOL))

    def derived(self, cid: int, factory: str, args: tuple) -> None:
        self._send(_F_DERIVED, pickle.dumps((cid, factory, args), protocol=pickle.HIGHEST_PROTOCOL))

    def call(self, name: str, *args: object) -> None:
        self._send(_F_CALL, pickle.dumps((name, args), protocol=pickle.HIGHEST_PROTOCOL))

    def _failure(self, why: str) -> WriterError:
        try:
            rc = self._proc.wait(timeout=30.0)  # it closed the pipe: it is exiting
        except subprocess.TimeoutExpired:
            return WriterError(f"MCAP writer process for {self.path}: {why}")
        out = (self._early + self._proc.stdout.read()).decode(errors="replace").strip() if self._proc.stdout else ""
        return WriterError(f"MCAP writer process for {self.path} failed (exit code {rc}): {out or why}")

    def close(self) -> None:
        first: BaseException | None = None
        if not self._broken:
            try:
                self._send(_F_FINISH)
            except BaseException as e:  # report below, after the process is collected
                first = e
        try:
            self._pipe.close()
        except OSError:  # BrokenPipeError on flushing: the child is gone, its status says why
            pass
        assert self._proc.stdout is not None
        out = self._early + self._proc.stdout.read()
        rc = self._proc.wait()
        self._proc.stdout.close()
        self._f.close()
        if out.startswith(b"oserror ") and rc == 0:
            head, _, out = out.partition(b"\n")
            self._oserror = self._oserror or _parse_oserror(head)
        if rc != 0 or out != b"ok\n":
            raise WriterError(
                f"MCAP writer process for {self.path} failed (exit code {rc}): "
                f"{out.decode(errors='replace').strip() or 'no message'}"
            )
        if first is not None:
            raise first


def _parse_oserror(line: bytes) -> OSError | None:
    """The OSError of a writer process's ``oserror <errno> <message>`` line (None for another line)."""
    if not line.startswith(b"oserror "):
        return None
    code, _, msg = line[8:].decode(errors="replace").strip().partition(" ")
    return OSError(int(code) if code.isdigit() else 0, msg)


def _writer_main() -> None:
    """The writer process (``python -c``; argv: package root, file descriptor, chunk size, and the
    temporary path, the log's path and the ``exists`` policy for publishing it): read frames from
    stdin and apply them to a :class:`McapWriter` on the descriptor; at the finish frame or at the end
    of the pipe (the loop's process is gone) finish the file, and in the second case rename it into
    place itself. A write that fails is reported at once (``oserror <errno> <message>``) and the
    writer goes on in its failed state. Prints ``ok`` or the error on stdout and exits 0 or 1."""
    import signal
    import traceback

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    fd, chunk_size = int(sys.argv[2]), int(sys.argv[3])
    publish = sys.argv[4:7]
    inp, out = sys.stdin.buffer, sys.stdout.buffer
    orphan, reported = True, False

    def tell(w: McapWriter) -> None:  # the first failed write, to the loop at once
        nonlocal reported
        if not reported and w.failed is not None:
            e = w.failed
            out.write(f"oserror {e.errno or 0} {e.strerror or e}\n".encode())
            out.flush()
            reported = True

    try:
        with os.fdopen(fd, "wb", buffering=0) as f:
            w = McapWriter(f, chunk_size=chunk_size, profile="", library="flightsim")
            dec = _BatchDecoder()  # the row channels' fields, the derived channels' encoders
            while True:
                head = inp.read(_FRAME.size)
                if len(head) < _FRAME.size:
                    break  # the loop's process went away: finish what arrived
                tag, n = _FRAME.unpack(head)
                payload = inp.read(n)
                if len(payload) < n:
                    break  # a frame cut short (the loop was killed inside a write): drop it
                tell(w)  # (a failure of the file's first bytes, in McapWriter())
                failed = w.failed
                try:
                    if tag == _F_BATCH:
                        cids, marks, vals, joined = _decode_batch(payload)
                        c, p = dec.payloads(cids, marks, vals, joined)
                        w.add_json_messages(c, marks, p)
                    elif tag == _F_ROWS:
                        cid, fields = pickle.loads(payload)
                        dec.rows[cid] = fields
                    elif tag == _F_DERIVED:
                        dec.add_derived(*pickle.loads(payload))
                    elif tag == _F_MESSAGES:
                        w.add_messages(payload)
                    elif tag == _F_CALL:
                        name, args = pickle.loads(payload)
                        if failed is None:
                            getattr(w, name)(*args)
                        else:
                            _call_failed(w, name, args)
                    elif tag == _F_FINISH:
                        orphan = False
                        break
                    else:
                        raise ValueError(f"unknown frame tag {tag}")
                except OSError:
                    if w.failed is None:
                        raise
                tell(w)
            try:
                w.finish()
            except OSError:
                if w.failed is None:
                    raise
        if orphan and len(publish) == 3:
            if w.failed is None or holds_an_mcap_start(Path(publish[0])):
                files.publish(Path(publish[0]), Path(publish[1]), publish[2])
            else:  # nothing readable: no file in the log's place
                Path(publish[0]).unlink(missing_ok=True)
    except BaseException:
        out.write(traceback.format_exc().encode())
        out.flush()
        os._exit(1)
    out.write(b"ok\n")
    out.flush()
    # the file is finished and closed, the answer flushed: exit without the interpreter's shutdown,
    # whose freeing of every module the loop's close would wait for (docs/performance.md)
    os._exit(0)


class McapSink(LogSink):
    """Writes an MCAP file at ``path`` (parent folders created; written beside it and renamed into
    place on :meth:`close`). ``t0_ns`` maps sim time 0; ``writer``: ``process`` or ``inline`` (module
    docstring; the same bytes either way); ``exists``: what happens to a file already at ``path``
    (flightsim.log.files.EXISTS). After :meth:`close`, :attr:`path` is where the log went and
    :attr:`previous` where the earlier file at the path went (``rotate``; else None)."""

    def __init__(
        self, path: str | Path, t0_ns: int, chunk_size: int = 1 << 20, writer: str = "process", exists: str = "replace"
    ) -> None:
        if writer not in WRITERS:
            raise ValueError(f"writer: expected one of {', '.join(WRITERS)}, got {writer!r}")
        if exists not in files.EXISTS:
            raise ValueError(f"exists: expected one of {', '.join(files.EXISTS)}, got {exists!r}")
        self.path = Path(path)
        self.previous: Path | None = None
        self.exists = exists
        self.t0_ns = t0_ns
        self._tmp: Path | None = None
        if files.writes_directly(self.path):  # a device or FIFO: no temporary file
            f = self.path.open("wb", buffering=0)
        else:
            self._tmp, fd = files.open_temp(self.path)
            f = os.fdopen(fd, "wb", buffering=0)
        try:
            self._back: _InlineWriter | _ProcessWriter = (
                _ProcessWriter(f, chunk_size, self.path, self._publish_args())
                if writer == "process"
                else _InlineWriter(f, chunk_size)
            )
        except BaseException:
            f.close()
            self._discard()
            raise
        self.writer = writer
        self._failed: WriterError | None = None  # a failed write, raised once
        self._channels: dict[str, int] = {}  # topic -> channel id
        self._schemas: dict[tuple[str, bytes], int] = {}  # one schema record per (name, content)
        # the batch: the JSON payloads, each ended by b"\n" (one buffer: the payloads' bytes objects are
        # freed at once, not held until the batch ships), their channel ids and the log-time marks
        self._payloads = bytearray()
        self._cids = array("H")
        self._marks = array("q")  # (index in the batch, log time ns) where the sim time changes
        self._vals: list[float] = []  # the floats of the batch's row messages (packed when shipped)
        self._rows: dict[str, tuple[int, tuple[str, ...]]] = {}  # topic -> (id | ROW_FLAG, fields)
        self._row_writers: dict[str, Callable[[str, float, tuple[str, ...], Sequence[float]], None]] = {}
        self._t = float("nan")  # the sim time of the last mark
        self._closed = False
        self.placed = True  # False once a failed log that holds nothing readable was removed (_place)
        self._failed_unraised: WriterError | None = None

    def _publish_args(self) -> tuple[str, str, str] | None:
        return None if self._tmp is None else (str(self._tmp), str(self.path), self.exists)

    def _discard(self) -> None:
        if self._tmp is not None:
            self._tmp.unlink(missing_ok=True)

    def _ship(self) -> None:
        # the buffers are emptied in place (the per-topic row writers hold them); the writer has
        # copied or used what it needs when batch() returns, and a batch that failed is dropped
        cids = self._cids
        if cids:
            vals = self._vals
            try:
                if self._failed is not None:
                    return  # the writer drops messages after a failed write: none are sent
                try:
                    packed = struct.pack(f"<{len(vals)}d", *vals)  # float64, one row after the other
                except struct.error as e:
                    raise ValueError(f"{self.path}: a row held a value that is not a float: {e}") from None
                self._back.batch(cids, self._marks, packed, self._payloads)
            finally:
                del cids[:], self._marks[:], vals[:], self._payloads[:]
            self._check()

    def _check(self) -> None:
        """Raise a write failure the writer reported (once: the run's end is still logged)."""
        if self._failed is None:
            err = self._back.failure()
            if err is not None:
                self._failed = _os_failure(self.path, err)
                raise self._failed

    def _channel(self, topic: str, record: dict) -> int:
        name, schema = schema_for(topic, record)
        data = json.dumps(schema).encode()
        self._ship()  # the schema and channel records go into the chunk after the messages before them
        sid = self._schemas.get((name, data))
        if sid is None:
            sid = len(self._schemas) + 1  # McapWriter numbers schemas 1, 2, ... and channels 0, 1, ...
            self._back.call("register_schema", name, "jsonschema", data)
            self._schemas[(name, data)] = sid
        cid = len(self._channels)
        if cid >= DERIVED_FLAG:  # the batch's flag bits
            raise ValueError(f"{self.path}: topic {topic}: more than {DERIVED_FLAG} channels")
        self._back.call("register_channel", topic, "json", sid)
        self._channels[topic] = cid
        self._t = float("nan")  # a new batch: mark the log time again
        return cid

    def write(self, topic: str, t: float, record: dict) -> None:
        cid = self._channels.get(topic)
        if cid is None:
            cid = self._channel(topic, record)
        cids = self._cids
        if t != self._t:  # most records of a tick share t: one mark per new t
            self._t = t
            self._marks.extend((len(cids), self.t0_ns + int(round(t * 1e9))))  # log_time_ns
        self._payloads += orjson.dumps(record, option=_NEWLINE)  # orjson: NaN, inf -> null
        cids.append(cid)
        if len(cids) >= BATCH_MESSAGES:
            self._ship()

    def write_encoded(self, topic: str, t: float, record: dict, data: bytes) -> None:
        """:meth:`write` of ``record`` whose JSON the caller has made: ``data`` is ``orjson.dumps(record)``
        (flightsim.log.live.SdkSink encodes a record once for this file and the live server)."""
        cid = self._channels.get(topic)
        if cid is None:
            cid = self._channel(topic, record)
        cids = self._cids
        if t != self._t:
            self._t = t
            self._marks.extend((len(cids), self.t0_ns + int(round(t * 1e9))))  # log_time_ns
        self._payloads += data
        self._payloads += b"\n"
        cids.append(cid)
        if len(cids) >= BATCH_MESSAGES:
            self._ship()

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        """The record ``dict(zip(fields, values))`` (floats; flightsim.log.sink.LogSink): the floats
        are packed into the batch and the writer encodes the JSON, the same bytes as :meth:`write`.
        Goes through the topic's :meth:`row_writer_for` writer (made at its first row)."""
        w = self._row_writers.get(topic)
        if w is None:
            w = self._row_writers[topic] = self.row_writer_for(topic)
        w(topic, t, fields, values)

    def row_writer_for(self, topic: str) -> Callable[[str, float, tuple[str, ...], Sequence[float]], None]:
        """:meth:`write_row` for ``topic``'s rows only (flightsim.log.sink.row_writer), with the
        topic's channel and the batch's buffers bound once: the loop's per-tick rows. The topic
        argument it is called with is ignored (it is the bound one)."""
        cids, marks, vals = self._cids, self._marks, self._vals
        append, extend = cids.append, vals.extend
        # the fields tuple, its length and the flagged id of the channel's rows, from the first row on
        # (_row_channel checks a row whose fields object or length is not these)
        known: tuple[str, ...] | None = None
        n = cid = -1

        def write_row(_topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
            nonlocal known, n, cid
            if fields is not known or len(values) != n:
                cid, known = self._row_channel(topic, fields, values)
                n = len(known)
            if t != self._t:
                self._t = t
                marks.extend((len(cids), self.t0_ns + int(round(t * 1e9))))  # log_time_ns
            extend(values)
            append(cid)
            if len(cids) >= BATCH_MESSAGES:
                self._ship()

        return write_row

    def _row_channel(self, topic: str, fields: tuple[str, ...], values: Sequence[float]) -> tuple[int, tuple[str, ...]]:
        """The first row of a topic (registers its channel if no record came first and tells the
        writer its fields), or a row whose fields tuple is another object (the same names are
        accepted, other names are an error: a channel has one schema)."""
        fields = tuple(fields)
        if len(values) != len(fields):
            raise ValueError(f"{self.path}: topic {topic}: {len(values)} values for {len(fields)} fields")
        for f, v in zip(fields, values):  # checked on a topic's first row (later ones are packed as they come)
            if not isinstance(v, float):  # a bool or an int would be written as 1.0
                raise ValueError(f"{self.path}: topic {topic}: field {f}: a row holds floats, got {type(v).__name__}")
        row = self._rows.get(topic)
        if row is not None:
            if row[1] != fields:
                raise ValueError(f"{self.path}: topic {topic}: row fields changed from {row[1]} to {fields}")
            row = self._rows[topic] = (row[0], fields)  # this tuple object from now on
            return row
        cid = self._channels.get(topic)
        if cid is None:
            cid = self._channel(topic, dict(zip(fields, values)))
        self._back.row_fields(cid, fields)
        row = self._rows[topic] = (cid | ROW_FLAG, fields)
        return row

    def derived_writer(self, topic: str, factory: str, args: tuple) -> Callable[[float], None] | None:
        """A writer of ``topic``'s messages that the writer derives from the row written just before
        each (this sink's last :meth:`write_row` or row writer call): ``emit(t)`` queues one at sim
        time t, and the writer makes its payload with ``module:function(*args)`` (``factory``), an
        encoder called as ``encoder(fields, floats, log_time_ns)`` that returns the JSON payload,
        the bytes :meth:`write` would store for the record it stands for (``orjson.dumps`` of it). The loop's
        thread then does no encoding for such a topic (the Foxglove tf and fix). None until ``topic``
        has a channel (its first message goes through :meth:`write`, which registers it)."""
        cid = self._channels.get(topic)
        if cid is None:
            return None
        self._back.derived(cid, factory, tuple(args))
        cids, marks = self._cids, self._marks
        flagged = cid | DERIVED_FLAG

        def emit(t: float) -> None:
            if t != self._t:
                self._t = t
                marks.extend((len(cids), self.t0_ns + int(round(t * 1e9))))  # log_time_ns
            cids.append(flagged)
            if len(cids) >= BATCH_MESSAGES:
                self._ship()

        return emit

    def metadata(self, name: str, data: dict[str, str]) -> None:
        self._ship()
        self._back.call("add_metadata", name, {k: str(v) for k, v in data.items()})

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        self._ship()
        self._back.call("add_attachment", self.t0_ns, self.t0_ns, name, media_type, bytes(data))

    def close(self) -> None:
        """Send what is pending, finish the file (summary, footer), wait for the writer and rename the
        file into place; raises :class:`WriterError` if the writer failed (a failed write only if it
        was not raised before). Idempotent."""
        if self._closed:
            return
        self._closed = True
        try:
            try:
                self._ship()
            finally:
                self._back.close()
        except BaseException:
            self._place()
            raise
        self._place()
        if self._failed is None and self._back.failure() is not None:
            self._failed = self._failed_unraised or _os_failure(self.path, self._back.failure())
            raise self._failed

    def _place(self) -> None:
        """Rename the finished (or, after a failure, the readable part of the) file into place; after
        a failure that left nothing readable (:func:`holds_an_mcap_start`), remove it instead: no file
        takes the log's place (a file already there is kept), and the failure's message says so."""
        if self._tmp is None or not self._tmp.exists():
            return
        err = self._back.failure()
        if err is not None and not holds_an_mcap_start(self._tmp):
            self._tmp.unlink(missing_ok=True)
            self.placed = False
            msg = f"{self.path}: cannot write the log: {_why(err)}; nothing readable was written, so no log is there"
            if self._failed is not None:  # (raised already; its message now says what became of the file)
                self._failed.args = (msg,)
            else:
                self._failed_unraised = WriterError(msg)
            return
        try:
            self.path, self.previous = files.publish(self._tmp, self.path, self.exists)
        except OSError as e:
            raise WriterError(f"{self.path}: cannot move the log into place from {self._tmp}: {e}") from None
