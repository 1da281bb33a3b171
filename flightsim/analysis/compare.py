"""Comparisons of runs: one scenario under several controllers (``flightsim compare``) and on the two
plants (``flightsim compare-plants``).

Every number comes from :func:`flightsim.analysis.metrics.metrics_of` of each run's log; this module
only flies the runs, flattens the metrics into scalars (:func:`flat_metrics`), puts them side by side
and draws overlays. SI units and radians inside; the Markdown tables and the figures show angles in
degrees (the unit is in every row and axis label).

Flat metric names (per UAV), the keys of the tables, of the JSON and of the CI bands
(flightsim/data/bands.yaml):

- ``<channel>.<metric>`` for channel V, phi, theta, psi and metric ``rmse``, ``max_abs_error``,
  ``steady_state_error`` (of the last step), ``settling_time_s`` (the slowest step; None when a step
  never settles), ``overshoot_pct`` (the largest; None when every step is smaller than its band);
- ``margins.<field>``: the minimum distance to each constraint (``margins.min``: the normalised one);
- ``effort.<channel>``: the integral of the squared command of thrust, aileron, elevator, rudder;
- ``breached``: 1.0 when any constraint was reached, else 0.0.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from flightsim.analysis.metrics import CHANNELS, metrics_of, wrap
from flightsim.plants import plant_kind

#: Per-channel metrics in the flat form, in table order.
CHANNEL_METRICS = ("settling_time_s", "overshoot_pct", "steady_state_error", "rmse", "max_abs_error")
_ANGLE_MARGINS = {"phi", "theta", "psi"}
_RATE_MARGINS = {"p", "q", "r"}
DEG = 180.0 / math.pi


# -- flying --------------------------------------------------------------------------------------


def with_duration(loaded: Any, duration_s: float | None) -> Any:
    """``loaded`` (a flightsim.scenario.LoadedScenario) flown for ``duration_s`` instead of the
    file's duration (the attached scenario text stays the file's; the run metadata records the
    duration flown)."""
    if duration_s is None:
        return loaded
    from flightsim.errors import FlightsimError
    from flightsim.scenario import LoadedScenario

    if not (math.isfinite(duration_s) and duration_s > 0.0):
        raise FlightsimError(f"--duration: expected a positive number of seconds, got {duration_s:g}")
    sc = loaded.model.model_copy(update={"duration_s": float(duration_s)})
    return LoadedScenario(sc, loaded.path, loaded.text)


def check_plant(loaded: Any, plant: str) -> None:
    """One clear error when the scenario cannot be flown on ``plant`` (turbulence needs a plant kind with a
    turbulence model, flightsim.plants.PLANT_KINDS: JSBSim)."""
    from flightsim.errors import FlightsimError
    from flightsim.scenario import turbulent_plants

    sc = loaded.model
    if not plant_kind(plant).turbulence and sc.environment.turbulence.model != "none":
        raise FlightsimError(
            f"{loaded.path or loaded.name}: environment.turbulence.model: {sc.environment.turbulence.model} needs "
            f"plant {turbulent_plants()} (the {plant} plant has no turbulence model)"
        )


def check_controllers(names: Sequence[str]) -> list[str]:
    """``names`` if every one is registered; else one error naming the unknown ones and the known."""
    from flightsim import controllers
    from flightsim.errors import FlightsimError

    known = controllers.available()
    bad = [n for n in names if n not in known]
    if bad:
        raise FlightsimError(
            f"--controllers: unknown controller {', '.join(map(repr, bad))}; known: {', '.join(known)}"
        )
    if not names:
        raise FlightsimError(f"--controllers: no controller given; known: {', '.join(known)}")
    return list(names)


def fly(
    loaded: Any,
    plant: str,
    controller: str,
    log_path: str | Path | None = None,
    decimation: Mapping[str, int] | None = None,
    aircraft: str | None = None,
    unphysical: str = "",
) -> tuple[Any, Any]:
    """Fly ``loaded`` on ``plant`` with ``controller``; returns (RunResult, RunLog). The RunLog is
    collected in memory (flightsim.log.reader.RunLogSink) and equals what reading the MCAP file
    ``log_path`` (written too when given, with the Foxglove topics) would give. ``decimation``
    overrides the scenario's ``log.decimation`` (topic -> every k-th tick); ``aircraft`` the plant's
    aircraft (the controllers keep ``controller.nominal_aircraft``); ``unphysical`` the failed physical
    checks a run flies with (``--allow-unphysical``, recorded in the run metadata)."""
    from flightsim.log.clock import epoch_ns
    from flightsim.log.reader import RunLogSink
    from flightsim.log.sink import TeeSink
    from flightsim.scenario import LoadedScenario, LogSpec
    from flightsim.sim import Simulation

    check_plant(loaded, plant)
    sc = loaded.model
    if decimation is not None:
        spec = LogSpec(decimation={**sc.log.decimation, **decimation}, start_time_utc=sc.log.start_time_utc)
        loaded = LoadedScenario(sc.model_copy(update={"log": spec}), loaded.path, loaded.text)
        sc = loaded.model
    mem = RunLogSink(epoch_ns(sc.log.start_time_utc), path=log_path or f"<{loaded.name}-{plant}-{controller}>")
    if log_path is not None:
        from flightsim.log.foxglove import open_log

        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        sink: Any = TeeSink(open_log(log_path, sc), mem)
    else:
        sink = mem
    try:
        sim = Simulation(loaded, sink, plant=plant, controller=controller, aircraft=aircraft)
        sim.parts.unphysical = unphysical
    except BaseException:
        sink.close()
        raise
    res = sim.run()
    return res, mem.log()


def compared_rate_fraction(loaded: Any) -> tuple[float, float, float]:
    """The rate-command fractions (s_p, s_q, s_r) of the scenario's own controller (``controller.name``,
    the compared law): the commanded body rate is capped at s_k F_k, F_k the rate bound. Its gain
    ``rate_command_fraction`` on every axis, or with ``rate_command_cap: derived`` (fixed-time-ftc) the
    fractions the law derives from (34)'s positivity condition for the scenario's nominal airframe
    and its rate bounds at t = 0 (controllers.fixed_time_ftc.derived_rate_fractions). One error when
    that controller has no cap."""
    from flightsim import controllers
    from flightsim.errors import FlightsimError

    sc = loaded.model
    name = sc.controller.name
    g = controllers.get(name).GainsModel.model_validate(sc.controller.gains.get(name, {}))
    if getattr(g, "rate_command_cap", None) == "derived":
        from flightsim.airframe import load_airframe
        from flightsim.assembly import bounds_of
        from flightsim.controllers.fixed_time_ftc import rate_fractions_for

        b = bounds_of(sc).at(0.0)[0]
        af = load_airframe(sc.controller.nominal_aircraft or sc.aircraft)
        p, q, r = rate_fractions_for(g, af, (b.p_max, b.q_max, b.r_max))
        return (p, q, r)
    s = getattr(g, "rate_command_fraction", None)
    if not isinstance(s, (int, float)):
        raise FlightsimError(
            f"--baseline-rate-fraction compared: {loaded.path or loaded.name}: controller.gains.{name}."
            f"rate_command_fraction: expected a number or rate_command_cap: derived (the compared law's cap), "
            f"got {s!r}"
        )
    return (float(s),) * 3


def fraction_text(fraction: float | Sequence[float]) -> str:
    """``fraction`` (s_p, s_q, s_r, or one for every axis) as text: one number when the three are
    equal, else p/q/r."""
    if isinstance(fraction, (int, float)):
        return f"{fraction:g}"
    return f"{fraction[0]:g}" if len(set(fraction)) == 1 else "/".join(f"{x:.3g}" for x in fraction)


def with_rate_fraction(loaded: Any, names: Sequence[str], fraction: Sequence[float] | None) -> Any:
    """``loaded`` with ``rate_command_fraction: fraction`` (s_p, s_q, s_r) in the gains of every
    controller of ``names`` that has that gain, except the scenario's own (``controller.name``): the
    baselines of ``flightsim compare`` then cap their body-rate command at s_k of the bound of axis k
    (their shaping, controllers._backstepping.shape_rate_command) instead of their default. The
    attached scenario text is the file's with a closing comment that names the override (so a log
    says what its controller was given); ``fraction`` None returns ``loaded`` unchanged."""
    if fraction is None:
        return loaded
    from flightsim import controllers
    from flightsim.errors import FlightsimError
    from flightsim.scenario import LoadedScenario

    fraction = tuple(float(x) for x in fraction)
    if len(fraction) != 3 or not all(math.isfinite(x) and 0.0 < x <= 1.0 for x in fraction):
        raise FlightsimError(
            f"--baseline-rate-fraction: expected a number in (0, 1] or 'compared', got {fraction_text(fraction)}"
        )
    sc = loaded.model
    gains = dict(sc.controller.gains)
    given = []
    value = fraction[0] if len(set(fraction)) == 1 else fraction
    for n in names:
        if n != sc.controller.name and "rate_command_fraction" in controllers.get(n).GainsModel.model_fields:
            gains[n] = {**gains.get(n, {}), "rate_command_fraction": value}
            given.append(n)
    ctl = sc.controller.model_copy(update={"gains": gains})
    txt = fraction_text(fraction)
    note = (f"\n# flightsim compare --baseline-rate-fraction {txt}: rate_command_fraction {txt} in "
            f"controller.gains of {', '.join(given) or 'no controller'}\n")  # fmt: skip
    return LoadedScenario(sc.model_copy(update={"controller": ctl}), loaded.path, loaded.text + note)


def faulty_uav(sc: Any) -> int:
    """The UAV Fig. 5 shows: the first UAV named in the scenario's ``faults``, else UAV 1."""
    return int(sc.faults[0].uav) if sc.faults else 1


