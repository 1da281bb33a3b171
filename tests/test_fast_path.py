"""The compiled fast path of ``fixed-time-ftc`` (implementation numba) gives the Python law's numbers.

Bit for bit: the kernel repeats the Python operations in the same order (controllers/_ftc_kernel.py),
so every logged field of every topic is *identical* (==) between the two implementations, over
closed-loop flights of the paper's tasks through their disturbance and fault, with time-varying
bounds and with neighbours whose messages are lost, and over every option of FixedTimeGains.
The aerodynamic twin is checked against flightsim.aero on random states, also exactly.
"""

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from conftest import SCENARIOS
from flightsim.aero import control_effectiveness, forces_moments
from flightsim.airframe import load_airframe
from flightsim.atmosphere import isa_density
from flightsim.control import Bounds, BoundsSchedule, Controller, ControllerContext, Message
from flightsim.controllers.fixed_time_ftc import FixedTimeFTC, FixedTimeGains
from flightsim.errors import ConstraintViolation
from flightsim.log.sink import MemorySink
from flightsim.plants.base import State
from flightsim.reference import PiecewiseReference
from flightsim.scenario import LoadedScenario, load_scenario
from flightsim.sim import Simulation
from flightsim.trim import trim

K = pytest.importorskip("flightsim.controllers._ftc_kernel", reason="numba is not installed")
AF = load_airframe("aerosonde")
A = K.pack_airframe(AF)


def _same(a: float, b: float) -> bool:
    """Identical floats (NaN equal to NaN; 0.0 and -0.0 told apart)."""
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b and (not isinstance(a, float) or math.copysign(1.0, a) == math.copysign(1.0, b))


# --- the aerodynamic twin ---------------------------------------------------------------------------


def _fm_jit(*args):
    import numpy as np

    out = np.empty(6)
    K.forces_moments_k(A, *args, out)
    return out.tolist()


speed = st.floats(-80.0, 80.0)
rate = st.floats(-3.0, 3.0)
defl = st.floats(-0.6, 0.6)


@settings(max_examples=400, deadline=None)
@given(speed, st.floats(-30.0, 30.0), speed, rate, rate, rate, defl, defl, defl, st.floats(0.3, 1.3))
def test_aero_twin_equals_flightsim_aero(u, v, w, p, q, r, da, de, dr, rho):
    """Every angle of attack (the stall blend included), sideslip, rate and deflection: identical."""
    ref = forces_moments(AF, u, v, w, p, q, r, da, de, dr, rho)
    got = _fm_jit(u, v, w, p, q, r, da, de, dr, rho)
    assert all(_same(a, b) for a, b in zip(ref, got)), (ref, got)


def test_aero_twin_at_rest_and_control_effectiveness():
    assert _fm_jit(0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.0, 0.0, 1.2) == [0.0] * 6
    import numpy as np

    for qbar in (0.0, 37.5, 980.0, 2400.0):
        C = np.empty((3, 3))
        K.control_effectiveness_k(A, qbar, C)
        assert C.tolist() == [list(row) for row in control_effectiveness(AF, qbar)]


# --- the law, tick by tick, over every option ------------------------------------------------------

R = math.radians
BOUNDS = Bounds(0.0, 100.0, R(60), R(60), R(180), R(10), R(10), R(5))
RHO = isa_density(150.0)
TP = trim(AF, 40.0, RHO)
REF = PiecewiseReference(
    [0.0, 0.1], [(40.0, 0.0, 0.0, 0.0), (45.0, R(5), R(-3), R(4))], (40.0, 0.0, 0.0, 0.0), (1.0, 1.3, 1.3, 1.3)
)


def _varying() -> BoundsSchedule:
    const = {"V_min": 0.0, "V_max": 100.0, "phi_max": R(60), "theta_max": R(60), "psi_max": R(180)}
    pairs = {k: (lambda t, v=v: v, lambda t: 0.0) for k, v in const.items()}
    pairs["p_max"] = (lambda t: R(10) + 0.05 * math.sin(3 * t), lambda t: 0.15 * math.cos(3 * t))
    pairs["q_max"] = (lambda t: R(10) - 0.02 * t, lambda t: -0.02)
    pairs["r_max"] = (lambda t: R(5) + 0.01 * math.cos(t), lambda t: -0.01 * math.sin(t))
    return BoundsSchedule(pairs, constant=False)


