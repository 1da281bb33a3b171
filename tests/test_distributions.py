"""Scenario distributions (flightsim.distributions): strict validation, draws that depend on (family,
seed) only, the shipped Aerosonde families' spans against issue 25's minimum ranges, uncertain plants
redrawn through the check hook, a drawn scenario written out that flies bit for bit like the draw,
and the start rule for a pitch no thrust inside the limits can hold (docs/scenarios.md)."""

from __future__ import annotations

import copy
import math
from pathlib import Path

import pytest
import yaml

from flightsim.distributions import (
    DistributionError,
    LoadedDistribution,
    draw_scenario,
    load_distribution,
    parse_distribution,
    trim_check,
)
from flightsim.log.sink import MemorySink
from flightsim.resources import data_file
from flightsim.scenario import LoadedScenario, load_scenario, parse_scenario
from flightsim.sim import Simulation

SHIPPED = data_file("distributions/aerosonde.yaml")


@pytest.fixture(scope="module")
def shipped() -> LoadedDistribution:
    return load_distribution(SHIPPED)


def _raw() -> dict:
    return yaml.safe_load(SHIPPED.read_text())


def _small(duration: float = 1.5) -> dict:
    """A distribution of one family that draws every section, short enough to fly in a test."""
    raw = _raw()
    fam = copy.deepcopy(raw["families"]["benign"])
    fam["duration_s"] = duration
    fam["team"]["uavs"] = {"min": 3, "max": 3}
    fam["reference"].update(steps={"min": 1, "max": 1}, first_step_s={"min": 0.5, "max": 0.5},
                            step_gap_s={"min": 6.6, "max": 6.6})  # fmt: skip
    fam["faults"] = {"count": {"min": 2, "max": 2}, "kinds": {"loss_of_effectiveness": 0.5, "bias": 0.5},
                     "onset_s": {"min": 0.2, "max": 1.0}}  # fmt: skip
    fam["environment"] = {"wind": {"speed_mps": {"min": 2.0, "max": 5.0}}}
    fam["uncertainty"] = {"level": {"min": 0.2, "max": 0.3}}
    fam["network"] = {"delay_ticks": {"min": 1, "max": 3}, "loss_probability": {"min": 0.0, "max": 0.1}}
    return {"name": "small", "aircraft": "aerosonde", "constraints": raw["constraints"], "families": {"all": fam}}


def _loaded(data: dict) -> LoadedDistribution:
    return LoadedDistribution(parse_distribution(data, "small.yaml"), None, yaml.safe_dump(data))


# -- validation ------------------------------------------------------------------------------------


def _error(mutate) -> str:
    data = _small()
    mutate(data["families"]["all"])
    with pytest.raises(DistributionError) as e:
        parse_distribution(data, "d.yaml")
    return str(e.value)


def test_min_above_max_is_refused_naming_file_and_field() -> None:
    msg = _error(lambda f: f["initial"].update(speed_mps={"min": 45.0, "max": 30.0}))
    assert "d.yaml: families.all.initial.speed_mps: expected min <= max, got min 45.0, max 30.0" in msg


def test_empty_choices_are_refused() -> None:
    assert "families.all.team.topology: expected at least one of chain, ring, star, random" in _error(
        lambda f: f["team"].update(topology=[])
    )
    assert "families.all.faults.kinds: expected at least one kind" in _error(lambda f: f["faults"].update(kinds={}))


def test_probabilities_outside_0_1_and_not_summing_to_1_are_refused() -> None:
    msg = _error(lambda f: f["faults"].update(kinds={"bias": 1.5}))
    assert "d.yaml: families.all.faults.kinds.bias: Input should be less than or equal to 1" in msg
    msg = _error(lambda f: f["faults"].update(kinds={"bias": 0.5, "stuck": 0.2}))
    assert "families.all.faults.kinds: expected probabilities summing to 1, got 0.7" in msg
    msg = _error(lambda f: f["uncertainty"].update(probability=-0.1))
    assert "families.all.uncertainty.probability: Input should be greater than or equal to 0" in msg


