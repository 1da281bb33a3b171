"""The simulation loop, written once: N UAVs in lockstep at dt (docs/architecture.md draws a tick).

:class:`Simulation` composes the run's parts, an :class:`flightsim.assembly.Assembly` (built from the
scenario there, or passed in), and a log sink; :meth:`Simulation.run` steps them tick by tick. A tick
k (t = k dt) runs these phases, each a method of :class:`_Tick`, in this order:

1. ``reference_at``: the reference at t (evaluated a block of ticks at a time), the bounds at t
2. ``emit_events``: the scheduled ``/events`` entries in effect from t
3. ``check_states``: every UAV's state at t checked (finite, not diverged, above ground, inside
   its constraints) and logged with its margins; a failed check ends the run here
4. ``run_laws``: every UAV's law on its inbox (a message sent during tick k arrives at k + 1 at the
   earliest, so every inbox is read before any UAV sends)
5. ``send_and_apply_faults``: per UAV its broadcast and its faults (the command-placed maps turn
   command into applied), and its network record as of its turn
6. ``log_commands``: per UAV its network, fault, reference, command, applied and controller
   records, in the order the previous phase went; then a law, broadcast or fault model that raised
   ends the run (``go_on``)
7. ``step_plants``: every plant stepped over [t, t + dt) with its applied command, disturbance and
   surface faults, then its state and actuator read back and logged

The run ends with an :class:`flightsim.outcome.EndReason`, printed by the CLI and logged as metadata
and as the last ``/events`` entry; the sink is closed in every case, so the log opens.
"""

from __future__ import annotations

import math
import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

from flightsim.assembly import Assembly
from flightsim.errors import ConstraintViolation
from flightsim.events import ERROR, INFO, log_entry
from flightsim.events import TOPIC as EVENTS_TOPIC
from flightsim.faults import NO_FAULT_EFFECTS, FaultEffects
from flightsim.log.contract import UAV_TOPICS, uav_topic
from flightsim.log.derived import with_derived_topics
from flightsim.log.sink import LogSink, row_writer
from flightsim.margins import MARGIN_RECORD_FIELDS, margin_check, margins, margins_row, min_margin_of
from flightsim.outcome import EndReason, RunResult, check_state
from flightsim.plants.base import COMMAND_RECORD_FIELDS, STATE_FIELDS, ChannelEffects, Command
from flightsim.plants.thrust import PROPULSION_FIELDS
from flightsim.reference import REFERENCE_RECORD_FIELDS
from flightsim.scenario import LoadedScenario

__all__ = ["REFERENCE_BLOCK_TICKS", "UAV_TOPICS", "EndReason", "RunResult", "Simulation"]

#: The loop evaluates the reference this many ticks at a time (PiecewiseReference.block).
REFERENCE_BLOCK_TICKS = 256


