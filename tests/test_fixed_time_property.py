"""The fixed-time property as docs/controller.md measures it (flightsim.studies.fixed_time), on a
subset cheap enough for CI: one UAV on the analytic plant with the shipped gains, started off its
reference in one channel at a time, settles into the 0.5 deg / 0.5 m/s band before T_max of Lemma 1
(the tracking-error bounds computed from the gains), whatever the size of the error among those
the rate constraints allow, and without reaching a constraint."""

import pytest

from flightsim.controllers.fixed_time_ftc import FixedTimeGains, settling_bound
from flightsim.studies.common import paper_gains
from flightsim.studies.fixed_time import rate_floor_s, settle

GAINS = paper_gains()
T = settling_bound(FixedTimeGains.model_validate(GAINS))


def _settle(kind: str, size: float, duration: float = 14.0) -> tuple[float, str]:
    ts, res = settle(kind, size, GAINS, duration, "analytic")
    return ts, res.reason.value


@pytest.mark.parametrize(("kind", "sizes"), [("phi", (5.0, 40.0)), ("theta", (5.0, 40.0)), ("psi", (5.0, 30.0))])
def test_attitude_errors_settle_under_T_max_w(kind, sizes):
    times = []
    for size in sizes:
        assert rate_floor_s(kind, size) < T["T_max_w_error"]  # within reach of the rate bounds
        ts, end = _settle(kind, size)
        assert end == "finished"
        assert ts < T["T_max_w_error"], (kind, size, ts)
        times.append(ts)
    assert times[0] < times[1]  # rate-limited: a larger error takes longer, still under the bound


def test_speed_errors_settle_under_T_max_v():
    for dv in (-20.0, 20.0):
        ts, end = _settle("V", dv, duration=8.0)
        assert end == "finished" and ts < min(T["T_max_v_error"], 8.0), (dv, ts)
