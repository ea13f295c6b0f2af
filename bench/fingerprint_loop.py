"""A hash of what the closed loop produces, for checking that a speed change changed nothing.

    python bench/fingerprint_loop.py scenarios/town05_long.sumocfg [--ticks 300] [--no-sensors]

Drives the expert (with the monitor and, unless ``--no-sensors``, the BEV and the three
cameras) and hashes every tick's control, the monitor's events and the sensor images.
The loop is deterministic, so the same code gives the same hash; run it before and after
a change (e.g. from a ``git worktree`` of the old commit with ``PYTHONPATH`` on it).
"""

from __future__ import annotations

import argparse
import hashlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_evaluator  # noqa: E402
from ctxdrive_sumo.hooks import Callback  # noqa: E402
from ctxdrive_sumo.scenario import load_scenario  # noqa: E402


class _Hash(Callback):
    def __init__(self):
        self.sha = hashlib.sha1()

    def on_step(self, step) -> None:
        c = step.control
        self.sha.update(repr((c.steer, c.throttle, c.brake, c.reverse, [e.type for e in step.events])).encode())
        for name in sorted(step.observation.sensors):
            self.sha.update(step.observation.sensors[name].tobytes())


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--route-id", help="route to drive (default: the first)")
    p.add_argument("--ticks", type=int, default=300)
    p.add_argument("--no-sensors", action="store_true", help="hash controls and events only")
    args = p.parse_args(argv)
    digest = _Hash()
    bench_evaluator.drive(load_scenario(args.scenario), args.route_id, args.ticks, digest,
                          sensors=not args.no_sensors)
    print(f"{args.ticks} ticks{'' if args.no_sensors else ', 4 sensors'}: {digest.sha.hexdigest()[:16]}")


if __name__ == "__main__":
    main()
