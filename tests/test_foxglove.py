"""Logs that open in Foxglove: well-known topics, their schemas and frames, the round trip, the layout."""

import json
import math

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from conftest import ROOT, SCENARIOS, write_scenario
from flightsim.frames import R1
from flightsim.log.contract import FOXGLOVE_TOPICS, FOXGLOVE_UAV_TOPICS, foxglove_schema, foxglove_schema_name
from flightsim.log.foxglove import GeodeticOrigin, enu_flu_quaternion, layout, open_log
from flightsim.log.reader import read_log
from flightsim.resources import data_file
from flightsim.scenario import load_scenario
from flightsim.sim import Simulation

WELL_KNOWN = set(FOXGLOVE_TOPICS.values()) | set(FOXGLOVE_UAV_TOPICS.values())


def _qmat(q):
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


ENU_NED = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
FRD_FLU = np.diag([1.0, -1.0, -1.0])


@pytest.mark.parametrize("phi, theta, psi", [(0, 0, 0), (0.3, -0.2, 2.5), (-1.0, 0.7, -3.0), (0.1, 1.2, 0.4)])
def test_tf_rotation_is_body_flu_in_world_enu(phi, theta, psi):
    q = enu_flu_quaternion(phi, theta, psi)
    assert math.isclose(sum(v * v for v in q.values()), 1.0, rel_tol=1e-12) and q["w"] >= 0
    np.testing.assert_allclose(_qmat(q), ENU_NED @ R1(phi, theta, psi) @ FRD_FLU, atol=1e-12)


def test_tf_quaternion_closed_form_is_the_product_of_the_three_rotations():
    """enu_flu_quaternion writes q(ENU <- NED) q q(FRD <- FLU) without the zero products: the same
    floats as the two Hamilton products (== ignores only the sign of a zero)."""
    from flightsim.frames import euler_to_quaternion
    from flightsim.log.foxglove import Q_ENU_NED, Q_FRD_FLU, qmul

    rng = np.random.default_rng(4)
    angles = [(0.0, 0.0, 0.0), (math.pi, 0.0, -math.pi), (0.0, math.pi / 2, 0.0)] + [
        tuple(rng.uniform(-4.0, 4.0, 3)) for _ in range(2000)
    ]
    for phi, theta, psi in angles:
        w, x, y, z = qmul(qmul(Q_ENU_NED, euler_to_quaternion(phi, theta, psi)), Q_FRD_FLU)
        if w < 0.0:
            w, x, y, z = -w, -x, -y, -z
        assert enu_flu_quaternion(phi, theta, psi) == {"x": x, "y": y, "z": z, "w": w}


def test_tf_points_the_nose_where_the_aircraft_flies():
    fwd = np.array([1.0, 0.0, 0.0])  # base_link x (FLU forward)
    np.testing.assert_allclose(_qmat(enu_flu_quaternion(0, 0, 0)) @ fwd, [0, 1, 0], atol=1e-12)  # north = ENU y
    np.testing.assert_allclose(_qmat(enu_flu_quaternion(0, 0, math.pi / 2)) @ fwd, [1, 0, 0], atol=1e-12)  # east
    up = _qmat(enu_flu_quaternion(0, math.radians(10), 0)) @ fwd
    assert up[2] == pytest.approx(math.sin(math.radians(10)))  # nose up
    left = _qmat(enu_flu_quaternion(math.radians(30), 0, 0)) @ np.array([0.0, 1.0, 0.0])
    assert left[2] == pytest.approx(math.sin(math.radians(30)))  # positive roll: right wing down, left (FLU +y) up


def test_fix_is_the_jsbsim_plant_geodesy():
    o = GeodeticOrigin(34.25, 108.95, 100.0)
    lat, lon, alt = o.geodetic(0.0, 0.0, 0.0)
    assert (lat, lon) == pytest.approx((34.25, 108.95), abs=1e-12) and alt == pytest.approx(100.0, abs=1e-6)
    lat, lon, alt = o.geodetic(1000.0, 0.0, -50.0)  # 1 km north, 50 m up
    assert (lat - 34.25) * 110_940 == pytest.approx(1000.0, rel=2e-3)  # ~110.9 km per degree of latitude here
    assert lon == pytest.approx(108.95, abs=1e-9) and alt == pytest.approx(150.0, abs=0.1)


@pytest.fixture(scope="module")
def fox_log(tmp_path_factory):
    """A short two-UAV run with a fault, through open_log (what flightsim run writes), twice."""
    from conftest import BASE

    tmp = tmp_path_factory.mktemp("fox")
    data = json.loads(json.dumps(BASE))
    data["duration_s"] = 0.6
    data["name"] = "fox"
    data["faults"] = [{"uav": 2, "channel": "elevator", "kind": "bias", "bias_deg": 1.0, "start_s": 0.2, "end_s": 0.4}]
    data["log"] = {"decimation": {"/uav{i}/fix": 25}}
    p = write_scenario(tmp, data)
    outs = []
    for name in ("a.mcap", "b.mcap"):
        loaded = load_scenario(p)
        out = tmp / name
        Simulation(loaded, open_log(out, loaded.model)).run()
        outs.append(out)
    return outs


