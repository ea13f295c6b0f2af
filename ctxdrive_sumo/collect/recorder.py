"""The recorder: a runner :class:`~ctxdrive_sumo.hooks.Callback` that writes one scene log per route.

Every ``every_ticks``-th tick (2 Hz at 0.05 s ticks) it keeps the frame: the snapshot the
sensors would read, the expert's control, the target point and command, the expert's
flags; a noise burst during the ticks up to the next frame marks that frame.  At the end of
the route it writes, in the route's folder, ``log.npz`` (atomically), the ``--render``
image folders if asked, and last ``meta.json`` (atomically): a route folder with a
``meta.json`` is finished, any other is redone on resume.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path
from typing import Any, Callable, Mapping

from ctxdrive_sumo.collect.log import (FLAG_EVENT, FLAG_JUNCTION, FLAG_LIGHT, FLAG_NOISE, FLAG_PEDESTRIAN,
                                       FLAG_VEHICLE, LOG_FORMAT, LogBuilder, write_log)
from ctxdrive_sumo.collect.noise import CollectionDriver
from ctxdrive_sumo.hooks import Callback, RouteStart, StepInfo
from ctxdrive_sumo.paths import atomic_write_text, file_sha256

LOG_NAME = "log.npz"
META_NAME = "meta.json"
COMPLETED = "Completed"


def route_folder_name(route_id: str, repetition: int) -> str:
    return f"route{route_id}_rep{repetition}"


def log_matches_meta(log_path: Path, meta: dict) -> bool:
    """Whether the scene log at ``log_path`` has the size and sha256 its ``meta.json`` recorded
    (a route counts as finished only then)."""
    return log_path.stat().st_size == meta.get("log_bytes") and file_sha256(log_path) == meta.get("log_sha256")


def route_failed(record) -> tuple[bool, str]:
    """Whether the expert failed the route (any status but Completed, or any collision), and why."""
    collisions = [e for e in record.events if str(e.type.value).startswith("collisions")]
    if record.status != COMPLETED:
        return True, record.status
    if collisions:
        return True, f"{len(collisions)} collision(s)"
    return False, ""


class SceneRecorder(Callback):
    """Records the routes a :class:`CollectionDriver` drives (see module docstring).

    Args:
        driver: the agent being run (its flags, clean control and noise state are logged).
        folder_of: route -> the folder its files go to (created here, emptied first).
        every_ticks: keep every this many-th tick as a frame.
        meta: dataset-level fields copied into every route's meta.json (scenario, network, ...).
        render: called as ``render(route_folder, log_arrays)`` before meta.json is written (``--render``).
    """

    def __init__(self, driver: CollectionDriver, folder_of: Callable[[RouteStart], Path], every_ticks: int,
                 meta: Mapping[str, Any], render: Callable[[Path, dict], None] | None = None):
        if every_ticks < 1:
            raise ValueError("every_ticks must be at least 1")
        self.driver, self.folder_of, self.every_ticks = driver, folder_of, every_ticks
        self.meta, self.render = dict(meta), render
        self.finished: list[dict] = []  # the meta of every route written
        self._log: LogBuilder | None = None
        self._driven_m = 0.0
        self._last_xy: tuple[float, float] | None = None

    def on_route_start(self, route: RouteStart) -> None:
        folder = self.folder_of(route)
        if folder.exists():
            shutil.rmtree(folder)  # an interrupted attempt: redone from scratch
        folder.mkdir(parents=True)
        self.driver.start_route(route.run.seed + route.repetition, route.route_id, route.repetition)
        self._log, self._driven_m, self._last_xy = LogBuilder(), 0.0, None

    def on_step(self, step: StepInfo) -> None:
        snap, d = step.snapshot, self.driver
        ego = snap.ego
        if self._last_xy is not None:
            self._driven_m += math.hypot(ego.x - self._last_xy[0], ego.y - self._last_xy[1])
        self._last_xy = (ego.x, ego.y)
        if snap.tick % self.every_ticks == 0:
            f = d.flags
            bits = (FLAG_JUNCTION * f.junction) | (FLAG_LIGHT * f.light) | (FLAG_VEHICLE * f.vehicle) \
                | (FLAG_PEDESTRIAN * f.pedestrian) | (FLAG_EVENT * bool(step.event))
            obs = step.observation
            self._log.add(snap, d.expert_control, step.control, obs.target_point_world[:2], obs.target_point,
                          obs.command, bits)
        if d.in_burst and len(self._log):
            self._log.mark(FLAG_NOISE)

    def on_route_end(self, route: RouteStart, record) -> None:
        folder = self.folder_of(route)
        arrays = self._log.arrays()
        self._log = None
        write_log(folder / LOG_NAME, arrays)
        if self.render is not None:
            self.render(folder, arrays)
        failed, why = route_failed(record)
        meta = {**self.meta, "format": LOG_FORMAT, "town": route.plan.town or self.meta.get("town", ""),
                "route_id": route.route_id, "repetition": route.repetition,
                "seed": route.run.seed + route.repetition, "status": record.status, "failed": failed,
                "failure": why, "error": record.extra.get("error", ""), "frames": int(len(arrays["tick"])),
                "ticks": int(record.ticks), "sim_time_s": float(record.sim_time_s),
                "route_completion_pct": float(record.route_completion_pct), "driven_m": self._driven_m,
                "wall_time_s": float(record.wall_time_s), "log": LOG_NAME,
                "log_bytes": (folder / LOG_NAME).stat().st_size, "log_sha256": file_sha256(folder / LOG_NAME),
                "rendered": self.render is not None}
        if record.extra.get("events"):  # the route's hazard events: type, start and end tick, ...
            meta["events"] = list(record.extra["events"])
        atomic_write_text(folder / META_NAME, json.dumps(meta, indent=1, sort_keys=True) + "\n")
        self.finished.append(meta)