def _ctx(schedule=None, neighbours=None) -> ControllerContext:
    return ControllerContext(2, 0.002, AF, BOUNDS, neighbours or {1: 1.0, 3: 0.5}, 0.0, TP, RHO, {}, schedule)


def _state(k: int) -> State:
    """A wandering but admissible state sequence (so the law's every branch is reached)."""
    c = math.sin(0.37 * k)
    V = 40.0 + 3.0 * c
    al, be = TP.alpha + 0.02 * math.cos(0.21 * k), 0.03 * math.sin(0.13 * k)
    u, v, w = V * math.cos(al) * math.cos(be), V * math.sin(be), V * math.sin(al) * math.cos(be)
    return State(t=0.002 * k, north=0, east=0, down=-150, h=150, u=u, v=v, w=w, V=V, alpha=al, beta=be,
                 phi=0.05 * c, theta=TP.theta + 0.03 * math.cos(0.3 * k), psi=3.1 * math.sin(0.05 * k),
                 p=0.1 * math.sin(0.5 * k), q=0.08 * math.cos(0.7 * k), r=0.05 * math.sin(0.9 * k))  # fmt: skip


def _inbox(k: int) -> dict[int, Message]:
    m1 = Message(1, 0.0, (0.01 * math.sin(k), 0.002, -0.003), (0.01, -0.02 * math.cos(k), 0.0))
    m3 = Message(3, 0.0, (-0.004, 0.01 * math.cos(k), 0.02), (0.0, 0.01, -0.01 * math.sin(k)))
    return [{1: m1, 3: m3}, {1: m1}, {3: m3}, {}][k % 4]  # neighbours heard or not


def _fly_pair(gains: dict, ctx: ControllerContext, ticks: int = 60) -> None:
    py = FixedTimeFTC(ctx, FixedTimeGains.model_validate({**gains, "implementation": "python"}))
    nb = FixedTimeFTC(ctx, FixedTimeGains.model_validate({**gains, "implementation": "numba"}))
    assert py.implementation == "python" and nb.implementation == "numba"
    for k in range(ticks):
        t = 0.002 * k
        s, ref, inbox = _state(k), REF(t), _inbox(k)
        a, b = py.update(t, s, ref, inbox), nb.update(t, s, ref, inbox)
        assert a == b, (k, a, b)
        ta, tb = py.telemetry(), nb.telemetry()
        assert list(ta) == list(tb)
        bad = {key: (ta[key], tb[key]) for key in ta if not _same(ta[key], tb[key])}
        assert not bad, (k, bad)
        assert py.X.tolist() == nb.X.tolist(), k
        # the broadcast: after a kernel update it is the kernel's own err/err_rate (the fast path);
        # the same message as the Python law's, and as a state the update did not see gives
        ma, mb = py.broadcast(t, s, ref), nb.broadcast(t, s, ref)
        assert ma == mb == Controller.broadcast(nb, t, s, ref), (k, ma, mb)
        assert all(type(x) is float for x in (*mb.err, *mb.err_rate))
        other = _state(k + 1)
        assert nb.broadcast(t, other, ref) == Controller.broadcast(nb, t, other, ref)
    names = ("Phi_v", "g_v", "beta_v", "Phi_w", "beta_w", "xi_wd", "delta_f", "last_delta", "W", "D_hat", "D_hat_v")
    for name in names:
        assert getattr(py, name) == getattr(nb, name)


