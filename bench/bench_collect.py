"""Collection speed beside sumo-eval on the same route, scene-log size, and loader throughput, in one run.

    python bench/bench_collect.py                                    # town01_train_short route 0
    python bench/bench_collect.py scenarios/town05_short.sumocfg --route-id 1 --repeats 3
    python bench/bench_collect.py --data DATA_DIR --samples 150    # the loader alone, on collected data
    python bench/bench_collect.py --data DATA_DIR --stages         # where a frame set's CPU time goes
    python bench/bench_collect.py --data DATA_DIR --camera-scale 0.75  # the loader with 192 x 192 cameras

The loader alone on a data folder also compares two versions of the code side by side:
alternate ``PYTHONPATH=OLD_CHECKOUT python bench/bench_collect.py --data DATA_DIR --seed R`` with
the same command on the working tree, for a few seeds R.

Drives the same route (same seed, so the same traffic) as (a) ``sumo-eval`` runs the
expert (monitor, reports), (b) ``sumo-collect`` with scene logs, (c) ``sumo-collect
--render``; alternating a, b, c, a, b, c, ... ``--repeats`` times after one warm-up round,
so the drift of a shared machine hits every side.  Each is timed over its tick loop and the
route's end (the monitor's record, then the reports, or the scene log and the image folders,
up to the end of the ``on_route_end`` hooks); SUMO's start is left out of the main figure on
every side and printed beside it.  Prints simulated seconds per wall second of each, the
ratios b / a and c / a (of the totals, with the range of the rounds' own ratios), the log's
size per hour of driving, and the loader's throughput on one core (``cv2.setNumThreads(1)``,
numba one thread; the modes alternate in blocks of 20 samples): frame sets of three cameras
+ BEV, labels only, perturbed frame sets, and ``SensorSuite.render`` alone on the same
frames (snapshots rebuilt beforehand), so the loader's own cost is the difference; each
per wall second and per second of the process's CPU time (on a shared machine the second
figure moves less: it leaves out the time the process waits for a core).
Targets: b >= 20x real time; loader >= 300 frame sets/s; log < 50 MB/h.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import cv2
import numpy as np

from ctxdrive_sumo.hooks import Callback

REPO = Path(__file__).resolve().parents[1]


class _RouteTimer(Callback):
    """Per route: the tick loop's wall time (``StepInfo.wall_time_s`` of the last tick: SUMO's
    start and the ego's insertion excluded) plus the route's end (the monitor's record, the
    reports or the scene log and image folders, up to the end of ``on_route_end``); put it
    last in the hooks.  ``route_s`` also counts SUMO's start."""

    def __init__(self):
        self.wall_s = self.sim_s = self.route_s = 0.0

    def on_route_start(self, route) -> None:
        self._t0 = time.perf_counter()

    def on_step(self, step) -> None:
        self._sim, self._loop, self._last = step.snapshot.time_s, step.wall_time_s, time.perf_counter()

    def on_route_end(self, route, record) -> None:
        now = time.perf_counter()
        self.wall_s += self._loop + (now - self._last)
        self.route_s += now - self._t0
        self.sim_s += self._sim


def run_eval(cfg: Path, route_id: str, out: Path) -> _RouteTimer:
    from ctxdrive_sumo.agents.expert import ExpertAgent
    from ctxdrive_sumo.cli.evaluate import load_runset, parse_options
    from ctxdrive_sumo.evaluation import evaluate
    opts = parse_options([str(cfg), "--route-ids", route_id, "--out", str(out), "-q"])
    timer = _RouteTimer()
    evaluate(opts, load_runset(opts), ExpertAgent(), out, extra_callbacks=[timer])
    return timer


def run_collect(cfg: Path, route_id: str, out: Path, render: bool) -> _RouteTimer:
    from ctxdrive_sumo.collect.run import CollectOptions, collect
    timer = _RouteTimer()
    collect(CollectOptions(scenarios=(cfg,), out=out, route_ids=(route_id,), render=render, quiet=True), [timer])
    return timer


def scaled_cameras(scale: float):
    """The default SensorConfig with every camera's sensor and crop scaled by ``scale`` (the same
    field of view; the BEV as it is)."""
    import dataclasses

    from ctxdrive_sumo.sensors.config import SensorConfig
    cfg = SensorConfig()
    size = ("width_px", "height_px", "crop_width_px", "crop_height_px")
    return dataclasses.replace(cfg, cameras=tuple(
        dataclasses.replace(c, **{k: max(1, round(getattr(c, k) * scale)) for k in size}) for c in cfg.cameras))