# -- flat metrics ----------------------------------------------------------------------------------


def flat_metrics(m: Mapping[str, Any]) -> dict[str, dict[str, float | None]]:
    """``{uav: {name: value}}`` (SI) of a :func:`metrics_of` result; names in the module docstring."""
    out: dict[str, dict[str, float | None]] = {}
    for i, u in m["uavs"].items():
        row: dict[str, float | None] = {}
        for ch in CHANNELS:
            c = u["channels"].get(ch)
            if c is None:
                continue
            for k in CHANNEL_METRICS:
                row[f"{ch}.{k}"] = c[k]
        for k, v in u["margins"].items():
            row[f"margins.{k}"] = v["min"]
        for k, v in u["effort"].items():
            row[f"effort.{k}"] = v["integral_sq"]
        if "breached" in u:
            row["breached"] = 1.0 if u["breached"] else 0.0
        out[i] = row
    return out


def unit_of(name: str) -> tuple[str, str, float]:
    """``(SI unit, display unit, SI -> display factor)`` of a flat metric name."""
    group, _, metric = name.partition(".")
    if group in CHANNELS:
        if metric == "settling_time_s":
            return "s", "s", 1.0
        if metric == "overshoot_pct":
            return "%", "%", 1.0
        return ("m/s", "m/s", 1.0) if group == "V" else ("rad", "deg", DEG)
    if group == "margins":
        if metric in _ANGLE_MARGINS:
            return "rad", "deg", DEG
        if metric in _RATE_MARGINS:
            return "rad/s", "deg/s", DEG
        if metric == "min":
            return "1", "1", 1.0
        return "m/s", "m/s", 1.0
    if group == "effort":
        return ("N^2 s", "N^2 s", 1.0) if metric == "thrust" else ("rad^2 s", "rad^2 s", 1.0)
    return "1", "1", 1.0