def test_unknown_keys_and_kinds_are_refused() -> None:
    msg = _error(lambda f: f["team"].update(size={"min": 2, "max": 3}))
    assert "families.all.team.size: unknown key; expected one of: uavs, topology" in msg
    msg = _error(lambda f: f["faults"].update(kinds={"explode": 1.0}))
    assert "families.all.faults.kinds.explode" in msg


def test_ranges_past_the_fixed_bounds_are_refused() -> None:
    msg = _error(lambda f: f["initial"]["attitude_deg"].update(phi={"min": -70.0, "max": 10.0}))
    assert "families.all.initial.attitude_deg.phi: expected |phi| < 60 deg (constraints.attitude_deg.phi)" in msg
    msg = _error(lambda f: f["reference"].update(speed_mps={"min": 30.0, "max": 120.0}))
    assert "families.all.reference.speed_mps: expected a range inside (0, 100) m/s" in msg


def test_steps_whose_ramps_would_overlap_are_refused() -> None:
    def mutate(f: dict) -> None:
        f["reference"].update(steps={"min": 2, "max": 2}, step_gap_s={"min": 4.0, "max": 4.0},
                              heading_step_deg={"min": -25.0, "max": 25.0})  # fmt: skip

    assert "families.all.reference.prefilter.attitude_max_rate_degps" in _error(mutate)


def test_bad_yaml_file_names_the_file(tmp_path: Path) -> None:
    p = tmp_path / "bad.yaml"
    p.write_text("name: x\nfamilies: [\n")
    with pytest.raises(DistributionError, match="bad.yaml: line"):
        load_distribution(p)


# -- draws -----------------------------------------------------------------------------------------


def test_a_draw_depends_on_family_and_seed_only(shipped: LoadedDistribution) -> None:
    forward = [draw_scenario(shipped, "faults-within-proof", s).data for s in range(6)]
    backward = [draw_scenario(shipped, "faults-within-proof", s).data for s in reversed(range(6))][::-1]
    assert forward == backward
    assert len({yaml.safe_dump(d) for d in forward}) == 6  # the seeds differ, so the equality means something
    other = draw_scenario(shipped, "benign", 3).data
    assert other["seed"] != forward[3]["seed"]


def test_a_redraw_changes_only_the_uncertain_plant_and_is_counted(shipped: LoadedDistribution) -> None:
    calls = {"n": 0}

    def refuse_first_two(af, speeds, alt):
        calls["n"] += 1
        return "refused by the test" if calls["n"] <= 2 else None

    data = _small()
    data["families"]["all"]["uncertainty"]["level"] = {"min": 0.05, "max": 0.05}  # always a rigid body's inertia
    ld = _loaded(data)
    plain = draw_scenario(ld, "all", 7, check=lambda af, s, a: None)
    redrawn = draw_scenario(ld, "all", 7, check=refuse_first_two)
    assert (plain.redraws, redrawn.redraws) == (0, 2)
    a, b = copy.deepcopy(plain.data), copy.deepcopy(redrawn.data)
    assert a["uavs"][0]["uncertainty"] != b["uavs"][0]["uncertainty"]  # UAV 1's plant was redrawn twice
    assert a["uavs"][1]["uncertainty"] == b["uavs"][1]["uncertainty"]  # UAV 2's has its own stream
    for d in (a, b):
        d["uavs"][0].pop("uncertainty")
    assert a == b  # every other section is drawn from its own stream
    # the shipped uncertainty family redraws plants whose scaled inertia is no rigid body's (counted)
    assert sum(draw_scenario(shipped, "uncertainty", s).redraws for s in range(10)) > 0


def test_no_physical_plant_is_an_error_naming_family_seed_and_uav(shipped: LoadedDistribution) -> None:
    with pytest.raises(DistributionError, match=r"family uncertainty, seed 3: uavs\[0\]: no physical plant"):
        draw_scenario(shipped, "uncertainty", 3, check=lambda af, s, a: "never")


def test_trim_check_refuses_a_plant_that_cannot_fly_level() -> None:
    import dataclasses

    from flightsim.airframe import load_airframe

    af = load_airframe("aerosonde")
    assert trim_check(af, [30.0, 45.0], 300.0) is None
    weak = dataclasses.replace(af, aero=dataclasses.replace(af.aero, C_L0=0.0, C_La=0.3 * af.aero.C_La))
    why = trim_check(weak, [30.0], 300.0)
    assert why is not None and "trim" in why


