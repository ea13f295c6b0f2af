"""The job processes of a parallel run: spawned, one pipe each, a dead one replaced.

The driver hands each process one job at a time over its pipe and waits on every pipe and every
process sentinel at once, so it sees a job's progress, its result, and a process that dies
(killed, segfault, out of memory) as soon as they happen.  A job whose process died is driven
again once, on a fresh process; dying twice, it is reported to ``on_crash`` and the run goes on.

Messages from a job process: ``("ready", info)`` once its setup is built, ``("progress", p)``
while a route runs, ``("result", r)`` when it ends, ``("error", exc)`` when the setup or a job
raised (the run ends with that exception).  The driver sends a job, or ``None``: stop.
"""

from __future__ import annotations

import multiprocessing
import pickle
import signal
import time
from collections import deque
from dataclasses import dataclass, field
from multiprocessing.connection import wait
from typing import Any, Callable, Sequence

from ctxdrive_sumo.errors import JobProcessDied
from ctxdrive_sumo.hooks import Callback

ATTEMPTS = 2  # a job is driven at most twice: once, and once more after its process died
PROGRESS_EVERY_S = 0.5  # wall time between two progress messages of a job


@dataclass(frozen=True)
class JobProgress:
    """How far a running job is: ``job`` as handed out, completion, simulated and wall seconds."""

    job: Any
    route_completion_pct: float
    sim_time_s: float
    wall_time_s: float


class ProgressSender(Callback):
    """In a job process: the route's progress to the driver, at most every ``every_s`` of wall time."""

    def __init__(self, send: Callable[[tuple], None], job, every_s: float = PROGRESS_EVERY_S):
        self.send, self.job, self.every_s, self._last = send, job, every_s, 0.0

    def on_step(self, step) -> None:
        now = time.perf_counter()
        if now - self._last >= self.every_s:
            self._last = now
            self.send(("progress", JobProgress(self.job, step.route_completion_pct, step.snapshot.time_s,
                                               step.wall_time_s)))


def _picklable(exc: BaseException) -> BaseException:
    try:
        pickle.dumps(exc)
        return exc
    except Exception:  # an exception type that does not survive pickling: its text does
        return RuntimeError(f"{type(exc).__name__}: {exc}")


def job_process_main(setup, conn) -> None:
    """A job process: build ``setup`` (``setup.build()``: a runner with ``run(job, callbacks)``,
    ``info()`` and ``close()``), then drive the jobs received until ``None``.  Ctrl-C is left to the
    driver, which ends the processes."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        runner = setup.build()
    except BaseException as exc:
        conn.send(("error", _picklable(exc)))
        return
    try:
        conn.send(("ready", runner.info()))
        while (job := conn.recv()) is not None:
            try:
                result = runner.run(job, [ProgressSender(conn.send, job)])
            except BaseException as exc:
                conn.send(("error", _picklable(exc)))
                return
            conn.send(("result", result))
    finally:
        runner.close()  # the agent's destroy()


@dataclass(eq=False)
class _Slot:
    """One job process as the driver sees it."""

    process: Any
    conn: Any
    job: Any = None  # the job in flight
    stopped: bool = False  # sent None
    gone: bool = False  # its pipe reached end of file


@dataclass
class _Pool:
    setup: Any
    jobs: deque
    workers: int
    on_result: Callable[[Any], None]
    on_crash: Callable[[Any, str], None]
    on_ready: Callable[[Any], None] | None = None
    on_progress: Callable[[JobProgress], None] | None = None
    slots: list = field(default_factory=list)
    attempts: dict = field(default_factory=dict)
    ready: bool = False

    def start(self) -> None:
        ctx = multiprocessing.get_context("spawn")
        parent, child = ctx.Pipe()
        process = ctx.Process(target=job_process_main, args=(self.setup, child), daemon=True)
        process.start()
        child.close()
        self.slots.append(_Slot(process, parent))

    def hand_out(self, slot: _Slot) -> None:
        """The next job to ``slot``, or ``None`` (stop); a process already gone keeps nothing."""
        job = self.jobs.popleft() if self.jobs else None
        try:
            slot.conn.send(job)
        except OSError:  # it died after its last message: the job waits for another process
            if job is not None:
                self.jobs.appendleft(job)
            slot.stopped = True
            return
        slot.job, slot.stopped = job, job is None
        if job is not None:
            self.attempts[job] = self.attempts.get(job, 0) + 1

    def receive(self, slot: _Slot) -> None:
        try:
            kind, payload = slot.conn.recv()
        except (EOFError, OSError):
            slot.gone = True
            return
        if kind == "error":
            raise payload
        if kind == "ready":
            if not self.ready and self.on_ready is not None:
                self.on_ready(payload)
            self.ready = True
            self.hand_out(slot)
        elif kind == "progress":
            if self.on_progress is not None:
                self.on_progress(payload)
        elif kind == "result":
            slot.job = None
            self.on_result(payload)
            self.hand_out(slot)

    def died(self, slot: _Slot) -> None:
        """``slot``'s process ended: drain its pipe, then retry or give up its job."""
        while not slot.gone and slot.conn.poll():
            self.receive(slot)
        slot.process.join()
        self.slots.remove(slot)
        slot.conn.close()
        if not (slot.stopped and slot.job is None):  # not a process that was told to stop
            code = slot.process.exitcode
            if slot.job is None:
                raise JobProcessDied(f"a job process died while setting up (exit code {code})")
            why = f"its job process died (exit code {code}) on {self.attempts[slot.job]} attempt(s)"
            if self.attempts[slot.job] < ATTEMPTS:
                self.jobs.appendleft(slot.job)
            else:
                self.on_crash(slot.job, why)
        # a job put back may find every other process told to stop: a fresh one takes it
        active = sum(not s.stopped for s in self.slots)
        for _ in range(min(len(self.jobs), self.workers - active)):
            self.start()

    def loop(self) -> None:
        while self.slots:
            by_object = {}
            for slot in self.slots:
                if not slot.gone:
                    by_object[slot.conn] = slot
                by_object[slot.process.sentinel] = slot
            ready = wait(list(by_object))
            ended = []
            for obj in ready:  # messages first: a result sent just before the process ended counts
                slot = by_object[obj]
                if obj is slot.conn and slot in self.slots:
                    self.receive(slot)
                elif obj is not slot.conn:
                    ended.append(slot)
            for slot in ended:
                if slot in self.slots:
                    self.died(slot)

    def terminate(self) -> None:
        for slot in self.slots:
            slot.process.terminate()
        for slot in self.slots:
            slot.process.join(5)
            slot.conn.close()


def run_pool(setup, jobs: Sequence, workers: int, on_result: Callable[[Any], None],
             on_crash: Callable[[Any, str], None], on_ready: Callable[[Any], None] | None = None,
             on_progress: Callable[[JobProgress], None] | None = None) -> None:
    """Drive ``jobs`` (hashable) on up to ``workers`` spawned processes built from ``setup``.

    ``on_ready(info)`` is called once, when the first process has built its setup (before any
    result); ``on_result`` as each job ends; ``on_progress`` as running jobs report; ``on_crash(job,
    why)`` for a job whose process died on both attempts.  An exception from a job process (its
    setup or a job raised) or from a callback, and Ctrl-C, end every process and are raised here.
    """
    if not jobs:
        return
    pool = _Pool(setup, deque(jobs), workers, on_result, on_crash, on_ready, on_progress)
    try:
        for _ in range(min(workers, len(jobs))):
            pool.start()
        pool.loop()
    finally:
        pool.terminate()