def _num(x: float | None, k: float = 1.0) -> str:
    return "-" if x is None else f"{x * k:.4g}"


def _md(rows: list[list[str]]) -> list[str]:
    head, *body = rows
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head), *("| " + " | ".join(r) + " |" for r in body)]


# -- compare: controllers ----------------------------------------------------------------------------


def controller_table(runs: Mapping[str, tuple[Any, Mapping[str, Any]]]) -> dict[str, Any]:
    """The JSON of ``flightsim compare``: per controller its end (reason, message) and its metrics,
    ``metrics`` the whole :func:`metrics_of` result and ``flat`` :func:`flat_metrics` of it (SI).
    ``runs`` maps a controller to (RunResult, metrics)."""
    return {
        "units": "SI (rad, rad/s, m/s, s; effort N^2 s and rad^2 s); see flightsim.analysis.compare",
        "controllers": {
            name: {
                "result": {"reason": res.reason.value, "message": res.message, "t_end_s": res.t_end},
                "flat": flat_metrics(m),
                "metrics": m,
            }
            for name, (res, m) in runs.items()
        },
    }


def format_controller_table(table: Mapping[str, Any], title: str, focus_uav: int) -> str:
    """Markdown: a summary of every controller (the focus UAV's tracking, every UAV's margins), then
    per UAV and channel every metric of every controller. Angles in degrees."""
    ctrls = table["controllers"]
    lines = [f"# {title}", "", "Angles in deg, V in m/s, times in s; RMSE and errors against the prefiltered "
             "reference (flightsim.analysis.metrics). `-`: undefined (a step that never settled, or too "
             "small for an overshoot).", ""]  # fmt: skip
    head = ["controller", "end"]
    for ch in CHANNELS:
        u = "m/s" if ch == "V" else "deg"
        head += [f"{ch} RMSE ({u})", f"{ch} max abs err ({u})"]
    head += ["min margin (normalised, all UAVs)", "breached"]
    rows = [head]
    for name, c in ctrls.items():
        f = c["flat"].get(str(focus_uav), {})
        r = [f"`{name}`", c["result"]["reason"]]
        for ch in CHANNELS:
            k = 1.0 if ch == "V" else DEG
            r += [_num(f.get(f"{ch}.rmse"), k), _num(f.get(f"{ch}.max_abs_error"), k)]
        mins = [u.get("margins.min") for u in c["flat"].values() if u.get("margins.min") is not None]
        r += [_num(min(mins)) if mins else "-", "yes" if any(u.get("breached") for u in c["flat"].values()) else "no"]
        rows.append(r)
    lines += [f"## Summary: UAV {focus_uav}", "", *_md(rows), ""]
    uavs = sorted({i for c in ctrls.values() for i in c["flat"]}, key=int)
    for i in uavs:
        lines += [f"## UAV {i}", ""]
        rows = [["channel", "metric", "unit", *(f"`{n}`" for n in ctrls)]]
        names = sorted({k for c in ctrls.values() for k in c["flat"].get(i, {})}, key=_order)
        for k in names:
            _, unit, scale = unit_of(k)
            group, _, metric = k.partition(".")
            rows.append(
                [group, metric or group, unit, *(_num(c["flat"].get(i, {}).get(k), scale) for c in ctrls.values())]
            )
        lines += [*_md(rows), ""]
    return "\n".join(lines)


