"""Local process parallelism: (route, repetition) jobs spread over spawned processes.

A job is (scenario, route, repetition, seed): everything a process needs to drive one route and
return its record (DESIGN.md).  Each job process holds one SUMO (libsumo keeps one simulation
per process, hence processes, started with 'spawn'), builds the world, the agent and the
sensors once, from a picklable :class:`EvalJobSetup`, and drives the jobs it is handed.  The
records come back to the driver, which alone calls the run's callbacks (the report writer's
atomic per-route writes, progress), so reports and ``--resume`` work as with one process, and
the reports do not depend on which process drove which route (same seed per route x
repetition).  Tick-level callbacks that write per-route files (``--video``) run in the job
processes.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Sequence

from ctxdrive_sumo.errors import JobProcessDied, UserError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo

if TYPE_CHECKING:  # the runner is imported when jobs run
    from ctxdrive_sumo.runner import EpisodeConfig

MAX_WORKERS_PER_CORE = 4


def usable_cores() -> int:
    """The CPU cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def check_workers(workers: int, option: str = "--workers") -> int:
    """``workers`` if it lies in 1 .. 4 x cores, else a UserError."""
    limit = MAX_WORKERS_PER_CORE * usable_cores()
    if not 1 <= workers <= limit:
        raise UserError(f"{option} must lie in 1..{limit} ({MAX_WORKERS_PER_CORE} x {usable_cores()} cores), "
                        f"got {workers}")
    return workers


