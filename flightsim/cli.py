"""Command line: ``flightsim run``, ``validate``, ``bench``, ``report``, ``plot``, ``compare``, ``compare-plants``,
``sweep``, ``sweep-plot``, ``layout``, ``identify``, ``benchmark``.

Every error ends with a non-zero exit and a one-line reason (several lines only when a scenario
has several problems, one per problem). Exit codes: 0 done (a run that finished), 1 bad input or an
error (usage errors too), 2 a run that ended early, 130 Ctrl-C, 143 SIGTERM (handled as Ctrl-C is: a run
stops at the next tick and closes its log).
"""

from __future__ import annotations

import argparse
import math
import signal
import sys
import threading
from pathlib import Path

from flightsim._version import __version__
from flightsim.airframe import aircraft_dir, load_airframe
from flightsim.errors import AircraftError, FlightsimError
from flightsim.log import files
from flightsim.physical_checks import check_airframe, failure_message
from flightsim.plants import PLANT_KINDS, plant_kind

DESCRIPTION = (
    "Fly teams of fixed-wing UAVs under distributed fault-tolerant control (JSBSim or the analytic 6-DOF "
    "plant), write each run as an MCAP log, and analyse the logs. Start with: flightsim run "
    "scenarios/paper_task1_penetration.yaml, then flightsim report LOG and flightsim plot LOG."
)
#: ``--plant``'s choices: the plant-kind table's names, read when the option is parsed or the help printed.
PLANT_NAMES = PLANT_KINDS.view()
#: Seconds of set-up after which ``flightsim run`` says what it is waiting for.
SETUP_NOTICE_S = 3.0


def _default_log_path(scenario: Path, name: str, plant: str, controller: str) -> Path:
    return Path("logs") / f"{name}-{plant}-{controller}.mcap"


def cmd_validate(args: argparse.Namespace) -> int:
    from flightsim.scenario import load_scenario

    bad = 0
    for p in args.scenarios:
        try:
            sc = load_scenario(p, limits=not args.no_limits)
        except FlightsimError as e:
            print(str(e), file=sys.stderr)
            bad += 1
        else:
            m = sc.model
            print(f"{p}: ok ({len(m.uavs)} UAVs, {m.duration_s} s, plant {m.plant}, controller {m.controller.name})")
    return 1 if bad else 0


def _setup_notice() -> threading.Timer:
    """A timer (not started: the caller starts it, inside its Ctrl-C handling) that, unless cancelled within
    :data:`SETUP_NOTICE_S`, says why the set-up takes long (numba compiles the kernels on a first run
    and caches them)."""

    def say() -> None:
        print(
            "setting up: loading the aircraft and trimming; where numba's cache is empty (an editable install, or "
            "a wheel built on another machine) numba also compiles the controller and reference kernels (about 20 s "
            "on 2 cores; cached for later runs)",
            file=sys.stderr,
            flush=True,
        )

    timer = threading.Timer(SETUP_NOTICE_S, say)
    timer.daemon = True
    return timer


def _log_target(args: argparse.Namespace, default: Path) -> tuple[Path, str]:
    """The log path and what to do with a file already there (flightsim.log.files.EXISTS): ``-o``
    onto an existing file is refused unless ``--force``; the default path keeps earlier logs."""
    if not args.output:
        return default, "rotate"
    out = Path(args.output)
    if args.force:
        return out, "replace"
    if out.exists() or out.is_symlink():
        raise FlightsimError(f"-o {out}: the file exists; pass --force to replace it, or choose another path")
    return out, "keep"


def _check_aircraft_option(args: argparse.Namespace) -> None:
    """``--aircraft NAME``: an aircraft folder with an airframe.yaml, else one line naming the option."""
    if getattr(args, "aircraft", None):
        try:
            aircraft_dir(args.aircraft)
        except AircraftError as e:
            raise FlightsimError(f"--aircraft: {e}") from None