class Simulation:
    """One run of a scenario: the loop over its parts, an :class:`Assembly` (per UAV a plant, a
    controller, its faults and disturbance; the network, the reference, the bounds, the scheduled
    events), into a log sink (``sink`` here or in :meth:`run`). ``parts``: a scenario, whose parts
    :class:`Assembly` builds with ``build`` (``plant``, ``controller``, ``network``, ``aircraft``,
    ``instrument``, ``reference``: see there), or an Assembly already built. The parts the loop steps
    are attributes here too: ``plants``, ``controllers``, ``faults``, ``network``; ``dt`` (s) and
    ``ticks``, its clock."""

    def __init__(self, parts: LoadedScenario | Assembly, sink: LogSink | None = None, **build: Any) -> None:
        if isinstance(parts, Assembly):
            if build:
                raise TypeError(f"Simulation: {sorted(build)} build the parts, which are given already built")
        else:
            parts = Assembly(parts, **build)
        self.parts = parts
        self.sink = sink
        self.plants, self.controllers, self.faults = parts.plants, parts.controllers, parts.faults
        self.network = parts.network
        self.dt, self.ticks = parts.dt, parts.ticks

    def run(self, progress: Callable[[int], None] | None = None, sink: LogSink | None = None) -> RunResult:
        """Run to the end (or to the first stop), logging into ``sink`` (default: the constructor's).
        The sink is closed in every case, so a run cut short by an error or Ctrl-C still leaves a
        readable log; the error is then re-raised (KeyboardInterrupt is turned into
        EndReason.INTERRUPTED). ``progress(k)`` is called every 250 ticks."""
        sink = sink if sink is not None else self.sink
        if sink is None:
            raise ValueError("Simulation.run: no log sink (give one to the constructor or to run)")
        sink = with_derived_topics(sink)  # the users' log topics (flightsim.log.contract.LOG_TOPICS), if any
        parts = self.parts
        sink.metadata("run", parts.run_metadata())
        if parts.loaded.text:
            sink.attach("scenario.yaml", parts.loaded.text.encode(), "application/yaml")
        tick = _Tick(parts, sink)
        error: BaseException | None = None
        k, t = 0, 0.0
        with _sigint_flag() as interrupted:
            try:
                tick.reset()  # the plants' and controllers' reset: Ctrl-C or an error here still ends the log
                for k in range(self.ticks + 1):
                    if interrupted[0]:
                        raise KeyboardInterrupt
                    t = k * self.dt
                    ref = tick.reference_at(k, t)
                    tick.emit_events(k, t)
                    if not tick.check_states(k, t) or k == self.ticks:
                        break
                    cmds, law_error = tick.run_laws(k, t, ref)
                    tick.send_and_apply_faults(k, t, ref, cmds)
                    tick.log_commands(k, t, ref, cmds)
                    if not tick.go_on(t, law_error):
                        break
                    tick.step_plants(k, t)
                    if progress is not None and k % 250 == 0:
                        progress(k)
            except KeyboardInterrupt:
                tick.reason, tick.msg = EndReason.INTERRUPTED, f"interrupted by the user at t = {t:.3f} s"
            except BaseException as e:  # recorded in the log, then re-raised
                tick.reason, tick.msg, error = EndReason.ERROR, f"{type(e).__name__}: {e} at t = {t:.3f} s", e
            finally:
                try:
                    tick.finish(k, t)
                finally:
                    try:
                        sink.close()
                    finally:
                        for p in parts.plants:
                            p.close()
        if error is not None:
            raise error
        return RunResult(tick.reason, t, k, tick.msg, tick.min_margin)


@contextmanager
def _sigint_flag() -> Iterator[list[bool]]:
    """Ctrl-C (SIGINT) sets ``flag[0]``, which the loop checks at the start of each tick, so that no
    KeyboardInterrupt can cut a log record in half; a second Ctrl-C interrupts at once. Installed only
    where Ctrl-C would raise KeyboardInterrupt (the main thread, the default handler), not where a
    caller ignores or handles it; the previous handler is restored on exit."""
    flag = [False]
    old = None
    if threading.current_thread() is threading.main_thread() and (
        signal.getsignal(signal.SIGINT) is signal.default_int_handler
    ):

        def on_sigint(signum: int, frame: object) -> None:
            if flag[0]:
                raise KeyboardInterrupt
            flag[0] = True

        old = signal.signal(signal.SIGINT, on_sigint)
    try:
        yield flag
    finally:
        if old is not None:
            signal.signal(signal.SIGINT, old)


