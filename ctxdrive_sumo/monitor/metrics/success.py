"""Success: the route was completed with no infraction of any kind (Bench2Drive's success rate)."""

from __future__ import annotations

from typing import Sequence

from ctxdrive_sumo.monitor.events import Event
from ctxdrive_sumo.monitor.metrics.base import Metric, register
from ctxdrive_sumo.monitor.record import COMPLETED


def route_success(status: str, events: Sequence[Event]) -> float:
    """1.0 when ``status`` is 'Completed' and ``events`` is empty, else 0.0.

    Every event counts, the off-lane one included however small its share; Bench2Drive
    excludes only its minimum-speed events, which this evaluator does not raise.
    """
    return 1.0 if status == COMPLETED and not events else 0.0


@register
class Success(Metric):
    """1 when the route ends 'Completed' with no event at all, else 0; needs nothing per tick."""

    name = "success"
    unit = "0/1"

    def value(self, status: str, events: Sequence[Event], route_completion_pct: float) -> float:
        return route_success(status, events)
