"""Settling time against the size of the initial error (the fixed-time property, Lemma 1).

One UAV, no neighbours, constant references (no prefilter transient): the initial state differs
from the reference by an error of growing size, in speed and in each Euler angle, up to close to
the constraint bounds. Measured: the time after which the error stays inside a band (0.5 m/s,
0.5 deg), the minimum normalised constraint margin, and the bounds T_max of Lemma 1 computed from
the gains (`controllers.fixed_time_ftc.settling_bound`).

    python -m flightsim.studies.fixed_time [--plant analytic|jsbsim] [--json] [--gains JSON]
"""

from __future__ import annotations

import argparse
import json
import math

from controllers.fixed_time_ftc import FixedTimeGains, settling_bound
from flightsim.studies.common import fly, paper_gains, series, settling_time

V_REF = 50.0


def case(kind: str, size: float, gains: dict, duration: float = 20.0) -> dict:
    att = {"phi": 0.0, "theta": 0.0, "psi": 0.0}
    V0 = V_REF
    if kind == "V":
        V0 = V_REF + size
    else:
        att[kind] = size
    data = {
        "name": f"fixed_time_{kind}_{size:g}",
        "plant": "analytic",
        "duration_s": duration,
        "seed": 0,
        "uavs": [{"initial": {"position_m": {"north": 0.0, "east": 0.0, "height": 1500.0}, "speed_mps": V0}}],
        "graph": {"adjacency": [[0]], "leader": [1]},
        "reference": {
            "segments": [{"start_s": 0.0, "speed_mps": V_REF, "attitude_deg": att}],
            "initial": {"speed_mps": V_REF, "attitude_deg": att},  # no prefilter transient
        },
        "constraints": {"on_breach": "stop"},
        "controller": {"name": "fixed-time-ftc", "gains": {"fixed-time-ftc": gains}},
    }
    return data


def run(plant: str, gains: dict) -> list[dict]:
    rows = []
    sizes = {"V": [-20.0, -10.0, -5.0, -1.0, 1.0, 5.0, 10.0, 20.0, 30.0], "phi": [1.0, 5.0, 10.0, 20.0, 40.0, 55.0],
             "theta": [1.0, 5.0, 10.0, 20.0, 30.0], "psi": [1.0, 5.0, 10.0, 30.0, 90.0, 170.0]}  # fmt: skip
    for kind, vals in sizes.items():
        for size in vals:
            res, sink = fly(case(kind, size, gains), plant)
            t = series(sink, "/uav1/state", "t")
            x = series(sink, "/uav1/state", kind)
            ref = series(sink, "/uav1/reference", kind + "_step")
            n = min(len(x), len(ref))
            err = x[:n] - ref[:n]
            if kind != "V":
                err = [math.degrees((e + math.pi) % (2 * math.pi) - math.pi) for e in err]
            ts = settling_time(t[:n], err, 0.5)
            rows.append({"channel": kind, "initial_error": size, "unit": "m/s" if kind == "V" else "deg",
                         "settling_s": ts, "end": res.reason.value, "min_margin": res.min_margin[1]})  # fmt: skip
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plant", default="analytic", choices=("analytic", "jsbsim"))
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--gains", default="{}", help="JSON object overriding the committed fixed-time-ftc gains")
    a = ap.parse_args()
    gains = {**paper_gains(), **json.loads(a.gains)}
    rows = run(a.plant, gains)
    bound = settling_bound(FixedTimeGains.model_validate(gains))
    if a.json:
        print(json.dumps({"plant": a.plant, "T_max": bound, "rows": rows}, indent=1))
        return
    print(f"plant {a.plant}; T_max (s): " + ", ".join(f"{k} {v:.3g}" for k, v in bound.items()))
    print("| channel | initial error | settling time to 0.5 (s) | end | min normalised margin |")
    print("|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['channel']} | {r['initial_error']:g} {r['unit']} | {r['settling_s']:.2f} | {r['end']} | "
              f"{r['min_margin']:.3f} |")  # fmt: skip


if __name__ == "__main__":
    main()
