"""Figures of a sweep's results (``flightsim sweep-plot``): matplotlib, Agg backend, PNG files.

- ``settling_vs_initial_error.png``: per tracked channel, the settling time of every UAV against
  the size of its initial error (|first step target - initial value|; m/s for V, degrees for the
  angles), with the controller's fixed-time bounds T_max drawn (``T_max_v`` for V, ``T_max_w`` for
  the angles; the ``*_error`` variants dashed). Only errors larger than the settling band's absolute
  part (0.5 m/s, 0.5 deg) are drawn; a channel that did not settle is drawn at the top of the axes
  as an ``x`` (red when the run did not finish).
- ``success_vs_fault_severity.png``: the share of runs that finished without a constraint breach
  against fault severity (1 - rho of the most severe fault), one line per faulted channel, each
  point annotated with its number of runs (severities binned to tenths when there are more than 12
  distinct values).
- ``vs_uncertainty.png``: against the plant's uncertainty level (``uncertainty.level`` varied by the
  sweep): the share of runs finished inside the constraints, the tracking RMSE (worst UAV of each
  run; mean over the runs at a level, bars from the smallest to the largest) of V and of the angles,
  and the smallest normalised margin to the constraints.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

from flightsim.analysis.metrics import ABS_BAND, CHANNELS
from flightsim.errors import FlightsimError


def load_rows(path: str | Path) -> list[dict[str, Any]]:
    """Rows of sweep results: an output folder, ``results.json``, ``results.jsonl`` or ``results.csv``."""
    from flightsim.campaigns.runner import CSV, JSON, JSONL, read_rows

    p = Path(path)
    if p.is_dir():
        for name in (JSON, JSONL, CSV):
            if (p / name).exists():
                p = p / name
                break
        else:
            raise FlightsimError(f"{p}: no {JSON}, {JSONL} or {CSV} in this folder")
    if not p.is_file():
        raise FlightsimError(f"{p}: no such results file")
    if p.suffix == ".jsonl":
        return read_rows(p)
    if p.suffix == ".json":
        try:
            data = json.loads(p.read_text())
            return list(data["rows"])
        except (json.JSONDecodeError, KeyError, TypeError) as e:
            raise FlightsimError(f"{p}: not a sweep results.json ({type(e).__name__}: {e})") from None
    if p.suffix == ".csv":
        with p.open(newline="") as f:
            return [{k: _cell(v) for k, v in r.items()} for r in csv.DictReader(f)]
    raise FlightsimError(f"{p}: expected a results folder or a .json, .jsonl or .csv file")


def _cell(v: str) -> Any:
    if v == "":
        return None
    if v in ("True", "False"):
        return v == "True"
    try:
        return float(v)
    except ValueError:
        return v


def _uav_ids(rows: list[dict[str, Any]]) -> list[str]:
    ids = {k.split(".")[0][3:] for r in rows for k in r if k.startswith("uav") and "." in k}
    return sorted((i for i in ids if i.isdigit()), key=int)


def plot_settling(rows: list[dict[str, Any]], out: Path) -> Path | None:
    """Settling time against initial error with T_max; None when no run has an initial error."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ids = _uav_ids(rows)
    chans = []
    for ch in CHANNELS:
        pts = [
            r.get(f"uav{i}.{ch}.initial_error")
            for r in rows
            for i in ids
            if (r.get(f"uav{i}.{ch}.initial_error") or 0.0) > ABS_BAND[ch]
        ]
        if pts:
            chans.append(ch)
    if not chans:
        return None
    fig, axes = plt.subplots(1, len(chans), figsize=(4.2 * len(chans), 3.8), squeeze=False)
    for ax, ch in zip(axes[0], chans):
        scale = 1.0 if ch == "V" else 180.0 / math.pi
        ok_x, ok_y, uns_x, uns_fail = [], [], [], []
        for r in rows:
            for i in ids:
                e = r.get(f"uav{i}.{ch}.initial_error")
                if e is None or e <= ABS_BAND[ch]:
                    continue
                ts = r.get(f"uav{i}.{ch}.settling_time_s")
                if ts is not None and r.get("reason") == "finished":
                    ok_x.append(e * scale)
                    ok_y.append(ts)
                else:
                    uns_x.append(e * scale)
                    uns_fail.append(r.get("reason") != "finished")
        ax.plot(ok_x, ok_y, "o", ms=4, color="C0", label="settled")
        top = max([*ok_y, 1.0]) * 1.15
        tkey = "T_max_v" if ch == "V" else "T_max_w"
        for suffix, style in (("", "-"), ("_error", "--")):
            vals = [r.get(f"{tkey}{suffix}_s") for r in rows if r.get(f"{tkey}{suffix}_s") is not None]
            if vals:
                tm = max(vals)
                ax.axhline(tm, ls=style, color="k", lw=1, label=f"{tkey}{suffix} = {tm:.3g} s")
                top = max(top, 1.1 * tm) if tm < 20 * top else top
        if uns_x:
            colors = ["C3" if f else "C1" for f in uns_fail]
            ax.scatter(uns_x, [top * 0.97] * len(uns_x), marker="x", c=colors, label="not settled / not finished")
        ax.set_ylim(0, top)
        ax.set_xlabel(f"initial error |{ch}| ({'m/s' if ch == 'V' else 'deg'})")
        ax.set_ylabel("settling time (s)")
        ax.set_title(ch)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("settling time against initial error (fixed-time property, Lemma 1)")
    fig.tight_layout()
    path = out / "settling_vs_initial_error.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def success_by_severity(rows: list[dict[str, Any]]) -> dict[str, list[tuple[float, float, int]]]:
    """Per faulted channel: (severity, share of ok runs, runs) in increasing severity."""
    faulted = [r for r in rows if r.get("fault.channel") not in (None, "")]
    sev = sorted({float(r["fault.severity"]) for r in faulted})
    binned = len(sev) > 12
    groups: dict[str, dict[float, list[bool]]] = {}
    for r in faulted:
        s = float(r["fault.severity"])
        if binned:
            s = round(s, 1)
        groups.setdefault(str(r["fault.channel"]), {}).setdefault(s, []).append(bool(r.get("ok")))
    return {ch: [(s, sum(v) / len(v), len(v)) for s, v in sorted(g.items())] for ch, g in sorted(groups.items())}


