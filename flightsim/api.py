"""The Python API: what a notebook or a script calls instead of shelling out to ``flightsim`` (the CLI).

Re-exported, lazily, by ``flightsim`` itself (flightsim/__init__.py): ``import flightsim`` stays cheap,
and the first use of ``flightsim.run`` imports this module and what it needs. Every function builds on the
modules the CLI uses (flightsim.scenario, flightsim.sim, flightsim.analysis, flightsim.campaigns,
flightsim.log.reader): the same scenario and seed give the same log through either. Walked through in
docs/api.md (whose code blocks tests/test_api.py runs).

- :func:`load_scenario` (a file, a shipped scenario's name, or a mapping of scenario fields) -> a validated
  :class:`flightsim.scenario.LoadedScenario`;
- :func:`run` -> :class:`Result` (outcome, metrics, the log in memory, the MCAP path when one is written);
- :func:`read_log` -> :class:`flightsim.log.reader.RunLog` (per topic named numpy arrays;
  ``RunLog.frame(topic)`` a pandas DataFrame when pandas is installed);
- :func:`compare` (one scenario under several controllers, ``flightsim compare``) -> :class:`Comparison`;
- :func:`sweep` (a sweep file, ``flightsim sweep``) -> :class:`flightsim.campaigns.runner.SweepResult`.

Units are SI and angles radians, as everywhere inside the package (the metrics are those of
``flightsim report --json``). A keyword these functions do not take raises
:class:`flightsim.errors.KeywordError` naming the accepted ones.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from flightsim import scenario as S
from flightsim.analysis import compare as C
from flightsim.analysis.compare import check_plant, flat_metrics, with_duration
from flightsim.analysis.metrics import metrics_of
from flightsim.campaigns.runner import run_sweep
from flightsim.campaigns.spec import load_sweep
from flightsim.errors import FlightsimError, strict_keywords
from flightsim.log.clock import epoch_ns
from flightsim.log.foxglove import open_log
from flightsim.log.reader import RunLogSink
from flightsim.log.reader import read_log as _read
from flightsim.log.sink import TeeSink
from flightsim.plants import PLANT_KINDS
from flightsim.resources import shipped_dir

if TYPE_CHECKING:
    from flightsim.campaigns.runner import SweepResult
    from flightsim.log.reader import RunLog
    from flightsim.outcome import RunResult
    from flightsim.scenario import LoadedScenario

__all__ = ["Comparison", "Result", "compare", "load_scenario", "read_log", "run", "sweep"]


@strict_keywords
def load_scenario(source: Any, *, limits: bool = True) -> LoadedScenario:
    """A validated scenario from ``source``: a path to a scenario YAML file; the name of a shipped
    scenario (``"paper_task1_penetration"``, a file of the package's ``scenarios/``) when no such file
    exists; a mapping of scenario fields (the YAML's content as Python data; it is kept as YAML text,
    which the log attaches as ``scenario.yaml``); or a ``LoadedScenario``, returned as is. Bad input
    raises :class:`flightsim.errors.ScenarioError` naming the source, the field and what was expected.
    ``limits``: refuse runs beyond flightsim.scenario.MAX_TICKS ticks or MAX_UAVS UAVs (CLI
    ``--no-limits`` turns it off)."""
    if isinstance(source, S.LoadedScenario):
        return source
    if isinstance(source, Mapping):
        import yaml

        data = dict(source)
        text = yaml.safe_dump(data, sort_keys=False)
        sc = S.parse_scenario(data, "<scenario mapping>")
        errs = S.check_limits(sc, "<scenario mapping>") if limits else []
        if errs:
            raise S.ScenarioError("\n".join(errs))
        return S.LoadedScenario(sc, None, text)
    if not isinstance(source, str | Path):
        raise FlightsimError(
            f"load_scenario: expected a scenario file's path, a shipped scenario's name or a mapping of scenario "
            f"fields, got {type(source).__name__}"
        )
    p = Path(source)
    if not p.exists() and p.parent == Path(".") and p.suffix in ("", ".yaml"):
        shipped = shipped_dir("scenarios") / f"{p.stem}.yaml"
        if shipped.is_file():
            p = shipped
        else:
            names = sorted(f.stem for f in shipped_dir("scenarios").glob("*.yaml"))
            raise S.ScenarioError(
                f"{source}: no such scenario file, nor a shipped scenario; shipped: {', '.join(names)}"
            )
    return S.load_scenario(p, limits=limits)


@dataclass(frozen=True)
class Result:
    """One run (:func:`run`): ``outcome`` the end reason's name (``finished``, ``constraint_breached``,
    ... flightsim.outcome.EndReason) and ``ok`` whether it finished; ``message`` the reason in words;
    ``t_end_s`` the sim time it ended at; ``metrics`` what ``flightsim report --json`` gives for the log
    (per UAV and channel, SI units; flightsim.analysis.metrics.metrics_of); ``log`` the run's log in
    memory (a :class:`flightsim.log.reader.RunLog`, the same as reading the MCAP file); ``log_path`` the
    MCAP file written, or None; ``run_result`` the loop's own :class:`flightsim.outcome.RunResult`."""

    outcome: str
    ok: bool
    message: str
    t_end_s: float
    metrics: dict[str, Any] = field(repr=False)
    log: RunLog = field(repr=False)
    log_path: Path | None
    run_result: RunResult = field(repr=False)

    def flat_metrics(self) -> dict[str, dict[str, float | None]]:
        """Per UAV id (a str) the scalar metrics by flat name (``phi.rmse``, ``margins.min``, ...:
        flightsim.analysis.compare, the names of the CI bands)."""
        return flat_metrics(self.metrics)


