"""Infraction monitor and Leaderboard 1.0 scoring.

How the runner uses it (one :class:`Monitor` per route x repetition)::

    from ctxdrive_sumo.monitor import Monitor, protocol_config

    config = protocol_config("leaderboard-1.0")          # or "longest6" (stop penalty 1.0)
    monitor = Monitor(world, plan, config, step_length_s=0.05)
    timeout_s = monitor.timeout_s                         # int(0.8 s/m x dense length + 5 s), for RouteStart
    while True:
        snap = session.snapshot()                         # the world at time t, before the ego moves
        verdict = monitor.update(snap)                    # Verdict(events, route_completion_pct, done, status)
        if verdict.done:                                  # completed, deviated, blocked or timed out
            break
        ... agent, ego dynamics, simulationStep ...
    record = monitor.finish(snap)                         # or finish(snap, status_override="Failed - Agent crashed")
    record = record.with_run_info(route_start, wall_time_s=...)   # fills repetition, index, scenario, seed, agent
    report_writer.on_route_end(route_start, record)       # the runner's callbacks

* ``update`` judges the snapshot at tick t and returns the new events of that
  tick (``verdict.events``, for ``StepInfo.events``), RC so far, ``done`` and, once
  done, the final status.  Calling it after ``done`` is an error.
* ``finish(snapshot=None, status_override=None)`` ends the route: it adds the
  events raised only at the end (the outside-lanes event), and returns a
  :class:`RouteRecord`.  ``status_override`` is the full status string when the
  runner stopped the route itself: ``"Failed - Agent crashed"``,
  ``"Failed - Simulation crashed"``, ``"Failed"`` (interrupted); the route is
  scored as reached, and 'Completed' or a terminating criterion still wins (LB1).
* Status precedence (LB1 §1.4): 'Completed' wins; otherwise the last terminating
  event in the order timed out < deviated < blocked; otherwise the override.
* Scores: RC 0-100, IP = product of the event factors, DS = RC x IP (0-100);
  :func:`summarise` gives the global means and per-km rates.

Criteria are small classes in a name registry (:data:`CRITERIA`,
:func:`register`, :func:`build_criteria`); ``Monitor(..., criteria=names)`` picks
a subset (``route_completion`` is required).  Differences from the Leaderboard's
CARLA criteria are listed in ``monitor/README-notes.md``.

Beside the score, route metrics (:mod:`ctxdrive_sumo.monitor.metrics`: ``success``,
``efficiency_pct``, ``comfort_pct``) observe every tick after the criteria and land in
``record.metrics``; ``Monitor(..., metrics=names)`` picks a subset (``()`` for none).
They raise no event and change no score.  :func:`summarise` adds the success rate, the
efficiency and comfort means and bootstrap intervals over repetitions (docs/metrics.md).
"""

from ctxdrive_sumo.monitor.config import PROTOCOLS, ProtocolConfig, protocol_config
from ctxdrive_sumo.monitor.criteria import CRITERIA, DEFAULT_CRITERIA, Criterion, build_criteria, register
from ctxdrive_sumo.monitor.events import LB1_KEYS, Event, EventType
from ctxdrive_sumo.monitor.monitor import Monitor, Verdict
from ctxdrive_sumo.monitor.record import RouteRecord
from ctxdrive_sumo.monitor.scoring import Summary, driving_score, infraction_penalty, route_status, summarise

__all__ = [
    "CRITERIA", "DEFAULT_CRITERIA", "LB1_KEYS", "PROTOCOLS", "Criterion", "Event", "EventType", "Monitor",
    "ProtocolConfig", "RouteRecord", "Summary", "Verdict", "build_criteria", "driving_score",
    "infraction_penalty", "protocol_config", "register", "route_status", "summarise",
]
