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

import argparse
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Mapping, Sequence

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo

if TYPE_CHECKING:  # the runner is imported when jobs run
    from ctxdrive_sumo.runner import EpisodeConfig

MAX_WORKERS_PER_CORE = 4
#: the memory one job process may take: about 1 GB with the BEV and three cameras on town05
#: (docs/parallel.md), so a default job count never asks for more than the machine has
JOB_MEMORY_BYTES = 1_200_000_000


def usable_cores() -> int:
    """The CPU cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


def _available_memory_bytes() -> int | None:
    """MemAvailable of /proc/meminfo (None where there is none)."""
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError, IndexError):
        pass
    return None


def default_workers(jobs: int) -> int:
    """The job processes of a run of ``jobs`` (route, repetition) jobs when ``--workers`` is not
    given: one per usable core, no more than there are jobs or than the available memory holds at
    JOB_MEMORY_BYTES each, at least 1 (1 drives the run in this process)."""
    n = min(usable_cores(), jobs)
    memory = _available_memory_bytes()
    if memory is not None:
        n = min(n, memory // JOB_MEMORY_BYTES)
    return max(1, n)


def check_workers(workers: int, option: str = "--workers") -> int:
    """``workers`` if it lies in 1 .. 4 x cores, else a UserError."""
    limit = MAX_WORKERS_PER_CORE * usable_cores()
    if not 1 <= workers <= limit:
        raise UserError(f"{option} must lie in 1..{limit} ({MAX_WORKERS_PER_CORE} x {usable_cores()} cores), "
                        f"got {workers}")
    return workers


def workers_arg(text: str) -> int:
    """``--workers``: a whole number, or ``auto``: one job process per usable core (each job is one
    single-threaded SUMO, so this fills the machine without oversubscribing it)."""
    if text == "auto":
        return usable_cores()
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number or auto, got {text!r}") from None


def add_job_arguments(p: argparse.ArgumentParser) -> None:
    """``--workers`` and ``--ray``, as sumo-eval and sumo-collect both take them."""
    p.add_argument("--workers", type=workers_arg, metavar="N",
                   help="job processes driving routes side by side, one SUMO each (default: one per "
                        "core, at most one per job and what memory holds; 1: in this process); auto: one "
                        "per core")
    p.add_argument("--ray", nargs="?", const="", metavar="ADDRESS",
                   help="drive the jobs as Ray tasks: on the cluster at ADDRESS (HOST:PORT, auto), or on a "
                        "local Ray without ADDRESS (needs the ray extra; scenario files on a shared path)")


def workers_of(args: argparse.Namespace) -> int | None:
    """The job count of parsed :func:`add_job_arguments`: as given, else this machine's cores with
    ``--ray``, and None without (:func:`default_workers`, once the jobs are known)."""
    if args.workers is not None:
        return args.workers
    return usable_cores() if args.ray is not None else None


def check_job_options(workers: int | None, ray: str | None) -> None:
    """A UserError for a job count that does not fit: 1 .. 4 x cores here, at least 1 on a cluster
    (whose size is not known here); None is :func:`default_workers`'s."""
    if workers is None:
        return
    if ray:
        if workers < 1:
            raise UserError(f"--workers must be at least 1, got {workers}")
    elif workers != 1 or ray is not None:
        check_workers(workers)


