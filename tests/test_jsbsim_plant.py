"""The JSBSim plant and its generated aircraft: the shipped XML is the generator's output, its
numbers are the airframe's, the tables match the analytic coefficients, the initial condition,
wind, actuators, disturbances and turbulence behave as documented, and nothing is written to disk."""

import argparse
import dataclasses
import json
import math
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import yaml

from conftest import SCENARIOS, wrapping, wrapping_all
from flightsim.actuators import ActuatorChannel
from flightsim.aero import drag_coefficient_alpha, lift_coefficient_alpha, stall_sigma
from flightsim.airframe import CHANNELS, load_airframe
from flightsim.atmosphere import isa_density
from flightsim.bench import add_parser, bench_bare_jsbsim, bench_closed_loop, cmd_bench, scaled_scenario
from flightsim.errors import AircraftError
from flightsim.frames import R1
from flightsim.jsbsim_model import (
    CD_ALPHA,
    CL_ALPHA,
    FT_M,
    JSBSIM_SLUGTOLB,
    LBF_N,
    LBFFT_NM,
    SLUG_KG,
    SLUGFT2_KGM2,
    alpha_grid_rad,
    generate_xml,
    main,
    model_path,
)
from flightsim.plants import jsbsim_plant as jp
from flightsim.plants import make_plant
from flightsim.plants.analytic import AnalyticPlant
from flightsim.plants.base import STATE_FIELDS, ZERO_DISTURBANCE, Command, Disturbance, InitialCondition
from flightsim.plants.jsbsim_plant import (
    PROPERTIES,
    WGS84_A_M,
    WGS84_B_M,
    JSBSimPlant,
    LocalFrame,
    ecef_to_geodetic,
    geodetic_to_ecef,
)
from flightsim.scenario import Turbulence, parse_scenario
from flightsim.trim import trim

AF = load_airframe("aerosonde")
DT = 0.002
ORIGIN = dict(origin_altitude_m=0.0, origin_latitude_deg=34.25, origin_longitude_deg=108.95)
COL = {f: i for i, f in enumerate(STATE_FIELDS)}


def plant(**kw) -> JSBSimPlant:
    args = dict(airframe=AF, dt=DT, **ORIGIN)
    args.update(kw)
    return JSBSimPlant(**args)


def trim_ic(V=40.0, height=150.0, north=0.0, east=0.0, **kw) -> InitialCondition:
    tp = trim(AF, V, isa_density(height))
    base = dict(
        north=north,
        east=east,
        down=-height,
        u=tp.u,
        v=0.0,
        w=tp.w,
        phi=0.0,
        theta=tp.theta,
        psi=0.0,
        p=0.0,
        q=0.0,
        r=0.0,
        actuator=Command(tp.thrust, 0.0, tp.elevator, 0.0),
    )
    base.update(kw)
    return InitialCondition(**base)


# -- the generated model ---------------------------------------------------------------------------
def test_shipped_xml_is_exactly_the_generated_one():
    """Every shared number is provably the airframe file's: the shipped XML is the generator's output."""
    assert model_path("aerosonde").read_text() == generate_xml(AF)
    assert main(["aerosonde", "--check"]) == 0


def test_xml_layout_and_numbers_round_trip():
    root = ET.fromstring(generate_xml(AF))
    assert root.tag == "fdm_config" and root.get("version") == "2.0"
    assert root.find("output") is None
    m = root.find("metrics")
    assert float(m.find("wingarea").text) * FT_M**2 == pytest.approx(AF.S_m2, rel=1e-15)
    assert float(m.find("wingspan").text) * FT_M == pytest.approx(AF.b_m, rel=1e-15)
    assert float(m.find("chord").text) * FT_M == pytest.approx(AF.c_m, rel=1e-15)
    mb = root.find("mass_balance")
    assert mb.get("negated_crossproduct_inertia") == "false"
    assert float(mb.find("emptywt").text) / JSBSIM_SLUGTOLB * SLUG_KG == pytest.approx(AF.mass_kg, rel=1e-15)
    assert float(mb.find("ixz").text) * SLUGFT2_KGM2 == pytest.approx(AF.Jxz, rel=1e-15)
    acts = {a.get("name"): a for a in root.iter("actuator")}
    for ch in CHANNELS:
        a, spec = acts[f"fcs/{ch}-actuator"], AF.actuators[ch]
        assert float(a.find("lag").text) == spec.bandwidth_radps
        assert float(a.find("rate_limit").text) == spec.rate_limit
        assert (float(a.find("clipto/min").text), float(a.find("clipto/max").text)) == (spec.lo, spec.hi)
    axes = [ax.get("name") for ax in root.find("aerodynamics").iter("axis")]
    assert axes == ["DRAG", "SIDE", "LIFT", "ROLL", "PITCH", "YAW"]
    assert LBFFT_NM == pytest.approx(SLUGFT2_KGM2, rel=1e-15)


