"""Every channel schema the log contract emits opens in Foxglove: its JSON-schema parser takes ONE
``type`` per field, of the types it knows (``parseJsonSchema`` of Foxglove Studio's mcap-support).

Two checks of the schemas of every shipped scenario (Task 2, the faults showcase, ...) and a 6-UAV
run: the parser's rule written here in Python, and Foxglove's parser itself under node (fetched by
``.ci/foxglove-parser`` into the cache; the test skips when node or the parser is absent)."""

import json
import os
import shutil
import subprocess
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from conftest import BASE, SCENARIOS, write_scenario
from flightsim.analysis.compare import with_duration
from flightsim.faults import FaultEffects
from flightsim.log.contract import schema_for
from flightsim.log.foxglove import open_log
from flightsim.scenario import load_scenario
from flightsim.sim import Simulation

#: Field types of Foxglove's JSON-schema parser (a field may instead be a oneOf of number consts).
SCALARS = {"boolean", "string", "number", "integer"}


def foxglove_rule_errors(schema: dict, path: str = "") -> list[str]:
    """What Foxglove's parser would raise on, field by field (empty: it parses). The rule of
    parseJsonSchema: an object schema; per property a oneOf of number consts, or one ``type`` string
    among boolean, string (no contentEncoding but base64), number, integer, object (recursively) and
    array (items of one scalar type, or objects, recursively)."""
    errors: list[str] = []
    if schema.get("type") != "object":
        return [f"{path or '<root>'}: expected type object, got {schema.get('type')!r}"]
    for name, field in schema.get("properties", {}).items():
        where = f"{path}{name}"
        if isinstance(field.get("oneOf"), list):
            if not all(isinstance(a.get("const"), int | float) for a in field["oneOf"]):
                errors.append(f"{where}: oneOf alternatives must have number values")
            continue
        ty = field.get("type")
        if isinstance(ty, str) and ty in SCALARS:
            if ty == "string" and field.get("contentEncoding") not in (None, "base64"):
                errors.append(f"{where}: unsupported contentEncoding {field['contentEncoding']!r}")
        elif ty == "object":
            errors += foxglove_rule_errors(field, where + ".")
        elif ty == "array":
            items = field.get("items", {})
            ity = items.get("type")
            if ity == "object":
                errors += foxglove_rule_errors(items, where + "[].")
            elif (
                not isinstance(ity, str)
                or ity not in SCALARS
                or (ity == "string" and items.get("contentEncoding") is not None)
            ):
                errors.append(f"{where}: unsupported array item type {ity!r}")
        else:
            errors.append(f"{where}: unsupported type {ty!r}")
    return errors


def test_the_rule_finds_what_foxglove_rejects():
    """The checks below would see the schemas main wrote (type lists, null) and pass nested ones."""
    bad = {"type": "object", "properties": {"a": {"type": ["number", "null"]}, "b": {"type": "null"}}}
    assert foxglove_rule_errors(bad) == ["a: unsupported type ['number', 'null']", "b: unsupported type 'null'"]
    nested = {"type": "object", "properties": {"p": {"type": "object", "properties": {"x": {"type": ["number"]}}}}}
    assert foxglove_rule_errors(nested) == ["p.x: unsupported type ['number']"]
    arr = {"type": "object", "properties": {"v": {"type": "array", "items": {"type": "number"}}}}
    assert foxglove_rule_errors(arr) == []