def job_threads(workers: int) -> int:
    """Threads per job process for torch and OpenCV: the cores shared out, at least one (OpenCV's
    warps and torch would otherwise each start a thread per core in every process)."""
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
    threads: int = 1  # torch and OpenCV threads of the process (job_threads)
    #: a suite's other sumocfgs (``ctxdrive_sumo.suite``), each as (the RunInfo its records carry, whose
    #: ``scenario_path`` is the sumocfg; its route file; its route ids): a job on one of those ids is
    #: driven there, on the scenario and world loaded when a job first needs them
    parts: tuple[tuple[RunInfo, Path, tuple[str, ...]], ...] = ()
    #: where the run's shared model listens (``inference.InferenceServer``), if the agent shares one
    shared_model: Any = None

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
        from ctxdrive_sumo.inference import connect, set_process_model
        super().__init__(setup.scenario_cfg, setup.routes_path, setup.run, setup.episode)
        if setup.shared_model is not None:
            set_process_model(connect(setup.shared_model))
        self.agent = create_agent(setup.agent_spec, setup.agent_config)
        _limit_threads(setup.threads)
        self._sensor_names = list(getattr(self.agent, "sensors", lambda: [])())
        self._sensor_config = getattr(self.agent, "sensor_config", lambda: None)() if self._sensor_names else None
        self.sensor_suite = self._make_sensors(self.world)
        self._other_parts = {rid: (run, routes) for run, routes, ids in setup.parts for rid in ids}
        self._parts: dict[Path, tuple[_JobRunner, Any]] = {}
        self.callbacks: list[Callback] = []
        if setup.video_dir is not None:
            from ctxdrive_sumo.sensors.debug import VideoWriterCallback
            self.callbacks.append(VideoWriterCallback(setup.video_dir))

    def _make_sensors(self, world):
        if not self._sensor_names:
            return None
        from ctxdrive_sumo.sensors.suite import SensorSuite
        return SensorSuite(world, self._sensor_names, self._sensor_config)

    def _runner_of(self, route_id: str) -> tuple[_JobRunner, Any]:
        """The runner and sensors that drive ``route_id``: this process's first scenario, or the
        suite part that has the route (loaded once, when a job first needs it)."""
        other = self._other_parts.get(route_id)
        if other is None:
            return self, self.sensor_suite
        run, routes = other
        if run.scenario_path not in self._parts:
            part = _JobRunner(run.scenario_path, routes, run, self.episode)
            self._parts[run.scenario_path] = (part, self._make_sensors(part.world))
        return self._parts[run.scenario_path]

    def run(self, job: Job, callbacks: Sequence[Callback] = ()) -> JobResult:
        runner, sensors = self._runner_of(job.route_id)
        route, record = runner.drive(job, self.agent, sensors, [*self.callbacks, *callbacks])
        return JobResult(job=job, record=record, timeout_s=route.timeout_s)

    def info(self) -> dict:
        """What the driver learns once the process is set up: the agent's sensors (results.json)."""
        return {"sensors": list(getattr(self.agent, "sensors", lambda: [])())}

    def close(self) -> None:
        destroy = getattr(self.agent, "destroy", None)
        if destroy is not None:
            destroy()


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
    threads: int = 1  # OpenCV threads of the process (job_threads; --render draws images)

    def build(self) -> "_CollectJobRunner":
        return _CollectJobRunner(self)


class _CollectJobRunner(_JobRunner):
    """The expert driver and the scene recorder of a sumo-collect job process."""

    def __init__(self, setup: CollectJobSetup):
        from ctxdrive_sumo.collect.noise import CollectionDriver, NoiseConfig
        from ctxdrive_sumo.collect.recorder import SceneRecorder, route_folder_name
        super().__init__(setup.scenario_cfg, None, setup.run, setup.episode)
        _limit_threads(setup.threads)
        self.driver = CollectionDriver(noise=NoiseConfig(setup.noise))
        render = None
        if setup.render_horizon is not None:
            from ctxdrive_sumo.collect.render import RouteRenderer
            render = RouteRenderer(self.world, self.scenario.step_length_s, setup.render_horizon)
        folder = setup.scenario_dir
        self.recorder = SceneRecorder(self.driver, lambda r: folder / route_folder_name(r.route_id, r.repetition),
                                      setup.every_ticks, setup.meta, render)

    def run(self, job: Job, callbacks: Sequence[Callback] = ()) -> JobResult:
        route, record = self.drive(job, self.driver, None, [self.recorder, *callbacks])
        return JobResult(job=job, record=record, timeout_s=route.timeout_s, extra=self.recorder.finished[-1])

    def info(self) -> dict:
        return {"sensors": []}

    def close(self) -> None:
        pass


def _limit_threads(threads: int) -> None:
    import cv2
    cv2.setNumThreads(threads)
    torch = sys.modules.get("torch")  # only where the agent brought torch in
    if torch is not None:
        torch.set_num_threads(threads)


# -- the driver ----------------------------------------------------------------------------------
def run_jobs(setup, jobs: Sequence[Job], workers: int, on_result: Callable[[JobResult], None],
             on_crash: Callable[[Job, str], None], on_ready: Callable[[dict], None] | None = None,
             on_progress: Callable[[Any], None] | None = None, ray_address: str | None = None) -> None:
    """Run ``jobs`` on up to ``workers`` spawned processes (``pool.py``), or on Ray actors when
    ``ray_address`` is given ('' for a local Ray; ``ray_jobs.py``).  ``on_ready(info)`` comes once,
    before any result; ``on_result`` as each job ends; ``on_progress`` as running jobs report
    (local processes only); ``on_crash(job, why)`` for a job whose process died twice.  An
    exception raised by a job (an agent that cannot be set up) or by a callback, and Ctrl-C, end
    the job processes and are raised here."""
    if ray_address is not None:
        from ctxdrive_sumo.ray_jobs import run_ray
        run_ray(setup, jobs, workers, on_result, on_crash, on_ready, address=ray_address or None)
        return
    from ctxdrive_sumo.pool import run_pool
    run_pool(setup, jobs, workers, on_result, on_crash, on_ready, on_progress)