def test_jsbsim_mass_and_inertia_are_the_airframes():
    """After loading, JSBSim's mass is 11 kg and its inertia matrix has J13 = -Jxz (paper (5))."""
    P = plant()
    P.reset(trim_ic())
    get = P.read_property
    assert get("inertia/mass-slugs") * SLUG_KG == pytest.approx(AF.mass_kg, rel=1e-14)
    assert get("inertia/ixx-slugs_ft2") * SLUGFT2_KGM2 == pytest.approx(AF.Jx, rel=1e-14)
    assert get("inertia/iyy-slugs_ft2") * SLUGFT2_KGM2 == pytest.approx(AF.Jy, rel=1e-14)
    assert get("inertia/izz-slugs_ft2") * SLUGFT2_KGM2 == pytest.approx(AF.Jz, rel=1e-14)
    assert get("inertia/ixz-slugs_ft2") * SLUGFT2_KGM2 == pytest.approx(AF.inertia[0][2], rel=1e-14)
    assert AF.inertia[0][2] == -AF.Jxz
    assert get("metrics/Sw-sqft") * FT_M**2 == pytest.approx(AF.S_m2, rel=1e-14)


def _coefficients_at(P: JSBSimPlant, alphas) -> tuple[np.ndarray, np.ndarray]:
    """JSBSim's CL and CD table outputs after a run_ic at each alpha (V = 40 m/s)."""
    fdm = P.fdm
    cl, cd = [], []
    for a in alphas:
        fdm["ic/u-fps"] = 40.0 * math.cos(a) / FT_M
        fdm["ic/w-fps"] = 40.0 * math.sin(a) / FT_M
        fdm.run_ic()
        assert P.read_property("aero/alpha-rad") == pytest.approx(a, abs=1e-12)
        cl.append(P.read_property(CL_ALPHA))
        cd.append(P.read_property(CD_ALPHA))
    return np.array(cl), np.array(cd)


def test_tables_equal_the_analytic_coefficients_below_12_deg():
    """Linear interpolation in the tables is within 1e-4 of the analytic C_L and C_D for |alpha| < 12 deg."""
    P = plant()
    P.reset(trim_ic())
    alphas = np.linspace(-math.radians(12), math.radians(12), 331)  # off the 0.5 deg grid mostly
    cl, cd = _coefficients_at(P, alphas)
    a = AF.aero
    cl_ref = np.array([lift_coefficient_alpha(a, x) for x in alphas])
    cd_ref = np.array([drag_coefficient_alpha(a, x, AF.aspect_ratio) for x in alphas])
    assert np.max(np.abs(cl - cl_ref)) < 1e-4
    assert np.max(np.abs(cd - cd_ref)) < 1e-4
    # and the bound is not vacuous: half-way between nodes the quadratic polar's error is h^2/8 C_D''
    h = math.radians(0.5)
    cdpp = 2 * a.C_La**2 / (math.pi * a.oswald_e * AF.aspect_ratio)
    assert np.max(np.abs(cd - cd_ref)) == pytest.approx(h * h / 8 * cdpp, rel=0.05)


def test_tables_through_and_past_stall():
    """At the nodes the tables are the functions exactly; past stall C_L is the flat plate and
    C_D blends into 2 sin^2(alpha) (the analytic polar has no such drag rise)."""
    P = plant()
    P.reset(trim_ic())
    grid = [x for x in alpha_grid_rad() if abs(x) < math.radians(80)][::3]
    cl, cd = _coefficients_at(P, grid)
    a = AF.aero
    for x, l, d in zip(grid, cl, cd):
        s = stall_sigma(x, a.stall_M, a.stall_alpha0_rad)
        assert l == pytest.approx(lift_coefficient_alpha(a, x), abs=1e-12)
        expect = (1 - s) * drag_coefficient_alpha(a, x, AF.aspect_ratio) + s * 2 * math.sin(x) ** 2
        assert d == pytest.approx(expect, abs=1e-12)
    cl, cd = _coefficients_at(P, [math.radians(60), math.radians(-45)])
    assert cl[0] == pytest.approx(2 * math.sin(math.radians(60)) ** 2 * math.cos(math.radians(60)), abs=1e-3)
    assert cd[0] == pytest.approx(2 * math.sin(math.radians(60)) ** 2, abs=1e-3)
    assert cd[1] == pytest.approx(1.0, abs=1e-3)  # 2 sin^2(45 deg)
    assert cd[0] > 1.5 * drag_coefficient_alpha(a, math.radians(60), AF.aspect_ratio)  # the stall drag rise


