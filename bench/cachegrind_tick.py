"""Instructions and simulated L2 misses per tick, stage by stage of the closed loop (cachegrind).

    python bench/cachegrind_tick.py scenarios/town05_long.sumocfg [--ticks 300] [--jobs 2]

Wall-clock ratios on a shared machine wander by several per cent between batches;
cachegrind's counts barely do, so this is the place to see what a change does to the
work per tick and to the caches.  The valgrind runs fix Python's hash seed: with a
random one the counts of the same code differ by ~2 % between runs (dict and set
layouts change); with it the miss counts repeat exactly and the instruction counts
within ~0.5 %.  Compare two versions of the code in the same way.  Each stage adds to
the one before:

    bare      bare libsumo stepping the scenario
    ego       + the ego moved with moveToXY along a recorded path, with its subscriptions
    snapshot  + SumoSession.snapshot every tick
    loop      + the observation, the monitor, the contact rule and the bicycle model
              (the runner driving an agent that replays the expert's recorded controls)
    expert    the evaluator's closed loop with the expert

Each stage runs under valgrind twice, for ``SHORT`` and ``SHORT + ticks`` ticks; the
difference over ``ticks`` is per tick, set-up excluded.  The simulated L2 ("LL" in
cachegrind's terms) is the development machine's, 2 MiB, 16-way, 64-byte lines
(``--l2``).  "SUMO" counts the C++ functions (names with ``::``), "rest" everything
else (Python, libc, numpy).  Valgrind runs about 50 times slower than the CPU: the
default takes a few minutes.
"""

from __future__ import annotations

import argparse
import os
import pickle
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_evaluator  # noqa: E402
from ctxdrive_sumo.hooks import Callback  # noqa: E402
from ctxdrive_sumo.scenario import load_scenario  # noqa: E402
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec  # noqa: E402
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession  # noqa: E402

STAGES = ("bare", "ego", "snapshot", "loop", "expert")
SHORT = 60


def run_stage(cfg: Path, stage: str, ticks: int, record: Path) -> None:
    """One stage for ``ticks`` ticks (in the process valgrind watches)."""
    scenario = load_scenario(cfg)
    rec = pickle.loads(record.read_bytes())
    if stage in ("loop", "expert"):
        agent = bench_evaluator.ReplayAgent(rec["controls"]) if stage == "loop" else None
        bench_evaluator.drive(scenario, None, ticks, Callback(), agent=agent)
    elif stage == "bare":
        with SumoSession(scenario, SessionConfig(seed=scenario.seed), EgoVehicleSpec()) as session:
            session.run_bare(bench_evaluator.SETUP_STEPS + ticks)
    else:
        for _ in bench_evaluator.replay_ego(scenario, None, rec["poses"][:ticks + 1], snapshot=stage == "snapshot"):
            pass  # the set-up, then the ticks


def read_counts(path: Path) -> dict[str, float]:
    """Totals of a cachegrind output file, and the DLmr of the C++ functions as 'SUMO DLmr'."""
    events, totals, sumo_dlmr, fn = [], {}, 0, ""
    for line in path.read_text().splitlines():
        if line.startswith("events:"):
            events = line.split()[1:]
        elif line.startswith("fn="):
            fn = line[3:]
        elif line.startswith("summary:"):
            totals = dict(zip(events, map(int, line.split()[1:])))
        elif line[:1].isdigit() and "::" in fn:
            values = line.split()[1:]
            if len(values) > events.index("DLmr"):
                sumo_dlmr += int(values[events.index("DLmr")])
    totals["SUMO DLmr"] = sumo_dlmr
    return totals


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--ticks", type=int, default=300, help="ticks measured per stage")
    p.add_argument("--jobs", type=int, default=2, help="valgrind runs at a time")
    p.add_argument("--l2", default="2097152,16,64", help="simulated L2: size,ways,line bytes")
    p.add_argument("--stage", choices=STAGES, help=argparse.SUPPRESS)  # internal: run one stage
    p.add_argument("--record", type=Path, help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.stage:
        run_stage(args.scenario, args.stage, args.ticks, args.record)
        return
    with tempfile.TemporaryDirectory() as tmp:
        record = Path(tmp) / "record.pkl"
        rec = bench_evaluator.Recorder()
        bench_evaluator.drive(load_scenario(args.scenario), None, SHORT + args.ticks + 1, rec)
        record.write_bytes(pickle.dumps({"poses": rec.poses, "controls": rec.controls}))

        def valgrind(job):
            stage, ticks = job
            out = Path(tmp) / f"{stage}.{ticks}.out"
            cmd = ["valgrind", "--tool=cachegrind", "--cache-sim=yes", f"--LL={args.l2}",
                   f"--cachegrind-out-file={out}", sys.executable, __file__, str(args.scenario),
                   "--stage", stage, "--ticks", str(ticks), "--record", str(record)]
            env = dict(os.environ, PYTHONHASHSEED="0")  # reproducible counts (see the module docstring)
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
            return job, read_counts(out)

        jobs = [(stage, n) for stage in STAGES for n in (SHORT, SHORT + args.ticks)]
        with ThreadPoolExecutor(args.jobs) as pool:
            counts = dict(pool.map(valgrind, jobs))
    cols = [("Ir", "instructions"), ("ILmr", "L2 code misses"), ("DLmr", "L2 read misses"),
            ("DLmw", "L2 write misses"), ("SUMO DLmr", "of them SUMO's")]
    print(f"scenario {load_scenario(args.scenario).name}, per tick over {args.ticks} ticks, simulated L2 {args.l2}")
    print(f"{'stage':10s}" + "".join(f"{label:>17s}" for _, label in cols))
    for stage in STAGES:
        short, long = counts[(stage, SHORT)], counts[(stage, SHORT + args.ticks)]
        print(f"{stage:10s}" + "".join(f"{(long[k] - short[k]) / args.ticks:17,.0f}" for k, _ in cols))


if __name__ == "__main__":
    main()
