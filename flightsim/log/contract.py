"""The log contract: topics, their fields (SI units, radians) and JSON schemas.

Per UAV i (from 1):
- ``/uav{i}/state``: the plant state (flightsim.plants.base.State)
- ``/uav{i}/reference``: V, phi, theta, psi, their first and second derivatives, and the
  unsmoothed step values
- ``/uav{i}/command``: thrust and surfaces as the controller commands them
- ``/uav{i}/applied``: the same after faults, as they enter the actuators
- ``/uav{i}/actuator``: after actuator dynamics, as they reach the airframe over [t, t + dt)
- ``/uav{i}/margins``: distance of each state to its constraint bound (> 0 inside)
- ``/uav{i}/controller``: controller internals (fields depend on the controller)
- ``/uav{i}/fault``: the fault maps in force (flightsim.faults): per channel rho, bias and the
  stuck value, at the command (before the actuator) and at the surface (after it)
- ``/uav{i}/network``: per neighbour j, the age of the message held from j (ticks and s), whether
  the link from j is up, and how many of its messages were lost (flightsim.network)
- ``/events``: foxglove.Log entries, one per fault onset/end, disturbance start/end, link down/up,
  and one at the end of the run (flightsim.events)

Foxglove well-known topics (JSON payloads that validate against the official JSON schemas of the npm
package ``@foxglove/schemas``, vendored in ``flightsim/log/schemas/``; written by
:class:`flightsim.log.foxglove.FoxgloveSink`):
- ``/uav{i}/tf``: ``foxglove.FrameTransform`` world (ENU at the scenario origin) -> ``uav{i}/base_link`` (FLU)
- ``/uav{i}/fix``: ``foxglove.LocationFix`` (WGS84 latitude, longitude in deg, height above the ellipsoid in m)
- ``/scene``: ``foxglove.SceneUpdate`` drawing every aircraft in its ``uav{i}/base_link``
- ``/events``: ``foxglove.Log`` (above)

JSON schemas (:func:`schema_for`): every field has ONE ``type`` string, as Foxglove's JSON-schema
parser requires (a list of types makes it drop the channel): ``number`` for the documented
topics; for a controller's internals (``/uav{i}/controller``) and any other topic the type of the
field's value in the topic's first record (``number``, ``boolean`` or ``string``). A value that has
no meaning at some times is left out of the record then and its field is declared but not
``required``: ``{ch}_stuck`` / ``{ch}_surface_stuck`` of ``/uav{i}/fault`` while rho != 0, and
``age_from_{j}_ticks`` / ``age_from_{j}_s`` of ``/uav{i}/network`` before the first message from j
(the reader gives NaN). A non-finite number (the record at which a run diverges) is written as
JSON null, JSON having no NaN (flightsim.log.mcap_sink); Foxglove plots no point for it.

MCAP metadata ``run``: scenario path and content hash, plant, controller, seed, versions;
metadata ``result``: how the run ended. The scenario file is attached as ``scenario.yaml``.
"""

from __future__ import annotations

import functools
import importlib.resources
import json
import re
from typing import ClassVar

from flightsim.registry import Registry

STATE_DOC = {
    "t": "simulation time (s)",
    "north": "position north of the origin, NED (m)",
    "east": "position east of the origin, NED (m)",
    "down": "position below the origin, NED (m)",
    "h": "height above the origin's altitude (m)",
    "u": "air-relative velocity, body x (m/s)",
    "v": "air-relative velocity, body y (m/s)",
    "w": "air-relative velocity, body z (m/s)",
    "V": "airspeed (m/s)",
    "alpha": "angle of attack (rad)",
    "beta": "sideslip angle (rad)",
    "phi": "roll angle (rad)",
    "theta": "pitch angle (rad)",
    "psi": "yaw angle in [-pi, pi) (rad)",
    "p": "roll rate, body x (rad/s)",
    "q": "pitch rate, body y (rad/s)",
    "r": "yaw rate, body z (rad/s)",
}

_REF = {
    "V": "speed reference (m/s)",
    "phi": "roll reference (rad)",
    "theta": "pitch reference (rad)",
    "psi": "yaw reference (rad)",
}
REFERENCE_DOC = {"t": "simulation time (s)"}
for _k, _d in _REF.items():
    REFERENCE_DOC[_k] = _d + ", prefiltered"
for _k, _d in _REF.items():
    REFERENCE_DOC[_k + "_dot"] = "time derivative of the prefiltered " + _d + " per s"
