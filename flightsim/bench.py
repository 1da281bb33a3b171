"""Benchmarks: bare JSBSim speed for the shipped aircraft, and where a closed-loop run spends its time.

- :func:`bench_bare_jsbsim`: ``FGFDMExec.run()`` alone, in a tight loop (no Python work per step
  besides the loop and the call), started trimmed at 40 m/s, 150 m.
- :func:`bench_closed_loop`: a scenario flown three ways (after an untimed warm-up of a few ticks
  that takes the one-time costs: imports, numba's cache, JSBSim's first model load), all with the
  real loop of :class:`flightsim.sim.Simulation` (``sim.py`` is not modified):

  1. ``wall``: uninstrumented, MCAP log to a temporary file -- the honest wall time;
  2. ``no_log``: uninstrumented, every topic decimated away and a :class:`NullSink` -- the loop
     without building or writing any record; ``wall - no_log`` is the whole cost of logging;
  3. instrumented: the plants, controllers (``update``, ``broadcast``), fault models, network
     (``send``, ``inbox``) and the sink are wrapped in proxies that time each call with
     ``time.perf_counter``. This splits the cost per UAV-step into plant, controller (with faults
     and network), sink (JSON encoding, compression, file) and the rest (state checks, margins,
     reference, disturbances, building the log records). The proxies add a little per call;
     ``instrumentation_overhead_us`` estimates it from an empty timed call. (A proxy does not step in
     phases, ``_Proxy.steps_in_phases``: this run steps the plants in turn, where the others advance
     them all, then read.)

Beside them, the same JSBSim aircraft are stepped bare (``FGFDMExec.run()`` alone, in the loop's lockstep
order) for the same number of ticks. Runs 1 and 2 and the bare pass are one round, flown
:data:`DEFAULT_REPEAT` times (``--repeat``) in one process, the order turned round every other round;
each round's overhead ratio is its closed-loop wall time over its own bare pass (a pair, taken within
seconds of each other, so a slow moment of the machine moves both), and the bench reports their
median and range. Run 3 is flown once, after the rounds. ``--against REF`` runs the bench of two
versions in turn, one round each at a time (:func:`bench_against`).

Times are per UAV-step (one plant step of one UAV, i.e. wall time / (ticks x UAVs)) in microseconds.
``flightsim bench`` prints them (``add_parser`` registers the subcommand).
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from flightsim.plants import PLANT_KINDS
from flightsim.resources import shipped_dir

#: Default scenario of ``flightsim bench`` (in a source checkout).
DEFAULT_SCENARIO = shipped_dir("scenarios") / "paper_task1_penetration.yaml"


def _trimmed_plant(dt: float = 0.002, V: float = 40.0, height: float = 150.0, aircraft: str = "aerosonde") -> Any:
    """A JSBSim plant of ``aircraft`` trimmed in straight flight at V (m/s) and ``height`` (m); a
    propeller aircraft at 25 m/s and 5.7 deg pitch instead (its propulsion cannot hold 40 m/s:
    docs/airframe.md)."""
    from flightsim.airframe import load_airframe
    from flightsim.atmosphere import isa_density
    from flightsim.plants.base import Command, InitialCondition
    from flightsim.plants.jsbsim_plant import JSBSimPlant
    from flightsim.trim import trim

    af = load_airframe(aircraft)
    theta = 0.0
    if af.propulsion is not None:
        V, theta = 25.0, 0.1
    tp = trim(af, V, isa_density(height), theta=theta)
    plant = JSBSimPlant(af, dt, origin_latitude_deg=34.25, origin_longitude_deg=108.95)
    act = Command(tp.thrust, 0.0, tp.elevator, 0.0)
    plant.reset(InitialCondition(0.0, 0.0, -height, tp.u, 0.0, tp.w, 0.0, tp.theta, 0.0, 0.0, 0.0, 0.0, act))
    return plant


def bench_bare_jsbsim(n_steps: int = 100_000, repeats: int = 3, aircraft: str = "aerosonde") -> dict[str, float]:
    """Bare JSBSim steps per second for a shipped aircraft: ``run()`` only.

    The best of ``repeats`` timings of ``n_steps`` frames at dt = 2 ms (each repeat on a fresh,
    trimmed FGFDMExec). Also times :meth:`JSBSimPlant.step` (commands, run, state read-back).
    """
    from flightsim.plants.base import ZERO_DISTURBANCE

    if n_steps < 1:
        raise ValueError("n_steps must be >= 1")
    best = math.inf
    best_plant = math.inf
    for _ in range(max(1, repeats)):
        plant = _trimmed_plant(aircraft=aircraft)
        run = plant.fdm.run
        t0 = time.perf_counter()
        for _ in range(n_steps):
            run()
        best = min(best, time.perf_counter() - t0)
        plant.close()
        plant = _trimmed_plant(aircraft=aircraft)
        cmd = plant.actuator
        step = plant.step
        t0 = time.perf_counter()
        for _ in range(n_steps):
            step(cmd, ZERO_DISTURBANCE)
        best_plant = min(best_plant, time.perf_counter() - t0)
        plant.close()
    return {
        "n_steps": float(n_steps),
        "seconds": best,
        "steps_per_s": n_steps / best,
        "us_per_step": best / n_steps * 1e6,
        "plant_step_us": best_plant / n_steps * 1e6,
        "plant_steps_per_s": n_steps / best_plant,
        "realtime_factor": n_steps * 0.002 / best,
    }


class _Timer:
    """Accumulated time (s) and call count of one bucket."""

    __slots__ = ("seconds", "calls")

    def __init__(self) -> None:
        self.seconds = 0.0
        self.calls = 0


def _timed(fn: Callable[..., Any], bucket: _Timer) -> Callable[..., Any]:
    clock = time.perf_counter

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        t0 = clock()
        try:
            return fn(*args, **kwargs)
        finally:
            bucket.seconds += clock() - t0
            bucket.calls += 1

    return wrapper


class _Proxy:
    """Forwards every attribute to ``target``; the named methods are timed into ``bucket``."""

    #: a plant seen through a proxy is stepped with its (timed) ``step`` (flightsim.plants.base.Plant)
    steps_in_phases = False

    def __init__(self, target: Any, methods: tuple[str, ...], bucket: _Timer) -> None:
        object.__setattr__(self, "_target", target)
        for m in methods:
            object.__setattr__(self, m, _timed(getattr(target, m), bucket))

    def __getattr__(self, name: str) -> Any:
        return getattr(object.__getattribute__(self, "_target"), name)


#: Rounds of ``flightsim bench`` (``--repeat``): each a logged run, an unlogged run and a bare pass.
DEFAULT_REPEAT = 7
LOG_MODES = ("all", "core", "50hz", "none")
#: ``--log core``: the topics the issue's overhead target names, at full rate; the rest at 50 Hz.
CORE_TOPICS = ("state", "reference", "command", "applied")


def scaled_scenario(data: dict, n: int, graph: str, seed: int = 0) -> dict:
    """``data`` (a scenario as a dict) with ``n`` UAVs on a ``ring`` or a seeded ``random`` connected
    graph: the UAVs cycle through the original initial states, 30 m apart on a grid; UAV 1 hears the
    leader. Faults and disturbances of UAVs beyond ``n`` are dropped."""
    import copy
    import random

    if n < 2:
        raise ValueError("--uavs: expected at least 2 UAVs")
    out = copy.deepcopy(data)
    base = data["uavs"]
    uavs = []
    for i in range(n):
        u = copy.deepcopy(base[i % len(base)])
        u["name"] = f"uav{i + 1}"
        pos = u["initial"].setdefault("position_m", {})
        pos["north"], pos["east"] = 30.0 * (i // 10), 30.0 * (i % 10)
        uavs.append(u)
    A = [[0.0] * n for _ in range(n)]
    if graph == "ring":
        for i in range(n):
            j = (i + 1) % n
            A[i][j] = A[j][i] = 1.0
    elif graph == "random":
        rng = random.Random(seed)
        order = list(range(n))
        rng.shuffle(order)
        for k in range(1, n):  # a random spanning tree, then about n/2 extra edges
            a, b = order[k], rng.choice(order[:k])
            A[a][b] = A[b][a] = 1.0
        for _ in range(n // 2):
            a, b = rng.sample(range(n), 2)
            A[a][b] = A[b][a] = 1.0
    else:
        raise ValueError(f"--graph: expected ring or random, got {graph!r}")
    out["uavs"] = uavs
    out["graph"] = {"adjacency": A, "leader": [1.0] + [0.0] * (n - 1)}
    out["faults"] = [f for f in data.get("faults", []) if f.get("uav", 0) <= n]
    out["disturbances"] = [d for d in data.get("disturbances", []) if d.get("uav", 0) <= n]
    out.pop("network", None)
    return out


def _load(
    scenario_path: str | Path,
    duration_s: float | None,
    no_log: bool,
    uavs: int | None = None,
    graph: str = "ring",
    log: str = "all",
) -> Any:
    import yaml

    from flightsim.log.contract import UAV_TOPICS
    from flightsim.scenario import LoadedScenario, LogSpec, load_scenario, parse_scenario

    loaded = load_scenario(scenario_path)
    if uavs is not None:
        data = scaled_scenario(yaml.safe_load(loaded.text), uavs, graph)
        text = yaml.safe_dump(data, sort_keys=False)
        loaded = LoadedScenario(parse_scenario(data, str(scenario_path)), loaded.path, text)
    sc = loaded.model
    update: dict[str, Any] = {}
    if duration_s is not None:
        update["duration_s"] = float(duration_s)
    dec: dict[str, int] | None = None
    if no_log or log == "none":
        dec = {f"/uav{{i}}/{n}": 10**12 for n in UAV_TOPICS}
    elif log in ("core", "50hz"):
        every = max(1, round(0.02 / sc.dt_s))  # 50 Hz
        dec = {f"/uav{{i}}/{n}": every for n in UAV_TOPICS if log == "50hz" or n not in CORE_TOPICS}
        if log == "50hz":
            dec.update({"/uav{i}/tf": every, "/uav{i}/fix": every})
    if dec is not None:
        update["log"] = LogSpec(decimation=dec, start_time_utc=sc.log.start_time_utc)
    if update:
        sc = sc.model_copy(update=update)
        loaded = LoadedScenario(sc, loaded.path, loaded.text)
    return loaded


def _make_sim(
    loaded: Any,
    sink: Any,
    plant: str,
    controller: str,
    aircraft: str | None = None,
    instrument: Any = None,
    processes: int = 1,
) -> Any:
    from flightsim.sim import Simulation

    if processes > 1:  # the UAVs over worker processes (flightsim.multicore; started here, not timed)
        from flightsim.multicore import MulticoreSimulation

        return MulticoreSimulation(loaded, sink, processes, plant=plant, controller=controller, aircraft=aircraft)
    return Simulation(loaded, sink, plant=plant, controller=controller, aircraft=aircraft, instrument=instrument)


def bare_plant_seconds(n_uavs: int, ticks: int, aircraft: str = "aerosonde", cpu: list[float] | None = None) -> float:
    """Wall time (s) of stepping ``n_uavs`` trimmed JSBSim aircraft ``ticks`` frames each with
    ``FGFDMExec.run()`` alone, in the same lockstep order as the loop; its CPU time (s) appended to
    ``cpu`` when given."""
    plants = [_trimmed_plant(aircraft=aircraft) for _ in range(n_uavs)]
    runs = [p.fdm.run for p in plants]
    try:
        c0, t0 = time.process_time(), time.perf_counter()
        for _ in range(ticks):
            for run in runs:
                run()
        wall = time.perf_counter() - t0
        if cpu is not None:
            cpu.append(time.process_time() - c0)
        return wall
    finally:
        for p in plants:
            p.close()


def bench_closed_loop(
    scenario_path: str | Path,
    plant: str = "jsbsim",
    controller: str = "fixed-time-ftc",
    *,
    duration_s: float | None = None,
    uavs: int | None = None,
    graph: str = "ring",
    log: str = "all",
    writer: str = "process",
    live: bool = False,
    aircraft: str | None = None,
    repeat: int = DEFAULT_REPEAT,
    processes: int = 1,
) -> dict[str, Any]:
    """Fly ``scenario_path`` (optionally shortened to ``duration_s``, or scaled to ``uavs`` UAVs on a
    ``graph``) ``repeat`` times in rounds, each round the logged run, the run without logging and the
    same number of bare JSBSim aircraft stepped for the same ticks, one after the other (the order
    turned round every other round), then once instrumented (module docstring). Each round gives a
    paired overhead ratio (its closed-loop wall over its own bare pass) and a logging cost (its
    logged wall minus its unlogged wall); the result holds every round's figures, their medians and
    spreads, and the instrumented split of the cost per UAV-step (us) into plant, controller, faults
    and network, sink and the rest. ``writer``: the MCAP writer (``process``, ``inline`` or ``sdk``,
    flightsim.log.foxglove.open_log); ``live``: also serve the run (a flightsim.log.live.LiveServer on
    a free loopback port, no client, not paced), as ``flightsim run --live --realtime 0`` does.
    ``processes`` > 1: the logged and unlogged runs step the UAVs in that many worker processes
    (flightsim.multicore; the bare pass stays one process, the instrumented run too), their CPU time
    over the ticks reported as ``workers_cpu``."""
    from flightsim.log.foxglove import open_log as _open_log
    from flightsim.log.sink import NullSink

    def open_log(path: Path, sc: Any, writer: str) -> Any:
        if not live:
            return _open_log(path, sc, writer)
        from flightsim.log.live import LiveServer

        return _open_log(path, sc, writer, live=LiveServer("127.0.0.1", 0), realtime=0.0)

    if log not in LOG_MODES:
        raise ValueError(f"--log: expected one of {', '.join(LOG_MODES)}, got {log!r}")
    if repeat < 1:
        raise ValueError(f"--repeat: expected at least 1 round, got {repeat}")

    workers_cpu: list[float] = []  # per multicore run: its workers' CPU time (s) over the ticks

    def run(sim: Any) -> tuple[float, Any]:
        t0 = time.perf_counter()
        res = sim.run()
        wall = time.perf_counter() - t0
        if hasattr(sim, "worker_cpu_s"):  # (the instrumented run is one process)
            workers_cpu.append(sum(sim.worker_cpu_s))
        return wall, res

    load_start = _load_average()
    walls: list[float] = []
    nologs: list[float] = []
    bares: list[float] = []
    bare_cpus: list[float] = []  # per bare pass: its CPU time (s)
    cpus: list[tuple[float, float]] = []  # per logged run: CPU time (s) of this process and of its writer process
    with tempfile.TemporaryDirectory() as tmp:
        loaded = _load(scenario_path, duration_s, False, uavs, graph, log)
        unlogged = _load(scenario_path, duration_s, True, uavs, graph)
        sc = loaded.model
        # 0. warm-up, not timed: one-time costs (imports, numba's cache, JSBSim's first model load)
        warm = _load(scenario_path, 4 * sc.dt_s, True, uavs, graph)
        sim = _make_sim(warm, NullSink(), plant, controller, aircraft, processes=processes)
        sim.run()
        n_uav, flown = sim.parts.n, sim.parts.plant_aircraft
        log_path = Path(tmp) / "wall.mcap"
        ticks, res = 0, None
        for r in range(repeat):
            # the order turned round every other round (logged first in round 0: its ticks size the bare pass)
            for part in ("logged", "nolog", "bare") if r % 2 == 0 else ("bare", "nolog", "logged"):
                if part == "logged":
                    cpu0 = _cpu_s()
                    logged_sim = _make_sim(loaded, None, plant, controller, aircraft, processes=processes)
                    logged_sim.sink = open_log(log_path, sc, writer)
                    wall, res = run(logged_sim)
                    cpus.append(tuple(b - a for a, b in zip(cpu0, _cpu_s())))
                    walls.append(wall)
                    ticks = res.ticks
                elif part == "nolog":
                    nologs.append(
                        run(_make_sim(unlogged, NullSink(), plant, controller, aircraft, processes=processes))[0]
                    )
                else:
                    bares.append(bare_plant_seconds(n_uav, ticks, flown, bare_cpus))
        log_bytes = log_path.stat().st_size
        # the instrumented run, once, with the MCAP log
        buckets = {k: _Timer() for k in ("plant", "controller", "faults_network", "sink")}
        sink = _Proxy(open_log(Path(tmp) / "timed.mcap", sc, writer), ("write", "write_row"), buckets["sink"])
        timed = {
            "plant": (("step",), buckets["plant"]),
            "controller": (("update", "broadcast"), buckets["controller"]),
            "faults": (("effects",), buckets["faults_network"]),
            "network": (("send", "inbox", "record"), buckets["faults_network"]),
        }
        sim = _make_sim(
            loaded, sink, plant, controller, aircraft, instrument=lambda role, i, obj: _Proxy(obj, *timed[role])
        )
        wall_timed, _ = run(sim)
    load_end = _load_average()
    # cost of one timed call of an empty function (the instrumentation's own overhead; reported)
    probe = _Timer()
    empty = _timed(lambda: None, probe)
    t0 = time.perf_counter()
    for _ in range(100_000):
        empty()
    overhead_us = (time.perf_counter() - t0) / 100_000 * 1e6
    uav_steps = max(1, ticks * n_uav)

    def per(s: float) -> float:
        return s / uav_steps * 1e6

    ratios = [w / b for w, b in zip(walls, bares)]
    ratios_no_log = [w / b for w, b in zip(nologs, bares)]
    # the loop's process CPU time over the bare pass's: a process waiting for a core is not charged
    cpu_ratios = [c[0] / b for c, b in zip(cpus, bare_cpus)]
    logging = [per(w - n) for w, n in zip(walls, nologs)]
    split = {k: per(b.seconds) for k, b in buckets.items()}
    split["other"] = per(wall_timed) - sum(split.values())
    calls = sum(b.calls for b in buckets.values())
    wall, wall_nolog, bare_s = median(walls), median(nologs), median(bares)
    return {
        "scenario": str(scenario_path),
        "plant": plant,
        "aircraft": flown,
        "controller": controller,
        "log": log,
        "writer": writer,
        "live": live,
        "graph": graph if uavs is not None else "scenario",
        "processes": processes,
        "end": res.reason.value,
        "uavs": n_uav,
        "ticks": ticks,
        "sim_time_s": ticks * sc.dt_s,
        "repeat": repeat,
        "load_average": {"start": load_start, "end": load_end},
        "wall_s": wall,
        "wall_no_log_s": wall_nolog,
        "wall_instrumented_s": wall_timed,
        "bare_plant_s": bare_s,
        "rounds": {
            "wall_s": walls,
            "wall_no_log_s": nologs,
            "bare_plant_s": bares,
            "overhead_ratio": ratios,
            "overhead_ratio_no_log": ratios_no_log,
            "logging_us": logging,
            "loop_cpu_us": [per(c[0]) for c in cpus],
            "writer_cpu_us": [per(c[1]) for c in cpus],
            "bare_plant_cpu_us": [per(c) for c in bare_cpus],
            "cpu_ratio": cpu_ratios,
            # with processes > 1: per logged and unlogged run (two a round), its workers' CPU over the ticks
            **({"workers_cpu_us": [per(c) for c in workers_cpu]} if workers_cpu else {}),
        },
        "overhead_ratio": median(ratios),
        "overhead_ratio_range": [min(ratios), max(ratios)],
        "overhead_ratio_no_log": median(ratios_no_log),
        "overhead_ratio_no_log_range": [min(ratios_no_log), max(ratios_no_log)],
        "logging_spread": spread(logging),
        # (the writer process's CPU is not in it: it runs on the other core when one is free)
        "cpu_ratio": median(cpu_ratios),
        "cpu_ratio_range": [min(cpu_ratios), max(cpu_ratios)],
        "realtime_factor": ticks * sc.dt_s / wall,
        "log_bytes": log_bytes,
        "per_uav_step_us": {
            "total": per(wall),
            "total_no_log": per(wall_nolog),
            "bare_plant": per(bare_s),
            "plant": split["plant"],
            "controller": split["controller"],
            "faults_network": split["faults_network"],
            "logging": median(logging),
            # CPU time of the logged runs: the loop's process (its threads too) and the writer process
            # (``--writer process``; 0 for the others), which runs on the other core when one is free
            "loop_cpu": median([per(c[0]) for c in cpus]),
            "writer_cpu": median([per(c[1]) for c in cpus]),
            "bare_plant_cpu": median([per(c) for c in bare_cpus]),
            # with processes > 1: the workers' CPU over their ticks, per UAV-step (logged and unlogged runs)
            "workers_cpu": median([per(c) for c in workers_cpu]) if workers_cpu else 0.0,
        },
        "instrumented_per_uav_step_us": split,
        "instrumented_calls_per_uav_step": calls / uav_steps,
        "instrumentation_overhead_us_per_call": overhead_us,
    }


def median(xs: list[float]) -> float:
    """The median of ``xs`` (the mean of the middle two for an even count)."""
    import statistics

    return statistics.median(xs)


def spread(xs: list[float]) -> float:
    """The largest distance of one of ``xs`` from their median, relative to the median (0.25: every
    value within +-25 %)."""
    m = median(xs)
    return max(abs(x - m) for x in xs) / abs(m) if m else math.inf


def _cpu_s() -> tuple[float, float]:
    """CPU time (user + system, s) of this process and of its ended, waited-for children."""
    import resource

    def cpu(who: int) -> float:
        r = resource.getrusage(who)
        return r.ru_utime + r.ru_stime

    return cpu(resource.RUSAGE_SELF), cpu(resource.RUSAGE_CHILDREN)


def _load_average() -> list[float]:
    """The machine's 1, 5 and 15 minute load averages (os.getloadavg), [] where there are none."""
    import os

    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return []


