"""SUMO in the C++ worker process (sim/worker.py): the same simulation as libsumo here, and its failures."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.cli.evaluate import main as sumo_eval
from ctxdrive_sumo.errors import SimulationError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import STATUS_SIM_CRASHED, EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sim import worker
from ctxdrive_sumo.sim.snapshot import ActorKind
from ctxdrive_sumo.world.map import load_world

REPO = Path(__file__).resolve().parents[1]
TOWN05_SHORT = REPO / "scenarios" / "town05_short.sumocfg"

try:
    worker.worker_executable()
    NO_WORKER = ""
except worker.WorkerUnavailable as exc:  # e.g. no C++ compiler: the evaluator runs SUMO in-process
    NO_WORKER = str(exc)
needs_worker = pytest.mark.skipif(bool(NO_WORKER), reason=f"no SUMO worker here: {NO_WORKER}")
needs_town05 = pytest.mark.skipif(not TOWN05_SHORT.exists(), reason="scenario assets not built")


class _Record(Callback):
    """Every tick's world as plain values, and a hook to run at one tick."""

    def __init__(self, at_tick: int = -1, action=None):
        self.ticks, self.at_tick, self.action = [], at_tick, action

    def on_step(self, step) -> None:
        snap, a = step.snapshot, step.snapshot.actors
        e = snap.ego
        self.ticks.append((snap.tick, e.x, e.y, e.z, e.yaw, e.lane_id, e.lane_pos, a.ids, a.type_ids, a.lane_ids,
                           a.boxes, a.lane_positions, tuple(a.signals), dict(snap.tls_states), step.control,
                           tuple(ev.type for ev in step.events)))
        if snap.tick == self.at_tick:
            self.action()


def _drive(route_id: str, ticks: int, process: str, callback: Callback):
    scenario = load_scenario(TOWN05_SHORT)
    world = load_world(scenario.net_path, scenario.additional_files)
    plan = plan_route(world, next(s for s in scenario.read_routes() if s.route_id == route_id))
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, Path("."), "expert", scenario.seed, "leaderboard-1.0",
                  (plan.route_id,), 1)
    route = RouteStart(run, plan.route_id, 0, 0, plan, world, monitor.timeout_s)
    return run_episode(scenario, world, route, ExpertAgent(), monitor, None, (callback,),
                       EpisodeConfig(max_ticks=ticks, sumo_process=process), scenario.seed)


def _worker_pids() -> list[int]:
    """The SUMO workers this process started (their command is the cached executable)."""
    pids = []
    for entry in Path("/proc").iterdir():
        try:
            stat = (entry / "stat").read_text()
        except (OSError, ValueError):
            continue
        name, rest = stat[stat.index("(") + 1:stat.rindex(")")], stat[stat.rindex(")") + 2:].split()
        if name.startswith("sumo-worker") and int(rest[1]) == os.getpid():
            pids.append(int(entry.name))
    return pids


@needs_worker
@needs_town05
def test_the_worker_gives_the_same_world_as_libsumo_in_process():
    runs = {}
    for process in ("worker", "in-process"):
        record = _Record()
        _drive("0", 600, process, record)
        runs[process] = record.ticks
    assert len(runs["worker"]) == 601
    assert runs["worker"] == runs["in-process"]  # every float bit for bit, every id, light and event
    kinds = {box[9] for tick in runs["worker"] for box in tick[10]}
    assert {int(ActorKind.CAR), int(ActorKind.PEDESTRIAN)} <= kinds  # persons and vehicles went through
    assert any(tick[13] for tick in runs["worker"])  # and traffic-light states


@needs_worker
@needs_town05
def test_a_killed_worker_ends_the_route_as_simulation_crashed():
    def kill():
        (pid,) = _worker_pids()
        os.kill(pid, signal.SIGKILL)

    record = _Record(at_tick=40, action=kill)
    outcome = _drive("0", 400, "worker", record)
    assert outcome.record.status == STATUS_SIM_CRASHED
    assert "worker was killed by signal 9" in outcome.error
    # killed during tick 40's callbacks, while SUMO steps to 41: that step may have been answered
    assert record.ticks[-1][0] in (40, 41) and outcome.ticks == record.ticks[-1][0]
    assert _worker_pids() == []  # reaped


