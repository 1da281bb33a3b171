"""``flightsim report LOG [--json]``: the metrics of a log (flightsim.analysis.metrics) as tables,
one per UAV; angles in degrees on the table (SI in the JSON)."""

from __future__ import annotations

import math
from typing import Any

from flightsim.analysis.metrics import CHANNELS

_ANGLE_MARGINS = {"phi", "theta", "psi"}
_RATE_MARGINS = {"p", "q", "r"}


def _num(x: float | None, scale: float = 1.0, fmt: str = "{:.3g}") -> str:
    return "-" if x is None else fmt.format(x * scale)


def _table(rows: list[list[str]]) -> list[str]:
    widths = [max(len(r[c]) for r in rows) for c in range(len(rows[0]))]
    return ["  " + "  ".join(cell.ljust(w) for cell, w in zip(r, widths)).rstrip() for r in rows]


def format_report(m: dict[str, Any]) -> str:
    """The text report of :func:`flightsim.analysis.metrics.metrics_of`'s result."""
    run, res, d = m.get("run", {}), m.get("result", {}), m["definitions"]
    deg = math.degrees(1.0)
    ab = d["abs_band"]
    lines = [
        f"log {m['log']}: scenario {run.get('scenario_name', '?')}, plant {run.get('plant', '?')}, "
        f"controller {run.get('controller', '?')}; {res.get('reason', '?')}: {res.get('message', '')}",
        f"settling band {d['settling_band']} with abs_band V {ab['V']:g} m/s, angles "
        f"{ab['phi'] * deg:g}/{ab['theta'] * deg:g}/{ab['psi'] * deg:g} deg (phi/theta/psi); "
        f"RMSE {d['rmse']}; effort {d['effort']}; steady-state error {d['steady_state_error']}",
    ]
    for i, u in m["uavs"].items():
        lines.append(f"uav{i}")
        rows = [["channel", "unit", "settling_s", "overshoot_%", "ss_error", "rmse", "max_abs_err", "steps"]]
        for ch in CHANNELS:
            c = u["channels"].get(ch)
            if c is None:
                continue
            k = 1.0 if ch == "V" else deg
            settle = _num(c["settling_time_s"]) if c["settled"] else "not settled"
            rows.append(
                [
                    ch,
                    "m/s" if ch == "V" else "deg",
                    settle,
                    _num(c["overshoot_pct"]),
                    _num(c["steady_state_error"], k),
                    _num(c["rmse"], k),
                    _num(c["max_abs_error"], k),
                    str(len(c["steps"])),
                ]
            )
        if len(rows) > 1:
            lines += _table(rows)
        if u["margins"]:
            parts = []
            for k, v in u["margins"].items():
                if k == "min":
                    continue
                if k in _ANGLE_MARGINS or k in _RATE_MARGINS:
                    scale, unit = deg, "deg" if k in _ANGLE_MARGINS else "deg/s"
                else:
                    scale, unit = 1.0, "m/s"
                parts.append(f"{k} {_num(v['min'], scale)} {unit}{' BREACHED' if v['breached'] else ''}")
            mn = u["margins"].get("min", {})
            lines.append(
                "  min margin: "
                + ", ".join(parts)
                + f"; normalised {_num(mn.get('min'))} at t = {_num(mn.get('t_s'))} s"
                + f"; breached: {'yes' if u.get('breached') else 'no'}"
            )
        if u["effort"]:
            lines.append(
                "  effort: " + ", ".join(f"{k} {_num(v['integral_sq'])} {v['unit']}" for k, v in u["effort"].items())
            )
        if u["T_max_s"]:
            lines.append("  T_max (Lemma 1): " + ", ".join(f"{k} {_num(v)} s" for k, v in u["T_max_s"].items()))
            lines.append("    " + _tmax_note(u["T_max_s"], _duration(run)))
    return "\n".join(lines)


def _duration(run: dict[str, Any]) -> float | None:
    try:
        return float(run["duration_s"])
    except (KeyError, TypeError, ValueError):
        return None


def _tmax_note(T: dict[str, float | None], duration_s: float | None) -> str:
    """What the T_max numbers bound, from which gains, and which are vacuous for this run."""
    note = (
        "bounds on the time for the transformed errors (xi_v; e_w with the attitude errors) to reach a "
        "neighbourhood of 0, whatever the initial state: T = 1/(chi1 phi (p-1)) + 1/(chi2 phi (1-q)) with "
        "chi1 = min(c_v1 2^p_v, sigma_v) for V, min(2^p_phi min(K2, K4, kappa), sigma_w) for the attitude "
        "(chi2 likewise with c_v2, K3, K5, q); T_max_v/T_max_w count the adaptive estimation errors, so the "
        "leakage gains sigma enter the min; *_error: the tracking errors alone (estimation errors 0)"
    )
    if duration_s is not None:
        vac = [k for k, v in T.items() if v is not None and v > duration_s]
        if vac:
            note += f"; vacuous for this {duration_s:g} s run (longer than it): {', '.join(vac)}"
    return note