def libpython_shared() -> bool | None:
    """Whether this interpreter runs with libpython as a shared library (True) or linked into the
    executable (False); None where it cannot be told (no /proc/self/maps). The build matters for
    this loop: on the project's machine the Debian python3.11 (libpython linked in, PGO) runs it
    about 13 % faster than a default pyenv build (shared libpython, no PGO) (docs/performance.md)."""
    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:
        return None
    return "libpython" in maps


def _machine() -> dict[str, str]:
    import os
    import sysconfig

    import jsbsim

    args = sysconfig.get_config_var("CONFIG_ARGS") or ""
    shared = libpython_shared()
    return {
        "python": platform.python_version(),
        "python_executable": sys.executable,
        # the interpreter's build: libpython shared or linked in, and the configure flags for PGO/LTO
        "libpython": "unknown" if shared is None else ("shared" if shared else "linked in"),
        "configure_pgo_lto": " ".join(f for f in ("--enable-optimizations", "--with-lto") if f in args) or "none",
        "jsbsim": jsbsim.__version__,
        "machine": platform.machine(),
        "cpus": str(os.cpu_count()),
    }


def peak_rss_mb(scenario_path: str | Path, duration_s: float, plant: str, controller: str) -> tuple[float, float]:
    """Peak resident memory (MB) of ``flightsim run`` of the scenario for ``duration_s``, with its
    MCAP log, in a fresh subprocess (so the number is that run's alone): the loop's process and its
    log writer process (flightsim.log.mcap_sink)."""
    import subprocess

    code = (
        "import resource, sys, tempfile; from pathlib import Path\n"
        "from flightsim.bench import _load, _make_sim\n"
        "from flightsim.log.foxglove import open_log\n"
        "L = _load(sys.argv[1], float(sys.argv[2]), False)\n"
        "d = tempfile.mkdtemp()\n"
        "_make_sim(L, open_log(Path(d) / 'm.mcap', L.model), sys.argv[3], sys.argv[4]).run()\n"
        "ru = resource.getrusage\n"
        "print(ru(resource.RUSAGE_SELF).ru_maxrss, ru(resource.RUSAGE_CHILDREN).ru_maxrss)\n"
    )
    out = subprocess.run(
        # -P: the child imports the flightsim this process runs, not a source tree in the working directory
        [sys.executable, "-P", "-c", code, str(scenario_path), repr(duration_s), plant, controller],
        check=True,
        capture_output=True,
        text=True,
    )
    loop_kib, writer_kib = out.stdout.split()[-2:]
    return int(loop_kib) / 1024.0, int(writer_kib) / 1024.0  # ru_maxrss is in KiB on Linux