#: Issue 25, item 2: the Aerosonde families' minimum ranges (wider is welcome, narrower is not).
def test_shipped_families_cover_the_issue_minimum_ranges(shipped: LoadedDistribution) -> None:
    fams = shipped.model.families
    assert {"benign", "faults-within-proof", "faults-outside-proof", "turbulence", "uncertainty", "scale",
            "initial-state-stress"} <= set(fams)  # fmt: skip
    for name, f in fams.items():
        assert f.duration_s >= 20.0, name
        assert f.initial.speed_mps.min <= 30.0 and f.initial.speed_mps.max >= 45.0, name
        assert f.reference.speed_mps.min <= 32.0 and f.reference.speed_mps.max >= 48.0, name
        a = f.initial.attitude_deg
        for r, need in ((a.phi, 10.0), (a.theta, 6.0), (a.psi, 12.0)):
            assert r.min <= -need and r.max >= need, name
        assert f.reference.heading_step_deg.min <= -25.0 and f.reference.heading_step_deg.max >= 25.0
        assert f.reference.climb_deg.min <= -5.0 and f.reference.climb_deg.max >= 5.0
        assert f.reference.steps.min <= 2 and f.reference.steps.max >= 3
    fw = fams["faults-within-proof"].faults
    assert fw.rho.min <= 0.5 and fw.rho.max >= 0.9 and fw.onset_s.min <= 3.0 and fw.onset_s.max >= 12.0
    assert fw.count.min <= 1 and fw.count.max >= 2
    assert set(fw.kinds) == {"loss_of_effectiveness", "bias", "thrust_loss"}
    assert set(fams["faults-outside-proof"].faults.kinds) == {"stuck", "lock_in_place", "float", "hard_over"}
    tb = fams["turbulence"].environment
    assert tb.turbulence.w20_mps.min <= 4.0 and tb.turbulence.w20_mps.max >= 10.0 and tb.turbulence.severity == 1
    assert tb.wind.speed_mps.max >= 5.0
    lv = fams["uncertainty"].uncertainty.level
    assert lv.min <= 0.2 and lv.max >= 0.4
    assert fams["scale"].team.uavs.min <= 6 and fams["scale"].team.uavs.max >= 8
    st = fams["initial-state-stress"].initial
    assert st.attitude_deg.phi.max > 10.0 and st.rates_degps.q.max > 2.0
    c = shipped.model.constraints  # the paper's bounds, fixed
    assert (c.rates_degps.p, c.rates_degps.q, c.rates_degps.r, c.attitude_deg.phi, c.attitude_deg.theta) == (
        10.0, 10.0, 5.0, 60.0, 60.0)  # fmt: skip


def test_draws_span_teams_topologies_leaders_and_every_fault_kind(shipped: LoadedDistribution) -> None:
    sizes, leaders, kinds, steps = set(), set(), set(), set()
    graphs = set()
    for fam in ("benign", "scale", "faults-within-proof", "faults-outside-proof"):
        for s in range(30):
            d = draw_scenario(shipped, fam, s, check=lambda af, sp, a: None).data
            n = len(d["uavs"])
            sizes.add(n)
            leaders.add(sum(1 for x in d["graph"]["leader"] if x > 0))
            steps.add(len(d["reference"]["segments"]) - 1)
            A = d["graph"]["adjacency"]
            edges = sum(1 for i in range(n) for j in range(i) if A[i][j] > 0)
            degs = sorted(sum(1 for x in row if x > 0) for row in A)
            graphs.add("star" if n > 3 and degs[-1] == n - 1 and edges == n - 1 else
                       "ring" if n > 2 and edges == n and degs == [2] * n else
                       "chain" if edges == n - 1 and degs[-1] <= 2 else "other")  # fmt: skip
            kinds |= {(f["kind"], f["channel"] == "thrust") for f in d.get("faults", [])}
            for u in d["uavs"]:  # every start strictly inside the aircraft's bounds
                a, w = u["initial"]["attitude_deg"], u["initial"]["rates_degps"]
                assert abs(a["phi"]) < 60.0 and abs(a["theta"]) < 60.0 and 0.0 < u["initial"]["speed_mps"] < 100.0
                assert abs(w["p"]) < 10.0 and abs(w["q"]) < 10.0 and abs(w["r"]) < 5.0
    assert sizes == set(range(2, 9))
    assert leaders == {1, 2, 3}
    assert steps == {2, 3}
    assert {"star", "ring", "chain"} <= graphs
    assert {k for k, _ in kinds} == {"loss_of_effectiveness", "bias", "stuck", "lock_in_place", "float", "hard_over"}
    assert ("loss_of_effectiveness", True) in kinds  # thrust loss


