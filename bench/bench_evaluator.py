"""Evaluator speed against bare SUMO on the same scenario, same seed, same traffic, in one run.

    python bench/bench_evaluator.py scenarios/town05_long.sumocfg --route-id 16 --seconds 120
    python bench/bench_evaluator.py scenarios/town05_long.sumocfg --sensors   # + the four sensors

Measures the steps per second of (a) bare libsumo stepping the scenario, (b) the
evaluator driving the expert with the monitor and no sensors, as ``sumo-eval`` runs it,
and the ratio b / a; with ``--sensors`` also (c) the closed loop of b rendering the BEV
and the three cameras every tick, and c / b.
``--stages`` adds two partial loops that replay the expert's recorded path,
to show what each part costs on its own: "ego" moves the ego with ``moveToXY`` and keeps
its subscriptions but reads nothing, and "snapshot" also builds the snapshot every tick
(no agent, no monitor).

It also splits each closed-loop tick into the time the runner waits in the session's
step call (SUMO's ``simulationStep`` with the ego's ``moveToXY``) and the evaluator's own
work, next to bare SUMO's step.

Each configuration runs in its own process (libsumo holds one simulation per process),
and a coordinator runs them in lock step, ``--chunk`` ticks at a time: a, b, c, a, b, c,
...  Only one of them runs at any moment, and the chunks compared cover the same
simulated seconds, a fraction of a second apart, so the drift of a shared machine (its
speed wanders by a third within a minute) hits both sides of every ratio.  Set-up (SUMO
start, map, sensors) is excluded on every side.  ``--repeats`` runs the whole thing again
with fresh processes; the ratios printed are of the totals over all runs, with the range
of the runs' own ratios.
Targets: b / a >= 0.7, c / b >= 0.4.
"""

from __future__ import annotations

import argparse
import collections
import multiprocessing
import time
from pathlib import Path

import numpy as np

from ctxdrive_sumo.agents.api import Agent
from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sensors.suite import SensorSuite
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState, EgoVehicleSpec
from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
from ctxdrive_sumo.world.map import load_world

SENSORS = ("bev", "rgb_left", "rgb_front", "rgb_right")
SETUP_STEPS = 2  # the runner steps SUMO twice before its first tick (background insertion, the ego)


def drive(scenario, route_id: str | None, ticks: int, callback: Callback, sensors: bool = False,
          agent=None) -> None:
    """Drive ``agent`` (default: the expert) with the monitor (and the four sensors if asked) for
    ``ticks`` ticks on the route, calling ``callback`` as the CLI calls its hooks."""
    world = load_world(scenario.net_path, scenario.additional_files)
    spec = next(s for s in scenario.read_routes() if route_id in (None, s.route_id))
    plan = plan_route(world, spec)
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", scenario.seed, "leaderboard-1.0",
                  (plan.route_id,), 1)
    route = RouteStart(run, plan.route_id, 0, 0, plan, world, monitor.timeout_s)
    suite = SensorSuite(world, SENSORS) if sensors else None
    run_episode(scenario, world, route, agent or ExpertAgent(), monitor, suite, (callback,),
                EpisodeConfig(max_ticks=ticks), scenario.seed)


class Recorder(Callback):
    """Records the ego's pose and the control of every tick of a closed loop."""

    def __init__(self):
        self.poses, self.controls = [], []

    def on_step(self, step) -> None:
        e = step.snapshot.ego
        self.poses.append((e.x, e.y, e.yaw))
        self.controls.append(step.control)


class ReplayAgent(Agent):
    """Returns recorded controls in order: the expert's trajectory without the expert's cost."""

    privileged = True

    def __init__(self, controls):
        self._controls = iter(controls)

    def run_step(self, obs) -> Control:
        return next(self._controls)