#: the flags of ``flightsim bench`` passed on to both versions by ``--against``
_PASSED_ON = ("scenario", "plant", "controller", "aircraft", "duration", "uavs", "graph", "log", "writer", "live")


def resolve_version(ref: str, tmp: Path, repo: Path | None = None) -> tuple[list[str], dict[str, str]]:
    """The command (``python -P -m flightsim.bench``) and environment that run the bench of version
    ``ref``: an interpreter (a file, or a venv's directory: its ``bin/python``), a directory that holds
    an installed ``flightsim`` package (put first on PYTHONPATH), or else a git ref of ``repo`` (the
    repository this flightsim was installed from in editable mode, else the working directory's),
    exported with ``git archive`` and installed with pip (no dependencies: this interpreter's are used)
    into ``tmp``."""
    import os
    import subprocess

    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    path = Path(ref)
    if path.is_file() and os.access(path, os.X_OK):
        return [str(path), "-P", "-m", "flightsim.bench"], env
    if path.is_dir() and (path / "bin" / "python").is_file():
        return [str(path / "bin" / "python"), "-P", "-m", "flightsim.bench"], env
    if path.is_dir() and (path / "flightsim" / "__init__.py").is_file():
        return [sys.executable, "-P", "-m", "flightsim.bench"], {**env, "PYTHONPATH": str(path.resolve())}
    if repo is None:
        here = Path(__file__).resolve().parent.parent
        repo = here if (here / "pyproject.toml").is_file() else Path.cwd()
    src, site = tmp / "src", tmp / "site"
    src.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(repo), "archive", "--format=tar", ref], capture_output=True)
    if archive.returncode != 0:
        raise ValueError(
            f"--against {ref}: not an interpreter, a venv, a directory with an installed flightsim, nor a git ref "
            f"of {repo} ({archive.stderr.decode(errors='replace').strip()})"
        )
    subprocess.run(["tar", "-x", "-C", str(src)], input=archive.stdout, check=True)
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(site), str(src)],
        check=True,
        capture_output=True,
    )
    return [sys.executable, "-P", "-m", "flightsim.bench"], {**env, "PYTHONPATH": str(site)}


