"""Debug views: one image with the BEV and the three cameras, PNG frames, one MP4 per route.

``compose_debug_frame`` lays out [BEV (palette) | left | front | right] at one tile
height with a text band below; missing sensors are shown as grey tiles.
``VideoWriterCallback`` is a run hook that writes ``<route_id>_rep<k>.mp4`` per route.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import cv2
import numpy as np

from ctxdrive_sumo.frames import box_corners
from ctxdrive_sumo.hooks import Callback, RouteStart, StepInfo
from ctxdrive_sumo.paths import atomic_write
from ctxdrive_sumo.sensors.bev import world_to_bev_px
from ctxdrive_sumo.sensors.classes import BEV_PALETTE, colorize
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_sumo.sensors.suite import SensorSuite
from ctxdrive_sumo.sim.snapshot import WorldSnapshot

DEBUG_SENSORS = ("bev", "rgb_left", "rgb_front", "rgb_right")
_LINE_PX = 18
_COMMANDS = {-1: "VOID", 1: "LEFT", 2: "RIGHT", 3: "STRAIGHT", 4: "LANEFOLLOW", 5: "CHANGELANELEFT",
             6: "CHANGELANERIGHT"}


def _tile(image: np.ndarray | None, height_px: int, label: str) -> np.ndarray:
    if image is None:
        tile = np.full((height_px, height_px, 3), 90, np.uint8)
        cv2.putText(tile, f"no {label}", (8, height_px // 2), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (230, 230, 230), 1,
                    cv2.LINE_AA)
        return tile
    if image.shape[0] != height_px:
        width = max(1, round(image.shape[1] * height_px / image.shape[0]))
        image = cv2.resize(image, (width, height_px), interpolation=cv2.INTER_NEAREST)
    return np.ascontiguousarray(image)


def bev_debug_image(bev: np.ndarray, snapshot: WorldSnapshot | None, config: SensorConfig | None = None) -> np.ndarray:
    """The BEV through the palette, with the ego's box outlined in white (RGB uint8)."""
    image = colorize(bev, BEV_PALETTE)
    if snapshot is not None:
        cfg = (config or SensorConfig()).bev
        ego = snapshot.ego
        corners = box_corners(ego.xy, ego.yaw, ego.length, ego.width)[0]
        px = np.rint(world_to_bev_px(corners, ego.xy, ego.yaw, cfg) * 16).astype(np.int32)
        cv2.polylines(image, [px], True, (255, 255, 255), 1, cv2.LINE_8, shift=4)
    return image


def compose_debug_frame(outputs: Mapping[str, np.ndarray], snapshot: WorldSnapshot | None,
                        text_lines: Sequence[str], config: SensorConfig | None = None) -> np.ndarray:
    """[BEV | rgb_left | rgb_front | rgb_right] side by side with ``text_lines`` below; (H, W, 3) uint8 RGB."""
    height = next((outputs[n].shape[0] for n in DEBUG_SENSORS if n in outputs), 256)
    bev = outputs.get("bev")
    tiles = [_tile(bev_debug_image(bev, snapshot, config) if bev is not None else None, height, "bev")]
    tiles += [_tile(outputs.get(name), height, name) for name in DEBUG_SENSORS[1:]]
    top = np.hstack(tiles)
    band = np.zeros((_LINE_PX * max(1, len(text_lines)) + 6, top.shape[1], 3), np.uint8)
    for i, line in enumerate(text_lines):
        cv2.putText(band, line, (6, _LINE_PX * (i + 1)), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (235, 235, 235), 1,
                    cv2.LINE_AA)
    return np.vstack([top, band])