def test_a_written_draw_flies_bit_for_bit_like_the_draw(tmp_path: Path) -> None:
    ld = _loaded(_small(1.5))
    from flightsim.studies.benchmark import shipped_gains

    ctrl = {"name": "fixed-time-ftc", "gains": {"fixed-time-ftc": shipped_gains("aerosonde")["fixed-time-ftc"]}}
    d = draw_scenario(ld, "all", 11, plant="analytic", controller=ctrl)
    assert d.data.get("faults") and d.data.get("network") and d.data["environment"]["wind_ned_mps"][0] != 0.0
    assert all("uncertainty" in u for u in d.data["uavs"])
    direct = MemorySink()
    sc = parse_scenario(copy.deepcopy(d.data), "<draw>")
    first = Simulation(LoadedScenario(sc, None, d.yaml()), direct).run()
    path = d.write(tmp_path / "draw.yaml")
    via_file = MemorySink()
    loaded = load_scenario(path)
    assert loaded.model == sc
    res = Simulation(loaded, via_file).run()
    assert (res.reason, res.t_end) == (first.reason, first.t_end)
    assert direct.records.keys() == via_file.records.keys()
    for topic, recs in direct.records.items():
        other = via_file.records[topic]
        if topic == "/events":  # an event names the file its entry came from: none for the in-memory draw
            assert {r["file"] for _, r in other} == {str(path)} and {r["file"] for _, r in recs} == {""}
            recs = [(t, {**r, "file": ""}) for t, r in recs]
            other = [(t, {**r, "file": ""}) for t, r in other]
        assert recs == other, topic
    assert len(direct.records["/uav1/state"]) > 100, res.message


# -- the start rule --------------------------------------------------------------------------------


def _glide_scenario(speed: float, theta: float) -> dict:
    from flightsim.resources import shipped_dir

    data = yaml.safe_load((shipped_dir("scenarios") / "paper_task2_turn_climb.yaml").read_text())
    data["duration_s"] = 0.1
    data["plant"] = "analytic"
    data["uavs"][1]["initial"].update(speed_mps=speed, attitude_deg={"phi": 0.0, "theta": theta, "psi": 0.0})
    return data


def test_a_glide_steeper_than_idle_starts_at_the_thrust_limit() -> None:
    """Issue 25's case: pitch -6 deg at 29.12 m/s needs negative thrust. The UAV starts at 0 N with
    the angle of attack and elevator that balance the normal force and pitching moment; the analytic
    plant's own dynamics, stepped once with those inputs, accelerate it along its path as the note says."""
    from flightsim.plants import make_plant
    from flightsim.plants.base import ZERO_DISTURBANCE

    data = _glide_scenario(29.12, -6.0)
    sim = Simulation(LoadedScenario(parse_scenario(data, "<glide>"), None, yaml.safe_dump(data)), MemorySink())
    assert len(sim.parts.start_notes) == 1 and sim.parts.start_notes[0].startswith(
        "uav2 starts out of equilibrium at its thrust"
    )
    assert "start_note" in sim.parts.run_metadata()
    ic = sim.parts.ics[1]
    assert ic.actuator.thrust == 0.0
    accel = float(sim.parts.start_notes[0].split("axial acceleration ")[1].split(" ")[0])
    assert accel > 0
    plant = make_plant("analytic", airframe=sim.parts.plant_airframe, dt=0.002, origin_altitude_m=0.0)
    s0 = plant.reset(ic)
    s1 = plant.step(ic.actuator, ZERO_DISTURBANCE)
    dV = (s1.V - s0.V) / 0.002
    assert dV == pytest.approx(accel, rel=0.05)
    # normal force and pitching moment balanced: no pitch acceleration at the start
    assert abs(s1.q) < 1e-3
    assert sim.run().reason.value == "finished"