# -- creation, catalogue, errors ----------------------------------------------------------------
def test_make_plant_builds_it_from_the_loops_keywords():
    P = make_plant(
        "jsbsim",
        airframe=AF,
        dt=DT,
        wind_ned_mps=(0.0, 0.0, 0.0),
        turbulence=Turbulence(),
        seed=7,
        **ORIGIN,
    )
    assert isinstance(P, JSBSimPlant)
    s = P.reset(trim_ic())
    assert s.t == 0.0 and s.V == pytest.approx(40.0, abs=1e-9)
    P.close()


def test_every_catalogued_property_exists_and_a_misspelled_one_fails_at_start(monkeypatch):
    P = plant()
    for name in PROPERTIES:
        assert P._pm.hasNode(name), name
    monkeypatch.setitem(PROPERTIES, "fcs/thrust-cmd-N", "a typo")
    with pytest.raises(AircraftError, match=r"fcs/thrust-cmd-N") as e:
        plant()
    assert "aerosonde.xml" in str(e.value)
    with pytest.raises(KeyError):
        P.read_property("velocities/not-a-property")


def test_an_aircraft_that_fails_to_load_names_the_file_and_jsbsims_message(tmp_path, monkeypatch):
    root = tmp_path / "aircraft"
    (root / "aerosonde").mkdir(parents=True)
    bad = root / "aerosonde" / "aerosonde.xml"
    monkeypatch.setattr(jp, "aircraft_root", lambda: root)
    with pytest.raises(AircraftError, match="not found"):
        plant()
    bad.write_text('<?xml version="1.0"?>\n<fdm_config name="aerosonde" version="2.0">\n<metrics>\n</fdm_config>\n')
    with pytest.raises(AircraftError) as e:
        plant()
    assert str(bad) in str(e.value) and "mismatched tag" in str(e.value)
    bad.write_text('<?xml version="1.0"?>\n<fdm_config name="aerosonde" version="2.0"><metrics/></fdm_config>\n')
    with pytest.raises(AircraftError, match="mass_balance"):
        plant()


def test_turbulence_options_are_checked():
    with pytest.raises(ValueError, match="severity"):
        plant(turbulence=Turbulence(model="dryden", wind_speed_at_6m_mps=10.0, severity=0))
    with pytest.raises(ValueError, match="wind_ned_mps"):
        plant(wind_ned_mps=(1.0, float("nan"), 0.0))


def test_nothing_is_written_to_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    P = plant(turbulence=Turbulence(model="dryden", wind_speed_at_6m_mps=5.0, severity=2), seed=3)
    ic = trim_ic()
    P.reset(ic)
    for _ in range(200):
        P.step(ic.actuator, ZERO_DISTURBANCE)
    P.reset(ic)
    P.close()
    assert list(tmp_path.iterdir()) == []


# -- geodesy and the initial condition ------------------------------------------------------------
def test_geodesy_reference_points_and_round_trip():
    assert geodetic_to_ecef(0.0, 0.0, 0.0) == pytest.approx((WGS84_A_M, 0.0, 0.0), abs=1e-9)
    assert geodetic_to_ecef(math.pi / 2, 0.0, 0.0) == pytest.approx((0.0, 0.0, WGS84_B_M), abs=1e-9)
    # WGS84 semi-axes as JSBSim has them, within 0.1 mm of the defining values
    assert WGS84_A_M == pytest.approx(6378137.0, abs=1e-4)
    assert WGS84_B_M == pytest.approx(6356752.314245, abs=1e-4)
    fr = LocalFrame(math.radians(34.25), math.radians(108.95), 400.0)
    rng = np.random.default_rng(0)
    for n, e, d in rng.uniform(-10_000.0, 10_000.0, size=(20, 3)):
        lat, lon, h = fr.to_geodetic(n, e, d)
        back = fr.to_ned(*geodetic_to_ecef(lat, lon, h))
        assert back == pytest.approx((n, e, d), abs=1e-6)
    lat, lon, h = ecef_to_geodetic(*geodetic_to_ecef(-0.7, 2.5, 1234.5))
    assert (lat, lon, h) == pytest.approx((-0.7, 2.5, 1234.5), abs=1e-9)