def _order(name: str) -> tuple[int, int, str]:
    group, _, metric = name.partition(".")
    groups = [*CHANNELS, "margins", "effort", "breached"]
    g = groups.index(group) if group in groups else len(groups)
    m = CHANNEL_METRICS.index(metric) if metric in CHANNEL_METRICS else len(CHANNEL_METRICS)
    return g, m, metric


# -- compare-plants ----------------------------------------------------------------------------------


def plant_differences(m_jsbsim: Mapping[str, Any], m_analytic: Mapping[str, Any]) -> dict[str, Any]:
    """Per UAV and flat metric: ``{"jsbsim", "analytic", "difference"}`` (SI; difference = jsbsim -
    analytic, None when either is undefined)."""
    fj, fa = flat_metrics(m_jsbsim), flat_metrics(m_analytic)
    out: dict[str, Any] = {}
    for i in sorted(set(fj) | set(fa), key=int):
        a, b = fj.get(i, {}), fa.get(i, {})
        out[i] = {}
        for k in sorted(set(a) | set(b), key=_order):
            x, y = a.get(k), b.get(k)
            out[i][k] = {"jsbsim": x, "analytic": y, "difference": None if x is None or y is None else x - y}
    return out


def format_plant_differences(diff: Mapping[str, Any], title: str, results: Mapping[str, Any] | None = None) -> str:
    """Markdown: per UAV, every flat metric on JSBSim and on the analytic plant and their difference
    (JSBSim - analytic), angles in degrees. ``results`` maps a plant to its RunResult."""
    lines = [f"# {title}", ""]
    if results:
        lines += [f"- {p}: {r.reason.value}: {r.message}" for p, r in results.items()] + [""]
    lines += ["difference = JSBSim - analytic; angles in deg; `-`: undefined.", ""]
    for i, rows_in in diff.items():
        rows = [["channel", "metric", "unit", "JSBSim", "analytic", "difference"]]
        for k, v in rows_in.items():
            _, unit, scale = unit_of(k)
            group, _, metric = k.partition(".")
            rows.append(
                [
                    group,
                    metric or group,
                    unit,
                    _num(v["jsbsim"], scale),
                    _num(v["analytic"], scale),
                    _num(v["difference"], scale),
                ]
            )
        lines += [f"## UAV {i}", "", *_md(rows), ""]
    return "\n".join(lines)


# -- figures ---------------------------------------------------------------------------------------


def _merge(windows: list[tuple[float, float]]) -> list[tuple[float, float]]:
    out: list[tuple[float, float]] = []
    for a, b in sorted(windows):
        if out and a <= out[-1][1]:
            out[-1] = (out[-1][0], max(out[-1][1], b))
        else:
            out.append((a, b))
    return out


