"""The analytic plant (1)-(10): ballistic flight, rigid-body invariants, trim hold, actuators."""

import dataclasses
import math

import numpy as np
import pytest

from flightsim.actuators import ActuatorChannel
from flightsim.airframe import Actuator, load_airframe
from flightsim.atmosphere import G0, isa_density
from flightsim.plants.analytic import AnalyticPlant
from flightsim.plants.base import Command, Disturbance, InitialCondition
from flightsim.trim import trim

ZERO = Command(0.0, 0.0, 0.0, 0.0)


@pytest.fixture
def vacuum(monkeypatch):
    """No air: zero density, so no aerodynamic force or moment."""
    monkeypatch.setattr("flightsim.plants.analytic.isa_density", lambda h: 0.0)


def ic(**kw):
    base = dict(
        north=0.0,
        east=0.0,
        down=-100.0,
        u=0.0,
        v=0.0,
        w=0.0,
        phi=0.0,
        theta=0.0,
        psi=0.0,
        p=0.0,
        q=0.0,
        r=0.0,
        actuator=ZERO,
    )
    base.update(kw)
    return InitialCondition(**base)


def test_gravity_only_flight_is_the_ballistic_parabola(vacuum):
    """No aerodynamics, no thrust: p(t) = p0 + v0 t + g t^2 / 2 in NED (closed form)."""
    af = load_airframe("aerosonde")
    plant = AnalyticPlant(af, dt=0.002)
    th, ps = 0.3, 0.7  # body velocity (20, 0, 0) at this pitch and yaw
    plant.reset(ic(u=20.0, theta=th, psi=ps))
    v0 = 20.0 * np.array([math.cos(th) * math.cos(ps), math.cos(th) * math.sin(ps), -math.sin(th)])
    for _ in range(1500):
        s = plant.step(ZERO, Disturbance())
    t = s.t
    assert t == pytest.approx(3.0)
    expect = np.array([0, 0, -100.0]) + v0 * t + 0.5 * np.array([0, 0, G0]) * t * t
    np.testing.assert_allclose([s.north, s.east, s.down], expect, atol=1e-9)
    # attitude is untouched without moments
    assert (s.phi, s.theta, s.psi) == pytest.approx((0.0, th, ps), abs=1e-12)


def test_torque_free_rotation_conserves_momentum_and_energy(vacuum):
    """Euler's equations (4) without moments: |J w| and w.J w / 2 are invariant."""
    af = load_airframe("aerosonde")
    plant = AnalyticPlant(af, dt=0.002)
    plant.reset(ic(p=1.0, q=-0.5, r=0.8))
    J = np.array(af.inertia)
    w0 = np.array([1.0, -0.5, 0.8])
    H0, E0 = np.linalg.norm(J @ w0), 0.5 * w0 @ J @ w0
    for _ in range(2000):
        s = plant.step(ZERO, Disturbance())
    w = np.array([s.p, s.q, s.r])
    assert np.linalg.norm(J @ w) == pytest.approx(H0, rel=1e-9)
    assert 0.5 * w @ J @ w == pytest.approx(E0, rel=1e-9)
    assert not np.allclose(w, w0, atol=1e-3)  # it did tumble (Jx != Jy != Jz)


def test_disturbances_enter_as_accelerations(vacuum):
    """d_v adds to (2) and d_w to (4) directly (m/s^2 and rad/s^2, body axes)."""
    af = load_airframe("aerosonde")
    plant = AnalyticPlant(af, dt=0.002, gravity_mps2=0.0)
    plant.reset(ic())
    for _ in range(50):
        s = plant.step(ZERO, Disturbance(dv=(0.5, -0.3, 0.2)))
    t = s.t
    assert (s.u, s.v, s.w) == pytest.approx((0.5 * t, -0.3 * t, 0.2 * t), rel=1e-12)
    plant.reset(ic())
    for _ in range(50):
        s = plant.step(ZERO, Disturbance(dw=(0.1, 0.0, 0.0)))
    # the product of inertia Jxz couples a little pitch in (-Jxz p^2), hence rel 1e-6, not exact
    assert s.p == pytest.approx(0.1 * s.t, rel=1e-6)
    assert s.phi == pytest.approx(0.05 * s.t**2, rel=1e-6)


