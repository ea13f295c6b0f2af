"""``--ray [ADDRESS]``: the jobs of a parallel run as Ray actor tasks (optional extra ``ray``).

Each of the N Ray actors is a job process (one CPU, one SUMO): it builds the run's setup once
(scenario, world, agent, sensors) and drives the jobs it is handed; records come back to the
driver, which alone writes the run folder, as with local job processes (``pool.py``).  An
actor that dies (killed, lost node) has its job driven once more on a fresh actor; dying
twice, the job is reported to ``on_crash`` and the run goes on.

Files: the setup carries paths, not file contents, so the scenario files (sumocfg, network,
routes, additional files), a file agent and its config must exist at the same absolute path on
every node (a shared file system, or the same checkout everywhere), and ctxdrive-sumo must be
installed there.  What job processes write themselves (``--video``, sumo-collect's route
folders) is written on the node that drove the job: on a cluster ``--out`` must be shared too.
A local Ray (no ADDRESS) needs none of this.
"""

from __future__ import annotations

import dataclasses
import socket
from collections import deque
from pathlib import Path
from typing import Any, Callable, Sequence

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.pool import ATTEMPTS

CONNECT_TIMEOUT_S = 5.0


def import_ray():
    """The ``ray`` module, or a UserError saying how to install it."""
    try:
        import ray
    except ImportError:
        raise UserError("--ray needs Ray: pip install -e \".[ray]\"") from None
    return ray


def check_reachable(address: str) -> None:
    """A UserError unless ``host:port`` (or ``ray://host:port``) accepts a TCP connection within
    a few seconds; ``auto`` (Ray finds a local cluster) is left to Ray."""
    if address == "auto":
        return
    hostport = address.split("://", 1)[-1]
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit():
        raise UserError(f"--ray {address}: expected HOST:PORT, ray://HOST:PORT or auto")
    try:
        socket.create_connection((host, int(port)), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        raise UserError(f"--ray {address}: cannot reach the Ray cluster: {exc.strerror or exc}") from None


def start_ray(address: str | None, workers: int):
    """Connect to the cluster at ``address``, or start a local Ray with ``workers`` CPUs."""
    ray = import_ray()
    if address:
        check_reachable(address)
    try:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
    except (ConnectionError, RuntimeError, ValueError) as exc:
        where = f"the Ray cluster at {address}" if address else "a local Ray"
        raise UserError(f"--ray: cannot start {where}: {str(exc).splitlines()[0] if str(exc) else exc}") from None
    return ray


def absolute_paths(setup):
    """``setup`` with every Path field (and those of its ``run``) made absolute, so that job
    processes with another working directory find the same files."""
    changes = {}
    for f in dataclasses.fields(setup):
        value = getattr(setup, f.name)
        if isinstance(value, Path):
            changes[f.name] = value.resolve()
        elif f.name == "run" and dataclasses.is_dataclass(value):
            changes[f.name] = absolute_paths(value)
    return dataclasses.replace(setup, **changes)


class _JobActor:
    """A Ray actor holding one built setup (what a local job process holds)."""

    def __init__(self, setup):
        self.runner = setup.build()

    def info(self):
        return self.runner.info()

    def run(self, job):
        return self.runner.run(job, [])

    def close(self) -> None:
        self.runner.close()


def _cause(ray, exc: BaseException) -> BaseException:
    """The job's own exception inside a RayTaskError (an agent that cannot be set up: AgentError)."""
    cause = getattr(exc, "cause", None)
    return cause if isinstance(cause, BaseException) and isinstance(exc, ray.exceptions.RayTaskError) else exc


def run_ray(setup, jobs: Sequence, workers: int, on_result: Callable[[Any], None],
            on_crash: Callable[[Any, str], None], on_ready: Callable[[Any], None] | None = None,
            address: str | None = None) -> None:
    """:func:`~ctxdrive_sumo.pool.run_pool` on Ray actors (see module docstring); Ray is shut
    down at the end (the cluster itself stays up)."""
    if not jobs:
        return
    ray = start_ray(address, workers)
    try:
        _drive(ray, absolute_paths(setup), deque(jobs), workers, on_result, on_crash, on_ready)
    finally:
        ray.shutdown()


def _drive(ray, setup, queue: deque, workers: int, on_result, on_crash, on_ready) -> None:
    actor_class = ray.remote(num_cpus=1, max_restarts=0)(_JobActor)
    actors = [actor_class.remote(setup) for _ in range(min(workers, len(queue)))]
    try:
        ready = ray.get([a.info.remote() for a in actors])
    except ray.exceptions.RayTaskError as exc:
        raise _cause(ray, exc) from None
    if on_ready is not None:
        on_ready(ready[0])
    attempts: dict = {}
    running: dict = {}  # object ref -> (actor, job)

    def hand_out(actor) -> None:
        job = queue.popleft()
        attempts[job] = attempts.get(job, 0) + 1
        running[actor.run.remote(job)] = (actor, job)

    for actor in actors:
        if queue:
            hand_out(actor)
    while running:
        (ref,), _ = ray.wait(list(running), num_returns=1)
        actor, job = running.pop(ref)
        try:
            result = ray.get(ref)
        except ray.exceptions.RayActorError:
            ray.kill(actor, no_restart=True)
            actors.remove(actor)
            if attempts[job] < ATTEMPTS:
                queue.appendleft(job)
            else:
                on_crash(job, f"its Ray actor died on {attempts[job]} attempt(s)")
            if queue:
                actors.append(actor_class.remote(setup))
                hand_out(actors[-1])
            continue
        except ray.exceptions.RayTaskError as exc:
            raise _cause(ray, exc) from None
        on_result(result)
        if queue:
            hand_out(actor)
    for actor in actors:
        try:
            ray.get(actor.close.remote(), timeout=30)
        except ray.exceptions.RayError:  # an actor that died since its last job: nothing to close
            pass
