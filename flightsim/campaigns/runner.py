"""Flying a sweep: one pure function per run, two engines, incremental and resumable results.

- :func:`run_one` flies one :class:`~flightsim.campaigns.spec.RunSpec` and returns its result row
  (a flat, JSON-serialisable mapping). It never raises: a run that raises is a row with reason
  ``error`` and the exception in ``message``. Both engines call exactly this function.
- Engines: ``local``, a ``concurrent.futures.ProcessPoolExecutor`` in the ``forkserver`` (else
  ``spawn``) context, so no JSBSim instance is ever inherited across a fork; ``ray``, Ray tasks
  (``pip install "flightsim[ray]"``), on a local Ray started here or the cluster at ``address``
  (or the Ray already initialised by the caller).
- :func:`run_sweep` writes ``results.jsonl`` in the output folder, one line per finished run as it
  finishes, and at the end ``results.csv`` (and ``results.parquet`` when pyarrow is installed) and
  ``results.json``, rows in run order. Restarted with the same folder it skips every run whose
  index and scenario key are already in ``results.jsonl``.
"""

from __future__ import annotations

import contextlib
import csv
import itertools
import json
import math
import multiprocessing
import os
import signal
import sys
import time
import traceback
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from flightsim.campaigns.spec import LoadedSweep, RunSpec, check_runs, valid_runs
from flightsim.errors import FlightsimError
from flightsim.faults import fault_kind

#: Per-UAV topics the metrics need (the same as ``flightsim report`` reads).
METRIC_TOPICS = ("state", "reference", "command", "margins", "controller")
#: Reasons that do not count as done: such a run is flown again when the sweep is resumed.
NOT_DONE = ("interrupted", "worker_lost")
#: Result files in the output folder.
JSONL, CSV, JSON, PARQUET, MANIFEST = "results.jsonl", "results.csv", "results.json", "results.parquet", "sweep.json"


