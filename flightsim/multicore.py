"""One run over several processes: the UAVs in shares, one process per share, the log written by this one.

``flightsim run --processes P`` (and ``flightsim bench --processes P``) flies a scenario with
:class:`MulticoreSimulation`: this process and P - 1 worker processes (``spawn``; no JSBSim instance
crosses a fork) each build and step a contiguous share of the UAVs (plants, controllers, faults,
disturbances: the phases of :class:`flightsim.sim._Tick`, written once, over the share), in
lockstep, tick by tick; this process steps the first share (:data:`_PARENT_SHARE` times a worker's
size, as it writes the log too) and writes the log. The log is the one
:class:`flightsim.sim.Simulation` writes for the same scenario and seed, record for record and byte
for byte (tests/test_multicore.py), because:

- each share writes its records, in the order the loop makes them, onto a tape (:class:`_Tape`, a
  :class:`flightsim.log.sink.LogSink`): a row of floats as its topic's code, t, its fields' code and
  the floats; any other record as a reference into the tick's pickled extras. This process replays
  the tapes into the real sink with the same calls in the order one process makes them: phase by phase
  (state checks; commands; plants, flightsim.sim's module docstring), and within a phase share by
  share, which is UAV order, the shares being contiguous;
- the network is replayed here in that same order: before UAV i's commands its ``/uav{i}/network``
  record (as of its turn: the messages the UAVs before it sent this tick counted), after them its
  message sent (flightsim.network.LinkNetwork), into the whole network, where the first share's
  inboxes come from; each worker keeps a replica of the links into its UAVs only
  (flightsim.assembly.build_network ``receivers``; every link has its own queue and loss stream),
  which every message of the tick reaches in UAV order once its tokens say so;
- a stop ends the run where one process ends it: the first UAV, in phase and UAV order, whose state
  check fails, whose law, broadcast, fault model or plant raises; what the UAVs after it did in their
  share is not written (their smallest margins are those of the tick before).

Per tick, through one shared buffer (:class:`multiprocessing.RawArray` of float64, :data:`SLOTS`
slots per share, no pickle on the fast path): a worker checks its states (tick k), takes a token from
every other share saying its messages of tick k - 1 are in its slot and feeds them to its replica,
runs its commands, puts its messages (8 floats each) in its slot and gives every other worker a token,
steps its plants, then writes the rest of its slot (tape, smallest margins, header) and gives this
process a ``done`` token (its extras, when it has any, on its pipe after it: fields seen for the
first time, records other than rows, a stop). This process checks its own states (tick k), waits for
every worker's ``done`` of tick k - 1 and replays tick k - 1 (which brings its network, where its own
UAVs' inboxes come from, up to tick k), checks Ctrl-C (as one process does between ticks), then runs
its commands, gives every worker its token and steps its plants. So a share waits only for the
messages it needs, and the plants and the next state checks of one share overlap the other's
commands; the tokens are one semaphore per (sender, receiver), so a fast share's next token is
never counted as another's. The one record of the loop that is not a row (a UAV's ``/uav{i}/fault``
record) goes onto the tape as "the same as last time, at this t" while its fields and values are the
same objects. A wait tries without sleeping first (:func:`_take`): on a machine whose cores are taken
by other work, a sleeping process's waker lost its core to it at every tick (docs/performance.md).

Stops, errors and Ctrl-C keep docs/reliability.md's rules: a worker's error is raised here at the
point of the run where one process raises it, with the worker's traceback as a note (the log records
``ERROR`` and its message as with one process); a worker that dies (killed, out of memory) ends the
run with :class:`WorkerError`; Ctrl-C (the workers ignore SIGINT, this process takes it as
flightsim.sim does) ends it as ``interrupted``; in every case the sink is closed, so the log opens,
and the workers are stopped and joined. A script that uses it needs the ``if __name__ ==
"__main__":`` guard (``spawn`` imports the main module in each worker).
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

#: Slots of the shared buffer per share. Two are live at a time: a worker writes tick k + 1's slot
#: after this process's tick k + 1 token, which comes after its replay of tick k - 1 (module docstring).
SLOTS = 3
#: Floats of a slot's header: k, tape length (-1: on the pipe), end of phase A, end of phase B, stop
#: code, UAVs through phase 5, messages sent, extras on the pipe (1/0).
_HEADER = 8
#: Floats of one message in a slot: sender, t, err (3), err_rate (3) (flightsim.control.Message).
_MSG = 8
#: Tape floats reserved per UAV and slot (a longer tape goes through the pipe instead).
_TAPE_PER_UAV = 512
#: Non-blocking tries before a waiting process sleeps on its semaphore (about 0.1 us each).
_SPIN = 300
#: The first share's size relative to a worker's: this process steps it and writes the log too.
_PARENT_SHARE = 0.75
#: Seconds a waiting share yields its core between tries before it sleeps (module docstring).
_YIELD_S = 0.05
#: Seconds between two looks at the abort flag and the other processes while waiting.
_POLL_S = 0.05

# stop codes of a slot (what ended the share's tick, if anything)
_GO, _CHECK, _LAST, _BREACH, _RAISED_B, _RAISED_C, _ERROR = range(7)
# the phase a share was in: 0 before the state checks (the reset, the reference), 1 the checks,
# 2 the laws, sends, faults and their records, 3 the plants
_FIELDS_DICT = -1.0  # a tape entry that is a record from the extras
_FIELDS_SAME = -2.0  # a tape entry that is the topic's last record from the extras, at this t


class WorkerError(RuntimeError):
    """A worker process of a run over several processes exited or could not be reached."""


def shares(ids: Sequence[int], processes: int, first: float = 1.0) -> list[list[int]]:
    """``ids`` in at most ``processes`` contiguous shares, none empty: the first about ``first`` times
    the size of each of the others (as even as can be), which the rest share evenly."""
    n = len(ids)
    p = max(1, min(processes, n))
    n0 = min(n - (p - 1), max(1, round(n * first / (first + p - 1))))
    rest, out = n - n0, [list(ids[:n0])]
    start = n0
    for w in range(p - 1):
        size = rest // (p - 1) + (1 if w < rest % (p - 1) else 0)
        out.append(list(ids[start : start + size]))
        start += size
    return out


def _topic_codes(ids: Sequence[int]) -> dict[str, int]:
    """Every UAV topic's code: (index of the UAV) x len(UAV_TOPICS) + index of the topic's name."""
    n = len(UAV_TOPICS)
    return {uav_topic(i, name): idx * n + k for idx, i in enumerate(ids) for k, name in enumerate(UAV_TOPICS)}


class _Layout:
    """Where share ``w``'s slot for a tick and its parts are in the shared buffer (float indices); index
    0 is the abort flag, index 1 + w worker w's CPU time (s) over its ticks, written when it stops."""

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
        """(header, smallest margins, messages, tape) offsets of share ``w``'s slot for tick ``k``."""
        h = self.base[w] + (k % SLOTS) * self.slot[w]
        n = self.sizes[w]
        return h, h + _HEADER, h + _HEADER + n, h + _HEADER + n + _MSG * n


