"""Generator of the JSBSim aircraft file ``aircraft/<name>/<name>.xml`` from ``airframe.yaml``.

The YAML file is the single source of truth; the XML is generated from it and shipped, and a test
checks that regenerating gives exactly the shipped file, so every number the two plants share is
provably the same. Regenerate with ``python -m flightsim.jsbsim_model [name]`` (``--check`` only
compares).

What the generated model contains (JSBSim v2.0 layout; units converted here, at the JSBSim boundary,
with exact constants; every number is written with ``repr`` so it round-trips bit for bit):

- ``metrics``: wing area, span and chord in ft; aerodynamic reference point, eye point and visual
  reference point all at the CG (so JSBSim adds no (AERORP - CG) x F moment).
- ``mass_balance``: the inertia in slug ft^2 with ``negated_crossproduct_inertia="false"`` and
  ``ixz = +Jxz`` so that J13 = J31 = -Jxz as in the paper's (5); the empty weight in lb chosen so
  that JSBSim's mass (weight times its ``lbtoslug = 1 / 32.174049``) is exactly the airframe's mass.
- ``ground_reactions``: empty (the simulation loop stops at h <= 0 itself).
- ``flight_control``: command properties ``fcs/<channel>-cmd-<unit>`` and one ``<actuator>`` per
  channel (lag = bandwidth in rad/s, rate limit, clip at the limits) writing ``fcs/<channel>-act-<unit>``,
  followed by the surface fault of :mod:`flightsim.faults`: an ``<fcs_function>`` rho * actuator + bias
  (properties ``fcs/<channel>-fault-rho``, ``fcs/<channel>-fault-bias-<unit>``, 1 and 0 unless a fault
  is placed at the surface) clipped to the same limits, writing ``fcs/<channel>-surface-rad``
  (``fcs/thrust-out-n``), which the forces and moments read. Thrust is in N, surfaces in rad.
- ``external_reactions``: the thrust, a body-x force at the CG whose magnitude is a ``<function>``
  converting the thrust actuator output from N to lbf; a body-frame force and a body-frame moment
  for the paper's disturbances (the plant writes m d_v in lbf and J d_w in lbf ft at run time).
- ``aerodynamics``: the build-up of :mod:`flightsim.aero` in wind axes DRAG/SIDE/LIFT (JSBSim turns
  [-D, Y, -L] into body axes with Tw2b = R3^T, the paper's (7)) and body moments ROLL/PITCH/YAW.
  Static lift and drag come from tables in alpha over [-180, 180] deg: C_L(alpha) sampled from
  :func:`flightsim.aero.lift_coefficient_alpha`, C_D(alpha) = (1 - sigma) C_D,polar + sigma 2 sin^2
  alpha (the polar of :func:`flightsim.aero.drag_coefficient_alpha` blended with the same
  :func:`flightsim.aero.stall_sigma` into a flat plate past stall). The grid is fine enough that,
  for |alpha| < 12 deg, linear interpolation agrees with the analytic functions to better than
  1e-4 (``tests/test_jsbsim_plant.py``). Rate and control terms are separate functions.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from xml.sax.saxutils import escape

from flightsim.aero import drag_coefficient_alpha, lift_coefficient_alpha, stall_sigma
from flightsim.airframe import SURFACES, Airframe, aircraft_dir, load_airframe
from flightsim.geometry import FT_M  # 1 ft in m (exact), re-exported: the unit conversions below

# -- exact unit conversions (the only place feet, pounds and slugs appear, with the plant) ----------
LBF_N = 4.4482216152605  #: 1 lbf in N (exact)
SLUGFT2_KGM2 = 1.3558179483314  #: 1 slug ft^2 in kg m^2 (also 1 lbf ft in N m)
LBFFT_NM = LBF_N * FT_M  #: 1 lbf ft in N m (= SLUGFT2_KGM2 to rounding)
SLUG_KG = LBF_N / FT_M  #: 1 slug in kg (1 lbf s^2 / ft)
#: JSBSim's own slug-to-lb factor (FGJSBBase::slugtolb); its mass is emptywt / JSBSIM_SLUGTOLB.
JSBSIM_SLUGTOLB = 32.174049

#: JSBSim property names the generated model declares (commands, actuator outputs, coefficients).
CMD = {"thrust": "fcs/thrust-cmd-n", **{s: f"fcs/{s}-cmd-rad" for s in SURFACES}}
ACT = {"thrust": "fcs/thrust-act-n", **{s: f"fcs/{s}-act-rad" for s in SURFACES}}
LIM = {"thrust": "fcs/thrust-cmd-limited-n", **{s: f"fcs/{s}-cmd-limited-rad" for s in SURFACES}}
#: Surface faults (flightsim.faults, ``at: surface``): per channel the map rho * actuator + bias,
#: written by the plant (rho 1, bias 0 when healthy), and its output, what reaches the airframe.
FAULT_RHO = {"thrust": "fcs/thrust-fault-rho", **{s: f"fcs/{s}-fault-rho" for s in SURFACES}}
FAULT_BIAS = {"thrust": "fcs/thrust-fault-bias-n", **{s: f"fcs/{s}-fault-bias-rad" for s in SURFACES}}
SURF = {"thrust": "fcs/thrust-out-n", **{s: f"fcs/{s}-surface-rad" for s in SURFACES}}
#: The thrust channel of a propeller aircraft (airframe ``propulsion:``): the same chain as the ideal
#: thrust's (command, limiter, actuator, surface fault) on the throttle (0..1); its output is JSBSim's
#: engine throttle ``fcs/throttle-pos-norm``, the motor voltage over the battery voltage.
THROTTLE = {
    "cmd": "fcs/throttle-cmd-norm",
    "lim": "fcs/throttle-cmd-limited-norm",
    "act": "fcs/throttle-act-norm",
    "rho": "fcs/throttle-fault-rho",
    "bias": "fcs/throttle-fault-bias-norm",
    "out": "fcs/throttle-pos-norm",
}
#: JSBSim's propulsion outputs read by the plant (engine 0): thrust (lbf), propeller speed (rpm),
#: the motor's shaft torque reacting on the airframe (lbf ft; FGPropeller's "propeller-torque" is
#: -sense * engine power / Omega), the power the propeller absorbs (lbf ft/s), motor current (A).
PROPULSION_OUT = {
    "thrust": "propulsion/engine/thrust-lbs",
    "rpm": "propulsion/engine/propeller-rpm",
    "torque": "propulsion/engine/propeller-torque-ftlb",
    "current": "propulsion/engine/current-amperes",
    "power": "propulsion/engine/propeller-power-ftlbps",
    "advance_ratio": "propulsion/engine/advance-ratio",
}
#: Advance-ratio grid of the propeller tables: 0 to 2.5 in steps of 0.02 (linear interpolation of
#: the quadratic fits errs by h^2/8 |2 c2| <= 1.1e-5 in C_T, 1.7e-6 in C_Q).
J_STEP, J_MAX = 0.02, 2.5


def channel_properties(af: Airframe) -> dict[str, dict[str, str]]:
    """Per role (cmd, lim, act, rho, bias, out) the property of each channel of ``af``'s model: the
    module's CMD, LIM, ACT, FAULT_RHO, FAULT_BIAS, SURF, with the thrust channel on the throttle for
    a propeller aircraft."""
    out = {"cmd": dict(CMD), "lim": dict(LIM), "act": dict(ACT), "rho": dict(FAULT_RHO), "bias": dict(FAULT_BIAS),
           "out": dict(SURF)}  # fmt: skip
    if af.propulsion is not None:
        for role, name in THROTTLE.items():
            out[role]["thrust"] = name
    return out


CL_ALPHA = "aero/coefficient/CL_alpha"
CD_ALPHA = "aero/coefficient/CD_alpha"
THRUST_FORCE = "thrust"
DIST_FORCE = "disturbance-force"
DIST_MOMENT = "disturbance-moment"

#: Alpha grid of the C_L and C_D tables, deg: (start, stop, step) segments, stop excluded except
#: for the last. 0.5 deg in the linear range (interpolation error of the quadratic polar
#: h^2/8 |C_D''| ~ 1.4e-5), 0.25 deg through the stall break (the blend sigma changes over about
#: 1/M = 1.1 deg), coarser past stall where the flat plate is smooth.
ALPHA_GRID_DEG: tuple[tuple[float, float, float], ...] = (
    (-180.0, -90.0, 10.0),
    (-90.0, -40.0, 2.0),
    (-40.0, -34.0, 1.0),
    (-34.0, -20.0, 0.25),
    (-20.0, 20.0, 0.5),
    (20.0, 34.0, 0.25),
    (34.0, 40.0, 1.0),
    (40.0, 90.0, 2.0),
    (90.0, 180.0, 10.0),
)


def alpha_grid_rad() -> list[float]:
    """The table breakpoints (rad), strictly increasing, from -pi to pi inclusive."""
    pts: list[float] = []
    for a0, a1, h in ALPHA_GRID_DEG:
        n = int(round((a1 - a0) / h))
        pts.extend(math.radians(a0 + i * h) for i in range(n))
    pts.append(math.radians(ALPHA_GRID_DEG[-1][1]))
    pts[0], pts[-1] = -math.pi, math.pi
    return pts


def drag_table_coefficient(af: Airframe, alpha: float) -> float:
    """Static C_D(alpha) of the JSBSim table: the analytic polar blended into 2 sin^2(alpha) with
    the stall weight sigma (the analytic model has no stall drag rise; a modelled difference)."""
    a = af.aero
    s = stall_sigma(alpha, a.stall_M, a.stall_alpha0_rad)
    return (1.0 - s) * drag_coefficient_alpha(a, alpha, af.aspect_ratio) + s * 2.0 * math.sin(alpha) ** 2


def lift_table_coefficient(af: Airframe, alpha: float) -> float:
    """Static C_L(alpha) of the JSBSim table (the analytic function, sampled)."""
    return lift_coefficient_alpha(af.aero, alpha)


def _f(x: float) -> str:
    """A float written so that it parses back to exactly the same double."""
    x = float(x)
    if x == 0.0:
        return "0.0"
    return repr(x)


class _Xml:
    """A tiny indenting XML writer (deterministic output)."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.depth = 0

    def line(self, text: str) -> None:
        self.lines.append("  " * self.depth + text)

    def open(self, tag: str, **attrs: str) -> None:
        self.line(f"<{tag}{_attrs(attrs)}>")
        self.depth += 1

    def close(self, tag: str) -> None:
        self.depth -= 1
        self.line(f"</{tag}>")

    def leaf(self, tag: str, text: str, **attrs: str) -> None:
        self.line(f"<{tag}{_attrs(attrs)}>{escape(text)}</{tag}>")

    def comment(self, text: str) -> None:
        self.line(f"<!-- {text} -->")


