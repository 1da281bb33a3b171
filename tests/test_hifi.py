"""aerosonde-hifi: the second aircraft (Beard & McLain 2012 set A with its unphysical terms corrected,
mavsim's motor and propeller computed by JSBSim) and the thrust interface (flightsim.plants.thrust)."""

from __future__ import annotations

import math

import pytest

from flightsim.airframe import load_airframe
from flightsim.jsbsim_model import generate_xml, main, model_path
from flightsim.plants import make_plant
from flightsim.plants.base import ZERO_DISTURBANCE, Command, InitialCondition
from flightsim.plants.jsbsim_plant import SLUGFT3_KGM3
from flightsim.plants.thrust import PropellerMotor, ThrustMap

HIFI = load_airframe("aerosonde-hifi")
MOTOR = HIFI.propulsion.motor


def test_shipped_hifi_xml_is_the_generated_one():
    assert model_path("aerosonde-hifi").read_text() == generate_xml(HIFI)
    assert main(["aerosonde-hifi", "--check"]) == 0


def test_hifi_numbers_are_the_2012_book_set_corrected_not_the_nominal():
    """Set A of randybeard/mavsim_template_files (airframe-data.md), where the nominal has set B, with
    the six terms that break a physical check (or, C_mq, are a tenth of what its tail gives) replaced
    by flightsim.studies.hifi_corrections' estimates (tests/test_physical_checks.py holds them)."""
    nom = load_airframe("aerosonde")
    a, b = HIFI.aero, nom.aero
    assert HIFI.mass_kg == 13.5 and nom.mass_kg == 11.0
    assert (a.C_L0, a.C_Lq) == (0.28, 0.0)
    assert (a.C_m0, a.C_ma, a.C_mde) == (-0.02338, -0.38, -0.5)
    assert (a.C_lb, a.C_lp, a.C_lr, a.C_lda) == (-0.12, -0.26, 0.14, 0.08)
    assert (a.C_nb, a.C_np, a.C_nr, a.C_ndr) == (0.25, 0.022, -0.35, -0.032)
    assert (a.C_La, a.C_Lde, a.C_mq, a.C_Ydr, a.C_ldr, a.C_nda) == (5.786, 0.1016, -17.2, 0.0991, 0.004863, -0.003197)
    assert (b.C_La, b.C_mq) == (5.61, -38.21)
    assert (HIFI.Jx, HIFI.Jy, HIFI.Jz, HIFI.Jxz) == (nom.Jx, nom.Jy, nom.Jz, nom.Jxz)


def test_hifi_lateral_controls_arrive_halved_not_rotated():
    """docs/airframe.md: the roll and yaw moments a controller asks of the nominal's aileron and rudder
    (C_lda, C_ldr; C_nda, C_ndr) arrive on aerosonde-hifi through B_hifi B_nom^-1. With the 2012 set's
    own C_ldr (44 times the nominal's) and proverse C_nda its eigenvalues were 0.43 +- 0.76j (the
    moments rotated by 61 deg, which no gain margin absorbs); corrected, 0.466 +- 0.025j: half the
    control power, rotated by 3 deg."""
    import dataclasses

    import numpy as np

    def lateral(af):
        a = af.aero
        return np.array([[a.C_lda, a.C_ldr], [a.C_nda, a.C_ndr]])

    nom = load_airframe("aerosonde")
    set_a = dataclasses.replace(HIFI, aero=dataclasses.replace(HIFI.aero, C_ldr=0.105, C_nda=0.06))
    ev = np.linalg.eigvals(lateral(set_a) @ np.linalg.inv(lateral(nom)))
    assert sorted(ev.imag) == pytest.approx([-0.759, 0.759], abs=1e-3) and ev.real == pytest.approx(
        [0.425] * 2, abs=1e-3
    )
    assert math.degrees(abs(np.angle(ev[0]))) == pytest.approx(60.8, abs=0.1)
    ev = np.linalg.eigvals(lateral(HIFI) @ np.linalg.inv(lateral(nom)))
    assert sorted(ev.imag) == pytest.approx([-0.0246, 0.0246], abs=1e-4) and abs(ev[0]) == pytest.approx(
        0.466, abs=1e-3
    )
    assert math.degrees(abs(np.angle(ev[0]))) == pytest.approx(3.0, abs=0.05)
    assert HIFI.aero.C_nda * nom.aero.C_nda > 0  # adverse yaw on both