def test_a_trim_error_names_the_uav_and_the_cause() -> None:
    from flightsim.trim import TrimError

    data = _glide_scenario(12.0, -5.0)
    with pytest.raises(TrimError, match=r"uavs\[1\] \(uav2\): cannot start at speed 12 m/s, pitch -5 deg") as e:
        Simulation(LoadedScenario(parse_scenario(data, "<slow>"), None, ""), MemorySink())
    assert "no trim at V = 12.0 m/s" in str(e.value)


def test_a_start_in_equilibrium_has_no_note() -> None:
    data = _glide_scenario(40.0, 0.0)
    sim = Simulation(LoadedScenario(parse_scenario(data, "<level>"), None, ""), MemorySink())
    assert sim.parts.start_notes == [] and "start_note" not in sim.parts.run_metadata()
    assert math.isclose(sim.parts.ics[1].actuator.thrust, sim.parts.ics[0].actuator.thrust, rel_tol=0.2)


# -- aerosonde-hifi: a plant that is not the controllers' model --------------------------------------

HIFI = data_file("distributions/aerosonde-hifi.yaml")
#: Where the hifi's families depart from the Aerosonde's (the file's header and docs/benchmark.md say why).
HIFI_DEPARTURES = {"initial.speed_mps", "reference.speed_mps", "reference.prefilter.speed_max_rate_mps2"}


@pytest.fixture(scope="module")
def hifi() -> LoadedDistribution:
    return load_distribution(HIFI)


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        if isinstance(v, dict) and v and not set(v) <= {"min", "max"}:
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def test_hifi_families_are_the_aerosondes_but_for_the_documented_speeds(shipped, hifi) -> None:
    """Same family names and sections as the Aerosonde's; every range the same except the speeds,
    the speed ramp and the speed bounds (their values: the file's header, docs/benchmark.md)."""
    h, a = hifi.model, shipped.model
    assert (h.aircraft, h.nominal_aircraft, a.nominal_aircraft) == ("aerosonde-hifi", "aerosonde", None)
    assert list(h.families) == list(a.families)
    for name in a.families:
        fh, fa = _flat(h.families[name].model_dump()), _flat(a.families[name].model_dump())
        assert fh.keys() == fa.keys(), name
        assert {k for k in fa if fh[k] != fa[k]} - {"description"} == HIFI_DEPARTURES, name
        f = h.families[name]
        lo, hi = (18.0, 31.0) if name == "initial-state-stress" else (20.0, 28.0)
        assert (f.initial.speed_mps.min, f.initial.speed_mps.max) == (lo, hi), name
        assert (f.reference.speed_mps.min, f.reference.speed_mps.max) == (20.0, 28.0), name
        assert f.reference.prefilter.speed_max_rate_mps2 == 1.0
    ch, ca = h.constraints.model_dump(), a.constraints.model_dump()
    assert ch.pop("speed_mps") == {"min": 15.0, "max": 40.0} and ca.pop("speed_mps") != {"min": 15.0, "max": 40.0}
    assert ch == ca  # the paper's p, q 10, r 5 deg/s, phi, theta 60 deg, on_breach stop


def test_hifi_speeds_are_inside_what_its_propulsion_holds() -> None:
    """The numbers the file's header and docs/benchmark.md quote (flightsim.studies.hifi_envelope,
    300 m), to their 0.1 N / 0.01 m/s^2: at the highest reference speed (28 m/s) a +5 deg pitch step
    is held with margin, also by a plant with mass and C_Dp 20 % up; at 30 m/s that plant's is not."""
    from flightsim.studies import hifi_envelope as E

    pts = {p.V_mps: p for p in E.envelope((28.0, 30.0, 31.0))}
    p28, p30, p31 = pts[28.0], pts[30.0], pts[31.0]
    assert [round(x, 1) for x in (p28.full_throttle_n, p28.level_n, p28.climb_n, p28.uncertain_climb_n)] == [
        28.0, 12.8, 18.9, 20.2]  # fmt: skip
    assert [round(x, 1) for x in (p30.full_throttle_n, p30.climb_n, p30.uncertain_climb_n)] == [22.5, 21.9, 24.1]
    assert round(p28.level_excess_mps2, 2) == 1.12 and round(p28.full_throttle_n - p28.level_n, 1) == 15.1
    assert [round(x, 1) for x in (p31.level_n, p31.full_throttle_n)] == [15.1, 19.7]
    assert p28.uncertain_climb_n < p28.full_throttle_n and p30.uncertain_climb_n > p30.full_throttle_n
    assert E.lowest_level_speed() == 12.5  # the 15 m/s bound is 1.2 times it