SHIPPED = load_scenario(SCENARIOS / "paper_task1_penetration.yaml").model.controller.gains["fixed-time-ftc"]
OPTIONS = [
    {},  # the defaults: nominal_moment aero, input_weighting none, no shaping, start at the virtual control
    dict(SHIPPED),
    {**SHIPPED, "sideslip_cancel_fraction": 0.0},
    {**SHIPPED, "sideslip_cancel_fraction": 1.0},
    {**SHIPPED, "moment_estimate_gain": 0.0, "rate_command_shaping": "axis"},
    {**SHIPPED, "rate_command_shaping": "vector", "rate_command_cap": "fraction", "rate_command_fraction": 0.3},
    {**SHIPPED, "rate_command_shaping": "euler", "rate_command_cap": "fraction", "rate_command_fraction": 0.3},
    # the derived cap (per-axis fractions; recomputed every tick under the varying bounds, whose ratios move)
    {**SHIPPED, "rate_command_cap": "derived", "rate_command_fraction": None},
    {**SHIPPED, "rate_command_cap": "derived", "rate_command_fraction": None, "rate_command_shaping": "vector",
     "rate_command_cap_safety": 0.4},
    {**SHIPPED, "rate_command_cap": "derived", "rate_command_fraction": None, "rate_command_shaping": "axis",
     "input_weighting": "none", "rate_command_cap_safety": 0.3},
    {**SHIPPED, "rate_command_shaping": "axis"},
    {**SHIPPED, "moment_estimate_gain": 400.0, "moment_estimate_leakage": 0.5, "moment_estimate_max_radps2": 0.05},
    {**SHIPPED, "moment_estimate_weighting": "rate_error"},
    {**SHIPPED, "moment_estimate_weighting": "rate_error", "moment_estimate_leakage": 0.5},
    {**SHIPPED, "moment_estimate_gain": 4e3, "moment_estimate_leakage": 0.5, "moment_estimate_max_radps2": 0.05},
    {**SHIPPED, "nominal_moment": "none", "input_weighting": "equalise"},
    # the speed integral (issue 26), and with a small bound so that its projection acts
    {**SHIPPED, "speed_integral_gain": 0.5},
    {**SHIPPED, "moment_estimate_weighting": "lyapunov_capped", "moment_estimate_gain_ratio_max": 2.0},
    {**SHIPPED, "moment_estimate_weighting": "lyapunov"},
    {**SHIPPED, "speed_integral_gain": 0.2, "speed_feedforward": True},
    {**SHIPPED, "speed_feedforward": True, "moment_estimate_weighting": "rate_error"},
    {**SHIPPED, "speed_integral_gain": 50.0, "speed_integral_max_mps2": 0.01},
    {**SHIPPED, "nominal_moment": "aero", "input_weighting": "none", "rate_command_cap": "fraction"},
    {**SHIPPED, "start": "filter_at_virtual_control", "rate_command_cap": "fraction", "rate_command_fraction": 0.5},
    {**SHIPPED, "schedule": [{"start_s": 0.02, "end_s": 0.06, "K4": [20.0, 25.0, 30.0], "K2": [1.0, 1.1, 1.2]},
                             {"start_s": 0.06, "end_s": 1.0, "K5": [10.0, 11.0, 12.0], "K3": [0.5, 0.6, 0.7]}]},
    {**SHIPPED, "rbf_centres_v": [[40.0 + d, 0, 2, 0, 0.1, 0, 0, 0, 0, 0, 0, 0] for d in (-5, 0, 5)],
     "rbf_centres_w": [[41, 0, 2, 0, 0, 0.5, 0.1, 0, 0, 0, -0.02, 0]], "rbf_width_v": 3.0, "rbf_width_w": 2.0,
     "Phi_v0": 0.5, "Phi_w0": 0.2, "beta_w0": 2.0},
]  # fmt: skip
# issue 26's ceiling belongs to the derived cap: the options with a fixed fraction leave it out
OPTIONS = [{k: v for k, v in o.items() if not (k == "rate_command_cap_max" and o.get("rate_command_cap") == "fraction")}
           for o in OPTIONS]  # fmt: skip


@pytest.mark.parametrize("gains", OPTIONS, ids=range(len(OPTIONS)))
@pytest.mark.parametrize("varying", [False, True], ids=["constant-bounds", "varying-bounds"])
def test_kernel_equals_python_tick_by_tick(gains, varying):
    _fly_pair(gains, _ctx(_varying() if varying else None))


def test_a_uav_without_neighbours():
    _fly_pair(dict(SHIPPED), ControllerContext(1, 0.002, AF, BOUNDS, {}, 1.0, TP, RHO, {}))


def test_kernel_raises_the_python_constraint_violation():
    for impl in ("python", "numba"):
        c = FixedTimeFTC(_ctx(), FixedTimeGains(implementation=impl))
        c.update(0.0, _state(0), REF(0.0), {})
        with pytest.raises(ConstraintViolation, match=r"^q = 0\.174533 reached its bound"):
            c.update(0.002, State(**{**_state(1).as_dict(), "q": R(10.0)}), REF(0.002), {})
        with pytest.raises(ConstraintViolation, match=r"^V - V_r = 60 reached its bound \(-40, 60\)"):
            c.update(0.004, State(**{**_state(2).as_dict(), "V": 100.0}), REF(0.0), {})


