"""The extension guides' worked examples run (docs/adding-a-*.md): each test takes the guide's code
block, installs it the way the guide says (a module of a user's package in a temporary folder on
``sys.path``, with a ``.dist-info`` declaring its entry point, as ``pip install`` leaves it), flies a
short scenario with it and checks its effect and its log records. The tables are restored after each
test, so nothing registered here reaches another test."""

from __future__ import annotations

import copy
import re
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import BASE, ROOT, write_scenario
from flightsim.errors import ScenarioError
from flightsim.faults import FAULT_KINDS, ActuatorFaults, ChannelFault
from flightsim.plants.base import Command, State


def blocks(doc: str, lang: str) -> list[str]:
    """The ``lang`` code blocks of docs/<doc>, in order."""
    return re.findall(rf"```{lang}\n(.*?)```", (ROOT / "docs" / doc).read_text(), re.S)


def install_user_package(site: Path, pkg: str, module: str, source: str, group: str, entry: str) -> None:
    """Package ``pkg`` with ``module`` holding ``source``, and ``pkg-0.1.dist-info`` declaring the entry
    point ``entry`` (``name = value``) in ``group``, in folder ``site``."""
    (site / pkg).mkdir(parents=True)
    (site / pkg / "__init__.py").write_text("")
    (site / pkg / f"{module}.py").write_text(source)
    info = site / f"{pkg}-0.1.dist-info"
    info.mkdir()
    info.joinpath("METADATA").write_text(f"Metadata-Version: 2.1\nName: {pkg}\nVersion: 0.1\n")
    info.joinpath("entry_points.txt").write_text(f"[{group}]\n{entry}\n")


@pytest.fixture
def site(tmp_path, monkeypatch):
    """A folder on ``sys.path`` for a user's packages; the fault-kind table restored after the test
    (and the user's modules forgotten)."""
    FAULT_KINDS.names()  # the shipped kinds (and any installed entry point) loaded
    monkeypatch.setattr(FAULT_KINDS, "_entries", dict(FAULT_KINDS._entries))
    monkeypatch.setattr(FAULT_KINDS, "_loaded", False)
    path = tmp_path / "site"
    path.mkdir()
    monkeypatch.syspath_prepend(str(path))
    before = set(sys.modules)
    yield path
    for name in set(sys.modules) - before:
        if name.startswith("userext"):
            del sys.modules[name]


def _fault_scenario(fault_yaml: str) -> dict:
    """The tests' two-UAV scenario with UAV 1 starting at 5 deg of roll (so that its law commands the
    aileron back to level) and the guide's ``faults``."""
    data = copy.deepcopy(BASE)
    data["uavs"][0]["initial"]["attitude_deg"] = {"phi": 5.0}
    data.update(yaml.safe_load(fault_yaml))
    return data