def test_unknown_nominal_aircraft_is_refused_naming_file_and_field() -> None:
    data = _small()
    data["nominal_aircraft"] = "no-such-plane"
    with pytest.raises(DistributionError) as e:
        parse_distribution(data, "d.yaml")
    assert "d.yaml: nominal_aircraft: expected one of [" in str(e.value) and "'aerosonde'" in str(e.value)
    data["nominal_aircraft"] = 3
    with pytest.raises(DistributionError, match="d.yaml: nominal_aircraft: Input should be a valid string"):
        parse_distribution(data, "d.yaml")


def test_hifi_draws_carry_the_nominal_and_pair_with_the_aerosondes(shipped, hifi) -> None:
    """Every draw names the nominal aircraft for its controllers (kept, after ``name``, when a
    controller block is set; another nominal is refused); a draw depends on (family, seed) only, so
    the hifi's seed s has the Aerosonde's team, graph, offsets and faults."""
    from flightsim.distributions import with_controller

    none = lambda af, s, a: None  # noqa: E731
    for fam in hifi.model.families:
        for s in range(3):
            d = draw_scenario(hifi, fam, s, check=none).data
            assert d["aircraft"] == "aerosonde-hifi" and d["controller"] == {"nominal_aircraft": "aerosonde"}
            assert parse_scenario(copy.deepcopy(d), "<hifi>").controller.nominal_aircraft == "aerosonde"
            a = draw_scenario(shipped, fam, s, check=none).data
            assert d["graph"] == a["graph"] and d.get("faults") == a.get("faults") and d["seed"] == a["seed"]
            att = [u["initial"]["attitude_deg"] for u in d["uavs"]]
            assert att == [u["initial"]["attitude_deg"] for u in a["uavs"]]
            assert all(20.0 <= seg["speed_mps"] <= 28.0 for seg in d["reference"]["segments"])
    ctrl = {"name": "pid", "gains": {"pid": {}}}
    d = draw_scenario(hifi, "benign", 0, controller=ctrl)
    assert list(d.data["controller"].items()) == [("name", "pid"), ("nominal_aircraft", "aerosonde"),
                                                  ("gains", {"pid": {}})]  # fmt: skip
    assert list(d.data).index("controller") == list(d.data).index("constraints") + 1
    assert with_controller(d.data, {"name": "pid", "nominal_aircraft": "aerosonde"})["controller"]["name"] == "pid"
    with pytest.raises(DistributionError, match="benign, seed 0: controller.nominal_aircraft: .* got 'c172p'"):
        draw_scenario(hifi, "benign", 0, controller={"name": "pid", "nominal_aircraft": "c172p"})


