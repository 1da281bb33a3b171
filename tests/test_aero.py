"""Forces and moments against a cited published reference case.

Reference: Beard & McLain's mavsim, mavsim_public/mavsim_python/launch_files/chap04/chap4_check.py
(parameter set of aerosonde_parameters.py, which uses C_D_p = 0): for u = 25 m/s, level, wings level,
de = -0.2, dr = 0.005, rho = 1.2682, m = 11 kg, g = 9.81, aero + gravity without the propeller:
f = [0.32100834, 0.20707328, 63.44373751] N, M = [0.00757391, 8.75643373, -0.21774998] N m.
"""

import dataclasses
import math

import pytest

from flightsim.aero import control_effectiveness, forces_moments, lift_coefficient_alpha, stall_sigma
from flightsim.airframe import load_airframe


@pytest.fixture
def mavsim_airframe():
    af = load_airframe("aerosonde")
    return dataclasses.replace(af, aero=dataclasses.replace(af.aero, C_Dp=0.0))


def test_chap4_reference_vector(mavsim_airframe):
    af = mavsim_airframe
    assert af.mass_kg == 11.0
    fx, fy, fz, l, m, n = forces_moments(af, 25.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.2, 0.005, 1.2682)
    fz += af.mass_kg * 9.81  # level attitude: gravity along body z
    assert fx == pytest.approx(0.32100834, abs=5e-9)
    assert fy == pytest.approx(0.20707328, abs=5e-9)
    assert fz == pytest.approx(63.44373751, abs=5e-9)
    assert l == pytest.approx(0.00757391, abs=5e-9)
    assert m == pytest.approx(8.75643373, abs=5e-9)
    assert n == pytest.approx(-0.21774998, abs=5e-9)


def test_project_drag_law_adds_parasitic_drag():
    af = load_airframe("aerosonde")
    fx, *_ = forces_moments(af, 25.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -0.2, 0.005, 1.2682)
    qS = 0.5 * 1.2682 * 25**2 * af.S_m2
    # at alpha = 0 the extra parasitic drag acts straight aft: fx drops by C_Dp qS
    assert fx == pytest.approx(0.32100834 - af.aero.C_Dp * qS, abs=1e-7)


def test_sideslip_enters_through_R3_transpose(mavsim_airframe):
    """With beta != 0, (7) rotates drag and side force by beta (wind axes, erratum E10)."""
    af = mavsim_airframe
    a = af.aero
    V, beta = 30.0, 0.1
    u, v = V * math.cos(beta), V * math.sin(beta)
    fx, fy, fz, *_ = forces_moments(af, u, v, 0.0, 0, 0, 0, 0, 0, 0, 1.2)
    qS = 0.5 * 1.2 * V * V * af.S_m2
    CD = a.C_Dp + a.C_L0**2 / (math.pi * a.oswald_e * af.aspect_ratio)
    CY = a.C_Yb * beta
    assert fx == pytest.approx(qS * (-math.cos(beta) * CD - math.sin(beta) * CY), rel=1e-12)
    assert fy == pytest.approx(qS * (-math.sin(beta) * CD + math.cos(beta) * CY), rel=1e-12)
    assert fz == pytest.approx(-qS * lift_coefficient_alpha(a, 0.0), rel=1e-12)


def test_stall_blend_limits():
    assert stall_sigma(0.0, 50, 0.47) < 1e-9
    assert stall_sigma(1.0, 50, 0.47) > 1 - 1e-9
    assert stall_sigma(-1.0, 50, 0.47) > 1 - 1e-9
    assert stall_sigma(0.47, 50, 0.47) == pytest.approx(0.5, abs=1e-6)
    assert math.isfinite(stall_sigma(math.pi, 50, 0.47))


def test_control_effectiveness_is_moment_per_deflection():
    af = load_airframe("aerosonde")
    qbar = 800.0
    C = control_effectiveness(af, qbar)
    V = math.sqrt(2 * qbar / 1.2)
    base = forces_moments(af, V, 0, 0, 0, 0, 0, 0, 0, 0, 1.2)
    for k, (da, de, dr) in enumerate([(0.01, 0, 0), (0, 0.01, 0), (0, 0, 0.01)]):
        moved = forces_moments(af, V, 0, 0, 0, 0, 0, da, de, dr, 1.2)
        dm = [moved[3 + i] - base[3 + i] for i in range(3)]
        for i in range(3):
            assert dm[i] == pytest.approx(C[i][k] * 0.01, abs=1e-9)


@pytest.mark.parametrize("alpha,beta", [(0.05, 0.08), (-0.1, 0.2), (0.3, -0.15)])
def test_forces_are_R3_transpose_of_wind_coefficients(alpha, beta):
    """(7): F = qS R3(alpha, beta)^T [-C_D, C_Y, -C_L], checked with the matrix of flightsim.frames."""
    import numpy as np

    from flightsim.aero import drag_coefficient_alpha
    from flightsim.frames import R3

    af = load_airframe("aerosonde")
    a = af.aero
    V, rho = 35.0, 1.2
    u, v, w = V * math.cos(alpha) * math.cos(beta), V * math.sin(beta), V * math.sin(alpha) * math.cos(beta)
    f = forces_moments(af, u, v, w, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, rho)[:3]
    qS = 0.5 * rho * V * V * af.S_m2
    CL = lift_coefficient_alpha(a, alpha)
    CD = drag_coefficient_alpha(a, alpha, af.aspect_ratio)
    CY = a.C_Yb * beta
    np.testing.assert_allclose(f, qS * R3(alpha, beta).T @ np.array([-CD, CY, -CL]), rtol=1e-12, atol=1e-12)