def test_published_motor_model_numbers():
    """mavsim_public's parameters: KV 145 rpm/V -> K_V = 0.0659 V s/rad; at 25 m/s, throttle 1,
    rho 1.2682 the steady speed solves the torque balance (checked by putting it back)."""
    assert MOTOR.k_v == pytest.approx(60.0 / (2.0 * math.pi * 145.0), rel=1e-15)
    assert MOTOR.k_v == pytest.approx(0.0659, abs=5e-5)
    for dt, V in ((1.0, 25.0), (0.6, 15.0), (0.8, 30.0)):
        om = MOTOR.omega_steady(dt, V, 1.2682)
        _, Q = MOTOR.thrust_torque_at(om, V, 1.2682)
        assert MOTOR.motor_torque(dt, om) == pytest.approx(Q, rel=1e-9)


def _plant(V: float, thrust_n: float):
    p = make_plant("jsbsim", airframe=HIFI, dt=0.002, origin_altitude_m=0.0, origin_latitude_deg=34.25)
    ic = InitialCondition(0.0, 0.0, -150.0, V, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, Command(thrust_n, 0, 0, 0))
    p.reset(ic)
    return p


@pytest.mark.parametrize("V", [0.5, 10.0, 20.0, 30.0])
@pytest.mark.parametrize("thrust_n", [5.0, 20.0, 40.0])
def test_jsbsim_propulsion_is_the_published_motor_and_propeller(V, thrust_n):
    """JSBSim's brushless DC motor and propeller tables against mavsim's model: at the rotor speed
    JSBSim reached after the reset's spin-up, thrust and torque are the published C_T, C_Q fits to
    1e-3 or 0.01 N (table interpolation 1.1e-5 of C_T; JSBSim computes them with the rotor speed at the start
    of the frame and reports the speed after the frame's update, the rotor still settling by up to
    3e-4; the advance ratio on the body-x air speed, u = V here); the rotor speed is the motor's steady
    speed at that throttle to 0.3 % (the spin-up ends 0.1 s after a re-start, and JSBSim's motor has
    a dead band |i| < i0 that mavsim's has not)."""
    p = _plant(V, thrust_n)
    thr, thr_out, om, Q_jsb, _ = p.propulsion_row
    if p.saturated["thrust"]:
        assert thr == 1.0  # beyond what full throttle gives at this speed: reported
    rho = p.read_property("atmosphere/rho-slugs_ft3") * SLUGFT3_KGM3
    u = p.read_property("velocities/u-aero-fps") * 0.3048
    T_ref, Q_ref = MOTOR.thrust_torque_at(om, u, rho)
    T_jsb = p.actuator.thrust
    Q_prop = p.read_property("propulsion/engine/propeller-power-ftlbps") * 1.3558179483314 / om
    assert T_jsb == pytest.approx(T_ref, rel=1e-3, abs=0.01)
    assert Q_prop == pytest.approx(Q_ref, rel=1e-3, abs=1e-4)
    # JSBSim's motor torque: K_Q (i - i0), i = (V_in - K_V Omega) / R (its constant 1.3558 N m/ft lbf)
    assert Q_jsb == pytest.approx(MOTOR.motor_torque(thr_out, om), rel=1e-4)
    assert om == pytest.approx(MOTOR.omega_steady(thr_out, u, rho), rel=3e-3)
    # the motor torque reacts on the airframe: a rolling moment -sense * Q (JSBSim's propeller)
    l_prop = p.read_property("moments/l-prop-lbsft") * 1.3558179483314
    assert l_prop == pytest.approx(-HIFI.propulsion.sense * MOTOR.motor_torque(thr_out, om), rel=5e-3)
    p.close()


def test_map_error_against_jsbsim_is_small_but_not_zero():
    """The thrust interface's map (steady state, J on the airspeed) against JSBSim's propeller
    right after the reset: the commanded 20 N at 20 m/s arrive within 3 %."""
    p = _plant(20.0, 20.0)
    assert p.actuator.thrust == pytest.approx(20.0, rel=0.03)
    assert p.actuator.thrust != pytest.approx(20.0, rel=1e-6)
    p.close()


def test_spin_up_dynamics_of_the_rotor():
    """A throttle step: the rotor speed follows over tens of milliseconds (rotor inertia), not at once."""
    p = _plant(20.0, 5.0)
    om0 = p.propulsion_row[2]
    p.step(Command(40.0, 0, 0, 0), ZERO_DISTURBANCE)
    p.step(Command(40.0, 0, 0, 0), ZERO_DISTURBANCE)
    om2 = p.propulsion_row[2]
    for _ in range(500):
        p.step(Command(40.0, 0, 0, 0), ZERO_DISTURBANCE)
    om_end = p.propulsion_row[2]
    assert om0 < om2 < om_end
    assert (om2 - om0) < 0.5 * (om_end - om0)
    p.close()


