"""Every benchmark of the project side by side, in one run, as one table of ratios.

    python bench/run_all.py                 # the short default: a few minutes on two cores
    python bench/run_all.py --seconds 120 --rounds 3 --max-ticks 2000   # longer, steadier

Rows (each ratio measured in this one run; absolute figures are for the machine named above
the table, whose load average is printed before and after):

- evaluator / bare SUMO, and sensors on / off: ``bench_evaluator.lockstep`` (bare libsumo, the
  expert closed loop with the monitor, the same with the BEV and three cameras), run in lock step
  on town05_long route 16;
- collection / evaluation: ``bench_collect.run_eval`` and ``run_collect`` on one training route
  (one warm-up round, then ``--rounds`` alternating rounds), simulated seconds per wall second;
- --workers 2 / --workers 1: the wall time of the whole ``sumo-eval`` command, run in a fresh
  process (interpreter start, imports and set-up included) on town05_long's ``--routes`` (each
  cut at ``--max-ticks``), the expert with no sensors and with the BEV and three cameras
  (``bench/sensor_expert.py``), the two alternating ``--rounds`` times (issue target: at most
  0.6 on two cores);
- policy forward times (where torch is installed): ``bench_policy.fake_batch`` through the tiny
  network on the CPU, batch 1 and batch 8 (the per-sample gain a batching inference server
  would have).
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))  # the sibling bench modules

import bench_collect  # noqa: E402
import bench_evaluator  # noqa: E402


def machine() -> str:
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    from ctxdrive_sumo.jobs import usable_cores
    return f"{model}, {usable_cores()} usable cores, Python {platform.python_version()}"


def load() -> str:
    try:
        return " ".join(f"{x:.2f}" for x in os.getloadavg())
    except OSError:
        return "n/a"


def evaluator_rows(seconds: float, chunk: int) -> list[tuple[str, float, str]]:
    cfg = REPO / "scenarios" / "town05_long.sumocfg"
    step = 0.05
    chunks = max(1, round(seconds / step / chunk))
    s = bench_evaluator.lockstep(["bare", "expert", "sensors"], cfg, "16", chunks, chunk)
    wall = {k: sum(w for w, _ in v) for k, v in s.items()}
    steps = chunks * chunk
    rate = {k: steps * step / w for k, w in wall.items()}
    return [("evaluator / bare SUMO", wall["bare"] / wall["expert"],
             f"{rate['expert']:.1f}x / {rate['bare']:.1f}x real time (town05_long 16, {steps} ticks)"),
            ("sensors on / off", wall["expert"] / wall["sensors"],
             f"{rate['sensors']:.1f}x / {rate['expert']:.1f}x real time (BEV + 3 cameras)")]


def collect_rows(tmp: Path, rounds: int) -> list[tuple[str, float, str]]:
    cfg, route = REPO / "scenarios" / "town01_train_tiny.sumocfg", "1"
    totals = {"eval": [0.0, 0.0], "collect": [0.0, 0.0]}
    for r in range(rounds + 1):  # round 0 warms up (raster cache, numba)
        timers = {"eval": bench_collect.run_eval(cfg, route, tmp / f"eval{r}"),
                  "collect": bench_collect.run_collect(cfg, route, tmp / f"col{r}", False)}
        if r:
            for k, t in timers.items():
                totals[k][0] += t.sim_s
                totals[k][1] += t.wall_s
    rate = {k: sim / wall for k, (sim, wall) in totals.items()}
    return [("collection / evaluation", rate["collect"] / rate["eval"],
             f"{rate['collect']:.1f}x / {rate['eval']:.1f}x real time (town01_train_tiny 1)")]


def _eval_wall(tmp: Path, name: str, routes: str, max_ticks: int, workers: int, agent: str) -> tuple[float, float]:
    """(wall s of the whole command, simulated s of all its routes): ``sumo-eval`` in a fresh
    process, as a user runs it, so both sides pay the interpreter's start and the imports."""
    out = tmp / name
    args = [str(REPO / "scenarios" / "town05_long.sumocfg"), "--route-ids", routes, "--max-ticks", str(max_ticks),
            "--out", str(out), "--workers", str(workers), "--agent", agent, "-q"]
    cmd = [sys.executable, "-c", "import sys; from ctxdrive_sumo.cli.evaluate import main; sys.exit(main())", *args]
    t0 = time.perf_counter()
    if subprocess.run(cmd).returncode != 0:
        raise RuntimeError(f"sumo-eval {' '.join(args)} failed")
    wall = time.perf_counter() - t0
    with (out / "routes.csv").open(newline="") as f:
        return wall, sum(float(row["sim_time_s"]) for row in csv.DictReader(f))


