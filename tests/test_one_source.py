"""One source for the fixed-time law (issue 29, item 4): the interpreted and the compiled build agree.

controllers/_ftc_law.py is the law, written once; implementation ``python`` runs its functions in
the interpreter, implementation ``numba`` runs the same code objects compiled by numba
(controllers/_ftc_kernel.py). These tests check that the two builds are the same code, that the
interpreted build needs no numba, and that the two give the same log, every field of every topic
identical (==), over a few hundred ticks of a paper task and of a drawn benchmark scenario whose
faults are moved into the flown window. The law's terms against the paper's equations are
tests/test_law_equations.py.
"""

from __future__ import annotations

import math
import subprocess
import sys

import pytest

from conftest import SCENARIOS
from flightsim.controllers import _ftc_law as law
from flightsim.log.sink import MemorySink
from flightsim.scenario import LoadedScenario, load_scenario, parse_scenario
from flightsim.sim import Simulation

K = pytest.importorskip("flightsim.controllers._ftc_kernel", reason="numba is not installed")


def test_the_compiled_build_is_the_laws_code():
    """Every function of the kernel is compiled from the law's own code object (no second copy), and
    the interpreted build runs the same code objects (on memoryviews of the arrays)."""
    from flightsim.controllers.fixed_time_ftc import _INTERPRETED

    assert len(law.KERNEL_FUNCTIONS) >= 15 and "_ftc_step" in law.KERNEL_FUNCTIONS
    for name in law.KERNEL_FUNCTIONS:
        plain, compiled, interpreted = getattr(law, name), getattr(K, name), _INTERPRETED[name]
        assert type(plain).__name__ == "function", name
        assert compiled.py_func.__code__ is plain.__code__, name
        # the interpreted build: the same code, but for the two functions that shape a memoryview
        assert (interpreted.__code__ is plain.__code__) == (name not in ("_sm", "_rows")), name
        # each build's functions call that build's callees
        assert compiled.py_func.__globals__[name] is compiled and plain.__globals__[name] is plain
        assert name in ("_sm", "_rows") or interpreted.__globals__[name] is interpreted


def test_the_interpreted_build_runs_without_numba():
    """With numba not importable, ``auto`` resolves to the interpreted law and a paper task's first
    ticks fly (the interpreted build imports nothing of numba)."""
    code = f"""
import sys
sys.modules["numba"] = None  # import numba raises ImportError
from flightsim.log.sink import MemorySink
from flightsim.scenario import LoadedScenario, load_scenario
from flightsim.sim import Simulation
sc = load_scenario({str(SCENARIOS / "paper_task1_penetration.yaml")!r})
sc = LoadedScenario(sc.model.model_copy(update={{"duration_s": 0.02}}), sc.path, sc.text)
sink = MemorySink()
sim = Simulation(sc, sink, plant="analytic")
res = sim.run()
assert res.ok, res.message
assert {{c.implementation for c in sim.controllers}} == {{"python"}}
assert "numba" not in sys.modules or sys.modules["numba"] is None
print("ok", len(sink.records["/uav1/controller"]))
"""
    r = subprocess.run([sys.executable, "-P", "-c", code], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-3000:]
    assert r.stdout.startswith("ok ") and int(r.stdout.split()[1]) > 0


def _same(a, b) -> bool:
    """Identical values (NaN equal to NaN; 0.0 and -0.0 told apart)."""
    if isinstance(a, float) and math.isnan(a):
        return isinstance(b, float) and math.isnan(b)
    return a == b and (not isinstance(a, float) or math.copysign(1.0, a) == math.copysign(1.0, b))


def _fly(loaded: LoadedScenario, implementation: str) -> tuple[MemorySink, Simulation]:
    data = loaded.model.model_dump()
    data["controller"]["gains"]["fixed-time-ftc"]["implementation"] = implementation
    sc = type(loaded.model).model_validate(data)
    sink = MemorySink()
    sim = Simulation(LoadedScenario(sc, loaded.path, loaded.text), sink, plant="analytic")
    res = sim.run()
    assert res.ok, res.message
    assert {c.implementation for c in sim.controllers} == {implementation}
    return sink, sim


def _assert_builds_agree(loaded: LoadedScenario, ticks: int) -> None:
    (a, sim_a), (b, sim_b) = _fly(loaded, "python"), _fly(loaded, "numba")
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
    assert len(a.records["/uav1/controller"]) >= ticks // loaded.model.log.decimation.get("controller", 1)
    # the whole work array (state, inputs, telemetry, the scratch the term split reads) at the end
    for ca, cb in zip(sim_a.controllers, sim_b.controllers):
        assert ca._W.tobytes() == cb._W.tobytes()
    assert n > 1000


def test_builds_agree_on_a_paper_task():
    """Task 2 (three UAVs, its steps moved to 0.1 and 0.3 s and UAV 2's elevator fault to 0.4 s),
    300 ticks of 2 ms."""
    loaded = load_scenario(SCENARIOS / "paper_task2_turn_climb.yaml")
    data = loaded.model.model_dump()
    data["duration_s"] = 0.6
    data["faults"] = [{**f, "start_s": 0.4, "end_s": 0.6} for f in data["faults"]]
    segs = data["reference"]["segments"]
    data["reference"]["segments"] = [{**s, "start_s": t} for s, t in zip(segs, (0.0, 0.1, 0.3))]
    assert data["faults"] and data["dt_s"] == 0.002
    _assert_builds_agree(LoadedScenario(type(loaded.model).model_validate(data), loaded.path, loaded.text), 300)