# -- the thrust map --------------------------------------------------------------------------------
def _map() -> ThrustMap:
    return ThrustMap.from_motor(MOTOR, [0.0, 10.0, 20.0, 30.0], [0.02 * i for i in range(51)], 1.225)


def test_thrust_map_inverse_round_trips_and_reports_limits():
    m = _map()
    for V in (0.0, 5.0, 17.0, 30.0):
        for rho in (1.225, 1.0):
            lo, hi = m.thrust(0.0, V, rho), m.thrust(1.0, V, rho)
            for T in (lo + 0.1 * (hi - lo), 0.5 * (lo + hi), hi - 1e-6):
                r = m.throttle(T, V, rho)
                assert r.limit == 0 and 0.0 <= r.throttle <= 1.0
                assert m.thrust(r.throttle, V, rho) == pytest.approx(T, abs=1e-9)
            above = m.throttle(hi + 5.0, V, rho)
            assert (above.throttle, above.limit) == (1.0, 1) and above.thrust_n == pytest.approx(hi)
            below = m.throttle(lo - 5.0, V, rho)
            assert (below.throttle, below.limit) == (0.0, -1)


def test_thrust_map_scales_with_density_and_matches_the_model_at_the_nodes():
    m = _map()
    assert m.thrust(0.5, 20.0, 0.6125) == pytest.approx(0.5 * m.thrust(0.5, 20.0, 1.225), rel=1e-12)
    assert m.thrust(0.8, 20.0, 1.225) == pytest.approx(MOTOR.thrust_torque(0.8, 20.0, 1.225)[0], rel=1e-12)


def test_thrust_map_takes_plain_arrays_and_rejects_a_non_monotone_row():
    m = ThrustMap([10.0, 20.0], [0.0, 0.5, 1.0], [[0.0, 10.0, 30.0], [-5.0, 5.0, 20.0]], 1.2)
    assert m.thrust(0.5, 15.0, 1.2) == pytest.approx(7.5)
    assert m.throttle(7.5, 15.0, 1.2).throttle == pytest.approx(0.5)
    with pytest.raises(ValueError, match="decreases with throttle at V = 20"):
        ThrustMap([10.0, 20.0], [0.0, 1.0], [[0.0, 1.0], [2.0, 1.0]], 1.2)
    with pytest.raises(ValueError, match="strictly increasing"):
        ThrustMap([10.0, 10.0], [0.0, 1.0], [[0.0, 1.0], [0.0, 1.0]], 1.2)


def test_published_propulsion_cannot_fly_the_papers_speeds():
    """The measured limit that keeps the paper's 40-60 m/s tasks off this aircraft: at full throttle
    mavsim's propeller gives no thrust beyond about 38 m/s (C_T(J) = 0 at J = 0.69)."""
    assert MOTOR.thrust_torque(1.0, 36.0, 1.225)[0] > 0.0 > MOTOR.thrust_torque(1.0, 40.0, 1.225)[0]
    assert isinstance(MOTOR, PropellerMotor)


# -- compare-plants: the high-fidelity plant against the nominal ----------------------------------
def _slow_scenario() -> dict:
    """Two UAVs at 25 m/s (a speed the published propulsion reaches), a speed and roll step at 1 s."""
    import copy

    from conftest import BASE

    d = copy.deepcopy(BASE)
    for u in d["uavs"]:
        u["initial"]["speed_mps"] = 25.0
        u["initial"]["attitude_deg"] = {"theta": 5.0}
    d["reference"] = {
        "segments": [
            {"start_s": 0.0, "speed_mps": 25.0, "attitude_deg": {"theta": 5.0}},
            {"start_s": 1.0, "speed_mps": 27.0, "attitude_deg": {"theta": 5.0, "phi": 10.0}},
        ]
    }
    d["duration_s"] = 3.0
    d["constraints"] = {"speed_mps": {"min": 15.0, "max": 40.0}}
    return d