def _attrs(attrs: dict[str, str]) -> str:
    return "".join(f' {k.rstrip("_")}="{escape(v)}"' for k, v in attrs.items())


def _location(x: _Xml, name: str | None = None) -> None:
    kw = {"name": name} if name else {}
    x.open("location", unit="IN", **kw)
    for c in "xyz":
        x.leaf(c, "0.0")
    x.close("location")


def _direction_x(x: _Xml) -> None:
    """A ``<direction>`` along body x (1, 0, 0)."""
    x.open("direction")
    x.leaf("x", "1.0")
    x.leaf("y", "0.0")
    x.leaf("z", "0.0")
    x.close("direction")


def _product(x: _Xml, name: str, description: str, factors: list[tuple[str, str]]) -> None:
    """A named function: the product of ``factors`` (("property", name) or ("value", number))."""
    x.open("function", name=name)
    x.leaf("description", description)
    x.open("product")
    for kind, v in factors:
        x.leaf(kind, v)
    x.close("product")
    x.close("function")


def _table_function(x: _Xml, name: str, description: str, rows: list[tuple[float, float]]) -> None:
    x.open("function", name=name)
    x.leaf("description", description)
    x.open("table")
    x.leaf("independentVar", "aero/alpha-rad", lookup="row")
    x.open("tableData")
    for a, v in rows:
        x.line(f"{_f(a)} {_f(v)}")
    x.close("tableData")
    x.close("table")
    x.close("function")


