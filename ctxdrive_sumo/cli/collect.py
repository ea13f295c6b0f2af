"""``sumo-collect``: record the expert on training routes as re-renderable scene logs.

    sumo-collect scenarios/town0[1-4]_train_short.sumocfg scenarios/town06_train_short.sumocfg --out data/train
    sumo-collect scenarios/town01_train_tiny.sumocfg --out data/t1 --route-ids 0-9 --noise 0.1 --render
    sumo-collect summary data/train                    # hours, frames, km, per town/command/flag, a PNG

Running again with the same --out continues a killed run (finished routes are kept).
Bad input is reported as one line on stderr with exit code 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ctxdrive_sumo.errors import UserError, run_command
from ctxdrive_sumo.jobs import add_job_arguments, workers_of

PROG = "sumo-collect"


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n")[1])
    p.add_argument("scenarios", type=Path, nargs="+", help="one or more .sumocfg (their <stem>.routes.xml routes)")
    p.add_argument("--out", type=Path, required=True, help="data folder (created; re-running continues it)")
    p.add_argument("--route-ids", help="comma list and ranges of route ids, in every scenario (default: all)")
    p.add_argument("--repetitions", type=int, default=1, help="drives per route; repetition r uses seed S + r")
    p.add_argument("--seed", type=int, help="SUMO seed S (default: each sumocfg's <seed>)")
    p.add_argument("--hz", type=float, default=2.0, help="frames saved per simulated second (default 2)")
    p.add_argument("--horizon", type=int, default=4, help="future waypoints per label, one per frame (default 4)")
    p.add_argument("--render", action="store_true",
                   help="also write TransFuser-layout image folders (rgb_*, topdown, measurements) per route")
    p.add_argument("--noise", type=float, default=0.0,
                   help="probability per second of a 1 s steering/speed noise burst (DART-like; default 0)")
    p.add_argument("--max-ticks", type=int, help=argparse.SUPPRESS)  # smoke runs: cut every route
    add_job_arguments(p)
    p.add_argument("--no-events", action="store_true",
                   help="leave out the hazard events of <stem>.events.json beside the route file")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bars, no summary")
    return p


def parse_options(argv: list[str]):
    from ctxdrive_sumo.collect.run import CollectOptions
    from ctxdrive_sumo.scenario import parse_route_ids
    a = build_parser().parse_args(argv)
    try:
        ids = tuple(parse_route_ids(a.route_ids)) if a.route_ids else None
    except ValueError as exc:
        raise UserError(f"--route-ids: {exc}") from None
    return CollectOptions(scenarios=tuple(a.scenarios), out=a.out, route_ids=ids, repetitions=a.repetitions,
                          seed=a.seed, hz=a.hz, horizon=a.horizon, render=a.render, noise=a.noise, quiet=a.quiet,
                          max_ticks=a.max_ticks, workers=workers_of(a), ray=a.ray, no_events=a.no_events)


def summary_main(argv: list[str]) -> int:
    from ctxdrive_sumo.paths import atomic_write
    from ctxdrive_sumo.collect.summary import SUMMARY_PNG, histogram_png, summarize
    p = argparse.ArgumentParser(prog=f"{PROG} summary", description="summarize a sumo-collect data folder")
    p.add_argument("data_dir", type=Path)
    p.add_argument("--png", type=Path, help=f"where the histograms go (default: DATA_DIR/{SUMMARY_PNG})")
    a = p.parse_args(argv)
    s = summarize(a.data_dir)
    print(s.text())
    import cv2
    png = a.png or a.data_dir / SUMMARY_PNG
    ok, data = cv2.imencode(".png", histogram_png(s))
    try:
        atomic_write(png, lambda f: f.write(data.tobytes()))
    except OSError as exc:
        raise UserError(f"--png {png}: cannot write the file: {exc.strerror or exc}") from None
    print(f"histograms: {png}")
    return 0


def run(argv: list[str]) -> int:
    if argv and argv[0] == "summary":
        return summary_main(argv[1:])
    from ctxdrive_sumo.collect.run import collect
    opts = parse_options(argv)
    collect(opts)
    if not opts.quiet:
        from ctxdrive_sumo.collect.summary import summarize
        print(summarize(opts.out).text())
        print(f"data: {opts.out}  (more: {PROG} summary {opts.out})", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    return run_command(PROG, lambda: run(argv), "run the same command again to continue")
