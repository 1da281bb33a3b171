"""Scaling functions of the paper, (23)/(24), (26)/(27), (28)/(29), and small vector helpers.

For an error x with time-varying bounds -F1(t) < x < F2(t) (F1, F2 > 0):

    xi  = x / ((F1 + x)(F2 - x))                                   (23), (26), (28)
    xi' = eta x' + mu
    eta = (F1 F2 + x^2) / ((F1 + x)^2 (F2 - x)^2)                  (24) with erratum E5
    mu  = -x [F1' F2 + F1 F2' + (F2' - F1') x] / ((F1 + x)^2 (F2 - x)^2)   (erratum E16: sign)

xi is finite exactly inside the bounds and grows without limit at them; at or beyond a bound it is
undefined, and :func:`scale` raises :class:`~flightsim.errors.ConstraintViolation` instead of
returning a number (nothing is clipped).
"""

from __future__ import annotations

import math

from flightsim.errors import ConstraintViolation


def scale(
    x: float, F1: float, F2: float, F1d: float = 0.0, F2d: float = 0.0, what: str = "x"
) -> tuple[float, float, float]:
    """(xi, eta, mu) of x within (-F1, F2); raises ConstraintViolation outside."""
    a = F1 + x
    b = F2 - x
    if not (a > 0.0 and b > 0.0) or not math.isfinite(x):
        raise ConstraintViolation(f"{what} = {x:.6g} reached its bound (-{F1:.6g}, {F2:.6g}); the scaling is undefined")
    D = a * b
    D2 = D * D
    xi = x / D
    eta = (F1 * F2 + x * x) / D2
    mu = -x * (F1d * F2 + F1 * F2d + (F2d - F1d) * x) / D2
    return xi, eta, mu


def sig(x: float, a: float) -> float:
    """sig(x)^a = |x|^a sign(x) (erratum E7)."""
    return math.copysign(abs(x) ** a, x) if x != 0.0 else 0.0


def norm(v: tuple[float, ...] | list[float]) -> float:
    return math.sqrt(sum(x * x for x in v))


def powvec(v: list[float], n: float, expo: float) -> list[float]:
    """v * ||v||^expo, with 0 at v = 0 (the terms K e ||e||^(2p-2) of (34), (54), (55))."""
    if n == 0.0:
        return [0.0] * len(v)
    f = n**expo
    return [x * f for x in v]


def matvec(M, v) -> list[float]:
    return [M[0][0] * v[0] + M[0][1] * v[1] + M[0][2] * v[2],
            M[1][0] * v[0] + M[1][1] * v[1] + M[1][2] * v[2],
            M[2][0] * v[0] + M[2][1] * v[1] + M[2][2] * v[2]]  # fmt: skip


def matTvec(M, v) -> list[float]:
    return [M[0][0] * v[0] + M[1][0] * v[1] + M[2][0] * v[2],
            M[0][1] * v[0] + M[1][1] * v[1] + M[2][1] * v[2],
            M[0][2] * v[0] + M[1][2] * v[1] + M[2][2] * v[2]]  # fmt: skip


def matmul(A, B) -> list[list[float]]:
    return [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def inv3(M) -> list[list[float]]:
    (a, b, c), (d, e, f), (g, h, i) = M
    A, B, C = e * i - f * h, -(d * i - f * g), d * h - e * g
    det = a * A + b * B + c * C
    if det == 0.0:
        raise ZeroDivisionError("singular 3x3 matrix")
    return [
        [A / det, -(b * i - c * h) / det, (b * f - c * e) / det],
        [B / det, (a * i - c * g) / det, -(a * f - c * d) / det],
        [C / det, -(a * h - b * g) / det, (a * e - b * d) / det],
    ]