@strict_keywords
def run(
    scenario: Any,
    *,
    plant: str | None = None,
    controller: str | None = None,
    aircraft: str | None = None,
    duration_s: float | None = None,
    log: str | Path | None = None,
    force: bool = False,
    limits: bool = True,
    processes: int = 1,
) -> Result:
    """Fly ``scenario`` (anything :func:`load_scenario` takes) and return its :class:`Result`.

    ``plant`` (a plant kind of flightsim.plants.PLANT_KINDS: ``"jsbsim"``, ``"analytic"``), ``controller`` (a
    registered name) and ``aircraft`` (the plant's aircraft; the controllers keep
    ``controller.nominal_aircraft``) override the scenario's, as
    ``flightsim run --plant/--controller/--aircraft`` do; ``duration_s`` flies that long instead of the
    scenario's ``duration_s``. ``log``: an MCAP file to write too (the log ``flightsim run -o`` writes,
    with the Foxglove topics), refused when it exists unless ``force``; without it the log is kept in
    memory only (``Result.log``). A run that ends early (a breach, a divergence) returns its Result with
    ``ok`` False; an error in the loop is raised after the log is closed (it still opens). ``processes``:
    step the UAVs in that many processes (``flightsim run --processes``, flightsim.multicore; the same
    log; a script calling it needs the ``if __name__ == "__main__":`` guard)."""
    from flightsim import controllers
    from flightsim.sim import Simulation

    loaded = with_duration(load_scenario(scenario, limits=limits), duration_s)
    sc = loaded.model
    plant = plant or sc.plant
    if plant not in PLANT_KINDS:
        raise FlightsimError(f"run: plant: expected {' or '.join(map(repr, PLANT_KINDS.names()))}, got {plant!r}")
    ctrl = controller or sc.controller.name
    if ctrl not in controllers.available():
        known = ", ".join(controllers.available())
        raise FlightsimError(f"run: controller: unknown controller {ctrl!r}; known: {known}")
    check_plant(loaded, plant)
    if processes < 1:
        raise FlightsimError(f"run: processes: expected a number of processes >= 1, got {processes}")
    mem = RunLogSink(epoch_ns(sc.log.start_time_utc), path=log or f"<{loaded.name}-{plant}-{ctrl}>")
    sink: Any = mem
    mcap = None
    if log is not None:
        out = Path(log)
        if not force and (out.exists() or out.is_symlink()):
            raise FlightsimError(f"run: log: {out} exists; pass force=True to replace it, or choose another path")
        out.parent.mkdir(parents=True, exist_ok=True)
        fox = open_log(out, sc, exists="replace" if force else "keep")
        mcap = fox.inner
        sink = TeeSink(fox, mem)
    try:
        if processes > 1:
            from flightsim.multicore import MulticoreSimulation

            sim = MulticoreSimulation(loaded, processes=processes, plant=plant, controller=ctrl, aircraft=aircraft)
        else:
            sim = Simulation(loaded, plant=plant, controller=ctrl, aircraft=aircraft)
    except BaseException:
        sink.close()
        raise
    res = sim.run(sink=sink)
    got = mem.log()
    return Result(
        outcome=res.reason.value,
        ok=res.ok,
        message=res.message,
        t_end_s=res.t_end,
        metrics=metrics_of(got),
        log=got,
        log_path=None if mcap is None else Path(mcap.path),
        run_result=res,
    )


