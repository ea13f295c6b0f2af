"""Probe: SUMO in a C++ worker process with no Python on its core, against SUMO in this process.

    python bench/bench_cpp_worker.py scenarios/town05_long.sumocfg [--ticks 1000] [--python-work 1500]

Not part of the evaluator: a measurement for the design of a SUMO worker (README,
Benchmarks).  It builds ``bench/cpp_worker/worker.cpp`` against libsumocpp and the headers
that the eclipse-sumo wheel ships (needs ``g++``), records the expert's path on the
scenario's first route, and replays it two ways, interleaved 100 ticks at a time:

* in-process: libsumo in this process moves the ego (``moveToXY``), steps, reads the
  ego's context results, then this process does ``--python-work`` units of Python work
  (dictionary reads and float arithmetic over a 20 000-entry table, a stand-in for the
  evaluator's snapshot, agent and monitor);
* C++ worker: the worker does the same SUMO calls in its own process, one tick per
  hand-over through a flag in shared memory, while this process does the same Python work
  between hand-overs.

It prints the milliseconds per tick of each and SUMO's step inside each.  The worker
sends nothing back but a count, so the cost of moving the results between the processes
is not measured here.
"""

from __future__ import annotations

import argparse
import mmap
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sumo

sys.path.insert(0, str(Path(__file__).resolve().parent))

import bench_evaluator  # noqa: E402
from ctxdrive_sumo.frames import centre_to_front, yaw_to_sumo_angle  # noqa: E402
from ctxdrive_sumo.routes import plan_route  # noqa: E402
from ctxdrive_sumo.scenario import load_scenario  # noqa: E402
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState, EgoVehicleSpec  # noqa: E402
from ctxdrive_sumo.sim.session import EGO_ID, SessionConfig, SumoSession  # noqa: E402
from ctxdrive_sumo.world.map import load_world  # noqa: E402

CHUNK = 100


def build_worker(out: Path) -> Path:
    home = Path(sumo.SUMO_HOME)
    if shutil.which("g++") is None or not (home / "include" / "libsumo" / "libsumo.h").exists():
        raise SystemExit("needs g++ and the libsumo headers of the eclipse-sumo wheel")
    exe = out / "worker"
    subprocess.run(["g++", "-O2", "-std=c++17", str(Path(__file__).parent / "cpp_worker" / "worker.cpp"),
                    f"-I{home / 'include'}", f"-L{home / 'lib64'}", "-lsumocpp", f"-Wl,-rpath,{home / 'lib64'}",
                    "-o", str(exe)], check=True)
    return exe


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--ticks", type=int, default=1000, help="ticks replayed each way")
    p.add_argument("--python-work", type=int, default=1500, help="units of Python work per tick (0: none)")
    args = p.parse_args(argv)
    scenario = load_scenario(args.scenario)
    spec = EgoVehicleSpec()
    recorder = bench_evaluator.Recorder()
    bench_evaluator.drive(scenario, None, args.ticks + 1, recorder)
    poses = recorder.poses
    plan = plan_route(load_world(scenario.net_path, scenario.additional_files), scenario.read_routes()[0])
    table = [{"a": float(i), "b": i * 0.5} for i in range(20000)]

    def python_work() -> float:
        acc = 0.0
        for k in range(args.python_work):
            d = table[(k * 7919) % len(table)]
            acc += d["a"] * d["b"]
        return acc

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        exe = build_worker(tmp)
        (tmp / "edges.txt").write_text(" ".join(plan.edges) + "\n" + plan.lane_ids[0].rsplit("_", 1)[1] + "\n")
        with open(tmp / "poses.txt", "w") as f:
            for x, y, yaw in poses:
                fx, fy = centre_to_front(x, y, yaw, spec.length_m)
                f.write(f"{fx!r} {fy!r} {yaw_to_sumo_angle(yaw)!r}\n")
        flags_path = tmp / "flags"
        flags_path.write_bytes(bytes(mmap.PAGESIZE))
        with open(flags_path, "r+b") as fh:
            flags = mmap.mmap(fh.fileno(), mmap.PAGESIZE)
        worker = subprocess.Popen([str(exe), str(Path(sumo.SUMO_HOME) / "bin" / "sumo"), str(scenario.cfg_path),
                                   str(flags_path), str(tmp / "edges.txt"), str(tmp / "poses.txt"), str(scenario.seed),
                                   str(scenario.step_length_s), str(spec.length_m), str(spec.width_m),
                                   str(spec.height_m)])
        with SumoSession(scenario, SessionConfig(seed=scenario.seed), spec) as session:
            session.step()
            session.spawn_ego(plan)
            session.step()
            api = session._api  # the bare libsumo calls, as the worker makes them
            while flags[1] != 1:
                time.sleep(0.01)
            wall = {"in-process": 0.0, "C++ worker": 0.0}
            step_s, done = 0.0, 0
            n = len(poses) - 1
            for first in range(1, n + 1, CHUNK):
                ticks = range(first, min(first + CHUNK, n + 1))
                t0 = time.perf_counter()
                for tick in ticks:
                    x, y, yaw = poses[tick]
                    session.apply_ego(EgoDynamicsState(x=x, y=y, yaw=yaw))
                    t1 = time.perf_counter()
                    session.step()
                    step_s += time.perf_counter() - t1
                    api.vehicle.getContextSubscriptionResults(EGO_ID)
                    python_work()
                wall["in-process"] += time.perf_counter() - t0
                t0 = time.perf_counter()
                for tick in ticks:
                    done = (done + 1) % 256
                    flags[0] = done
                    while flags[2] != done:
                        pass
                    python_work()
                wall["C++ worker"] += time.perf_counter() - t0
        worker.wait()
        worker_step_s, entries = map(float, Path(f"{flags_path}.txt").read_text().split())
    print(f"scenario {scenario.name}, {n} ticks each way, interleaved {CHUNK} at a time, "
          f"{args.python_work} units of Python work a tick, {entries:.1f} context entries a tick")
    for kind, sumo_step in (("in-process", step_s / n), ("C++ worker", worker_step_s)):
        print(f"{kind:12s}: {1e3 * wall[kind] / n:6.3f} ms/tick, SUMO step {1e3 * sumo_step:6.3f} ms")
    print(f"C++ worker / in-process, time per tick: {wall['C++ worker'] / wall['in-process']:.2f}")


if __name__ == "__main__":
    main()