def test_the_fault_kind_guide_example_is_a_new_kind_in_one_file(site, tmp_path):
    import flightsim

    (code,) = blocks("adding-a-fault-kind.md", "python")
    toml, scenario_yaml = blocks("adding-a-fault-kind.md", "toml")[0], blocks("adding-a-fault-kind.md", "yaml")[0]
    entry = toml.strip().splitlines()[-1].replace('"', "").replace("mypkg.faults", "userext_faults.faults")
    assert "reversal" not in FAULT_KINDS._entries
    install_user_package(site, "userext_faults", "faults", code, "flightsim.fault_kinds", entry)
    assert FAULT_KINDS.names()[-1] == "reversal"  # loaded through the entry point, after the shipped ones

    # its map: out = -in, at the command, from its onset
    fx = ActuatorFaults([ChannelFault("aileron", "reversal", 0.2, np.inf)])
    healthy = State(*[0.0] * 17)
    cmd = Command(10.0, 0.05, -0.02, 0.01)
    assert fx.effects(0.1, cmd, healthy).apply_command(cmd) == cmd
    assert fx.effects(0.3, cmd, healthy).apply_command(cmd) == Command(10.0, -0.05, -0.02, 0.01)

    # a short run: the applied aileron is minus the command from t = 0.2 s, and the log says so
    path = write_scenario(tmp_path, _fault_scenario(scenario_yaml))
    res = flightsim.run(path, plant="analytic", duration_s=0.5)
    assert res.ok
    cmd_log, app_log = res.log.uav(1).command, res.log.uav(1).applied
    after, before = app_log.t > 0.2 + 1e-9, app_log.t <= 0.2
    assert np.abs(cmd_log.aileron[after]).max() > 1e-6  # the law commands some aileron, so the test sees it
    np.testing.assert_array_equal(app_log.aileron[after], -cmd_log.aileron[after])
    np.testing.assert_array_equal(app_log.aileron[before], cmd_log.aileron[before])
    np.testing.assert_array_equal(app_log.elevator, cmd_log.elevator)  # the other channels untouched
    fault = res.log.uav(1).fault
    assert set(fault.aileron_rho[fault.t > 0.2 + 1e-9]) == {-1.0} and set(fault.aileron_rho[fault.t <= 0.2]) == {1.0}
    messages = list(res.log["/events"].message)
    assert "uav1 aileron fault begins: reversal (out = -in) at the command, on (0.2, end] s" in messages
    # a UAV without the fault flies untouched
    np.testing.assert_array_equal(res.log.uav(2).applied.aileron, res.log.uav(2).command.aileron)
    # and the reversed aileron rolls UAV 1 away from level where the healthy one brings it back
    healthy_run = flightsim.run({**_fault_scenario(scenario_yaml), "faults": []}, plant="analytic", duration_s=0.5)
    phi_faulty, phi_healthy = abs(res.log.uav(1).state.phi[-1]), abs(healthy_run.log.uav(1).state.phi[-1])
    assert phi_healthy < np.radians(5.0) < phi_faulty

    # the table drives the scenario checks and a sweep row's severity
    bad = _fault_scenario(scenario_yaml)
    bad["faults"][0]["rho"] = 0.5
    with pytest.raises(
        ScenarioError, match=r"faults\[0\].rho: only used with kind loss_of_effectiveness \(kind is reversal\)"
    ):
        flightsim.load_scenario(bad)
    bad["faults"][0].update(rho=1.0, kind="reversl")
    with pytest.raises(
        ScenarioError, match=r"faults\[0\].kind: Input should be .*'float' or 'reversal' \(got 'reversl'\)"
    ):
        flightsim.load_scenario(bad)
    from flightsim.campaigns.runner import fault_summary

    assert fault_summary(flightsim.load_scenario(path).model.faults)["fault.severity"] == 2.0


def test_without_a_user_package_the_kinds_are_the_shipped_ones(site):
    assert FAULT_KINDS.names() == ("loss_of_effectiveness", "bias", "stuck", "lock_in_place", "hard_over", "float")


def test_a_fault_kind_entry_point_that_is_not_a_kind_is_one_error(site):
    from flightsim.errors import FlightsimError

    install_user_package(site, "userext_bad", "faults", "class NotAKind:\n    pass\n", "flightsim.fault_kinds",
                         "oops = userext_bad.faults:NotAKind")  # fmt: skip
    want = (r"entry point oops = 'userext_bad.faults:NotAKind' \(group flightsim.fault_kinds, from userext_bad\): "
            r"'NotAKind' is not a flightsim.faults.FaultKind")  # fmt: skip
    with pytest.raises(FlightsimError, match=want):
        FAULT_KINDS.names()


@pytest.fixture
def controller_table(monkeypatch):
    """The controller table restored after the test (flightsim/controllers/__init__.py)."""
    from flightsim import controllers

    controllers.available()
    monkeypatch.setattr(controllers.CONTROLLERS, "_entries", dict(controllers.CONTROLLERS._entries))
    monkeypatch.setattr(controllers.CONTROLLERS, "_loaded", False)
    return controllers


def test_the_controller_template_is_not_registered_by_default(controller_table):
    from flightsim.controllers import _template

    assert _template.TemplateController not in controller_table.CONTROLLERS._entries.values()
    assert "my-pd" not in controller_table.available()