def replay_ego(scenario, route_id: str | None, poses, snapshot: bool):
    """The ego moved along recorded ``poses`` (from :class:`Recorder`) with its subscriptions, and
    with ``snapshot`` the snapshot built every tick; no agent, no monitor.  A generator: the
    first item (0.0) comes once SUMO and the ego are set up, each further one is a tick done,
    the seconds its SUMO step took."""
    world = load_world(scenario.net_path, scenario.additional_files)
    spec = next(s for s in scenario.read_routes() if route_id in (None, s.route_id))
    with SumoSession(scenario, SessionConfig(seed=scenario.seed), EgoVehicleSpec()) as session:
        session.step()  # as the runner starts a route
        session.spawn_ego(plan_route(world, spec))
        session.step()
        yield 0.0
        for tick, (x, y, yaw) in enumerate(poses[1:], start=1):
            pose = EgoDynamicsState(x=x, y=y, yaw=yaw)
            session.apply_ego(pose)
            t0 = time.perf_counter()
            session.step()
            step_s = time.perf_counter() - t0
            if snapshot:
                session.snapshot(tick, pose, Control())
            yield step_s


def time_calls(owner, attr: str, seconds: collections.Counter, label: str) -> None:
    """Make ``owner.attr`` add the wall time of each call to ``seconds[label]`` (two clock reads a call)."""
    inner = getattr(owner, attr)

    def wrapper(*args, **kwargs):
        t0 = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            seconds[label] += time.perf_counter() - t0

    setattr(owner, attr, wrapper)


#: closed-loop workers: _STEP_S["step"] is the time spent in SumoSession.step since the chunk began
_STEP_S: collections.Counter = collections.Counter()


class _Lockstep(Callback):
    """Reports (wall time, SUMO step time) of every ``chunk`` ticks to the coordinator, and
    waits for its go."""

    def __init__(self, conn, chunk: int):
        self.conn, self.chunk, self.ticks, self.t0 = conn, chunk, 0, 0.0

    def on_step(self, step) -> None:
        if self.ticks % self.chunk == 0:  # a chunk boundary: report (or say ready), then wait for the go
            self.conn.send((time.perf_counter() - self.t0, _STEP_S["step"]) if self.ticks else "ready")
            self.conn.recv()
            _STEP_S["step"] = 0.0
            self.t0 = time.perf_counter()
        self.ticks += 1


def _worker(kind: str, cfg_path: str, route_id: str | None, chunks: int, chunk: int, conn, poses=None) -> None:
    """One configuration ('bare', 'ego', 'snapshot', 'expert' or 'sensors'), run
    ``chunk`` ticks per go."""
    import cv2  # noqa: PLC0415 - the sensors' OpenCV calls on one core, as bench_sensors measures them

    cv2.setNumThreads(1)
    scenario = load_scenario(Path(cfg_path))
    if kind == "bare":
        with SumoSession(scenario, SessionConfig(seed=scenario.seed), EgoVehicleSpec()) as session:
            session.run_bare(SETUP_STEPS)
            conn.send("ready")
            for _ in range(chunks):
                conn.recv()
                t0 = time.perf_counter()
                session.run_bare(chunk)
                wall = time.perf_counter() - t0
                conn.send((wall, wall))
    elif kind in ("ego", "snapshot"):
        ticks = replay_ego(scenario, route_id, poses, snapshot=kind == "snapshot")
        next(ticks)  # set up
        conn.send("ready")
        for _ in range(chunks):
            conn.recv()
            t0 = time.perf_counter()
            step_s = sum(next(ticks) for _ in range(chunk))
            conn.send((time.perf_counter() - t0, step_s))
    else:
        time_calls(SumoSession, "step", _STEP_S, "step")
        drive(scenario, route_id, chunks * chunk, _Lockstep(conn, chunk), sensors=kind == "sensors")
    while conn.poll(None):  # the route ended early: answer every further go with None
        conn.recv()
        conn.send(None)


