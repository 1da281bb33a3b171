"""The logs of two short runs are pinned by sha256, so that a refactor of the loop, the assembly or the
sinks proves in CI that it kept every byte of the log (docs/architecture.md).

Two digests per run:
- ``records``: sha256 over the log's content as the ``mcap`` package reads it back (every message's
  topic, schema, log and publish time, sequence and payload; every attachment; every metadata record
  with the library and Python versions left out). It depends on nothing but the code, and is always
  checked.
- ``file``: sha256 of the file's bytes. They also hold the versions (run metadata) and zstd's chunk
  compression, so it is checked only in the environment it was recorded in (``FILE_ENV``).

A change that is meant to change the logs updates the digests in the same commit and says why.
"""

from __future__ import annotations

import hashlib
import importlib.metadata as md
import platform
import re
from pathlib import Path

import pytest
from mcap.reader import make_reader

from conftest import SCENARIOS
from flightsim.log.foxglove import open_log
from flightsim.scenario import LoadedScenario, parse_scenario
from flightsim.sim import Simulation

#: The metadata fields that name versions of the environment, not of the run.
VERSION_FIELDS = ("flightsim_version", "jsbsim_version", "numpy_version", "python_version")

#: (scenario, plant, duration in s) -> the digests of its log.
RUNS = {
    ("paper_task1_penetration.yaml", "analytic", "1.0"): {
        "records": "5fb1fceb27e1e0f0f48f29b698ff20f52a62ef980932b006b10b705168813dfa",
        "file": "cfa9f4aae2af168d6e02164b38bd687a838cf75d8601cd687bd14d0d6d515a58",
    },
    ("paper_task2_turn_climb.yaml", "jsbsim", "1.0"): {
        "records": "3916554e92e67d57552e03336d3556775afefef56b623cf3a7f8cf199de5a69f",
        "file": "040f2ab84b50870f6f1e6c95081af0538f9e406bc37c3134c1151974887e633f",
    },
}

#: The environment the file digests were recorded in.
FILE_ENV = "python=3.11.7 jsbsim=1.3.3 numpy=2.4.6 zstandard=0.26.0 mcap=1.6.0 orjson=3.13.0 flightsim=0.1.0"


def _environment() -> str:
    libs = ("jsbsim", "numpy", "zstandard", "mcap", "orjson", "flightsim")
    return " ".join([f"python={platform.python_version()}"] + [f"{n}={md.version(n)}" for n in libs])


def _short(name: str, duration: str) -> LoadedScenario:
    """The shipped scenario ``name`` with its ``duration_s`` set to ``duration``, as if read from
    ``scenarios/<name>`` (the log holds the path and the text)."""
    text, n = re.subn(r"(?m)^duration_s: .*$", f"duration_s: {duration}", (SCENARIOS / name).read_text())
    assert n == 1
    import yaml

    src = f"scenarios/{name}"
    return LoadedScenario(parse_scenario(yaml.safe_load(text), src), Path(src), text)


def _fly(name: str, plant: str, duration: str, out: Path) -> None:
    loaded = _short(name, duration)
    res = Simulation(loaded, open_log(out, loaded.model), plant=plant).run()
    assert res.ok, res.message


def records_digest(path: Path) -> str:
    """sha256 of a log's records as the mcap package reads them (versions left out of the metadata)."""
    h = hashlib.sha256()

    def put(*parts: object) -> None:
        for p in parts:
            b = p if isinstance(p, bytes) else repr(p).encode()
            h.update(len(b).to_bytes(8, "little") + b)

    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            put(channel.topic, channel.message_encoding, schema.name if schema else None)
            put(schema.encoding if schema else None, schema.data if schema else b"")
            put(message.log_time, message.publish_time, message.sequence, message.data)
        for a in reader.iter_attachments():
            put(a.name, a.media_type, a.log_time, a.create_time, a.data)
        for m in reader.iter_metadata():
            put(m.name, sorted((k, v) for k, v in m.metadata.items() if k not in VERSION_FIELDS))
    return h.hexdigest()


@pytest.mark.parametrize("run", list(RUNS), ids=lambda r: f"{r[0]}-{r[1]}")
def test_the_log_of_a_short_run_is_pinned(run, tmp_path):
    name, plant, duration = run
    out = tmp_path / "run.mcap"
    _fly(name, plant, duration, out)
    assert records_digest(out) == RUNS[run]["records"]
    if _environment() == FILE_ENV:
        assert hashlib.sha256(out.read_bytes()).hexdigest() == RUNS[run]["file"]


def test_the_records_digest_sees_one_changed_byte(tmp_path):
    """The digest covers the payloads: a log with one payload byte changed has another digest."""
    out = tmp_path / "run.mcap"
    _fly("paper_task1_penetration.yaml", "analytic", "0.02", out)
    data = bytearray(out.read_bytes())
    before = records_digest(out)
    out2 = tmp_path / "changed.mcap"
    # rewrite the log with one message's payload changed, through the mcap writer
    from mcap.writer import Writer

    with open(out, "rb") as f, open(out2, "wb") as g:
        reader = make_reader(f)
        w = Writer(g)
        w.start()
        ids: dict[int, int] = {}
        sids: dict[int, int] = {}
        first = True
        for schema, channel, message in reader.iter_messages(log_time_order=False):
            if schema is not None and schema.id not in sids:
                sids[schema.id] = w.register_schema(schema.name, schema.encoding, schema.data)
            if channel.id not in ids:
                sid = sids[schema.id] if schema is not None else 0
                ids[channel.id] = w.register_channel(channel.topic, channel.message_encoding, sid)
            payload = message.data
            if first:
                payload, first = payload.replace(b"1", b"2", 1), False
            w.add_message(ids[channel.id], message.log_time, payload, message.publish_time, message.sequence)
        for a in reader.iter_attachments():
            w.add_attachment(a.create_time, a.log_time, a.name, a.media_type, a.data)
        for m in reader.iter_metadata():
            w.add_metadata(m.name, m.metadata)
        w.finish()
    assert data and records_digest(out2) != before