for _k, _d in _REF.items():
    REFERENCE_DOC[_k + "_ddot"] = "second time derivative of the prefiltered " + _d + " per s"
for _k, _d in _REF.items():
    REFERENCE_DOC[_k + "_step"] = _d + ", the unsmoothed piecewise-constant step"

COMMAND_DOC = {
    "t": "simulation time (s)",
    "thrust": "thrust along body x (N)",
    "aileron": "aileron deflection (rad)",
    "elevator": "elevator deflection, trailing edge down positive (rad)",
    "rudder": "rudder deflection (rad)",
}

ACTUATOR_DOC = {
    **COMMAND_DOC,
    **{
        f"{ch}_saturated": f"1 when the {ch} actuator output sits at a position limit, else 0"
        for ch in ("thrust", "aileron", "elevator", "rudder")
    },
    # a propeller aircraft (JSBSim's motor and propeller; flightsim.plants.thrust): "thrust" is then
    # the thrust JSBSim's propeller produced
    "throttle_cmd": "throttle the thrust map gives for the thrust command (0..1; propeller aircraft)",
    "throttle": "throttle reaching the motor, after actuator and faults (0..1; propeller aircraft)",
    "propeller_speed_radps": "propeller speed (rad/s; propeller aircraft)",
    "motor_torque_nm": "motor shaft torque; reacts on the airframe about body x (N m; propeller aircraft)",
    "motor_current_a": "motor current (A; propeller aircraft)",
}
# an aircraft with split surfaces behind the aileron channel (interface.yaml split_surfaces: the
# Ultra Stick 25e's ailerons and flaps); "aileron" is then the roll-equivalent deflection they give
for _s, _d in (("aileron_left", "left aileron"), ("aileron_right", "right aileron"), ("flap_left", "left flap"),
               ("flap_right", "right flap")):  # fmt: skip
    ACTUATOR_DOC[_s] = f"{_d} position, trailing edge down positive (rad; split-surface aircraft)"
    ACTUATOR_DOC[_s + "_cmd"] = f"{_d} command from the mixer or the allocator (rad; split-surface aircraft)"
    ACTUATOR_DOC[_s + "_known_lost"] = f"1 once the allocator treats the {_d} as lost, else 0 (split-surface aircraft)"

MARGINS_DOC = {
    "t": "simulation time (s)",
    "V_min": "V - V_min (m/s)",
    "V_max": "V_max - V (m/s)",
    "phi": "phi_max - |phi| (rad)",
    "theta": "theta_max - |theta| (rad)",
    "psi": "psi_max - |psi| (rad)",
    "p": "p_max - |p| (rad/s)",
    "q": "q_max - |q| (rad/s)",
    "r": "r_max - |r| (rad/s)",
    "min": "smallest margin normalised by its bound (1 at the centre, 0 at the boundary)",
}

_CH = ("thrust", "aileron", "elevator", "rudder")
FAULT_DOC = {"t": "simulation time (s)"}
for _pre, _where in (("", "at the command, before the actuator"), ("surface_", "at the surface, after the actuator")):
    for _c in _CH:
        _u = "N" if _c == "thrust" else "rad"
        FAULT_DOC[f"{_c}_{_pre}rho"] = f"{_c} effectiveness rho {_where} (1 healthy; (12)/(16))"
        FAULT_DOC[f"{_c}_{_pre}bias"] = f"{_c} additive term {_where}, T_f / delta_f of (12)/(16) ({_u})"
        FAULT_DOC[f"{_c}_{_pre}stuck"] = f"{_c} held value {_where} when rho = 0, else left out ({_u})"

#: ``/uav{i}/network`` fields, per neighbour j (pattern -> doc).
NETWORK_DOC = {
    "t": "simulation time (s)",
    "age_from_{j}_ticks": "age of the message held from neighbour j (ticks; left out before the first)",
    "age_from_{j}_s": "age of the message held from neighbour j (s; left out before the first)",
    "link_from_{j}_up": "1 when messages sent now by j reach this UAV (link not down), else 0",
    "lost_from_{j}": "messages from j lost so far (random loss and down windows)",
}
_NETWORK_RE = re.compile(r"^(age_from|link_from|lost_from)_(\d+)(_ticks|_s|_up)?$")