class _Tape(LogSink):
    """A share's sink: the records of a tick onto a float tape, in the order they come (module
    docstring). The network records are left out (this process writes them from its network) and so
    are ``/events`` (a share has none)."""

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
    """The network as a share's UAVs see it (flightsim.network.Network): their inboxes from
    ``replica`` (a worker's replica of the links into them; this process's whole network); what they
    send kept for the slot; their records left to this process's replay."""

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
    """A share of the run: what :class:`flightsim.sim._Tick` reads of an Assembly, for the UAVs
    ``ids`` only (the Assembly built with ``uavs=ids``), with the share's network (an _Outbox)."""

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
    sems: tuple[list[list[Any]], list[Any]],
) -> None:
    """Worker process of share ``w`` (>= 1): build it, then, on the parent's go, step it tick by tick
    (module docstring); its CPU time over the ticks is left in the shared buffer."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to take
    where = _who(groups, w)
    try:
        asm = Assembly(loaded, uavs=set(groups[w]), **build)
    except BaseException as e:
        conn.send_bytes(pickle.dumps(_pickled_error(e, where)))
        return
    layout = _Layout([len(g) for g in groups])
    mv = memoryview(raw).cast("B").cast("d")
    try:
        replica = build_network(asm.sc, asm.neighbours, receivers=set(groups[w]))
        share = _Stepper(w, asm, groups, layout, mv, replica, where)
        conn.send_bytes(b"built")
        ppid = os.getppid()
        while not conn.poll(_POLL_S):  # (a parent killed before its go leaves no worker behind)
            _check_parent(mv, ppid)
        if conn.recv_bytes() == b"go":
            _worker_ticks(share, conn, sems, replica)
    except (_Abort, BrokenPipeError, EOFError):
        pass
    finally:
        for p in asm.plants:
            p.close()
    # no interpreter teardown (about a second with JSBSim and numba loaded): nothing is left to flush
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


def _worker_ticks(share: _Stepper, conn: Any, sems: tuple[list[list[Any]], list[Any]], replica: Any) -> None:
    """A worker's ticks (module docstring): the state checks; the messages of the tick before from
    every other share (its tokens, then the slots) into the replica; the commands, and a token to every
    other worker; the plants; the slot written whole and the parent told (``done``), the extras on the
    pipe. After a stop or the last tick it waits for the parent to end the run."""
    tok, done = sems
    mv, w, ppid = share.mv, share.w, os.getppid()
    n = len(share.groups)
    others = [v for v in range(n) if v != w]
    workers = [v for v in others if v != 0]
    cpu0 = time.process_time()

    def check() -> None:
        _check_parent(mv, ppid)

    try:
        for k in range(share.ticks + 1):
            if share.check(k):
                if k > 0:
                    for v in others:
                        _take(tok[v][w], check)
                    share.deliver(k - 1, replica)
                if share.commands(k):
                    for v in workers:
                        tok[w][v].release()
                    share.plants(k)
            extras = share.finish(k)
            done[w].release()
            if extras:  # (after done: the parent reads it then, so a full pipe cannot hold either up)
                conn.send_bytes(pickle.dumps(extras, protocol=pickle.HIGHEST_PROTOCOL))
            if share.code != _GO:
                break
    finally:
        mv[1 + w] = time.process_time() - cpu0
    while True:  # the run ends at this tick: until the parent stops the workers
        time.sleep(_POLL_S)
        check()


def _who(groups: list[list[int]], w: int) -> str:
    g = groups[w]
    what = "this process" if w == 0 else f"worker process {w}"
    return f"{what} (UAVs {g[0]}-{g[-1]})" if len(g) > 1 else f"{what} (UAV {g[0]})"


class _Abort(Exception):
    """The parent asked the worker to stop (or is gone)."""


def _check_parent(mv: memoryview, ppid: int) -> None:
    if mv[0] != 0.0 or os.getppid() != ppid:
        raise _Abort


def _take(sem: Any, check: Callable[[], None]) -> None:
    """One token of ``sem``. Without sleeping first: tried :data:`_SPIN` times, then tried between
    ``sched_yield``s for up to :data:`_YIELD_S` s (a sleeping process must be woken by the one that
    releases it, and on a machine whose cores are all busy the waker then loses its core to it, every
    tick; one that yields stays runnable and lets the others run); then blocking, ``check()`` every
    :data:`_POLL_S` s."""
    take = sem.acquire
    for _ in range(_SPIN):
        if take(False):
            check()
            return
    deadline = time.perf_counter() + _YIELD_S
    yield_ = os.sched_yield
    while time.perf_counter() < deadline:
        for _ in range(20):
            if take(False):
                check()
                return
            yield_()
    while not take(timeout=_POLL_S):
        check()
    check()


class _Stepper:
    """Share ``w`` of a run stepped through :class:`flightsim.sim._Tick`'s phases onto its tape, each
    tick written into its slot of the shared buffer (module docstring): :meth:`check` (the states),
    :meth:`commands` (the laws, sends, faults and their records; the messages into the slot),
    :meth:`plants`, then :meth:`finish` (the slot written whole). ``network``: where its UAVs'
    inboxes come from (a worker's replica of the links into them; the parent's whole network)."""

    def __init__(
        self,
        w: int,
        asm: Assembly,
        groups: list[list[int]],
        layout: _Layout,
        mv: memoryview,
        network: Any,
        where: str,
    ) -> None:
        self.w, self.ids, self.groups, self.layout, self.mv, self.where = w, groups[w], groups, layout, mv, where
        self.ticks, self.dt = asm.ticks, asm.dt
        self.outbox = _Outbox(network)
        self.tape = _Tape(_topic_codes(asm.ids))
        self.tick = _Tick(_Share(asm, self.ids, self.outbox), self.tape)
        # per share, the senders whose messages reach this share's UAVs: (index in its share, id)
        heard = {j for i in self.ids for j in asm.neighbours[i]}
        self.senders = [[(j, i) for j, i in enumerate(g) if i in heard] for g in groups]
        self.code, self.extra, self.phase = _GO, None, 0
        self.end_a = self.end_b = 0
        self.ref: Any = None
        try:
            self.tick.reset()  # the plants' and controllers' reset (an error: the run's, at tick 0)
        except BaseException as e:
            self.code, self.extra = _ERROR, _pickled_error(e, where)

    def _failed(self, e: BaseException) -> None:
        """An error outside the phases' own handling (raised where one process raises it)."""
        self.code, self.extra = _ERROR, _pickled_error(e, self.where)
        if self.phase <= 1:
            self.end_a = self.end_b = len(self.tape.buf)
        else:
            self.end_b = len(self.tape.buf)

    def check(self, k: int) -> bool:
        """Tick k's reference and state checks; True when the tick goes on to the commands."""
        self.tape.clear()
        self.outbox.sent = []
        self.end_a = self.end_b = 0
        self.phase = 0
        if self.code != _GO:
            return False
        tick, t = self.tick, k * self.dt
        try:
            self.ref = tick.reference_at(k, t)
            self.phase = 1
            ok = tick.check_states(k, t)
            self.end_a = self.end_b = len(self.tape.buf)
            if not ok:
                self.code, self.extra = _CHECK, (tick.reason, tick.msg)
            elif k == self.ticks:
                self.code = _LAST
        except BaseException as e:
            self._failed(e)
        return self.code == _GO

    def commands(self, k: int) -> bool:
        """Tick k's laws, sends, faults and their records, the messages into the slot; True when the
        tick goes on to the plants."""
        tick, t, ref = self.tick, k * self.dt, self.ref
        self.phase = 2
        try:
            cmds, law_error = tick.run_laws(k, t, ref)
            tick.send_and_apply_faults(k, t, ref, cmds)
            tick.log_commands(k, t, ref, cmds)
            try:
                if not tick.go_on(t, law_error):
                    self.code, self.extra = _BREACH, (tick.reason, tick.msg)
            except BaseException as e:
                self.code, self.extra = _RAISED_B, _pickled_error(e, self.where)
            self.end_b = len(self.tape.buf)
        except BaseException as e:
            self._failed(e)
        self._messages(k)
        return self.code == _GO

    def plants(self, k: int) -> None:
        """Tick k's plants."""
        self.phase = 3
        try:
            self.tick.step_plants(k, k * self.dt)
        except BaseException as e:
            self.code, self.extra = _RAISED_C, _pickled_error(e, self.where)

    def _messages(self, k: int) -> None:
        """The messages sent this tick into the slot (8 floats each; another kind through the extras)."""
        h, _, s0, _ = self.layout.at(self.w, k)
        msgs = array("d")
        for m in self.outbox.sent:
            if type(m) is not Message or len(m.err) != 3 or len(m.err_rate) != 3:
                e = TypeError(
                    f"uav{m.sender if isinstance(m, Message) else '?'}: a run over several processes carries "
                    f"flightsim.control.Message broadcasts (sender, t, err and err_rate of 3 floats each), got "
                    f"{type(m).__name__}"
                )
                self.code, self.extra = _ERROR, _pickled_error(e, self.where)
                break
            msgs.extend((m.sender, m.t, *m.err, *m.err_rate))
        self.mv[s0 : s0 + len(msgs)] = msgs
        self.mv[h + 6] = len(self.outbox.sent)

    def finish(self, k: int) -> dict[str, Any]:
        """Tick k's slot written whole (the header last); the extras (empty on the fast path)."""
        mv, tape, w, code = self.mv, self.tape, self.w, self.code
        if self.phase < 2:  # no commands this tick: no messages
            mv[self.layout.at(w, k)[0] + 6] = 0.0
        h, m0, _, t0 = self.layout.at(w, k)
        extras: dict[str, Any] = {}
        if tape.new_fields:
            extras["fields"] = tape.new_fields
        if tape.dicts:
            extras["dicts"] = tape.dicts
        if code != _GO:
            extras["stop"] = (code, self.phase, self.extra)
        n_tape = len(tape.buf)
        if n_tape > self.layout.cap[w]:
            extras["tape"] = tape.buf.tobytes()
            n_tape = -1
        else:
            mv[t0 : t0 + n_tape] = tape.buf
        mm = self.tick.min_margin
        mv[m0 : m0 + len(self.ids)] = array("d", [mm[i] for i in self.ids])
        done = len(self.tick.applied)
        hdr = (k, n_tape, self.end_a, self.end_b, code, done, mv[h + 6], 1.0 if extras else 0.0)
        mv[h : h + _HEADER] = array("d", hdr)
        return extras

    def deliver(self, k: int, replica: Any) -> None:
        """Every message of tick k that reaches this share, into ``replica``, in UAV order."""
        mv, at = self.mv, self.layout.at
        for v, heard in enumerate(self.senders):
            if not heard:
                continue
            h, _, sv, _ = at(v, k)
            nv = int(mv[h + 6])
            vals = mv[sv : sv + _MSG * nv].tolist()
            for j, _i in heard:
                if j >= nv:
                    break
                o = j * _MSG
                replica.send(
                    k,
                    message(int(vals[o]), vals[o + 1], (vals[o + 2], vals[o + 3], vals[o + 4]),
                            (vals[o + 5], vals[o + 6], vals[o + 7])),
                )  # fmt: skip