def crashed_result(run: RunInfo, world, plan, setup, job: Job, why: str) -> JobResult:
    """The result of a job whose process died on every attempt: "Failed - Simulation crashed",
    scored as reached (nothing: completion 0), ``why`` in the record's error column."""
    from ctxdrive_sumo.evaluation import finalize_record
    from ctxdrive_sumo.monitor import Monitor, protocol_config
    from ctxdrive_sumo.runner import STATUS_SIM_CRASHED, RouteOutcome
    from ctxdrive_sumo.scenario import load_scenario
    step_length_s = load_scenario(setup.scenario_cfg).step_length_s
    monitor = Monitor(world, plan, protocol_config(run.protocol), step_length_s)
    route = RouteStart(run=run, route_id=job.route_id, repetition=job.repetition, index=job.index, plan=plan,
                       world=world, timeout_s=monitor.timeout_s)
    outcome = RouteOutcome(record=monitor.finish(None, status_override=STATUS_SIM_CRASHED), ticks=0,
                           wall_time_s=0.0, agent_time_s=0.0, error=why)
    return JobResult(job=job, record=finalize_record(route, outcome), timeout_s=monitor.timeout_s)


def run_routes_parallel(run: RunInfo, world, plans: Sequence, setup, workers: int,
                        callbacks: Sequence[Callback], done: set[tuple[str, int]] = frozenset(),
                        on_ready: Callable[[dict], None] | None = None,
                        ray_address: str | None = None,
                        parts: Mapping[str, tuple[RunInfo, Any]] | None = None) -> list[JobResult]:
    """:func:`~ctxdrive_sumo.runner.run_routes` over ``workers`` processes: the same callbacks, here in
    the driver, with ``on_route_start`` and ``on_route_end`` called together as each job ends (no
    ``on_step``; a callback with ``on_job_progress(route, pct, sim_s, wall_s)`` hears the running
    jobs).  ``on_run_start`` waits for the first process to be set up (``on_ready(info)``), so a
    setup that fails writes nothing.  A job whose process died twice gets a "Failed - Simulation
    crashed" record.  A suite's ``parts`` map a route id to (the RunInfo its routes carry, its world);
    without them every route has ``run`` and ``world``.  Returns the results of the jobs driven to
    their end, in run order."""
    from ctxdrive_sumo.runner import planned_jobs
    by_id = {p.route_id: p for p in plans}
    jobs = [Job(plan.route_id, rep, index) for plan, rep, index in planned_jobs(run, plans, done)]
    results: list[JobResult] = []
    records: list = []
    listeners = [cb for cb in callbacks if hasattr(cb, "on_job_progress")]
    started = []

    def start(info: dict | None = None) -> None:
        if info is not None and on_ready is not None:
            on_ready(info)
        started.append(True)
        for cb in callbacks:
            cb.on_run_start(run)

    def part(route_id: str) -> tuple[RunInfo, Any]:
        return parts[route_id] if parts else (run, world)

    def route_of(job: Job, timeout_s: float) -> RouteStart:
        route_run, route_world = part(job.route_id)
        return RouteStart(run=route_run, route_id=job.route_id, repetition=job.repetition, index=job.index,
                          plan=by_id[job.route_id], world=route_world, timeout_s=timeout_s)

    def report(result: JobResult) -> None:
        route = route_of(result.job, result.timeout_s)
        for cb in callbacks:
            cb.on_route_start(route)
        for cb in callbacks:
            cb.on_route_end(route, result.record)
        records.append(result)

    def on_result(result: JobResult) -> None:
        report(result)
        results.append(result)

    def on_crash(job: Job, why: str) -> None:
        report(crashed_result(*part(job.route_id), by_id[job.route_id], setup, job, why))

    def on_progress(p) -> None:
        for cb in listeners:
            cb.on_job_progress(route_of(p.job, 0.0), p.route_completion_pct, p.sim_time_s, p.wall_time_s)

    run_jobs(setup, jobs, workers, on_result, on_crash, start, on_progress if listeners else None, ray_address)
    if not started:  # nothing was left to drive
        start()
    results.sort(key=lambda r: r.job.index)
    records.sort(key=lambda r: r.job.index)
    for cb in callbacks:
        cb.on_run_end(run, [r.record for r in records])
    return results