@pytest.mark.parametrize(
    "north, east, height, wind",
    [(20.0, 0.0, 150.0, (0.0, 0.0, 0.0)), (10_000.0, -10_000.0, 400.0, (4.0, -3.0, 1.5))],
)
def test_reset_starts_exactly_at_the_initial_condition(north, east, height, wind):
    """Position (to < 1 cm over 10 km), air-relative body velocity, attitude, rates and actuators."""
    P = plant(wind_ned_mps=wind, origin_altitude_m=200.0)
    act = Command(20.0, 0.01, -0.02, 0.005)
    ic = InitialCondition(north, east, -height, 38.0, 1.5, 2.0, 0.1, 0.05, 2.0, 0.01, -0.02, 0.03, act)
    s = P.reset(ic)
    assert s.t == 0.0
    assert (s.north, s.east, s.down) == pytest.approx((north, east, -height), abs=0.01)
    # h is the geodetic height above the origin's altitude: -down plus the Earth's curvature
    lat, lon, hgt = P.frame.to_geodetic(north, east, -height)
    assert s.h == pytest.approx(hgt - 200.0, abs=0.01)
    assert P.read_property("position/geod-alt-ft") * FT_M == pytest.approx(hgt, abs=0.01)  # JSBSim's own geodesy
    assert P.read_property("position/lat-geod-rad") == pytest.approx(lat, abs=1e-10)
    assert s.h - height == pytest.approx((north**2 + east**2) / (2 * 6.37e6), rel=0.01, abs=1e-3)
    assert (s.u, s.v, s.w) == pytest.approx((38.0, 1.5, 2.0), abs=1e-9)
    assert s.V == pytest.approx(math.sqrt(38.0**2 + 1.5**2 + 2.0**2), abs=1e-9)
    assert s.alpha == pytest.approx(math.atan2(2.0, 38.0), abs=1e-12)
    assert s.beta == pytest.approx(math.asin(1.5 / s.V), abs=1e-12)
    assert (s.phi, s.theta) == pytest.approx((0.1, 0.05), abs=1e-12)
    assert s.psi == pytest.approx(2.0 - 2 * math.pi * (2.0 >= math.pi), abs=1e-12)
    assert (s.p, s.q, s.r) == pytest.approx((0.01, -0.02, 0.03), abs=1e-12)
    assert P.actuator == Command(20.0, 0.01, -0.02, 0.005)
    # the ground velocity is the air velocity plus the wind (the wind is the air mass velocity)
    vned = R1(0.1, 0.05, 2.0) @ np.array([38.0, 1.5, 2.0]) + np.array(wind)
    got = [P.read_property(f"velocities/v-{c}-fps") * FT_M for c in ("north", "east", "down")]
    assert got == pytest.approx(vned, abs=1e-9)
    total = [P.read_property(f"atmosphere/total-wind-{c}-fps") * FT_M for c in ("north", "east", "down")]
    assert total == pytest.approx(wind, abs=1e-9)


def test_psi_is_wrapped_and_t_counts_steps():
    P = plant()
    ic = trim_ic(psi=3.5)
    s = P.reset(ic)
    assert s.psi == pytest.approx(3.5 - 2 * math.pi, abs=1e-12)
    for _ in range(1000):
        s = P.step(ic.actuator, ZERO_DISTURBANCE)
    assert s.t == 1000 * DT
    assert -math.pi <= s.psi < math.pi


