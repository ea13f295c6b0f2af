"""``sumo-view``: look at what the sensors show, to trust them.

    sumo-view scenarios/town05_long.sumocfg --route-id 16 --time 30 --out view.png
    sumo-view scenarios/town05_long.sumocfg --route-id 16 --video view.mp4

Drives the route with the agent (the expert by default) and writes, at sim time
``--time``, the BEV and the three cameras side by side as one PNG; with
``--video``, the whole route as an MP4 with speed, command and infractions overlaid.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ctxdrive_sumo.errors import UserError, run_command
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo, StepInfo


class _FrameAt(Callback):
    """Writes the debug frame of one tick as a PNG."""

    def __init__(self, tick: int, out: Path, suite):
        self.tick, self.out, self.suite, self.written = tick, out, suite, False

    def on_step(self, step: StepInfo) -> None:
        if step.snapshot.tick != self.tick:
            return
        from ctxdrive_sumo.sensors.debug import compose_debug_frame, step_text, write_png
        outputs = self.suite.render(step.snapshot)
        write_png(self.out, compose_debug_frame(outputs, step.snapshot, step_text(step, [])))
        self.written = True


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sumo-view", description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--routes", type=Path, help="ego route file instead of the sidecar")
    p.add_argument("--route-id", help="route to drive (default: the first in the file)")
    p.add_argument("--time", type=float, default=10.0, help="sim time of the PNG frame, s")
    p.add_argument("--out", type=Path, default=Path("view.png"), help="PNG to write")
    p.add_argument("--video", type=Path, help="write the whole route as this MP4 instead of one PNG")
    p.add_argument("--agent", default="expert")
    p.add_argument("--seed", type=int)
    return p


def run(args) -> int:
    from ctxdrive_sumo.agents.loader import create_agent
    from ctxdrive_sumo.cli.evaluate import select_routes
    from ctxdrive_sumo.monitor import Monitor, protocol_config
    from ctxdrive_sumo.paths import writable_file_parent
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.runner import EpisodeConfig, run_episode
    from ctxdrive_sumo.scenario import load_scenario
    from ctxdrive_sumo.sensors.debug import DEBUG_SENSORS, VideoWriterCallback
    from ctxdrive_sumo.sensors.suite import SensorSuite
    from ctxdrive_sumo.world.map import load_world

    scenario = load_scenario(args.scenario, args.routes)
    specs = scenario.read_routes()
    spec = select_routes(specs, [args.route_id], scenario.routes_path)[0] if args.route_id else specs[0]
    world = load_world(scenario.net_path, scenario.additional_files)
    plan = plan_route(world, spec)
    if args.video:
        writable_file_parent(args.video, "--video", keep=False)
    else:
        writable_file_parent(args.out, "--out", keep=False)
    agent = create_agent(args.agent)
    seed = args.seed if args.seed is not None else scenario.seed
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run_info = RunInfo(scenario.name, scenario.cfg_path, Path("."), args.agent, seed, "leaderboard-1.0",
                       (plan.route_id,), 1)
    route = RouteStart(run_info, plan.route_id, 0, 0, plan, world, monitor.timeout_s)
    tick = int(round(args.time / scenario.step_length_s))
    if args.video:
        callback = VideoWriterCallback(args.video.parent)
        config = EpisodeConfig()
    else:
        callback = _FrameAt(tick, args.out, SensorSuite(world, DEBUG_SENSORS))
        config = EpisodeConfig(max_ticks=tick)
    callback.on_route_start(route)
    out = run_episode(scenario, world, route, agent, monitor, None, [callback], config, seed)
    callback.on_route_end(route, out.record)
    if args.video:
        written = args.video.parent / f"{plan.route_id}_rep0.mp4"
        if written != args.video:
            written.replace(args.video)
        print(f"wrote {args.video} ({out.ticks + 1} frames)")
    elif callback.written:
        print(f"wrote {args.out} (route {plan.route_id}, t = {tick * scenario.step_length_s:.2f} s)")
    else:
        raise UserError(f"route {plan.route_id} ended at t = {out.ticks * scenario.step_length_s:.2f} s, "
                        f"before --time {args.time}")
    return 0


def main(argv: list[str] | None = None) -> int:
    return run_command("sumo-view", lambda: run(build_parser().parse_args(argv)))
