"""McapSink's two writers (a child process fed through a pipe, and inline): the same bytes as the
plain McapWriter calls, a complete and readable log after a run that fails, and the writer's own
failures surfacing in the run's process."""

import io
import subprocess
import textwrap

import pytest
from mcap.reader import SeekingReader

from conftest import PYTHON, AtCall, raising, wrapping, write_scenario
from flightsim.log.mcap_sink import BATCH_MESSAGES, McapSink, WriterError, log_time_ns
from flightsim.log.mcap_writer import McapWriter
from flightsim.log.reader import read_log
from flightsim.scenario import load_scenario
from flightsim.sim import EndReason, Simulation


def _records(n: int) -> list[tuple[str, float, dict]]:
    out = []
    for k in range(n):
        t = k * 0.002
        out.append(("/uav1/state", t, {"t": t, "V": 40.0 + 1e-3 * k, "phi": float("nan") if k == 7 else -0.25}))
        if k % 3 == 0:
            out.append(("/uav1/command", t, {"t": t, "thrust": 12.5 * k, "aileron": float("inf")}))
        if k % 500 == 7:  # a string with newlines (the batch joins payloads with b"\n"), a new channel late
            out.append((f"/note{k // 1000}", t, {"text": f"line 1\nline 2 {k}\r\n\\n", "k": k}))
    return out


def _write(sink: McapSink, recs: list[tuple[str, float, dict]]) -> None:
    sink.metadata("run", {"seed": "1"})
    sink.attach("scenario.yaml", b"name: x\n", "application/yaml")
    for i, (topic, t, rec) in enumerate(recs):
        sink.write(topic, t, rec)
        if i == len(recs) // 2:
            sink.metadata("mid", {"k": str(i)})
    sink.close()


@pytest.mark.parametrize("chunk_size", [1 << 20, 2000])
def test_process_and_inline_writers_give_the_plain_writers_bytes(tmp_path, chunk_size):
    """Enough records for several batches (and, with small chunks, many chunk boundaries inside a
    batch): both writers give exactly the file of McapWriter.add_message called per record."""
    recs = _records(3 * BATCH_MESSAGES)
    files = {}
    for writer in ("process", "inline"):
        path = tmp_path / f"{writer}.mcap"
        _write(McapSink(path, 10**18, chunk_size=chunk_size, writer=writer), recs)
        files[writer] = path.read_bytes()
    # the same calls straight on the writer, one message at a time (the sink before batching)
    import json

    import orjson

    from flightsim.log.contract import schema_for

    buf = io.BytesIO()
    w = McapWriter(buf, chunk_size=chunk_size, profile="", library="flightsim")
    w.add_metadata("run", {"seed": "1"})
    w.add_attachment(10**18, 10**18, "scenario.yaml", "application/yaml", b"name: x\n")
    chans: dict[str, int] = {}
    seq: dict[str, int] = {}
    schemas: dict[tuple[str, bytes], int] = {}
    for i, (topic, t, rec) in enumerate(recs):
        if topic not in chans:
            name, schema = schema_for(topic, rec)
            data = json.dumps(schema).encode()
            if (name, data) not in schemas:
                schemas[(name, data)] = w.register_schema(name, "jsonschema", data)
            chans[topic] = w.register_channel(topic, "json", schemas[(name, data)])
            seq[topic] = 0
        ts = log_time_ns(10**18, t)
        w.add_message(chans[topic], ts, orjson.dumps(rec), ts, seq[topic])
        seq[topic] += 1
        if i == len(recs) // 2:
            w.add_metadata("mid", {"k": str(i)})
    w.finish()
    assert files["process"] == files["inline"] == buf.getvalue()
    r = SeekingReader(io.BytesIO(files["process"]), validate_crcs=True)
    assert sum(1 for _ in r.iter_messages()) == len(recs)
    if chunk_size == 2000:
        assert r.get_summary().statistics.chunk_count > 10


def test_run_logs_are_identical_with_either_writer(tmp_path, base_scenario):
    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    out = {}
    for writer in ("process", "inline"):
        out[writer] = tmp_path / f"{writer}.mcap"
        Simulation(loaded, McapSink(out[writer], 0, writer=writer), plant="analytic").run()
    assert out["process"].read_bytes() == out["inline"].read_bytes()


def _FailAt(inner):
    """A controller wrapper that raises at its 60th update."""
    return AtCall(inner, "update", 60, before=raising(RuntimeError("boom")))


