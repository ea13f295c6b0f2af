"""Where one closed-loop tick spends its time, measured inside the loop (prints; never a test).

    python bench/bench_tick_phases.py scenarios/town05_long.sumocfg [--sensors] [--seconds 120]

Wraps the runner's phases (snapshot, sensors, observation, agent, monitor, contact,
bicycle, moveToXY, SUMO step) with wall-clock counters and prints milliseconds per
tick, next to a bare-SUMO run of the same length.  Inside the loop every phase is
slower than on its own: each one evicts the others' data from the CPU caches, and the
SUMO step pays most for that, so compare phases here, not in isolated micro-benchmarks.
"""

from __future__ import annotations

import argparse
import collections
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_evaluator  # noqa: E402
import ctxdrive_sumo.runner as runner  # noqa: E402
from ctxdrive_sumo.agents.expert import ExpertAgent  # noqa: E402
from ctxdrive_sumo.contact import ContactModel  # noqa: E402
from ctxdrive_sumo.hooks import Callback  # noqa: E402
from ctxdrive_sumo.monitor import Monitor  # noqa: E402
from ctxdrive_sumo.scenario import load_scenario  # noqa: E402
from ctxdrive_sumo.sensors.suite import SensorSuite  # noqa: E402
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec  # noqa: E402
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession  # noqa: E402

PHASES = [  # (owner, attribute, label)
    (SumoSession, "snapshot", "snapshot"), (SensorSuite, "render", "sensors"), (runner, "build_observation", "obs"),
    (ExpertAgent, "run_step", "expert"), (Monitor, "update", "monitor"), (ContactModel, "resolve", "contact"),
    (runner, "step_bicycle", "bicycle"), (SumoSession, "apply_ego", "moveToXY"),
    (SumoSession, "step", "SUMO step"),
]


def timed(seconds: collections.Counter):
    """Replace each phase by a wrapper that adds its wall time to ``seconds[label]``."""
    for owner, attr, label in PHASES:
        bench_evaluator.time_calls(owner, attr, seconds, label)


class _Clock(Callback):
    """Wall time from the first to the last tick: the loop's rate without the route's set-up."""

    def __init__(self):
        self.first = self.last = None
        self.ticks = 0

    def on_step(self, step) -> None:
        self.last, self.ticks = time.perf_counter(), self.ticks + 1
        self.first = self.first or self.last


def bare_rate(scenario, steps: int) -> float:
    """Steps per second of bare libsumo on the scenario (SUMO started before the clock)."""
    config = SessionConfig(seed=scenario.seed)
    with SumoSession(scenario, config, EgoVehicleSpec()) as session:
        t0 = time.perf_counter()
        session.run_bare(steps)
        return steps / (time.perf_counter() - t0)


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--route-id", help="route to drive (default: the first)")
    p.add_argument("--seconds", type=float, default=120.0, help="simulated seconds")
    p.add_argument("--sensors", action="store_true", help="render the BEV and the three cameras every tick")
    args = p.parse_args(argv)
    scenario = load_scenario(args.scenario)
    steps = int(round(args.seconds / scenario.step_length_s))
    bare_rate(scenario, steps)  # warm-up: the first SUMO start of a process is slower
    bare = bare_rate(scenario, steps)
    seconds: collections.Counter = collections.Counter()
    timed(seconds)
    clock = _Clock()
    bench_evaluator.drive(scenario, args.route_id, steps, clock, sensors=args.sensors)
    rate = (clock.ticks - 1) / (clock.last - clock.first)
    print(f"scenario {scenario.name}, {steps} ticks{', 4 sensors' if args.sensors else ''}")
    print(f"{'bare SUMO step':12s} {1e3 / bare:7.3f} ms")
    print(f"{'whole tick':12s} {1e3 / rate:7.3f} ms")
    for label, s in seconds.most_common():
        print(f"  {label:10s} {1e3 * s / steps:7.3f} ms")


if __name__ == "__main__":
    main()