@strict_keywords
def read_log(path: str | Path, *, topics: Sequence[str] | None = None) -> RunLog:
    """Read a flightsim MCAP log: per topic a :class:`flightsim.log.reader.Topic` of named numpy arrays
    (``log.uav(1).state.phi``, ``log["/uav1/state"]["phi"]``, ``.t`` in s of sim time), the metadata
    (``log.run``, ``log.result``) and the attached scenario; ``log.frame(topic)`` (or
    ``topic.frame()``) is the topic as a pandas DataFrame indexed by ``t`` when pandas is installed.
    ``topics``: read only these (a long run's log is large). A log cut short is read up to its last
    complete chunk (``log.truncated`` says where); a file that is not a flightsim log raises
    :class:`flightsim.log.reader.LogError` naming it."""
    return _read(path, list(topics) if topics is not None else None)


@dataclass(frozen=True)
class Comparison:
    """One scenario under several controllers (:func:`compare`): ``results`` per controller its
    :class:`Result`; ``table`` the metrics table ``flightsim compare`` writes as compare.json (per
    controller and metric, SI; with the scenario, plant, seed, duration and focus UAV);
    ``markdown`` the table as compare.md shows it (angles in deg); ``focus_uav`` the faulty UAV the
    table and the overlay figure are about; ``out_dir`` the folder written (None: nothing written)."""

    results: dict[str, Result] = field(repr=False)
    table: dict[str, Any] = field(repr=False)
    markdown: str = field(repr=False)
    focus_uav: int
    out_dir: Path | None