def test_steady_wind_drifts_the_aircraft_like_the_analytic_plant():
    """Same wind, same air-relative start: the two plants' tracks agree over 2 s (cm: Earth effects)."""
    wind = (5.0, -4.0, 0.5)
    ic = trim_ic(psi=0.6)
    J, A = plant(wind_ned_mps=wind), AnalyticPlant(AF, DT, wind_ned_mps=wind)
    J.reset(ic)
    A.reset(ic)
    for _ in range(1000):
        sj, sa = J.step(ic.actuator, ZERO_DISTURBANCE), A.step(ic.actuator, ZERO_DISTURBANCE)
    assert sj.north - ic.north == pytest.approx(sa.north - ic.north, abs=0.05)
    assert sj.east - ic.east == pytest.approx(sa.east - ic.east, abs=0.05)
    assert sj.down == pytest.approx(sa.down, abs=0.05)
    assert abs(sa.east - ic.east - (-8.0 + 2 * 40 * math.sin(0.6))) < 2.0  # the wind did move it


# -- actuators, timing, disturbances -------------------------------------------------------------
def test_actuators_are_the_analytic_plants_actuators():
    """JSBSim's <actuator> (built with dt = 2 ms: set before loading) and flightsim.actuators give
    the same outputs, through lag, rate limit and clip, and the same saturation flags."""
    P = plant()
    ic = trim_ic(actuator=Command(30.0, 0.0, 0.0, 0.0))
    P.reset(ic)
    ref = {ch: ActuatorChannel(AF.actuators[ch], DT) for ch in CHANNELS}
    for ch, v in zip(CHANNELS, (30.0, 0.0, 0.0, 0.0)):
        ref[ch].reset(v)
    # piecewise constant commands, within and far beyond the limits (thrust 0..120 N, surfaces 30 deg)
    segments = [(200.0, 1.0, -1.0, 0.3), (-50.0, -1.0, 0.2, -1.0), (60.0, 0.1, 1.0, 0.0), (150.0, -0.2, -0.8, 0.9)]
    sat_seen = dict.fromkeys(CHANNELS, False)
    for cmd in segments:
        for _ in range(200):
            P.step(Command(*cmd), ZERO_DISTURBANCE)
            out = [ref[ch].update(c) for ch, c in zip(CHANNELS, cmd)]
            a = P.actuator
            assert [a.thrust, a.aileron, a.elevator, a.rudder] == pytest.approx(out, abs=1e-12)
            sat = P.saturated
            for ch in CHANNELS:
                assert sat[ch] == ref[ch].saturated
                sat_seen[ch] |= sat[ch]
    assert all(sat_seen.values())


def test_inputs_act_one_frame_later_than_in_the_analytic_plant():
    """JSBSim's run() integrates first, then runs the actuators and forces: an elevator step shows
    in q one step later than in the analytic plant (the documented one-frame lag)."""
    ic = trim_ic()
    J, A = plant(), AnalyticPlant(AF, DT)
    J.reset(ic)
    A.reset(ic)
    kick = dataclasses.replace(ic.actuator, elevator=ic.actuator.elevator - 0.2)
    j1, a1 = J.step(kick, ZERO_DISTURBANCE), A.step(kick, ZERO_DISTURBANCE)
    j2 = J.step(kick, ZERO_DISTURBANCE)
    assert abs(a1.q) > 1e-4  # analytic: the first step already responds
    assert abs(j1.q) < 1e-6  # JSBSim: still the trim derivative
    # ... and then with JSBSim's Adams-Bashforth 3 weight 23/12 on the newest derivative (the
    # older two are the trim's, zero): q(2) = dt 23/12 qdot(kicked) ~ 23/12 of the analytic q(1)
    assert j2.q == pytest.approx(23 / 12 * a1.q, rel=0.03)


def test_disturbances_enter_as_m_dv_and_j_dw():
    """d_v (m/s^2) becomes the body force m d_v and d_w (rad/s^2) the body moment J d_w."""
    P = plant()
    ic = trim_ic(actuator=Command(0.0, 0.0, 0.0, 0.0))
    P.reset(ic)
    dv, dw = (0.5, -0.3, 0.6), (0.2, -0.1, 0.3)
    P.step(ic.actuator, Disturbance(dv, dw))
    f = [P.read_property(f"forces/fb{c}-external-lbs") * LBF_N for c in "xyz"]
    assert f == pytest.approx([AF.mass_kg * x for x in dv], abs=1e-12)
    mom = [P.read_property(f"moments/{c}-external-lbsft") * LBFFT_NM for c in "lmn"]
    assert mom == pytest.approx(list(np.array(AF.inertia) @ np.array(dw)), abs=1e-12)
    P.step(ic.actuator, ZERO_DISTURBANCE)
    assert P.read_property("forces/fbx-external-lbs") == 0.0
    assert P.read_property("moments/n-external-lbsft") == 0.0