def _physical_gate(args: argparse.Namespace, flown: dict[str, str]) -> str:
    """The physical checks (flightsim.physical_checks) of each aircraft a run flies (``flown``: where
    the name came from -> aircraft name): one error naming every failed check, its coefficients and
    values, unless ``--allow-unphysical``; then the text the run's ``run`` metadata records
    (``allow_unphysical``), empty when every check passes."""
    notes, seen = [], set()
    for where, name in flown.items():
        if name in seen:
            continue
        seen.add(name)
        af = load_airframe(name)
        msg = failure_message(af, check_airframe(af))
        if msg and not args.allow_unphysical:
            raise FlightsimError(f"{where} {name}: {msg}; pass --allow-unphysical to fly it anyway")
        if msg:
            notes.append(f"{name}: {msg}")
    for n in notes:
        print(f"warning: --allow-unphysical: {n}", file=sys.stderr)
    return "; ".join(notes)


def cmd_run(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from flightsim.log.foxglove import open_log
    from flightsim.log.mcap_sink import WriterError
    from flightsim.scenario import load_scenario, turbulent_plants
    from flightsim.sim import EndReason, Simulation

    _check_aircraft_option(args)
    if args.processes < 1:
        raise FlightsimError(f"--processes: expected a number of processes >= 1, got {args.processes}")
    loaded = load_scenario(args.scenario, limits=not args.no_limits)
    sc = loaded.model
    plant = args.plant or sc.plant
    ctrl = args.controller or sc.controller.name
    from flightsim import controllers

    if not plant_kind(plant).turbulence and sc.environment.turbulence.model != "none":
        turbulent = turbulent_plants()
        raise FlightsimError(
            f"{args.scenario}: environment.turbulence.model: {sc.environment.turbulence.model} needs plant {turbulent} "
            f"(the {plant} plant has no turbulence model); use --plant {turbulent} or turbulence.model: none"
        )
    if ctrl not in controllers.available():
        raise FlightsimError(f"--controller: unknown controller {ctrl!r}; known: {', '.join(controllers.available())}")
    where = "--aircraft" if args.aircraft else f"{args.scenario}: aircraft:"
    unphysical = _physical_gate(args, {where: args.aircraft or sc.aircraft})
    out, exists = _log_target(args, _default_log_path(Path(args.scenario), loaded.name, plant, ctrl))
    notice = _setup_notice()
    try:  # the set-up (aircraft, trim, kernels) before any log exists: Ctrl-C here leaves none
        if not args.quiet:
            notice.start()
        if args.processes > 1:
            from flightsim.multicore import MulticoreSimulation

            sim = MulticoreSimulation(
                loaded, processes=args.processes, plant=plant, controller=ctrl, aircraft=args.aircraft
            )
        else:
            sim = Simulation(loaded, plant=plant, controller=ctrl, aircraft=args.aircraft)
    except BaseException as e:
        notice.cancel()
        if not isinstance(e, KeyboardInterrupt):
            raise
        how = "terminated (SIGTERM)" if _terminated[0] else "interrupted"
        print(f"{loaded.name}: {how} during set-up, before the first tick; no log written", file=sys.stderr)
        return _interrupted_code()
    sim.parts.unphysical = unphysical
    if sim.parts.plant_note:
        print(f"note: {sim.parts.plant_note}", file=sys.stderr)
    for note in sim.parts.start_notes:
        print(f"note: {note}", file=sys.stderr)
    try:
        live, realtime = _live_server(args, loaded.name)
        try:
            sink = open_log(out, sc, live=live, realtime=realtime, exists=exists)
        except BaseException:
            if live is not None:  # (stop is idempotent: open_log may have stopped it)
                live.stop()
            raise
    except BaseException:
        notice.cancel()
        raise
    if live is not None:  # also with -q: the address is what the user needs
        print(
            f"{loaded.name}: live at {live.url} (Foxglove: Open connection -> Foxglove WebSocket; layout: "
            f"flightsim layout --uavs {len(sc.uavs)}), {realtime:g}x real time",
            file=sys.stderr,
            flush=True,
        )
    mcap = sink.inner if live is None else sink.inner.inner  # the McapSink (under the live tee with --live)
    bar = tqdm(total=sim.ticks, unit="tick", delay=1.0, disable=args.quiet or None, file=sys.stderr, leave=False)
    last = [0]

    def progress(k: int) -> None:
        notice.cancel()
        bar.update(k - last[0])
        last[0] = k

    try:
        res = sim.run(progress=progress, sink=sink)
    except WriterError as e:  # the log is closed and its readable part in place: say where
        raise FlightsimError(f"{e}; log {mcap.path}" if mcap.placed and mcap.path.is_file() else str(e)) from None
    finally:
        notice.cancel()
        bar.close()
    where = f"log {mcap.path}"
    if mcap.path != out:
        where += f" ({out} was written by another run meanwhile)"
    elif mcap.previous is not None:
        where += f" (the earlier log there is now {mcap.previous})"
    law = ""
    if sim.parts.law_info is not None:  # which law flew, and the additions in force
        name, adds = sim.parts.law_info
        law = f" ({name} law{': ' + ', '.join(adds) if adds else ''})"
    line = f"{loaded.name}: {ctrl}{law}: {res.reason.value}: {res.message}; {where}"
    print(line, file=sys.stdout if res.ok else sys.stderr)
    if res.reason is EndReason.INTERRUPTED:
        return _interrupted_code()
    return 0 if res.ok else 2


def _live_server(args: argparse.Namespace, name: str):
    """``flightsim run --live``: the started server (flightsim.log.live.LiveServer; its notices,
    ``--wait-for-client``, on stderr after the run's ``name``) and the pacing factor (1 unless
    --realtime says otherwise), or (None, 0) without --live."""
    if not args.live:
        given = [
            o
            for o, v in (
                ("--host", args.host),
                ("--port", args.port),
                ("--realtime", args.realtime),
                ("--wait-for-client", args.wait_for_client),
            )
            if v is not None
        ]
        if given:
            raise FlightsimError(f"{', '.join(given)}: only with --live")
        return None, 0.0
    from flightsim.log.live import DEFAULT_HOST, DEFAULT_PORT, LiveServer

    realtime = 1.0 if args.realtime is None else args.realtime
    if not (realtime >= 0.0 and realtime != float("inf")):
        raise FlightsimError(f"--realtime: expected a factor >= 0 (0: as fast as possible), got {realtime:g}")
    port = DEFAULT_PORT if args.port is None else args.port

    def notify(line: str) -> None:
        print(f"{name}: {line}", file=sys.stderr, flush=True)

    return LiveServer(args.host or DEFAULT_HOST, port, wait_for_client=args.wait_for_client, notify=notify), realtime


def cmd_layout(args: argparse.Namespace) -> int:
    from flightsim.log.foxglove import layout_json

    n = 3 if args.uavs is None else args.uavs
    if args.scenario:
        from flightsim.scenario import load_scenario

        if args.uavs is not None:
            raise FlightsimError("--uavs: give a number of UAVs or a scenario file, not both")
        n = len(load_scenario(args.scenario).model.uavs)
    if n < 1:
        raise FlightsimError(f"--uavs: expected a number of UAVs >= 1 (or a scenario file), got {n}")
    if not 1 <= args.follow <= n:
        raise FlightsimError(f"--follow: expected a UAV from 1 to {n}, got {args.follow}")
    text = layout_json(n, args.follow, args.app)
    if args.output in (None, "-"):
        sys.stdout.write(text)
        return 0
    out = Path(args.output)
    if not args.force and (out.exists() or out.is_symlink()):
        raise FlightsimError(f"-o {out}: the file exists; pass --force to replace it, or choose another path")
    write_text_whole(out, text)
    print(out)
    return 0


def write_text_whole(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file beside it, renamed into place once whole:
    a failed or short write (a full disk) leaves the earlier file, or none, never a cut one; the error
    names the path and the reason."""
    import os

    try:
        tmp, fd = files.open_temp(path)
    except OSError as e:
        raise FlightsimError(f"{path}: cannot write: {e.strerror or e}") from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(text.encode())
        os.replace(tmp, path)
    except OSError as e:
        tmp.unlink(missing_ok=True)
        raise FlightsimError(f"{path}: cannot write: {e.strerror or e} (errno {e.errno}); nothing written") from None
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


#: Short topic names ``flightsim report`` needs (per UAV).
REPORT_TOPICS = ("state", "reference", "command", "margins", "controller")


def _read(path: str, names: tuple[str, ...] | None = None):
    """Read a log for analysis (only the per-UAV topics ``names`` when given). A log cut short is
    read up to its last complete chunk, with a line on stderr saying so; a log without the state of
    any UAV (e.g. a run stopped before its first tick) is an error."""
    from flightsim.log.reader import log_topics, read_log

    p = Path(path)
    if not p.is_file():
        raise FlightsimError(f"{p}: no such log file")
    topics = None
    if names is not None:
        known = log_topics(p)
        if known is not None:
            topics = [t for t in known if t.startswith("/uav") and t.rsplit("/", 1)[-1] in names]
    try:
        log = read_log(p, topics)
    except FlightsimError:
        raise
    except Exception as e:  # a damaged or foreign file: one line naming it
        raise FlightsimError(f"{p}: not a readable flightsim MCAP log ({type(e).__name__}: {e})") from None
    if log.truncated:
        print(f"warning: {log.truncated}; the rest of this output is about that part", file=sys.stderr)
    if not log.uav_ids():
        why = log.result.get("message") or "no result recorded"
        raise FlightsimError(f"{p}: no UAV state messages in the log ({why}); nothing to analyse")
    return log


def cmd_report(args: argparse.Namespace) -> int:
    import json

    from flightsim.analysis.metrics import metrics_of
    from flightsim.analysis.report import format_report

    log = _read(args.log, REPORT_TOPICS)
    m = metrics_of(log)
    if log.truncated:
        m["log_truncated"] = log.truncated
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


def _baseline_fraction(args: argparse.Namespace, loaded) -> tuple[float, float, float] | None:
    """``--baseline-rate-fraction``: None (the baselines' own cap), the compared law's fractions per
    body axis (``compared``) or one number for every axis, as (s_p, s_q, s_r)."""
    from flightsim.analysis import compare as C

    v = args.baseline_rate_fraction
    if v is None:
        return None
    if v == "compared":
        return C.compared_rate_fraction(loaded)
    try:
        return (float(v),) * 3
    except ValueError:
        msg = f"--baseline-rate-fraction: expected a number in (0, 1] or 'compared', got {v!r}"
        raise FlightsimError(msg) from None


def cmd_compare(args: argparse.Namespace) -> int:
    from flightsim import api

    _check_aircraft_option(args)
    loaded = _load(args.scenario, args.duration)
    names = [n.strip() for n in args.controllers.split(",") if n.strip()] if args.controllers else None
    plant = args.plant or loaded.model.plant
    out = Path(args.output) if args.output else Path("logs") / f"compare-{loaded.name}-{plant}"
    fraction = _baseline_fraction(args, loaded)
    cmp = api.compare(
        loaded, controllers=names, plant=plant, aircraft=args.aircraft, baseline_rate_fraction=fraction, out_dir=out,
        logs=not args.no_logs, on_run=lambda n: _say(args, f"{loaded.name}: flying {n} on {plant} ..."),
    )  # fmt: skip
    print(cmp.markdown)
    print(f"wrote {out / 'compare.md'}, {out / 'compare.json'}, {out / 'fig5_attitude.png'}")
    ended = [f"{n}: {r.outcome}" for n, r in cmp.results.items() if not r.ok]
    if ended:
        print("runs that ended early: " + "; ".join(ended), file=sys.stderr)
    return 2 if ended else 0


def cmd_compare_plants(args: argparse.Namespace) -> int:
    from flightsim.analysis import bands as B
    from flightsim.analysis import compare as C

    _check_aircraft_option(args)
    loaded = _load(args.scenario, args.duration)
    sc = loaded.model
    ctrl = C.check_controllers([args.controller or sc.controller.name])[0]
    C.check_plant(loaded, "analytic")
    # JSBSim flies the scenario's aircraft (or --aircraft), the analytic plant the controllers' nominal
    # model: the difference is the plant's Delta F, Delta M of (2)-(5) plus the plants' own differences
    nominal = sc.controller.nominal_aircraft or sc.aircraft
    flown = {"jsbsim": args.aircraft or sc.aircraft, "analytic": nominal}
    where = "--aircraft" if args.aircraft else f"{args.scenario}: aircraft:"
    unphysical = _physical_gate(args, {where: flown["jsbsim"], f"{args.scenario}: nominal aircraft": nominal})
    out = Path(args.output) if args.output else Path("logs") / f"compare-plants-{loaded.name}-{ctrl}"
    out.mkdir(parents=True, exist_ok=True)
    results, logs, ms = {}, {}, {}
    for plant in ("jsbsim", "analytic"):
        _say(args, f"{loaded.name}: flying {ctrl} on {plant} ({flown[plant]}) ...")
        log_path = None if args.no_logs else out / f"{loaded.name}-{plant}-{ctrl}.mcap"
        results[plant], logs[plant] = C.fly(loaded, plant, ctrl, log_path, aircraft=flown[plant], unphysical=unphysical)
        ms[plant] = C.metrics_of(logs[plant])
    diff = C.plant_differences(ms["jsbsim"], ms["analytic"])
    md = C.format_plant_differences(
        diff, f"JSBSim against the analytic plant: {loaded.name}, {ctrl} (seed {sc.seed}, {sc.duration_s:g} s)", results
    )
    bands = B.load_bands(args.bands) if args.bands else B.load_bands()
    verdict = None
    # the same-model entry (the consistency of the two plants) or one for JSBSim's other aircraft
    entry = B.entry_for(bands, loaded.name, flown["jsbsim"], flown["analytic"], ctrl)
    if entry is not None and args.duration is None:
        verdict = B.check(bands, entry, ms["jsbsim"], ms["analytic"], results)
        md += "\n" + B.format_check(verdict) + "\n"
    (out / "compare-plants.md").write_text(md + "\n")
    C.write_json(
        out / "compare-plants.json",
        {"scenario": str(args.scenario), "controller": ctrl, "seed": sc.seed, "duration_s": sc.duration_s,
         "aircraft": flown,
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

    from flightsim.campaigns.runner import CSV, check_folder, run_sweep
    from flightsim.campaigns.spec import check_runs, check_size, load_sweep

    ls = load_sweep(args.sweep)
    if args.workers is not None and args.workers < 1:
        raise FlightsimError(f"--workers: expected at least 1, got {args.workers}")
    if args.address and args.engine != "ray":
        raise FlightsimError("--address: only with --engine ray")
    out = Path(args.output) if args.output else Path("logs") / "sweeps" / ls.name
    n = check_size(ls, limits=not args.no_limits)  # the size first, before any run is generated
    if not args.quiet or args.dry_run:
        print(f"{args.sweep}: {n} runs; validating their scenarios ...", file=sys.stderr, flush=True)
    if args.dry_run:
        check_folder(ls, out)
        check_runs(ls)
        print(f"{args.sweep}: ok ({n} runs, every scenario valid; base {ls.base_path}; results to {out})")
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


def cmd_identify(args: argparse.Namespace) -> int:
    from flightsim.identify import run

    return run(args)


def _add_identify(sub) -> None:
    """The ``identify`` verb (flightsim.identify, imported when it runs: it imports jsbsim and scipy)."""
    p = sub.add_parser("identify", help="identify the nominal model (airframe.yaml) of a JSBSim aircraft")
    p.add_argument("model", help="a JSBSim aircraft XML file, or the name of an aircraft in the jsbsim package")
    p.add_argument("--speeds", default="30,40,50", help="trim airspeeds, m/s, comma-separated (default 30,40,50)")
    p.add_argument("--altitude", type=float, default=1000.0, help="altitude above sea level, m (default 1000)")
    p.add_argument("--interface", help="interface file (default: interface.yaml beside the output, if it exists)")
    p.add_argument("--no-default-setup", action="store_true", help="do not set fcs/mixture-cmd-norm = 1")
    p.add_argument("-o", "--output", required=True, help="airframe file to write, e.g. aircraft/<name>/airframe.yaml")
    p.set_defaults(func=cmd_identify)


class _Parser(argparse.ArgumentParser):
    """argparse with usage errors exiting 1, like every other bad input (argparse's own code, 2, is
    flightsim's "the run ended early")."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        self.exit(1, f"{self.prog}: error: {message}\n")


class _ControllerNames(str):
    """A help text naming the registered controllers, looked up only when the help is printed
    (importing every controller takes a second or two): argparse formats a help with ``%``."""

    def __mod__(self, params: object) -> str:
        from flightsim import controllers

        return f"{self}: {', '.join(controllers.available())}"


ALLOW_UNPHYSICAL_HELP = (
    "fly an aircraft whose airframe fails a physical check (flightsim/physical_checks.py; refused without this); "
    "the log's run metadata records the failed checks (allow_unphysical)"
)


def build_parser() -> argparse.ArgumentParser:
    ap = _Parser(prog="flightsim", description=DESCRIPTION)
    ap.add_argument("--version", action="version", version=f"flightsim {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    r = sub.add_parser(
        "run",
        help="fly a scenario and write an MCAP log",
        description="Fly a scenario and write an MCAP log; then flightsim report LOG (metrics) and flightsim plot "
        "LOG (figures).",
    )
    r.add_argument("scenario", help="scenario YAML file")
    r.add_argument("--plant", choices=PLANT_NAMES, help="override the scenario's plant")
    r.add_argument("--controller", help=_ControllerNames("override the scenario's controller; registered"))
    r.add_argument("--aircraft", help="the plant's aircraft (default: the scenario's; controllers keep the nominal)")
    r.add_argument("--allow-unphysical", action="store_true", help=ALLOW_UNPHYSICAL_HELP)
    r.add_argument(
        "-o",
        "--output",
        help="log file, refused if it exists unless --force (default logs/<scenario>-<plant>-<controller>.mcap, "
        "the newest run; earlier ones are kept beside it as <name>.1.mcap, <name>.2.mcap, ...)",
    )
    r.add_argument("--force", action="store_true", help="let -o replace an existing file")
    r.add_argument(
        "--no-limits",
        action="store_true",
        help="fly runs beyond the ceilings of ticks (duration_s / dt_s, 10^6) and UAVs (100)",
    )
    r.add_argument("-q", "--quiet", action="store_true", help="no progress bar or set-up notice")
    r.add_argument(
        "--processes", type=int, default=1, metavar="N", help="step the UAVs in N worker processes, one per core "
        "(default 1: this process); the same log (docs/performance.md, one run over several cores)"
    )  # fmt: skip
    r.add_argument(
        "--live",
        action="store_true",
        help="also serve the run to Foxglove (WebSocket; foxglove.websocket.v1 and foxglove.sdk.v1)",
    )
    r.add_argument("--host", help="with --live: address to bind (default 127.0.0.1, this machine only)")
    r.add_argument("--port", type=int, help="with --live: port (default 8765; 0: any free port)")
    r.add_argument(
        "--realtime", type=float, metavar="FACTOR", help="with --live: fly at FACTOR x real time (default 1; 0: "
        "as fast as possible)"
    )  # fmt: skip
    r.add_argument(
        "--wait-for-client", type=float, nargs="?", const=math.inf, metavar="SECONDS", help="with --live: hold "
        "the run until a client has subscribed to /events and /scene (at most SECONDS; none: no limit), so that "
        "it sees them from t = 0"
    )  # fmt: skip
    r.set_defaults(func=cmd_run)
    ly = sub.add_parser("layout", help="write the Foxglove layout for N UAVs (Import layout in Foxglove)")
    ly.add_argument("scenario", nargs="?", help="take the number of UAVs from this scenario file")
    ly.add_argument("--uavs", type=int, help="number of UAVs (default 3, or the scenario's)")
    ly.add_argument("--follow", type=int, default=1, help="UAV the 3D panel follows (default 1)")
    ly.add_argument(
        "--app", choices=("foxglove", "lichtblick"), default="foxglove", help="angles in degrees through .@degrees "
        "(current Foxglove, the default) or .@rad2deg (Lichtblick and Foxglove Studio 1.x)"
    )  # fmt: skip
    ly.add_argument("-o", "--output", help="layout file, refused if it exists unless --force (default: stdout)")
    ly.add_argument("--force", action="store_true", help="let -o replace an existing file")
    ly.set_defaults(func=cmd_layout)
    v = sub.add_parser("validate", help="check scenario files without flying them")
    v.add_argument("scenarios", nargs="+", metavar="SCENARIO", help="scenario YAML files")
    v.add_argument("--no-limits", action="store_true", help="accept runs beyond the ceilings of ticks and UAVs")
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
    cp.add_argument("--plant", choices=PLANT_NAMES, help="override the scenario's plant")
    cp.add_argument("--aircraft", help="the plant's aircraft (default: the scenario's; controllers keep the nominal)")
    cp.add_argument("--duration", type=float, metavar="S", help="fly S seconds instead of the scenario's duration")
    cp.add_argument("-o", "--output", help="output folder (default logs/compare-<scenario>-<plant>)")
    cp.add_argument(
        "--baseline-rate-fraction",
        metavar="S|compared",
        help="cap every other controller's body-rate command at S of the bound per axis (their rate_command_fraction; "
        "'compared': the scenario controller's own fraction); default: each controller's own",
    )
    cp.add_argument("--no-logs", action="store_true", help="do not write an MCAP log per run")
    cp.add_argument("-q", "--quiet", action="store_true", help="no progress lines")
    cp.set_defaults(func=cmd_compare)
    cq = sub.add_parser("compare-plants", help="one scenario on JSBSim and on the analytic plant: metric differences")
    cq.add_argument("scenario", help="scenario YAML file")
    cq.add_argument("--controller", help="a registered name (default: the scenario's controller)")
    cq.add_argument(
        "--aircraft", help="JSBSim's aircraft (default: the scenario's); the analytic plant flies the nominal"
    )
    cq.add_argument("--allow-unphysical", action="store_true", help=ALLOW_UNPHYSICAL_HELP)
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
    sw.add_argument(
        "-o",
        "--output",
        help="results folder (default logs/sweeps/<sweep name>); a folder of the same sweep is resumed, one of "
        "another sweep refused",
    )
    sw.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    sw.add_argument("--dry-run", action="store_true", help="validate the sweep and every run's scenario, fly nothing")
    sw.add_argument("--no-limits", action="store_true", help="fly sweeps of more than 100000 runs")
    sw.set_defaults(func=cmd_sweep)
    sp = sub.add_parser("sweep-plot", help="figures of sweep results")
    sp.add_argument("results", help="a sweep's results folder (or its results.json, .jsonl or .csv)")
    sp.add_argument("-o", "--output", help="output folder (default figures/ beside the results)")
    sp.set_defaults(func=cmd_sweep_plot)
    from flightsim.bench import add_parser as add_bench
    from flightsim.studies.benchmark import add_parser as add_benchmark

    add_bench(sub)
    _add_identify(sub)
    add_benchmark(sub)
    return ap


#: Set when SIGTERM arrived: the command stops as after Ctrl-C and exits 143 (128 + SIGTERM).
_terminated = [False]


def _on_sigterm(signum: int, frame: object) -> None:
    """SIGTERM handled as SIGINT is at this moment: through the current SIGINT handler (the run
    loop's flag, which ends the run at the next tick and closes its log; else KeyboardInterrupt)."""
    _terminated[0] = True
    handler = signal.getsignal(signal.SIGINT)
    if callable(handler):
        handler(signal.SIGINT, frame)
    else:  # SIGINT ignored (a job started in the background): stop anyway
        raise KeyboardInterrupt


def _interrupted_code() -> int:
    """Exit code of a command stopped by Ctrl-C (130) or SIGTERM (143)."""
    return 143 if _terminated[0] else 130


def main(argv: list[str] | None = None) -> int:
    old = None
    if threading.current_thread() is threading.main_thread():
        old = signal.signal(signal.SIGTERM, _on_sigterm)
    _terminated[0] = False
    try:
        args = build_parser().parse_args(argv)  # (inside: a Ctrl-C while the verbs load is no traceback)
        return args.func(args)
    except FlightsimError as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("error: terminated (SIGTERM)" if _terminated[0] else "error: interrupted", file=sys.stderr)
        return _interrupted_code()
    except OSError as e:  # a file the command reads or writes: its path first, then the reason
        if e.filename is None:
            print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        else:
            print(f"error: {e.filename}: {e.strerror or e} (errno {e.errno})", file=sys.stderr)
        return 1
    except Exception as e:  # a one-line reason, not a traceback
        print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        return 1
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)


if __name__ == "__main__":
    sys.exit(main())
