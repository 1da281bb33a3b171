"""Reference prefilter (exact derivatives), the next-tick network, faults and disturbances."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from flightsim.control import Message
from flightsim.disturbances import WindowedDisturbance
from flightsim.expressions import ExpressionError, parse_expression, parse_expressions
from flightsim.faults import ActuatorFaults, ChannelFault
from flightsim.network import NextTickNetwork
from flightsim.plants.base import ZERO_DISTURBANCE, Command
from flightsim.reference import PiecewiseReference


def make_ref():
    return PiecewiseReference(
        [0.0, 5.0, 12.0],
        [(60.0, 0.0, 0.0, 0.0), (60.0, 0.0, -0.17, 0.1), (60.0, 0.0, 0.0, 0.0)],
        (40.0, 0.0, 0.0, 0.0),
        (0.8, 1.5, 1.5, 1.5),
    )


def make_ramped_ref():
    return PiecewiseReference(
        [0.0, 5.0, 15.0],
        [(40.0, 0.0, 0.0, 0.0), (40.0, 0.17, 0.17, 0.17), (40.0, 0.0, 0.0, 0.17)],
        (38.0, 0.0, 0.0, 0.0),
        (0.8, 4.0, 4.0, 4.0),
        (1.5, 0.08, 0.08, 0.08),
    )


def assert_exact_derivatives(ref, times, h=1e-5):
    """First and second derivatives of every channel against central differences; returns the samples."""
    out = []
    for t in times:
        a, b, c = ref(t - h), ref(t), ref(t + h)
        for ch in ("V", "phi", "theta", "psi"):
            assert getattr(b, ch + "_dot") == pytest.approx((getattr(c, ch) - getattr(a, ch)) / (2 * h), abs=1e-6)
            fdd = (getattr(c, ch + "_dot") - getattr(a, ch + "_dot")) / (2 * h)
            assert getattr(b, ch + "_ddot") == pytest.approx(fdd, abs=1e-5)
        out.append(b)
    return out


def test_ramped_prefilter_derivatives_are_exact_and_rate_limited():
    ref = make_ramped_ref()
    for b in assert_exact_derivatives(ref, np.linspace(0.01, 23.9, 120)):
        assert abs(b.theta_dot) <= 0.08 + 1e-12 and abs(b.V_dot) <= 1.5 + 1e-12
    assert ref(14.9).theta == pytest.approx(0.17, abs=1e-6)  # settled at the step value
    assert ref(23.9).psi == pytest.approx(0.17, abs=1e-12)


def test_prefilter_starts_at_rest_at_its_initial_value():
    r = make_ref()(0.0)
    assert (r.V, r.V_dot, r.theta, r.theta_dot) == (40.0, 0.0, 0.0, 0.0)
    assert r.V_step == 60.0


def test_step_windows_are_left_open_right_closed():
    """Segment k holds on (t_k, t_k+1], as the paper's "5 s < t <= 15 s"."""
    ref = make_ref()
    assert ref(5.0).theta_step == 0.0 and ref(5.0 + 1e-9).theta_step == -0.17
    assert ref(12.0).theta_step == -0.17 and ref(12.001).theta_step == 0.0


def test_prefilter_derivatives_are_exact():
    assert len(assert_exact_derivatives(make_ref(), np.linspace(0.01, 17.9, 60))) == 60


def test_prefilter_solves_its_ode():
    """x'' = wn^2 (r - x) - 2 wn x' holds at every instant (critically damped 2nd order)."""
    ref = make_ref()
    for t in np.linspace(0.01, 17.99, 37):  # away from the step instants, where the input jumps
        r = ref(t)
        assert r.theta_ddot == pytest.approx(1.5**2 * (r.theta_step - r.theta) - 2 * 1.5 * r.theta_dot, abs=1e-12)
        assert r.V_ddot == pytest.approx(0.8**2 * (r.V_step - r.V) - 2 * 0.8 * r.V_dot, abs=1e-12)


def test_prefilter_settles_and_does_not_overshoot():
    ref = make_ref()
    ts = np.linspace(0, 12, 1201)
    th = np.array([ref(t).theta for t in ts])
    assert th.min() >= -0.17 - 1e-12  # critically damped: no overshoot
    assert ref(11.99).theta == pytest.approx(-0.17, abs=1e-4)


def test_next_tick_network_delivers_one_tick_late_and_only_to_neighbours():
    net = NextTickNetwork({1: [2], 2: [1, 3], 3: [2]})
    m1 = Message(1, 0.0, (0.1, 0.0, 0.0), (0.0, 0.0, 0.0))
    net.send(0, m1)
    assert net.inbox(0, 2) == {}  # not in the same tick
    assert net.inbox(1, 2) == {1: m1}
    assert net.inbox(1, 3) == {}  # 3 is not a neighbour of 1
    assert net.ages(1, 2) == {1: 1}
    assert net.ages(3, 2) == {1: 3}  # keeps the last message it got


