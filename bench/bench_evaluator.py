"""Evaluator speed against bare SUMO on the same scenario, same seed, same traffic, in one run.

    python bench/bench_evaluator.py scenarios/town05_long.sumocfg --route-id 16 --seconds 120

Prints the steps per second of (a) bare libsumo stepping the scenario and (b) the
evaluator driving the expert with the monitor and no sensors, and their ratio
(b / a).  Runs alternate a/b/a/b... and the medians are compared, so slow
phases of a shared machine hit both sides.  Target (issue 2): ratio >= 0.7.
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.hooks import RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
from ctxdrive_sumo.world.map import load_world


def bare(scenario, steps: int, seed: int) -> float:
    """Steps per second of bare libsumo on the scenario."""
    with SumoSession(scenario, SessionConfig(seed=seed), EgoVehicleSpec()) as session:
        t0 = time.perf_counter()
        session.run_bare(steps)
        return steps / (time.perf_counter() - t0)


def evaluator(scenario, world, plan, steps: int, seed: int, make_sensors=None, sensor_names=()) -> float:
    """Ticks per second of the closed loop (expert, monitor; sensors if given)."""
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", seed, "leaderboard-1.0",
                  (plan.route_id,), 1)
    route = RouteStart(run, plan.route_id, 0, 0, plan, world, monitor.timeout_s)
    agent = ExpertAgent()
    suite = make_sensors(world) if make_sensors else None
    t0 = time.perf_counter()
    out = run_episode(scenario, world, route, agent, monitor, suite, (), EpisodeConfig(max_ticks=steps), seed)
    return (out.ticks + 1) / (time.perf_counter() - t0)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--route-id", help="route to drive (default: the first)")
    p.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per measurement")
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args(argv)
    scenario = load_scenario(args.scenario)
    world = load_world(scenario.net_path, scenario.additional_files)
    specs = scenario.read_routes()
    spec = next(s for s in specs if args.route_id in (None, s.route_id))
    plan = plan_route(world, spec)
    steps = int(round(args.seconds / scenario.step_length_s))
    a, b = [], []
    for _ in range(args.repeats):
        a.append(bare(scenario, steps, scenario.seed))
        b.append(evaluator(scenario, world, plan, steps, scenario.seed))
    ma, mb = statistics.median(a), statistics.median(b)
    print(f"scenario {scenario.name}, route {plan.route_id}, {steps} steps x {args.repeats}")
    print(f"bare libsumo          : {ma:8.0f} steps/s  ({ma * scenario.step_length_s:5.1f}x real time)")
    print(f"sumo-eval, expert     : {mb:8.0f} steps/s  ({mb * scenario.step_length_s:5.1f}x real time)")
    print(f"ratio evaluator / bare: {mb / ma:8.2f}   (target >= 0.7)")


if __name__ == "__main__":
    main()