def test_implementation_selection(monkeypatch):
    assert FixedTimeFTC(_ctx(), FixedTimeGains()).implementation == "numba"  # auto, numba installed
    import flightsim.controllers.fixed_time_ftc as ftc

    monkeypatch.setattr(ftc, "_numba_importable", lambda: False)
    assert FixedTimeFTC(_ctx(), FixedTimeGains()).implementation == "python"

    def missing():
        raise ImportError("No module named 'numba'")

    monkeypatch.setattr(ftc, "_load_kernel", missing)
    with pytest.raises(ImportError, match="implementation 'numba' needs the numba package"):
        FixedTimeFTC(_ctx(), FixedTimeGains(implementation="numba"))
    with pytest.raises(ValueError):
        FixedTimeGains.model_validate({"implementation": "cython"})


# --- closed loop: every logged field of every topic -------------------------------------------------


def _fly(name: str, implementation: str, **changes) -> MemorySink:
    loaded = load_scenario(SCENARIOS / name)
    data = loaded.model.model_dump()
    data["plant"] = "analytic"
    data["controller"]["gains"]["fixed-time-ftc"]["implementation"] = implementation
    for key, value in changes.items():
        data[key] = value(data[key]) if callable(value) else value
    sc = type(loaded.model).model_validate(data)
    sink = MemorySink()
    res = Simulation(LoadedScenario(sc, loaded.path, loaded.text), sink).run()
    assert res.ok, res.message
    return sink


def _assert_same_logs(a: MemorySink, b: MemorySink) -> int:
    assert set(a.records) == set(b.records)
    n = 0
    for topic, recs in a.records.items():
        other = b.records[topic]
        assert len(recs) == len(other), topic
        for (ta, ra), (tb, rb) in zip(recs, other):
            assert ta == tb and list(ra) == list(rb), topic
            bad = {k: (ra[k], rb[k]) for k in ra if not _same(ra[k], rb[k])}
            assert not bad, (topic, ta, bad)
            n += len(ra)
    return n


def _segments_at(*starts):
    def f(segs):
        return [{**s, "start_s": t} for s, t in zip(segs, starts)]

    return f


CASES = {
    # Task 1 to 4 s with UAV 3's disturbance moved from (6, 15] to (3, 4] s and the pitch step to 3 s
    "task1": ("paper_task1_penetration.yaml", {
        "duration_s": 4.0,
        "disturbances": lambda ds: [{**d, "start_s": 3.0, "end_s": 4.0} for d in ds],
        "reference": lambda r: {**r, "segments": _segments_at(0.0, 3.0, 3.6)(r["segments"])}}),
    # Task 2 to 2 s, its steps at 0.3 and 1.0 s and UAV 2's elevator fault moved from (15, 18] to (1.0, 2.0] s
    "task2": ("paper_task2_turn_climb.yaml", {
        "duration_s": 2.0,
        "faults": lambda fs: [{**f, "start_s": 1.0, "end_s": 2.0} for f in fs],
        "reference": lambda r: {**r, "segments": _segments_at(0.0, 0.3, 1.0)(r["segments"])}}),
    # time-varying bounds (their rates enter mu of (24)-(29))
    "task1-varying-bounds": ("paper_task1_penetration.yaml", {
        "duration_s": 2.0,
        "constraints": lambda c: {**c, "speed_mps": {"min": "2*t", "max": "100 - 3*sin(t)"},
                                  "rates_degps": {"p": "10 + sin(4*t)", "q": "10 - t", "r": "5 + 0.5*cos(2*t)"}}}),
    # neighbours' messages lost at random and during a link outage (the UAV's own error stands in)
    "task2-lossy-network": ("paper_task2_turn_climb.yaml", {
        "duration_s": 2.0,
        "reference": lambda r: {**r, "segments": _segments_at(0.0, 0.3, 1.0)(r["segments"])},
        "network": {"links": [{"between": [1, 2], "loss_probability": 0.4},
                              {"between": [2, 3], "one_way": True, "delay_ticks": 3,
                               "down": [{"start_s": 0.5, "end_s": 1.2}]}]}}),
}  # fmt: skip


@pytest.mark.parametrize("case", list(CASES))
def test_closed_loop_logs_identical(case):
    name, changes = CASES[case]
    py, nb = _fly(name, "python", **changes), _fly(name, "numba", **changes)
    n = _assert_same_logs(py, nb)
    assert n > 10_000
    assert len(py.records["/uav1/controller"]) >= 999