def test_hifi_uncertain_plants_scale_the_hifi_and_are_checked_against_its_propeller(hifi) -> None:
    """The factors scale the plant's airframe (aerosonde-hifi, 13.5 kg), not the nominal's (11 kg);
    trim_check refuses a speed the propeller cannot hold level (top level speed about 32.3 m/s,
    docs/airframe.md); every drawn plant passes it at its speeds, and plants are redrawn (counted)."""
    from flightsim.airframe import load_airframe
    from flightsim.uncertainty import apply

    af = load_airframe("aerosonde-hifi")
    assert trim_check(af, [20.0, 28.0, 32.0], 300.0) is None
    why = trim_check(af, [28.0, 33.0], 300.0)
    assert why is not None and "at V = 33.0 m/s needs 16.8 N, more than the propeller's 13.9 N at full throttle" in why
    assert trim_check(load_airframe("aerosonde"), [33.0, 45.0], 300.0) is None  # no propeller: the 120 N thrust limit
    seen: list[float] = []

    def record(plant, speeds, alt):
        seen.append(plant.mass_kg)
        return trim_check(plant, speeds, alt)

    redraws = plants = 0
    for s in range(10):
        d = draw_scenario(hifi, "uncertainty", s, check=record)
        redraws += d.redraws
        plants += len(d.data["uavs"])
        height = d.data["uavs"][0]["initial"]["position_m"]["height"]
        speeds = [seg["speed_mps"] for seg in d.data["reference"]["segments"]]
        for u in d.data["uavs"]:
            b = u["uncertainty"]
            factors = {"mass": b["mass"], **{f"inertia.{k}": v for k, v in b["inertia"].items()},
                       **{f"coefficients.{k}": v for k, v in b["coefficients"].items()}}  # fmt: skip
            plant = apply(af, factors)
            assert plant.mass_kg == pytest.approx(13.5 * b["mass"])
            assert trim_check(plant, [u["initial"]["speed_mps"], *speeds], height) is None
    assert redraws > 0 and plants <= len(seen) <= plants + redraws  # each kept plant checked (and rigid ones refused)
    assert min(seen) > 13.5 * 0.59 and max(seen) > 11.0 * 1.4  # the hifi's mass scaled, not the nominal's


def test_a_written_hifi_draw_flies_bit_for_bit_like_the_draw_on_jsbsim(tmp_path: Path) -> None:
    """As the Aerosonde's test above, on the plant the benchmark flies (JSBSim, the hifi's motor and
    propeller), 0.6 s, with the hifi file's speeds and bounds: the file carries the nominal, and the
    controllers get it. pid with ``on_breach: log`` flies the whole 0.6 s whatever the law does (the
    barrier law stops where its scaling is undefined, and the shipped law breaches early on many
    hifi draws: docs/benchmark.md), so the comparison always covers the same 300 ticks."""
    raw = _small(0.6)
    raw.update(name="small-hifi", aircraft="aerosonde-hifi", nominal_aircraft="aerosonde")
    hifi_raw = yaml.safe_load(HIFI.read_text())
    raw["constraints"] = {**hifi_raw["constraints"], "on_breach": "log"}
    fam = raw["families"]["all"]
    fam["initial"]["speed_mps"] = hifi_raw["families"]["benign"]["initial"]["speed_mps"]
    fam["reference"]["speed_mps"] = hifi_raw["families"]["benign"]["reference"]["speed_mps"]
    fam["reference"]["first_step_s"] = {"min": 0.3, "max": 0.3}
    fam["faults"]["onset_s"] = {"min": 0.1, "max": 0.4}
    ld = _loaded(raw)
    d = draw_scenario(ld, "all", 11, plant="jsbsim", controller={"name": "pid"})
    assert d.data.get("faults") and d.data.get("network") and all("uncertainty" in u for u in d.data["uavs"])
    sc = parse_scenario(copy.deepcopy(d.data), "<draw>")
    direct = MemorySink()
    sim = Simulation(LoadedScenario(sc, None, d.yaml()), direct)
    meta = sim.parts.run_metadata()
    assert (meta["aircraft"], meta["nominal_aircraft"]) == ("aerosonde-hifi", "aerosonde")
    first = sim.run()
    path = d.write(tmp_path / "draw.yaml")
    loaded = load_scenario(path)
    assert loaded.model == sc and "nominal_aircraft: aerosonde" in path.read_text()
    via_file = MemorySink()
    res = Simulation(loaded, via_file).run()
    assert (res.reason, res.t_end) == (first.reason, first.t_end)
    assert direct.records.keys() == via_file.records.keys()
    for topic, recs in direct.records.items():
        other = via_file.records[topic]
        if topic == "/events":
            recs = [(t, {**r, "file": ""}) for t, r in recs]
            other = [(t, {**r, "file": ""}) for t, r in other]
        assert recs == other, topic
    assert res.t_end == pytest.approx(0.6) and len(direct.records["/uav1/state"]) > 100, res.message
    assert {"propeller_speed_radps", "motor_torque_nm"} <= set(direct.records["/uav1/actuator"][-1][1])