def _propulsion(x: _Xml, af: Airframe) -> None:
    """``<propulsion>``: JSBSim's brushless DC motor (FGBrushLessDCMotor: current (V - rpm / KV) / R,
    torque (current - i0) / KV with a dead band |current| < i0) driving a fixed-pitch ``<propeller>``
    whose C_THRUST(J) and C_POWER(J) = 2 pi C_Q(J) tables sample the published fits; at the CG,
    along body x; the rotor inertia integrates its speed and the motor torque reacts on the airframe."""
    pr = af.propulsion
    assert pr is not None
    m = pr.motor
    x.comment("motor and propeller: mavsim's published model, computed by JSBSim")
    x.open("propulsion")
    x.open("engine", name="motor")
    x.open("brushless_dc_motor", name="motor")
    x.leaf("maxvolts", _f(m.battery_v), unit="VOLTS")
    x.leaf("velocityconstant", _f(m.kv_rpm_per_v))
    x.leaf("coilresistance", _f(m.resistance_ohm), unit="OHMS")
    x.leaf("noloadcurrent", _f(m.no_load_current_a), unit="AMPERES")
    x.close("brushless_dc_motor")
    x.open("thruster", name="propeller")
    x.open("propeller", name="propeller")
    x.leaf("ixx", _f(pr.rotor_ixx_kgm2 / SLUGFT2_KGM2), unit="SLUG*FT2")
    x.leaf("diameter", _f(m.diameter_m / FT_M), unit="FT")
    x.leaf("numblades", "2")
    n = int(round(J_MAX / J_STEP))
    for name, fn in (
        ("C_THRUST", m.thrust_coefficient),
        ("C_POWER", lambda J: 2.0 * math.pi * m.torque_coefficient(J)),
    ):
        x.open("table", name=name, type="internal")
        x.open("tableData")
        for i in range(n + 1):
            J = i * J_STEP
            x.line(f"{_f(J)} {_f(fn(J))}")
        x.close("tableData")
        x.close("table")
    x.close("propeller")
    _location(x)
    x.open("orient", unit="DEG")
    for c in ("roll", "pitch", "yaw"):
        x.leaf(c, "0.0")
    x.close("orient")
    x.leaf("sense", _f(pr.sense))
    x.close("thruster")
    x.close("engine")
    x.close("propulsion")