class _Tick:
    """The phases of a tick over one run's objects, with what they carry from tick to tick (the
    states, the applied commands, the reference block, the smallest margins, the end reason). Per UAV
    (index ``idx`` in ``parts.ids``) each topic's name, decimation factor and the sink's row writer
    are looked up once (flightsim.log.sink.row_writer)."""

    def __init__(self, parts: Assembly, sink: LogSink) -> None:
        self.parts, self.sink = parts, sink
        ids = parts.ids
        self.ids, self.n_uav, self.ticks = ids, len(ids), parts.ticks
        self.plants, self.ctrls, self.net = parts.plants, parts.controllers, parts.network
        self.faults, self.dists = parts.faults, parts.disturbances
        self.t0_ns, self.src = parts.t0_ns, parts.scenario_file
        self.events, self.next_event = parts.events, 0
        self.stop_on_breach = parts.sc.constraints.on_breach == "stop"
        self.min_margin = dict.fromkeys(ids, math.inf)
        self.reason, self.msg = EndReason.FINISHED, ""
        dec = parts.decimation
        self.writers = {
            name: [(uav_topic(i, name), dec[uav_topic(i, name)], row_writer(sink, uav_topic(i, name))) for i in ids]
            for name in UAV_TOPICS
        }
        # every plant advanced, then read (Plant.steps_in_phases; see step_plants)
        self.phased = all(p.steps_in_phases for p in self.plants)
        self.advances = [p.advance for p in self.plants] if self.phased else []
        self.no_fault = [f.identity for f in self.faults]  # (FaultModel.identity: no map, no position read)
        self.has_nbrs = [bool(parts.neighbours[i]) for i in ids]
        self.tel_rows = [c.telemetry_row for c in self.ctrls]  # (Controller.telemetry_row)
        # the actuator record's fields per UAV, from the plant's first saturated map (its channels)
        self.act_fields: list[tuple[str, ...] | None] = [None] * len(ids)
        self.prop_rows = [p.thrust_map is not None for p in self.plants]  # (Plant.propulsion_row)
        self.split_rows = [False] * len(ids)  # (Plant.split_surface_row; set with act_fields)
        self.fault_cache: list[tuple[object, dict]] = [(None, {})] * len(ids)
        self.schedule, self.const_bounds = parts.schedule, parts.schedule.constant
        self.ref_block = parts.reference.block  # (ReferenceSignal.block)
        self.refs: list = []
        self.ref_start = self.ref_end = 0
        self.bounds = self.schedule.at(0.0)[0]
        self.check = margin_check(self.bounds)
        self.states: list = []
        self.applied: list[Command] = []
        self.surfaces: list[ChannelEffects] = []
        self.effects: list[FaultEffects] = []
        self.net_rows: list[dict | None] = []
        self.send_error: BaseException | None = None
        self.failed: BaseException | None = None

    def reset(self) -> None:
        """Every plant reset to its initial condition, every controller to its state and the reference
        at t = 0."""
        parts = self.parts
        self.states = [p.reset(ic) for p, ic in zip(self.plants, parts.ics)]
        ref0 = parts.reference(0.0)
        for c, s in zip(self.ctrls, self.states):
            c.reset(s, ref0)

    def reference_at(self, k: int, t: float):
        """The reference at tick k (the next block of references when this one is used up: the same
        floats as reference(t)); the bounds at t when they vary."""
        if k >= self.ref_end:
            self.refs = self.ref_block(k, min(REFERENCE_BLOCK_TICKS, self.ticks + 1 - k), self.parts.dt)
            self.ref_start, self.ref_end = k, k + len(self.refs)
        if not self.const_bounds:
            self.bounds = self.schedule.at(t)[0]
            self.check = margin_check(self.bounds)
        self.ref_rec = None
        return self.refs[k - self.ref_start]

    def emit_events(self, k: int, t: float) -> None:
        """The scheduled ``/events`` entries in effect from tick k (flightsim.events)."""
        events, n = self.events, len(self.events)
        while self.next_event < n and events[self.next_event].tick <= k:
            e = events[self.next_event]
            self.sink.write(EVENTS_TOPIC, t, log_entry(self.t0_ns, t, e.level, e.message, e.name, self.src, e.line))
            self.next_event += 1

    def check_states(self, k: int, t: float) -> bool:
        """Every UAV's state at t checked and logged (state, margins); False when one ends the run
        (the UAVs up to it are logged)."""
        check, b, min_margin = self.check, self.bounds, self.min_margin
        st_writers, mg_writers = self.writers["state"], self.writers["margins"]
        for idx, i in enumerate(self.ids):
            s = self.states[idx]
            mg_min = check(s)
            if mg_min is None:  # something is wrong with s: the plain functions say what
                why, mg_min = check_state(s), min_margin_of(s, b)
            else:
                why = None
            if mg_min < min_margin[i]:
                min_margin[i] = mg_min
            topic, every, wr = st_writers[idx]
            if k % every == 0 or why:
                wr(topic, t, STATE_FIELDS, s.as_row())
            topic, every, wr = mg_writers[idx]
            if k % every == 0:
                wr(topic, t, MARGIN_RECORD_FIELDS, margins_row(t, s, b))
            if why is not None:
                self.reason, self.msg = why[0], f"uav{i}: {why[1]} at t = {t:.3f} s"
                return False
            if mg_min <= 0.0 and self.stop_on_breach:
                mg = margins(s, b)
                worst = min((v, key) for key, v in mg.items() if key not in ("min",))
                self.reason = EndReason.CONSTRAINT_BREACHED
                self.msg = f"uav{i}: constraint on {worst[1]} breached at t = {t:.3f} s (margin {worst[0]:.4g})"
                return False
        return True

    def run_laws(self, k: int, t: float, ref) -> tuple[list[Command], BaseException | None]:
        """Every UAV's law on its inbox, back to back (the compiled laws stay in the caches): the
        commands of the UAVs up to the first whose law raises, and what it raised."""
        cmds: list[Command] = []
        net, ctrls, states = self.net, self.ctrls, self.states
        for idx, i in enumerate(self.ids):
            try:
                cmds.append(ctrls[idx].update(t, states[idx], ref, net.inbox(k, i)))
            except BaseException as e:  # handled by go_on, after the records of the UAVs before it
                return cmds, e
        return cmds, None

    def send_and_apply_faults(self, k: int, t: float, ref, cmds: list[Command]) -> None:
        """Per UAV whose law returned, in order: the network's record for it as of its turn (when due;
        it counts the messages lost so far, those the UAVs before it sent this tick included), its
        broadcast and its faults (applied = the command through the command-placed maps, (12)/(16));
        and the network record of a UAV whose law raised (the UAVs before it have sent). The records are
        written by :meth:`log_commands`. A broadcast or a fault model that raises stops the phase there
        (``send_error``, raised by :meth:`go_on`)."""
        net, ids, nw, has_nbrs = self.net, self.ids, self.writers["network"], self.has_nbrs
        applied: list[Command] = []
        surfaces: list[ChannelEffects] = []
        effects: list[FaultEffects] = [NO_FAULT_EFFECTS] * self.n_uav
        net_rows: list[dict | None] = [None] * self.n_uav
        self.applied, self.surfaces, self.effects, self.net_rows = applied, surfaces, effects, net_rows
        self.send_error = None
        for idx, i in enumerate(ids):
            if has_nbrs[idx] and k % nw[idx][1] == 0:
                net_rows[idx] = {"t": t, **net.record(k, i)}
            if idx == len(cmds):  # this UAV's law raised
                break
            s = self.states[idx]
            cmd = cmds[idx]
            try:
                net.send(k, self.ctrls[idx].broadcast(t, s, ref))
                if self.no_fault[idx]:
                    fx = NO_FAULT_EFFECTS
                    ap = cmd
                else:
                    fx = self.faults[idx].effects(t, self.plants[idx].actuator, s)
                    ap = fx.apply_command(cmd)
            except BaseException as e:  # raised by go_on, after the records of the UAVs before it
                self.send_error = e
                break
            applied.append(ap)
            surfaces.append(fx.surface)
            effects[idx] = fx

    def log_commands(self, k: int, t: float, ref, cmds: list[Command]) -> None:
        """The records of :meth:`send_and_apply_faults`, UAV by UAV as it went: its network, fault,
        reference, command, applied and controller records (of a UAV whose law, broadcast or fault
        model raised, the network record alone)."""
        sink, w = self.sink, self.writers
        nw, ft, rf, cm, ap_w, ct = w["network"], w["fault"], w["reference"], w["command"], w["applied"], w["controller"]
        applied, effects, net_rows = self.applied, self.effects, self.net_rows
        done = len(applied)  # the UAVs through phase 5 (then the one that raised, if any)
        for idx in range(done + 1 if done < self.n_uav else done):
            net_row = net_rows[idx]
            if net_row is not None:
                sink.write(nw[idx][0], t, net_row)
            if idx == done:  # this UAV's law, broadcast or fault model raised
                break
            cmd, ap, fx = cmds[idx], applied[idx], effects[idx]
            topic, every, wr = ft[idx]
            if k % every == 0:
                if self.fault_cache[idx][0] is not fx:
                    self.fault_cache[idx] = (fx, fx.record())
                sink.write(topic, t, {"t": t, **self.fault_cache[idx][1]})
            topic, every, wr = rf[idx]
            if k % every == 0:
                if self.ref_rec is None:
                    self.ref_rec = ref.as_row(t)
                wr(topic, t, REFERENCE_RECORD_FIELDS, self.ref_rec)
            topic, every, wr = cm[idx]
            cmd_row = None
            if k % every == 0:
                cmd_row = (t, cmd.thrust, cmd.aileron, cmd.elevator, cmd.rudder)
                wr(topic, t, COMMAND_RECORD_FIELDS, cmd_row)
            topic, every, wr = ap_w[idx]
            if k % every == 0:
                if ap is not cmd or cmd_row is None:  # (no command fault: the command's row)
                    cmd_row = (t, ap.thrust, ap.aileron, ap.elevator, ap.rudder)
                wr(topic, t, COMMAND_RECORD_FIELDS, cmd_row)
            topic, every, wr = ct[idx]
            if k % every == 0:
                row = self.tel_rows[idx](t)
                if row is not None:  # the controller's internals as a row of floats
                    wr(topic, t, row[0], row[1])
                else:
                    tel = self.ctrls[idx].telemetry()
                    if tel:
                        sink.write(topic, t, {"t": t, **tel})

    def go_on(self, t: float, law_error: BaseException | None) -> bool:
        """After the records of a tick's commands: an error of :meth:`send_and_apply_faults` is raised;
        a law's ConstraintViolation ends the run as a breach (False); another error of a law is raised."""
        if self.send_error is not None:
            raise self.send_error
        if law_error is None:
            return True
        if not isinstance(law_error, ConstraintViolation):
            raise law_error
        i = self.ids[len(self.applied)]
        self.reason, self.msg = EndReason.CONSTRAINT_BREACHED, f"uav{i}: {law_error} at t = {t:.3f} s"
        return False

    def step_plants(self, k: int, t: float) -> None:
        """Every plant over [t, t + dt) with its applied command, disturbance d(t) and surface faults;
        its state read back and its actuator record logged. Plants that step in phases
        (flightsim.plants.base.Plant.steps_in_phases) are all advanced first, then read: JSBSim's frames run back to
        back (the same states as stepping each in turn). A plant that raises stops the advancing; the
        UAVs before it are then read and logged as if each had been stepped in turn, and the error
        is raised."""
        plants, dists, applied, surfaces, states = self.plants, self.dists, self.applied, self.surfaces, self.states
        n_uav = self.n_uav
        stepped = n_uav
        failed: BaseException | None = None
        if self.phased:
            advances = self.advances
            for idx in range(n_uav):
                try:
                    advances[idx](applied[idx], dists[idx].sample(t), surfaces[idx])
                except BaseException as e:  # re-raised below, after the UAVs before it
                    failed, stepped = e, idx
                    break
        ac = self.writers["actuator"]
        for idx in range(stepped):
            plant = plants[idx]
            if self.phased:
                states[idx] = plant.state
            else:
                states[idx] = plant.step(applied[idx], dists[idx].sample(t), surfaces[idx])
            topic, every, wr = ac[idx]
            if k % every == 0:
                a = plant.actuator
                sat = plant.saturated
                prop = self.prop_rows[idx]
                fields = self.act_fields[idx]
                if fields is None:
                    fields = COMMAND_RECORD_FIELDS + tuple(f"{ch}_saturated" for ch in sat)
                    if prop:  # a propeller aircraft: throttle, rotor speed, torque, current
                        fields = fields + PROPULSION_FIELDS
                    fields = fields + plant.split_surface_fields  # split surfaces (Plant.split_surface_fields)
                    self.act_fields[idx] = fields
                    self.split_rows[idx] = bool(plant.split_surface_fields)
                row = (t, a.thrust, a.aileron, a.elevator, a.rudder, *[1.0 if on else 0.0 for on in sat.values()])
                if prop:
                    row = row + plant.propulsion_row
                if self.split_rows[idx]:
                    row = row + plant.split_surface_row
                wr(topic, t, fields, row)
        if stepped < n_uav:
            assert failed is not None
            raise failed

    def finish(self, k: int, t: float) -> None:
        """The last ``/events`` entry (the end reason) and the ``result`` metadata record."""
        sink = self.sink
        if self.reason is EndReason.FINISHED:
            self.msg = f"finished at t = {t:.3f} s"
        level = INFO if self.reason is EndReason.FINISHED else ERROR
        text = f"run ended: {self.reason.value}: {self.msg}"
        sink.write(EVENTS_TOPIC, t, log_entry(self.t0_ns, t, level, text, "run", self.src))
        sink.metadata(
            "result",
            {
                "reason": self.reason.value,
                "message": self.msg,
                "t_end_s": repr(t),
                "ticks": str(k),
                **{f"uav{i}_min_margin": repr(v) for i, v in self.min_margin.items()},
            },
        )