def test_trim_holds_level_flight_for_10_s():
    af = load_airframe("aerosonde")
    h0 = 150.0
    for V in (40.0, 60.0):
        tp = trim(af, V, isa_density(h0))
        plant = AnalyticPlant(af, dt=0.002)
        plant.reset(ic(down=-h0, u=tp.u, w=tp.w, theta=tp.theta, actuator=Command(tp.thrust, 0, tp.elevator, 0)))
        cmd = Command(tp.thrust, 0.0, tp.elevator, 0.0)
        for _ in range(5000):
            s = plant.step(cmd, Disturbance())
        assert s.t == pytest.approx(10.0)
        assert s.V == pytest.approx(V, abs=1e-6)
        assert s.h == pytest.approx(h0, abs=1e-4)
        assert s.theta == pytest.approx(tp.theta, abs=1e-8)
        assert s.north == pytest.approx(10.0 * V, rel=1e-8)
        assert max(abs(s.p), abs(s.q), abs(s.r), abs(s.phi), abs(s.east)) < 1e-8


def test_trim_against_mavsim_reference():
    """mavsim_public chap05 trim at Va = 25 m/s (set B, C_D_p = 0, g = 9.81, rho = 1.2682):
    u = 24.968743, w = 1.249755, theta = alpha = 0.0500112, de = -0.124778. mavsim trims with its
    propeller model (whose torque needs a little aileron and rudder); this solver has an ideal thrust
    force, so agreement is to 0.3 % (w) and 0.3 % (elevator), not to all digits."""
    af = load_airframe("aerosonde")
    af = dataclasses.replace(af, aero=dataclasses.replace(af.aero, C_Dp=0.0))
    tp = trim(af, 25.0, 1.2682, g=9.81)
    assert tp.u == pytest.approx(24.968743, rel=1e-5)
    assert tp.w == pytest.approx(1.249755, rel=3e-3)
    assert tp.theta == pytest.approx(0.0500112, rel=3e-3)
    assert tp.elevator == pytest.approx(-0.124778, rel=3e-3)


def test_airframe_flies_the_papers_speeds():
    """40-60 m/s need thrust well inside the limit, so there is margin to accelerate."""
    af = load_airframe("aerosonde")
    T_max = af.actuators["thrust"].hi
    for V in (40.0, 50.0, 60.0):
        tp = trim(af, V, isa_density(150.0))
        assert 0 < tp.thrust < 0.6 * T_max
        assert abs(tp.elevator) < math.radians(10)


def test_actuator_lag_rate_and_clip():
    dt = 0.002
    # pure lag: the Tustin first-order lag approaches 1 - exp(-wt) for a small step
    a = ActuatorChannel(Actuator(bandwidth_radps=50.0, rate_limit=1e9, lo=-1, hi=1), dt)
    a.reset(0.0)
    ys = [a.update(0.01) for _ in range(50)]
    t = dt * np.arange(1, 51)
    # Tustin sees the step as a ramp over the first sample: the response lags by dt/2
    np.testing.assert_allclose(ys, 0.01 * (1 - np.exp(-50 * (t - dt / 2))), atol=0.01 * 1e-2)
    # rate limit: a large step ramps at exactly the limit
    a = ActuatorChannel(Actuator(bandwidth_radps=1e4, rate_limit=1.0, lo=-1, hi=1), dt)
    a.reset(0.0)
    ys = [a.update(0.5) for _ in range(10)]
    np.testing.assert_allclose(ys, dt * np.arange(1, 11), rtol=1e-12)
    # clip: never beyond the limit, and flagged as saturated
    a = ActuatorChannel(Actuator(bandwidth_radps=1e4, rate_limit=1e9, lo=-0.2, hi=0.2), dt)
    a.reset(0.0)
    for _ in range(20):
        y = a.update(0.5)
    assert y == 0.2 and a.saturated
    assert a.update(0.0) < 0.2 and not a.saturated


def test_analytic_rejects_turbulence():
    from flightsim.scenario import Turbulence

    with pytest.raises(ValueError, match="turbulence"):
        AnalyticPlant(load_airframe("aerosonde"), 0.002, turbulence=Turbulence(model="dryden"))
