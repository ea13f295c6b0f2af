"""The per-route infraction monitor: runs the criteria on every snapshot, then scores the route."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence

import numpy as np

from ctxdrive_sumo.monitor.config import ProtocolConfig
from ctxdrive_sumo.monitor.criteria import DEFAULT_CRITERIA, Criterion, RouteContext, build_criteria
from ctxdrive_sumo.monitor.criteria.outside_lanes import OutsideRouteLanes
from ctxdrive_sumo.monitor.criteria.route import RouteCompletion, RouteTimeout
from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.metrics import DEFAULT_METRICS, Metric, MetricConfig, build_metrics
from ctxdrive_sumo.monitor.record import RouteRecord
from ctxdrive_sumo.monitor.scoring import driving_score, infraction_penalty, route_status
from ctxdrive_sumo.routes import RoutePlan
from ctxdrive_sumo.sim.snapshot import WorldSnapshot
from ctxdrive_sumo.world.map import WorldMap


@dataclass(frozen=True)
class Verdict:
    """The monitor's answer for one snapshot.

    Attributes:
        events: events raised at this tick.
        route_completion_pct: RC so far, 0-100.
        done: the route has ended (completed, or a terminating failure).
        status: the final status once ``done``, else None.
    """

    events: tuple[Event, ...]
    route_completion_pct: float
    done: bool
    status: str | None


def polyline_length_m(points: np.ndarray) -> float:
    """3-D length of a polyline (N, 3), m (LB1 ``compute_route_length`` over the key points)."""
    pts = np.asarray(points, dtype=np.float64)
    return float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) if pts.ndim == 2 and len(pts) > 1 else 0.0


class Monitor:
    """Judges one route (see the package docstring for the runner's protocol)."""

    def __init__(self, world: WorldMap, plan: RoutePlan, protocol_config: ProtocolConfig, step_length_s: float,
                 criteria: Sequence[str] = DEFAULT_CRITERIA, metrics: Sequence[str] = DEFAULT_METRICS,
                 metric_config: MetricConfig = MetricConfig()):
        self.ctx = RouteContext.build(world, plan, protocol_config, step_length_s)
        self.criteria = build_criteria(criteria, self.ctx)
        #: the route metrics (success, efficiency, comfort), observed after the criteria every tick
        self.metrics = build_metrics(metrics, self.ctx, metric_config)
        self._observers = tuple(m for m in self.metrics if type(m).update is not Metric.update)
        found = [c for c in self.criteria if isinstance(c, RouteCompletion)]
        if not found:
            raise ValueError("the criteria must include 'route_completion'")
        self._completion = found[0]
        # only criteria that override ends_route can end the route: poll just those each tick
        self._enders = tuple(c for c in self.criteria if type(c).ends_route is not Criterion.ends_route)
        self.events: list[Event] = []
        self.done = False
        self._last: WorldSnapshot | None = None
        self._ticks = 0
        self._finished = False

    @property
    def timeout_s(self) -> float:
        """The route's time budget in simulated seconds."""
        return float(self.ctx.config.route_timeout_s(self.ctx.plan.length_m))

    @property
    def route_completion_pct(self) -> float:
        return self._completion.pct

    def update(self, snapshot: WorldSnapshot) -> Verdict:
        """Judge the snapshot at time t (before the ego moves); returns the tick's verdict."""
        if self.done or self._finished:
            raise RuntimeError("Monitor.update called after the route ended")
        if snapshot.step_length_s != self.ctx.step_length_s and not math.isclose(
                snapshot.step_length_s, self.ctx.step_length_s, rel_tol=1e-9):
            raise ValueError(f"snapshot step {snapshot.step_length_s} s != monitor step {self.ctx.step_length_s} s")
        new: list[Event] = []
        for criterion in self.criteria:
            new.extend(criterion.update(snapshot))
        self.events.extend(new)
        pct = self._completion.pct
        for metric in self._observers:
            metric.update(snapshot, pct)
        self._last = snapshot
        self._ticks += 1
        self.done = any(c.ends_route for c in self._enders)
        status = route_status(self._completion.completed, self.events) if self.done else None
        return Verdict(tuple(new), self._completion.pct, self.done, status)

    def finish(self, snapshot: WorldSnapshot | None = None, status_override: str | None = None) -> RouteRecord:
        """End the route and score it.

        Args:
            snapshot: the last snapshot judged (default: the last one given to :meth:`update`);
                it is not judged again.
            status_override: 'Failed', 'Failed - Agent crashed', 'Failed - Simulation crashed', ...:
                the reason when the runner stopped the route itself; the route is scored as reached,
                and a terminating criterion's failure (or 'Completed') still takes precedence, as in LB1.
        """
        if self._finished:
            raise RuntimeError("Monitor.finish called twice")
        self._finished = True
        last = snapshot if snapshot is not None else self._last
        for criterion in self.criteria:
            self.events.extend(criterion.finish(last))
        events = tuple(self.events)
        rc = self._completion.pct
        ip = infraction_penalty(events)
        status = route_status(self._completion.completed, events, status_override)
        outside = next((c for c in self.criteria if isinstance(c, OutsideRouteLanes)), None)
        timeout = next((c for c in self.criteria if isinstance(c, RouteTimeout)), None)
        plan = self.ctx.plan
        return RouteRecord(
            route_id=plan.route_id, town=plan.town,
            status=status,
            route_completion_pct=rc, infraction_penalty=ip, driving_score=driving_score(rc, ip), events=events,
            protocol=self.ctx.config.name, route_length_m=polyline_length_m(plan.keypoints) or plan.length_m,
            dense_route_length_m=plan.length_m,
            timeout_s=float(timeout.timeout_s) if timeout else self.timeout_s,
            sim_time_s=round(last.time_s, 9) if last is not None else 0.0, ticks=self._ticks,
            outside_lanes_m=outside.wrong_m if outside else 0.0, outside_lanes_pct=outside.pct if outside else 0.0,
            metrics={m.name: m.value(status, events, rc) for m in self.metrics},
        )

    def metric(self, name: str) -> Metric:
        """The route metric called ``name`` (KeyError if this monitor does not compute it)."""
        for m in self.metrics:
            if m.name == name:
                return m
        raise KeyError(name)
