"""The closed-loop episode.  The runner drives; hooks (callbacks) do all I/O.

One tick (DESIGN.md):
1. snapshot of the world at tick t (subscriptions, one call site: ``SumoSession.snapshot``);
2. render the sensors the agent declared; build the Observation;
3. ``agent.run_step(obs) -> Control``;
4. integrate the ego dynamics (stopped rigidly by solid contacts, see ``contact.py``) and
   hand the ego's pose to SUMO (``moveToXY``, made with the step);
5. the monitor judges the snapshot of tick t and the callbacks run;
6. ``simulationStep``, whose results make the snapshot of tick t + 1.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

from ctxdrive_sumo.agents.api import AgentRoute, Observation, yaw_to_compass
from ctxdrive_sumo.contact import ContactModel
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.errors import SimulationError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo, StepInfo
from ctxdrive_sumo.routes.gps import world_point_to_gps
from ctxdrive_sumo.routes.plan import RoutePlan
from ctxdrive_sumo.routes.target import TargetPlannerConfig, TargetPointPlanner
from ctxdrive_sumo.scenario import Scenario
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec, step_bicycle
from ctxdrive_sumo.sim.events import EventDirector
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
from ctxdrive_sumo.sim.snapshot import WorldSnapshot
from ctxdrive_sumo.world.map import WorldMap

STATUS_AGENT_CRASHED = "Failed - Agent crashed"
STATUS_SIM_CRASHED = "Failed - Simulation crashed"


@dataclass(frozen=True)
class EpisodeConfig:
    """Per-route settings shared by all routes of a run."""

    ego: EgoVehicleSpec = field(default_factory=EgoVehicleSpec)
    target_planner: TargetPlannerConfig = field(default_factory=TargetPlannerConfig)
    gui: bool = False
    context_radius_m: float = 60.0
    max_ticks: int | None = None  # stop a route after this many ticks (benchmarks, smoke runs)
    #: route id -> its hazard events (``events.spec.RouteEvent``), driven by ``sim.events``; none: no events
    events: Mapping[str, tuple] = field(default_factory=dict)


@dataclass(frozen=True)
class RouteOutcome:
    """How an episode ended, before scoring: the monitor's record plus run-level facts."""

    record: object
    ticks: int
    wall_time_s: float
    agent_time_s: float
    error: str = ""  # what crashed, for "Failed - Agent crashed" / "Failed - Simulation crashed"
    events: tuple = ()  # per hazard event of the route, what happened (``EventDirector.outcomes``)


def agent_route(plan: RoutePlan, world: WorldMap, privileged: bool) -> AgentRoute:
    return AgentRoute(route_id=plan.route_id, gps=plan.sparse.gps, world_xyz=plan.sparse.xyz,
                      commands=plan.sparse.options, dense=plan if privileged else None,
                      world=world if privileged else None)


def build_observation(snap: WorldSnapshot, planner: TargetPointPlanner, world: WorldMap,
                      sensors: dict, privileged: bool) -> Observation:
    ego = snap.ego
    x, y = ego.x, ego.y
    target, command = planner.update((x, y))
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    dx, dy = target[0] - x, target[1] - y
    # plain tuples: the Observation makes its arrays when an agent reads them
    return Observation(
        tick=snap.tick, time_s=snap.time_s, speed_mps=ego.speed_mps,
        gps=world_point_to_gps(world, x, y, ego.z), compass_rad=yaw_to_compass(ego.yaw),
        target_point=(dx * c + dy * s, -dx * s + dy * c),  # frames.world_to_ego, for one point
        target_point_world=target, command=command, sensors=sensors, privileged=snap if privileged else None)


def _call(callbacks: Sequence[Callback], name: str, *args) -> None:
    for cb in callbacks:
        getattr(cb, name)(*args)


@dataclass
class _Progress:
    """What the tick loop has reached; still readable after it raised."""

    snap: WorldSnapshot | None = None
    tick: int = 0
    agent_s: float = 0.0
    director: EventDirector | None = None