def plot_controller_overlay(logs: Mapping[str, Any], uav: int, path: str | Path, title: str) -> Path:
    """Fig. 5 style: phi, theta, psi (deg) of UAV ``uav`` for every controller (``logs`` maps a
    controller to its RunLog), with the prefiltered reference and the UAV's fault windows shaded."""
    from flightsim.analysis.plots import _STYLE, _figure_legend, _pyplot, fault_windows

    plt = _pyplot()
    path = Path(path)
    with plt.rc_context(_STYLE):
        fig, axes = plt.subplots(3, 1, figsize=(6.4, 6.4), sharex=True, layout="constrained")
        ref_log = next(iter(logs.values()))
        windows = _merge([w for ws in fault_windows(ref_log, uav).values() for w in ws])
        for ax, ch in zip(axes, ("phi", "theta", "psi")):
            for n, (name, log) in enumerate(logs.items()):
                st = log.uav(uav).state
                ax.plot(st.t, st[ch] * DEG, color=f"C{n % 10}", label=name)
            if ref_log.uav(uav).has("reference"):
                rf = ref_log.uav(uav).reference
                ax.plot(rf.t, rf[ch] * DEG, "k--", lw=0.9, label="reference")
            for n, (a, b) in enumerate(windows):
                ax.axvspan(a, b, color="tab:red", alpha=0.12, label="fault" if n == 0 else None)
            ax.set_ylabel({"phi": r"$\phi$", "theta": r"$\theta$", "psi": r"$\psi$"}[ch] + " (deg)")
        _figure_legend(fig, axes)  # below the axes, where it hides no line
        axes[-1].set_xlabel("t (s)")
        fig.suptitle(title, fontsize=9)
        path.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path)
        plt.close(fig)
    return path


def plot_plant_overlay(logs: Mapping[str, Any], out_dir: str | Path, title: str) -> list[Path]:
    """V, phi, theta, psi of every UAV on each plant (``logs`` maps a plant to its RunLog; solid
    JSBSim, dashed analytic; deg for angles) and their difference (JSBSim - analytic, on JSBSim's
    times). Returns the two files."""
    from flightsim.analysis.plots import _STYLE, _figure_legend, _pyplot

    plt = _pyplot()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    styles = {"jsbsim": "-", "analytic": "--"}
    names = list(logs)
    ids = sorted(set.intersection(*(set(log.uav_ids()) for log in logs.values())))
    files = []
    with plt.rc_context(_STYLE):
        fig, axes = plt.subplots(2, 2, figsize=(7.2, 5.4), sharex=True, layout="constrained")
        dfig, daxes = plt.subplots(2, 2, figsize=(7.2, 5.4), sharex=True, layout="constrained")
        for ax, dax, ch in zip(axes.flat, daxes.flat, CHANNELS):
            k = 1.0 if ch == "V" else DEG
            unit = "m/s" if ch == "V" else "deg"
            for i in ids:
                for p in names:
                    st = logs[p].uav(i).state
                    ax.plot(st.t, st[ch] * k, styles.get(p, ":"), color=f"C{(i - 1) % 10}", label=f"UAV{i} {p}")
                if len(names) == 2:
                    a, b = (logs[p].uav(i).state for p in names)
                    d = a[ch] - np.interp(a.t, b.t, b[ch])
                    dax.plot(a.t, (wrap(d) if ch != "V" else d) * k, color=f"C{(i - 1) % 10}", label=f"UAV{i}")
            ax.set_ylabel(f"{ch} ({unit})")
            dax.set_ylabel(f"{ch}: {names[0]} - {names[-1]} ({unit})")
        for a in (*axes[1], *daxes[1]):
            a.set_xlabel("t (s)")
        _figure_legend(fig, axes)  # one legend below each figure, where it hides no line
        _figure_legend(dfig, daxes)
        fig.suptitle(title, fontsize=9)
        dfig.suptitle(title + ": difference", fontsize=9)
        for f_, name in ((fig, "plants_states.png"), (dfig, "plants_difference.png")):
            p = out / name
            f_.savefig(p)
            plt.close(f_)
            files.append(p)
    return files


def write_json(path: str | Path, data: Any) -> Path:
    """``data`` as JSON (NaN-free, as metrics_of guarantees) at ``path``."""
    p = Path(path)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(json.dumps(data, indent=2, allow_nan=False, default=str))
    return p


__all__ = [
    "check_controllers",
    "compared_rate_fraction",
    "fraction_text",
    "controller_table",
    "faulty_uav",
    "flat_metrics",
    "fly",
    "format_controller_table",
    "format_plant_differences",
    "metrics_of",
    "plant_differences",
    "plot_controller_overlay",
    "plot_plant_overlay",
    "with_duration",
    "with_rate_fraction",
]