def test_faults_inside_and_outside_window():
    f = ActuatorFaults([ChannelFault("elevator", "loss_of_effectiveness", 15.0, 18.0, rho=0.9)])
    c = Command(20.0, 0.01, 0.05, -0.02)
    assert f.apply(15.0, c) == c  # window is (15, 18]
    a = f.apply(16.0, c)
    assert a.elevator == 0.9 * 0.05 and (a.thrust, a.aileron, a.rudder) == (20.0, 0.01, -0.02)
    assert f.apply(18.0, c).elevator == 0.9 * 0.05
    assert f.apply(18.002, c) == c
    rec = f.effects(16.0, c, None).record()
    assert rec["elevator_rho"] == 0.9 and rec["elevator_bias"] == 0.0 and "elevator_stuck" not in rec
    assert all(rec[f"{ch}_rho"] == 1.0 for ch in ("thrust", "aileron", "rudder"))
    assert all(v in (1.0, 0.0) for v in f.effects(19.0, c, None).record().values())


def test_fault_kinds_combine_in_order():
    f = ActuatorFaults(
        [
            ChannelFault("thrust", "loss_of_effectiveness", 0.0, 10.0, rho=0.5),
            ChannelFault("thrust", "bias", 0.0, 10.0, bias=3.0),
        ]
    )
    assert f.apply(1.0, Command(20.0, 0, 0, 0)).thrust == 0.5 * 20.0 + 3.0
    stuck = ActuatorFaults([ChannelFault("rudder", "stuck", 0.0, 10.0, value=0.1)])
    assert stuck.apply(1.0, Command(0, 0, 0, -0.3)).rudder == 0.1


def test_paper_disturbance_expression():
    f = parse_expressions(["0.5*sin(3*t)", "0.3*cos(2*t)", "0.6*sin(2*t)", 0, 0, 0], restricted=True)
    d = WindowedDisturbance([(6.0, 15.0, f)])
    assert d.sample(6.0) is ZERO_DISTURBANCE and d.sample(15.01) is ZERO_DISTURBANCE
    t = 7.3
    # the same floats as Python evaluating the printed expressions (one compiled function)
    assert d.sample(t).dv == (0.5 * math.sin(3 * t), 0.3 * math.cos(2 * t), 0.6 * math.sin(2 * t))
    assert d.sample(15.0).dw == (0.0, 0.0, 0.0)


def test_overlapping_disturbance_terms_add_in_order():
    a = parse_expressions(["t", "-0.0", 1, "sin(t)", 0, "step(2)"], restricted=True)
    b = parse_expressions(["0.25*t", 2, "-1", 0, "cos(t)", "window(1, 3)"], restricted=True)
    d = WindowedDisturbance([(0.0, 4.0, a), (1.0, 10.0, b)])
    t = 2.5
    s = d.sample(t)
    assert s.dv == (0.0 + t + 0.25 * t, 0.0 + -0.0 + 2.0, 0.0 + 1.0 - 1.0)
    assert s.dw == (0.0 + math.sin(t) + 0.0, 0.0 + 0.0 + math.cos(t), 2.0)
    assert d.sample(0.5).dv == (0.5, 0.0, 1.0) and math.copysign(1.0, d.sample(0.5).dv[1]) == 1.0  # 0.0 + -0.0
    assert d.sample(7.0).dv == (0.25 * 7.0, 2.0, -1.0)
    assert d.sample(10.5) is ZERO_DISTURBANCE


@given(st.floats(-100, 100))
def test_expressions_evaluate_like_python_math(t):
    f = parse_expression("2*sin(t) - cos(0.5*t)/4 + step(1.5) * window(0, 3) + pi**2")
    expect = 2 * math.sin(t) - math.cos(0.5 * t) / 4 + (1.0 if t >= 1.5 else 0.0) * (1.0 if 0 < t <= 3 else 0.0)
    assert f(t) == expect + math.pi**2  # the same operations in the same order: the same float
    g = parse_expressions(["-t**3 + +t", 7, "t/2.5/(1 + cos(t))"])
    assert g(t) == (-(t**3) + t, 7.0, t / 2.5 / (1 + math.cos(t)))


@pytest.mark.parametrize("src", ["t.__class__", "open('x')", "[1, 2]", "x + 1", "t if t else 1", "lambda: 1", "t ** t"])
def test_expressions_reject_everything_else(src):
    with pytest.raises(ExpressionError):
        parse_expression(src)


@given(st.floats(-20, 20))
def test_expression_derivative_is_exact(t):
    from flightsim.expressions import parse_expression_with_derivative

    f, df = parse_expression_with_derivative("3 + 2*sin(0.5*t)*cos(t) - t**2/8 + 1/(2 + cos(t))")
    h = 1e-6
    assert df(t) == pytest.approx((f(t + h) - f(t - h)) / (2 * h), rel=1e-6, abs=1e-7)
    g, dg = parse_expression_with_derivative(4.5)
    assert g(t) == 4.5 and dg(t) == 0.0