_UAV_TOPICS = {
    "state": ("flightsim.State", "Plant state of one UAV (NED, body FRD, SI)", STATE_DOC),
    "reference": ("flightsim.Reference", "Reference signals (SI)", REFERENCE_DOC),
    "command": ("flightsim.Command", "Controller command (before faults)", COMMAND_DOC),
    "applied": ("flightsim.Command", "Command after faults, entering the actuators", COMMAND_DOC),
    "actuator": ("flightsim.Actuator", "Actuator outputs reaching the airframe", ACTUATOR_DOC),
    "margins": ("flightsim.Margins", "Margins to the state constraints (> 0 inside)", MARGINS_DOC),
    "fault": ("flightsim.Fault", "Actuator fault maps in force: out = rho * in + bias", FAULT_DOC),
    "network": ("flightsim.Network", "Messages held from each neighbour: age, link state, losses", NETWORK_DOC),
}


def _doc(doc: dict[str, str], key: str) -> str:
    if key in doc:
        return doc[key]
    m = _NETWORK_RE.match(key)
    if m:
        return doc.get(f"{m.group(1)}_{{j}}{m.group(3) or ''}", "").replace("neighbour j", f"neighbour {m.group(2)}")
    return ""


def _nullable(key: str) -> bool:
    """Fields that have no value at some times (a stuck value while rho != 0, a neighbour's age before
    its first message): the record leaves the key out then, and the schema does not require it."""
    return key.endswith("_stuck") or key.startswith("age_from_")


def _uav_fields(key: str, record: dict) -> list[str]:
    """Every field a ``/uav{i}/<key>`` topic can carry, given its first record (which may leave out
    the nullable ones): the fault topic's fixed set; per neighbour j named in the network record (by
    ``link_from_{j}_up``, always present) its four fields; else the record's keys."""
    if key == "fault":
        return list(FAULT_DOC)
    if key == "network":
        js = [m.group(2) for m in map(_NETWORK_RE.match, record) if m and m.group(1) == "link_from"]
        out = ["t"] + [f.replace("{j}", j) for j in js for f in NETWORK_DOC if f != "t"]
        return out + [k for k in record if k not in out]
    return list(record)


#: JSON schema ``type`` of a value of a generic record (one type per field, as Foxglove's parser takes).
_JSON_TYPES = ((bool, "boolean"), (int, "number"), (float, "number"), (str, "string"))


def json_type(topic: str, key: str, value: object) -> str:
    """The one JSON schema type of a generic topic's field, from its value in the topic's first record:
    ``boolean``, ``number`` or ``string``; None counts as a number (a non-finite number is written as
    null). Raises ValueError naming the topic and field for any other value (a list, a mapping)."""
    if value is None:
        return "number"
    for cls, name in _JSON_TYPES:
        if isinstance(value, cls):
            return name
    raise ValueError(f"topic {topic}: field {key}: expected a number, boolean or string, got {type(value).__name__}")


#: ``/uav{i}/<name>``: groups the UAV id and the name.
UAV_TOPIC_RE = _UAV_RE = re.compile(r"^/uav(\d+)/(\w+)$")

#: Per-UAV topics (``/uav{i}/<key>``) and global topics with a Foxglove well-known schema.
FOXGLOVE_UAV_TOPICS = {"tf": "foxglove.FrameTransform", "fix": "foxglove.LocationFix"}
FOXGLOVE_TOPICS = {"/scene": "foxglove.SceneUpdate", "/events": "foxglove.Log"}
#: Default rates of the derived Foxglove topics (Hz): the 3D panel is smooth at 100 Hz, the map needs little
#: (flightsim.log.foxglove decimates to them; the scenario checks ``log.decimation`` keys against them).
DEFAULT_RATES_HZ = {"tf": 100.0, "fix": 10.0, "scene": 1.0}


def foxglove_schema_name(topic: str) -> str | None:
    """The Foxglove schema name of a well-known topic (``foxglove.FrameTransform``...), else None."""
    if topic in FOXGLOVE_TOPICS:
        return FOXGLOVE_TOPICS[topic]
    m = _UAV_RE.match(topic)
    return FOXGLOVE_UAV_TOPICS.get(m.group(2)) if m else None


@functools.cache
def foxglove_schema(name: str) -> dict:
    """The vendored JSON schema of a Foxglove message (``foxglove.FrameTransform``...), from
    ``flightsim/log/schemas/<name>.json`` (package data; see the README there for version and licence)."""
    res = importlib.resources.files("flightsim.log") / "schemas" / f"{name}.json"
    return json.loads(res.read_text())


#: The per-UAV topics the loop writes (``/uav{i}/<name>``), in the order of the module docstring.
UAV_TOPICS = ("state", "reference", "command", "applied", "actuator", "margins", "controller", "fault", "network")