#: The CPU figures ``bench_against`` pairs when both versions report them (``per_uav_step_us``): the
#: CPU time per UAV-step of the logged run's process, of its writer process and of the bare pass.
CPU_FIGURES = ("loop_cpu", "writer_cpu", "bare_plant_cpu")


def bench_against(args: argparse.Namespace, ref: str) -> dict[str, Any]:
    """This version's bench and ``ref``'s (:func:`resolve_version`), in turn, ``args.repeat`` rounds
    of one bench round each (which goes first turned round every round), every bench in a fresh
    process with the same flags; per round the ratio of this version's figures to ref's. An older
    bench without ``--repeat`` measures its own way (its bare pass then is the fastest of three)."""
    import subprocess

    flags: list[str] = []
    for name in _PASSED_ON:
        v = getattr(args, name)
        if v is True:
            flags.append(f"--{name}")
        elif v not in (None, False):
            flags += [f"--{name}", str(v)]
    with tempfile.TemporaryDirectory() as tmp:
        this = [sys.executable, "-P", "-m", "flightsim.bench"]
        sides = {"this": (this, None), "ref": resolve_version(ref, Path(tmp))}
        cmds = {}
        for side, (cmd, env) in sides.items():
            helps = subprocess.run([*cmd, "--help"], capture_output=True, text=True, env=env, check=True).stdout
            cmds[side] = ([*cmd, "--json", *flags, *(["--repeat", "1"] if "--repeat" in helps else [])], env)
        figures: dict[str, list[dict[str, Any]]] = {"this": [], "ref": []}
        load_start = _load_average()
        for r in range(args.repeat):
            for side in ("this", "ref") if r % 2 == 0 else ("ref", "this"):
                cmd, env = cmds[side]
                out = subprocess.run(cmd, capture_output=True, text=True, env=env)
                if out.returncode != 0:
                    raise RuntimeError(f"--against: the {side} version's bench failed:\n{out.stderr[-2000:]}")
                figures[side].append(json.loads(out.stdout))
        load_end = _load_average()

    def series(side: str, key: str) -> list[float]:
        return [f[key] if key in f else f["per_uav_step_us"][key] for f in figures[side]]

    keys = ("overhead_ratio", "wall_s", "bare_plant_s", "total_no_log", "logging")
    # the CPU times (a process waiting for a core is not charged: they move less with the load), where
    # both benches report them (the writer's: with a writer process, else 0)
    keys += tuple(
        k
        for k in CPU_FIGURES
        if all(k in f or k in f.get("per_uav_step_us", {}) for f in figures["this"] + figures["ref"])
        and all(series("ref", k))
    )
    out: dict[str, Any] = {"ref": ref, "repeat": args.repeat, "load_average": {"start": load_start, "end": load_end}}
    for key in keys:
        a, b = series("this", key), series("ref", key)
        pair = [x / y for x, y in zip(a, b)]
        out[key] = {"this": median(a), "ref": median(b), "this_over_ref": median(pair),
                    "this_over_ref_range": [min(pair), max(pair)], "rounds_this": a, "rounds_ref": b}  # fmt: skip
    out["machine"] = figures["this"][0]["machine"]
    return out


