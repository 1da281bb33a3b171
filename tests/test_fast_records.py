"""The loop's faster paths give what the plain code gives: record literals in field order, the min
margin without the dict, the cheap finiteness check, ideal links and the reference's step value."""

import math
import random

import pytest

from conftest import margins_by_definition
from flightsim.control import Bounds, Message
from flightsim.margins import margin_check, margins, min_margin_of
from flightsim.network import LinkNetwork, LinkSpec
from flightsim.outcome import DIVERGED_RATE_RADPS, DIVERGED_SPEED_MPS, EndReason, check_state
from flightsim.plants.base import STATE_FIELDS, State
from flightsim.reference import REFERENCE_FIELDS, PiecewiseReference, Reference


def _state(rng: random.Random, **over: float) -> State:
    vals = {f: rng.uniform(-2.0, 2.0) for f in STATE_FIELDS}
    vals.update(V=rng.uniform(20.0, 60.0), h=100.0)
    vals.update(over)
    return State(**vals)


def test_record_literals_have_the_fields_in_order():
    rng = random.Random(1)
    s = _state(rng)
    assert list(s.as_dict()) == list(STATE_FIELDS)
    assert s.as_dict() == {f: getattr(s, f) for f in STATE_FIELDS}
    r = Reference(*(rng.random() for _ in REFERENCE_FIELDS))
    assert list(r.as_dict()) == list(REFERENCE_FIELDS)
    assert r.as_dict() == {f: getattr(r, f) for f in REFERENCE_FIELDS}


@pytest.mark.parametrize("seed", range(5))
def test_min_margin_is_the_definitions_minimum_bit_for_bit(seed):
    rng = random.Random(seed)
    b = Bounds(25.0, 55.0, 0.8, 0.6, 3.0, 2.0, 2.0, 1.5)
    for k in range(300):
        over = {}
        if k % 50 == 0:
            over = {rng.choice(["V", "phi", "p", "r"]): rng.choice([math.nan, math.inf, -math.inf, 1e300])}
        s = _state(rng, **over)
        a, m, want = min_margin_of(s, b), margins(s, b)["min"], margins_by_definition(s, b)["min"]
        assert a == want or (math.isnan(a) and math.isnan(want))
        assert m == want or (math.isnan(m) and math.isnan(want))


@pytest.mark.parametrize("seed", range(5))
def test_margin_check_is_min_margin_of_or_none_when_the_state_check_fails(seed):
    rng = random.Random(seed)
    b = Bounds(25.0, 55.0, 0.8, 0.6, 3.0, 2.0, 2.0, 1.5)
    check = margin_check(b)
    bad = [math.nan, math.inf, -math.inf, 1e300, -1e300, 0.0, -5.0]
    n_none = 0
    for k in range(600):
        over = {}
        if k % 3 == 0:  # a bad, extreme or boundary value in one field
            f = rng.choice(["V", "phi", "theta", "psi", "p", "q", "r", "north", "w", "h"])
            over = {f: rng.choice(bad)}
        if k % 7 == 0:  # at and just beyond the divergence limits
            over["V"] = rng.choice([DIVERGED_SPEED_MPS, math.nextafter(DIVERGED_SPEED_MPS, math.inf)])
            over["q"] = rng.choice([DIVERGED_RATE_RADPS, -math.nextafter(DIVERGED_RATE_RADPS, math.inf)])
        if k % 11 == 0:  # margins tied in value and of either sign of zero
            over.update(phi=rng.choice([0.0, -0.0, 0.8, -0.8]), theta=rng.choice([0.0, 0.6, -0.6]))
        s = _state(rng, **over)
        got = check(s)
        why = check_state(s)
        if got is None:  # the loop then asks _check_state and min_margin_of
            n_none += 1
            all_finite = all(math.isfinite(getattr(s, f)) for f in STATE_FIELDS)
            # None for every state _check_state stops on, and among the others only for a NaN or an
            # infinite V or h (not in its finiteness sum)
            assert why is not None or not all_finite
        else:
            want = min_margin_of(s, b)
            assert why is None
            assert got == want and math.copysign(1.0, got) == math.copysign(1.0, want)
    assert 100 < n_none < 500


def test_state_check_catches_what_the_term_wise_check_catches():
    rng = random.Random(2)
    assert check_state(_state(rng)) is None
    for f in ("north", "u", "phi", "r"):
        for bad in (math.nan, math.inf, -math.inf):
            assert check_state(_state(rng, **{f: bad}))[0] is EndReason.NON_FINITE
    # finite terms whose sum overflows are finite: not NON_FINITE (the slow look decides)
    why = check_state(_state(rng, north=1.7e308, east=1.7e308))
    assert why is None or why[0] is not EndReason.NON_FINITE


def test_ideal_links_deliver_as_the_general_path():
    nb = {1: [2], 2: [1]}
    net = LinkNetwork(nb, {(1, 2): LinkSpec(delay_ticks=1, loss_probability=0.0, down=((0.0, 0.01),))})
    assert net._links[(2, 1)].ideal and not net._links[(1, 2)].ideal
    for k in range(10):
        for i in (1, 2):
            net.send(k, Message(i, k * 0.002, (0.0, 0.0, float(k)), (0.0, 0.0, 0.0)))
    assert net.inbox(10, 1)[2].err[2] == 9.0 and net.ages(10, 1) == {2: 1}
    assert net.inbox(10, 2)[1].err[2] == 9.0 and net.lost(1, 2) == 5  # sent at t <= 0.01 s: down


def test_step_value_picks_the_segment_of_t():
    ref = PiecewiseReference([0.0, 5.0, 15.0], [(1.0,) * 4, (2.0,) * 4, (3.0,) * 4], (1.0,) * 4, (1.0,) * 4)
    cases = [(-1.0, 1.0), (0.0, 1.0), (2.0, 1.0), (5.0, 1.0), (5.0001, 2.0), (15.0, 2.0), (15.5, 3.0), (math.nan, 1.0)]
    for t, want in cases:
        assert ref.step_value(t)[0] == want


def test_an_inbox_is_a_snapshot():
    net = LinkNetwork({1: [2], 2: [1]})
    net.send(0, Message(2, 0.0, (1.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    box = net.inbox(1, 1)
    net.send(1, Message(2, 0.002, (2.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    assert net.inbox(2, 1)[2].err[0] == 2.0 and box[2].err[0] == 1.0  # the earlier mapping is unchanged
    assert list(net.inbox(3, 2)) == []