def test_compare_plants_on_hifi_differs_beyond_the_consistency_of_the_two_plants():
    """JSBSim on aerosonde-hifi against the analytic plant on the nominal differs far more than JSBSim
    and the analytic plant on the same model (the consistency test of the two implementations): the
    plant now has its own Delta F, Delta M: above the bands' difference floors and 20 times the
    same-model difference (measured, docs/comparison.md: theta RMSE 1.6 floors and 44 times, the
    corrected hifi's pitch being the closest to the nominal's)."""
    from flightsim.analysis.compare import fly, plant_differences
    from flightsim.analysis.metrics import metrics_of
    from flightsim.scenario import LoadedScenario, parse_scenario

    L = LoadedScenario(parse_scenario(_slow_scenario()), None, "")
    runs = {
        "analytic": fly(L, "analytic", "pid"),
        "jsbsim": fly(L, "jsbsim", "pid"),
        "hifi": fly(L, "jsbsim", "pid", aircraft="aerosonde-hifi"),
    }
    assert all(r.ok for r, _ in runs.values())
    meta = runs["hifi"][1].metadata["run"]
    assert (meta["aircraft"], meta["nominal_aircraft"]) == ("aerosonde-hifi", "aerosonde")
    # the propeller's record on /uav{i}/actuator: throttle, rotor speed, motor torque and current
    act = runs["hifi"][1].uav(1).actuator
    assert act["propeller_speed_radps"].min() > 300.0 and 0.0 < act["throttle"].max() <= 1.0
    m = {k: metrics_of(log) for k, (_, log) in runs.items()}
    same = plant_differences(m["jsbsim"], m["analytic"])
    hifi = plant_differences(m["hifi"], m["analytic"])
    for i in ("1", "2"):
        for k, floor in (("phi.rmse", 8.7e-4), ("theta.rmse", 8.7e-4), ("margins.min", 0.01)):
            d_same, d_hifi = abs(same[i][k]["difference"]), abs(hifi[i][k]["difference"])
            assert d_same < floor  # the consistency tolerance (the bands' difference floors)
            assert d_hifi > floor and d_hifi > 20.0 * d_same, (i, k, d_same, d_hifi)
        rel = abs(hifi[i]["effort.thrust"]["difference"]) / hifi[i]["effort.thrust"]["analytic"]
        assert rel > 0.05 > abs(same[i]["effort.thrust"]["difference"]) / same[i]["effort.thrust"]["analytic"]


@pytest.mark.parametrize("controller", ["fixed-time-ftc", "pid"])
def test_bumpless_start_on_a_plant_that_is_not_the_nominal(controller):
    """The controllers start from the deflections the plant's actuators hold (its own trim), not from
    the nominal's trim: on aerosonde-hifi at 40 m/s the two trims' elevators differ by 4.1 deg
    (nominal +1.64, hifi -2.48), which the first command used to step the elevator by; fixed-time-ftc's
    ``start: trim`` and pid's feedforward now give the plant's trim elevator on the first tick."""
    from conftest import SCENARIOS
    from flightsim.analysis.compare import fly, with_duration
    from flightsim.scenario import load_scenario
    from flightsim.trim import trim

    loaded = with_duration(load_scenario(SCENARIOS / "paper_task1_penetration.yaml"), 0.004)
    res, log = fly(loaded, "jsbsim", controller, aircraft="aerosonde-hifi")
    assert res.ok
    de_plant = log.uav(2).actuator["elevator"][0]  # UAV 2: level, no initial bank
    rho = 1.2075  # ISA at 150 m
    de_nominal = trim(load_airframe("aerosonde"), 40.0, rho, theta=0.0).elevator
    assert de_plant == pytest.approx(trim(HIFI, 40.0, rho, theta=0.0).elevator, abs=math.radians(0.01))
    assert abs(de_nominal - de_plant) > math.radians(4.0)
    assert log.uav(2).command["elevator"][0] == pytest.approx(de_plant, abs=math.radians(0.01))


@pytest.mark.parametrize(("task", "margin"), [("paper_task1_penetration", 0.50), ("paper_task2_turn_climb", 0.39)])
def test_paper_tasks_on_corrected_hifi_finish_with_the_documented_margins(paper_runs, task, margin):
    """docs/airframe.md: on the corrected aerosonde-hifi the shipped controller (extended law,
    controllers on the nominal) finishes both paper tasks with every bound held, smallest normalised
    margin (worst UAV) 0.50 and 0.39 (0.46 before issue 26's law), though full throttle gives -8 N at
    40 m/s from the first tick
    and V decays from 40 m/s to about 34 m/s (Task 1) and 28 m/s (Task 2) against the 60 m/s
    reference. (With the 2012 set's own terms, p was breached at 0.176 s.) The runs of the CI bands
    (tests/test_ci_bands.py, entries <task>_hifi)."""
    from flightsim.analysis.metrics import metrics_of

    res, log = paper_runs.get(f"{task}.yaml", "jsbsim", aircraft="aerosonde-hifi")
    assert res.ok, res.message
    m = metrics_of(log)
    assert round(min(u["margins"]["min"]["min"] for u in m["uavs"].values()), 2) == margin
    act = log.uav(1).actuator
    assert act["throttle"][0] == 1.0 and act["thrust_saturated"][0] == 1.0 and act["thrust"][0] < -8.0
    v_end = {"paper_task1_penetration": 34.0, "paper_task2_turn_climb": 28.0}[task]
    assert all(log.uav(i).state["V"].min() == pytest.approx(v_end, abs=0.5) for i in (1, 2, 3))


