"""Command line: ``flightsim run``, ``validate``, ``bench``, ``report``, ``plot``, ``compare``, ``compare-plants``,
``sweep``, ``sweep-plot``.

Every error ends with a non-zero exit and a one-line reason (several lines only when a scenario
has several problems, one per problem).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from flightsim.errors import FlightsimError


def _default_log_path(scenario: Path, name: str, plant: str, controller: str) -> Path:
    return Path("logs") / f"{name}-{plant}-{controller}.mcap"


def cmd_validate(args: argparse.Namespace) -> int:
    from flightsim.scenario import load_scenario

    bad = 0
    for p in args.scenarios:
        try:
            sc = load_scenario(p)
        except FlightsimError as e:
            print(str(e), file=sys.stderr)
            bad += 1
        else:
            m = sc.model
            print(f"{p}: ok ({len(m.uavs)} UAVs, {m.duration_s} s, plant {m.plant}, controller {m.controller.name})")
    return 1 if bad else 0


def cmd_run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from flightsim.log.foxglove import open_log
    from flightsim.scenario import load_scenario
    from flightsim.sim import EndReason, Simulation

    loaded = load_scenario(args.scenario)
    sc = loaded.model
    plant = args.plant or sc.plant
    ctrl = args.controller or sc.controller.name
    import controllers

    if plant == "analytic" and sc.environment.turbulence.model != "none":
        raise FlightsimError(
            f"{args.scenario}: environment.turbulence.model: {sc.environment.turbulence.model} needs plant jsbsim "
            "(the analytic plant has no turbulence model); use --plant jsbsim or turbulence.model: none"
        )
    if ctrl not in controllers.available():
        raise FlightsimError(f"--controller: unknown controller {ctrl!r}; known: {', '.join(controllers.available())}")
    out = Path(args.output) if args.output else _default_log_path(Path(args.scenario), loaded.name, plant, ctrl)
    sink = open_log(out, sc)
    try:
        sim = Simulation(loaded, sink, plant=plant, controller=ctrl)
    except BaseException:
        sink.close()
        raise
    bar = tqdm(total=sim.ticks, unit="tick", delay=1.0, disable=args.quiet or None, file=sys.stderr, leave=False)
    last = [0]

    def progress(k: int) -> None:
        bar.update(k - last[0])
        last[0] = k

    try:
        res = sim.run(progress=progress)
    finally:
        bar.close()
    law = ""
    if sim.law_info is not None:  # which law flew, and the additions in force
        name, adds = sim.law_info
        law = f" ({name} law{': ' + ', '.join(adds) if adds else ''})"
    line = f"{loaded.name}: {ctrl}{law}: {res.reason.value}: {res.message}; log {out}"
    print(line if res.ok else line, file=sys.stdout if res.ok else sys.stderr)
    if res.reason is EndReason.INTERRUPTED:
        return 130
    return 0 if res.ok else 2


#: Short topic names ``flightsim report`` needs (per UAV).
REPORT_TOPICS = ("state", "reference", "command", "margins", "controller")


def _read(path: str, names: tuple[str, ...] | None = None):
    """Read a log for analysis (only the per-UAV topics ``names`` when given)."""
    from flightsim.log.reader import log_topics, read_log

    p = Path(path)
    if not p.is_file():
        raise FlightsimError(f"{p}: no such log file")
    topics = None
    if names is not None:
        topics = [t for t in log_topics(p) if t.startswith("/uav") and t.rsplit("/", 1)[-1] in names]
    try:
        return read_log(p, topics)
    except Exception as e:  # a truncated or foreign file: one line naming it
        raise FlightsimError(f"{p}: not a readable flightsim MCAP log ({type(e).__name__}: {e})") from None


def cmd_report(args: argparse.Namespace) -> int:
    import json

    from flightsim.analysis.metrics import metrics_of
    from flightsim.analysis.report import format_report

    m = metrics_of(_read(args.log, REPORT_TOPICS))
    print(json.dumps(m, indent=2, allow_nan=False) if args.json else format_report(m))
    return 0


def cmd_plot(args: argparse.Namespace) -> int:
    from flightsim.analysis.plots import plot_log

    out = (
        Path(args.output) if args.output else Path(args.log).with_suffix("").parent / (Path(args.log).stem + "-figures")
    )
    for f in plot_log(_read(args.log), out):
        print(f)
    return 0


def _load(path: str, duration: float | None):
    from flightsim.analysis.compare import with_duration
    from flightsim.scenario import load_scenario

    return with_duration(load_scenario(path), duration)


def _say(args: argparse.Namespace, label: str) -> None:
    if not args.quiet:
        print(label, file=sys.stderr, flush=True)


def cmd_compare(args: argparse.Namespace) -> int:
    import controllers
    from flightsim.analysis import compare as C

    loaded = _load(args.scenario, args.duration)
    sc = loaded.model
    plant = args.plant or sc.plant
    names = C.check_controllers(
        [n.strip() for n in args.controllers.split(",") if n.strip()] if args.controllers else controllers.available()
    )
    C.check_plant(loaded, plant)
    out = Path(args.output) if args.output else Path("logs") / f"compare-{loaded.name}-{plant}"
    out.mkdir(parents=True, exist_ok=True)
    runs, logs = {}, {}
    for n in names:
        _say(args, f"{loaded.name}: flying {n} on {plant} ...")
        log_path = None if args.no_logs else out / f"{loaded.name}-{plant}-{n}.mcap"
        res, log = C.fly(loaded, plant, n, log_path)
        runs[n], logs[n] = (res, C.metrics_of(log)), log
    uav = C.faulty_uav(sc)
    title = f"{loaded.name} on {plant}: {', '.join(names)}"
    table = C.controller_table(runs)
    table.update(scenario=str(args.scenario), plant=plant, seed=sc.seed, duration_s=sc.duration_s, focus_uav=uav)
    md = C.format_controller_table(
        table, f"Controllers on {loaded.name} ({plant}, seed {sc.seed}, {sc.duration_s:g} s)", uav
    )
    (out / "compare.md").write_text(md + "\n")
    C.write_json(out / "compare.json", table)
    fig = C.plot_controller_overlay(logs, uav, out / "fig5_attitude.png", f"{title}: UAV {uav} attitude")
    print(md)
    print(f"wrote {out / 'compare.md'}, {out / 'compare.json'}, {fig}")
    ended = [f"{n}: {r.reason.value}" for n, (r, _) in runs.items() if not r.ok]
    if ended:
        print("runs that ended early: " + "; ".join(ended), file=sys.stderr)
    return 2 if ended else 0


def cmd_compare_plants(args: argparse.Namespace) -> int:
    from flightsim.analysis import bands as B
    from flightsim.analysis import compare as C

    loaded = _load(args.scenario, args.duration)
    sc = loaded.model
    ctrl = C.check_controllers([args.controller or sc.controller.name])[0]
    C.check_plant(loaded, "analytic")
    out = Path(args.output) if args.output else Path("logs") / f"compare-plants-{loaded.name}-{ctrl}"
    out.mkdir(parents=True, exist_ok=True)
    results, logs, ms = {}, {}, {}
    for plant in ("jsbsim", "analytic"):
        _say(args, f"{loaded.name}: flying {ctrl} on {plant} ...")
        log_path = None if args.no_logs else out / f"{loaded.name}-{plant}-{ctrl}.mcap"
        results[plant], logs[plant] = C.fly(loaded, plant, ctrl, log_path)
        ms[plant] = C.metrics_of(logs[plant])
    diff = C.plant_differences(ms["jsbsim"], ms["analytic"])
    md = C.format_plant_differences(
        diff, f"JSBSim against the analytic plant: {loaded.name}, {ctrl} (seed {sc.seed}, {sc.duration_s:g} s)", results
    )
    bands = B.load_bands(args.bands) if args.bands else B.load_bands()
    verdict = None
    if loaded.name in bands["tasks"] and args.duration is None and ctrl == bands["tasks"][loaded.name]["controller"]:
        verdict = B.check(bands, loaded.name, ms["jsbsim"], ms["analytic"], results)
        md += "\n" + B.format_check(verdict) + "\n"
    (out / "compare-plants.md").write_text(md + "\n")
    C.write_json(
        out / "compare-plants.json",
        {"scenario": str(args.scenario), "controller": ctrl, "seed": sc.seed, "duration_s": sc.duration_s,
         "results": {p: {"reason": r.reason.value, "message": r.message} for p, r in results.items()},
         "differences": diff, "metrics": ms, "bands": verdict},
    )  # fmt: skip
    figs = C.plot_plant_overlay(logs, out, f"{loaded.name}, {ctrl}: JSBSim (solid) and analytic (dashed)")
    print(md)
    print(f"wrote {out / 'compare-plants.md'}, {out / 'compare-plants.json'}, " + ", ".join(map(str, figs)))
    ended = [f"{p}: {r.reason.value}" for p, r in results.items() if not r.ok]
    if ended:
        print("runs that ended early: " + "; ".join(ended), file=sys.stderr)
    return 2 if ended else 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from collections import Counter

    from flightsim.campaigns.runner import CSV, run_sweep
    from flightsim.campaigns.spec import load_sweep

    ls = load_sweep(args.sweep)
    if args.workers is not None and args.workers < 1:
        raise FlightsimError(f"--workers: expected at least 1, got {args.workers}")
    if args.address and args.engine != "ray":
        raise FlightsimError("--address: only with --engine ray")
    out = Path(args.output) if args.output else Path("logs") / "sweeps" / ls.name
    if args.dry_run:
        from flightsim.campaigns.spec import expand

        specs = expand(ls)
        print(f"{args.sweep}: ok ({len(specs)} runs, every scenario valid; base {ls.base_path}; results to {out})")
        return 0
    res = run_sweep(ls, out, engine=args.engine, workers=args.workers, address=args.address, progress=not args.quiet)
    reasons = Counter(r["reason"] if r["reason"] != "finished" or r.get("ok") else "breached" for r in res.rows)
    summary = ", ".join(f"{n} {k}" for k, n in sorted(reasons.items()))
    print(
        f"{ls.name}: {len(res.rows)} runs ({res.flown} flown now, {res.skipped} already done), "
        f"{len(res.rows) - res.failed} ok; {summary}; {res.wall_s:.1f} s; results {out / CSV}"
    )
    return 0


def cmd_sweep_plot(args: argparse.Namespace) -> int:
    from flightsim.campaigns.plots import plot_results

    figs = plot_results(args.results, args.output)
    if not figs:
        print(f"{args.results}: nothing to plot (no initial errors beyond the band, no faults)", file=sys.stderr)
    for f in figs:
        print(f)
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="flightsim", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="fly a scenario and write an MCAP log")
    r.add_argument("scenario", help="scenario YAML file")
    r.add_argument("--plant", choices=("jsbsim", "analytic"), help="override the scenario's plant")
    r.add_argument("--controller", help="override the scenario's controller (a registered name)")
    r.add_argument("-o", "--output", help="log file (default logs/<scenario>-<plant>-<controller>.mcap)")
    r.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    r.set_defaults(func=cmd_run)
    v = sub.add_parser("validate", help="check scenario files without flying them")
    v.add_argument("scenarios", nargs="+")
    v.set_defaults(func=cmd_validate)
    rp = sub.add_parser("report", help="metrics of a log per UAV and channel")
    rp.add_argument("log", help="MCAP log of flightsim run")
    rp.add_argument("--json", action="store_true", help="print JSON (SI units) instead of tables")
    rp.set_defaults(func=cmd_report)
    pl = sub.add_parser("plot", help="PNG figures of a log (paper style)")
    pl.add_argument("log", help="MCAP log of flightsim run")
    pl.add_argument("-o", "--output", help="output folder (default <log stem>-figures beside the log)")
    pl.set_defaults(func=cmd_plot)
    cp = sub.add_parser("compare", help="one scenario under several controllers: metrics table and Fig. 5 overlays")
    cp.add_argument("scenario", help="scenario YAML file")
    cp.add_argument("--controllers", help="comma-separated registered names (default: every registered controller)")
    cp.add_argument("--plant", choices=("jsbsim", "analytic"), help="override the scenario's plant")
    cp.add_argument("--duration", type=float, metavar="S", help="fly S seconds instead of the scenario's duration")
    cp.add_argument("-o", "--output", help="output folder (default logs/compare-<scenario>-<plant>)")
    cp.add_argument("--no-logs", action="store_true", help="do not write an MCAP log per run")
    cp.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    cp.set_defaults(func=cmd_compare)
    cq = sub.add_parser("compare-plants", help="one scenario on JSBSim and on the analytic plant: metric differences")
    cq.add_argument("scenario", help="scenario YAML file")
    cq.add_argument("--controller", help="a registered name (default: the scenario's controller)")
    cq.add_argument("--duration", type=float, metavar="S", help="fly S seconds instead of the scenario's duration")
    cq.add_argument("-o", "--output", help="output folder (default logs/compare-plants-<scenario>-<controller>)")
    cq.add_argument("--bands", help="bands file (default: flightsim/data/bands.yaml, checked for the tasks it names)")
    cq.add_argument("--no-logs", action="store_true", help="do not write an MCAP log per run")
    cq.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    cq.set_defaults(func=cmd_compare_plants)
    sw = sub.add_parser("sweep", help="fly a sweep (grid or Monte Carlo) of a scenario")
    sw.add_argument("sweep", help="sweep YAML file (docs/campaigns.md)")
    sw.add_argument("--engine", choices=("local", "ray"), default="local", help="process pool (default) or Ray")
    sw.add_argument("--workers", type=int, help="parallel runs (default: all cores; with Ray, the local Ray's CPUs)")
    sw.add_argument("--address", help="Ray cluster to join (with --engine ray; default: start Ray locally)")
    sw.add_argument("-o", "--output", help="results folder (default logs/sweeps/<sweep name>); reused: resumes")
    sw.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    sw.add_argument("--dry-run", action="store_true", help="validate the sweep and every run's scenario, fly nothing")
    sw.set_defaults(func=cmd_sweep)
    sp = sub.add_parser("sweep-plot", help="figures of sweep results")
    sp.add_argument("results", help="a sweep's results folder (or its results.json, .jsonl or .csv)")
    sp.add_argument("-o", "--output", help="output folder (default figures/ beside the results)")
    sp.set_defaults(func=cmd_sweep_plot)
    from flightsim.bench import add_parser as add_bench

    add_bench(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except FlightsimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # a one-line reason, not a traceback
        print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
