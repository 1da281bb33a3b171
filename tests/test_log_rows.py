"""Records as rows of floats (LogSink.write_row) are the records as dicts: McapSink gives the same
bytes with either writer, FoxgloveSink derives the same tf and fix, a sink without write_row gets the
dicts; the loop's row builders (margins, the reference block, the controller's telemetry row) give
the plain code's floats, bit for bit."""

import math
import random

import numpy as np
import orjson
import pytest
from mcap.reader import make_reader

from conftest import SCENARIOS, AtCall, margins_by_definition, wrapping, write_scenario
from flightsim.control import Bounds
from flightsim.log.foxglove import FoxgloveSink, GeodeticOrigin
from flightsim.log.mcap_sink import BATCH_MESSAGES, McapSink
from flightsim.log.reader import read_log
from flightsim.log.sink import LogSink, MemorySink, TeeSink, row_writer
from flightsim.margins import MARGIN_RECORD_FIELDS, margins_row
from flightsim.plants.base import COMMAND_RECORD_FIELDS, STATE_FIELDS, State
from flightsim.reference import REFERENCE_FIELDS, PiecewiseReference, ReferenceSignal
from flightsim.scenario import build_reference, load_scenario
from flightsim.sim import Simulation

SPECIAL = (math.nan, math.inf, -math.inf, -0.0, 0.0, 1e-300, 5e-324, 1.7976931348623157e308, 1 / 3)


def _rows(n: int, seed: int = 0) -> list[tuple[str, float, tuple[str, ...], tuple[float, ...]]]:
    """A stream of state and command rows, with special floats, plus plain dict records between."""
    rng = random.Random(seed)
    out = []
    for k in range(n):
        t = k * 0.002
        vals = [t] + [rng.uniform(-1e3, 1e3) for _ in STATE_FIELDS[1:]]
        if k % 17 == 3:
            vals[rng.randrange(1, len(vals))] = rng.choice(SPECIAL)
        if k == 3:
            vals[STATE_FIELDS.index("V")] = math.nan
        out.append(("/uav1/state", t, STATE_FIELDS, tuple(vals)))
        out.append(("/uav1/command", t, COMMAND_RECORD_FIELDS, (t, rng.random(), -rng.random(), 0.0, -0.0)))
        if k % 40 == 0:  # a dict record between the rows, and the same topic once as a dict
            out.append(("/note", t, None, {"text": f"k = {k}\nnext", "k": k}))
        if k == 11:
            out.append(
                ("/uav1/command", t, None, {"t": t, "thrust": 1.0, "aileron": 2.0, "elevator": 3.0, "rudder": 4.0})
            )
    return out


def _feed(sink, stream, as_rows: bool | str) -> None:
    """The stream into ``sink``: rows by ``write_row`` (True), by the per-topic writers of
    ``row_writer(sink, topic)`` ("per_topic", as the loop does), or as dicts (False)."""
    sink.metadata("run", {"seed": "1"})
    writers: dict = {}
    for topic, t, fields, vals in stream:
        if fields is None:
            sink.write(topic, t, vals)
        elif as_rows == "per_topic":
            if topic not in writers:
                writers[topic] = row_writer(sink, topic)
            writers[topic](topic, t, fields, vals)
        elif as_rows:
            sink.write_row(topic, t, fields, vals)
        else:
            sink.write(topic, t, dict(zip(fields, vals)))
    sink.close()


