"""Per-frame cost of the sensors on one core (prints; never part of the test run).

    python bench/bench_sensors.py [--frames 300]

Builds the 3 x 3 grid test network, places ~30 vehicles and pedestrians around an
ego on a moving path, and times the BEV and the three cameras at 256 x 256.
``time_sensors(world, snapshots, names)`` is the function to call from a
closed-loop benchmark (it returns seconds per frame).
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path
from typing import Sequence

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from ctxdrive_sumo.sensors.config import SensorConfig  # noqa: E402
from ctxdrive_sumo.sensors.suite import SensorSuite  # noqa: E402
from ctxdrive_sumo.sim.snapshot import ActorKind, Actors, EgoState, WorldSnapshot  # noqa: E402
from ctxdrive_sumo.world.map import WorldMap, load_world  # noqa: E402


def time_sensors(world: WorldMap, snapshots: Sequence[WorldSnapshot], names: Sequence[str],
                 config: SensorConfig | None = None, repeats: int = 1) -> dict[str, float]:
    """Seconds per frame of ``SensorSuite(world, names, config).render`` over ``snapshots``.

    Returns {"mean_s", "median_s", "build_s"}; the median resists other processes
    sharing the machine, the mean is what a closed loop pays.
    """
    t0 = time.perf_counter()
    suite = SensorSuite(world, names, config)
    build = time.perf_counter() - t0
    suite.render(snapshots[0])  # warm-up
    times = []
    for _ in range(repeats):
        for snap in snapshots:
            t0 = time.perf_counter()
            suite.render(snap)
            times.append(time.perf_counter() - t0)
    return {"mean_s": float(np.mean(times)), "median_s": float(np.median(times)), "build_s": build}


def grid_obstacles(path: Path) -> Path:
    """Buildings in the blocks of the 3 x 3 grid plus poles and trees along the streets."""
    polys = []
    for bx in (0, 150):
        for by in (0, 150):
            for i, (dx, dy) in enumerate(((20, 20), (80, 20), (20, 80), (80, 80))):
                x, y = bx + dx, by + dy
                polys.append(f'<poly id="b{bx}_{by}_{i}" type="building" shape="{x},{y} {x + 45},{y} {x + 45},'
                             f'{y + 45} {x},{y + 45}"><param key="z" value="0"/><param key="height" '
                             f'value="{10 + 3 * i}"/></poly>')
    for k in range(12):
        x, y = 20 + 10 * k, 139.0
        polys.append(f'<poly id="t{k}" type="tree" shape="{x},{y} {x + 2},{y} {x + 2},{y + 2} {x},{y + 2}">'
                     f'<param key="height" value="6"/></poly>')
        polys.append(f'<poly id="p{k}" type="pole" shape="{x + 5},{y} {x + 5.2},{y} {x + 5.2},{y + 0.2} '
                     f'{x + 5},{y + 0.2}"><param key="height" value="7"/></poly>')
    path.write_text("<additional>\n" + "\n".join(polys) + "\n</additional>\n")
    return path


def _lane_points(world: WorldMap, step_m: float = 2.0) -> tuple[np.ndarray, np.ndarray, list[bool], list[str]]:
    """Points every ``step_m`` along normal lanes: xy (P, 2), heading (P,), pedestrian flag, lane id."""
    xy, yaw, ped, ids = [], [], [], []
    for lane in world.lanes.values():
        if lane.function != "normal" or len(lane.shape) < 2:
            continue
        p0, p1 = lane.shape[0, :2], lane.shape[-1, :2]
        n = max(int(np.hypot(*(p1 - p0)) / step_m), 1)
        for a in np.linspace(0.0, 1.0, n, endpoint=False):
            xy.append(p0 + a * (p1 - p0)), yaw.append(float(np.arctan2(*(p1 - p0)[::-1])))
            ped.append(lane.pedestrian_only), ids.append(lane.id)
    return np.array(xy), np.array(yaw), ped, ids


def grid_snapshots(world: WorldMap, frames: int, n_actors: int = 30, seed: int = 0) -> list[WorldSnapshot]:
    """The ego driving east along the middle street, with ``n_actors`` actors on lanes within 50 m."""
    rng = np.random.default_rng(seed)
    pts, yaws, ped, ids = _lane_points(world)
    snaps = []
    for t in range(frames):
        ego_xy = np.array([10.0 + 0.5 * t, 148.4])
        near = np.flatnonzero((np.hypot(*(pts - ego_xy).T) < 50.0) & (np.hypot(*(pts - ego_xy).T) > 6.0))
        rows = []
        for k, i in enumerate(rng.choice(near, size=min(n_actors, len(near)), replace=False)):
            kind = ActorKind.PEDESTRIAN if ped[i] else ActorKind.CAR
            size = (0.3, 0.5, 1.7) if ped[i] else (4.6, 1.9, 1.5)
            rows.append((f"a{k}", "t", int(kind), float(pts[i, 0]), float(pts[i, 1]), 0.0, float(yaws[i]), 5.0,
                         *size, ids[i], 0.0, 0))
        ego = EgoState(float(ego_xy[0]), float(ego_xy[1]), 0.0, 0.0, 8.0, 0.0, 0.0, 4.6, 1.9, 1.5, "", 0.0)
        snaps.append(WorldSnapshot(t, 0.05, ego, Actors.from_rows(rows), {tls: "G" * 40 for tls in world.tls_ids}))
    return snaps


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args(argv)
    cv2.setNumThreads(1)
    from tests.nets import build_grid  # the test network builder (netgenerate)
    with tempfile.TemporaryDirectory() as tmp:
        net = build_grid(Path(tmp))
        world = load_world(net, (grid_obstacles(Path(tmp) / "grid.obstacles.xml"),))
        snaps = grid_snapshots(world, args.frames)
        cfg = SensorConfig(use_cache=False)
        cams = ["rgb_left", "rgb_front", "rgb_right"]
        print(f"grid net, {len(snaps[0].actors)} actors, {len(world.obstacles)} obstacles, {args.frames} frames, "
              f"cv2 threads={cv2.getNumThreads()}")
        for label, names in (("bev", ["bev"]), ("3 rgb cameras", cams),
                             ("3 rgb + semantic + depth", cams + [f"{k}_{c}" for k in ("semantic", "depth")
                                                                  for c in ("left", "front", "right")]),
                             ("bev + 3 rgb (policy input)", ["bev"] + cams)):
            t = time_sensors(world, snaps, names, cfg, repeats=args.repeats)
            print(f"  {label:28s} median {1e3 * t['median_s']:7.3f} ms/frame   mean {1e3 * t['mean_s']:7.3f}   "
                  f"(setup {t['build_s']:.2f} s)")


if __name__ == "__main__":
    main()