def write_png(path: str | Path, image_rgb: np.ndarray) -> Path:
    """Write an RGB (H, W, 3) or class (H, W) uint8 image as PNG, atomically."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    image = image_rgb[..., ::-1] if image_rgb.ndim == 3 else image_rgb
    ok, data = cv2.imencode(".png", np.ascontiguousarray(image))
    if not ok:
        raise OSError(f"cannot encode PNG for {path}")
    return atomic_write(path, lambda f: f.write(data.tobytes()))


def step_text(step: StepInfo, events_so_far: Sequence[str]) -> list[str]:
    """The overlay lines of one tick: time, speed, command, control (and the hazard event running),
    completion, infractions."""
    obs, ctl, snap = step.observation, step.control, step.snapshot
    command = getattr(obs, "command", None)
    event = f"  event: {step.event}" if step.event else ""
    lines = [f"{step.route.route_id}  t={snap.time_s:7.2f}s  speed={3.6 * snap.ego.speed_mps:5.1f} km/h  "
             f"command={_COMMANDS.get(command, command)}  completion={step.route_completion_pct:5.1f}%",
             f"steer={ctl.steer:+.2f} throttle={ctl.throttle:.2f} brake={ctl.brake:.2f}{event}"]
    lines.append("infractions: " + (", ".join(events_so_far[-4:]) if events_so_far else "none"))
    return lines


def _fit(frame: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """Crop or black-pad ``frame`` to ``size`` (H, W): a video keeps its first frame's size."""
    if frame.shape[:2] == tuple(size):
        return frame
    out = np.zeros((size[0], size[1], 3), np.uint8)
    h, w = min(size[0], frame.shape[0]), min(size[1], frame.shape[1])
    out[:h, :w] = frame[:h, :w]
    return out


def _event_name(event) -> str:
    kind = getattr(event, "type", event)
    return str(getattr(kind, "value", kind))


class VideoWriterCallback(Callback):
    """Writes one MP4 ('mp4v') per route into ``out_dir``: ``<route_id>_rep<k>.mp4``.

    Frames come from ``observation.sensors``; sensors missing there are rendered with
    a SensorSuite this callback owns (one per network).  ``every_n`` keeps every n-th tick.
    """

    def __init__(self, out_dir: str | Path, fps: float = 20.0, every_n: int = 1,
                 sensor_config: SensorConfig | None = None):
        if every_n < 1 or fps <= 0:
            raise ValueError("every_n must be >= 1 and fps > 0")
        self.out_dir = Path(out_dir)
        self.fps, self.every_n = fps, every_n
        self.sensor_config = sensor_config or SensorConfig()
        self._suites: dict[tuple[str, tuple[str, ...]], SensorSuite] = {}
        self._writer: cv2.VideoWriter | None = None
        self._path: Path | None = None
        self._events: list[str] = []
        self._size: tuple[int, int] = (0, 0)
        self.written: list[Path] = []

    def on_route_start(self, route: RouteStart) -> None:
        self._close()
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._path = self.out_dir / f"{route.route_id}_rep{route.repetition}.mp4"
        self._events = []

    def _outputs(self, step: StepInfo) -> dict[str, np.ndarray]:
        sensors = dict(getattr(step.observation, "sensors", None) or {})
        missing = tuple(n for n in DEBUG_SENSORS if n not in sensors)
        if missing:
            key = (step.route.world.net_sha256, missing)
            if key not in self._suites:
                self._suites[key] = SensorSuite(step.route.world, missing, self.sensor_config)
            sensors.update(self._suites[key].render(step.snapshot))
        return sensors

    def on_step(self, step: StepInfo) -> None:
        self._events.extend(_event_name(e) for e in step.events)
        if self._path is None or step.snapshot.tick % self.every_n:
            return
        frame = compose_debug_frame(self._outputs(step), step.snapshot, step_text(step, self._events),
                                    self.sensor_config)
        if self._writer is None:
            self._writer = cv2.VideoWriter(str(self._path), cv2.VideoWriter_fourcc(*"mp4v"), self.fps,
                                           (frame.shape[1], frame.shape[0]))
            if not self._writer.isOpened():
                raise OSError(f"cannot open video writer for {self._path}")
            self._size = frame.shape[:2]
        self._writer.write(np.ascontiguousarray(_fit(frame, self._size)[..., ::-1]))

    def on_route_end(self, route: RouteStart, record) -> None:
        self._close()

    def on_run_end(self, run, records) -> None:
        self._close()

    def _close(self) -> None:
        if self._writer is not None:
            self._writer.release()
            self.written.append(self._path)
        self._writer = None
        self._path = None
