"""Hazard events along routes (the Leaderboard's scenario types): the events file, its
attachment to route plans (:mod:`.spec`) and the run folder's ``events.csv`` (:mod:`.report`).
The events are driven in SUMO by :mod:`ctxdrive_sumo.sim.events`."""

from ctxdrive_sumo.events.spec import EVENT_TYPES, EventSpec, RouteEvent, attach_events, events_path_for, read_events

__all__ = ["EVENT_TYPES", "EventSpec", "RouteEvent", "attach_events", "events_path_for", "read_events"]
