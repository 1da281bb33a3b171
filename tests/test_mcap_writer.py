"""flightsim's MCAP writer, read back by the independent ``mcap`` package (CRCs validated), both
through the summary and indexes (seeking) and as a plain stream."""

import io

import pytest
from mcap.reader import NonSeekingReader, SeekingReader
from mcap.records import Chunk, ChunkIndex, DataEnd, Footer, MessageIndex
from mcap.stream_reader import StreamReader

from flightsim.log.mcap_writer import McapWriter


def write_file(chunk_size: int, n: int = 500) -> tuple[bytes, list[tuple[str, int, bytes]]]:
    buf = io.BytesIO()
    w = McapWriter(buf, chunk_size=chunk_size, profile="p", library="flightsim-test")
    s1 = w.register_schema("a.A", "jsonschema", b'{"type":"object"}')
    s2 = w.register_schema("b.B", "jsonschema", b"{}")
    c1 = w.register_channel("/a", "json", s1)
    c2 = w.register_channel("/b", "json", s2, {"k": "v"})
    sent = []
    for k in range(n):
        t = 1_000_000_000 + k * 2_000_000
        d = b'{"k":%d}' % k
        w.add_message(c1, t, d, t, k)
        sent.append(("/a", t, d))
        if k % 3 == 0:
            w.add_message(c2, t, d + b" ", t, k // 3)
            sent.append(("/b", t, d + b" "))
        if k == n // 2:
            w.add_metadata("run", {"x": "1", "y": "two"})
            w.add_attachment(5, 6, "scenario.yaml", "application/yaml", b"name: x\n")
    w.finish()
    w.finish()  # idempotent
    return buf.getvalue(), sent


@pytest.mark.parametrize("chunk_size", [1 << 20, 700, 64])
def test_written_file_reads_back_exactly(chunk_size):
    data, sent = write_file(chunk_size)
    for cls in (SeekingReader, NonSeekingReader):
        r = cls(io.BytesIO(data), validate_crcs=True)
        got = [(ch.topic, m.log_time, bytes(m.data)) for _, ch, m in r.iter_messages(log_time_order=False)]
        assert sorted(got) == sorted(sent)
    assert SeekingReader(io.BytesIO(data)).get_header().library == "flightsim-test"
    r = SeekingReader(io.BytesIO(data), validate_crcs=True)
    s = r.get_summary()
    st = s.statistics
    assert st.message_count == len(sent) and st.channel_count == 2 and st.schema_count == 2
    assert st.attachment_count == 1 and st.metadata_count == 1
    assert st.message_start_time == 1_000_000_000 and st.message_end_time == sent[-1][1]
    assert st.channel_message_counts == {0: 500, 1: 167}
    assert st.chunk_count == len(s.chunk_indexes) >= (1 if chunk_size > 10_000 else 10)
    assert {c.topic for c in s.channels.values()} == {"/a", "/b"} and s.channels[1].metadata == {"k": "v"}
    md = list(r.iter_metadata())
    assert [(m.name, m.metadata) for m in md] == [("run", {"x": "1", "y": "two"})]
    att = list(r.iter_attachments())
    assert [(a.name, a.media_type, bytes(a.data), a.log_time, a.create_time) for a in att] == [
        ("scenario.yaml", "application/yaml", b"name: x\n", 5, 6)
    ]
    # time-windowed reads go through the chunk indexes
    t_lo, t_hi = 1_000_000_000 + 100 * 2_000_000, 1_000_000_000 + 120 * 2_000_000
    win = [m.log_time for _, _, m in r.iter_messages(topics=["/a"], starting_at=t_lo, ending_before=t_hi)]
    assert win == [t for tp, t, _ in sent if tp == "/a" and t_lo <= t < t_hi]


def test_indexes_point_at_their_records():
    data, _ = write_file(700)
    recs = list(StreamReader(io.BytesIO(data), emit_chunks=True, validate_crcs=True).records)
    chunks = [r for r in recs if isinstance(r, Chunk)]
    assert chunks and all(c.compression == "zstd" for c in chunks)
    assert any(isinstance(r, MessageIndex) for r in recs) and isinstance(recs[-1], Footer)
    assert any(isinstance(r, DataEnd) and r.data_section_crc != 0 for r in recs)
    for ci in (r for r in recs if isinstance(r, ChunkIndex)):
        view = io.BytesIO(data[ci.chunk_start_offset : ci.chunk_start_offset + ci.chunk_length])
        assert view.read(1) == b"\x06"  # a chunk record starts there
        for off in ci.message_index_offsets.values():
            assert data[off : off + 1] == b"\x07"


def test_same_calls_give_the_same_bytes():
    assert write_file(700)[0] == write_file(700)[0]


def test_an_empty_file_is_valid():
    buf = io.BytesIO()
    McapWriter(buf).finish()
    r = SeekingReader(io.BytesIO(buf.getvalue()), validate_crcs=True)
    assert list(r.iter_messages()) == [] and r.get_summary().statistics.message_count == 0


def _per_message(chunk_size: int, batches: list, schema_after: int) -> bytes:
    """The file of ``batches`` (channel ids, marks, payloads) written one ``add_message`` at a time,
    as add_json_messages documents it: each message at the last mark at or before it, its sequence
    number the count of its channel so far; a schema and a channel registered after batch
    ``schema_after``."""
    buf = io.BytesIO()
    w = McapWriter(buf, chunk_size=chunk_size)
    sid = w.register_schema("a.A", "jsonschema", b"{}")
    for topic in ("/a", "/b", "/c"):
        w.register_channel(topic, "json", sid)
    counts: dict[int, int] = {}
    ts = 0
    for b, (cids, marks, payloads) in enumerate(batches):
        at = dict(zip(marks[0::2], marks[1::2]))
        for i, (cid, data) in enumerate(zip(cids, payloads)):
            ts = at.get(i, ts)
            w.add_message(cid, ts, data, ts, counts.get(cid, 0))
            counts[cid] = counts.get(cid, 0) + 1
        if b == schema_after:
            w.register_channel("/d", "json", w.register_schema("d.D", "jsonschema", b'{"x": 1}' * 40))
    w.finish()
    return buf.getvalue()


def _batched(chunk_size: int, batches: list, schema_after: int) -> bytes:
    buf = io.BytesIO()
    w = McapWriter(buf, chunk_size=chunk_size)
    sid = w.register_schema("a.A", "jsonschema", b"{}")
    for topic in ("/a", "/b", "/c"):
        w.register_channel(topic, "json", sid)
    for b, batch in enumerate(batches):
        w.add_json_messages(*batch)
        if b == schema_after:
            w.register_channel("/d", "json", w.register_schema("d.D", "jsonschema", b'{"x": 1}' * 40))
    w.finish()
    return buf.getvalue()


@pytest.mark.parametrize("seed", range(4))
@pytest.mark.parametrize("chunk_size", [1 << 20, 2000, 300, 1])
def test_a_batch_gives_the_bytes_of_its_messages_one_at_a_time(seed, chunk_size):
    """McapWriter.add_json_messages (the header, sequence numbers, chunk boundaries and message indexes
    of a whole batch computed at once) against add_message per message: the same file, byte for byte,
    for batches with and without a mark at their start, empty ones, channels first seen mid-run and a
    schema record that fills a chunk between batches."""
    import random

    rng = random.Random(seed)
    batches, t = [], 10**18
    for b in range(12):
        n = rng.choice([0, 1, 2, 7, 40, 300])
        cids = [rng.choice([0, 1, 2] if b < 5 else [0, 1, 2, 3]) for _ in range(n)]
        payloads = [b'{"k":%d}' % rng.randrange(10 ** rng.randrange(1, 12)) for _ in range(n)]
        marks: list[int] = []
        for i in range(n):
            if rng.random() < 0.3 and (i > 0 or rng.random() < 0.5):
                t += rng.randrange(1, 3_000_000)
                marks += [i, t]
        batches.append((cids, marks, payloads))
    want = _per_message(chunk_size, batches, schema_after=4)
    assert _batched(chunk_size, batches, schema_after=4) == want
    r = SeekingReader(io.BytesIO(want), validate_crcs=True)
    assert r.get_summary().statistics.message_count == sum(len(b[0]) for b in batches)
