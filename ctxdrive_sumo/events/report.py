"""``events.csv`` in the run folder: one row per hazard event per (route, repetition).

The rows come from the records' ``extra["events"]`` (what :class:`~ctxdrive_sumo.sim.events.EventDirector`
reported), so a resumed run keeps the rows of its finished routes.  The file is rewritten
atomically as each route ends, like the other reports.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any, Sequence

from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.paths import atomic_write_text

EVENTS_CSV = "events.csv"
COLUMNS = ("route_id", "repetition", "event_id", "type", "x", "y", "triggered", "completed",
           "start_time_s", "end_time_s", "note")


def event_rows(record, step_length_s: float = 0.05) -> list[dict[str, Any]]:
    """The events.csv rows of one route record (none when the route had no events)."""
    rows = []
    for e in record.extra.get("events", ()):
        start, end = e["start_tick"], e["end_tick"]
        rows.append({"route_id": record.route_id, "repetition": record.repetition, "event_id": e["event_id"],
                     "type": e["type"], "x": e["x"], "y": e["y"], "triggered": int(e["triggered"]),
                     "completed": int(e["completed"]),
                     "start_time_s": f"{start * step_length_s:.2f}" if start >= 0 else "",
                     "end_time_s": f"{end * step_length_s:.2f}" if end >= 0 else "", "note": e["note"]})
    return rows


class EventsCsvWriter(Callback):
    """Writes ``<out_dir>/events.csv`` whenever a route ends (see module docstring)."""

    def __init__(self, out_dir: str | Path, prior_records: Sequence[Any] = ()):
        self.path = Path(out_dir) / EVENTS_CSV
        self._records = {r.key: r for r in prior_records}

    def on_route_end(self, route: RouteStart, record) -> None:
        self._records[(route.route_id, route.repetition)] = record
        self._write()

    def on_run_end(self, run: RunInfo, records: Sequence[Any]) -> None:
        self._write()

    def _write(self) -> None:
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
        writer.writeheader()
        for record in sorted(self._records.values(), key=lambda r: r.index):
            writer.writerows(event_rows(record))
        atomic_write_text(self.path, buf.getvalue())