def test_disturbance_response_matches_the_analytic_plant():
    """The response to d_v, d_w (disturbed minus undisturbed run, which removes the Earth-model
    differences) is the analytic plant's within the one-frame-lag and integrator differences."""
    ic = trim_ic()
    d = Disturbance((0.5, 0.3, -0.6), (0.3, -0.2, 0.1))

    def response(make) -> np.ndarray:
        runs = []
        for dist in (d, ZERO_DISTURBANCE):
            P = make()
            P.reset(ic)
            runs.append([list(P.step(ic.actuator, dist).as_dict().values()) for _ in range(1000)])
        return np.array(runs[0]) - np.array(runs[1])

    rj = response(plant)
    ra = response(lambda: AnalyticPlant(AF, DT))
    for f in ("u", "v", "w", "phi", "theta", "psi", "p", "q", "r"):
        i = COL[f]
        peak = np.max(np.abs(ra[:, i]))
        assert peak > 1e-3, f  # it responds
        one_frame = np.max(np.abs(np.diff(ra[:, i], prepend=0.0)))  # dt max |x'|: the one-frame lag
        assert np.max(np.abs(rj[:, i] - ra[:, i])) < one_frame + 0.003 * peak, f


# -- turbulence and determinism --------------------------------------------------------------
def _fly(P: JSBSimPlant, n: int = 1000) -> np.ndarray:
    ic = trim_ic()
    out = [list(P.reset(ic).as_dict().values())]
    for _ in range(n):
        out.append(list(P.step(ic.actuator, ZERO_DISTURBANCE).as_dict().values()))
    return np.array(out)


def test_dryden_turbulence_is_seeded():
    """Same seed, same trajectory (bit for bit, also after a second reset); another seed differs;
    the turbulence really acts (JSBSim's MIL-spec Dryden, atmosphere/turb-type 3)."""
    turb = Turbulence(model="dryden", wind_speed_at_6m_mps=10.0, severity=3)
    P1 = plant(turbulence=turb, seed=11)
    a = _fly(P1)
    assert P1.read_property("atmosphere/turb-type") == 3.0
    assert np.array_equal(a, _fly(plant(turbulence=turb, seed=11)))
    assert np.array_equal(a, _fly(P1))  # reset starts a clean JSBSim
    b = _fly(plant(turbulence=turb, seed=12))
    calm = _fly(plant())
    i_v, i_p = COL["v"], COL["p"]
    assert np.max(np.abs(a[:, i_v] - calm[:, i_v])) > 0.1
    assert np.max(np.abs(a[:, i_v] - b[:, i_v])) > 0.1
    assert np.max(np.abs(calm[:, i_p])) < 1e-3