def plot_success(rows: list[dict[str, Any]], out: Path) -> Path | None:
    """Success rate against fault severity; None when no run has a fault."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = success_by_severity(rows)
    if not data:
        return None
    fig, ax = plt.subplots(figsize=(6.0, 4.0))
    for ch, pts in data.items():
        xs, ys, ns = zip(*pts)
        ax.plot(xs, [100.0 * y for y in ys], "o-", label=ch)
        for x, y, n in pts:
            ax.annotate(str(n), (x, 100.0 * y), textcoords="offset points", xytext=(0, 5), fontsize=6, ha="center")
    ax.set_xlabel("fault severity 1 - rho")
    ax.set_ylabel("runs finished inside the constraints (%)")
    ax.set_ylim(-5, 110)
    ax.grid(alpha=0.3)
    ax.legend(title="faulted channel", fontsize=8)
    ax.set_title("success rate against fault severity (number of runs at each point)")
    fig.tight_layout()
    path = out / "success_vs_fault_severity.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


UNCERTAINTY_PARAM = "param.uncertainty.level"


def by_uncertainty(rows: list[dict[str, Any]]) -> dict[float, dict[str, Any]]:
    """Per uncertainty level: runs, share ok, and per metric (``V.rmse`` m/s, ``phi.rmse`` ... deg,
    ``margin.min``) the worst-UAV value of every run (None where undefined)."""
    out: dict[float, dict[str, Any]] = {}
    for r in rows:
        if r.get(UNCERTAINTY_PARAM) in (None, ""):
            continue
        g = out.setdefault(float(r[UNCERTAINTY_PARAM]), {"runs": 0, "ok": 0, "values": {}})
        g["runs"] += 1
        g["ok"] += bool(r.get("ok"))
        for ch in CHANNELS:
            vals = [r.get(f"uav{i}.{ch}.rmse") for i in _uav_ids([r])]
            vals = [float(v) for v in vals if v not in (None, "")]
            scale = 1.0 if ch == "V" else 180.0 / math.pi
            g["values"].setdefault(f"{ch}.rmse", []).append(max(vals) * scale if vals else None)
        ms = [r.get(f"uav{i}.margin.min") for i in _uav_ids([r])]
        ms = [float(v) for v in ms if v not in (None, "")]
        g["values"].setdefault("margin.min", []).append(min(ms) if ms else None)
    for g in out.values():
        g["share_ok"] = g["ok"] / g["runs"]
    return dict(sorted(out.items()))


def plot_uncertainty(rows: list[dict[str, Any]], out: Path) -> Path | None:
    """Success, RMSE and margins against the uncertainty level; None when the sweep does not vary it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    data = by_uncertainty(rows)
    if not data:
        return None
    levels = [100.0 * lv for lv in data]
    fig, axes = plt.subplots(2, 2, figsize=(9.0, 6.5))

    def band(ax: Any, key: str, label: str) -> None:
        mean, lo, hi = [], [], []
        for g in data.values():
            v = [x for x in g["values"][key] if x is not None]
            mean.append(sum(v) / len(v) if v else math.nan)
            lo.append(min(v) if v else math.nan)
            hi.append(max(v) if v else math.nan)
        yerr = [[max(0.0, m - a) for m, a in zip(mean, lo)], [max(0.0, b - m) for m, b in zip(mean, hi)]]
        ax.errorbar(levels, mean, yerr=yerr, fmt="o-", capsize=3, label=label)

    ax = axes[0][0]
    ax.plot(levels, [100.0 * g["share_ok"] for g in data.values()], "o-")
    for x, g in zip(levels, data.values()):
        ax.annotate(str(g["runs"]), (x, 100.0 * g["share_ok"]), textcoords="offset points", xytext=(0, 5), fontsize=6)
    ax.set_ylim(-5, 110)
    ax.set_ylabel("runs finished inside the constraints (%)")
    band(axes[0][1], "V.rmse", "V")
    axes[0][1].set_ylabel("V RMSE, worst UAV (m/s)")
    for ch in ("phi", "theta", "psi"):
        band(axes[1][0], f"{ch}.rmse", ch)
    axes[1][0].set_ylabel("RMSE, worst UAV (deg)")
    axes[1][0].legend(fontsize=8)
    band(axes[1][1], "margin.min", "min")
    axes[1][1].axhline(0.0, color="r", lw=0.8)
    axes[1][1].set_ylabel("smallest normalised margin (0: bound)")
    for a in (x for row in axes for x in row):
        a.set_xlabel("plant uncertainty level (%)")
        a.grid(alpha=0.3)
    fig.suptitle("against the plant's uncertainty (mean over runs; bars: smallest to largest)")
    fig.tight_layout()
    path = out / "vs_uncertainty.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_results(results: str | Path, out: str | Path | None = None) -> list[Path]:
    """Every figure the results allow, into ``out`` (default: ``figures/`` beside the results)."""
    rows = load_rows(results)
    if not rows:
        raise FlightsimError(f"{results}: no result rows")
    p = Path(results)
    folder = Path(out) if out is not None else (p if p.is_dir() else p.parent) / "figures"
    folder.mkdir(parents=True, exist_ok=True)
    made = [plot_settling(rows, folder), plot_success(rows, folder), plot_uncertainty(rows, folder)]
    return [m for m in made if m is not None]