@pytest.mark.parametrize("writer", ["process", "inline"])
def test_a_run_that_raises_leaves_a_complete_log(tmp_path, base_scenario, writer):
    """An exception mid-run: every record written before it is in the file (the batch pending in the
    loop's process included), with the result metadata and the summary; the same bytes either way."""
    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    path = tmp_path / f"{writer}.mcap"
    sim = Simulation(
        loaded, McapSink(path, 0, writer=writer), plant="analytic", instrument=wrapping("controller", 1, _FailAt)
    )
    with pytest.raises(RuntimeError, match="boom"):
        sim.run()
    L = read_log(path)
    assert L.metadata["result"]["reason"] == "error"
    assert len(L["/uav1/state"]["t"]) == 60 and len(L["/uav1/command"]["t"]) == 59
    assert "run ended: error" in L["/events"]["message"][-1]
    r = SeekingReader(io.BytesIO(path.read_bytes()), validate_crcs=True)
    assert r.get_summary().statistics.message_count == sum(1 for _ in r.iter_messages())


def test_run_error_log_is_the_same_with_either_writer(tmp_path, base_scenario):
    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    data = []
    for writer in ("process", "inline"):
        path = tmp_path / f"{writer}.mcap"
        sim = Simulation(
            loaded, McapSink(path, 0, writer=writer), plant="analytic", instrument=wrapping("controller", 1, _FailAt)
        )
        res_err = None
        try:
            sim.run()
        except RuntimeError as e:
            res_err = e
        assert res_err is not None
        data.append(path.read_bytes())
    assert data[0] == data[1]


def test_a_dead_writer_process_is_an_error_of_the_run(tmp_path, base_scenario):
    """The writer process killed mid-run: the next batch raises WriterError in the loop, the run ends
    with reason error and the error reaches the caller."""
    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    sink = McapSink(tmp_path / "k.mcap", 0, writer="process")
    sink._back._proc.kill()
    sink._back._proc.wait()
    with pytest.raises(WriterError, match="writer process"):
        Simulation(loaded, sink, plant="analytic").run()


def test_a_failing_writer_reports_its_error_on_close(tmp_path):
    """An error inside the writer process (here: a frame that is no MESSAGE record) comes back with
    the writer's traceback."""
    sink = McapSink(tmp_path / "bad.mcap", 0, writer="process")
    sink._back.messages(b"\x06" + bytes(40))
    with pytest.raises(WriterError, match="opcode 6"):
        sink.close()


def test_the_log_opens_when_the_runs_process_dies_without_closing(tmp_path):
    """The loop's process exits abruptly (os._exit, no close): the writer process sees the pipe
    close, finishes the file with every batch it received and the log opens."""
    path = tmp_path / "dead.mcap"
    code = textwrap.dedent(
        f"""
        import os
        from flightsim.log.mcap_sink import BATCH_MESSAGES, McapSink
        s = McapSink({str(path)!r}, 0, writer="process")
        for k in range(2 * BATCH_MESSAGES + 5):
            s.write("/uav1/state", k * 0.002, {{"t": k * 0.002, "V": 40.0}})
        os._exit(3)
        """
    )
    rc = subprocess.run([*PYTHON, "-c", code], timeout=120).returncode
    assert rc == 3
    for _ in range(200):  # the writer finishes in the background
        try:
            r = SeekingReader(io.BytesIO(path.read_bytes()), validate_crcs=True)
            n = sum(1 for _ in r.iter_messages())
            break
        except Exception:
            import time

            time.sleep(0.05)
    else:
        pytest.fail("the log never became readable")
    assert n == 2 * BATCH_MESSAGES  # the two shipped batches; the 5 still in the loop's process are lost


def test_bad_writer_choice_and_path_fail_at_once(tmp_path):
    with pytest.raises(ValueError, match="writer"):
        McapSink(tmp_path / "x.mcap", 0, writer="thread")
    (tmp_path / "dir.mcap").mkdir()
    with pytest.raises(IsADirectoryError):
        McapSink(tmp_path / "dir.mcap", 0)


def test_interrupted_run_keeps_the_writer_running(tmp_path, base_scenario):
    """KeyboardInterrupt in the loop: the run ends as interrupted and the log (written by the child,
    which a Ctrl-C does not reach) is complete."""

    loaded = load_scenario(write_scenario(tmp_path, base_scenario))
    path = tmp_path / "i.mcap"
    stop = wrapping("controller", 1, lambda c: AtCall(c, "update", 40, before=raising(KeyboardInterrupt())))
    sim = Simulation(loaded, McapSink(path, 0), plant="analytic", instrument=stop)
    assert sim.run().reason is EndReason.INTERRUPTED
    assert read_log(path).metadata["result"]["reason"] == "interrupted"