# -- the benchmark module ----------------------------------------------------------------------
def test_bench_reports_its_numbers_and_registers_the_subcommand(capsys):
    """Structure only (no timed assertions): the split adds up, the overhead ratio is the ratio of the
    two measured walls, the scaled scenarios have the asked size and graph, and the CLI hook parses."""
    b = bench_bare_jsbsim(200, repeats=1)
    assert b["n_steps"] == 200 and b["steps_per_s"] > 0 and b["us_per_step"] > 0
    c = bench_closed_loop(SCENARIOS / "paper_task1_penetration.yaml", controller="pid", duration_s=0.1, repeat=3)
    assert c["end"] == "finished" and c["uavs"] == 3 and c["ticks"] == 50 and c["repeat"] == 3
    split = c["instrumented_per_uav_step_us"]
    assert set(split) == {"plant", "controller", "faults_network", "sink", "other"}
    assert sum(split.values()) == pytest.approx(c["wall_instrumented_s"] / (50 * 3) * 1e6, rel=1e-9)
    r = c["rounds"]
    assert all(len(v) == 3 for v in r.values())
    # each round's ratio is of its own pair; the reported figures are the medians of the rounds
    ratios = sorted(w / b for w, b in zip(r["wall_s"], r["bare_plant_s"]))
    assert c["overhead_ratio"] == pytest.approx(ratios[1], rel=1e-12)
    assert c["overhead_ratio_range"] == pytest.approx([ratios[0], ratios[2]], rel=1e-12)
    logging = sorted((w - n) / 150 * 1e6 for w, n in zip(r["wall_s"], r["wall_no_log_s"]))
    p = c["per_uav_step_us"]
    assert p["logging"] == pytest.approx(logging[1], rel=1e-9)
    assert c["logging_spread"] == pytest.approx(max(abs(x - logging[1]) for x in logging) / logging[1], rel=1e-9)
    assert p["total"] == pytest.approx(sorted(r["wall_s"])[1] / 150 * 1e6, rel=1e-9)
    assert c["wall_s"] == sorted(r["wall_s"])[1] and c["bare_plant_s"] == sorted(r["bare_plant_s"])[1]
    assert len(c["load_average"]["start"]) in (0, 3)
    assert p["loop_cpu"] == sorted(r["loop_cpu_us"])[1] and p["writer_cpu"] == sorted(r["writer_cpu_us"])[1] > 0
    cpu = sorted(c / b for c, b in zip(r["loop_cpu_us"], r["bare_plant_cpu_us"]))
    assert c["cpu_ratio"] == pytest.approx(cpu[1], rel=1e-9) and c["cpu_ratio"] == sorted(r["cpu_ratio"])[1]
    assert {"plant", "controller", "faults_network", "logging"} <= set(p)
    ap = argparse.ArgumentParser()
    add_parser(ap.add_subparsers(dest="command"))
    args = ap.parse_args(
        ["bench", "--json", "--duration", "0.04", "--uavs", "4", "--graph", "random", "--log", "core", "--repeat", "1"]
    )
    assert args.func is cmd_bench and args.uavs == 4 and args.scenario is None and args.repeat == 1
    assert cmd_bench(args) == 0
    out = json.loads(capsys.readouterr().out)
    assert {"wall_s", "realtime_factor", "overhead_ratio", "bare_plant_s", "per_uav_step_us"} <= set(out)
    assert out["closed_loop"]["uavs"] == 4 and out["closed_loop"]["graph"] == "random"


@pytest.mark.parametrize("graph", ["ring", "random"])
@pytest.mark.parametrize("n", [2, 7, 30])
def test_scaled_bench_scenarios_are_valid_connected_graphs(n, graph):
    data = yaml.safe_load((SCENARIOS / "paper_task1_penetration.yaml").read_text())
    out = scaled_scenario(data, n, graph)
    sc = parse_scenario(out, "<scaled>")  # validates (graph symmetric, leader reachable, ...)
    A = np.array(sc.graph.adjacency)
    assert A.shape == (n, n) and np.allclose(A, A.T) and not np.any(np.diag(A))
    seen, todo = {0}, [0]  # connected
    while todo:
        i = todo.pop()
        for j in np.nonzero(A[i])[0]:
            if j not in seen:
                seen.add(int(j))
                todo.append(int(j))
    assert len(seen) == n
    if graph == "ring":
        assert np.all(A.sum(1) == (1 if n == 2 else 2))
    assert scaled_scenario(data, n, graph) == out  # seeded: the same graph every time


# -- the loop's phased stepping (advance every plant, then read the states) ----------------------
class _Stepped:
    """A plant seen through a wrapper that does not step in phases: the loop steps it with ``step``
    (the plain path), UAV by UAV."""

    steps_in_phases = False

    def __init__(self, inner) -> None:
        self.inner = inner

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def step(self, applied, disturbance, surface=jp.IDENTITY_EFFECTS):
        return self.inner.step(applied, disturbance, surface)


def _task1_sim(sink, seconds: float, instrument=None):
    """Task 1 on JSBSim, cut to ``seconds``, with UAV 3's disturbance moved to (0.1, 0.3] s."""
    from flightsim.scenario import LoadedScenario, load_scenario
    from flightsim.sim import Simulation

    loaded = load_scenario(SCENARIOS / "paper_task1_penetration.yaml")
    sc = loaded.model
    dist = [d.model_copy(update={"start_s": 0.1, "end_s": 0.3}) for d in sc.disturbances]
    sc = sc.model_copy(update={"duration_s": seconds, "disturbances": dist})
    return Simulation(LoadedScenario(sc, loaded.path, loaded.text), sink, instrument=instrument)


def _fail_at(plant, n: int):
    """The plant with its n-th advance (1-based) raising, on the instance: its step goes through it too."""
    inner, calls = plant.advance, [0]

    def advance(*a):
        calls[0] += 1
        if calls[0] == n:
            raise RuntimeError("JSBSim run() reported failure")
        inner(*a)

    plant.advance = advance
    return plant