def lockstep(kinds: list[str], cfg_path: Path, route_id: str | None, chunks: int, chunk: int,
             poses=None) -> dict[str, list]:
    """(wall, SUMO step) seconds per chunk of each configuration, run in lock step (see the
    module docstring); the replayed stages follow ``poses``."""
    mp = multiprocessing.get_context("spawn")
    procs, conns = [], {}
    for kind in kinds:
        here, there = mp.Pipe()
        proc = mp.Process(target=_worker, args=(kind, str(cfg_path), route_id, chunks, chunk, there, poses),
                          daemon=True)
        proc.start()
        procs.append(proc)
        conns[kind] = here
    for kind in kinds:
        try:
            conns[kind].recv()  # "ready": set-up done
        except EOFError:
            raise RuntimeError(f"the {kind} worker died during set-up (its traceback is above)") from None
    seconds: dict[str, list] = {kind: [] for kind in kinds}
    for _ in range(chunks):
        for kind in kinds:
            conns[kind].send("go")
            seconds[kind].append(conns[kind].recv())
        if any(s[-1] is None for s in seconds.values()):
            raise RuntimeError("the route ended before the measurement did: use a longer route or fewer --seconds")
    for proc in procs:
        proc.kill()
    return seconds


def main(argv=None) -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenario", type=Path)
    p.add_argument("--route-id", help="route to drive (default: the first)")
    p.add_argument("--seconds", type=float, default=120.0, help="simulated seconds measured")
    p.add_argument("--chunk", type=int, default=200, help="ticks each configuration runs per turn")
    p.add_argument("--repeats", type=int, default=3, help="lock-step runs, each with fresh processes, pooled")
    p.add_argument("--sensors", action="store_true", help="also run with the BEV and the three cameras on")
    p.add_argument("--stages", action="store_true", help="also run the replayed partial loops 'ego' and 'snapshot'")
    args = p.parse_args(argv)
    scenario = load_scenario(args.scenario)
    chunks = max(1, int(round(args.seconds / scenario.step_length_s / args.chunk)))
    stages = ["ego", "snapshot"] if args.stages else []
    kinds = ["bare", *stages, "expert"] + (["sensors"] if args.sensors else [])
    poses = None
    if stages:  # the path the replayed stages follow: the expert's, in this process
        recorder = Recorder()
        drive(scenario, args.route_id, chunks * args.chunk + 1, recorder)
        poses = recorder.poses
        if len(poses) <= chunks * args.chunk:
            raise RuntimeError("the route ended before the measurement would: use a longer route or fewer --seconds")
    runs = [lockstep(kinds, args.scenario, args.route_id, chunks, args.chunk, poses) for _ in range(args.repeats)]
    seconds = {k: np.array([sum(w for w, _ in run[k]) for run in runs]) for k in kinds}  # wall, per repeat
    step_s = {k: sum(s for run in runs for _, s in run[k]) for k in kinds}
    steps = chunks * args.chunk

    def rate(name, kind):
        r = steps * args.repeats / seconds[kind].sum()
        print(f"{name:24s}: {r:8.0f} steps/s  ({r * scenario.step_length_s:5.1f}x real time)")

    def ratio(name, num, den, target=None):
        per_run = seconds[den] / seconds[num]
        goal = f"; target >= {target}" if target is not None else ""
        print(f"{name:24s}: {seconds[den].sum() / seconds[num].sum():8.2f}   "
              f"(runs {per_run.min():.2f}-{per_run.max():.2f}{goal})")

    print(f"scenario {scenario.name}, {args.repeats} runs of {steps} steps in chunks of {args.chunk}, in lock step")
    rate("bare libsumo", "bare")
    n = steps * args.repeats
    bare_ms = 1e3 * step_s["bare"] / n
    rate("evaluator", "expert")
    ratio("  ratio evaluator / bare", "expert", "bare", 0.7)
    step_ms = 1e3 * step_s["expert"] / n
    print(f"{'  its SUMO step':24s}: {step_ms:8.3f} ms/tick  (bare step {bare_ms:.3f} ms)")
    print(f"{'  its own work':24s}: {1e3 * seconds['expert'].sum() / n - step_ms:8.3f} ms/tick")
    for kind in stages:
        ratio(f"{kind} stage / bare", kind, "bare")
        stage_ms = 1e3 * step_s[kind] / n
        print(f"{'  its SUMO step':24s}: {stage_ms:8.3f} ms/tick  ({100 * (stage_ms / bare_ms - 1):+.0f} %)")
    if args.sensors:
        rate("sumo-eval, + 4 sensors", "sensors")
        ratio("ratio sensors on / off", "sensors", "expert", 0.4)


if __name__ == "__main__":
    main()