def cmd_bench(args: argparse.Namespace) -> int:
    """``flightsim bench``: the closed loop against bare JSBSim (``--json`` for one JSON object)."""
    scenario = Path(args.scenario) if args.scenario else DEFAULT_SCENARIO
    if not scenario.is_file():
        print(f"error: {scenario}: no such scenario file", file=sys.stderr)
        return 1
    if args.repeat < 1:
        print(f"error: --repeat: expected at least 1 round, got {args.repeat}", file=sys.stderr)
        return 1
    if args.processes < 1:
        print(f"error: --processes: expected at least 1 process, got {args.processes}", file=sys.stderr)
        return 1
    if args.against:
        try:
            ab = bench_against(args, args.against)
        except (ValueError, RuntimeError) as e:
            print(f"error: {e}", file=sys.stderr)
            return 1
        if args.json:
            print(json.dumps(ab, indent=2))
            return 0
        print(f"machine: {ab['machine']}; load average {ab['load_average']['start']} -> {ab['load_average']['end']}")
        print(f"this version against {args.against}, {ab['repeat']} rounds in turn (medians, this / ref pairwise):")
        for key, unit in (("overhead_ratio", ""), ("wall_s", " s"), ("bare_plant_s", " s"),
                          ("total_no_log", " us"), ("logging", " us"),
                          *((k, " us") for k in CPU_FIGURES if k in ab)):  # fmt: skip
            v = ab[key]
            lo, hi = v["this_over_ref_range"]
            print(
                f"  {key}: {v['this']:.3f}{unit} against {v['ref']:.3f}{unit}: "
                f"{v['this_over_ref']:.3f} ({lo:.3f}-{hi:.3f})"
            )
        return 0
    c = bench_closed_loop(
        scenario,
        args.plant,
        args.controller,
        duration_s=args.duration,
        uavs=args.uavs,
        graph=args.graph,
        log=args.log,
        writer=args.writer,
        live=args.live,
        aircraft=args.aircraft,
        repeat=args.repeat,
        processes=args.processes,
    )
    out: dict[str, Any] = {
        "machine": _machine(),
        **{k: c[k] for k in ("wall_s", "realtime_factor", "overhead_ratio", "bare_plant_s", "per_uav_step_us")},
        "closed_loop": c,
    }
    if args.steps:
        out["bare_jsbsim"] = bench_bare_jsbsim(args.steps, aircraft=c["aircraft"])
    if args.beside:  # a second aircraft measured the same way, reported beside the first
        c2 = bench_closed_loop(scenario, args.plant, args.controller, duration_s=args.duration, uavs=args.uavs,
                               graph=args.graph, log=args.log, writer=args.writer, aircraft=args.beside,
                               repeat=args.repeat)  # fmt: skip
        out["beside"] = {"closed_loop": c2}
        if args.steps:
            out["beside"]["bare_jsbsim"] = bench_bare_jsbsim(args.steps, aircraft=c2["aircraft"])
    if args.memory:
        d1, d2 = args.memory
        rss = {f"{d:g}s": peak_rss_mb(scenario, d, args.plant, args.controller) for d in (float(d1), float(d2))}
        out["peak_rss_mb"] = {k: v[0] for k, v in rss.items()}
        out["writer_peak_rss_mb"] = {k: v[1] for k, v in rss.items()}
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    print(f"machine: {out['machine']}")
    _print_costs(c, out.get("bare_jsbsim"))
    if "beside" in out:
        _print_costs(out["beside"]["closed_loop"], out["beside"].get("bare_jsbsim"))
    if "peak_rss_mb" in out:
        w = out["writer_peak_rss_mb"]
        print(
            "peak RSS: "
            + ", ".join(f"{k} flight {v:.1f} MB (log writer {w[k]:.1f} MB)" for k, v in out["peak_rss_mb"].items())
        )
    return 0


