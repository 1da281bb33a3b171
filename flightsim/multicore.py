"""One run over several processes: the UAVs spread over worker processes, the log written by this one.

``flightsim run --processes P`` (and ``flightsim bench --processes P``) flies a scenario with
:class:`MulticoreSimulation`: P worker processes (``spawn``; no JSBSim instance crosses a fork) each
build and step a contiguous share of the UAVs (plants, controllers, faults, disturbances: the phases of
:class:`flightsim.sim._Tick`, written once, over the worker's share), in lockstep, tick by tick, and
this process writes the log. The log is the one :class:`flightsim.sim.Simulation` writes for the same
scenario and seed, record for record and byte for byte (tests/test_multicore.py), because:

- each worker writes its records, in the order the loop makes them, onto a tape (:class:`_Tape`, a
  :class:`flightsim.log.sink.LogSink`): a row of floats as its topic's code, t, its fields' code and
  the floats; any other record as a reference into the tick's pickled extras. This process replays
  the tapes into the real sink with the same calls in the order one process makes them: phase by phase
  (state checks; commands; plants, flightsim.sim's module docstring), and within a phase worker by
  worker, which is UAV order, the shares being contiguous;
- the network is replayed here in that same order: before UAV i's commands its ``/uav{i}/network``
  record (as of its turn: the messages the UAVs before it sent this tick counted), after them its
  message sent (flightsim.network.LinkNetwork); each worker keeps a replica of the links into its
  UAVs only (flightsim.assembly.build_network ``receivers``; every link has its own queue and loss
  stream), which all the tick's messages reach in UAV order when the workers exchange them;
- a stop ends the run where one process ends it: the first UAV, in phase and UAV order, whose state
  check fails, whose law, broadcast, fault model or plant raises; what the UAVs after it did in their
  worker is not written (their smallest margins are those of the tick before).

Per tick, through one shared buffer (:class:`multiprocessing.RawArray` of float64, :data:`SLOTS`
ticks deep per worker): each worker writes its tape, its UAVs' smallest margins and their messages
(8 floats each) into its slot for the tick, tells this process on its pipe (an empty message, or the
pickled extras: fields seen for the first time, records other than rows, an error), then meets the
other workers (a barrier of one semaphore per worker) and reads their messages; a worker waits for
this process to have replayed the slot it writes next (a semaphore per worker, :data:`SLOTS` deep),
so this process may trail the workers by a few ticks. No per-tick pickle on the fast path: the one
record of the loop that is not a row (a UAV's ``/uav{i}/fault`` record) goes onto the tape as "the
same as last time, at this t" while its fields and values are the same objects.

Stops, errors and Ctrl-C keep docs/reliability.md's rules: a worker's error is raised here at the
point of the run where one process raises it, with the worker's traceback as a note (the log records
``ERROR`` and its message as with one process); a worker that dies (killed, out of memory) ends the
run with :class:`WorkerError`; Ctrl-C (the workers ignore SIGINT, this process takes it as
flightsim.sim does) ends it as ``interrupted``; in every case the sink is closed, so the log opens,
and the workers are stopped and joined.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import pickle
import signal
import sys
import time
import traceback
from array import array
from collections.abc import Callable, Sequence
from typing import Any

from flightsim.assembly import Assembly, build_network
from flightsim.control import Message, message
from flightsim.log.contract import UAV_TOPICS, uav_topic
from flightsim.log.sink import LogSink
from flightsim.outcome import EndReason, RunResult
from flightsim.scenario import LoadedScenario
from flightsim.sim import Simulation, _sigint_flag, _Tick

__all__ = ["SLOTS", "MulticoreSimulation", "WorkerError", "shares"]

#: Ticks a worker may run ahead of this process's replay (slots of the shared buffer per worker).
SLOTS = 4
#: Floats of a slot's header: k, tape length (-1: on the pipe), end of phase A, end of phase B, stop
#: code, UAVs through phase 5, messages sent, extras on the pipe (1/0).
_HEADER = 8
#: Floats of one message in a slot: sender, t, err (3), err_rate (3) (flightsim.control.Message).
_MSG = 8
#: Tape floats reserved per UAV and slot (a longer tape goes through the pipe instead).
_TAPE_PER_UAV = 512
#: Non-blocking tries at the exchange before a worker sleeps on its semaphore (about 0.1 us each).
_SPIN = 2000
#: Seconds between two looks at the abort flag and the other processes while waiting.
_POLL_S = 0.05

# stop codes of a slot (what ended the worker's tick, if anything)
_GO, _CHECK, _LAST, _BREACH, _RAISED_B, _RAISED_C, _ERROR = range(7)
# the phase a worker was in: 0 before the state checks (the reset, the reference), 1 the checks,
# 2 the laws, sends, faults and their records, 3 the plants
_FIELDS_DICT = -1.0  # a tape entry that is a record from the extras
_FIELDS_SAME = -2.0  # a tape entry that is the topic's last record from the extras, at this t


class WorkerError(RuntimeError):
    """A worker process of a run over several processes exited or could not be reached."""


def shares(ids: Sequence[int], processes: int) -> list[list[int]]:
    """``ids`` in ``processes`` contiguous shares as even as can be (the first ones one longer)."""
    n = len(ids)
    p = max(1, min(processes, n))
    out, start = [], 0
    for w in range(p):
        size = n // p + (1 if w < n % p else 0)
        out.append(list(ids[start : start + size]))
        start += size
    return out


def _topic_codes(ids: Sequence[int]) -> dict[str, int]:
    """Every UAV topic's code: (index of the UAV) x len(UAV_TOPICS) + index of the topic's name."""
    n = len(UAV_TOPICS)
    return {uav_topic(i, name): idx * n + k for idx, i in enumerate(ids) for k, name in enumerate(UAV_TOPICS)}


class _Layout:
    """Where worker ``w``'s slot ``s`` and its parts are in the shared buffer (float indices); index 0
    is the abort flag, index 1 + w worker w's CPU time (s) over its ticks, written when it stops."""

    def __init__(self, share_sizes: Sequence[int]) -> None:
        self.sizes = list(share_sizes)
        self.cap = [_TAPE_PER_UAV * n + 1024 for n in self.sizes]
        self.slot = [_HEADER + n + _MSG * n + c for n, c in zip(self.sizes, self.cap)]
        self.base: list[int] = []
        pos = 1 + len(self.sizes)
        for size in self.slot:
            self.base.append(pos)
            pos += SLOTS * size
        self.total = pos

    def at(self, w: int, k: int) -> tuple[int, int, int, int]:
        """(header, smallest margins, messages, tape) offsets of worker ``w``'s slot for tick ``k``."""
        h = self.base[w] + (k % SLOTS) * self.slot[w]
        n = self.sizes[w]
        return h, h + _HEADER, h + _HEADER + n, h + _HEADER + n + _MSG * n