def test_cruise_of_the_shipped_controller_swings_at_its_throttle_cuts():
    """docs/airframe.md, measured: on scenarios/hifi_cruise.yaml (25 m/s, the plant trimmed at 14.5 N,
    throttle 0.80) the paper's speed law (30) commands T_x0 = 0 at zero speed error, so the throttle
    drops, the motor brakes the rotor (torque from -0.15 to below -4 N m within 10 ms) and its
    reaction rolls the airframe (JSBSim's l_prop = -sense Q): p grows before any aileron has moved
    much, to 5.8 deg/s, and recovers; at the 2 s speed and bank step the thrust command swings from
    14 N below 0 and up to 28 N within 0.15 s, the motor torque with it, and p reaches its
    10 deg/s bound at 2.152 s (UAV 1). pid, whose first thrust command is the trim's, has no such
    swing."""
    from conftest import SCENARIOS
    from flightsim.analysis.compare import fly, with_duration
    from flightsim.scenario import load_scenario

    loaded = load_scenario(SCENARIOS / "hifi_cruise.yaml")
    res, log = fly(loaded, "jsbsim", "fixed-time-ftc")
    assert res.reason.value == "constraint_breached" and res.t_end == pytest.approx(2.152, abs=0.001)
    assert res.message.startswith("uav1: p =")
    cmd, act, st = log.uav(1).command, log.uav(1).actuator, log.uav(1).state
    t = st.t - st.t[0]
    assert cmd["thrust"][0] == pytest.approx(0.0, abs=1e-9) and act["throttle"][0] == pytest.approx(0.80, abs=0.01)
    assert act["motor_torque_nm"][5] < -4.0 < -0.1 < act["motor_torque_nm"][0] + 0.1
    assert math.degrees(st["p"][5]) > 1.0 and abs(math.degrees(act["aileron"][5])) < 0.2
    assert 5.0 < math.degrees(abs(st["p"][t < 2.0]).max()) < 6.0
    step = (cmd.t - st.t[0] > 2.0) & (cmd.t - st.t[0] < 2.15)
    assert cmd["thrust"][step].min() < 0.0 and cmd["thrust"][step].max() > 25.0
    step = (act.t - st.t[0] > 2.0) & (act.t - st.t[0] < 2.15)
    assert act["motor_torque_nm"][step].min() < -7.0 and act["motor_torque_nm"][step].max() > 6.0
    _, log = fly(with_duration(loaded, 0.02), "jsbsim", "pid")
    assert log.uav(1).command["thrust"][0] == pytest.approx(log.uav(1).actuator["thrust"][0], rel=0.05)
    assert log.uav(1).actuator["motor_torque_nm"].min() > -1.0


def test_hifi_log_actuator_record_validates_with_one_type_per_field(tmp_path):
    """The propeller fields on /uav{i}/actuator: documented, one JSON type each (Foxglove's parser
    takes no type lists), every message valid against its schema; the run metadata names both models."""
    import json

    import jsonschema
    from mcap.reader import make_reader

    from conftest import write_scenario
    from flightsim.log.foxglove import open_log
    from flightsim.plants.thrust import PROPULSION_FIELDS
    from flightsim.scenario import load_scenario
    from flightsim.sim import Simulation

    data = _slow_scenario()
    data.update(
        duration_s=0.2,
        plant="jsbsim",
        aircraft="aerosonde-hifi",
        controller={"name": "pid", "nominal_aircraft": "aerosonde"},
    )
    loaded = load_scenario(write_scenario(tmp_path, data))
    out = tmp_path / "h.mcap"
    assert Simulation(loaded, open_log(out, loaded.model)).run().ok
    with out.open("rb") as f:
        reader = make_reader(f)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        seen = 0
        for schema, _, message in reader.iter_messages(topics=["/uav1/actuator"]):
            s = json.loads(schema.data)
            for k in PROPULSION_FIELDS:
                assert s["properties"][k]["type"] == "number" and s["properties"][k]["description"]
            jsonschema.Draft7Validator(s).validate(json.loads(message.data))
            seen += 1
    assert seen == 100  # one per step
    assert (meta["run"]["aircraft"], meta["run"]["nominal_aircraft"]) == ("aerosonde-hifi", "aerosonde")