class _Slot:
    """What this process read of one share's slot for one tick."""

    __slots__ = ("k", "tape", "end_a", "end_b", "code", "done", "msgs", "mins", "extras", "phase", "extra")


class MulticoreSimulation(Simulation):
    """:class:`flightsim.sim.Simulation` over ``processes`` processes (module docstring): this one and
    ``processes - 1`` workers, each stepping a share of the UAVs; the same constructor (a scenario and
    ``plant``, ``controller``, ``aircraft``; not an Assembly, a ``network``, ``instrument`` or
    ``reference``, which cannot cross to the workers) and the same :meth:`run`, which writes the same
    log. The workers are started, and build their shares, here (a build error is raised here, as
    Simulation's); :meth:`run` steps them and stops them, and :meth:`close` stops them when run is
    never called. ``parts`` is an Assembly of this process's share (``uavs=``): its plants and
    controllers, and the run's metadata, network, events and decimation."""

    def __init__(self, parts: LoadedScenario, sink: LogSink | None = None, processes: int = 2, **build: Any) -> None:
        if isinstance(parts, Assembly):
            raise TypeError("MulticoreSimulation: give the scenario; each worker builds its own parts")
        for key in ("network", "instrument", "reference", "uavs"):
            if build.get(key) is not None:
                raise TypeError(f"MulticoreSimulation: {key!r} cannot cross to the worker processes")
        if processes < 1:
            raise ValueError(f"processes: expected at least 1, got {processes}")
        n = len(parts.model.uavs)
        self.groups = shares(list(range(1, n + 1)), processes, _PARENT_SHARE)
        self.processes = len(self.groups)
        self._procs: list[Any] = []
        self._conns: list[Any] = []
        #: Per worker process its CPU time (s) over its ticks (set when the workers are stopped).
        self.worker_cpu_s: list[float] = []
        self._mv: memoryview | None = None
        self._start(parts, build)  # the workers build their shares while this process builds its own
        try:
            super().__init__(Assembly(parts, uavs=set(self.groups[0]), **build), sink)
            self._wait_built()
        except BaseException:
            self.close()
            raise
        self.loaded, self.build = parts, build

    # -- the workers --------------------------------------------------------------------------------

    def _start(self, loaded: LoadedScenario, build: dict[str, Any]) -> None:
        ctx = mp.get_context("spawn")
        self.layout = _Layout([len(g) for g in self.groups])
        self._raw = ctx.RawArray("d", self.layout.total)
        self._mv = memoryview(self._raw).cast("B").cast("d")
        n = self.processes
        # tokens: tok[v][w] from share v to worker w (tick k's messages are in v's slot), one per pair so
        # that a token of a fast share's next tick is never counted for another's; done[w]: worker w's
        # slot of the tick is whole
        self._tok = [[ctx.Semaphore(0) for _ in range(n)] for _ in range(n)]
        self._done = [ctx.Semaphore(0) for _ in range(n)]
        sems = (self._tok, self._done)
        try:
            for w in range(1, self.processes):
                here, there = ctx.Pipe()
                p = ctx.Process(
                    target=_worker,
                    args=(w, loaded, build, self.groups, there, self._raw, sems),
                    name=f"flightsim-worker-{w}",
                    daemon=True,
                )
                p.start()
                there.close()
                self._procs.append(p)
                self._conns.append(here)
        except BaseException:
            self.close()
            raise

    def _wait_built(self) -> None:
        for w in range(1, self.processes):  # each share built, or its error raised (the first in UAV order)
            msg = self._recv(w)
            if msg != b"built":
                raise pickle.loads(msg)

    def _who(self, w: int) -> str:
        return _who(self.groups, w)

    def _check_workers(self, interrupted: list[bool] | None = None) -> None:
        """WorkerError when a worker exited; KeyboardInterrupt on Ctrl-C (``interrupted[0]``)."""
        if interrupted is not None and interrupted[0]:
            raise KeyboardInterrupt
        for w, p in enumerate(self._procs, start=1):
            if not p.is_alive():
                p.join(1.0)
                raise WorkerError(f"{self._who(w)} exited with code {p.exitcode} before the end of the run")

    def _recv(self, w: int) -> bytes:
        """The next message of worker ``w``; WorkerError when it exited."""
        conn = self._conns[w - 1]
        while not conn.poll(_POLL_S):
            self._check_workers()
        try:
            return conn.recv_bytes()
        except (EOFError, OSError):
            self._procs[w - 1].join(1.0)  # (its pipe closes as it exits, a moment before it can be waited for)
            self._check_workers()
            raise WorkerError(f"{self._who(w)} closed its pipe before the end of the run") from None

    def close(self) -> None:
        """Stop the workers (idempotent): the abort flag, every semaphore released, then joined (and
        terminated when one does not stop within seconds)."""
        if self._mv is not None:
            self._mv[0] = 1.0
            for s in (*(x for row in getattr(self, "_tok", ()) for x in row), *getattr(self, "_done", ())):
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
        if self._procs and self._mv is not None:
            self.worker_cpu_s = [self._mv[1 + w] for w in range(1, self.processes)]
        self._procs, self._conns = [], []

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass

    # -- the run ------------------------------------------------------------------------------------

    def run(self, progress: Callable[[int], None] | None = None, sink: LogSink | None = None) -> RunResult:
        """As :meth:`flightsim.sim.Simulation.run`: this process steps the first share and writes the
        log, the workers step the others."""
        sink = sink if sink is not None else self.sink
        if sink is None:
            raise ValueError("Simulation.run: no log sink (give one to the constructor or to run)")
        if self._mv is None or self._mv[0] != 0.0:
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
                # this process's share, its inboxes from the whole network (which the replay brings up to date)
                own = _Stepper(0, parts, self.groups, self.layout, self._mv, parts.network, self._who(0))
                tok, done, workers = self._tok, self._done, range(1, self.processes)

                def check() -> None:
                    self._check_workers(interrupted)

                for c in self._conns:
                    c.send_bytes(b"go")
                extras: dict[str, Any] = {}
                # iteration k: tick k's states checked, tick k - 1 written (the workers' slots whole), then
                # tick k's commands and plants; Ctrl-C between, as one process checks it between ticks
                for i in range(self.ticks + 2):
                    go = own.check(i) if i <= self.ticks else False
                    if i > 0:
                        k, t = i - 1, (i - 1) * self.dt  # (k, t: the tick being written, as in one process)
                        for v in workers:  # each worker's slot of tick k whole
                            _take(done[v], check)
                        slots = [replay.read(0, k, extras)] + [replay.read(w, k) for w in workers]
                        if replay.write_tick(k, t, slots):
                            break
                        if progress is not None and k % 250 == 0:
                            progress(k)
                    k = i  # (one process's loop at its Ctrl-C check: tick i, not begun; t of the one before)
                    if interrupted[0]:
                        raise KeyboardInterrupt
                    if go and own.commands(i):
                        for v in workers:
                            tok[0][v].release()
                        own.plants(i)
                    extras = own.finish(i)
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
                        try:
                            self.close()
                        finally:
                            for p in parts.plants:
                                p.close()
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

    def read(self, w: int, k: int, extras: dict | None = None) -> _Slot:
        """Share ``w``'s slot for tick k (whole: after its done token); its extras
        from the pipe when the header says so (``extras``: this process's own, in memory)."""
        mv, layout = self.sim._mv, self.sim.layout
        h, m0, s0, t0 = layout.at(w, k)
        hdr = mv[h : h + _HEADER].tolist()
        if extras is None:
            extras = pickle.loads(self.sim._recv(w)) if hdr[7] else {}
        s = _Slot()
        s.k = int(hdr[0])
        if s.k != k:
            raise WorkerError(f"{self.sim._who(w)} is at tick {s.k}, expected {k}")
        s.end_a, s.end_b, s.code, s.done = int(hdr[2]), int(hdr[3]), int(hdr[4]), int(hdr[5])
        n = len(self.sim.groups[w])
        s.extras = extras
        s.tape = mv[t0 : t0 + int(hdr[1])].tolist() if hdr[1] >= 0 else array("d", extras["tape"]).tolist()
        s.mins = mv[m0 : m0 + n].tolist()
        s.msgs = mv[s0 : s0 + _MSG * int(hdr[6])].tolist()
        s.phase, s.extra = extras.get("stop", (_GO, 0, None))[1:]
        for fid, fields in extras.get("fields", ()):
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
