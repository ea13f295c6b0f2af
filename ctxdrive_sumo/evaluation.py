"""One evaluation run: plan the routes, build the monitor per route, wire the callbacks.

This is the glue between the CLI (which parses) and the runner (which drives):
it turns an :class:`~ctxdrive_sumo.cli.evaluate.EvalOptions` into a run folder
with reports, and handles ``--resume``.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Sequence

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.events.report import EventsCsvWriter
from ctxdrive_sumo.events.spec import route_events
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import RoutePlan
from ctxdrive_sumo.runner import EpisodeConfig, RouteOutcome, run_routes
from ctxdrive_sumo.scenario import Scenario
from ctxdrive_sumo.world.map import WorldMap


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


def evaluate(opts, scenario: Scenario, world: WorldMap, plans: Sequence[RoutePlan], agent, out_dir: Path,
             extra_callbacks: Sequence[Callback] = ()) -> list:
    """Run ``agent`` on the planned routes and write the reports into ``out_dir``; returns all records.

    With ``opts.resume`` the records already in ``out_dir`` are kept and their routes skipped.
    """
    from ctxdrive_sumo.cli.progress import ProgressCallback, results_table
    from ctxdrive_sumo.report import RESULTS_JSON, ReportWriter, load_resume

    workers = getattr(opts, "workers", 1)
    parallel = workers > 1 or getattr(opts, "ray", None) is not None
    max_ticks = getattr(opts, "max_ticks", None)
    events = {} if getattr(opts, "no_events", False) else route_events(scenario.routes_path, world, plans)
    protocol = protocol_config(opts.protocol)
    seed = opts.seed if opts.seed is not None else scenario.seed
    run = RunInfo(scenario=scenario.name, scenario_path=scenario.cfg_path, out_dir=Path(out_dir),
                  agent=_agent_label(opts.agent), seed=seed, protocol=protocol.name,
                  route_ids=tuple(p.route_id for p in plans), repetitions=opts.repetitions)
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
        new = _evaluate_parallel(opts, scenario, world, plans, run, config, callbacks, done, workers, writer)
    else:
        new = _evaluate_here(scenario, world, plans, agent, run, protocol, sensor_names, config, callbacks, done)
    # a route run again (a stale record of an old run folder) replaces its previous record
    records = sorted({r.key: r for r in [*previous, *new]}.values(), key=lambda r: r.index)
    if not opts.quiet:
        print(results_table(records))
        print(f"reports: {run.out_dir}", file=sys.stderr)
    return records


def _evaluate_here(scenario, world, plans, agent, run, protocol, sensor_names, config, callbacks, done) -> list:
    """The routes driven one after another in this process; returns the new records."""
    make_sensors = None
    if sensor_names:
        from ctxdrive_sumo.sensors.suite import SensorSuite
        # An agent trained on another rig or resolution names it (Agent.sensor_config); else the defaults.
        sensor_config = getattr(agent, "sensor_config", lambda: None)()
        make_sensors = lambda w: SensorSuite(w, sensor_names, sensor_config)  # noqa: E731

    return run_routes(run, scenario, world, plans, agent,
                      make_monitor=lambda w, plan: Monitor(w, plan, protocol, scenario.step_length_s),
                      make_sensors=make_sensors, callbacks=callbacks, config=config, done=done,
                      finalize=finalize_record)


class _Collected(Callback):
    """The records the run's callbacks saw end (a parallel run's crashed jobs included)."""

    def __init__(self):
        self.records: list = []

    def on_route_end(self, route: RouteStart, record) -> None:
        self.records.append(record)


def _evaluate_parallel(opts, scenario, world, plans, run, config, callbacks, done, workers: int, writer) -> list:
    """The routes driven by ``workers`` job processes (jobs.py), or Ray actors with ``opts.ray``; the
    callbacks run here.  The agent is built in the job processes only: the first one set up tells
    the report writer its sensors."""
    from ctxdrive_sumo.jobs import EvalJobSetup, run_routes_parallel, torch_threads
    setup = EvalJobSetup(scenario_cfg=scenario.cfg_path, routes_path=scenario.routes_path, run=run,
                         agent_spec=opts.agent, agent_config=opts.agent_config, episode=config,
                         video_dir=run.out_dir / "videos" if opts.video else None,
                         torch_threads=torch_threads(workers))
    collected = _Collected()

    def on_ready(info: dict) -> None:
        writer.sensors = tuple(info["sensors"])

    run_routes_parallel(run, world, plans, setup, workers, [*callbacks, collected], done, on_ready=on_ready,
                        ray_address=getattr(opts, "ray", None))
    return collected.records