def workers_rows(tmp: Path, routes: str, max_ticks: int, rounds: int) -> list[tuple[str, float, str]]:
    rows = []
    for label, agent in (("", "expert"), (", sensors on", str(REPO / "bench" / "sensor_expert.py") + ":SensorExpert")):
        walls, sim = {1: 0.0, 2: 0.0}, {1: 0.0, 2: 0.0}
        for r in range(rounds):
            for n in (1, 2):
                w, s = _eval_wall(tmp, f"w{n}_{r}{bool(label)}", routes, max_ticks, n, agent)
                walls[n] += w
                sim[n] += s
        rows.append((f"--workers 2 / --workers 1, wall time{label}", walls[2] / walls[1],
                     f"{walls[2] / rounds:.0f} s / {walls[1] / rounds:.0f} s, {sim[2] / walls[2]:.1f}x / "
                     f"{sim[1] / walls[1]:.1f}x real time (town05_long {routes}, {max_ticks} ticks each)"))
    return rows


def policy_rows(repeats: int) -> list[tuple[str, float, str]]:
    try:
        import torch
        from bench_policy import fake_batch
    except ImportError:
        return [("policy forward", float("nan"), "torch not installed")]
    from ctxdrive_policy.model import ContextDriveNet
    device = torch.device("cpu")
    per_sample = {}
    for batch in (1, 8):
        cfg, sensors, speed, target = fake_batch("tiny", batch, device)
        model = ContextDriveNet(cfg).eval()
        times = []
        with torch.inference_mode():
            for r in range(repeats + 1):
                t0 = time.perf_counter()
                model(sensors, speed, target)
                if r:
                    times.append(time.perf_counter() - t0)
        per_sample[batch] = statistics.median(times) / batch
    return [("policy forward batch 8 / batch 1, per sample", per_sample[8] / per_sample[1],
             f"{per_sample[8] * 1e3:.1f} / {per_sample[1] * 1e3:.1f} ms per sample (tiny, CPU, "
             f"{torch.get_num_threads()} threads)")]


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seconds", type=float, default=30.0, help="simulated seconds of the lock-step runs")
    p.add_argument("--chunk", type=int, default=200, help="ticks per lock-step turn")
    p.add_argument("--rounds", type=int, default=1, help="alternating rounds of the collection and workers rows")
    p.add_argument("--routes", default="16-25", help="town05_long routes of the workers rows (default: all ten)")
    p.add_argument("--max-ticks", type=int, default=1200, help="ticks per route of the workers rows")
    p.add_argument("--repeats", type=int, default=5, help="timed forward passes per batch size")
    a = p.parse_args(argv)
    print(f"machine: {machine()}; load average at the start {load()}", flush=True)
    rows = []
    t0 = time.perf_counter()
    rows += evaluator_rows(a.seconds, a.chunk)
    with tempfile.TemporaryDirectory(prefix="bench_run_all_") as tmp:
        rows += collect_rows(Path(tmp), a.rounds)
        rows += workers_rows(Path(tmp), a.routes, a.max_ticks, a.rounds)
    rows += policy_rows(a.repeats)
    width = max(len(name) for name, _, _ in rows)
    print(f"\n{'ratio':<{width}}  {'value':>6}  absolute (this machine)")
    for name, value, detail in rows:
        print(f"{name:<{width}}  {value:6.2f}  {detail}")
    print(f"\n{time.perf_counter() - t0:.0f} s; load average at the end {load()}")


if __name__ == "__main__":
    main()