def test_builds_agree_on_a_drawn_benchmark_scenario_with_faults():
    """A draw of the benchmark's faults-within-proof family (seed 3: a thrust loss of effectiveness
    and a rudder bias, moved from 7.25 and 9.54 s to 0.2 and 0.3 s), with the shipped fixed-time
    gains and the trim start, 300 ticks."""
    from flightsim.distributions import draw_scenario, with_controller
    from flightsim.studies.benchmark import distribution, shipped_gains

    gains = dict(shipped_gains("aerosonde")["fixed-time-ftc"])
    d = draw_scenario(distribution("aerosonde"), "faults-within-proof", 3, plant="analytic")
    data = with_controller(d.data, {"name": "fixed-time-ftc", "gains": {"fixed-time-ftc": gains}})
    data["faults"] = [{**f, "start_s": t} for f, t in zip(data["faults"], (0.2, 0.3))]
    assert len(data["faults"]) == 2 and data["dt_s"] == 0.002
    data["duration_s"] = 0.6
    sc = parse_scenario(data, "<faults-within-proof seed 3>")
    _assert_builds_agree(LoadedScenario(sc, None, d.yaml()), 300)


@pytest.mark.parametrize("implementation", ["python", "numba"])
def test_the_pieces_the_baselines_share_are_the_same_numbers(implementation):
    """The backstepping baselines compute the distributed error (25), the speed drift of (30), the
    gyroscopic term (E4), R2 and R2^-1 (E1) and B = J0^-1 C0 (10) with controllers._backstepping's
    Python helpers; the fixed-time law computes them inline. At a tick of a UAV with two neighbours
    (one heard) they are the same floats."""
    from flightsim.aero import forces_moments
    from flightsim.airframe import load_airframe
    from flightsim.atmosphere import isa_density
    from flightsim.control import Bounds, ControllerContext, Message, attitude_error
    from flightsim.controllers import _ftc_layout as L
    from flightsim.controllers._backstepping import euler_matrices, gyro_accel, network_error, nominal_B, speed_drift
    from flightsim.controllers.fixed_time_ftc import FixedTimeFTC, FixedTimeGains
    from flightsim.plants.base import State
    from flightsim.reference import Reference
    from flightsim.trim import trim

    af, rho = load_airframe("aerosonde"), isa_density(150.0)
    tp = trim(af, 40.0, rho)
    R = math.radians
    bounds = Bounds(20.0, 70.0, R(50), R(40), R(180), R(60), R(45), R(30))
    nbr = {2: 0.7, 3: 0.4}
    c = FixedTimeFTC(ControllerContext(1, 0.002, af, bounds, nbr, 0.0, tp, rho, {}),
                     FixedTimeGains(implementation=implementation))  # fmt: skip
    s = State(t=0.0, north=0, east=0, down=-150, h=150, u=41.5, v=1.2, w=3.1, V=math.sqrt(41.5**2 + 1.2**2 + 3.1**2),
              alpha=0.0, beta=0.0, phi=0.12, theta=0.08, psi=-0.4, p=0.15, q=-0.1, r=0.07)  # fmt: skip
    ref = Reference(45.0, 0.05, 0.06, -0.35, 0.8, 0.03, -0.02, 0.05, 0, 0, 0, 0, 45.0, 0.05, 0.06, -0.35)
    inbox = {2: Message(2, 0.0, (0.02, -0.01, 0.03), (0.01, 0.02, -0.015))}  # UAV 3 not heard
    last = c.last_delta
    c.update(0.0, s, ref, inbox)
    tel, W = c.telemetry(), c._W

    def scratch(field: int, n: int = 3) -> list[float]:
        return W[L.W_SCRATCH + field : L.W_SCRATCH + field + n].tolist()

    err, rate = attitude_error(s, ref)
    e_phi, nb_rate = network_error(err, rate, nbr, inbox, 1.0, 0.5)
    assert [tel[f"e_{a}"] for a in L.AXES] == list(e_phi)
    assert [tel[f"net_rate_{a}"] for a in L.AXES] == list(nb_rate)
    Fx, Fy, Fz = forces_moments(af, s.u, s.v, s.w, s.p, s.q, s.r, *last, rho)[:3]
    assert scratch(L.S_ALPHA_PARTS, 6)[2] == speed_drift(s, Fx, Fy, Fz, af.mass_kg)
    assert scratch(L.S_GYRO) == list(gyro_accel(c.J0, c.J0inv, [s.p, s.q, s.r]))
    R2, R2inv = euler_matrices(s.phi, s.theta)
    assert scratch(L.S_R2, 9) == [x for row in R2 for x in row]
    assert scratch(L.S_R2INV, 9) == [x for row in R2inv for x in row]
    B = nominal_B(af, c.J0inv, 0.5 * rho * s.V**2)
    assert scratch(L.S_BM, 9) == [x for row in B for x in row]