def loader_rates(data: Path, samples: int, seed: int = 0, camera_scale: float = 1.0) -> dict[str, tuple[float, float]]:
    """Samples per second on one core, (per wall second, per CPU second): full frame sets, labels
    only, perturbed frame sets, and the sensors alone (cameras scaled by ``camera_scale``)."""
    import numba

    from ctxdrive_sumo.collect import Perturbation, SceneLogDataset
    cv2.setNumThreads(1)
    numba.set_num_threads(1)
    from ctxdrive_sumo.collect.log import read_log
    rng = np.random.default_rng(seed)
    rig = scaled_cameras(camera_scale)
    modes = {"frame sets (3 RGB + BEV)": (SceneLogDataset([data], include_failed=True, sensor_config=rig), None),
             "labels only": (SceneLogDataset([data], include_failed=True, sensors=()), None),
             "perturbed frame sets": (SceneLogDataset([data], include_failed=True, sensor_config=rig),
                                      Perturbation(1.0, 5.0))}
    ds = modes["frame sets (3 RGB + BEV)"][0]
    order = rng.integers(0, len(ds), size=samples).tolist()
    for d, pert in modes.values():  # warm-up: each network's map, raster cache, compiled kernels
        for r in range(len(d.meta)):
            d.sample(next(i for i in range(len(d)) if d.route_and_frame(i)[0] == r), pert)
    # the sensors alone on the same frames, snapshots rebuilt beforehand: the loader's own cost is the rest
    logs, snaps = {}, []
    for i in order:
        r, k = ds.route_and_frame(i)
        log = logs.setdefault(r, read_log(ds._folders[r] / "log.npz"))
        snaps.append((ds.suite(r), log.snapshot(k, float(ds.meta[r]["step_length_s"]))))
    labels = [*modes, "SensorSuite.render alone, same frames"]
    wall, cpu = dict.fromkeys(labels, 0.0), dict.fromkeys(labels, 0.0)
    block = 20  # the modes alternate in blocks, so a shared machine's drift hits all of them
    for b in range(0, samples, block):
        for label, (d, pert) in modes.items():
            t0, c0 = time.perf_counter(), time.process_time()
            for i in order[b:b + block]:
                d.sample(i, pert)
            wall[label] += time.perf_counter() - t0
            cpu[label] += time.process_time() - c0
        t0, c0 = time.perf_counter(), time.process_time()
        for suite, snap in snaps[b:b + block]:
            suite.render(snap)
        wall[labels[-1]] += time.perf_counter() - t0
        cpu[labels[-1]] += time.process_time() - c0
    return {label: (samples / wall[label], samples / cpu[label]) for label in labels}


def loader_stages(data: Path, samples: int, seed: int = 0) -> dict[str, float]:
    """CPU ms per frame set (one core) of each step of the loader's render path, on random frames of
    the first route: the steps of ``SensorSuite.render`` and ``render_cameras`` called one by one."""
    import numba

    from ctxdrive_sumo.collect import SceneLogDataset
    from ctxdrive_sumo.sensors import camera_render as cr
    from ctxdrive_sumo.sensors.bev import bev_ground, draw_actors, draw_lights
    from ctxdrive_sumo.sensors.camera import HAZE
    from ctxdrive_sumo.sensors.cull import cull_and_sort
    cv2.setNumThreads(1)
    numba.set_num_threads(1)
    ds = SceneLogDataset([data], include_failed=True)
    frames = [k for r, k in (ds.route_and_frame(i) for i in range(len(ds))) if r == 0]
    order = np.random.default_rng(seed).choice(frames, size=samples).tolist()
    suite, log, step = ds.suite(0), ds._logs[0], float(ds.meta[0]["step_length_s"])
    cs, views, outputs, bev = suite._camera, suite._views, suite._camera_outputs, suite._bev
    spent: dict[str, float] = {}

    def lap(label: str, t0: float) -> float:
        t = time.process_time()
        spent[label] = spent.get(label, 0.0) + t - t0
        return t

    for n, k in enumerate([*order[:10], *order]):
        if n == 10:
            spent.clear()  # the first ten warm up
        t = time.process_time()
        snap = log.snapshot(k, step)
        t = lap("snapshot from the log", t)
        m, image = bev_ground(bev, snap.ego.xy, snap.ego.yaw, suite.config.bev)
        t = lap("BEV static warp", t)
        draw_lights(image, bev, snap, m, suite.config.bev)
        t = lap("BEV light strips", t)
        draw_actors(image, snap, m, suite.config.bev)
        t = lap("BEV actor boxes", t)
        far = max(views[c].cfg.far_m for c in outputs)
        faces = cr.frame_faces(cs, snap, far + 5.0)
        t = lap("camera face list", t)
        grounds = {}
        for name, kinds in outputs.items():
            pose = cr.camera_pose(views[name].cfg, snap.ego.xy, snap.ego.z, snap.ego.yaw)
            t = lap("camera poses", t)
            grounds[name] = pose, cr._ground(cs, views[name], pose, snap.ego.z, kinds)
            t = lap("ground warps, sky, haze", t)
        first = views[next(iter(outputs))].cfg
        order_, rgba, plane_d = cull_and_sort(cs.buffer.grid, faces.centre, faces.radius, faces.normal, faces.bias,
                                              faces.rgb, grounds[next(iter(outputs))][0].pos, first.far_m,
                                              first.fog_start_m, HAZE)
        t = lap("cull and painter's sort", t)
        for name in outputs:
            cfg, (pose, out) = views[name].cfg, grounds[name]
            cx, cy = cfg.principal_px
            cr.paint_faces(faces.verts, faces.start, faces.convex, order_, rgba.view(np.uint32)[:, 0], faces.cls,
                           faces.normal, plane_d, faces.centre, faces.radius, views[name].frustum, pose.rot, pose.pos,
                           cfg.focal_px, cx, cy, cfg.near_m, cfg.max_depth_m, out["rgb"].view(np.uint32)[..., 0],
                           cr._NO_CLS, cr._NO_DEPTH, True, False, False)
            t = lap("painter", t)
            cv2.cvtColor(out["rgb"], cv2.COLOR_RGBA2RGB)
            t = lap("RGBA to RGB", t)
    return {label: 1e3 * v / samples for label, v in spent.items()}