def test_the_controller_guide_example_flies_the_template_from_a_user_package(site, controller_table, tmp_path):
    import flightsim
    from flightsim.controllers import _template

    toml = blocks("adding-a-controller.md", "toml")[0]
    entry = toml.strip().splitlines()[-1].replace('"', "").replace("mypkg.law", "userext_law.law")
    install_user_package(site, "userext_law", "law", Path(_template.__file__).read_text(), "flightsim.controllers",
                         entry)  # fmt: skip
    assert "my-pd" in controller_table.available()
    law = sys.modules["userext_law.law"].TemplateController
    assert controller_table.get("my-pd") is law and law is not _template.TemplateController

    data = _fault_scenario("faults: []")
    data.update(yaml.safe_load(blocks("adding-a-controller.md", "yaml")[0]))
    res = flightsim.run(write_scenario(tmp_path, data), plant="analytic", duration_s=2.0)
    assert res.ok and res.log.run["controller"] == "my-pd"
    # the law's telemetry is its speed error, the reference speed minus the logged airspeed
    ctl, state, ref = res.log.uav(1).controller, res.log.uav(1).state, res.log.uav(1).reference
    k = state.t.searchsorted(ctl.t)  # (the state has one more record: the one after the last tick)
    np.testing.assert_array_equal(state.t[k], ctl.t)
    np.testing.assert_allclose(ctl.e_V, ref.V[ref.t.searchsorted(ctl.t)] - state.V[k], atol=1e-12)
    # the 5 deg initial roll is brought back towards level (1.7 deg at 2 s), without overshoot
    assert 0.0 < state.phi[-1] < 0.5 * np.radians(5.0) and np.all(np.diff(state.phi[state.t > 0.1]) < 0)

    # its gains are checked like a shipped law's
    data["controller"]["gains"]["my-pd"]["k_v"] = 1.0
    with pytest.raises(ScenarioError, match=r"controller.gains.my-pd.k_v: unknown key; expected one of: k_V, k_att"):
        flightsim.load_scenario(data)


def test_a_plant_kind_is_one_entry_of_the_plant_table(monkeypatch, tmp_path):
    """A plant kind registered in-process (flightsim.plants.PLANT_KINDS) is a scenario's ``plant`` and an
    API ``plant=``, flies, and is asked what it can fly: no other module names it."""
    import flightsim
    from flightsim.plants import PLANT_KINDS, PlantKind
    from flightsim.plants.analytic import AnalyticPlant

    PLANT_KINDS.names()
    monkeypatch.setattr(PLANT_KINDS, "_entries", dict(PLANT_KINDS._entries))
    built: list[AnalyticPlant] = []

    def counted(**keywords):
        built.append(AnalyticPlant(**keywords))
        return built[-1]

    PLANT_KINDS.register("counted", PlantKind(counted, "the analytic plant, counted", needs_airframe_yaml=True))
    data = {**copy.deepcopy(BASE), "plant": "counted", "duration_s": 0.1}
    res = flightsim.run(data)
    assert res.ok and res.log.run["plant"] == "counted" and len(built) == len(BASE["uavs"])
    ref = flightsim.run({**data, "plant": "analytic"})
    np.testing.assert_array_equal(res.log.uav(1).state.phi, ref.log.uav(1).state.phi)  # the same plant
    with pytest.raises(ScenarioError, match=r"plant: Input should be 'jsbsim', 'analytic' or 'counted' \(got 'x'\)"):
        flightsim.load_scenario({**data, "plant": "x"})
    turbulent = {**data, "environment": {"turbulence": {"model": "dryden", "severity": 3}}}
    with pytest.raises(ScenarioError, match=r"dryden needs plant jsbsim \(the counted plant has no turbulence model\)"):
        flightsim.load_scenario(turbulent)


@pytest.fixture
def topic_table(monkeypatch):
    """The log-topic table restored after the test (flightsim.log.contract.LOG_TOPICS)."""
    from flightsim.log.contract import LOG_TOPICS

    LOG_TOPICS.names()
    monkeypatch.setattr(LOG_TOPICS, "_entries", dict(LOG_TOPICS._entries))
    monkeypatch.setattr(LOG_TOPICS, "_loaded", False)
    return LOG_TOPICS