def _clean(x: Any) -> Any:
    """NaN and infinities as None (JSON has neither), in nested dicts and lists too."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_clean(v) for v in x]
    return x


# -- one run ---------------------------------------------------------------------------------------


def fault_summary(faults: list[Any]) -> dict[str, Any]:
    """The most severe fault of a scenario: severity = 1 - rho of its map, as its kind gives it
    (flightsim.faults.FaultKind.severity: loss of effectiveness 1 - rho; stuck, lock-in-place, hard-over
    and float 1; bias 0), its channel, UAV and onset (s)."""
    best: dict[str, Any] = {"fault.severity": 0.0, "fault.channel": None, "fault.uav": None, "fault.start_s": None}
    for f in faults:
        sev = fault_kind(f.kind).severity(f)
        if best["fault.channel"] is None or sev > best["fault.severity"]:
            best = {"fault.severity": sev, "fault.channel": f.channel, "fault.uav": f.uav, "fault.start_s": f.start_s}
    return best


def metrics_row(m: dict[str, Any]) -> dict[str, Any]:
    """Flatten :func:`flightsim.analysis.metrics.metrics_of` into row columns (SI units).

    Per UAV i and channel ch: ``uav{i}.{ch}.settling_time_s`` (the largest over the channel's steps;
    None when a step did not settle), ``.settled``, ``.rmse``, ``.max_abs_error`` and
    ``.initial_error`` (|first step target - initial value|, m/s or rad); ``uav{i}.margin.{k}``
    (minimum distance to each bound, SI; ``min`` normalised), ``uav{i}.effort.{ch}`` (integral of the
    squared command, N^2 s or rad^2 s), ``uav{i}.breached``, ``uav{i}.T_max_*_s``.
    Across UAVs: ``min_margin``, ``breached``, ``settled`` and ``T_max_*_s`` (the largest)."""
    row: dict[str, Any] = {}
    margins, breached, settled = [], False, True
    tmax: dict[str, float] = {}
    for i, u in m["uavs"].items():
        p = f"uav{i}"
        for ch, c in u["channels"].items():
            row[f"{p}.{ch}.settling_time_s"] = c["settling_time_s"]
            row[f"{p}.{ch}.settled"] = c["settled"]
            row[f"{p}.{ch}.rmse"] = c["rmse"]
            row[f"{p}.{ch}.max_abs_error"] = c["max_abs_error"]
            s0 = c["steps"][0] if c["steps"] else None
            row[f"{p}.{ch}.initial_error"] = abs(s0["to"] - s0["from"]) if s0 else None
            settled = settled and bool(c["settled"])
        for k, v in u["margins"].items():
            row[f"{p}.margin.{k}"] = v["min"]
        for k, v in u.get("effort", {}).items():
            row[f"{p}.effort.{k}"] = v["integral_sq"]
        if "min" in u["margins"] and u["margins"]["min"]["min"] is not None:
            margins.append(u["margins"]["min"]["min"])
        row[f"{p}.breached"] = bool(u.get("breached", False))
        breached = breached or row[f"{p}.breached"]
        for k, v in u["T_max_s"].items():
            row[f"{p}.{k}_s"] = v
            if v is not None:
                tmax[k] = max(tmax.get(k, -math.inf), v)
    row["min_margin"] = min(margins) if margins else None
    row["breached"] = breached
    row["settled"] = settled and bool(m["uavs"])
    for k, v in tmax.items():
        row[f"{k}_s"] = v
    return row


def run_one(spec: RunSpec) -> dict[str, Any]:
    """Fly one run and return its row: index, seed, key, the varied values as ``param.<path>``,
    ``reason`` (an :class:`flightsim.sim.EndReason` value, or ``error``), ``ok`` (finished without a
    breach), ``message``, ``t_end_s``, ``wall_s``, ``cpu_s`` (the process's CPU time, s), the fault summary, the metrics
    (:func:`metrics_row`) and ``log`` (the kept MCAP file or ""). Never raises."""
    import yaml

    from flightsim.analysis.metrics import metrics_of
    from flightsim.log.clock import epoch_ns
    from flightsim.log.reader import RunLogSink
    from flightsim.log.sink import TeeSink
    from flightsim.scenario import LoadedScenario, parse_scenario
    from flightsim.sim import Simulation

    t_wall, t_cpu = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {
        "index": spec.index,
        "seed": spec.seed,
        "key": spec.key,
        "plant": spec.plant,
        "controller": spec.controller,
        **{f"param.{k}": v for k, v in spec.params.items()},
        "reason": "error",
        "ok": False,
        "message": "",
        "t_end_s": None,
        "log": "",
    }
    rec: RunLogSink | None = None
    partial: Path | None = None
    try:
        sc = parse_scenario(yaml.safe_load(spec.scenario_text), spec.source)
        row["uavs"] = len(sc.uavs)
        row.update(fault_summary(list(sc.faults)))
        rec = RunLogSink(epoch_ns(sc.log.start_time_utc), METRIC_TOPICS, path=f"run-{spec.index:05d}")
        sink: Any = rec
        if spec.log_path is not None:
            from flightsim.log.foxglove import open_log

            partial = Path(spec.log_path + ".partial")
            # the MCAP writer on the run's own thread: the sweep's workers already use every core, and
            # a writer process per run made the fault-severity sweep 5 % slower (62.5 s against 59.4 s)
            sink = TeeSink(rec, open_log(partial, sc, writer="inline"))
        try:
            loaded = LoadedScenario(sc, None, spec.scenario_text)
            sim = Simulation(loaded, sink, plant=spec.plant, controller=spec.controller)
        except BaseException:
            sink.close()
            raise
        res = sim.run()
        row.update(reason=res.reason.value, message=res.message, t_end_s=res.t_end)
    except Exception as e:  # recorded; the sweep goes on
        tb = traceback.extract_tb(e.__traceback__)
        where = f" ({Path(tb[-1].filename).name}:{tb[-1].lineno})" if tb else ""
        row["message"] = f"{type(e).__name__}: {e}{where}"
    if rec is not None and rec._cols:
        try:
            row.update(metrics_row(metrics_of(rec.log())))
        except Exception as e:  # a run cut short too early to measure
            row["message"] += f"; metrics failed: {type(e).__name__}: {e}"
    row["ok"] = row["reason"] == "finished" and not row.get("breached", True)
    if partial is not None and partial.exists():
        keep = spec.keep_logs == "all" or (spec.keep_logs == "failed" and not row["ok"])
        if keep:
            partial.replace(spec.log_path)
            row["log"] = spec.log_path
        else:
            partial.unlink()
    row["wall_s"] = time.perf_counter() - t_wall
    row["cpu_s"] = time.process_time() - t_cpu  # this process's CPU time: the run's cost on a shared machine
    return row


def lost_row(spec: RunSpec, message: str) -> dict[str, Any]:
    """The row of a run whose worker died (flown again when the sweep is resumed)."""
    return {"index": spec.index, "seed": spec.seed, "key": spec.key, "plant": spec.plant,
            "controller": spec.controller, **{f"param.{k}": v for k, v in spec.params.items()},
            "reason": "worker_lost", "ok": False, "message": message, "t_end_s": None, "log": ""}  # fmt: skip


# -- engines ---------------------------------------------------------------------------------------

OnRow = Callable[[dict[str, Any]], None]


def _mp_context() -> multiprocessing.context.BaseContext:
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def _worker_init() -> None:
    """Workers ignore Ctrl-C: the parent handles it and ends them (a terminal sends SIGINT to all)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop(ex: ProcessPoolExecutor) -> None:
    """End a pool now: cancel the queued runs, terminate the workers (their runs are flown again on
    resume), and let the pool's manager thread see them gone."""
    for proc in list((getattr(ex, "_processes", None) or {}).values()):
        with contextlib.suppress(Exception):
            proc.terminate()
    ex.shutdown(wait=False, cancel_futures=True)


#: Runs submitted to the pool per worker ahead of those finished (the rest wait in the iterator).
AHEAD_PER_WORKER = 2


def run_on_engine(
    specs: Iterable[RunSpec], engine: str, workers: int | None, address: str | None, on_row: OnRow
) -> None:
    """Fly ``specs`` (an iterable of RunSpec) on ``engine`` ("local": :func:`run_local` with ``workers``
    processes, default 1; "ray": :func:`run_ray`, joined at ``address`` when given), each finished
    row handed to ``on_row``."""
    if engine == "local":
        run_local(specs, workers or 1, on_row)
    else:
        run_ray(specs, workers, address, on_row)


def run_local(specs: Iterable[RunSpec], workers: int, on_row: OnRow) -> None:
    """Fly ``specs`` on a process pool of ``workers`` processes (forkserver/spawn), calling
    ``on_row`` in the parent as each finishes. The runs are taken from the iterable as the pool
    frees up (at most :data:`AHEAD_PER_WORKER` per worker submitted ahead), so a long sweep's runs
    are never all in memory. A run whose worker process dies (a crash in native code) is flown once
    more in a fresh pool, then recorded as ``worker_lost``."""
    source = iter(specs)
    attempts: dict[int, int] = {}
    retry: list[RunSpec] = []
    while True:
        lost: list[RunSpec] = []
        ex = ProcessPoolExecutor(max_workers=max(1, workers), mp_context=_mp_context(), initializer=_worker_init)
        try:
            futures: dict[Any, RunSpec] = {}
            todo = itertools.chain(retry, source)  # the runs of a pool that broke first, then the rest
            retry = []
            limit = max(1, workers) * AHEAD_PER_WORKER
            for s in itertools.islice(todo, limit):
                futures[ex.submit(run_one, s)] = s
            while futures:
                done, _ = wait(list(futures), return_when=FIRST_COMPLETED)
                broken = False
                for f in sorted(done, key=lambda f: futures[f].index):
                    s = futures.pop(f)
                    try:
                        row = f.result()
                    except BrokenProcessPool:
                        lost.append(s)
                        broken = True
                        continue
                    on_row(row)
                if broken:  # the pool is unusable: the runs in it are lost too, flown again in a fresh one
                    lost.extend(futures.values())
                    futures.clear()
                    break
                for s in itertools.islice(todo, limit - len(futures)):
                    futures[ex.submit(run_one, s)] = s
        except BaseException:  # Ctrl-C: neither wait for the queued runs nor for those in flight
            _stop(ex)
            raise
        ex.shutdown(wait=True)
        for s in sorted(lost, key=lambda s: s.index):
            attempts[s.index] = attempts.get(s.index, 0) + 1
            if attempts[s.index] >= 2:
                on_row(lost_row(s, "the worker process died twice while flying this run"))
            else:
                retry.append(s)
        if not lost:
            return


def _check_ray_working_directory(cwd: Path) -> None:
    """Ray puts the driver's working directory first on its workers' sys.path: a ``flightsim`` source
    tree there that is not the flightsim this process imported would be the workers' (and refuse to
    import, flightsim/__init__.py), so each run would fail as ``worker_lost``; one error instead."""
    package = Path(__file__).resolve().parents[1]  # the flightsim this process imported (campaigns/..)
    tree = cwd / "flightsim"
    if (tree / "__init__.py").is_file() and tree.resolve() != package:
        raise FlightsimError(
            f"--engine ray: Ray workers import from the working directory first, and {tree} is a source tree, "
            f"not the installed flightsim this sweep runs ({package}): run the sweep from "
            "another folder, or install the source tree with pip install -e ."
        )


def run_ray(specs: Iterable[RunSpec], workers: int | None, address: str | None, on_row: OnRow) -> None:
    """Fly ``specs`` as Ray tasks (one CPU each). Uses the Ray the caller initialised, else starts
    one: locally with ``workers`` CPUs, or joined to the cluster at ``address``. At most ``workers``
    tasks are in flight when given. A task whose worker dies is recorded as ``worker_lost``."""
    try:
        import ray
    except ImportError:
        raise FlightsimError(
            '--engine ray needs Ray, which is not installed: pip install "flightsim[ray]" (or use --engine local)'
        ) from None
    _check_ray_working_directory(Path.cwd())
    started = False
    if not ray.is_initialized():
        kw: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
        if address:
            ray.init(address=address, **kw)
        else:
            ray.init(num_cpus=workers or os.cpu_count(), **kw)
        started = True
    try:
        task = ray.remote(num_cpus=1, max_retries=1)(run_one)
        queue = iter(specs)
        limit = workers or int(ray.cluster_resources().get("CPU", 1)) * AHEAD_PER_WORKER
        flying: dict[Any, RunSpec] = {}
        more = True
        while more or flying:
            while more and len(flying) < limit:
                s = next(queue, None)
                if s is None:
                    more = False
                    break
                flying[task.remote(s)] = s
            if not flying:
                break
            done, _ = ray.wait(list(flying), num_returns=1)
            for ref in done:
                s = flying.pop(ref)
                try:
                    row = ray.get(ref)
                except Exception as e:  # the task itself never raises: its worker died
                    row = lost_row(s, f"Ray task failed: {type(e).__name__}: {str(e).splitlines()[0]}")
                on_row(row)
    finally:
        if started:
            ray.shutdown()


# -- results ---------------------------------------------------------------------------------------


def read_rows(path: Path) -> list[dict[str, Any]]:
    """Rows of a ``results.jsonl`` (a line cut short by an interruption is ignored)."""
    rows = []
    if not path.exists():
        return rows
    for line in path.read_text().splitlines():
        line = line.strip()
        if not line:
            continue
        try:
            r = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(r, dict) and "index" in r:
            rows.append(r)
    return rows


def columns(rows: Iterable[dict[str, Any]]) -> list[str]:
    """Column order: the fixed columns, the varied values, then the rest in order of appearance."""
    first = ["index", "seed", "reason", "ok", "message", "t_end_s", "wall_s", "uavs", "plant", "controller"]
    seen: dict[str, None] = {}
    for r in rows:
        for k in r:
            seen.setdefault(k, None)
    params = [k for k in seen if k.startswith("param.")]
    rest = [k for k in seen if k not in first and not k.startswith("param.")]
    return [k for k in first if k in seen] + params + rest


def _json_default(x: Any) -> Any:
    return str(x)


def write_tables(out: Path, rows: list[dict[str, Any]], manifest: dict[str, Any]) -> list[Path]:
    """``results.csv`` (empty cell for None), ``results.json`` ({"sweep": manifest, "rows": rows})
    and ``results.parquet`` when pyarrow is importable. Returns the files written."""
    cols = columns(rows)
    written = []
    with (out / CSV).open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in cols})
    written.append(out / CSV)
    (out / JSON).write_text(json.dumps({"sweep": manifest, "rows": rows}, indent=1, default=_json_default) + "\n")
    written.append(out / JSON)
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        pass
    else:
        table = pa.Table.from_pylist([{k: _scalar(r.get(k)) for k in cols} for r in rows])
        pq.write_table(table, out / PARQUET)
        written.append(out / PARQUET)
    return written


