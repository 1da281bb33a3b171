"""A small, fast MCAP writer (https://mcap.dev/spec): chunked, zstd-compressed, indexed, with a
summary section (schemas, channels, statistics, chunk, attachment and metadata indexes, summary
offsets) so that readers can seek.

Why not the ``mcap`` package's writer: it builds every record field by field in Python, about
15 us per message on this machine, which made writing the log the largest cost of a run
(docs/performance.md). Here a message record is one ``struct.pack`` and a bytes append. The
``mcap`` package stays the reader (``flightsim.log.reader``) and the tests read every file this
writer writes with it, CRCs validated. Output is a pure function of the calls made, so the same
run gives the same bytes.

A write that fails (disk full, a bad device: ``OSError``) leaves the file cut back to the end of the
last complete record and the writer in a failed state (:attr:`McapWriter.failed`): messages are
dropped from then on, metadata and attachments are still tried, and :meth:`McapWriter.finish` ends the
file without a summary (the data end, a footer, the magic), so what was written stays a readable MCAP;
if even that fails the file ends at the last complete record (readers that stream read it).
"""

from __future__ import annotations

import struct
import zlib
from collections.abc import Sequence
from typing import BinaryIO

import zstandard

MAGIC = b"\x89MCAP0\r\n"

# opcodes (MCAP spec, "Records")
HEADER, FOOTER, SCHEMA, CHANNEL, MESSAGE, CHUNK, MESSAGE_INDEX, CHUNK_INDEX = 1, 2, 3, 4, 5, 6, 7, 8
ATTACHMENT, ATTACHMENT_INDEX, STATISTICS, METADATA, METADATA_INDEX, SUMMARY_OFFSET, DATA_END = range(9, 16)

_REC = struct.Struct("<BQ")  # opcode, content length
_MSG = struct.Struct("<BQHIQQ")  # message record prefix: opcode, length, channel, sequence, log, publish
_MSG_FIXED = 2 + 4 + 8 + 8
_MSG_HEAD = struct.Struct("<BQHIQ")  # what add_messages reads of each record: opcode, length, channel, seq, log


def _s(x: str) -> bytes:
    b = x.encode()
    return struct.pack("<I", len(b)) + b


def _map_ss(m: dict[str, str]) -> bytes:
    body = b"".join(_s(k) + _s(v) for k, v in m.items())
    return struct.pack("<I", len(body)) + body


def _record(op: int, content: bytes) -> bytes:
    return _REC.pack(op, len(content)) + content


def message_record(channel_id: int, sequence: int, log_time: int, data: bytes) -> bytes:
    """A complete MESSAGE record (publish time = log time), as :meth:`McapWriter.add_message` writes it."""
    return _MSG.pack(MESSAGE, _MSG_FIXED + len(data), channel_id, sequence, log_time, log_time) + data


#: zstd level of the chunks. Level 1 against 3 on Task 1's log (measured here): half the compression
#: time (3.1 against 6.0 ms per MiB of chunk) and a smaller file (11.0 against 12.1 MB; these JSON
#: records compress better at 1).
ZSTD_LEVEL = 1