def _then(first, second):
    """The instrument applying ``first``, then ``second``."""
    return lambda r, i, o: second(r, i, first(r, i, o))


def test_phased_stepping_gives_the_log_of_stepping_each_plant_in_turn(tmp_path):
    """Advancing the three JSBSim plants, then reading their states gives the MCAP bytes of stepping
    each in turn (each FGFDMExec is its own aircraft), with UAV 3's disturbance on."""
    from flightsim.log.foxglove import open_log

    paths = []
    for phased in (True, False):
        path = tmp_path / f"{phased}.mcap"
        sim = _task1_sim(None, 0.4, instrument=None if phased else wrapping_all("plant", _Stepped))
        assert sim.run(sink=open_log(path, sim.parts.sc, writer="inline")).ok
        paths.append(path)
    assert paths[0].read_bytes() == paths[1].read_bytes()


def test_a_plant_failing_mid_tick_leaves_the_log_of_stepping_in_turn():
    """UAV 2's plant raises at its 50th step: phased or not, the UAVs before it are stepped and logged
    (UAV 1's actuator record of that tick), and the error ends the run."""
    from flightsim.log.sink import MemorySink

    logs = []
    for phased in (True, False):
        sink = MemorySink()
        fail = wrapping("plant", 2, lambda p: _fail_at(p, 50))
        if not phased:  # every plant seen through _Stepped, UAV 2's failing inside it
            fail = _then(fail, wrapping_all("plant", _Stepped))
        sim = _task1_sim(sink, 0.2, instrument=fail)
        with pytest.raises(RuntimeError, match="run\\(\\) reported failure"):
            sim.run()
        assert sink.meta["result"]["reason"] == "error"
        logs.append(sink.records)
    assert logs[0] == logs[1]
    t_fail = 49 * DT
    assert logs[0]["/uav1/actuator"][-1][0] == pytest.approx(t_fail)
    assert logs[0]["/uav2/actuator"][-1][0] == pytest.approx(t_fail - DT)


def test_advance_then_state_is_step():
    """advance writes the inputs and runs the frame; state reads it (once); step is the two."""
    a, b = plant(), plant()
    ic = trim_ic()
    a.reset(ic), b.reset(ic)
    cmd = Command(ic.actuator.thrust, 0.01, ic.actuator.elevator, -0.01)
    for _ in range(20):
        want = a.step(cmd, ZERO_DISTURBANCE)
        assert b.advance(cmd, ZERO_DISTURBANCE) is None
        got = b.state
        assert got == want and b.state is got
    b.close()
    assert b.state == got  # still readable after close
    with pytest.raises(AssertionError, match="reset"):
        _ = plant().state


def test_bench_against_resolves_versions_and_pairs_rounds(tmp_path):
    """``--against REF``: an interpreter, a venv or an installed copy is run as it is; anything else must
    be a git ref (one error naming it otherwise); the two benches alternate and each figure is paired
    round by round (here the same version on both sides)."""
    from flightsim.bench import bench_against, resolve_version

    cmd, env = resolve_version(sys.executable, tmp_path)
    assert cmd[0] == sys.executable and "PYTHONPATH" not in env
    (tmp_path / "copy" / "flightsim").mkdir(parents=True)
    (tmp_path / "copy" / "flightsim" / "__init__.py").write_text("")
    cmd, env = resolve_version(str(tmp_path / "copy"), tmp_path / "x")
    assert env["PYTHONPATH"] == str((tmp_path / "copy").resolve())
    with pytest.raises(ValueError, match="--against no-such-ref-xyz: not an interpreter"):
        resolve_version("no-such-ref-xyz", tmp_path / "y")
    ap = argparse.ArgumentParser()
    add_parser(ap.add_subparsers(dest="command"))
    args = ap.parse_args(["bench", "--controller", "pid", "--duration", "0.04", "--repeat", "2"])
    ab = bench_against(args, sys.executable)
    assert ab["repeat"] == 2
    for key in ("overhead_ratio", "wall_s", "bare_plant_s", "logging", "loop_cpu", "writer_cpu", "bare_plant_cpu"):
        v = ab[key]
        assert len(v["rounds_this"]) == len(v["rounds_ref"]) == 2
        pairs = [a / b for a, b in zip(v["rounds_this"], v["rounds_ref"])]
        assert v["this_over_ref"] == pytest.approx(sum(pairs) / 2, rel=1e-12)
