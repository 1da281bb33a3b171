"""Scenario validation: every error names the file, the field path and what was expected."""

import pytest

from conftest import SCENARIOS, write_scenario
from flightsim.errors import ScenarioError
from flightsim.scenario import load_scenario


def error_of(tmp_path, data) -> str:
    p = write_scenario(tmp_path, data)
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    msg = str(e.value)
    assert str(p) in msg
    return msg


def test_shipped_scenarios_are_valid():
    for p in sorted(SCENARIOS.glob("*.yaml")):
        sc = load_scenario(p)
        assert sc.model.uavs and len(sc.sha256) == 64


def test_base_is_valid(tmp_path, base_scenario):
    load_scenario(write_scenario(tmp_path, base_scenario))


def test_unknown_key(tmp_path, base_scenario):
    base_scenario["uavs"][1]["initial"]["spead_mps"] = 40.0
    msg = error_of(tmp_path, base_scenario)
    assert "uavs[1].initial.spead_mps: unknown key" in msg
    assert "speed_mps" in msg  # lists the allowed keys


def test_wrong_type(tmp_path, base_scenario):
    base_scenario["uavs"][0]["initial"]["speed_mps"] = "fast"
    assert "uavs[0].initial.speed_mps" in error_of(tmp_path, base_scenario)
    base_scenario["uavs"][0]["initial"]["speed_mps"] = "40"  # no silent coercion from strings
    assert "uavs[0].initial.speed_mps" in error_of(tmp_path, base_scenario)


def test_missing_field(tmp_path, base_scenario):
    del base_scenario["duration_s"]
    assert "duration_s: required field is missing" in error_of(tmp_path, base_scenario)


@pytest.mark.parametrize("dt", [0.0, -0.002])
def test_dt_must_be_positive(tmp_path, base_scenario, dt):
    base_scenario["dt_s"] = dt
    assert "dt_s:" in error_of(tmp_path, base_scenario)


def test_graph_must_be_undirected(tmp_path, base_scenario):
    base_scenario["graph"]["adjacency"] = [[0, 1], [0.5, 0]]
    assert "graph.adjacency[0][1]: expected an undirected graph" in error_of(tmp_path, base_scenario)


def test_graph_size_and_self_loops(tmp_path, base_scenario):
    base_scenario["graph"]["adjacency"] = [[0, 1, 0], [1, 0, 0], [0, 0, 0]]
    assert "graph.adjacency: expected 2 rows" in error_of(tmp_path, base_scenario)
    base_scenario["graph"]["adjacency"] = [[1, 1], [1, 0]]
    assert "graph.adjacency[0][0]: expected 0" in error_of(tmp_path, base_scenario)


def test_graph_needs_a_leader_link(tmp_path, base_scenario):
    base_scenario["graph"]["leader"] = [0, 0]
    assert "graph.leader: expected at least one UAV linked to the leader" in error_of(tmp_path, base_scenario)


def test_negative_weight(tmp_path, base_scenario):
    base_scenario["graph"]["adjacency"] = [[0, -1], [-1, 0]]
    assert "graph.adjacency[0][1]" in error_of(tmp_path, base_scenario)


def test_initial_state_outside_constraints(tmp_path, base_scenario):
    base_scenario["uavs"][1]["initial"]["attitude_deg"] = {"phi": 70.0}
    assert "uavs[1].initial.attitude_deg.phi: expected |phi| < 60" in error_of(tmp_path, base_scenario)
    base_scenario["uavs"][1]["initial"]["attitude_deg"] = {}
    base_scenario["uavs"][0]["initial"]["rates_degps"] = {"r": 6.0}
    assert "uavs[0].initial.rates_degps.r: expected |r| < 5 deg/s" in error_of(tmp_path, base_scenario)
    base_scenario["uavs"][0]["initial"]["rates_degps"] = {}
    base_scenario["uavs"][0]["initial"]["speed_mps"] = 120.0
    assert "uavs[0].initial.speed_mps: expected 0 < speed < 100 m/s" in error_of(tmp_path, base_scenario)


def test_reference_outside_bounds(tmp_path, base_scenario):
    base_scenario["reference"]["segments"].append({"start_s": 0.5, "speed_mps": 40.0, "attitude_deg": {"theta": -65}})
    assert "reference.segments[1].attitude_deg.theta: expected |theta| < 60" in error_of(tmp_path, base_scenario)


def test_reference_segments_ordered_from_zero(tmp_path, base_scenario):
    base_scenario["reference"]["segments"] = [{"start_s": 1.0, "speed_mps": 40.0}]
    assert "reference.segments[0].start_s: expected the first segment to start at 0 s" in error_of(
        tmp_path, base_scenario
    )


def test_unknown_controller_and_bad_gains(tmp_path, base_scenario):
    base_scenario["controller"] = {"name": "nope"}
    assert "controller.name: expected one of" in error_of(tmp_path, base_scenario)
    base_scenario["controller"] = {"name": "pid", "gains": {"pid": {"k_V": -1.0, "k_X": 2}}}
    msg = error_of(tmp_path, base_scenario)
    assert "controller.gains.pid.k_V" in msg and "controller.gains.pid.k_X: unknown key" in msg


