"""One collection run: drive the expert over the routes of every scenario and record them.

Layout of a data folder::

    DATA_DIR/dataset.json                      what the folder holds (scenarios, hz, horizon, seed, noise)
    DATA_DIR/<scenario>/route<id>_rep<r>/log.npz     the scene log (collect/log.py)
    DATA_DIR/<scenario>/route<id>_rep<r>/meta.json   written last: the route is finished
    DATA_DIR/<scenario>/route<id>_rep<r>/rgb_left/ rgb_front/ rgb_right/ topdown/ measurements/   (--render)

Running again into the same folder continues: finished routes are kept, others redone.
A folder that holds another dataset is refused.
"""

from __future__ import annotations

import json
import os
import sys
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Sequence

from ctxdrive_sumo import __version__
from ctxdrive_sumo.collect.log import DatasetError
from ctxdrive_sumo.collect.recorder import META_NAME, SceneRecorder, log_matches_meta, route_folder_name
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback
from ctxdrive_sumo.paths import atomic_write_text, file_sha256, writable_dir

DATASET_JSON = "dataset.json"
DATASET_FORMAT = 1


@dataclass(frozen=True)
class CollectOptions:
    """What ``sumo-collect`` was asked (see cli/collect.py)."""

    scenarios: tuple[Path, ...]
    out: Path
    route_ids: tuple[str, ...] | None = None
    repetitions: int = 1
    seed: int | None = None
    hz: float = 2.0
    horizon: int = 4
    render: bool = False
    noise: float = 0.0
    quiet: bool = False
    max_ticks: int | None = None  # stop each route after this many ticks (tests, smoke runs)
    workers: int | None = 1  # job processes driving routes side by side (jobs.py); None: one per core
    # for each scenario's jobs (jobs.default_workers)
    ray: str | None = None  # a Ray cluster's address, '' for a local Ray; None: no Ray (as sumo-eval)
    no_events: bool = False  # leave out the hazard events of <stem>.events.json

    def __post_init__(self):
        if not self.scenarios:
            raise UserError("give at least one scenario (.sumocfg)")
        from ctxdrive_sumo.jobs import check_job_options
        check_job_options(self.workers, self.ray)
        if self.repetitions < 1:
            raise UserError("--repetitions must be at least 1")
        if not 0 < self.hz <= 20:
            raise UserError(f"--hz must lie in (0, 20], got {self.hz:g}")
        if self.horizon < 1:
            raise UserError("--horizon must be at least 1")
        if not 0.0 <= self.noise <= 1.0:
            raise UserError(f"--noise must lie in [0, 1] (a probability per second), got {self.noise:g}")


def every_ticks(hz: float, step_length_s: float, source: Path) -> int:
    """Ticks between saved frames; ``hz`` must divide the tick rate."""
    n = round(1.0 / (hz * step_length_s))
    if n < 1 or abs(n * hz * step_length_s - 1.0) > 1e-9:
        raise UserError(f"{source}: --hz {hz:g} does not divide the tick rate {1.0 / step_length_s:g} Hz")
    return n


def dataset_identity(opts: CollectOptions, names: list[str]) -> dict:
    """What two runs into one folder must share."""
    return {"format": DATASET_FORMAT, "scenarios": sorted(names), "hz": opts.hz, "horizon": opts.horizon,
            "seed": opts.seed, "noise": opts.noise, "render": opts.render}


def claim_folder(out: Path, identity: dict) -> None:
    """Write ``dataset.json`` into a new folder, or check that an existing one holds this dataset."""
    path = out / DATASET_JSON
    if path.exists():
        try:
            held = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as exc:
            raise UserError(f"{path}: not a sumo-collect dataset file ({exc})") from None
        diff = [k for k in identity if held.get(k) != identity[k]]
        if diff:
            k = diff[0]
            raise UserError(f"{out}: holds a different dataset ({k} {held.get(k)!r}, asked {identity[k]!r}); "
                            f"pick another --out")
        return
    if any(out.iterdir()):
        raise UserError(f"{out}: folder is not empty and holds no {DATASET_JSON}; pick another --out")
    atomic_write_text(path, json.dumps({**identity, "package_version": __version__}, indent=1) + "\n")


def finished_routes(scenario_dir: Path) -> set[tuple[str, int]]:
    """(route id, repetition) of the finished routes in a scenario folder (those with a readable meta.json)."""
    done = set()
    for meta_path in sorted(scenario_dir.glob(f"route*_rep*/{META_NAME}")):
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            log = meta_path.parent / meta["log"]
            if not log_matches_meta(log, meta):
                continue  # a damaged log: the route is driven again
            done.add((str(meta["route_id"]), int(meta["repetition"])))
        except (OSError, ValueError, KeyError, TypeError):
            continue  # a damaged meta.json or a missing log: the route is driven again
    return done


def _out_dir(out: Path) -> Path:
    """``--out`` checked before any driving: created if missing, provably writable."""
    return writable_dir(Path(out), "--out")


def _file_entry(path: Path, out: Path) -> dict:
    return {"path": str(path.resolve()), "relpath": os.path.relpath(path.resolve(), out.resolve()),
            "sha256": file_sha256(path)}