def _print_costs(c: dict[str, Any], b: dict[str, float] | None) -> None:
    """The closed-loop (and bare JSBSim) cost lines of one aircraft."""
    p, s = c["per_uav_step_us"], c["instrumented_per_uav_step_us"]
    procs = f", {c['processes']} processes" if c.get("processes", 1) > 1 else ""
    print(
        f"closed loop {c['scenario']} ({c['plant']}, aircraft {c['aircraft']}, {c['controller']}, {c['uavs']} UAVs, "
        f"graph {c['graph']}, {c['sim_time_s']:g} s, log {c['log']}, writer {c['writer']}"
        f"{procs}"
        f"{', live' if c['live'] else ''}, {c['end']}): wall {c['wall_s']:.2f} s "
        f"({c['realtime_factor']:.2f}x real time), without logging {c['wall_no_log_s']:.2f} s"
    )
    lo, hi = c["overhead_ratio_range"]
    nlo, nhi = c["overhead_ratio_no_log_range"]
    load = c["load_average"]
    print(
        f"  {c['repeat']} rounds (medians; load average {load['start']} -> {load['end']}): bare JSBSim, same "
        f"aircraft and steps: {c['bare_plant_s']:.2f} s; overhead ratio {c['overhead_ratio']:.2f} ({lo:.2f}-{hi:.2f}; "
        f"closed-loop wall / its round's bare pass), without logging {c['overhead_ratio_no_log']:.2f} "
        f"({nlo:.2f}-{nhi:.2f})"
    )
    print(
        f"  per UAV-step: total {p['total']:.1f} us = plant {p['plant']:.1f}, controller {p['controller']:.1f}, "
        f"faults+network {p['faults_network']:.1f}, logging {p['logging']:.1f} (records + sink; rounds within "
        f"+-{100 * c['logging_spread']:.0f} % of it), "
        f"rest; bare JSBSim {p['bare_plant']:.1f} us"
    )
    children = (
        f"the writer process {p['writer_cpu']:.1f} us"
        if not procs
        else f"the workers over their ticks {p['workers_cpu']:.1f} us (children, whole lives: {p['writer_cpu']:.1f} us)"
    )
    print(
        f"  CPU per UAV-step of the logged runs: the loop's process {p['loop_cpu']:.1f} us, {children}; bare JSBSim "
        f"{p['bare_plant_cpu']:.1f} us; CPU ratio (loop's process / bare) "
        f"{c['cpu_ratio']:.2f} ({c['cpu_ratio_range'][0]:.2f}-{c['cpu_ratio_range'][1]:.2f})"
    )
    print(
        f"  instrumented: sink {s['sink']:.1f} us, other {s['other']:.1f} us "
        f"({c['instrumented_calls_per_uav_step']:.1f} timed calls per UAV-step, "
        f"~{c['instrumentation_overhead_us_per_call']:.2f} us each)"
    )
    if b:
        print(
            f"bare JSBSim ({int(b['n_steps'])} steps, {c['aircraft']}): {b['steps_per_s']:,.0f} steps/s "
            f"({b['us_per_step']:.2f} us/step, {b['realtime_factor']:,.0f}x real time); "
            f"JSBSimPlant.step {b['plant_step_us']:.2f} us"
        )


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Register ``flightsim bench`` on a CLI's subparsers."""
    b = subparsers.add_parser("bench", help="measure the closed loop against bare JSBSim")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument(
        "--repeat", type=int, default=DEFAULT_REPEAT, metavar="N",
        help=f"rounds of logged run, unlogged run and bare pass, interleaved (default {DEFAULT_REPEAT}); medians",
    )  # fmt: skip
    b.add_argument(
        "--against", metavar="REF",
        help="also bench another version in turn, round for round: a git ref, an interpreter or venv, or a "
        "directory with an installed flightsim",
    )  # fmt: skip
    b.add_argument("--scenario", help=f"scenario of the closed-loop run (default {DEFAULT_SCENARIO.name})")
    b.add_argument("--plant", choices=PLANT_KINDS.view(), default="jsbsim", help="plant of the closed loop")
    b.add_argument("--controller", default="fixed-time-ftc", help="controller (default fixed-time-ftc)")
    b.add_argument("--aircraft", help="the plant's aircraft (default: the scenario's)")
    b.add_argument("--beside", metavar="AIRCRAFT", help="also measure this aircraft, reported beside the first")
    b.add_argument("--duration", type=float, help="shorten the closed-loop run to this many seconds")
    b.add_argument("--uavs", type=int, help="scale the scenario to N UAVs (cycling its initial states)")
    b.add_argument("--graph", choices=("ring", "random"), default="ring", help="graph of the scaled run")
    b.add_argument(
        "--log", choices=LOG_MODES, default="all", help="all topics at their rates; core: state, reference, "
        "command, applied at full rate and the rest at 50 Hz; 50hz: every topic at 50 Hz; none"
    )  # fmt: skip
    b.add_argument(
        "--writer", choices=("process", "inline", "sdk"), default="process",
        help="MCAP writer in a child process (the default, as flightsim run), on the loop's thread, or the "
        "foxglove-sdk package's writer",
    )  # fmt: skip
    b.add_argument("--live", action="store_true", help="also serve the run live (no client, not paced)")
    b.add_argument(
        "--processes", type=int, default=1, metavar="N",
        help="step the UAVs of the logged and unlogged runs in N worker processes (default 1; flightsim.multicore)",
    )  # fmt: skip
    b.add_argument("--steps", type=int, default=0, help="also time N bare FGFDMExec.run() steps alone")
    b.add_argument("--memory", nargs=2, metavar=("S1", "S2"), help="peak RSS of runs of S1 and S2 seconds")
    b.set_defaults(func=cmd_bench)
    return b


def main(argv: list[str] | None = None) -> int:
    """``python -m flightsim.bench``: the same as ``flightsim bench``."""
    ap = argparse.ArgumentParser(prog="python -m flightsim.bench")
    sub = ap.add_subparsers(dest="command", required=True)
    add_parser(sub)
    args = ap.parse_args(["bench", *(argv if argv is not None else sys.argv[1:])])
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