@pytest.mark.parametrize("writer", ["process", "inline"])
def test_mcap_rows_give_the_bytes_of_dict_records(tmp_path, writer):
    stream = _rows(3 * BATCH_MESSAGES // 2)  # several batches
    a, b, c = tmp_path / "rows.mcap", tmp_path / "dicts.mcap", tmp_path / "per_topic.mcap"
    _feed(McapSink(a, 10**18, chunk_size=4000, writer=writer), stream, True)
    _feed(McapSink(b, 10**18, chunk_size=4000, writer=writer), stream, False)
    _feed(McapSink(c, 10**18, chunk_size=4000, writer=writer), stream, "per_topic")
    assert a.read_bytes() == b.read_bytes() == c.read_bytes()
    L = read_log(a)
    assert len(L["/uav1/state"]["t"]) == 3 * BATCH_MESSAGES // 2
    assert math.isnan(L["/uav1/state"]["V"][3])  # written as null, read back as NaN
    got = L["/uav1/command"]["rudder"]
    assert got[0] == 0.0 and math.copysign(1.0, got[0]) == -1.0  # -0.0 survives the packing


def test_mcap_rows_are_checked(tmp_path):
    sink = McapSink(tmp_path / "x.mcap", 0, writer="inline")
    sink.write_row("/a", 0.0, ("t", "x"), (0.0, 1.0))
    sink.write_row("/a", 0.0, tuple(["t", "x"]), (0.0, 2.0))  # another tuple with the same names: fine
    with pytest.raises(ValueError, match="topic /a: 1 values for 2 fields"):
        sink.write_row("/a", 0.0, ("t", "x"), (0.0,))
    with pytest.raises(ValueError, match="topic /a: row fields changed"):
        sink.write_row("/a", 0.0, ("t", "y"), (0.0, 1.0))
    with pytest.raises(ValueError, match="topic /b: field s: a row holds floats, got str"):
        sink.write_row("/b", 0.0, ("t", "s"), (0.0, "text"))
    sink.close()
    assert list(read_log(tmp_path / "x.mcap")["/a"]["x"]) == [1.0, 2.0]


@pytest.mark.parametrize(("writer", "batch"), [("inline", 1024), ("process", 1024), ("inline", 7), ("process", 5)])
def test_foxglove_rows_derive_the_same_topics(tmp_path, monkeypatch, writer, batch):
    """Rows, per-topic writers (whose tf and fix the MCAP writer derives from the state rows:
    McapSink.derived_writer) and dicts give the same bytes, also with batches so small that derived
    messages start batches and their row is in the batch before."""
    import flightsim.log.mcap_sink as ms

    monkeypatch.setattr(ms, "BATCH_MESSAGES", batch)
    stream = _rows(600, seed=3)
    paths = []
    for as_rows in (True, False, "per_topic"):
        p = tmp_path / f"fox{as_rows}.mcap"
        fox = FoxgloveSink(McapSink(p, 10**18, writer=writer), 10**18, uav_ids=[1],
                           origin=GeodeticOrigin(47.0, 8.0, 400.0), dt_s=0.002)  # fmt: skip
        _feed(fox, stream, as_rows)
        paths.append(p)
    assert paths[0].read_bytes() == paths[1].read_bytes() == paths[2].read_bytes()
    L = read_log(paths[0])
    pose = [STATE_FIELDS.index(f) for f in ("north", "east", "down", "phi", "theta", "psi")]
    finite = [k for k, (topic, _, _, v) in enumerate(x for x in stream if x[0] == "/uav1/state")
              if all(math.isfinite(v[i]) for i in pose)]  # fmt: skip
    assert len(finite) < 600  # some poses are not finite: they get no tf and no fix
    assert L["/uav1/tf"].n == sum(1 for k in finite if k % 5 == 0)  # 100 Hz
    assert L["/uav1/fix"].n == sum(1 for k in finite if k % 50 == 0)  # 10 Hz


def test_sinks_without_write_row_get_the_dict():
    class Plain(LogSink):  # write alone: LogSink's default write_row hands it the dict
        def __init__(self):
            self.got = []

        def write(self, topic, t, record):
            self.got.append((topic, t, record))

        def metadata(self, name, data): ...

        def attach(self, name, data, media_type): ...

        def close(self): ...

    p, m = Plain(), MemorySink()
    row_writer(p)("/x", 0.5, ("t", "a"), (0.5, 2.0))
    TeeSink(p, m).write_row("/x", 1.0, ("t", "a"), (1.0, 3.0))
    row_writer(TeeSink(p, m), "/x")("/x", 1.5, ("t", "a"), (1.5, 4.0))  # the tee's per-topic writer
    assert p.got == [
        ("/x", 0.5, {"t": 0.5, "a": 2.0}),
        ("/x", 1.0, {"t": 1.0, "a": 3.0}),
        ("/x", 1.5, {"t": 1.5, "a": 4.0}),
    ]
    assert m.records["/x"] == [(1.0, {"t": 1.0, "a": 3.0}), (1.5, {"t": 1.5, "a": 4.0})]
    with pytest.raises(ValueError):  # a row of the wrong length is an error, not a short record
        row_writer(p)("/x", 0.5, ("t", "a"), (0.5,))


@pytest.mark.parametrize("seed", range(3))
def test_margins_row_is_the_definition(seed):
    rng = random.Random(seed)
    b = Bounds(25.0, 55.0, 0.8, 0.6, 3.0, 2.0, 2.0, 1.5)
    for k in range(200):
        vals = {f: rng.uniform(-2.0, 2.0) for f in STATE_FIELDS}
        vals["V"] = rng.uniform(20.0, 60.0)
        if k % 20 == 0:
            vals[rng.choice(["V", "phi", "q"])] = rng.choice(SPECIAL)
        s = State(**vals)
        row, want = margins_row(k * 0.002, s, b), {"t": k * 0.002, **margins_by_definition(s, b)}
        assert tuple(want) == MARGIN_RECORD_FIELDS
        assert all(a == w or (math.isnan(a) and math.isnan(w)) for a, w in zip(row, want.values(), strict=True))


def _references() -> list[PiecewiseReference]:
    refs = [build_reference(load_scenario(p).model) for p in sorted(SCENARIOS.glob("*.yaml"))]
    rng = random.Random(5)
    for rate in ((None,) * 4, (2.0, 0.05, 0.06, None)):  # random steps, close together, with and without ramps
        times = [0.0] + sorted(rng.uniform(0.1, 3.0) for _ in range(5))
        vals = [tuple(rng.uniform(-1, 1) for _ in range(4)) for _ in times]
        refs.append(PiecewiseReference(times, vals, vals[0], (2.0, 1.5, 3.0, 0.7), rate))
    return refs


@pytest.mark.parametrize("ref", _references(), ids=lambda r: f"{len(r.times)} segments")
def test_reference_block_is_the_reference_at_every_tick(ref, monkeypatch):
    dt, n = 0.002, 2600  # past every step of the random ones, and blocks that do not start at 0
    blocks = ref.block(0, 1000, dt) + ref.block(1000, 1, dt) + ref.block(1001, n - 1001, dt)
    plain = [ref(k * dt) for k in range(n)]
    assert len(blocks) == n
    for got, want in zip(blocks, plain):
        for f in REFERENCE_FIELDS:
            assert getattr(got, f) == getattr(want, f), f
    ref._kernel_args = ()  # numba missing: the block is the Python method's
    assert ref.block(7, 3, dt) == plain[7:10]


def test_the_loop_logs_what_the_plain_records_hold(tmp_path, base_scenario):
    """A fixed-time-ftc run: the rows the loop wrote (state, reference, command, margins, the
    controller's telemetry row, the actuator) are the dicts of the plain code at the last tick."""
    base_scenario["controller"] = {"name": "fixed-time-ftc"}
    base_scenario["duration_s"] = 0.1
    sim = Simulation(load_scenario(write_scenario(tmp_path, base_scenario)), MemorySink(), plant="analytic")
    res = sim.run()
    assert res.ok
    rec = sim.sink.records
    ctrl, plant = sim.controllers[0], sim.plants[0]
    t_last, tel = rec["/uav1/controller"][-1]
    assert tel == {"t": t_last, **ctrl.telemetry()} and list(tel) == ["t", *ctrl.telemetry()]
    t_act, act = rec["/uav1/actuator"][-1]
    want = {"t": t_act, **plant.actuator.as_dict(), **{f"{c}_saturated": float(v) for c, v in plant.saturated.items()}}
    assert act == want and list(act) == list(want)
    t_s, st = rec["/uav1/state"][-1]
    assert st == plant.state.as_dict() and t_s == pytest.approx(0.1)
    t_r, rf = rec["/uav1/reference"][-1]
    assert rf == {"t": t_r, **sim.parts.reference(t_r).as_dict()}


def _NanAt(inner):
    """A plant wrapper whose state turns non-finite at its 5th step (t = 0.01 s, a 100 Hz tf tick)."""
    return AtCall(inner, "step", 5, after=lambda s: State(**{**s.as_dict(), "phi": math.inf}))


def test_a_non_finite_state_on_a_tf_tick_ends_the_run_as_non_finite(tmp_path, base_scenario):
    """The loop logs the state it stops on; the Foxglove topics skip its pose (cos(inf) would raise and
    turn the stop into an error)."""
    from flightsim.log.foxglove import open_log

    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    path = tmp_path / "nan.mcap"
    sink = open_log(path, loaded.model, writer="inline")
    sim = Simulation(loaded, sink, plant="analytic", instrument=wrapping("plant", 1, _NanAt))
    res = sim.run()
    assert res.reason.value == "non_finite" and res.ticks == 5
    L = read_log(path)
    assert L["/uav1/state"].n == 6 and math.isnan(L["/uav1/state"]["phi"][-1])  # inf is written as null
    assert L["/uav1/tf"].n == 1  # t = 0 only: the pose at t = 0.01 s is not finite
    assert L["/uav2/state"].n == 5 and L["/uav2/tf"].n == 1  # the loop stopped at uav1's check


class _DictsOnly(LogSink):
    """A sink with ``write`` alone (LogSink's defaults for the rest): the loop's rows reach it as
    dict records and the Foxglove tf and fix come through ``write`` (the plain path)."""

    def __init__(self, inner):
        self.inner = inner

    def write(self, topic, t, record):
        self.inner.write(topic, t, record)

    def metadata(self, name, data):
        self.inner.metadata(name, data)

    def attach(self, name, data, media_type):
        self.inner.attach(name, data, media_type)

    def close(self):
        self.inner.close()


@pytest.mark.parametrize("writer", ["process", "inline"])
def test_the_fast_log_is_the_plain_log_byte_for_byte(tmp_path, base_scenario, writer):
    """A fixed-time-ftc run logged through rows, per-topic writers and reference blocks gives the
    same MCAP bytes as the plain path: dict records only and the reference by its Python method."""
    from flightsim.log.foxglove import FoxgloveSink

    base_scenario["controller"] = {"name": "fixed-time-ftc"}
    base_scenario["duration_s"] = 0.6
    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    sc = loaded.model
    paths = {}
    for mode in ("fast", "plain"):
        paths[mode] = tmp_path / f"{mode}.mcap"
        mcap = McapSink(paths[mode], 10**18, writer=writer)
        fox = FoxgloveSink.for_scenario(mcap if mode == "fast" else _DictsOnly(mcap), sc, 10**18)
        ref = None if mode == "fast" else _PerTick(build_reference(sc))  # plain: one call per tick
        sim = Simulation(loaded, fox, plant="analytic", reference=ref)
        assert sim.run().ok
    assert paths["fast"].read_bytes() == paths["plain"].read_bytes()
    assert read_log(paths["fast"])["/uav2/controller"].n == 300  # a record per control tick


class _PerTick(ReferenceSignal):
    """A reference with the interface's default block(): one ``__call__`` per tick."""

    def __init__(self, inner: ReferenceSignal) -> None:
        self.inner = inner

    def __call__(self, t: float):
        return self.inner(t)


def test_run_log_sink_rows_are_its_dict_records():
    """RunLogSink packs rows straight into its float blocks: the RunLog equals the one built from
    the same records as dicts (more than one block, special floats, a dict record of the same topic
    between the rows, a skipped topic)."""
    from flightsim.log.reader import RunLogSink

    stream = _rows(5000, seed=7)  # > 4096 rows per topic: several blocks
    logs = []
    for as_rows in (True, False, "per_topic"):
        sink = RunLogSink(t0_ns=10**18, topics=("state", "command"))
        _feed(sink, stream + [("/uav1/margins", 1.0, MARGIN_RECORD_FIELDS, (1.0,) * 10)], as_rows)
        logs.append(sink.log())
    for L in logs[1:]:
        assert sorted(L.topics) == sorted(logs[0].topics) == ["/uav1/command", "/uav1/state"]
        for topic in L.topics:
            a, b = logs[0][topic], L[topic]
            assert list(a) == list(b)
            assert (logs[0].log_time_ns[topic] == L.log_time_ns[topic]).all()
            for f in a:
                assert np.array_equal(a[f], b[f], equal_nan=True), (topic, f)
    assert logs[0]["/uav1/state"].n == 5000


def test_a_derived_message_needs_a_row_before_it():
    from array import array

    from flightsim.log.mcap_sink import DERIVED_FLAG, _BatchDecoder

    dec = _BatchDecoder()
    dec.add_derived(0, "flightsim.log.foxglove_messages:tf_encoder", (1,))
    with pytest.raises(ValueError, match="derived message on channel 0 before any row"):
        dec.payloads(array("H", [DERIVED_FLAG]), array("q", [0, 10**18]), array("d"), b"")


@pytest.mark.parametrize("seed", range(3))
def test_the_writers_row_encoding_is_the_dict_encoding_message_by_message(seed):
    """_BatchDecoder.payloads encodes a batch's rows a channel at a time (the numbers of one array
    through orjson, the keys put in); against the definition written per message here: each row
    ``orjson.dumps(dict(zip(fields, row)))`` (a repeated field name keeps one key, the dict's), each
    derived message its encoder on the last row before it (from an earlier batch too) at its log
    time, each plain message as sent. Special floats, one-field rows and channels of several widths
    interleaved, a field name that holds "},{", over several batches."""
    from array import array

    from flightsim.log.foxglove_messages import tf_encoder
    from flightsim.log.mcap_sink import DERIVED_FLAG, ROW_FLAG, _BatchDecoder

    rng = random.Random(seed)
    chans = {0: STATE_FIELDS, 1: ("t",), 2: ("t", "x", "t", "y"), 3: COMMAND_RECORD_FIELDS, 6: ("t", "a},{b", "c")}
    dec = _BatchDecoder()
    for c, f in chans.items():
        dec.rows[c] = f
    dec.add_derived(5, "flightsim.log.foxglove_messages:tf_encoder", (2,))
    tf = tf_encoder(2)
    last_state, ts = None, 0
    for _ in range(6):
        cids, marks, vals, plain, want = array("H"), array("q"), array("d"), b"", []
        for i in range(rng.randrange(0, 200)):
            if rng.random() < 0.2:
                ts += rng.randrange(1, 10**7)
                marks.extend((i, ts))
            kind = 0.0 if i == 0 else rng.random()  # a batch that starts with a tf: the last batch's row
            if kind < 0.15 and last_state is not None:  # a tf from the last state row
                cids.append(5 | DERIVED_FLAG)
                want.append(tf(STATE_FIELDS, last_state, ts))
            elif kind < 0.25:
                data = orjson.dumps({"text": f"note {i}", "k": [i, None]})
                cids.append(4)
                plain += data + b"\n"
                want.append(data)
            else:
                c = rng.choice(list(chans))
                row = [rng.uniform(-1e6, 1e6) if rng.random() < 0.8 else rng.choice(SPECIAL) for _ in chans[c]]
                # a derived message is made from the row just before it, of whatever channel: here only
                # a finite state row is followed by one (the loop's case)
                last_state = row if c == 0 and all(map(math.isfinite, row)) else None
                cids.append(c | ROW_FLAG)
                vals.extend(row)
                want.append(orjson.dumps(dict(zip(chans[c], row))))
        got_c, got = dec.payloads(cids, marks, vals, plain)
        assert list(got_c) == [c & (DERIVED_FLAG - 1) for c in cids]
        assert got == want


def test_derived_messages_are_the_tf_and_fix_of_the_row_before(tmp_path):
    """McapSink.derived_writer: each queued message is the encoder's JSON of the last row, at the log
    time of its sim time; before the topic has a channel there is no derived writer."""
    from flightsim.log.foxglove_messages import location_fix, pose_transform

    origin = GeodeticOrigin(47.0, 8.0, 400.0)
    sink = McapSink(tmp_path / "d.mcap", 10**18, writer="process")
    assert sink.derived_writer("/uav2/tf", "flightsim.log.foxglove_messages:tf_encoder", (2,)) is None
    rng = random.Random(5)
    states = [[k * 0.002] + [rng.uniform(-3.0, 3.0) for _ in STATE_FIELDS[1:]] for k in range(40)]
    sink.write_row("/uav2/state", 0.0, STATE_FIELDS, states[0])
    pose = [states[0][STATE_FIELDS.index(f)] for f in ("north", "east", "down", "phi", "theta", "psi")]
    sink.write("/uav2/tf", 0.0, pose_transform(2, *pose, 10**18))
    sink.write("/uav2/fix", 0.0, location_fix(2, dict(zip(STATE_FIELDS, states[0])), origin, 10**18))
    tf = sink.derived_writer("/uav2/tf", "flightsim.log.foxglove_messages:tf_encoder", (2,))
    fix = sink.derived_writer("/uav2/fix", "flightsim.log.foxglove_messages:fix_encoder", (2, *origin.degrees_m))
    for row in states[1:]:
        sink.write_row("/uav2/state", row[0], STATE_FIELDS, row)
        tf(row[0])
        fix(row[0])
    sink.close()
    with (tmp_path / "d.mcap").open("rb") as f:
        got = {}
        for _, ch, m in make_reader(f).iter_messages(log_time_order=False):
            got.setdefault(ch.topic, []).append((m.log_time, orjson.loads(m.data)))
    assert len(got["/uav2/tf"]) == len(got["/uav2/fix"]) == 40
    for k, row in enumerate(states):
        ns = 10**18 + int(round(row[0] * 1e9))
        p = [row[STATE_FIELDS.index(f)] for f in ("north", "east", "down", "phi", "theta", "psi")]
        assert got["/uav2/tf"][k] == (ns, orjson.loads(orjson.dumps(pose_transform(2, *p, ns))))
        want_fix = location_fix(2, dict(zip(STATE_FIELDS, row)), origin, ns)
        assert got["/uav2/fix"][k] == (ns, orjson.loads(orjson.dumps(want_fix)))


def test_channel_ids_stay_below_the_batch_flags(tmp_path, monkeypatch):
    import flightsim.log.mcap_sink as ms

    monkeypatch.setattr(ms, "DERIVED_FLAG", 3)
    sink = McapSink(tmp_path / "c.mcap", 0, writer="inline")
    for k in range(3):
        sink.write(f"/t{k}", 0.0, {"x": 1.0})
    with pytest.raises(ValueError, match=r"c\.mcap: topic /t3: more than 3 channels"):
        sink.write("/t3", 0.0, {"x": 1.0})
