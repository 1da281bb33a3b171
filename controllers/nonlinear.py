"""Baseline: traditional nonlinear (backstepping / dynamic-inversion) control, no adaptation and no
fault handling (``nonlinear``).

In the spirit of the paper's comparison [31]: O. Espen, S. Rune and K. Raymond, "Underactuated
waypoint tracking of a fixed-wing UAV," IFAC Proc., vol. 46, no. 30, pp. 126-133, 2015 (the
reference list's spelling; a model-based nonlinear cascade that inverts the known dynamics and
proves asymptotic stability with a quadratic Lyapunov function). The structure followed here,
:class:`flightsim.controllers._backstepping.CascadeController` with linear feedback, per UAV:

    e_V = V - V_r,   T = (V_r' - k_V e_V - f_V) / zeta_V                      (2), as (30) splits it
    e = lambda1 phi~_i + lambda2 sum_j a_ij (phi~_i - phi~_j)                 (25)
    w_c = shape(R2 [Euler_r' + (lambda2 sum_j a_ij phi~_j' - k_att e) / lambda_i])
    e_w = w - w_d (w_d the command-filtered w_c), v = e - xi (command-filter compensation)
    delta = B^-1 (w_d' - k_rate e_w - mu lambda_i R2^-T v + J0^-1 (w x J0 w) - J0^-1 N0)   (4), (10)

On the nominal model with ideal actuators the errors obey the linear dynamics e_V' = -k_V e_V,
v' = -k_att v + lambda_i R2^-1 e_w, e_w' = -k_rate e_w - mu lambda_i R2^-T v,
xi' = -k_att xi + lambda_i R2^-1 (w_d - w_c0), w_d' = (w_c - w_d) / tau
(tests/test_baselines.py compares closed-loop runs with their closed-form solution).

Simplified against [31]: Euler angles instead of quaternions, the paper's distributed error (25)
and speed loop instead of waypoint guidance, and a first-order command filter instead of the
analytic derivative of the virtual control. Nothing estimates faults, disturbances or model errors
(on JSBSim the model mismatch leaves steady offsets); the only constraint handling is the shaping
of the virtual rate command (``rate_command_fraction``, shared with ``fixed-time-ftc``).
"""

from __future__ import annotations

from flightsim.controllers import register
from flightsim.controllers._backstepping import CascadeController, CascadeGains


class NonlinearGains(CascadeGains):
    """Gains of ``nonlinear``: those of :class:`~flightsim.controllers._backstepping.CascadeGains`."""


@register("nonlinear")
class NonlinearController(CascadeController):
    """Backstepping with nominal dynamic inversion (see module docstring)."""

    GainsModel = NonlinearGains