def generate_xml(airframe: Airframe) -> str:
    """The JSBSim aircraft file (text) for ``airframe``; see the module docstring."""
    af = airframe
    a = af.aero
    x = _Xml()
    names = channel_properties(af)
    cmd_p, lim_p, act_p, rho_p, bias_p, out_p = (names[k] for k in ("cmd", "lim", "act", "rho", "bias", "out"))
    src = f"aircraft/{af.path.parent.name}/{af.path.name}"
    lines_head = [
        '<?xml version="1.0"?>',
        f"<!-- GENERATED by flightsim.jsbsim_model from {src}: do not edit by hand.",
        f"     Regenerate with: python -m flightsim.jsbsim_model {af.name}",
        "     Units: ft, lbf, slug ft^2 (converted from the SI airframe file with exact constants).",
        "     Frames: structural x aft, y right, z up; all reference points at the CG. -->",
    ]
    x.open("fdm_config", name=af.name, version="2.0", release="BETA")

    x.open("fileheader")
    x.leaf("author", "flightsim (generated)")
    x.leaf("description", f"{af.name}: generated from {src} by flightsim.jsbsim_model")
    x.leaf("version", "1")
    x.close("fileheader")

    # -- metrics ---------------------------------------------------------------------------------
    x.open("metrics")
    x.leaf("wingarea", _f(af.S_m2 / (FT_M * FT_M)), unit="FT2")
    x.leaf("wingspan", _f(af.b_m / FT_M), unit="FT")
    x.leaf("chord", _f(af.c_m / FT_M), unit="FT")
    x.leaf("htailarea", "0.0", unit="FT2")
    x.leaf("htailarm", "0.0", unit="FT")
    x.leaf("vtailarea", "0.0", unit="FT2")
    x.leaf("vtailarm", "0.0", unit="FT")
    for name in ("AERORP", "EYEPOINT", "VRP"):
        _location(x, name)
    x.close("metrics")

    # -- mass and inertia ------------------------------------------------------------------------
    x.comment("negated_crossproduct_inertia=false with ixz = +Jxz gives J13 = J31 = -Jxz (paper (5))")
    x.open("mass_balance", negated_crossproduct_inertia="false")
    x.leaf("ixx", _f(af.Jx / SLUGFT2_KGM2), unit="SLUG*FT2")
    x.leaf("iyy", _f(af.Jy / SLUGFT2_KGM2), unit="SLUG*FT2")
    x.leaf("izz", _f(af.Jz / SLUGFT2_KGM2), unit="SLUG*FT2")
    x.leaf("ixy", "0.0", unit="SLUG*FT2")
    x.leaf("ixz", _f(af.Jxz / SLUGFT2_KGM2), unit="SLUG*FT2")
    x.leaf("iyz", "0.0", unit="SLUG*FT2")
    x.comment(f"mass {_f(af.mass_kg)} kg: emptywt = mass in slug times JSBSim's slugtolb {JSBSIM_SLUGTOLB}")
    x.leaf("emptywt", _f(af.mass_kg / SLUG_KG * JSBSIM_SLUGTOLB), unit="LBS")
    _location(x, "CG")
    x.close("mass_balance")

    x.comment("no contact points: the simulation loop stops the run at h <= 0")
    x.line("<ground_reactions/>")

    # -- external forces -------------------------------------------------------------------------
    if af.propulsion is not None:
        _propulsion(x, af)
    x.open("external_reactions")
    if af.propulsion is None:
        x.comment("thrust: body x at the CG; magnitude = thrust after the surface fault (N) converted to lbf")
        x.open("force", name=THRUST_FORCE, frame="BODY")
        _product(
            x,
            f"external_reactions/{THRUST_FORCE}/magnitude-lbs",
            f"thrust (lbf) = {SURF['thrust']} (N) / 4.4482216152605",
            [("property", SURF["thrust"]), ("value", _f(1.0 / LBF_N))],
        )
        _location(x)
        _direction_x(x)
        x.close("force")
    x.comment("disturbance force m d_v (body axes): the plant sets magnitude = 1 and x, y, z in lbf")
    x.open("force", name=DIST_FORCE, frame="BODY")
    _location(x)
    _direction_x(x)
    x.close("force")
    x.comment("disturbance moment J d_w (body axes): the plant sets magnitude-lbsft = 1 and l, m, n in lbf ft")
    x.open("moment", name=DIST_MOMENT, frame="BODY")
    _direction_x(x)
    x.close("moment")
    x.close("external_reactions")

    # -- actuators -------------------------------------------------------------------------------
    x.open("flight_control", name=f"{af.name} actuators")
    thr = "the throttle 0..1" if af.propulsion is not None else "thrust in N"
    x.comment(f"commands written by the plant every step ({thr}, surfaces in rad)")
    for ch in ("thrust", *SURFACES):
        if ch == "thrust" and af.propulsion is not None:
            continue  # fcs/throttle-cmd-norm is JSBSim's own (one per engine)
        x.leaf("property", cmd_p[ch], value="0.0")
    x.comment("surface faults (flightsim.faults, at: surface): output = rho * actuator + bias, set by the plant")
    for ch in ("thrust", *SURFACES):
        x.leaf("property", rho_p[ch], value="1.0")
        x.leaf("property", bias_p[ch], value="0.0")
    x.open("channel", name="actuators")
    for ch in ("thrust", *SURFACES):
        prop = ch == "thrust" and af.propulsion is not None
        spec = af.propulsion.throttle if prop else af.actuators[ch]
        unit = "throttle 0..1, 1/s" if prop else "N, N/s" if ch == "thrust" else "rad, rad/s"
        # the command is limited to the actuator's range before its dynamics, as a servo's input is;
        # without it the lag and rate-limiter states wind up beyond the clip (flightsim.actuators)
        x.open("pure_gain", name=f"fcs/{ch}-command-limiter")
        x.leaf("input", cmd_p[ch])
        x.leaf("gain", "1.0")
        x.open("clipto")
        x.leaf("min", _f(spec.lo))
        x.leaf("max", _f(spec.hi))
        x.close("clipto")
        x.leaf("output", lim_p[ch])
        x.close("pure_gain")
        x.open("actuator", name=f"fcs/{ch}-actuator")
        x.leaf("description", f"{ch}: first-order lag (rad/s), rate limit, clip ({unit})")
        x.leaf("input", lim_p[ch])
        x.leaf("lag", _f(spec.bandwidth_radps))
        x.leaf("rate_limit", _f(spec.rate_limit))
        x.open("clipto")
        x.leaf("min", _f(spec.lo))
        x.leaf("max", _f(spec.hi))
        x.close("clipto")
        x.leaf("output", act_p[ch])
        x.close("actuator")
        x.open("fcs_function", name=f"fcs/{ch}-surface-fault")
        x.leaf("description", f"{ch} reaching the airframe: rho * actuator + bias, inside the stops ({unit})")
        x.open("function")
        x.open("sum")
        x.open("product")
        x.leaf("property", rho_p[ch])
        x.leaf("property", act_p[ch])
        x.close("product")
        x.leaf("property", bias_p[ch])
        x.close("sum")
        x.close("function")
        x.open("clipto")
        x.leaf("min", _f(spec.lo))
        x.leaf("max", _f(spec.hi))
        x.close("clipto")
        x.leaf("output", out_p[ch])
        x.close("fcs_function")
    x.close("channel")
    x.close("flight_control")

    # -- aerodynamics ----------------------------------------------------------------------------
    x.open("aerodynamics")
    grid = alpha_grid_rad()
    _table_function(
        x,
        CL_ALPHA,
        "static lift coefficient C_L(alpha): flightsim.aero.lift_coefficient_alpha sampled",
        [(al, lift_table_coefficient(af, al)) for al in grid],
    )
    _table_function(
        x,
        CD_ALPHA,
        "static drag coefficient C_D(alpha): quadratic polar blended by stall_sigma into 2 sin^2(alpha)",
        [(al, drag_table_coefficient(af, al)) for al in grid],
    )
    qS = [("property", "aero/qbar-psf"), ("property", "metrics/Sw-sqft")]
    qSb = [*qS, ("property", "metrics/bw-ft")]
    qSc = [*qS, ("property", "metrics/cbarw-ft")]
    beta = ("property", "aero/beta-rad")
    alpha = ("property", "aero/alpha-rad")
    bp = [("property", "aero/bi2vel"), ("property", "velocities/p-aero-rad_sec")]
    br = [("property", "aero/bi2vel"), ("property", "velocities/r-aero-rad_sec")]
    cq = [("property", "aero/ci2vel"), ("property", "velocities/q-aero-rad_sec")]
    da, de, dr = (("property", out_p[s]) for s in SURFACES)

    def v(c: float) -> tuple[str, str]:
        return ("value", _f(c))

    def axis(name: str, terms: list[tuple[str, str, list[tuple[str, str]]]]) -> None:
        x.open("axis", name=name)
        for fname, desc, factors in terms:
            _product(x, fname, desc, factors)
        x.close("axis")

    x.comment("forces in wind axes: JSBSim applies Tw2b = R3^T to [-DRAG, SIDE, -LIFT] (paper (7))")
    axis(
        "DRAG",
        [
            ("aero/force/D_alpha", "qbar S C_D(alpha)", [*qS, ("property", CD_ALPHA)]),
            ("aero/force/D_q", "qbar S C_Dq c/(2V) q", [*qS, v(a.C_Dq), *cq]),
            ("aero/force/D_de", "qbar S C_Dde de", [*qS, v(a.C_Dde), de]),
        ],
    )
    axis(
        "SIDE",
        [
            ("aero/force/Y_0", "qbar S C_Y0", [*qS, v(a.C_Y0)]),
            ("aero/force/Y_beta", "qbar S C_Yb beta", [*qS, v(a.C_Yb), beta]),
            ("aero/force/Y_p", "qbar S C_Yp b/(2V) p", [*qS, v(a.C_Yp), *bp]),
            ("aero/force/Y_r", "qbar S C_Yr b/(2V) r", [*qS, v(a.C_Yr), *br]),
            ("aero/force/Y_da", "qbar S C_Yda da", [*qS, v(a.C_Yda), da]),
            ("aero/force/Y_dr", "qbar S C_Ydr dr", [*qS, v(a.C_Ydr), dr]),
        ],
    )
    axis(
        "LIFT",
        [
            ("aero/force/L_alpha", "qbar S C_L(alpha)", [*qS, ("property", CL_ALPHA)]),
            ("aero/force/L_q", "qbar S C_Lq c/(2V) q", [*qS, v(a.C_Lq), *cq]),
            ("aero/force/L_de", "qbar S C_Lde de", [*qS, v(a.C_Lde), de]),
        ],
    )
    x.comment("moments in body axes about the CG (AERORP = CG)")
    axis(
        "ROLL",
        [
            ("aero/moment/l_0", "qbar S b C_l0", [*qSb, v(a.C_l0)]),
            ("aero/moment/l_beta", "qbar S b C_lb beta", [*qSb, v(a.C_lb), beta]),
            ("aero/moment/l_p", "qbar S b C_lp b/(2V) p", [*qSb, v(a.C_lp), *bp]),
            ("aero/moment/l_r", "qbar S b C_lr b/(2V) r", [*qSb, v(a.C_lr), *br]),
            ("aero/moment/l_da", "qbar S b C_lda da", [*qSb, v(a.C_lda), da]),
            ("aero/moment/l_dr", "qbar S b C_ldr dr", [*qSb, v(a.C_ldr), dr]),
        ],
    )
    axis(
        "PITCH",
        [
            ("aero/moment/m_0", "qbar S c C_m0", [*qSc, v(a.C_m0)]),
            ("aero/moment/m_alpha", "qbar S c C_ma alpha", [*qSc, v(a.C_ma), alpha]),
            ("aero/moment/m_q", "qbar S c C_mq c/(2V) q", [*qSc, v(a.C_mq), *cq]),
            ("aero/moment/m_de", "qbar S c C_mde de", [*qSc, v(a.C_mde), de]),
        ],
    )
    axis(
        "YAW",
        [
            ("aero/moment/n_0", "qbar S b C_n0", [*qSb, v(a.C_n0)]),
            ("aero/moment/n_beta", "qbar S b C_nb beta", [*qSb, v(a.C_nb), beta]),
            ("aero/moment/n_p", "qbar S b C_np b/(2V) p", [*qSb, v(a.C_np), *bp]),
            ("aero/moment/n_r", "qbar S b C_nr b/(2V) r", [*qSb, v(a.C_nr), *br]),
            ("aero/moment/n_da", "qbar S b C_nda da", [*qSb, v(a.C_nda), da]),
            ("aero/moment/n_dr", "qbar S b C_ndr dr", [*qSb, v(a.C_ndr), dr]),
        ],
    )
    x.close("aerodynamics")
    x.close("fdm_config")
    return "\n".join(lines_head + x.lines) + "\n"


def model_path(name: str) -> Path:
    """Where the shipped JSBSim file of aircraft ``name`` lives: ``aircraft/<name>/<name>.xml``."""
    return aircraft_dir(name) / f"{name}.xml"


def main(argv: list[str] | None = None) -> int:
    """``python -m flightsim.jsbsim_model [name] [--check]``: write (or compare) the XML file."""
    ap = argparse.ArgumentParser(prog="python -m flightsim.jsbsim_model", description=__doc__.splitlines()[0])
    ap.add_argument("name", nargs="?", default="aerosonde", help="aircraft name (default aerosonde)")
    ap.add_argument("--check", action="store_true", help="only check that the shipped file is up to date")
    args = ap.parse_args(argv)
    text = generate_xml(load_airframe(args.name))
    path = model_path(args.name)
    if args.check:
        ok = path.is_file() and path.read_text() == text
        print(f"{path}: {'up to date' if ok else 'OUT OF DATE (regenerate)'}")
        return 0 if ok else 1
    path.write_text(text)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