def test_log_round_trips_every_message_validates_and_counts_match_the_summary(fox_log):
    path = fox_log[0]
    counts: dict[str, int] = {}
    schemas_seen = set()
    with path.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        validators = {}
        for schema, channel, message in reader.iter_messages():
            assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            v = validators.get(channel.id)
            if v is None:
                s = json.loads(schema.data)
                fox = foxglove_schema_name(channel.topic)
                if fox is not None:  # every well-known topic present carries the official schema
                    assert schema.name == fox and s == foxglove_schema(fox)
                v = validators[channel.id] = jsonschema.Draft7Validator(s)
                schemas_seen.add(schema.name)
            v.validate(json.loads(message.data))
            counts[channel.topic] = counts.get(channel.topic, 0) + 1
    stats = summary.statistics
    assert counts == {summary.channels[c].topic: n for c, n in stats.channel_message_counts.items()}
    assert sum(counts.values()) == stats.message_count
    assert {"foxglove.FrameTransform", "foxglove.LocationFix", "foxglove.SceneUpdate"} <= schemas_seen
    # the rates: tf at 100 Hz (every 5th 2 ms tick), fix every 25 ticks (scenario), scene at 1 Hz
    assert counts["/uav1/state"] == 301 and counts["/uav1/tf"] == 61 and counts["/uav2/fix"] == 13
    assert counts["/scene"] == 1


def test_foxglove_payloads_follow_the_state_and_the_epoch(fox_log):
    L = read_log(fox_log[0])
    for i in L.uav_ids():
        st, tf, fix = L.uav(i).state, L.uav(i).tf, L.uav(i).fix
        k = np.searchsorted(st.t, tf.t)
        np.testing.assert_allclose(tf["translation.x"], st.east[k])
        np.testing.assert_allclose(tf["translation.y"], st.north[k])
        np.testing.assert_allclose(tf["translation.z"], -st.down[k])
        stamp_ns = tf["timestamp.sec"].astype(np.int64) * 10**9 + tf["timestamp.nsec"].astype(np.int64)
        np.testing.assert_array_equal(stamp_ns, tf.log_time_ns)  # message time = log time = epoch + sim time
        assert set(tf.child_frame_id) == {f"uav{i}/base_link"} and set(tf.parent_frame_id) == {"world"}
        assert np.all(np.diff(fix.latitude) > 0)  # flying north
    scene = L["/scene"]
    ents = scene.entities[0]
    assert [e["frame_id"] for e in ents] == ["uav1/base_link", "uav2/base_link"]
    assert all(e["frame_locked"] and e["lifetime"] == {"sec": 0, "nsec": 0} for e in ents)
    assert [e["texts"][0]["text"] for e in ents] == ["uav1", "uav2"]


def test_foxglove_log_is_deterministic(fox_log):
    a, b = (p.read_bytes() for p in fox_log)
    assert a == b


def test_shipped_layout_is_generated_and_names_topics_the_log_has(fox_log):
    from flightsim.log.foxglove import layout_json

    for shipped in (ROOT / "foxglove" / "flightsim-layout.json", data_file("flightsim-layout.json")):
        assert shipped.read_text() == layout_json(3), f"{shipped}: regenerate with flightsim layout --uavs 3 -o ..."
    L = read_log(fox_log[0])
    cfg = layout(2)["configById"]
    for panel in cfg.values():
        for p in panel.get("paths", []):
            topic, fields = p["value"].split(".", 1)
            assert fields.removesuffix(".@degrees") in L[topic], p["value"]
    assert cfg["3D!flightsim"]["followTf"] == "uav1/base_link" and "/scene" in L.topics
    assert cfg["map!flightsim"]["followTopic"] in L.topics
    assert cfg["RosOut!events"]["topicToRender"] == "/events"


def test_vendored_schemas_are_package_data():
    import tomllib

    pp = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "schemas/*.json" in pp["tool"]["setuptools"]["package-data"]["flightsim.log"]
    for name in WELL_KNOWN:
        s = foxglove_schema(name)
        assert s["title"] == name and s["type"] == "object"


def test_layout_titles_every_panel_and_writes_degrees_for_the_app():
    from flightsim.log.foxglove import DEGREE_MODIFIERS

    for app, modifier in DEGREE_MODIFIERS.items():
        cfg = layout(4, follow=2, app=app)["configById"]
        assert all(panel.get("foxglovePanelTitle") for panel in cfg.values())  # what Foxglove shows as title
        assert not any("title" in panel for panel in cfg.values())
        assert cfg["Plot!phi"]["foxglovePanelTitle"] == "phi (deg)" and cfg["Plot!V"]["foxglovePanelTitle"] == "V (m/s)"
        angles = [p["value"] for k in ("Plot!phi", "Plot!theta", "Plot!psi") for p in cfg[k]["paths"]]
        assert len(angles) == 3 * 5 and all(v.endswith(modifier) for v in angles)
        assert not any("@" in p["value"] for p in cfg["Plot!V"]["paths"])
        assert (
            cfg["3D!flightsim"]["followTf"] == "uav2/base_link"
            and "frame:uav4/base_link" in cfg["3D!flightsim"]["transforms"]
        )
    assert DEGREE_MODIFIERS == {"foxglove": ".@degrees", "lichtblick": ".@rad2deg"}
    with pytest.raises(ValueError, match="follow"):
        layout(2, follow=3)


def test_layout_command_writes_the_layout_of_n_uavs_and_of_a_scenario(tmp_path, capsys):
    import tomllib

    from flightsim.cli import main

    out = tmp_path / "six.json"
    assert main(["layout", "--uavs", "6", "--app", "lichtblick", "-o", str(out)]) == 0
    assert json.loads(out.read_text()) == layout(6, app="lichtblick")
    capsys.readouterr()
    assert main(["layout", str(SCENARIOS / "fixed_time_single.yaml")]) == 0
    n = len(load_scenario(SCENARIOS / "fixed_time_single.yaml").model.uavs)
    assert json.loads(capsys.readouterr().out) == layout(n)
    assert main(["layout", "--uavs", "2", "--follow", "3"]) == 1
    assert "--follow: expected a UAV from 1 to 2, got 3" in capsys.readouterr().err
    pp = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "data/*.json" in pp["tool"]["setuptools"]["package-data"]["flightsim"]
