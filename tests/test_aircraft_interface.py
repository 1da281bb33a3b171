"""The aircraft interface (flightsim/aircraft_interface.py) and the JSBSim plant of a model the
project did not write (flightsim/plants/jsbsim_external.py), on JSBSim's c172p."""

from __future__ import annotations

import math
import shutil

import pytest
import yaml

from conftest import SCENARIOS
from flightsim.aircraft_interface import load_interface
from flightsim.airframe import aircraft_root, load_airframe, parse_airframe
from flightsim.analysis.compare import fly, with_duration
from flightsim.errors import AircraftError
from flightsim.identify import jsbsim_root
from flightsim.plants import make_plant
from flightsim.plants.base import ZERO_DISTURBANCE, Command, Disturbance, InitialCondition
from flightsim.plants.jsbsim_external import InterfacedJSBSimPlant
from flightsim.scenario import load_scenario
from flightsim.trim import trim

C172P = aircraft_root() / "c172p"
ALT = 1000.0


def _copy(tmp_path, edit=None):
    """aircraft/c172p copied to tmp_path (interface edited by ``edit(dict)``); its airframe."""
    d = tmp_path / "c172p"
    shutil.copytree(C172P, d)
    if edit is not None:
        p = d / "interface.yaml"
        data = yaml.safe_load(p.read_text())
        edit(data)
        p.write_text(yaml.safe_dump(data))
    path = d / "airframe.yaml"
    return parse_airframe(yaml.safe_load(path.read_text()), path)


def _plant(af):
    return make_plant("jsbsim", airframe=af, dt=0.002, origin_altitude_m=ALT - 100.0)


def _ic(af, V=45.0):
    from flightsim.atmosphere import isa_density

    tp = trim(af, V, isa_density(ALT))
    return tp, InitialCondition(0, 0, -100.0, tp.u, 0, tp.w, 0, tp.theta, 0, 0, 0, 0,
                                Command(tp.thrust, 0.0, tp.elevator, 0.0))  # fmt: skip


def test_the_model_is_jsbsims_own_file_not_a_copy():
    af = load_airframe("c172p")
    p = _plant(af)
    assert isinstance(p, InterfacedJSBSimPlant)
    assert p.model_file == jsbsim_root() / "aircraft" / "c172p" / "c172p.xml"
    assert not list(C172P.glob("*.xml"))
    p.close()


def test_a_missing_property_is_named_with_the_file_and_field(tmp_path):
    def edit(d):
        d["surfaces"]["elevator"]["command"] = "fcs/elevatr-cmd-norm"

    with pytest.raises(AircraftError) as e:
        _plant(_copy(tmp_path, edit))
    msg = str(e.value)
    assert "interface.yaml: surfaces.elevator.command" in msg and "'fcs/elevatr-cmd-norm' does not exist" in msg


def test_a_wrong_scaling_is_named(tmp_path):
    def edit(d):
        d["surfaces"]["elevator"]["map_deg"][-1][1] = 30.0  # JSBSim's c172p: 23 deg at full command

    with pytest.raises(AircraftError) as e:
        _plant(_copy(tmp_path, edit))
    msg = str(e.value)
    assert "surfaces.elevator.map_deg[2]" in msg and "22.99" in msg and "30.0000 deg" in msg


@pytest.mark.parametrize(
    ("edit", "expect"),
    [
        (lambda d: d["throttle"].pop("thrust_map"), "throttle.thrust_map: required field is missing"),
        (lambda d: d["surfaces"]["rudder"].update(gain=2.0), "surfaces.rudder.gain: unknown key"),
        (lambda d: d["surfaces"]["aileron"].update(bandwidth_radps="fast"), "surfaces.aileron.bandwidth_radps"),
        (lambda d: d["surfaces"]["aileron"].update(map_deg=[[0, 0], [1, 15]]), "expected the positions to span zero"),
        (lambda d: d["throttle"].update(range=[1.0, 0.3]), "throttle.range: expected lowest < highest"),
        (lambda d: d.update(model="no-such-plane"), "no such model 'no-such-plane'"),
    ],
)
def test_interface_file_errors(tmp_path, edit, expect):
    with pytest.raises(AircraftError) as e:
        af = _copy(tmp_path, edit)
        load_interface(af.path.parent / "interface.yaml")
        _plant(af)
    assert expect in str(e.value)
    assert "interface.yaml" in str(e.value) or "no such model" in str(e.value)


def test_reset_puts_surfaces_and_thrust_where_the_ic_says():
    af = load_airframe("c172p")
    tp, ic = _ic(af)
    p = _plant(af)
    s = p.reset(ic)
    assert s.V == pytest.approx(45.0, abs=1e-9) and s.theta == pytest.approx(tp.theta, abs=1e-9)
    a = p.actuator
    assert a.elevator == pytest.approx(tp.elevator, abs=1e-7)  # the map (written to 1e-6 deg), JSBSim's scale
    assert a.aileron == 0.0 and a.rudder == 0.0
    # the engine settled at the throttle the thrust map gives for the trim thrust: the map's error
    assert a.thrust == pytest.approx(tp.thrust, rel=0.01)
    # a deflection command reaches JSBSim's surface, clipped to the airframe's limits
    p.step(Command(tp.thrust, 0.1, -0.2, 1.0), ZERO_DISTURBANCE)
    a = p.actuator
    assert a.aileron == pytest.approx(0.1, abs=1e-7) and a.elevator == pytest.approx(-0.2, abs=1e-7)
    assert a.rudder == pytest.approx(af.actuators["rudder"].hi, abs=1e-7)
    assert p.saturated["rudder"] and not p.saturated["aileron"]
    with pytest.raises(AircraftError, match="no disturbance force or moment inputs"):
        p.step(Command(tp.thrust, 0, 0, 0), Disturbance(dv=(0.0, 0.0, 1.0)))
    p.close()


def test_short_closed_loop_c172p_run():
    """Three c172p on JSBSim under fixed-time-ftc for 3 s: UAV 1's initial 1 deg roll error is
    removed, nothing breaches (the margins stay positive)."""
    sc = with_duration(load_scenario(str(SCENARIOS / "c172p_turn_climb.yaml")), 3.0)
    res, log = fly(sc, "jsbsim", "fixed-time-ftc", None)
    assert res.ok, res.message
    s = log["/uav1/state"]
    assert abs(math.degrees(s["phi"][0])) == pytest.approx(1.0, abs=1e-6)
    assert abs(math.degrees(s["phi"][-1])) < 0.1
    for i in log.uav_ids():
        assert min(log[f"/uav{i}/margins"]["min"]) > 0.2