def _six_uav_scenario(tmp: Path) -> Path:
    """Six UAVs on a ring with lossy links and faults in force from t = 0 (stuck values logged)."""
    data = json.loads(json.dumps(BASE))
    data["name"] = "six"
    data["duration_s"] = 0.1
    data["uavs"] = [
        {"initial": {"position_m": {"north": 0.0, "east": 25.0 * k, "height": 150.0}, "speed_mps": 40.0}}
        for k in range(6)
    ]
    data["graph"] = {
        "adjacency": [[1 if (j - i) % 6 in (1, 5) else 0 for j in range(6)] for i in range(6)],
        "leader": [1, 0, 0, 0, 0, 0],
    }
    data["network"] = {"links": [{"between": [1, 2], "loss_probability": 0.3, "delay_ticks": 3}]}
    data["faults"] = [
        {"uav": 2, "channel": "elevator", "kind": "stuck", "value_deg": 1.0, "start_s": 0.0, "end_s": 1.0},
        {"uav": 3, "channel": "aileron", "kind": "bias", "bias_deg": 1.0, "start_s": 0.0, "end_s": 1.0},
    ]
    return write_scenario(tmp, data, "six.yaml")


@pytest.fixture(scope="module")
def contract_logs(tmp_path_factory) -> dict[str, Path]:
    """Short logs (0.1 s), as flightsim run writes them, of every shipped scenario (the paper's two
    tasks, the faults showcase, ...) and of a 6-UAV run."""
    tmp = tmp_path_factory.mktemp("schemas")
    scenarios = {p.stem: p for p in sorted(SCENARIOS.glob("*.yaml"))}
    assert {"paper_task2_turn_climb", "faults_showcase"} <= set(scenarios)
    out = {}
    for name, path in {**scenarios, "six": _six_uav_scenario(tmp)}.items():
        loaded = with_duration(load_scenario(path), 0.1)
        log = tmp / f"{name}.mcap"
        Simulation(loaded, open_log(log, loaded.model)).run()
        out[name] = log
    return out


def _channels(path: Path) -> list[tuple[str, str, dict]]:
    """(topic, schema name, JSON schema) of every channel of a log."""
    with path.open("rb") as f:
        s = make_reader(f).get_summary()
    return [
        (c.topic, s.schemas[c.schema_id].name, json.loads(s.schemas[c.schema_id].data)) for c in s.channels.values()
    ]


def test_every_channel_follows_foxglove_rule_and_its_payloads_validate(contract_logs):
    names = set()
    for log in contract_logs.values():
        validators = {}
        for topic, name, schema in _channels(log):
            assert foxglove_rule_errors(schema) == [], (log.name, topic)
            validators[topic] = jsonschema.Draft7Validator(schema)
            names.add(name)
        with log.open("rb") as f:
            for _, channel, message in make_reader(f).iter_messages():
                validators[channel.topic].validate(json.loads(message.data))
    assert {"flightsim.Fault", "flightsim.Network", "flightsim.uav6.controller", "foxglove.SceneUpdate"} <= names
    six = {t: s for t, _, s in _channels(contract_logs["six"])}
    # the controller's fields are numbers; the nullable fields are declared, not required
    assert {f["type"] for f in six["/uav1/controller"]["properties"].values()} == {"number"}
    fault = six["/uav2/fault"]
    assert "elevator_stuck" in fault["properties"] and "elevator_stuck" not in fault["required"]
    net = six["/uav2/network"]
    assert {"age_from_1_ticks", "age_from_3_s"} <= set(net["properties"]) - set(net["required"])


def test_stuck_values_and_ages_are_left_out_when_there_is_none(contract_logs):
    from flightsim.log.reader import read_log

    L = read_log(contract_logs["six"])
    f = L["/uav2/fault"]
    held = f["elevator_rho"] == 0.0
    assert held.sum() >= f.n - 1  # stuck from the first tick after t = 0 on
    np.testing.assert_allclose(f["elevator_stuck"][held], np.radians(1.0), rtol=1e-12)
    assert np.isnan(f["elevator_stuck"][~held]).all()  # left out where rho != 0, read back as NaN
    assert "elevator_stuck" not in L["/uav3/fault"]  # a bias: nothing held
    with contract_logs["six"].open("rb") as f:
        first = next(json.loads(m.data) for _, _, m in make_reader(f).iter_messages(topics=["/uav1/network"]))
    assert first["t"] == 0.0 and "age_from_2_ticks" not in first and first["link_from_2_up"] == 1.0
    ages = L["/uav1/network"]["age_from_2_ticks"]
    assert np.isnan(ages[0]) and np.nanmax(ages) >= 1  # no message held at t = 0, then one