def collect(opts: CollectOptions, extra_callbacks: Sequence[Callback] = ()) -> list[dict]:
    """Run the collection (see module docstring); returns the meta of every route written now.
    ``extra_callbacks`` see the drive too (after the recorder)."""
    from ctxdrive_sumo.cli.evaluate import select_routes
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.scenario import load_scenario

    loaded = []
    for path in opts.scenarios:  # every bad input is found before anything runs
        scenario = load_scenario(path)
        specs = select_routes(scenario.read_routes(), opts.route_ids, scenario.routes_path)
        every = every_ticks(opts.hz, scenario.step_length_s, scenario.cfg_path)
        loaded.append((scenario, specs, every))
    names = [s.name for s, _, _ in loaded]
    if len(set(names)) != len(names):
        raise UserError(f"a scenario is given twice: {', '.join(names)}")
    out = _out_dir(opts.out)
    claim_folder(out, dataset_identity(opts, names))
    written = []
    for scenario, specs, every in loaded:
        from ctxdrive_sumo.world.map import load_world
        world = load_world(scenario.net_path, scenario.additional_files)
        plans = [plan_route(world, spec) for spec in specs]
        written += _collect_scenario(opts, out, scenario, world, plans, every, extra_callbacks)
    return written


def _collect_scenario(opts: CollectOptions, out: Path, scenario, world, plans, every: int,
                      extra_callbacks: Sequence[Callback]) -> list[dict]:
    from ctxdrive_sumo.cli.progress import ProgressCallback
    from ctxdrive_sumo.collect.noise import CollectionDriver, NoiseConfig
    from ctxdrive_sumo.evaluation import finalize_record
    from ctxdrive_sumo.hooks import RunInfo
    from ctxdrive_sumo.monitor import Monitor, protocol_config
    from ctxdrive_sumo.runner import EpisodeConfig, run_routes

    protocol = protocol_config("leaderboard-1.0")
    seed = opts.seed if opts.seed is not None else scenario.seed
    scenario_dir = out / scenario.name
    scenario_dir.mkdir(exist_ok=True)
    done = finished_routes(scenario_dir)
    run = RunInfo(scenario=scenario.name, scenario_path=scenario.cfg_path, out_dir=scenario_dir, agent="expert",
                  seed=seed, protocol=protocol.name, route_ids=tuple(p.route_id for p in plans),
                  repetitions=opts.repetitions)
    from ctxdrive_sumo.events.spec import route_events
    events = {} if opts.no_events else route_events(scenario.routes_path, world, plans)
    config = EpisodeConfig(max_ticks=opts.max_ticks, events=events)
    meta = {"scenario": scenario.name, "scenario_file": _file_entry(scenario.cfg_path, scenario_dir),
            "network": _file_entry(scenario.net_path, scenario_dir),
            "additional": [_file_entry(p, scenario_dir) for p in scenario.additional_files],
            "step_length_s": scenario.step_length_s, "hz": opts.hz, "every_ticks": every, "horizon": opts.horizon,
            "noise": asdict(NoiseConfig(opts.noise)), "context_radius_m": config.context_radius_m,
            "package_version": __version__}
    if opts.workers is None:
        from ctxdrive_sumo.jobs import default_workers
        opts = replace(opts, workers=default_workers(len(plans) * opts.repetitions))
    if opts.workers > 1 or opts.ray is not None:  # the recorder runs in the job processes (or Ray actors)
        return _collect_parallel(opts, scenario, world, plans, run, config, scenario_dir, every, meta, done,
                                 extra_callbacks)
    driver = CollectionDriver(noise=NoiseConfig(opts.noise))
    render = None
    if opts.render:
        from ctxdrive_sumo.collect.render import RouteRenderer
        render = RouteRenderer(world, scenario.step_length_s, opts.horizon)
    recorder = SceneRecorder(driver, lambda r: scenario_dir / route_folder_name(r.route_id, r.repetition),
                             every, meta, render)
    callbacks = [recorder, *extra_callbacks]
    if not opts.quiet:
        callbacks.append(ProgressCallback())
    try:
        run_routes(run, scenario, world, plans, driver,
                   make_monitor=lambda w, plan: Monitor(w, plan, protocol, scenario.step_length_s),
                   make_sensors=None, callbacks=callbacks, config=config, done=done, finalize=finalize_record)
    except OSError as exc:  # a full or vanished output folder: one line, finished routes stay
        raise UserError(f"--out {out}: cannot write the data: {exc.strerror or exc}") from None
    if done and not opts.quiet:
        print(f"sumo-collect: {scenario.name}: {len(done)} finished route(s) kept", file=sys.stderr)
    return recorder.finished


def _collect_parallel(opts: CollectOptions, scenario, world, plans, run, config, scenario_dir: Path, every: int,
                      meta: dict, done: set, extra_callbacks: Sequence[Callback]) -> list[dict]:
    """The routes of one scenario driven and recorded by ``opts.workers`` job processes (jobs.py), or
    Ray actors with ``opts.ray``; ``extra_callbacks`` and the progress see each route as it ends."""
    from ctxdrive_sumo.cli.progress import ProgressCallback
    from ctxdrive_sumo.jobs import CollectJobSetup, job_threads, run_routes_parallel
    setup = CollectJobSetup(scenario_cfg=scenario.cfg_path, run=run, episode=config, scenario_dir=scenario_dir,
                            every_ticks=every, meta=meta, noise=opts.noise,
                            render_horizon=opts.horizon if opts.render else None,
                            threads=job_threads(opts.workers))
    callbacks = [*extra_callbacks, *(() if opts.quiet else (ProgressCallback(),))]
    try:
        results = run_routes_parallel(run, world, plans, setup, opts.workers, callbacks, done,
                                      ray_address=opts.ray)
    except OSError as exc:  # a full or vanished output folder: one line, finished routes stay
        raise UserError(f"--out {opts.out}: cannot write the data: {exc.strerror or exc}") from None
    if done and not opts.quiet:
        print(f"sumo-collect: {scenario.name}: {len(done)} finished route(s) kept", file=sys.stderr)
    return [r.extra for r in results]


__all__ = ["CollectOptions", "DatasetError", "collect", "every_ticks", "finished_routes"]
