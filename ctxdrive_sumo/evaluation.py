"""One evaluation run: plan the routes, build the monitor per route, wire the callbacks.

This is the glue between the CLI (which parses) and the runner (which drives):
it turns an :class:`~ctxdrive_sumo.cli.evaluate.EvalOptions` and a
:class:`~ctxdrive_sumo.suite.RunSet` (one sumocfg's routes, or a suite's) into a run folder
with reports, and handles ``--resume``.  A suite's routes are driven in one run, each on its
own sumocfg, so the reports (one record per route, keyed by route id and repetition) and the
global summary cover them all.
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path
from typing import Sequence

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.events.report import EventsCsvWriter
from ctxdrive_sumo.events.spec import route_events
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.runner import EpisodeConfig, RouteOutcome, run_routes
from ctxdrive_sumo.suite import RunSet


def _agent_label(spec: str) -> str:
    return spec if ":" not in spec else spec.rsplit(":", 1)[1] + " (" + Path(spec.rsplit(":", 1)[0]).name + ")"


def finalize_record(route: RouteStart, outcome: RouteOutcome):
    """The route's record with the run-level columns (wall time, agent time, the crash's error)."""
    extra = {"agent_time_s": outcome.agent_time_s}
    if outcome.error:
        extra["error"] = outcome.error
    if outcome.events:
        extra["events"] = list(outcome.events)
    return outcome.record.with_run_info(route, wall_time_s=outcome.wall_time_s, **extra)


def part_runs(run: RunInfo, runset: RunSet, seed: int | None) -> dict[str, RunInfo]:
    """Route id -> the RunInfo its route carries: the run's, with the route's own sumocfg (the
    records' ``scenario``) and its seed (``seed``, else the sumocfg's)."""
    out = {}
    for part in runset.parts:
        part_run = replace(run, scenario=part.scenario.name, scenario_path=part.scenario.cfg_path,
                           seed=seed if seed is not None else part.scenario.seed)
        out.update({plan.route_id: part_run for plan in part.plans})
    return out


def evaluate(opts, runset: RunSet, agent, out_dir: Path, extra_callbacks: Sequence[Callback] = ()) -> list:
    """Run ``agent`` on the planned routes of ``runset`` and write the reports into ``out_dir``;
    returns all records.

    With ``opts.resume`` the records already in ``out_dir`` are kept and their routes skipped.
    ``opts.workers`` > 1 (or ``opts.ray``) drives the routes in job processes, and ``agent`` is None.
    """
    from ctxdrive_sumo.cli.progress import ProgressCallback, results_table
    from ctxdrive_sumo.report import RESULTS_JSON, ReportWriter, load_resume

    workers = getattr(opts, "workers", None) or 1  # None is the CLI default before it is resolved: one process
    parallel = workers > 1 or getattr(opts, "ray", None) is not None
    max_ticks = getattr(opts, "max_ticks", None)
    events = {}
    if not getattr(opts, "no_events", False):
        for part in runset.parts:
            events.update(route_events(part.scenario.routes_path, part.world, part.plans))
    protocol = protocol_config(opts.protocol)
    plans = runset.plans
    seed = opts.seed if opts.seed is not None else runset.parts[0].scenario.seed
    run = RunInfo(scenario=runset.name, scenario_path=runset.path, out_dir=Path(out_dir),
                  agent=_agent_label(opts.agent), seed=seed, protocol=protocol.name,
                  route_ids=tuple(p.route_id for p in plans), repetitions=opts.repetitions)
    runs = part_runs(run, runset, opts.seed)
    planned = [(p.route_id, rep) for rep in range(opts.repetitions) for p in plans]
    sensor_names = list(getattr(agent, "sensors", lambda: [])())
    if opts.resume:
        state = load_resume(run.out_dir, planned, protocol.name)
        previous, done = list(state.records), set(state.done)
    else:
        if (run.out_dir / RESULTS_JSON).exists():
            raise UserError(f"{run.out_dir}: already holds a run; continue it with --resume or pick another --out")
        previous, done = [], set()
    writer = ReportWriter(run.out_dir, prior_records=previous, sensors=sensor_names)
    callbacks: list[Callback] = [writer]
    if not opts.quiet:
        callbacks.append(ProgressCallback())
    if opts.video and not parallel:  # with workers, each job process writes its routes' videos
        from ctxdrive_sumo.sensors.debug import VideoWriterCallback
        callbacks.append(VideoWriterCallback(run.out_dir / "videos"))
    if events:  # events.csv, for runs with hazard events
        callbacks.append(EventsCsvWriter(run.out_dir, prior_records=previous))
    callbacks.extend(extra_callbacks)
    config = EpisodeConfig(gui=opts.gui, max_ticks=max_ticks, events=events)
    if parallel:
        new = _evaluate_parallel(opts, runset, run, runs, config, callbacks, done, workers, writer)
    else:
        new = _evaluate_here(runset, agent, run, runs, protocol, sensor_names, config, callbacks, done)
    # a route run again (a stale record of an old run folder) replaces its previous record
    records = sorted({r.key: r for r in [*previous, *new]}.values(), key=lambda r: r.index)
    if not opts.quiet:
        print(results_table(records))
        print(f"reports: {run.out_dir}", file=sys.stderr)
    return records


def _evaluate_here(runset: RunSet, agent, run: RunInfo, runs: dict[str, RunInfo], protocol, sensor_names,
                   config: EpisodeConfig, callbacks: Sequence[Callback], done) -> list:
    """The routes driven one after another in this process, each on its part's scenario and world;
    returns the new records."""
    # An agent trained on another rig or resolution names it (Agent.sensor_config); else the defaults.
    sensor_config = getattr(agent, "sensor_config", lambda: None)() if sensor_names else None
    part_of_route = {plan.route_id: k for k, part in enumerate(runset.parts) for plan in part.plans}
    suites: dict[int, object] = {}  # part index -> its SensorSuite, made when a route first needs it

    def part_of(plan):
        k = part_of_route[plan.route_id]
        part = runset.parts[k]
        if sensor_names and k not in suites:
            from ctxdrive_sumo.sensors.suite import SensorSuite
            suites[k] = SensorSuite(part.world, sensor_names, sensor_config)
        return runs[plan.route_id], part.scenario, part.world, suites.get(k)

    def make_monitor(world, plan):
        return Monitor(world, plan, protocol, runset.parts[part_of_route[plan.route_id]].scenario.step_length_s)

    first = runset.parts[0]
    return run_routes(run, first.scenario, first.world, runset.plans, agent, make_monitor=make_monitor,
                      make_sensors=None, callbacks=callbacks, config=config, done=done,
                      finalize=finalize_record, part_of=part_of)


class _Collected(Callback):
    """The records the run's callbacks saw end (a parallel run's crashed jobs included)."""

    def __init__(self):
        self.records: list = []

    def on_route_end(self, route: RouteStart, record) -> None:
        self.records.append(record)


def _shared_model(opts, workers: int):
    """The inference server of a model the job processes share, or None: started when the agent's
    class offers one (``shared_model(config_path, workers)`` returns a model factory) and the jobs
    run in local processes (a Ray cluster's nodes cannot reach a local socket)."""
    from ctxdrive_sumo.agents.loader import load_agent_class
    from ctxdrive_sumo.errors import AgentError
    offer = getattr(load_agent_class(opts.agent), "shared_model", None)
    if offer is None or getattr(opts, "ray", None) is not None:
        return None
    try:
        factory = offer(opts.agent_config, workers)
    except AgentError:
        raise
    except Exception as exc:
        raise AgentError(f"agent {opts.agent!r} failed in shared_model: {type(exc).__name__}: {exc}") from None
    if factory is None:
        return None
    from ctxdrive_sumo.inference import InferenceServer
    try:
        return InferenceServer(factory)
    except RuntimeError as exc:  # the factory raised in the server process (a bad checkpoint, no memory)
        raise AgentError(f"agent {opts.agent!r}: {exc}") from None


def _evaluate_parallel(opts, runset: RunSet, run: RunInfo, runs: dict[str, RunInfo], config, callbacks, done,
                       workers: int, writer) -> list:
    """The routes driven by ``workers`` job processes (jobs.py), or Ray actors with ``opts.ray``; the
    callbacks run here.  The agent is built in the job processes only: the first one set up tells
    the report writer its sensors.  A suite's other sumocfgs go to the job processes as ``parts``;
    a model the processes share is served from here (``_shared_model``)."""
    from ctxdrive_sumo.jobs import EvalJobSetup, job_threads, run_routes_parallel
    first, others = runset.parts[0], runset.parts[1:]
    server = _shared_model(opts, workers)
    setup = EvalJobSetup(scenario_cfg=first.scenario.cfg_path, routes_path=first.scenario.routes_path,
                         run=runs[first.plans[0].route_id], agent_spec=opts.agent, agent_config=opts.agent_config,
                         episode=config, video_dir=run.out_dir / "videos" if opts.video else None,
                         threads=job_threads(workers),
                         parts=tuple((runs[p.plans[0].route_id], p.scenario.routes_path,
                                      tuple(plan.route_id for plan in p.plans)) for p in others),
                         shared_model=server.address if server is not None else None)
    worlds = {plan.route_id: (runs[plan.route_id], part.world) for part in runset.parts for plan in part.plans}
    collected = _Collected()

    def on_ready(info: dict) -> None:
        writer.sensors = tuple(info["sensors"])

    try:
        run_routes_parallel(run, first.world, runset.plans, setup, workers, [*callbacks, collected], done,
                            on_ready=on_ready, ray_address=getattr(opts, "ray", None), parts=worlds)
    finally:
        if server is not None:
            server.close()
            if not opts.quiet and server.requests:
                print(f"shared model: {server.requests} requests in {server.forwards} forwards "
                      f"(mean batch {server.requests / max(1, server.forwards):.2f})", file=sys.stderr)
    return collected.records