class DerivedTopic:
    """A per-UAV log topic of a user's, ``/uav{i}/<name>``, computed from the records of one of the loop's
    topics (``source``, a name of :data:`UAV_TOPICS`): each time ``/uav{i}/<source>`` gets a record (at
    its decimation), :meth:`derive` is given it and its record goes to ``/uav{i}/<name>`` at the same
    sim time (flightsim.log.derived). Registered in :data:`LOG_TOPICS` (``@register_log_topic("name")``,
    or a user's package under the entry-point group ``flightsim.log_topics``); docs/adding-a-log-topic.md.

    ``title``: the schema's title; ``doc``: field -> its description with its unit, every field the
    record carries (``t`` included): the JSON schema lists them, each a ``number``. An instance is made
    per UAV of a run (``uav``, from 1), so a topic that integrates or filters keeps its state on
    ``self``."""

    name: ClassVar[str] = ""
    source: ClassVar[str] = "state"
    title: ClassVar[str] = ""
    doc: ClassVar[dict[str, str]] = {}

    def __init__(self, uav: int) -> None:
        self.uav = uav

    def derive(self, record: dict[str, float]) -> dict[str, float]:
        """The topic's record (the fields of ``doc``, ``t`` included) from the source's record."""
        raise NotImplementedError


def _topic_problem(obj: object) -> str | None:
    if not (isinstance(obj, type) and issubclass(obj, DerivedTopic)):
        return f"{getattr(obj, '__qualname__', obj)!r} is not a flightsim.log.contract.DerivedTopic subclass"
    if obj.source not in UAV_TOPICS:
        return f"source: expected one of the loop's topics {UAV_TOPICS}, got {obj.source!r}"
    if "t" not in obj.doc:
        return "doc: expected the record's fields with their units, t (s) among them"
    return None


#: The users' per-UAV topics: name -> :class:`DerivedTopic` subclass (none ship: the loop's own topics are
#: :data:`UAV_TOPICS`, written by its phases). Every other module asks this table: the sink that writes
#: them (flightsim.log.derived), :func:`schema_for`, the reader (it reads any topic).
LOG_TOPICS: Registry[type[DerivedTopic]] = Registry("log topic", "flightsim.log_topics", _topic_problem)


def register_log_topic(name: str):
    """Class decorator: register a :class:`DerivedTopic` subclass as ``/uav{i}/<name>`` (sets its ``name``);
    a name of the loop's or of a Foxglove topic is refused."""

    def deco(cls: type[DerivedTopic]) -> type[DerivedTopic]:
        if name in UAV_TOPICS or name in FOXGLOVE_UAV_TOPICS:
            raise ValueError(f"log topic {name!r}: a topic the loop or the Foxglove writer writes already")
        cls.name = name
        return LOG_TOPICS.register(name, cls)

    return deco


def uav_topic(i: int, name: str) -> str:
    """The topic ``/uav{i}/<name>`` of UAV ``i`` (from 1)."""
    return f"/uav{i}/{name}"


def schema_for(topic: str, record: dict) -> tuple[str, dict]:
    """Schema name and JSON schema of a topic, given its first record: a Foxglove well-known schema,
    the documented fields (every field the topic can carry, the nullable ones not required), or the
    record's fields typed from their values (:func:`json_type`). One ``type`` per field (module
    docstring)."""
    fox = foxglove_schema_name(topic)
    if fox is not None:
        return fox, foxglove_schema(fox)
    m = _UAV_RE.match(topic)
    if m and m.group(2) in _UAV_TOPICS:
        name, title, doc = _UAV_TOPICS[m.group(2)]
        keys = _uav_fields(m.group(2), record)
        props = {k: {"type": "number", "description": _doc(doc, k)} for k in keys}
        required = [k for k in keys if not _nullable(k)]
    elif m and m.group(2) in LOG_TOPICS:  # a user's derived topic: its documented fields
        kind = LOG_TOPICS.get(m.group(2))
        name, title = (
            "flightsim." + "".join(w.title() for w in kind.name.split("_")),
            kind.title or f"Signals of {topic}",
        )
        props = {k: {"type": "number", "description": d} for k, d in kind.doc.items()}
        required = list(kind.doc)
    else:
        name, title = "flightsim." + topic.strip("/").replace("/", "."), f"Signals of {topic}"
        props = {k: {"type": json_type(topic, k, v)} for k, v in record.items()}
        required = list(record)
    return name, {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": title,
        "type": "object",
        "properties": props,
        "required": required,
    }