def test_fault_checks(tmp_path, base_scenario):
    base_scenario["faults"] = [{"uav": 3, "channel": "elevator", "kind": "loss_of_effectiveness", "rho": 0.9}]
    assert "faults[0].uav: expected a UAV id in 1..2" in error_of(tmp_path, base_scenario)
    base_scenario["faults"] = [{"uav": 1, "channel": "elevator", "kind": "loss_of_effectiveness", "rho": 1.5}]
    assert "faults[0].rho" in error_of(tmp_path, base_scenario)
    base_scenario["faults"] = [{"uav": 1, "channel": "flap", "kind": "bias", "bias_deg": 1.0}]
    assert "faults[0].channel" in error_of(tmp_path, base_scenario)
    base_scenario["faults"] = [{"uav": 1, "channel": "thrust", "kind": "bias", "bias_deg": 1.0}]
    assert "faults[0].bias_deg: not used on channel thrust" in error_of(tmp_path, base_scenario)
    base_scenario["faults"] = [
        {"uav": 1, "channel": "rudder", "kind": "stuck", "start_s": 2.0, "end_s": 1.0, "value_deg": 3.0}
    ]
    assert "faults[0].end_s: expected end_s > start_s" in error_of(tmp_path, base_scenario)


def test_disturbance_expression_outside_allowed_set(tmp_path, base_scenario):
    base_scenario["disturbances"] = [{"uav": 1, "dv_mps2": ["__import__('os').system('true')", 0, 0]}]
    assert "disturbances[0].dv_mps2[0]" in error_of(tmp_path, base_scenario)
    base_scenario["disturbances"] = [{"uav": 1, "dv_mps2": ["exp(t)", 0, 0]}]
    assert "disturbances[0].dv_mps2[0]: function 'exp'" in error_of(tmp_path, base_scenario)


def test_all_errors_reported_at_once(tmp_path, base_scenario):
    base_scenario["graph"]["leader"] = [0, 0]
    base_scenario["uavs"][0]["initial"]["speed_mps"] = 150.0
    msg = error_of(tmp_path, base_scenario)
    assert "graph.leader" in msg and "uavs[0].initial.speed_mps" in msg


def test_not_yaml_and_missing_file(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("uavs: [\n")
    with pytest.raises(ScenarioError, match="not valid YAML"):
        load_scenario(p)
    with pytest.raises(ScenarioError, match="cannot read"):
        load_scenario(tmp_path / "missing.yaml")
    p.write_text("- 1\n- 2\n")
    with pytest.raises(ScenarioError, match=r"\(top level\): expected a mapping"):
        load_scenario(p)


def test_dryden_needs_a_severity(tmp_path, base_scenario):
    base_scenario["environment"] = {"turbulence": {"model": "dryden", "wind_speed_at_6m_mps": 5.0, "severity": 0}}
    assert "environment.turbulence.severity: expected 1..7" in error_of(tmp_path, base_scenario)


def test_yaml_exponent_without_dot_gets_a_hint(tmp_path, base_scenario):
    p = tmp_path / "s.yaml"
    import yaml

    text = yaml.safe_dump(base_scenario, sort_keys=False).replace("dt_s: 0.002", "dt_s: 2e-3")
    p.write_text(text)
    with pytest.raises(ScenarioError, match="dt_s: .*write it with a dot"):
        load_scenario(p)


def test_reference_that_needs_rates_beyond_the_bounds_is_rejected(tmp_path, base_scenario):
    """A 10 deg yaw step through a fast prefilter needs r = 10 deg x 3 / e = 11 deg/s > 5 deg/s."""
    base_scenario["reference"] = {
        "prefilter": {"attitude_natural_frequency_radps": 3.0},
        "segments": [{"start_s": 0.0, "speed_mps": 40.0},
                     {"start_s": 0.5, "speed_mps": 40.0, "attitude_deg": {"psi": 10.0}}],
    }  # fmt: skip
    msg = error_of(tmp_path, base_scenario)
    assert "reference.prefilter: the smoothed reference needs |r| = 11.0" in msg
    base_scenario["reference"]["prefilter"] = {"attitude_natural_frequency_radps": 5.0, "attitude_max_rate_degps": 4.0}
    load_scenario(write_scenario(tmp_path, base_scenario))  # ramped at 4 deg/s: feasible


def test_time_varying_bounds_are_checked_over_the_run(tmp_path, base_scenario):
    base_scenario["constraints"] = {"rates_degps": {"p": "10 - 12*window(0.5, 0.7)"}}
    msg = error_of(tmp_path, base_scenario)
    assert "constraints.rates_degps.p: expected a bound in (0, inf], got -2 at t = 0.51 s" in msg
    base_scenario["constraints"] = {"speed_mps": {"min": 0, "max": "45 - 10*t"}}
    msg = error_of(tmp_path, base_scenario)
    assert "reference.segments[0].speed_mps: expected 0 < speed < 40" in msg  # at t = 0.5 s, V_max = 40
    base_scenario["constraints"] = {"attitude_deg": {"phi": "exp(t)"}}
    assert "constraints.attitude_deg.phi: function 'exp'" in error_of(tmp_path, base_scenario)


def test_unknown_aircraft(tmp_path, base_scenario):
    base_scenario["aircraft"] = "cessna"
    msg = error_of(tmp_path, base_scenario)
    assert "aircraft: expected one of [" in msg  # every folder of aircraft/ with an airframe.yaml
    assert "'aerosonde'" in msg and "'c172p'" in msg


def test_unknown_nominal_aircraft(tmp_path, base_scenario):
    base_scenario["controller"] = {"name": "pid", "nominal_aircraft": "cessna"}
    assert "controller.nominal_aircraft: expected one of [" in error_of(tmp_path, base_scenario)