def _print_rates(rates: dict[str, tuple[float, float]], indent: str = "") -> None:
    for label, (per_wall, per_cpu) in rates.items():
        print(f"{indent}loader, one core, {label:<38} {per_wall:8.1f} /s ({per_cpu:.1f} /s of CPU time)")


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path, nargs="?", default=REPO / "scenarios" / "town01_train_short.sumocfg")
    p.add_argument("--route-id", default="0")
    p.add_argument("--repeats", type=int, default=2)
    p.add_argument("--samples", type=int, default=300, help="loader samples per measurement")
    p.add_argument("--data", type=Path, help="only the loader, on this sumo-collect folder (nothing driven)")
    p.add_argument("--seed", type=int, default=0, help="which random frames the loader samples")
    p.add_argument("--stages", action="store_true", help="with --data: CPU ms per frame set of each render step")
    p.add_argument("--camera-scale", type=float, default=1.0,
                   help="with --data: cameras' sensor and crop scaled by this (0.75: 192 x 192 crops)")
    a = p.parse_args(argv)
    if a.data is not None and a.stages:
        stages = loader_stages(a.data, a.samples, a.seed)
        for label, ms in stages.items():
            print(f"{label:<28} {ms:6.3f} ms")
        print(f"{'sum':<28} {sum(stages.values()):6.3f} ms CPU per frame set ({1e3 / sum(stages.values()):.0f}/s)")
        return
    if a.data is not None:
        cam = scaled_cameras(a.camera_scale).cameras[0]
        print(f"cameras {cam.crop_width_px} x {cam.crop_height_px} (of {cam.width_px} x {cam.height_px})")
        _print_rates(loader_rates(a.data, a.samples, a.seed, a.camera_scale))
        return
    rows = {"a sumo-eval": [], "b sumo-collect": [], "c sumo-collect --render": []}
    with tempfile.TemporaryDirectory(prefix="bench_collect_") as tmp:
        tmp = Path(tmp)
        for r in range(a.repeats + 1):  # round 0 warms up (raster cache, numba)
            t = [run_eval(a.scenario, a.route_id, tmp / f"eval{r}"),
                 run_collect(a.scenario, a.route_id, tmp / f"col{r}", False),
                 run_collect(a.scenario, a.route_id, tmp / f"ren{r}", True)]
            if r:
                for key, timer in zip(rows, t):
                    rows[key].append(timer)
        sim = rows["a sumo-eval"][0].sim_s
        print(f"{a.scenario.name} route {a.route_id}: {sim:.1f} s simulated, {a.repeats} round(s)")
        total = {k: sum(t.sim_s for t in v) / sum(t.wall_s for t in v) for k, v in rows.items()}
        for key, v in rows.items():
            with_start = sum(t.sim_s for t in v) / sum(t.route_s for t in v)
            print(f"  {key:<26} {total[key]:7.1f}x real time ({with_start:.1f}x with SUMO's start)")
        for key in ("b sumo-collect", "c sumo-collect --render"):
            per = [(c.sim_s / c.wall_s) / (e.sim_s / e.wall_s) for c, e in zip(rows[key], rows["a sumo-eval"])]
            ratio = total[key] / total["a sumo-eval"]
            print(f"  ratio {key[0]} / a: {ratio:.3f} (rounds {min(per):.3f}-{max(per):.3f})")
        meta = json.loads(next((tmp / "col1").rglob("meta.json")).read_text())
        mb_h = meta["log_bytes"] / 1e6 / (meta["frames"] / meta["hz"] / 3600.0)
        print(f"  scene log: {meta['log_bytes']} bytes for {meta['frames']} frames = {mb_h:.1f} MB per hour")
        _print_rates(loader_rates(tmp / "col1", a.samples), "  ")


if __name__ == "__main__":
    main()