@strict_keywords
def compare(
    scenario: Any,
    *,
    controllers: Sequence[str] | None = None,
    plant: str | None = None,
    aircraft: str | None = None,
    duration_s: float | None = None,
    baseline_rate_fraction: float | Sequence[float] | str | None = None,
    out_dir: str | Path | None = None,
    logs: bool = True,
    on_run: Callable[[str], None] | None = None,
) -> Comparison:
    """``scenario`` flown once per controller of ``controllers`` (names, or one comma-separated string;
    default: every registered one), the same seed and faults: ``flightsim compare``'s table and, with
    ``out_dir``, its files there (compare.md, compare.json, fig5_attitude.png and, unless ``logs`` is
    False, a log per controller, replacing those of an earlier comparison). ``baseline_rate_fraction``:
    None (each controller's own rate-command cap), ``"compared"`` (the scenario controller's fractions),
    one number for every axis, or (s_p, s_q, s_r) (``flightsim compare --baseline-rate-fraction``). ``on_run(name)`` is
    called before each controller flies (the CLI's progress lines)."""
    from flightsim import controllers as registry

    loaded = C.with_duration(load_scenario(scenario), duration_s)
    sc = loaded.model
    plant = plant or sc.plant
    if isinstance(controllers, str):  # "a,b" as on the command line
        controllers = [n.strip() for n in controllers.split(",") if n.strip()]
    names = C.check_controllers(list(controllers) if controllers is not None else registry.available())
    C.check_plant(loaded, plant)
    if baseline_rate_fraction is None or isinstance(baseline_rate_fraction, tuple | list):
        fraction = None if baseline_rate_fraction is None else tuple(float(x) for x in baseline_rate_fraction)
    elif baseline_rate_fraction == "compared":
        fraction = C.compared_rate_fraction(loaded)
    elif isinstance(baseline_rate_fraction, int | float):
        fraction = (float(baseline_rate_fraction),) * 3
    else:
        raise FlightsimError(
            f"compare: baseline_rate_fraction: expected None, 'compared', a number in (0, 1] or three, "
            f"got {baseline_rate_fraction!r}"
        )
    if fraction is not None and len(fraction) != 3:
        raise FlightsimError(f"compare: baseline_rate_fraction: expected 3 fractions (p, q, r), got {len(fraction)}")
    loaded = C.with_rate_fraction(loaded, names, fraction)
    out = Path(out_dir) if out_dir is not None else None
    results: dict[str, Result] = {}
    for n in names:
        if on_run is not None:
            on_run(n)
        log_path = None if out is None or not logs else out / f"{loaded.name}-{plant}-{n}.mcap"
        results[n] = run(loaded, plant=plant, controller=n, aircraft=aircraft, log=log_path, force=True)
    uav = C.faulty_uav(sc)
    table = C.controller_table({n: (r.run_result, r.metrics) for n, r in results.items()})
    table.update(scenario=str(loaded.path or loaded.name), plant=plant, seed=sc.seed, duration_s=sc.duration_s,
                 focus_uav=uav, baseline_rate_fraction=fraction)  # fmt: skip
    md = C.format_controller_table(
        table, f"Controllers on {loaded.name} ({plant}, seed {sc.seed}, {sc.duration_s:g} s)", uav
    )
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        (out / "compare.md").write_text(md + "\n")
        C.write_json(out / "compare.json", table)
        title = f"{loaded.name} on {plant}: {', '.join(names)}: UAV {uav} attitude"
        C.plot_controller_overlay({n: r.log for n, r in results.items()}, uav, out / "fig5_attitude.png", title)
    return Comparison(results, table, md, uav, out)


@strict_keywords
def sweep(
    sweep_file: str | Path,
    out_dir: str | Path,
    *,
    engine: str = "local",
    workers: int | None = None,
    address: str | None = None,
    progress: bool = False,
) -> SweepResult:
    """Fly the sweep file ``sweep_file`` (docs/campaigns.md; a shipped sweep's name when no such file
    exists) into ``out_dir`` as ``flightsim sweep`` does: results.csv/.json/.jsonl there, resumed when
    the folder holds runs of the same sweep. ``engine`` ``"local"`` (a process pool of ``workers``,
    default every core) or ``"ray"`` (``address``: a cluster to join). Returns the
    :class:`flightsim.campaigns.runner.SweepResult` (``rows``: one dict per run, the table's columns)."""

    p = Path(sweep_file)
    if not p.exists() and p.parent == Path(".") and p.suffix in ("", ".yaml"):
        if (shipped_dir("sweeps") / f"{p.stem}.yaml").is_file():
            p = shipped_dir("sweeps") / f"{p.stem}.yaml"
    if workers is not None and workers < 1:
        raise FlightsimError(f"sweep: workers: expected at least 1, got {workers}")
    return run_sweep(load_sweep(p), out_dir, engine=engine, workers=workers, address=address, progress=progress)
