"""Evaluator speed against bare SUMO on the same scenario, same seed, same traffic, in one run.

    python bench/bench_evaluator.py scenarios/town05_long.sumocfg --route-id 16 --seconds 120
    python bench/bench_evaluator.py scenarios/town05_long.sumocfg --sensors   # + the four sensors

Prints the steps per second of (a) bare libsumo stepping the scenario and (b) the
evaluator driving the expert with the monitor and no sensors, and their ratio
(b / a); with ``--sensors`` also (c) the same closed loop rendering the BEV and the
three cameras every tick, and the ratio c / b.  Runs alternate a/b/c/a/b/c...; each
ratio is taken within one round (runs seconds apart see the same machine) and the
median over the rounds is reported with its range, so slow phases of a shared machine
hit both sides of a ratio.
Targets: b / a >= 0.7 (issue 2), c / b >= 0.4 (issue 5).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

import cv2

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sensors.suite import SensorSuite
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
from ctxdrive_sumo.world.map import load_world


def bare(scenario, steps: int, seed: int) -> float:
    """Steps per second of bare libsumo on the scenario."""
    with SumoSession(scenario, SessionConfig(seed=seed), EgoVehicleSpec()) as session:
        t0 = time.perf_counter()
        session.run_bare(steps)
        return steps / (time.perf_counter() - t0)


class _Clock(Callback):
    """Wall time of the first and the last tick: the loop's rate without the per-route set-up."""

    def __init__(self):
        self.first = self.last = None
        self.ticks = 0

    def on_step(self, step) -> None:
        now = time.perf_counter()
        self.first = now if self.first is None else self.first
        self.last, self.ticks = now, self.ticks + 1


def evaluator(scenario, world, plan, steps: int, seed: int, make_sensors=None) -> float:
    """Ticks per second of the closed loop (expert, monitor; sensors if given), set-up excluded
    as it is for the bare baseline (SUMO start, monitor and sensor set-up happen once per route)."""
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", seed, "leaderboard-1.0",
                  (plan.route_id,), 1)
    route = RouteStart(run, plan.route_id, 0, 0, plan, world, monitor.timeout_s)
    agent = ExpertAgent()
    suite = make_sensors(world) if make_sensors else None
    clock = _Clock()
    run_episode(scenario, world, route, agent, monitor, suite, (clock,), EpisodeConfig(max_ticks=steps), seed)
    return (clock.ticks - 1) / (clock.last - clock.first)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--route-id", help="route to drive (default: the first)")
    p.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per measurement")
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--sensors", action="store_true", help="also run with the BEV and the three cameras on")
    args = p.parse_args(argv)
    scenario = load_scenario(args.scenario)
    world = load_world(scenario.net_path, scenario.additional_files)
    specs = scenario.read_routes()
    spec = next(s for s in specs if args.route_id in (None, s.route_id))
    plan = plan_route(world, spec)
    steps = int(round(args.seconds / scenario.step_length_s))
    cv2.setNumThreads(1)
    names = ("bev", "rgb_left", "rgb_front", "rgb_right")
    with_sensors = lambda w: SensorSuite(w, names)  # noqa: E731
    bare(scenario, steps, scenario.seed)  # warm-up: the first SUMO start of a process is slower
    a, b, c = [], [], []
    for _ in range(args.repeats):
        a.append(bare(scenario, steps, scenario.seed))
        b.append(evaluator(scenario, world, plan, steps, scenario.seed))
        if args.sensors:
            c.append(evaluator(scenario, world, plan, steps, scenario.seed, make_sensors=with_sensors))
    def rate(name, xs):
        m = statistics.median(xs)
        print(f"{name:22s}: {m:8.0f} steps/s  ({m * scenario.step_length_s:5.1f}x real time)")

    def ratio(name, num, den, target):
        r = [n / d for n, d in zip(num, den)]
        print(f"{name:22s}: {statistics.median(r):8.2f}   (rounds {min(r):.2f}-{max(r):.2f}; target >= {target})")

    print(f"scenario {scenario.name}, route {plan.route_id}, {steps} steps x {args.repeats} rounds")
    rate("bare libsumo", a)
    rate("sumo-eval, expert", b)
    ratio("ratio evaluator / bare", b, a, 0.7)
    if c:
        rate("sumo-eval, + 4 sensors", c)
        ratio("ratio sensors on / off", c, b, 0.4)


if __name__ == "__main__":
    main()