def test_the_log_topic_guide_example_is_written_beside_the_loops_topics(site, topic_table, tmp_path):
    import json

    from mcap.reader import make_reader

    import flightsim

    (code,) = blocks("adding-a-log-topic.md", "python")
    entry = blocks("adding-a-log-topic.md", "toml")[0].strip().splitlines()[-1]
    entry = entry.replace('"', "").replace("mypkg.topics", "userext_topics.topics")
    data = {**copy.deepcopy(BASE), "duration_s": 0.2, "log": {"decimation": {"/uav{i}/state": 5}}}
    plain = flightsim.run(data, log=tmp_path / "plain.mcap")
    assert "/uav1/energy" not in plain.log.topics  # without the package: no such topic

    install_user_package(site, "userext_topics", "topics", code, "flightsim.log_topics", entry)
    topic_table._loaded = False  # (as in a new process: the table loads the installed entry points)
    assert topic_table.names() == ("energy",)
    res = flightsim.run(data, log=tmp_path / "energy.mcap")
    g = 9.80665
    for i in (1, 2):
        st, en = res.log.uav(i).state, res.log.uav(i).energy
        np.testing.assert_array_equal(en.t, st.t)  # one record per state record, at its decimation
        assert en.n == st.n == 21  # 0.2 s at 2 ms: 101 ticks, every 5th state record
        np.testing.assert_allclose(en.e_specific, 0.5 * st.V**2 + g * st.h, rtol=1e-15)
        np.testing.assert_allclose(en.energy_height, st.h + st.V**2 / (2 * g), rtol=1e-12)
    # the file: the same records, the documented schema, and the loop's topics unchanged
    log = flightsim.read_log(tmp_path / "energy.mcap")
    np.testing.assert_array_equal(log.uav(2).energy.e_specific, res.log.uav(2).energy.e_specific)
    for topic in ("/uav1/state", "/uav1/command", "/uav2/fault"):
        for fld in plain.log[topic].fields:
            np.testing.assert_array_equal(log[topic][fld], plain.log[topic][fld])
    with open(tmp_path / "energy.mcap", "rb") as f:
        schemas = {c.topic: s for s, c, _ in make_reader(f).iter_messages(topics=["/uav1/energy"])}
    schema = json.loads(schemas["/uav1/energy"].data)
    assert schemas["/uav1/energy"].name == "flightsim.Energy" and schema["title"] == "Specific energy of one UAV (SI)"
    assert schema["properties"]["e_specific"] == {
        "type": "number",
        "description": "V^2 / 2 + g h: total specific energy (J/kg)",
    }


def test_a_log_topic_may_not_take_a_loop_topics_name(topic_table):
    from flightsim.log.contract import DerivedTopic, register_log_topic

    with pytest.raises(ValueError, match="log topic 'state': a topic the loop or the Foxglove writer writes"):
        register_log_topic("state")(type("S", (DerivedTopic,), {"doc": {"t": "s"}}))
    with pytest.raises(ValueError, match="source: expected one of the loop's topics"):
        register_log_topic("x")(type("X", (DerivedTopic,), {"source": "nope", "doc": {"t": "s"}}))


@pytest.fixture
def aircraft_table(monkeypatch):
    """The aircraft table restored after the test (flightsim.airframe.AIRCRAFT_FOLDERS)."""
    from flightsim.airframe import AIRCRAFT_FOLDERS

    AIRCRAFT_FOLDERS.names()
    monkeypatch.setattr(AIRCRAFT_FOLDERS, "_entries", dict(AIRCRAFT_FOLDERS._entries))
    monkeypatch.setattr(AIRCRAFT_FOLDERS, "_loaded", False)
    return AIRCRAFT_FOLDERS