class _Tape(LogSink):
    """A worker's sink: the records of a tick onto a float tape, in the order they come (module
    docstring). The network records are left out (this process writes them) and so are ``/events``
    (the worker's share has none)."""

    def __init__(self, codes: dict[str, int]) -> None:
        self.codes = codes
        self.skip = {c for topic, c in codes.items() if topic.endswith("/network")}
        self.buf = array("d")
        self.fields: dict[tuple[str, ...], int] = {}
        self.new_fields: list[tuple[int, tuple[str, ...]]] = []
        self.dicts: list[tuple[str, Any]] = []  # ("dict", record) or ("row", (fields, values))
        self.last: dict[int, dict] = {}  # per topic code: its last record sent in the extras

    def clear(self) -> None:
        del self.buf[:]
        self.new_fields, self.dicts = [], []

    def fid(self, fields: tuple[str, ...]) -> float:
        k = self.fields.get(fields)
        if k is None:
            k = self.fields[fields] = len(self.fields)
            self.new_fields.append((k, fields))
        return float(k)

    def row_writer_for(self, topic: str) -> Callable[[str, float, tuple[str, ...], Sequence[float]], None]:
        code = float(self.codes[topic])
        buf = self.buf
        extend = buf.extend
        known: list = [None, -1.0]  # the last fields object and its code

        def write_row(_topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
            if fields is not known[0]:
                known[0], known[1] = fields, self.fid(fields)
            pos = len(buf)
            try:
                extend((code, t, known[1], len(values)))
                extend(values)
            except TypeError:  # not all floats: the row through the extras
                del buf[pos:]
                extend((code, t, _FIELDS_DICT, len(self.dicts)))
                self.dicts.append(("row", (fields, tuple(values))))

        return write_row

    def write_row(self, topic: str, t: float, fields: tuple[str, ...], values: Sequence[float]) -> None:
        self.row_writer_for(topic)(topic, t, fields, values)

    def write(self, topic: str, t: float, record: dict) -> None:
        code = self.codes[topic]
        if code in self.skip:
            return
        last = self.last.get(code)
        if last is not None and _same_but_t(record, last, t):
            self.buf.extend((code, t, _FIELDS_SAME, 0.0))
            return
        self.last[code] = record
        self.buf.extend((code, t, _FIELDS_DICT, len(self.dicts)))
        self.dicts.append(("dict", record))

    def metadata(self, name: str, data: dict[str, str]) -> None:  # the parent writes the metadata
        pass

    def attach(self, name: str, data: bytes, media_type: str) -> None:
        pass

    def close(self) -> None:
        pass


def _same_but_t(record: dict, last: dict, t: float) -> bool:
    """Whether ``record`` is ``last`` with its ``"t"`` (at the same place) set to ``t``: the same keys
    in the same order and, but for t, the very same value objects (a fault record built from the
    loop's cache). Then the replay rebuilds it from the last one."""
    if len(record) != len(last) or record.get("t") is not t:
        return False
    for (ka, va), (kb, vb) in zip(record.items(), last.items()):
        if ka != kb or (va is not vb and ka != "t"):
            return False
    return True


class _Outbox:
    """The network as a worker's UAVs see it (flightsim.network.Network): their inboxes from the
    worker's replica of the links into them; what they send kept for the exchange at the end of the
    tick; their records left to the parent (which writes them)."""

    def __init__(self, replica: Any) -> None:
        self.replica = replica
        self.inbox = replica.inbox
        self.sent: list[Message] = []

    def send(self, tick: int, msg: Message) -> None:
        self.sent.append(msg)

    def ages(self, tick: int, receiver: int) -> dict[int, int]:
        return self.replica.ages(tick, receiver)

    def record(self, tick: int, receiver: int) -> dict[str, float]:
        return {}


class _Share:
    """A worker's share of the run: what :class:`flightsim.sim._Tick` reads of an Assembly, for the
    UAVs ``ids`` only (the Assembly built with ``uavs=ids``), with the worker's network."""

    def __init__(self, asm: Assembly, ids: list[int], network: _Outbox) -> None:
        self.ids, self.n, self.ticks, self.dt = ids, len(ids), asm.ticks, asm.dt
        self.plants, self.controllers, self.faults = asm.plants, asm.controllers, asm.faults
        self.disturbances = asm.disturbances
        self.network = network
        self.t0_ns, self.scenario_file = asm.t0_ns, asm.scenario_file
        self.events: list = []  # the parent emits them
        self.sc, self.decimation, self.neighbours = asm.sc, asm.decimation, asm.neighbours
        self.schedule, self.reference = asm.schedule, asm.reference
        self.ics = [asm.ics[i - 1] for i in ids]


class _Abort(Exception):
    """The parent asked the worker to stop (or is gone)."""


def _pickled_error(e: BaseException, where: str) -> BaseException:
    """``e`` as it can cross to the parent: with the worker's traceback as a note; a RuntimeError with
    its type and message when it cannot be pickled."""
    note = f"in {where}:\n" + "".join(traceback.format_exception(e)).rstrip()
    try:
        e.add_note(note)
        pickle.loads(pickle.dumps(e))
        return e
    except Exception:
        out = RuntimeError(f"{type(e).__name__}: {e}")
        out.add_note(note)
        return out


def _worker(
    w: int,
    loaded: LoadedScenario,
    build: dict[str, Any],
    groups: list[list[int]],
    conn: Any,
    raw: Any,
    sems: tuple[list[Any], list[Any], list[Any]],
) -> None:
    """Worker ``w``: build the share ``groups[w]``, then step it tick by tick (module docstring)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to take
    ids = groups[w]
    where = f"worker process {w + 1} (UAVs {ids[0]}-{ids[-1]})"
    try:
        asm = Assembly(loaded, uavs=set(ids), **build)
    except BaseException as e:
        conn.send_bytes(pickle.dumps(_pickled_error(e, where)))
        return
    try:
        _step_share(w, asm, groups, conn, raw, sems, where)
    except (_Abort, BrokenPipeError, EOFError):
        pass
    finally:
        for p in asm.plants:
            p.close()
    # no interpreter teardown (about a second with JSBSim and numba loaded): nothing is left to flush
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def _wait(sem: Any, mv: memoryview, ppid: int, spin: int = 0) -> None:
    """Take one token of ``sem``, trying ``spin`` times without blocking first (a peer on the other
    core is often a few microseconds away: no sleep, no wake-up); raise _Abort when the parent sets the
    abort flag or is gone."""
    take = sem.acquire
    for _ in range(spin):
        if take(False):
            break
    else:
        _block(sem, mv, ppid)
    if mv[0] != 0.0:
        raise _Abort


def _block(sem: Any, mv: memoryview, ppid: int) -> None:
    while not sem.acquire(timeout=_POLL_S):
        if mv[0] != 0.0 or os.getppid() != ppid:
            raise _Abort
    if mv[0] != 0.0:
        raise _Abort


def _step_share(
    w: int,
    asm: Assembly,
    groups: list[list[int]],
    conn: Any,
    raw: Any,
    sems: tuple[list[Any], list[Any], list[Any]],
    where: str,
) -> None:
    """Worker ``w``'s loop over its built share: its network replica, tape and phases, then, on the
    parent's go, its ticks; its CPU time over them left in the shared buffer."""
    ids = groups[w]
    replica = build_network(asm.sc, asm.neighbours, receivers=set(ids))
    outbox = _Outbox(replica)
    tape = _Tape(_topic_codes(asm.ids))
    tick = _Tick(_Share(asm, ids, outbox), tape)
    layout = _Layout([len(g) for g in groups])
    mv = memoryview(raw).cast("B").cast("d")
    # the senders whose messages reach this worker's UAVs, per worker: (index in its share, id)
    heard = {j for i in ids for j in asm.neighbours[i]}
    senders = [[(j, i) for j, i in enumerate(g) if i in heard] for g in groups]
    conn.send_bytes(b"built")
    if conn.recv_bytes() != b"go":
        return
    cpu0 = time.process_time()
    try:
        _ticks(w, asm, groups, conn, mv, layout, sems, where, tick, tape, outbox, replica, senders)
    finally:
        mv[1 + w] = time.process_time() - cpu0


def _ticks(
    w: int,
    asm: Assembly,
    groups: list[list[int]],
    conn: Any,
    mv: memoryview,
    layout: _Layout,
    sems: tuple[list[Any], list[Any], list[Any]],
    where: str,
    tick: _Tick,
    tape: _Tape,
    outbox: _Outbox,
    replica: Any,
    senders: list[list[tuple[int, int]]],
) -> None:
    """Worker ``w``'s ticks, each written into its slot, announced and exchanged (module docstring)."""
    free, ready, arrive = sems
    ids = groups[w]
    ppid = os.getppid()
    n_workers = len(groups)
    ticks, dt = asm.ticks, asm.dt
    phase, code, extra = 0, _GO, None
    try:
        tick.reset()
    except BaseException as e:
        code, extra = _ERROR, _pickled_error(e, where)
    for k in range(ticks + 1):
        _wait(free[w], mv, ppid)
        t = k * dt
        tape.clear()
        outbox.sent = []
        end_a = end_b = 0
        if code == _GO:
            try:
                phase = 0
                ref = tick.reference_at(k, t)
                phase = 1
                ok = tick.check_states(k, t)
                end_a = end_b = len(tape.buf)
                if not ok:
                    code, extra = _CHECK, (tick.reason, tick.msg)
                elif k == ticks:
                    code = _LAST
                else:
                    phase = 2
                    cmds, law_error = tick.run_laws(k, t, ref)
                    tick.send_and_apply_faults(k, t, ref, cmds)
                    tick.log_commands(k, t, ref, cmds)
                    try:
                        if not tick.go_on(t, law_error):
                            code, extra = _BREACH, (tick.reason, tick.msg)
                    except BaseException as e:
                        code, extra = _RAISED_B, _pickled_error(e, where)
                    end_b = len(tape.buf)
                    if code == _GO:
                        phase = 3
                        try:
                            tick.step_plants(k, t)
                        except BaseException as e:
                            code, extra = _RAISED_C, _pickled_error(e, where)
            except BaseException as e:  # outside the phases' own handling (as one process raises it)
                code, extra = _ERROR, _pickled_error(e, where)
                if phase <= 1:
                    end_a = end_b = len(tape.buf)
                else:
                    end_b = len(tape.buf)
        h, m0, s0, t0 = layout.at(w, k)
        sent = outbox.sent
        extras: dict[str, Any] = {}
        if tape.new_fields:
            extras["fields"] = tape.new_fields
        if tape.dicts:
            extras["dicts"] = tape.dicts
        if code != _GO:
            extras["stop"] = (code, phase, extra)
        msgs = array("d")
        for j, m in enumerate(sent):
            try:
                if type(m) is not Message or len(m.err) != 3 or len(m.err_rate) != 3:
                    raise TypeError
                row = array("d", (m.sender, m.t, *m.err, *m.err_rate))
            except TypeError:  # another message: through the extras
                row = array("d", (-1.0,) * _MSG)
                extras.setdefault("messages", {})[j] = m
            msgs.extend(row)
        n_tape = len(tape.buf)
        if n_tape > layout.cap[w]:
            extras["tape"] = tape.buf.tobytes()
            n_tape = -1
        else:
            mv[t0 : t0 + n_tape] = tape.buf
        mv[s0 : s0 + len(msgs)] = msgs
        mm = tick.min_margin
        mv[m0 : m0 + len(ids)] = array("d", [mm[i] for i in ids])
        done = len(tick.applied)
        mv[h : h + _HEADER] = array("d", (k, n_tape, end_a, end_b, code, done, len(sent), 1.0 if extras else 0.0))
        if extras:  # (on the pipe before the slot is announced: the parent reads it after)
            conn.send_bytes(pickle.dumps(extras, protocol=pickle.HIGHEST_PROTOCOL))
        ready[w].release()
        # the exchange: every worker's slot for tick k written, then every message into the replica
        for v in range(n_workers):
            if v != w:
                arrive[v].release()
        for _ in range(n_workers - 1):
            _wait(arrive[w], mv, ppid, _SPIN)
        if any(mv[layout.at(v, k)[0] + 4] != _GO for v in range(n_workers)):
            break  # the run ends at this tick
        for v in range(n_workers):
            if not senders[v]:
                continue
            _, _, sv, _ = layout.at(v, k)
            nv = int(mv[layout.at(v, k)[0] + 6])
            vals = mv[sv : sv + _MSG * nv].tolist()
            for j, _i in senders[v]:
                if j >= nv:
                    break
                o = j * _MSG
                if vals[o] == -1.0:  # through the extras: only the sender's own worker has it
                    continue
                replica.send(
                    k,
                    message(int(vals[o]), vals[o + 1], (vals[o + 2], vals[o + 3], vals[o + 4]),
                            (vals[o + 5], vals[o + 6], vals[o + 7])),
                )  # fmt: skip
        if code != _GO:
            break


class _Slot:
    """What this process read of one worker's slot for one tick."""

    __slots__ = ("k", "tape", "end_a", "end_b", "code", "done", "msgs", "mins", "extras", "phase", "extra")


class MulticoreSimulation(Simulation):
    """:class:`flightsim.sim.Simulation` over ``processes`` worker processes (module docstring): the
    same constructor (a scenario and ``plant``, ``controller``, ``aircraft``; not an Assembly, a
    ``network``, ``instrument`` or ``reference``, which cannot cross to the workers) and the same
    :meth:`run`, which writes the same log. The workers are started, and build their shares, here
    (a build error is raised here, as Simulation's); :meth:`run` steps them and stops them, and
    :meth:`close` stops them when run is never called. ``parts`` is an Assembly without plants or
    controllers (``uavs=()``): the run's metadata, network, events and decimation."""

    def __init__(self, parts: LoadedScenario, sink: LogSink | None = None, processes: int = 2, **build: Any) -> None:
        if isinstance(parts, Assembly):
            raise TypeError("MulticoreSimulation: give the scenario; each worker builds its own parts")
        for key in ("network", "instrument", "reference", "uavs"):
            if build.get(key) is not None:
                raise TypeError(f"MulticoreSimulation: {key!r} cannot cross to the worker processes")
        if processes < 1:
            raise ValueError(f"processes: expected at least 1, got {processes}")
        super().__init__(Assembly(parts, uavs=(), **build), sink)
        self.loaded, self.build = parts, build
        self.groups = shares(self.parts.ids, processes)
        self.processes = len(self.groups)
        self._procs: list[Any] = []
        self._conns: list[Any] = []
        #: Per worker its CPU time (s) over its ticks (set when the workers are stopped).
        self.worker_cpu_s: list[float] = []
        self._start()

    # -- the workers --------------------------------------------------------------------------------

    def _start(self) -> None:
        ctx = mp.get_context("spawn")
        self.layout = _Layout([len(g) for g in self.groups])
        self._raw = ctx.RawArray("d", self.layout.total)
        self._mv = memoryview(self._raw).cast("B").cast("d")
        n = self.processes
        self._free = [ctx.Semaphore(SLOTS) for _ in range(n)]
        self._ready = [ctx.Semaphore(0) for _ in range(n)]
        self._arrive = [ctx.Semaphore(0) for _ in range(n)]
        sems = (self._free, self._ready, self._arrive)
        try:
            for w in range(n):
                here, there = ctx.Pipe()
                p = ctx.Process(
                    target=_worker,
                    args=(w, self.loaded, self.build, self.groups, there, self._raw, sems),
                    name=f"flightsim-worker-{w + 1}",
                    daemon=True,
                )
                p.start()
                there.close()
                self._procs.append(p)
                self._conns.append(here)
            for w in range(n):  # each share built, or its error raised (the first in UAV order)
                msg = self._recv(w, None)
                if msg != b"built":
                    raise pickle.loads(msg)
        except BaseException:
            self.close()
            raise

    def _wait_ready(self, w: int, interrupted: list[bool]) -> None:
        """Until worker ``w`` announces its next slot; WorkerError when a worker exited,
        KeyboardInterrupt on Ctrl-C."""
        sem = self._ready[w]
        while not sem.acquire(timeout=_POLL_S):
            if interrupted[0]:
                raise KeyboardInterrupt
            for v, p in enumerate(self._procs):
                if not p.is_alive():
                    raise WorkerError(self._died(v))

    def _recv(self, w: int, interrupted: list[bool] | None) -> bytes:
        """The next message of worker ``w``; WorkerError when it exited, KeyboardInterrupt on Ctrl-C."""
        conn, proc = self._conns[w], self._procs[w]
        while not conn.poll(_POLL_S):
            if interrupted is not None and interrupted[0]:
                raise KeyboardInterrupt
            if not proc.is_alive() and not conn.poll(0):
                raise WorkerError(self._died(w))
            if interrupted is not None and any(not p.is_alive() for p in self._procs):
                # another worker died: this one waits for it at the exchange
                v = next(v for v, p in enumerate(self._procs) if not p.is_alive())
                raise WorkerError(self._died(v))
        try:
            return conn.recv_bytes()
        except (EOFError, OSError):
            raise WorkerError(self._died(w)) from None

    def _died(self, w: int) -> str:
        g = self.groups[w]
        self._procs[w].join(1.0)
        return (
            f"worker process {w + 1} (UAVs {g[0]}-{g[-1]}) exited with code {self._procs[w].exitcode} "
            "before the end of the run"
        )

    def close(self) -> None:
        """Stop the workers (idempotent): the abort flag, every semaphore released, then joined (and
        terminated when one does not stop within seconds)."""
        if not self._procs:
            return
        if getattr(self, "_mv", None) is not None:
            self._mv[0] = 1.0
        for s in (*self._free, *self._ready, *self._arrive):
            for _ in range(self.processes):
                s.release()
        for c in self._conns:
            try:
                c.close()
            except OSError:
                pass
        for p in self._procs:
            p.join(5.0)
            if p.is_alive():
                p.terminate()
                p.join(5.0)
        self._procs, self._conns = [], []
        self.worker_cpu_s = [self._mv[1 + w] for w in range(self.processes)]

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass

    # -- the run ------------------------------------------------------------------------------------

    def run(self, progress: Callable[[int], None] | None = None, sink: LogSink | None = None) -> RunResult:
        """As :meth:`flightsim.sim.Simulation.run`, the UAVs stepped by the workers."""
        sink = sink if sink is not None else self.sink
        if sink is None:
            raise ValueError("Simulation.run: no log sink (give one to the constructor or to run)")
        if not self._procs:
            raise RuntimeError("MulticoreSimulation.run: the workers are stopped (a simulation runs once)")
        parts = self.parts
        sink.metadata("run", parts.run_metadata())
        if parts.loaded.text:
            sink.attach("scenario.yaml", parts.loaded.text.encode(), "application/yaml")
        tick = _Tick(parts, sink)
        replay = _Replay(self, tick, sink)
        error: BaseException | None = None
        k, t = 0, 0.0
        with _sigint_flag() as interrupted:
            try:
                for c in self._conns:
                    c.send_bytes(b"go")
                for k in range(self.ticks + 1):
                    if interrupted[0]:
                        raise KeyboardInterrupt
                    slots = [replay.read(w, k, interrupted) for w in range(self.processes)]
                    t = k * self.dt
                    if replay.write_tick(k, t, slots):
                        break
                    for s in self._free:
                        s.release()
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
                        self.close()
        if error is not None:
            raise error
        return RunResult(tick.reason, t, k, tick.msg, tick.min_margin)


class _Replay:
    """This process's side of a tick: the workers' slots read, then written into the sink in the order
    one process writes them, with the network's records and sends between (module docstring)."""

    def __init__(self, sim: MulticoreSimulation, tick: _Tick, sink: LogSink) -> None:
        self.sim, self.tick, self.sink = sim, tick, sink
        parts = sim.parts
        self.net = parts.network
        self.ids = parts.ids
        n_t = len(UAV_TOPICS)
        self.n_topics = n_t
        codes = _topic_codes(self.ids)
        self.topics = [""] * len(codes)
        self.writers: list[Any] = [None] * len(codes)
        for name in UAV_TOPICS:
            for topic, _every, wr in tick.writers[name]:
                c = codes[topic]
                self.topics[c], self.writers[c] = topic, wr
        self.net_w = tick.writers["network"]
        self.first = [0]
        for g in sim.groups:
            self.first.append(self.first[-1] + len(g))
        self.fields: list[dict[int, tuple[str, ...]]] = [{} for _ in sim.groups]
        self.last: dict[int, dict] = {}  # per topic code, its last record from the extras

    def read(self, w: int, k: int, interrupted: list[bool]) -> _Slot:
        self.sim._wait_ready(w, interrupted)
        mv, layout = self.sim._mv, self.sim.layout
        h, m0, s0, t0 = layout.at(w, k)
        hdr = mv[h : h + _HEADER].tolist()
        msg = self.sim._recv(w, interrupted) if hdr[7] else b""
        s = _Slot()
        s.k = int(hdr[0])
        if s.k != k:
            raise WorkerError(f"worker process {w + 1} is at tick {s.k}, expected {k}")
        s.end_a, s.end_b, s.code, s.done = int(hdr[2]), int(hdr[3]), int(hdr[4]), int(hdr[5])
        n = len(self.sim.groups[w])
        s.extras = pickle.loads(msg) if msg else {}
        s.tape = mv[t0 : t0 + int(hdr[1])].tolist() if hdr[1] >= 0 else array("d", s.extras["tape"]).tolist()
        s.mins = mv[m0 : m0 + n].tolist()
        s.msgs = mv[s0 : s0 + _MSG * int(hdr[6])].tolist()
        s.phase, s.extra = s.extras.get("stop", (_GO, 0, None))[1:]
        for fid, fields in s.extras.get("fields", ()):
            self.fields[w][fid] = fields
        return s

    def replay(self, w: int, s: _Slot, p: int, end: int, idx: int | None = None) -> int:
        """Write worker ``w``'s tape entries from ``p`` up to ``end`` (those of UAV index ``idx`` only,
        when given); the position after them."""
        tape, topics, writers, fields, sink = s.tape, self.topics, self.writers, self.fields[w], self.sink
        n_t = self.n_topics
        dicts = s.extras.get("dicts", ())
        while p < end:
            code = int(tape[p])
            if idx is not None and code // n_t != idx:
                break
            t = tape[p + 1]
            f = tape[p + 2]
            if f >= 0.0:
                n = int(tape[p + 3])
                writers[code](topics[code], t, fields[int(f)], tape[p + 4 : p + 4 + n])
                p += 4 + n
                continue
            if f == _FIELDS_SAME:
                rec = dict(self.last[code])
                rec["t"] = t
            else:
                kind, rec = dicts[int(tape[p + 3])]
                if kind == "row":
                    writers[code](topics[code], t, rec[0], rec[1])
                    p += 4
                    continue
                self.last[code] = rec
            sink.write(topics[code], t, rec)
            p += 4
        return p

    def write_tick(self, k: int, t: float, slots: list[_Slot]) -> bool:
        """Tick k written; True when the run ends at it (the end reason set on the tick, or raised)."""
        tick = self.tick
        for s in slots:  # an error before the state checks (a reset, the reference)
            if s.code == _ERROR and s.phase == 0:
                raise s.extra
        tick.emit_events(k, t)
        # phase A: the state checks, worker by worker
        mm = tick.min_margin
        for w, s in enumerate(slots):
            self.replay(w, s, 0, s.end_a)
            for i, v in zip(self.sim.groups[w], s.mins):
                mm[i] = v
            if s.code == _CHECK:
                tick.reason, tick.msg = s.extra
                return True
            if s.code == _ERROR and s.phase == 1:
                raise s.extra
        if k == tick.ticks:
            return True
        # phase B: per UAV its network record, its commands' records, its message sent
        net, nw, has_nbrs = self.net, self.net_w, tick.has_nbrs
        drain = k % 64 == 0  # the held messages (read by record) brought up to date now and then
        for w, s in enumerate(slots):
            group = self.sim.groups[w]
            stopped = s.code in (_BREACH, _RAISED_B) or (s.code == _ERROR and s.phase == 2)
            last = min(s.done, len(group) - 1) if stopped else len(group) - 1
            p, first = s.end_a, self.first[w]
            msgs, n_sent, other = s.msgs, len(s.msgs) // _MSG, s.extras.get("messages", {})
            for j in range(last + 1):
                idx, i = first + j, group[j]
                if has_nbrs[idx]:
                    topic, every, _ = nw[idx]
                    if k % every == 0:
                        net.inbox(k, i)
                        self.sink.write(topic, t, {"t": t, **net.record(k, i)})
                    elif drain:
                        net.inbox(k, i)
                p = self.replay(w, s, p, s.end_b, idx)
                if j < n_sent:
                    if j in other:
                        net.send(k, other[j])
                    else:
                        o = j * _MSG
                        net.send(
                            k,
                            message(int(msgs[o]), msgs[o + 1], (msgs[o + 2], msgs[o + 3], msgs[o + 4]),
                                    (msgs[o + 5], msgs[o + 6], msgs[o + 7])),
                        )  # fmt: skip
            if stopped:
                if s.code == _BREACH:
                    tick.reason, tick.msg = s.extra
                    return True
                raise s.extra
        # phase C: the plants' records
        for w, s in enumerate(slots):
            self.replay(w, s, s.end_b, len(s.tape))
            if s.code == _RAISED_C or (s.code == _ERROR and s.phase == 3):
                raise s.extra
        return False