def _scalar(v: Any) -> Any:
    return json.dumps(v) if isinstance(v, list | dict) else v


@dataclass
class SweepResult:
    """What :func:`run_sweep` did: the rows (run order), how many runs were flown now and how many
    were already done, the wall time (s) and the output folder."""

    rows: list[dict[str, Any]]
    flown: int
    skipped: int
    wall_s: float
    out: Path

    @property
    def failed(self) -> int:
        return sum(1 for r in self.rows if not r.get("ok"))


def run_sweep(
    ls: LoadedSweep,
    out: str | Path,
    engine: str = "local",
    workers: int | None = None,
    address: str | None = None,
    progress: bool = True,
) -> SweepResult:
    """Expand, validate and fly a sweep into the folder ``out`` (created), skipping the runs already
    in its ``results.jsonl``. ``workers`` defaults to ``os.cpu_count()`` (local; with Ray, the local
    Ray's CPUs, or no limit on a cluster)."""
    from tqdm import tqdm

    out = Path(out)
    if engine not in ("local", "ray"):
        raise FlightsimError(f"--engine: expected local or ray, got {engine!r}")
    check_folder(ls, out)
    keys = check_runs(ls, out)  # every run validated, none kept (the runs are generated again below)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise FlightsimError(f"{out}: cannot create the results folder: {e.strerror}") from None
    if engine == "local" and workers is None:
        workers = os.cpu_count() or 1
    done: dict[int, dict[str, Any]] = {}
    for r in read_rows(out / JSONL):
        if keys.get(r["index"]) == r.get("key") and r.get("reason") not in NOT_DONE:
            done[r["index"]] = r
    n_todo = len(keys) - len(done)
    todo = (s for s in valid_runs(ls, out) if s.index not in done)
    manifest = {
        "sweep_file": str(ls.path),
        "sweep_sha256": ls.sha256,
        "base": str(ls.base_path),
        "name": ls.name,
        "seed": ls.model.seed,
        "runs": len(keys),
        "engine": engine,
        "workers": workers,
        "keep_logs": ls.model.keep_logs,
        "seed_rule": "SeedSequence(seed, spawn_key=(index,)); scenario seed = first uint32 word >> 1",
    }
    with _names(out / MANIFEST):
        (out / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    if ls.model.keep_logs != "none":
        with _names(out / "logs"):
            (out / "logs").mkdir(exist_ok=True)
    bar = tqdm(total=len(keys), initial=len(done), unit="run", disable=not progress or None, file=sys.stderr)
    t0 = time.perf_counter()
    with _names(out / JSONL), (out / JSONL).open("a") as jf:

        def on_row(row: dict[str, Any]) -> None:
            row = _clean(row)
            jf.write(json.dumps(row, default=_json_default, allow_nan=False) + "\n")
            jf.flush()
            done[row["index"]] = row
            bar.update(1)
            if not row.get("ok"):
                bar.set_postfix_str(f"last failure: run {row['index']} {row['reason']}", refresh=False)

        try:
            if n_todo:
                run_on_engine(todo, engine, workers, address, on_row)
        finally:
            bar.close()
    wall = time.perf_counter() - t0
    rows = [done[i] for i in sorted(keys) if i in done]
    # rewrite the JSON lines with exactly the current rows (drops rows of an edited sweep)
    tmp = out / (JSONL + ".tmp")
    with _names(out / JSONL):
        try:
            tmp.write_text("".join(json.dumps(r, default=_json_default) + "\n" for r in rows))
            tmp.replace(out / JSONL)
        finally:
            tmp.unlink(missing_ok=True)
    manifest["wall_s_last_invocation"] = wall
    manifest["flown_last_invocation"] = n_todo
    with _names(out):
        write_tables(out, rows, manifest)
    with contextlib.suppress(OSError):
        (out / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
    return SweepResult(rows, n_todo, len(keys) - n_todo, wall, out)


@contextlib.contextmanager
def _names(path: Path) -> Iterator[None]:
    """An OSError inside (a full disk, a folder not writable) as a FlightsimError naming ``path``
    (or the error's own file name) and the reason."""
    try:
        yield
    except OSError as e:
        where, why = e.filename or path, e.strerror or e
        raise FlightsimError(f"{where}: cannot write the sweep's results: {why} (errno {e.errno})") from None


def check_folder(ls: LoadedSweep, out: Path) -> None:
    """``out`` is new, empty, or a results folder of this sweep (its sweep.json has the same sweep name
    and base file name: it is resumed); a folder of another sweep, or one holding other files, is
    refused (their results would mix)."""
    if not out.exists():
        return
    if not out.is_dir():
        raise FlightsimError(f"-o {out}: not a folder; expected a results folder (new, or of this sweep)")
    try:
        manifest = json.loads((out / MANIFEST).read_text())
    except FileNotFoundError:
        manifest = None
    except (OSError, ValueError) as e:
        raise FlightsimError(f"-o {out}: its {MANIFEST} cannot be read ({e}); expected a folder of a sweep") from None
    if manifest is None:
        others = sorted(p.name for p in out.iterdir())
        if others:
            raise FlightsimError(
                f"-o {out}: holds files of no sweep ({', '.join(others[:3])}{', ...' if len(others) > 3 else ''}); "
                "expected a new or empty folder, or one of this sweep (to resume it)"
            )
        return
    theirs = (manifest.get("name"), manifest.get("base"))
    # the same sweep: its name and its base scenario's file name (not the whole path: a moved checkout resumes)
    if (theirs[0], Path(str(theirs[1])).name) != (ls.name, ls.base_path.name):
        raise FlightsimError(
            f"-o {out}: holds the results of another sweep ({theirs[0]!r} on {theirs[1]}, {MANIFEST}); expected a "
            f"folder of this sweep ({ls.name!r} on {ls.base_path}) to resume, or a new one"
        )