def test_fault_schema_declares_every_stuck_value_and_records_with_or_without_validate():
    healthy = {"t": 0.0, **FaultEffects().record()}
    held = {"t": 1.0, **FaultEffects(command=((1.0, 0.0), (0.0, 0.1), (1.0, 0.0), (1.0, 0.0))).record()}
    assert "aileron_stuck" not in healthy and held["aileron_stuck"] == 0.1 and "rudder_stuck" not in held
    name, schema = schema_for("/uav1/fault", healthy)
    assert name == "flightsim.Fault" and foxglove_rule_errors(schema) == []
    stuck = [k for k in schema["properties"] if k.endswith("_stuck")]
    assert len(stuck) == 8 and not set(stuck) & set(schema["required"])
    for rec in (healthy, held):
        jsonschema.validate(rec, schema)
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**held, "aileron_stuck": None}, schema)


def test_generic_fields_take_one_type_from_their_value():
    _, s = schema_for("/uav1/controller", {"t": 0.0, "k": 3, "on": True, "mode": "a", "gone": None})
    assert {k: v["type"] for k, v in s["properties"].items()} == {
        "t": "number", "k": "number", "on": "boolean", "mode": "string", "gone": "number"
    }  # fmt: skip
    with pytest.raises(ValueError, match="topic /uav1/controller: field v: expected a number, boolean or string"):
        schema_for("/uav1/controller", {"t": 0.0, "v": [1.0, 2.0]})


def _foxglove_parser() -> str | None:
    """The source of Foxglove's parseJsonSchema, cut out of the cached @foxglove/studio-base chunk
    (.ci/foxglove-parser), or None."""
    cache = Path(os.environ.get("FLIGHTSIM_CACHE", Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache"))
                                / "flightsim"))  # fmt: skip
    chunk = cache / "foxglove-parser" / "studio-base-1.48.0-mcap-support.js"
    if not chunk.is_file():
        return None
    text = chunk.read_text()
    start = text.index("function parseJsonSchema(")
    end = text.index("// EXTERNAL MODULE", start)
    return text[start:end]


_NODE_MAIN = """
const base64 = { length() { throw new Error("base64 content not expected"); }, decode() { throw new Error("no"); } };
%s
const input = JSON.parse(require("fs").readFileSync(0, "utf8"));
const out = input.map(([topic, name, schema]) => {
  try { return [topic, null, parseJsonSchema(schema, name).datatypes.size]; }
  catch (e) { return [topic, String(e.message), 0]; }
});
process.stdout.write(JSON.stringify(out));
"""


def test_foxglove_own_parser_accepts_every_channel(contract_logs, tmp_path):
    node = shutil.which("node")
    parser = _foxglove_parser()
    if node is None or parser is None:
        pytest.skip("needs node and Foxglove's parser (.ci/foxglove-parser fetches it)")
    script = tmp_path / "parse.js"
    script.write_text(_NODE_MAIN % parser)
    channels = [c for log in contract_logs.values() for c in _channels(log)]
    control = ("/control", "flightsim.Control", {"type": "object", "properties": {"x": {"type": ["number", "null"]}}})
    out = subprocess.run(
        [node, str(script)], input=json.dumps([*channels, control]), capture_output=True, text=True, check=True
    )
    results = json.loads(out.stdout)
    assert results[-1][1] == 'Unsupported type ["number","null"] for x'  # the parser is the one that rejects lists
    failed = [(topic, err) for topic, err, _ in results[:-1] if err is not None]
    assert failed == []
    assert len(results) - 1 == len(channels) >= 3 * 35 and all(n >= 1 for _, _, n in results[:-1])