def test_the_aircraft_guide_example_flies_a_users_aircraft_on_both_plants(site, aircraft_table, monkeypatch):
    import flightsim
    from flightsim.airframe import aircraft_dir, load_airframe
    from flightsim.errors import AircraftError
    from flightsim.jsbsim_model import main as write_model
    from flightsim.plants import make_plant

    with pytest.raises(AircraftError, match="unknown aircraft 'aerosonde-cargo'"):
        aircraft_dir("aerosonde-cargo")
    monkeypatch.chdir(site)
    exec(compile(blocks("adding-an-aircraft.md", "python")[0], "docs/adding-an-aircraft.md", "exec"), {})
    entry = blocks("adding-an-aircraft.md", "toml")[0].strip().splitlines()[-1].replace('"', "")
    info = site / "mypkg-0.1.dist-info"
    info.mkdir()
    info.joinpath("METADATA").write_text("Metadata-Version: 2.1\nName: mypkg\nVersion: 0.1\n")
    info.joinpath("entry_points.txt").write_text(f"[flightsim.aircraft]\n{entry}\n")
    (site / "mypkg" / "__init__.py").touch()
    aircraft_table._loaded = False  # (as in a new process: the table loads the installed entry points)

    assert aircraft_dir("aerosonde-cargo") == site / "mypkg" / "aircraft" / "aerosonde-cargo"
    assert write_model(["aerosonde-cargo"]) == 0  # python -m flightsim.jsbsim_model aerosonde-cargo
    assert (site / "mypkg" / "aircraft" / "aerosonde-cargo" / "aerosonde-cargo.xml").is_file()
    cargo, base = load_airframe("aerosonde-cargo"), load_airframe("aerosonde")
    assert cargo.mass_kg == 13.0 and cargo.inertia == base.inertia and cargo.aero == base.aero
    jsb = make_plant("jsbsim", airframe=cargo, dt=0.002, origin_altitude_m=0.0)
    try:
        assert jsb.read_property("inertia/mass-slugs") * 14.59390294 == pytest.approx(13.0, rel=1e-6)
    finally:
        jsb.close()

    data = {**copy.deepcopy(BASE), "aircraft": "aerosonde-cargo", "duration_s": 0.2}
    runs = {plant: flightsim.run(data, plant=plant) for plant in ("analytic", "jsbsim")}
    for plant, res in runs.items():
        assert res.ok, plant
        assert res.log.run["aircraft"] == res.log.run["nominal_aircraft"] == "aerosonde-cargo"
    light = flightsim.run({**data, "aircraft": "aerosonde"}, plant="analytic")
    # the same speed needs more lift: a larger trimmed angle of attack at t = 0 (both plants start trimmed)
    a_cargo, a_light = runs["analytic"].log.uav(1).state.alpha[0], light.log.uav(1).state.alpha[0]
    from flightsim.atmosphere import isa_density

    # the lift the 2 kg need, (2 kg) g = qbar S (C_La d_alpha + C_Lde d_elevator) of the linear lift build-up
    # (flightsim/aero.py), to the 1 % that the thrust's sin(alpha) and the flight-path angle (theta = 0:
    # gamma = -alpha) carry (found 0.85 %)
    q_S = 0.5 * isa_density(150.0) * 40.0**2 * base.S_m2
    d_de = runs["analytic"].log.uav(1).actuator.elevator[0] - light.log.uav(1).actuator.elevator[0]
    d_lift = q_S * (base.aero.C_La * (a_cargo - a_light) + base.aero.C_Lde * d_de)
    assert d_lift == pytest.approx(2.0 * 9.80665, rel=0.01)
    assert runs["jsbsim"].log.uav(1).state.alpha[0] == pytest.approx(a_cargo, abs=1e-6)


def test_a_disturbance_kind_is_one_entry_of_the_disturbance_table(monkeypatch):
    """A disturbance kind registered in-process (flightsim.disturbances.DISTURBANCE_KINDS) is a scenario
    entry's ``kind`` with its ``params`` checked, drives the plant, and writes its ``/events`` text: a
    1 - cos gust flies as the same gust written as an expression (the shipped kind)."""
    import math

    from pydantic import Field

    import flightsim
    from flightsim.disturbances import DISTURBANCE_KINDS, DisturbanceKind, NoParams, register_disturbance_kind

    DISTURBANCE_KINDS.names()
    monkeypatch.setattr(DISTURBANCE_KINDS, "_entries", dict(DISTURBANCE_KINDS._entries))

    class GustParams(NoParams):
        peak_mps2: float = Field(ge=0)  # the peak of the body-z acceleration
        length_s: float = Field(gt=0)  # the gust's length

    @register_disturbance_kind("one_minus_cosine")
    class Gust(DisturbanceKind):
        """d_v,z = peak / 2 (1 - cos(2 pi (t - start_s) / length_s)) (the discrete gust's shape)."""

        Params = GustParams

        @classmethod
        def term(cls, spec, params):
            t0, a, w = spec.start_s, 0.5 * params.peak_mps2, 2.0 * math.pi / params.length_s
            return lambda t: (0.0, 0.0, a * (1.0 - math.cos(w * (t - t0))), 0.0, 0.0, 0.0)

        @classmethod
        def describe(cls, spec, params):
            return f"1 - cos gust, peak {params.peak_mps2:g} m/s^2 over {params.length_s:g} s"

    gust = {"uav": 1, "start_s": 0.1, "end_s": 0.4, "kind": "one_minus_cosine",
            "params": {"peak_mps2": 3.0, "length_s": 0.3}}  # fmt: skip
    same = {"uav": 1, "start_s": 0.1, "end_s": 0.4, "dv_mps2": [0.0, 0.0, "1.5*(1 - cos(2*pi*(t - 0.1)/0.3))"]}
    data = {**copy.deepcopy(BASE), "duration_s": 0.5}
    res = flightsim.run({**data, "disturbances": [gust]})
    ref = flightsim.run({**data, "disturbances": [same]})
    calm = flightsim.run(data)
    assert "uav1 disturbance begins: 1 - cos gust, peak 3 m/s^2 over 0.3 s, on (0.1, 0.4] s" in list(
        res.log["/events"].message
    )
    w_gust, w_expr, w_calm = (r.log.uav(1).state.w for r in (res, ref, calm))
    assert np.abs(w_gust - w_calm).max() > 1e-3  # the gust moves the UAV
    np.testing.assert_allclose(w_gust, w_expr, rtol=0, atol=1e-9)  # as the expression of the same gust
    with pytest.raises(ScenarioError, match=r"disturbances\[0\].params.length_s: Input should be greater than 0"):
        flightsim.load_scenario({**data, "disturbances": [{**gust, "params": {"peak_mps2": 3.0, "length_s": 0.0}}]})
    with pytest.raises(ScenarioError, match=r"disturbances\[0\].dv_mps2: only used with kind expression"):
        flightsim.load_scenario({**data, "disturbances": [{**gust, "dv_mps2": [1.0, 0.0, 0.0]}]})