@needs_worker
@needs_town05
def test_steps_without_a_snapshot_lose_nothing():
    """A type first seen in a step whose results nobody read is still known at the next snapshot."""
    from ctxdrive_sumo.control import Control
    from ctxdrive_sumo.sim.session import SessionConfig, SumoSession
    from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec

    scenario = load_scenario(TOWN05_SHORT)
    plan = plan_route(load_world(scenario.net_path), scenario.read_routes()[0])
    snaps = {}
    for process in ("worker", "in-process"):
        with SumoSession(scenario, SessionConfig(seed=0, sumo_process=process), EgoVehicleSpec()) as session:
            session.step()
            ego = session.spawn_ego(plan)
            for _ in range(3):
                session.step()
            snap = session.snapshot(3, ego, Control())
            snaps[process] = (snap.actors.ids, snap.actors.boxes)
    assert snaps["worker"] == snaps["in-process"] and len(snaps["worker"][0]) > 0


@needs_worker
@needs_town05
def test_an_interrupted_call_breaks_the_worker_and_close_still_ends_it():
    def interrupt(*_):
        raise KeyboardInterrupt

    w = worker.SumoWorker(worker.worker_executable())
    old = signal.signal(signal.SIGALRM, interrupt)
    try:
        w.start(["sumo", "-c", str(TOWN05_SHORT), "--no-step-log", "true"])
        signal.setitimer(signal.ITIMER_REAL, 0.2)
        with pytest.raises(KeyboardInterrupt):
            w.run_bare(100_000)  # interrupted half-way: its reply never read
        with pytest.raises(SimulationError, match="interrupted"):
            w.vehicle_positions()  # not the bare steps' reply taken for this one
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
        w.close()
    assert _worker_pids() == []


@needs_worker
def test_sumo_errors_come_back_and_the_worker_goes_on(tmp_path):
    w = worker.SumoWorker(worker.worker_executable())
    try:
        with pytest.raises(SimulationError, match="nope.sumocfg"):
            w.start(["sumo", "-c", str(tmp_path / "nope.sumocfg")])
        with pytest.raises(SimulationError, match="unknown command"):
            w._call("Z")
        assert w._call("B", "0") == ""  # still serving
    finally:
        w.close()
    w.close()  # idempotent


def test_a_worker_that_cannot_start_is_a_simulation_error(tmp_path):
    with pytest.raises(SimulationError, match="did not start"):
        worker.SumoWorker(tmp_path / "deleted-sumo-worker")


def test_where_sumo_runs(monkeypatch):
    assert worker.resolve_process("in-process", gui=False) == ("in-process", "")
    assert worker.resolve_process("auto", gui=True) == ("in-process", "")
    with pytest.raises(ValueError):
        worker.resolve_process("elsewhere", gui=False)
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0})
    worker._find_or_build.cache_clear()
    try:
        process, why = worker.resolve_process("auto", gui=False)
        assert process == "in-process" and "one CPU core" in why
        with pytest.raises(worker.WorkerUnavailable, match="one CPU core"):
            worker.resolve_process("worker", gui=False)
    finally:
        worker._find_or_build.cache_clear()


@needs_worker
def test_a_failed_build_or_an_unusable_cache_falls_back_with_the_reason(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    monkeypatch.setenv("CXX", "/bin/false")  # a compiler that fails
    worker._find_or_build.cache_clear()
    try:
        process, why = worker.resolve_process("auto", gui=False)
        assert process == "in-process" and "compiling worker.cpp failed" in why
        (tmp_path / "file").write_text("")
        monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "file"))  # a cache folder that cannot be made
        monkeypatch.delenv("CXX")
        worker._find_or_build.cache_clear()
        process, why = worker.resolve_process("auto", gui=False)
        assert process == "in-process" and str(tmp_path / "file") in why
    finally:
        worker._find_or_build.cache_clear()
    assert not list((tmp_path / "cache").glob("**/sumo-worker-*"))  # no half-built file left


@needs_worker
def test_a_deleted_executable_is_built_again(monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    worker._find_or_build.cache_clear()
    try:
        exe = worker.worker_executable()
        assert exe.is_relative_to(tmp_path)
        exe.unlink()
        assert worker.worker_executable() == exe and exe.exists()
    finally:
        worker._find_or_build.cache_clear()


@needs_town05
def test_sumo_eval_asked_for_a_worker_it_cannot_have_exits_2(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(os, "sched_getaffinity", lambda pid: {0})
    worker._find_or_build.cache_clear()
    try:
        code = sumo_eval([str(TOWN05_SHORT), "--route-ids", "0", "--out", str(tmp_path / "run"), "-q",
                          "--sumo-process", "worker"])
    finally:
        worker._find_or_build.cache_clear()
    err = capsys.readouterr().err.strip()
    assert code == 2 and len(err.splitlines()) == 1
    assert "--sumo-process worker" in err and "one CPU core" in err
    assert not (tmp_path / "run").exists()  # nothing written