class _AgentCrashed(Exception):
    """The agent raised in set_route or run_step (or returned something that is not a Control)."""


def _drive(session: SumoSession, route: RouteStart, agent, monitor, sensor_suite, callbacks: Sequence[Callback],
           config: EpisodeConfig, world: WorldMap, progress: _Progress) -> None:
    """The tick loop, recording how far it got in ``progress``."""
    privileged = bool(getattr(agent, "privileged", False))
    dt = session.scenario.step_length_s
    planner = TargetPointPlanner(route.plan.sparse, config.target_planner)
    contact = ContactModel(world, route.plan, dt)
    max_ticks = int(round((route.timeout_s + 60.0) / dt))  # hard stop should a monitor never end it
    if config.max_ticks is not None:
        max_ticks = min(max_ticks, config.max_ticks)
    session.start()
    session.step()  # let SUMO insert the initial background population
    ego = session.spawn_ego(route.plan)
    session.step()  # the ego is inserted by this step
    events = config.events.get(route.plan.route_id, ())
    director = progress.director = EventDirector(session.api, world, route.plan, events, session.config.seed,
                                                 dt) if events else None
    try:
        if hasattr(agent, "set_route"):
            agent.set_route(agent_route(route.plan, world, privileged))
    except Exception as exc:
        raise _AgentCrashed(f"{type(exc).__name__} in set_route: {exc}") from exc
    control, tick, wall0 = Control(), 0, time.perf_counter()
    while True:
        snap = progress.snap = session.snapshot(tick, ego, control,
                                                director.extra_rows() if director is not None else ())
        sensors = sensor_suite.render(snap) if sensor_suite is not None else {}
        obs = build_observation(snap, planner, world, sensors, privileged)
        t0 = time.perf_counter()
        try:
            control = agent.run_step(obs)
        except Exception as exc:
            raise _AgentCrashed(f"{type(exc).__name__}: {exc}") from exc
        finally:
            progress.agent_s += time.perf_counter() - t0
        if not isinstance(control, Control):
            raise _AgentCrashed(f"run_step returned {type(control).__name__}, not Control")
        if director is not None:
            control = director.perturb(tick, control)  # ControlLoss
        more = tick < max_ticks
        if more:
            ego = contact.resolve(snap, step_bicycle(ego, control, config.ego, dt))
            session.apply_ego(ego)
            if director is not None:
                director.update(tick, ego.x, ego.y, ego.yaw, ego.speed_mps, config.ego.length_m)
        verdict = monitor.update(snap)
        if callbacks:
            _call(callbacks, "on_step", StepInfo(route, snap, obs, control, verdict.events,
                                                 verdict.route_completion_pct, time.perf_counter() - wall0,
                                                 director.active_type if director is not None else ""))
        if verdict.done or not more:
            return
        session.step()
        tick = progress.tick = tick + 1


def run_episode(scenario: Scenario, world: WorldMap, route: RouteStart, agent, monitor, sensor_suite,
                callbacks: Sequence[Callback], config: EpisodeConfig, seed: int) -> RouteOutcome:
    """Drive one route to its end; returns the monitor's record and timing.

    An exception from the agent ends the route as "Failed - Agent crashed"; a SUMO
    failure as "Failed - Simulation crashed"; either way the route is scored as reached.
    KeyboardInterrupt propagates (the route is then not recorded, so ``--resume`` runs it again).
    """
    session = SumoSession(scenario, SessionConfig(seed=seed, gui=config.gui,
                                                  context_radius_m=config.context_radius_m), config.ego)
    progress = _Progress()
    status, error = None, ""
    wall0 = time.perf_counter()
    try:
        _drive(session, route, agent, monitor, sensor_suite, callbacks, config, world, progress)
    except _AgentCrashed as exc:
        status, error = STATUS_AGENT_CRASHED, str(exc)
    except SimulationError as exc:
        status, error = STATUS_SIM_CRASHED, str(exc)
    except Exception as exc:  # libsumo raises its own TraCIException types
        if type(exc).__module__.split(".")[0] not in ("libsumo", "traci"):
            raise
        status, error = STATUS_SIM_CRASHED, f"{type(exc).__name__}: {exc}"
    finally:
        session.close()
    record = monitor.finish(progress.snap, status_override=status)
    events = tuple(progress.director.outcomes()) if progress.director is not None else ()
    return RouteOutcome(record=record, ticks=progress.tick, wall_time_s=time.perf_counter() - wall0,
                        agent_time_s=progress.agent_s, error=error, events=events)