def test_a_link_effect_is_one_entry_of_the_link_effect_table(monkeypatch):
    """A link effect registered in-process (flightsim.network.LINK_EFFECTS), a burst-loss (Gilbert) model,
    is named in a scenario's ``network.links[k].effects`` with its ``params`` checked, loses the messages
    it says on the links it is set on, and the log's loss counts are those of the model re-run here on
    the documented seed."""
    import flightsim
    from flightsim.network import LINK_EFFECTS, LinkEffect, NoParams, effect_seed_tag, register_link_effect

    LINK_EFFECTS.names()
    monkeypatch.setattr(LINK_EFFECTS, "_entries", dict(LINK_EFFECTS._entries))

    class GilbertParams(NoParams):
        p_good_to_bad: float  # per message sent
        p_bad_to_good: float

    @register_link_effect("gilbert")
    class Gilbert(LinkEffect):
        """Two-state burst loss: in the bad state every message is lost."""

        Params = GilbertParams

        def __init__(self, params, rng, dt):
            super().__init__(params, rng, dt)
            self.bad = False

        def lose(self, t):
            u = self.rng.random()
            self.bad = u < (1.0 - self.params.p_bad_to_good if self.bad else self.params.p_good_to_bad)
            return self.bad

    params = {"p_good_to_bad": 0.05, "p_bad_to_good": 0.2}
    data = {**copy.deepcopy(BASE), "duration_s": 0.4}
    data["network"] = {
        "links": [{"between": [1, 2], "one_way": True, "effects": [{"kind": "gilbert", "params": params}]}]
    }
    res = flightsim.run(data)
    assert res.ok
    # the model re-run on its generator: one draw per message UAV 1 sends, ticks 0..199
    rng, bad, lost = np.random.default_rng([data["seed"], 7919, 1, 2, effect_seed_tag("gilbert")]), False, []
    for _ in range(round(0.4 / BASE["dt_s"])):
        bad = rng.random() < (0.8 if bad else 0.05)
        lost.append(bad)
    net2, net1 = res.log.uav(2).network, res.log.uav(1).network
    # UAV 2's record at tick k counts UAV 1's messages through tick k (UAV 1 sends before UAV 2's turn)
    np.testing.assert_array_equal(net2.lost_from_1, np.cumsum(lost))
    assert 0 < net2.lost_from_1[-1] < len(lost)
    assert set(net1.lost_from_2) == {0.0}  # one way: the other direction is ideal
    bad_params = copy.deepcopy(data)
    bad_params["network"]["links"][0]["effects"][0]["params"] = {"p_good_to_bad": 0.05}
    with pytest.raises(ScenarioError, match=r"network.links\[0\].effects\[0\].params.p_bad_to_good: required field"):
        flightsim.load_scenario(bad_params)
    bad_params["network"]["links"][0]["effects"][0] = {"kind": "gilbrt"}
    with pytest.raises(ScenarioError, match=r"effects\[0\].kind: Input should be 'gilbert' \(got 'gilbrt'\)"):
        flightsim.load_scenario(bad_params)


def test_every_shipped_fault_kind_has_its_doc_line_in_the_modules_table():
    """Each shipped kind's ``doc`` (its one line) says its map, and the kind is a row of flightsim.faults'
    table (the module docstring, which docs/scenarios.md points to)."""
    import flightsim.faults as F

    table = F.__doc__
    for name, kind in FAULT_KINDS.items():
        assert kind.doc.startswith("(") and "):" in kind.doc, name  # (rho, bias): meaning
        assert f"\n{name} " in table, name
        assert kind.name == name