def torch_threads(workers: int) -> int:
    """Torch intra-op threads per job process: the cores shared out, at least one."""
    return max(1, usable_cores() // workers)


# -- what a job process builds and runs ----------------------------------------------------------
@dataclass(frozen=True)
class Job:
    """One (route, repetition) of a run; ``index`` is its position in the run."""

    route_id: str
    repetition: int
    index: int


@dataclass(frozen=True)
class JobResult:
    """What a job returns to the driver: the finalized record, the route's timeout, and what else
    the job made (sumo-collect: the route's meta.json)."""

    job: Job
    record: Any
    timeout_s: float
    extra: Any = None


@dataclass(frozen=True)
class EvalJobSetup:
    """Everything a job process needs to drive ``sumo-eval`` jobs (picklable; paths as given)."""

    scenario_cfg: Path
    routes_path: Path | None
    run: RunInfo
    agent_spec: str
    agent_config: str | None
    episode: EpisodeConfig
    video_dir: Path | None = None
    torch_threads: int = 1

    def build(self) -> "_EvalJobRunner":
        return _EvalJobRunner(self)


class _JobRunner:
    """What every job process holds: the scenario, its world and the routes planned so far."""

    def __init__(self, scenario_cfg: Path, routes_path: Path | None, run: RunInfo, episode: EpisodeConfig):
        from ctxdrive_sumo.monitor import protocol_config
        from ctxdrive_sumo.scenario import load_scenario
        from ctxdrive_sumo.world.map import load_world
        self.run_info, self.episode = run, episode
        self.scenario = load_scenario(scenario_cfg, routes_path)
        self.specs = {s.route_id: s for s in self.scenario.read_routes()}
        self.world = load_world(self.scenario.net_path, self.scenario.additional_files)
        self.protocol = protocol_config(run.protocol)
        self._plans: dict[str, Any] = {}

    def drive(self, job: Job, agent, sensor_suite, callbacks: Sequence[Callback]) -> tuple[RouteStart, Any]:
        """Drive ``job`` as :func:`~ctxdrive_sumo.runner.run_routes` drives a route; returns the route
        and its finalized record."""
        from ctxdrive_sumo.evaluation import finalize_record
        from ctxdrive_sumo.monitor import Monitor
        from ctxdrive_sumo.routes import plan_route
        from ctxdrive_sumo.runner import drive_route
        plan = self._plans.get(job.route_id)
        if plan is None:
            plan = self._plans[job.route_id] = plan_route(self.world, self.specs[job.route_id])
        monitor = Monitor(self.world, plan, self.protocol, self.scenario.step_length_s)
        return drive_route(self.run_info, self.scenario, self.world, plan, job.repetition, job.index, agent,
                           monitor, sensor_suite, callbacks, self.episode, finalize_record)


class _EvalJobRunner(_JobRunner):
    """The agent, its sensors and the per-process callbacks (``--video``) of a sumo-eval job process."""

    def __init__(self, setup: EvalJobSetup):
        from ctxdrive_sumo.agents.loader import create_agent
        super().__init__(setup.scenario_cfg, setup.routes_path, setup.run, setup.episode)
        self.agent = create_agent(setup.agent_spec, setup.agent_config)
        _limit_torch_threads(setup.torch_threads)
        self.sensor_suite = None
        names = list(getattr(self.agent, "sensors", lambda: [])())
        if names:
            from ctxdrive_sumo.sensors.suite import SensorSuite
            self.sensor_suite = SensorSuite(self.world, names, getattr(self.agent, "sensor_config", lambda: None)())
        self.callbacks: list[Callback] = []
        if setup.video_dir is not None:
            from ctxdrive_sumo.sensors.debug import VideoWriterCallback
            self.callbacks.append(VideoWriterCallback(setup.video_dir))

    def run(self, job: Job) -> JobResult:
        route, record = self.drive(job, self.agent, self.sensor_suite, self.callbacks)
        return JobResult(job=job, record=record, timeout_s=route.timeout_s)


@dataclass(frozen=True)
class CollectJobSetup:
    """Everything a job process needs to drive ``sumo-collect`` jobs of one scenario (picklable).

    The recorder runs in the job process: it writes the route's folder (log, frames, meta.json
    last), exactly as with one process."""

    scenario_cfg: Path
    run: RunInfo
    episode: EpisodeConfig
    scenario_dir: Path
    every_ticks: int
    meta: Any  # the dataset-level fields of every route's meta.json
    noise: float = 0.0  # --noise: the probability per second of a noise burst
    render_horizon: int | None = None  # --render: the future waypoints per label

    def build(self) -> "_CollectJobRunner":
        return _CollectJobRunner(self)


class _CollectJobRunner(_JobRunner):
    """The expert driver and the scene recorder of a sumo-collect job process."""

    def __init__(self, setup: CollectJobSetup):
        from ctxdrive_sumo.collect.noise import CollectionDriver, NoiseConfig
        from ctxdrive_sumo.collect.recorder import SceneRecorder, route_folder_name
        super().__init__(setup.scenario_cfg, None, setup.run, setup.episode)
        self.driver = CollectionDriver(noise=NoiseConfig(setup.noise))
        render = None
        if setup.render_horizon is not None:
            from ctxdrive_sumo.collect.render import RouteRenderer
            render = RouteRenderer(self.world, self.scenario.step_length_s, setup.render_horizon)
        folder = setup.scenario_dir
        self.recorder = SceneRecorder(self.driver, lambda r: folder / route_folder_name(r.route_id, r.repetition),
                                      setup.every_ticks, setup.meta, render)

    def run(self, job: Job) -> JobResult:
        route, record = self.drive(job, self.driver, None, [self.recorder])
        return JobResult(job=job, record=record, timeout_s=route.timeout_s, extra=self.recorder.finished[-1])


def _limit_torch_threads(threads: int) -> None:
    torch = sys.modules.get("torch")  # only where the agent brought torch in
    if torch is not None:
        torch.set_num_threads(threads)


_PROCESS: dict[str, Any] = {}  # the job process's setup and what it built (one run per process)


def _run_job(setup, job: Job) -> JobResult:
    """In a job process: build what ``setup`` describes on the first job, then drive ``job``."""
    if _PROCESS.get("setup") != setup:
        _PROCESS.clear()
        _PROCESS["runner"] = setup.build()
        _PROCESS["setup"] = setup
    return _PROCESS["runner"].run(job)


# -- the driver ----------------------------------------------------------------------------------
def _leave_interrupts_to_the_driver() -> None:
    """Job processes ignore Ctrl-C: the driver ends them (the routes in flight are not recorded, so
    ``--resume`` drives them again)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _job_order(fut) -> int:
    return -1 if fut.exception() is not None else fut.result().job.index


def run_jobs(setup, jobs: Sequence[Job], workers: int, on_result: Callable[[JobResult], None]) -> None:
    """Run ``jobs`` on up to ``workers`` spawned processes; ``on_result`` is called in this process
    as each job ends (jobs ending together: in run order).  An exception raised by a job (an agent
    that cannot be set up) or by ``on_result``, and Ctrl-C, end the job processes and are raised
    here; a job process that dies raises :class:`JobProcessDied`."""
    if not jobs:
        return
    pool = ProcessPoolExecutor(max_workers=min(workers, len(jobs)), mp_context=multiprocessing.get_context("spawn"),
                               initializer=_leave_interrupts_to_the_driver)
    try:
        pending = {pool.submit(_run_job, setup, job) for job in jobs}
        while pending:
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in sorted(finished, key=_job_order):
                on_result(fut.result())
    except BrokenProcessPool as exc:
        raise JobProcessDied(f"a job process died ({exc}); finished routes are saved") from None
    except BaseException:
        # the executor has no call to end running jobs: its processes are terminated one by one
        for process in list((getattr(pool, "_processes", None) or {}).values()):
            process.terminate()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def run_routes_parallel(run: RunInfo, world, plans: Sequence, setup, workers: int,
                        callbacks: Sequence[Callback], done: set[tuple[str, int]] = frozenset()) -> list[JobResult]:
    """:func:`~ctxdrive_sumo.runner.run_routes` over ``workers`` processes: the same callbacks, here in
    the driver, with ``on_route_start`` and ``on_route_end`` called together as each job ends (no
    ``on_step``); returns the results of the jobs run, in run order."""
    from ctxdrive_sumo.runner import planned_jobs
    by_id = {p.route_id: p for p in plans}
    jobs = [Job(plan.route_id, rep, index) for plan, rep, index in planned_jobs(run, plans, done)]
    results: list[JobResult] = []

    def on_result(result: JobResult) -> None:
        job = result.job
        route = RouteStart(run=run, route_id=job.route_id, repetition=job.repetition, index=job.index,
                           plan=by_id[job.route_id], world=world, timeout_s=result.timeout_s)
        for cb in callbacks:
            cb.on_route_start(route)
        for cb in callbacks:
            cb.on_route_end(route, result.record)
        results.append(result)

    for cb in callbacks:
        cb.on_run_start(run)
    run_jobs(setup, jobs, workers, on_result)
    results.sort(key=lambda r: r.job.index)
    for cb in callbacks:
        cb.on_run_end(run, [r.record for r in results])
    return results