def run_routes(run: RunInfo, scenario: Scenario, world: WorldMap, plans: Sequence[RoutePlan], agent,
               make_monitor: Callable[[WorldMap, RoutePlan], object],  # -> a Monitor (has .timeout_s)
               make_sensors: Callable[[WorldMap], object] | None, callbacks: Sequence[Callback],
               config: EpisodeConfig, done: set[tuple[str, int]] = frozenset(),
               finalize: Callable[[RouteStart, RouteOutcome], object] = lambda r, o: o.record,
               part_of: Callable[[RoutePlan], tuple[RunInfo, Scenario, WorldMap, object]] | None = None) -> list:
    """Run every (route, repetition) not in ``done``; returns the finished records in run order.

    ``finalize(route, outcome)`` turns an outcome into the record handed to ``on_route_end``
    (the CLI adds run-level columns there).  Repetition r runs with SUMO seed ``run.seed + r``.
    ``part_of(plan)`` gives (RunInfo, scenario, world, sensor suite) for a route driven on another
    sumocfg (a suite's); without it every route has ``run``, ``scenario``, ``world`` and
    ``make_sensors(world)``.
    """
    if part_of is None:
        sensor_suite = make_sensors(world) if make_sensors is not None else None
        part_of = lambda plan: (run, scenario, world, sensor_suite)  # noqa: E731
    records = []
    _call(callbacks, "on_run_start", run)
    for plan, rep, index in planned_jobs(run, plans, done):
        route_run, route_scenario, route_world, sensors = part_of(plan)
        _, record = drive_route(route_run, route_scenario, route_world, plan, rep, index, agent,
                                make_monitor(route_world, plan), sensors, callbacks, config, finalize)
        records.append(record)
    _call(callbacks, "on_run_end", run, records)
    return records


def planned_jobs(run: RunInfo, plans: Sequence[RoutePlan],
                 done: set[tuple[str, int]] = frozenset()) -> list[tuple[RoutePlan, int, int]]:
    """The (plan, repetition, index) of every (route, repetition) not in ``done``, in run order;
    ``index`` is the position in the run (repetition-major, all routes of a repetition in turn)."""
    jobs = []
    for rep in range(run.repetitions):
        for i, plan in enumerate(plans):
            if (plan.route_id, rep) not in done:
                jobs.append((plan, rep, rep * len(plans) + i))
    return jobs


def drive_route(run: RunInfo, scenario: Scenario, world: WorldMap, plan: RoutePlan, repetition: int, index: int,
                agent, monitor, sensor_suite, callbacks: Sequence[Callback], config: EpisodeConfig,
                finalize: Callable[[RouteStart, RouteOutcome], object]) -> tuple[RouteStart, object]:
    """One job: drive repetition ``repetition`` of ``plan`` (SUMO seed ``run.seed + repetition``),
    with ``on_route_start`` / ``on_step`` / ``on_route_end`` to ``callbacks``; returns the route and
    its finalized record."""
    route = RouteStart(run=run, route_id=plan.route_id, repetition=repetition, index=index, plan=plan,
                       world=world, timeout_s=monitor.timeout_s)
    _call(callbacks, "on_route_start", route)
    outcome = run_episode(scenario, world, route, agent, monitor, sensor_suite, callbacks, config,
                          seed=run.seed + repetition)
    record = finalize(route, outcome)
    _call(callbacks, "on_route_end", route, record)
    return route, record