class McapWriter:
    """Writes an MCAP file to the binary stream ``f`` (see module docstring).

    ``chunk_size``: uncompressed bytes of records per chunk before it is compressed and written.
    Messages must be added in non-decreasing log time per channel for the indexes to be useful
    (the simulation loop writes them so)."""

    def __init__(self, f: BinaryIO, chunk_size: int = 1 << 20, profile: str = "", library: str = "flightsim") -> None:
        self._f = f
        self._pos = 0
        self._crc = 0  # CRC32 of the data section, updated on every write
        self.chunk_size = chunk_size
        self._zstd = zstandard.ZstdCompressor(level=ZSTD_LEVEL)
        self._schemas: list[bytes] = []  # summary copies of the records
        self._channels: list[bytes] = []
        self._chunk_indexes: list[bytes] = []
        self._attachment_indexes: list[bytes] = []
        self._metadata_indexes: list[bytes] = []
        self._n_schemas = 0
        self._n_channels = 0
        self._counts: dict[int, int] = {}
        self._t_min: int | None = None
        self._t_max = 0
        self._n_attach = self._n_meta = self._n_chunks = 0
        self._finished = False
        self.failed: OSError | None = None  # the first write that failed (module docstring)
        self._batch_ts = 0  # the log time the last add_json_messages batch ended with (ns)
        self._new_chunk()
        try:
            self._out(MAGIC)
            self._out(_record(HEADER, _s(profile) + _s(library)))
        except OSError:
            pass  # self.failed holds it (module docstring)

    # -- low level -------------------------------------------------------------------------------
    def _write(self, b: bytes) -> None:
        """Write all of ``b`` (a raw file may take part of it per call); on OSError cut the file
        back to the last complete record (``self._pos``) and enter the failed state."""
        try:
            view, done = memoryview(b), 0
            while done < len(view):
                n = self._f.write(view[done:])
                done += len(view) - done if n is None else n
        except OSError as e:
            if self.failed is None:
                self.failed = e
            try:
                self._f.seek(self._pos)
                self._f.truncate(self._pos)
            except (OSError, ValueError):  # pragma: no cover - a stream that cannot seek
                pass
            raise

    def _out(self, b: bytes) -> None:
        self._write(b)
        self._pos += len(b)
        self._crc = zlib.crc32(b, self._crc)

    def _new_chunk(self) -> None:
        self._buf: list[bytes] = []
        self._buf_len = 0
        self._index: dict[int, list[int]] = {}  # channel -> flat [log_time, offset, ...]
        self._c_min: int | None = None
        self._c_max = 0

    def _chunk_add(self, rec: bytes) -> None:
        self._buf.append(rec)
        self._buf_len += len(rec)

    def _flush_chunk(self) -> None:
        if not self._buf:
            return
        if self.failed is not None:  # messages after a failed write are dropped
            self._new_chunk()
            return
        data = b"".join(self._buf)
        compressed = self._zstd.compress(data)
        t0 = self._c_min if self._c_min is not None else 0
        content = (
            struct.pack("<QQQI", t0, self._c_max, len(data), zlib.crc32(data))
            + _s("zstd")
            + struct.pack("<Q", len(compressed))
            + compressed
        )
        chunk_start = self._pos
        self._out(_record(CHUNK, content))
        chunk_len = self._pos - chunk_start
        idx_start = pos = self._pos
        offsets, recs = [], []
        for cid in sorted(self._index):  # the message indexes, written at once
            flat = self._index[cid]
            offsets.append((cid, pos))
            body = struct.pack(f"<{len(flat)}Q", *flat)
            recs.append(_record(MESSAGE_INDEX, struct.pack("<HI", cid, len(body)) + body))
            pos += len(recs[-1])
        if recs:
            self._out(b"".join(recs))
        idx_len = self._pos - idx_start
        off_map = b"".join(struct.pack("<HQ", c, o) for c, o in offsets)
        self._chunk_indexes.append(
            _record(
                CHUNK_INDEX,
                struct.pack("<QQQQ", t0, self._c_max, chunk_start, chunk_len)
                + struct.pack("<I", len(off_map))
                + off_map
                + struct.pack("<Q", idx_len)
                + _s("zstd")
                + struct.pack("<QQ", len(compressed), len(data)),
            )
        )
        self._n_chunks += 1
        if self._index:  # the statistics' time range covers messages only
            self._t_min = t0 if self._t_min is None else min(self._t_min, t0)
            self._t_max = max(self._t_max, self._c_max)
        self._new_chunk()

    # -- the API -----------------------------------------------------------------------------------
    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        self._n_schemas += 1
        sid = self._n_schemas
        rec = _record(SCHEMA, struct.pack("<H", sid) + _s(name) + _s(encoding) + struct.pack("<I", len(data)) + data)
        self._schemas.append(rec)
        self._chunk_add(rec)
        return sid

    def register_channel(
        self, topic: str, message_encoding: str, schema_id: int, metadata: dict[str, str] | None = None
    ) -> int:
        cid = self._n_channels
        self._n_channels += 1
        rec = _record(
            CHANNEL,
            struct.pack("<HH", cid, schema_id) + _s(topic) + _s(message_encoding) + _map_ss(metadata or {}),
        )
        self._channels.append(rec)
        self._chunk_add(rec)
        self._counts[cid] = 0
        return cid

    def add_message(self, channel_id: int, log_time: int, data: bytes, publish_time: int, sequence: int = 0) -> None:
        idx = self._index.get(channel_id)
        if idx is None:
            idx = self._index[channel_id] = []
        n = self._buf_len
        idx += (log_time, n)
        rec = _MSG.pack(MESSAGE, _MSG_FIXED + len(data), channel_id, sequence, log_time, publish_time) + data
        self._buf.append(rec)
        self._buf_len = n + len(rec)
        if self._c_min is None or log_time < self._c_min:
            self._c_min = log_time
        if log_time > self._c_max:
            self._c_max = log_time
        self._counts[channel_id] += 1
        if self._buf_len >= self.chunk_size:
            self._flush_chunk()

    def add_json_messages(self, cids: Sequence[int], marks: Sequence[int], payloads: Sequence[bytes]) -> None:
        """Add messages given as their channel ids, log-time marks and payloads: the same file as
        ``add_message(cid, ts, data, ts, sequence)`` for each in turn, with ``sequence`` the number of
        messages already added on that channel (0, 1, ... per channel) and ``ts`` (ns) the log time of
        the last mark at or before the message. ``marks`` is flat: (index in this batch, log time)
        pairs in increasing index; a batch without a mark at 0 continues the previous batch's log
        time. The writer side of :class:`flightsim.log.mcap_sink.McapSink`."""
        index, counts, buf = self._index, self._counts, self._buf
        n = self._buf_len
        c_min, c_max = self._c_min, self._c_max
        size = self.chunk_size
        pack = _MSG.pack
        ts = self._batch_ts
        mi, nm = 0, len(marks)
        at = marks[0] if nm else -1
        for i, cid in enumerate(cids):
            if i == at:
                ts = marks[mi + 1]
                mi += 2
                at = marks[mi] if mi < nm else -1
            data = payloads[i]
            idx = index.get(cid)
            if idx is None:
                idx = index[cid] = []
            idx += (ts, n)
            seq = counts[cid]
            counts[cid] = seq + 1
            m = _MSG_FIXED + len(data)
            buf.append(pack(MESSAGE, m, cid, seq, ts, ts))
            buf.append(data)
            n += 9 + m
            if c_min is None or ts < c_min:
                c_min = ts
            if ts > c_max:
                c_max = ts
            if n >= size:
                self._buf_len, self._c_min, self._c_max = n, c_min, c_max
                self._flush_chunk()
                index, buf, n, c_min, c_max = self._index, self._buf, 0, None, 0
        self._buf_len, self._c_min, self._c_max = n, c_min, c_max
        self._batch_ts = ts

    def add_messages(self, records: bytes) -> None:
        """Add a batch of complete MESSAGE records (``message_record`` of each, concatenated): the same
        file as calling :meth:`add_message` for each in turn (the same chunk boundaries, indexes and
        statistics), with the records' bytes taken as they are. This is the writer side of
        :class:`flightsim.log.mcap_sink.McapSink`, whose loop thread frames the records."""
        view = memoryview(records)
        head = _MSG_HEAD.unpack_from
        index, counts = self._index, self._counts
        end = len(records)
        o = span = 0  # span: start of the records not yet appended to the chunk buffer
        n = self._buf_len
        c_min, c_max = self._c_min, self._c_max
        size = self.chunk_size
        while o < end:
            op, length, cid, _, log_time = head(records, o)
            if op != MESSAGE:
                raise ValueError(f"add_messages: record at offset {o} has opcode {op}, not a message")
            idx = index.get(cid)
            if idx is None:
                idx = index[cid] = []
            idx += (log_time, n)
            o += 9 + length
            n += 9 + length
            if c_min is None or log_time < c_min:
                c_min = log_time
            if log_time > c_max:
                c_max = log_time
            counts[cid] += 1
            if n >= size:
                self._buf.append(view[span:o])
                self._buf_len, self._c_min, self._c_max = n, c_min, c_max
                self._flush_chunk()
                index, n, c_min, c_max, span = self._index, 0, None, 0, o
        if o != end:
            raise ValueError("add_messages: the last record is cut short")
        if span < end:
            self._buf.append(view[span:end])
        self._buf_len, self._c_min, self._c_max = n, c_min, c_max

    def add_metadata(self, name: str, metadata: dict[str, str]) -> None:
        self._flush_chunk()  # metadata and attachments go between chunks
        start = self._pos
        self._out(_record(METADATA, _s(name) + _map_ss(metadata)))
        self._metadata_indexes.append(_record(METADATA_INDEX, struct.pack("<QQ", start, self._pos - start) + _s(name)))
        self._n_meta += 1

    def add_attachment(self, log_time: int, create_time: int, name: str, media_type: str, data: bytes) -> None:
        self._flush_chunk()
        body = struct.pack("<QQ", log_time, create_time) + _s(name) + _s(media_type) + struct.pack("<Q", len(data))
        body += data
        content = body + struct.pack("<I", zlib.crc32(body))
        start = self._pos
        self._out(_record(ATTACHMENT, content))
        self._attachment_indexes.append(
            _record(
                ATTACHMENT_INDEX,
                struct.pack("<QQQQQ", start, self._pos - start, log_time, create_time, len(data))
                + _s(name)
                + _s(media_type),
            )
        )
        self._n_attach += 1

    def finish(self) -> None:
        """Write the last chunk, the data end, the summary, the footer and the closing magic."""
        if self._finished:
            return
        self._finished = True
        self._flush_chunk()
        self._out(_record(DATA_END, struct.pack("<I", self._crc)))
        summary_start = self._pos
        summary_crc = 0
        if self.failed is not None:  # no summary: its counts would include the dropped messages
            head = _REC.pack(FOOTER, 20) + struct.pack("<QQ", 0, 0)
            self._write(head + struct.pack("<I", zlib.crc32(head)) + MAGIC)
            self._f.flush()
            return

        def out_summary(b: bytes) -> None:
            nonlocal summary_crc
            self._write(b)
            self._pos += len(b)
            summary_crc = zlib.crc32(b, summary_crc)

        groups: list[tuple[int, int, int]] = []
        n_msgs = sum(self._counts.values())
        t_min = self._t_min if self._t_min is not None else 0
        t_max = self._t_max
        cmap = b"".join(struct.pack("<HQ", c, n) for c, n in sorted(self._counts.items()))
        stats = _record(
            STATISTICS,
            struct.pack("<QH", n_msgs, self._n_schemas)
            + struct.pack("<IIII", self._n_channels, self._n_attach, self._n_meta, self._n_chunks)
            + struct.pack("<QQ", t_min, t_max)
            + struct.pack("<I", len(cmap))
            + cmap,
        )
        for op, recs in (
            (SCHEMA, self._schemas),
            (CHANNEL, self._channels),
            (STATISTICS, [stats]),
            (CHUNK_INDEX, self._chunk_indexes),
            (ATTACHMENT_INDEX, self._attachment_indexes),
            (METADATA_INDEX, self._metadata_indexes),
        ):
            if not recs:
                continue
            start = self._pos
            for r in recs:
                out_summary(r)
            groups.append((op, start, self._pos - start))
        summary_offset_start = self._pos
        for op, start, length in groups:
            out_summary(_record(SUMMARY_OFFSET, struct.pack("<BQQ", op, start, length)))
        if not groups:
            summary_start = 0
        if summary_offset_start == self._pos:
            summary_offset_start = 0
        # the footer's CRC covers the summary and the footer up to (not including) the CRC itself
        head = _REC.pack(FOOTER, 20) + struct.pack("<QQ", summary_start, summary_offset_start)
        summary_crc = zlib.crc32(head, summary_crc)
        self._write(head + struct.pack("<I", summary_crc) + MAGIC)
        self._f.flush()