def test_every_layout_tiles_its_array():
    """The layout builder gives each field the next free offset: the fields of every array cover it
    exactly once, and the work and constant arrays hold each sub-array at its full size."""
    from flightsim.controllers import _ftc_layout as L

    for lay in L.LAYOUTS:
        cover = [0] * lay.size
        for o, n in lay.fields.values():
            for j in range(o, o + n):
                cover[j] += 1
        assert cover == [1] * lay.size, lay.name
    sizes = {"X": L.X.size, "IN": L.IN.size, "OUT": L.OUT.size, "MSG": L.MSG.size, "SCRATCH": L.SCRATCH.size}
    assert {k: n for k, (_, n) in L.W.fields.items() if k != "INFO"} == sizes
    assert L.C.fields["P"][1] == L.P.size and L.C.fields["AF"][1] == L.AF.size
    with pytest.raises(ValueError, match="'x' defined twice"):
        lay = L.Layout("T")
        lay.field("x")
        lay.field("x", 3)


def test_the_kernel_writes_its_scratch_before_reading_it_and_leaves_its_inputs():
    """The kernel's temporaries live in W's scratch (no allocation per call), each written before it
    is read: the same results and the same W outside the scratch whether the scratch starts zeroed
    or full of NaN. It writes none of its inputs: the bounds, the gains and the neighbours' rows."""
    import numpy as np

    from flightsim.controllers import _ftc_layout as L

    sc = load_scenario(SCENARIOS / "paper_task1_penetration.yaml")
    sim = Simulation(LoadedScenario(sc.model.model_copy(update={"duration_s": 0.02}), sc.path, sc.text), MemorySink())
    sim.run()  # the controllers past their first tick, on the compiled path
    c = sim.controllers[1]  # UAV 2: two neighbours
    scratch = slice(L.W_SCRATCH, L.W_SCRATCH + L.SCRATCH_SIZE)
    inputs = np.r_[L.W_IN + L.IN.offset("bounds") : L.W_IN + L.IN.size, L.W_NB : c._W.size]
    assert c._W.size > L.W_NB  # it has neighbours' rows
    args = c._IN[: L.IN_BOUNDS].tolist()  # the state and the reference of the last tick, as the kernel copied them
    Wa, Wb = c._W.copy(), c._W.copy()
    Wa[scratch], Wb[scratch] = 0.0, np.nan
    before = Wa[inputs].copy()
    ra, rb = K._ftc_step(Wa, c._C, *args), K._ftc_step(Wb, c._C, *args)
    assert ra == rb and ra[0] == 0
    Wa[scratch] = Wb[scratch] = 0.0
    assert np.array_equal(Wa, Wb)
    assert np.array_equal(Wa[inputs], before)


def test_the_kernels_entry_point_is_its_compiled_code():
    """fixed-time-ftc calls numba's compiled entry point of the kernel (no dispatcher): the same
    results as the dispatcher on the same work arrays, bit for bit, over a stretch of a run."""
    import random

    import numpy as np

    import flightsim.controllers._ftc_kernel as K
    from flightsim.controllers.fixed_time_ftc import _kernel_entry

    entry = _kernel_entry(K)
    assert entry is not K._ftc_step and callable(entry)
    sc = load_scenario(SCENARIOS / "paper_task1_penetration.yaml")
    sim = Simulation(LoadedScenario(sc.model.model_copy(update={"duration_s": 0.02}), sc.path, sc.text), MemorySink())
    sim.run()  # the controllers past their first tick, on the compiled path
    c = sim.controllers[2]
    W0, rng = c._W.copy(), random.Random(4)
    for _ in range(50):
        args = [40.0 + rng.uniform(-5, 5), *(rng.uniform(-0.2, 0.2) for _ in range(2)), 40.0]
        args += [rng.uniform(-0.3, 0.3) for _ in range(6)] + [40.0, 0.5] + [rng.uniform(-0.2, 0.2) for _ in range(6)]
        Wa, Wb = W0.copy(), W0.copy()
        ra, rb = entry(Wa, c._C, *args), K._ftc_step(Wb, c._C, *args)
        assert ra == rb and np.array_equal(Wa, Wb, equal_nan=True)
        W0 = Wa
