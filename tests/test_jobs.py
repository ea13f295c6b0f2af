"""``--workers N``: jobs in spawned processes give the reports of one process; bad values are refused."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from ctxdrive_sumo.cli.evaluate import main
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback
from ctxdrive_sumo.jobs import MAX_WORKERS_PER_CORE, check_workers, usable_cores
from ctxdrive_sumo.report import verify_run

REPO = Path(__file__).resolve().parents[1]
SHORT = REPO / "scenarios" / "town05_short.sumocfg"
WALL_COLUMNS = {"wall_time_s"}


def rows_without_wall_time(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return [{k: v for k, v in row.items() if k not in WALL_COLUMNS} for row in csv.DictReader(f)]


def test_workers_2_gives_the_reports_of_workers_1(tmp_path):
    """Four jobs (two routes x two repetitions) on two processes: a process drives more than one job,
    so what one route leaves in a process (agent, sensors, caches) must not change the next record,
    and records that end out of order must land in run order.  A parallel run stopped by Ctrl-C
    resumes (in parallel) to the same reports."""
    args = [str(SHORT), "--route-ids", "1,2", "--repetitions", "2", "--max-ticks", "240", "-q"]
    one, two = tmp_path / "one", tmp_path / "two"
    assert main([*args, "--out", str(one), "--workers", "1"]) == 0
    assert main([*args, "--out", str(two), "--workers", "2"]) == 0
    for run in (one, two):
        verify_run(run)  # the means recompute from routes.csv
    rows = rows_without_wall_time(one / "routes.csv")
    assert [(r["route_id"], r["repetition"], r["seed"]) for r in rows] == [
        ("1", "0", rows[0]["seed"]), ("2", "0", rows[0]["seed"]),
        ("1", "1", str(int(rows[0]["seed"]) + 1)), ("2", "1", str(int(rows[0]["seed"]) + 1))]
    assert any(float(r["route_completion"]) > 0 for r in rows)  # the routes were driven, not only started
    three = tmp_path / "three"  # a parallel run stopped after its first record, then resumed
    with pytest.raises(KeyboardInterrupt):
        evaluate_with(StopAfterFirstRoute(), [*args, "--out", str(three), "--workers", "2"])
    assert len(rows_without_wall_time(three / "routes.csv")) == 1
    assert main([*args, "--out", str(three), "--workers", "2", "--resume"]) == 0
    for run in (two, three):
        assert rows_without_wall_time(run / "routes.csv") == rows
        assert (run / "infractions.csv").read_text() == (one / "infractions.csv").read_text()
        assert (run / "summary.csv").read_text() == (one / "summary.csv").read_text()


class StopAfterFirstRoute(Callback):
    """Ctrl-C right after the first record is written (the report writer's callback runs first)."""

    def on_route_end(self, route, record) -> None:
        raise KeyboardInterrupt


def evaluate_with(callback: Callback, argv: list[str]) -> None:
    """sumo-eval's run with one more callback (what the CLI does, less its error handling)."""
    from ctxdrive_sumo.agents.loader import create_agent
    from ctxdrive_sumo.cli.evaluate import load_runset, parse_options
    from ctxdrive_sumo.evaluation import evaluate
    opts = parse_options(argv)
    evaluate(opts, load_runset(opts), create_agent(opts.agent), opts.out, extra_callbacks=[callback])


@pytest.mark.parametrize("value", ["0", "-1", str(MAX_WORKERS_PER_CORE * usable_cores() + 1)])
def test_bad_workers_exit_2(tmp_path, capsys, value):
    out = tmp_path / "run"
    assert main([str(SHORT), "--route-ids", "1", "--out", str(out), "--workers", value]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("sumo-eval: error: --workers must lie in 1..")
    assert not out.exists()  # nothing written


def test_gui_with_workers_is_refused(capsys):
    assert main([str(SHORT), "--gui", "--workers", "2"]) == 2
    assert "--gui shows one simulation" in capsys.readouterr().err


def test_check_workers():
    from ctxdrive_sumo.cli.evaluate import parse_options
    cores = usable_cores()
    assert check_workers(1) == 1 and check_workers(MAX_WORKERS_PER_CORE * cores) == MAX_WORKERS_PER_CORE * cores
    with pytest.raises(UserError):
        check_workers(0)
    assert parse_options([str(SHORT), "--workers", "auto"]).workers == cores
    assert parse_options([str(SHORT)]).workers is None  # resolved by default_workers once the jobs are known
    with pytest.raises(SystemExit) as exc:
        parse_options([str(SHORT), "--workers", "many"])
    assert exc.value.code == 2


def test_default_workers_take_a_core_each_but_no_more_than_the_jobs_or_the_memory():
    from ctxdrive_sumo.jobs import JOB_MEMORY_BYTES, _available_memory_bytes, default_workers
    memory = _available_memory_bytes()
    room = usable_cores() if memory is None else min(usable_cores(), memory // JOB_MEMORY_BYTES)
    assert default_workers(1) == 1  # one job: driven in the command's own process
    assert default_workers(10**6) == max(1, room) and default_workers(2) == max(1, min(2, room))
    assert memory is None or memory > JOB_MEMORY_BYTES  # this machine can hold a job process



def _assert_same_logs(one_dir, other_dir, folders) -> None:
    """The same log arrays, and the same meta.json but for the wall time and the relative paths."""
    import json

    import numpy as np
    assert sorted(p.name for p in other_dir.iterdir() if p.is_dir()) == folders
    for folder in folders:
        metas = [json.loads((d / folder / "meta.json").read_text()) for d in (one_dir, other_dir)]
        for m in metas:  # the wall time, and the paths relative to each data folder, differ
            m.pop("wall_time_s")
            for entry in (m["scenario_file"], m["network"], *m["additional"]):
                entry.pop("relpath")
        assert metas[0] == metas[1] and metas[0]["frames"] > 0
        with np.load(one_dir / folder / "log.npz") as a, np.load(other_dir / folder / "log.npz") as b:
            assert sorted(a.files) == sorted(b.files)
            for key in a.files:
                np.testing.assert_array_equal(a[key], b[key], err_msg=f"{folder}: {key}")


def test_collect_workers_2_writes_the_logs_of_workers_1(tmp_path, small_dataset):
    """sumo-collect --workers 2 over the two town01 routes of the shared small data set (collected
    with one process) writes the same logs."""
    from ctxdrive_sumo.cli.collect import main as collect_main
    name = "town01_train_tiny"
    out = tmp_path / "two"
    assert collect_main([str(REPO / "scenarios" / f"{name}.sumocfg"), "--out", str(out), "--route-ids", "1,4",
                         "--workers", "2", "-q"]) == 0
    one_dir = small_dataset / name / name
    folders = sorted(p.name for p in one_dir.iterdir() if p.is_dir())
    assert folders == ["route1_rep0", "route4_rep0"]
    _assert_same_logs(one_dir, out / name, folders)


def test_collect_on_a_local_ray_writes_the_logs_of_one_process(tmp_path, small_dataset):
    """sumo-collect --ray (a local Ray, one CPU): route 1 of the shared small data set, recorded in a
    Ray actor, is the log one process wrote."""
    pytest.importorskip("ray")
    from ctxdrive_sumo.cli.collect import main as collect_main
    name = "town01_train_tiny"
    out = tmp_path / "ray"
    assert collect_main([str(REPO / "scenarios" / f"{name}.sumocfg"), "--out", str(out), "--route-ids", "1",
                         "--ray", "--workers", "1", "-q"]) == 0
    _assert_same_logs(small_dataset / name / name, out / name, ["route1_rep0"])


def test_collect_bad_workers_exit_2(tmp_path, capsys):
    from ctxdrive_sumo.cli.collect import main as collect_main
    out = tmp_path / "data"
    assert collect_main([str(REPO / "scenarios" / "town01_train_tiny.sumocfg"), "--out", str(out),
                         "--workers", "0"]) == 2
    assert capsys.readouterr().err.startswith("sumo-collect: error: --workers must lie in 1..")
    assert not out.exists()


TORCH_AGENT = '''
import os
from pathlib import Path

import torch

from ctxdrive_sumo.agents.expert import ExpertAgent


class ThreadsAgent(ExpertAgent):
    """The expert, writing its process's torch and OpenCV thread counts when a route starts."""

    def setup(self, config_path):
        self.folder = Path(config_path).parent

    def set_route(self, route):
        import cv2
        (self.folder / f"threads_{os.getpid()}.txt").write_text(f"{torch.get_num_threads()} {cv2.getNumThreads()}")
        super().set_route(route)
'''


def test_job_processes_share_the_cores_among_torch_and_opencv_threads(tmp_path):
    pytest.importorskip("torch")
    from ctxdrive_sumo.jobs import job_threads
    agent = tmp_path / "threads_agent.py"
    agent.write_text(TORCH_AGENT)
    config = tmp_path / "agent.cfg"
    config.write_text("")
    assert main([str(SHORT), "--route-ids", "1,2", "--max-ticks", "20", "-q", "--out", str(tmp_path / "run"),
                 "--workers", "2", "--agent", f"{agent}:ThreadsAgent", "--agent-config", str(config)]) == 0
    counts = [tuple(map(int, p.read_text().split())) for p in tmp_path.glob("threads_*.txt")]
    assert counts and set(counts) == {(job_threads(2), job_threads(2))}


KILLING_AGENT = '''
import os
import signal
from pathlib import Path

from ctxdrive_sumo.agents.expert import ExpertAgent


class KillingAgent(ExpertAgent):
    """The expert, whose job process kills itself (SIGKILL, as the OOM killer would) at tick 30 of
    route 2: never, once (the first attempt; a marker file remembers it), or always, as the
    config file says."""

    def setup(self, config_path):
        super().setup(None)
        self.mode_file = Path(config_path)
        self.mode = self.mode_file.read_text().strip()

    def set_route(self, route):
        self.route_id = route.route_id
        super().set_route(route)

    def run_step(self, obs):
        if obs.tick == 30 and self.route_id == "2" and self.mode != "never":
            marker = self.mode_file.with_suffix(".killed")
            if self.mode == "always" or not marker.exists():
                marker.write_text(str(os.getpid()))
                os.kill(os.getpid(), signal.SIGKILL)
        return super().run_step(obs)
'''


def killing_agent_args(tmp_path: Path, mode: str) -> list[str]:
    agent = tmp_path / "killing_agent.py"
    agent.write_text(KILLING_AGENT)
    config = tmp_path / f"{mode}.cfg"
    config.write_text(mode)
    return [str(SHORT), "--route-ids", "1,2", "--max-ticks", "120", "-q", "--agent", f"{agent}:KillingAgent",
            "--agent-config", str(config)]


def test_a_killed_job_process_is_retried_and_twice_killed_is_recorded_crashed(tmp_path):
    """A job process killed mid-route (a real SIGKILL of its pid): the job is driven again on a fresh
    process and the reports equal those of one process; killed on both attempts, the route is
    recorded as 'Failed - Simulation crashed' and the run completes."""
    one, once, always = tmp_path / "one", tmp_path / "once", tmp_path / "always"
    assert main([*killing_agent_args(tmp_path, "never"), "--out", str(one), "--workers", "1"]) == 0
    assert main([*killing_agent_args(tmp_path, "once"), "--out", str(once), "--workers", "2"]) == 0
    assert (tmp_path / "once.killed").exists()  # the first attempt was killed
    rows = rows_without_wall_time(one / "routes.csv")
    assert rows_without_wall_time(once / "routes.csv") == rows
    assert (once / "summary.csv").read_text() == (one / "summary.csv").read_text()
    assert main([*killing_agent_args(tmp_path, "always"), "--out", str(always), "--workers", "2"]) == 0
    crashed = rows_without_wall_time(always / "routes.csv")
    assert crashed[0] == rows[0]  # route 1 as ever
    assert crashed[1]["route_id"] == "2" and crashed[1]["status"] == "Failed - Simulation crashed"
    assert float(crashed[1]["route_completion"]) == 0.0
    verify_run(always)
    import json
    doc = json.loads((always / "results.json").read_text())
    (record,) = [r["_ctxdrive"] for r in doc["_checkpoint"]["records"] if r["route_id"] == "RouteScenario_2"]
    assert "job process died" in record["extra"]["error"]


def test_a_local_ray_run_gives_the_reports_of_one_process(tmp_path):
    """--ray (a local Ray with two CPUs): the jobs run as Ray actor tasks and the driver's run folder
    holds the reports of --workers 1."""
    pytest.importorskip("ray")
    args = [str(SHORT), "--route-ids", "1,2", "--max-ticks", "120", "-q"]
    one, ray_run = tmp_path / "one", tmp_path / "ray"
    assert main([*args, "--out", str(one), "--workers", "1"]) == 0
    assert main([*args, "--out", str(ray_run), "--ray", "--workers", "2"]) == 0
    assert rows_without_wall_time(ray_run / "routes.csv") == rows_without_wall_time(one / "routes.csv")
    assert (ray_run / "summary.csv").read_text() == (one / "summary.csv").read_text()


def test_ray_bad_input_exits_2(tmp_path, capsys, monkeypatch):
    """An unreachable cluster, a malformed address, and Ray not installed: one line, exit 2, nothing written."""
    import socket
    with socket.socket() as s:  # a port on this machine that nothing listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    out = tmp_path / "run"
    base = [str(SHORT), "--route-ids", "1", "--out", str(out), "--max-ticks", "10", "-q"]
    if _has_ray():
        assert main([*base, "--ray", f"127.0.0.1:{port}"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and "cannot reach the Ray cluster" in err[0]
        assert main([*base, "--ray", "no-port-here"]) == 2
        assert "expected HOST:PORT" in capsys.readouterr().err
    monkeypatch.setitem(__import__("sys").modules, "ray", None)  # import ray fails as if not installed
    assert main([*base, "--ray"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ['sumo-eval: error: --ray needs Ray: pip install -e ".[ray]"']
    assert not out.exists()


def _has_ray() -> bool:
    import importlib.util
    return importlib.util.find_spec("ray") is not None


CAUTIOUS_AGENT = '''
from ctxdrive_sumo.agents.expert import ExpertAgent


class CautiousAgent(ExpertAgent):
    """The expert at half its throttle."""

    def run_step(self, obs):
        c = super().run_step(obs)
        return type(c)(steer=c.steer, throttle=c.throttle / 2, brake=c.brake)
'''


def test_a_sweep_writes_one_run_per_agent_and_a_comparison(tmp_path):
    """Two agents, two repetitions of one route: a run folder each (the expert's equal to its own
    single run), and comparison.csv with the means and the std over repetitions of DS, RC, IP."""
    import cv2
    import numpy as np

    from ctxdrive_sumo.sweep import COLUMNS
    agent = tmp_path / "cautious.py"
    agent.write_text(CAUTIOUS_AGENT)
    args = [str(SHORT), "--route-ids", "1", "--repetitions", "2", "--max-ticks", "200", "-q", "--workers", "1"]
    sweep = tmp_path / "sweep"
    assert main([*args, "--out", str(sweep), "--agent", "expert", "--agent", f"{agent}:CautiousAgent"]) == 0
    assert sorted(p.name for p in sweep.iterdir()) == ["CautiousAgent", "comparison.csv", "comparison.png",
                                                       "expert"]
    single = tmp_path / "single"
    assert main([*args, "--out", str(single)]) == 0
    assert rows_without_wall_time(sweep / "expert" / "routes.csv") == rows_without_wall_time(single / "routes.csv")
    with (sweep / "comparison.csv").open(newline="") as f:
        table = list(csv.DictReader(f))
    assert [r["label"] for r in table] == ["expert", "CautiousAgent"] and list(table[0]) == list(COLUMNS)
    for row, folder in zip(table, ("expert", "CautiousAgent")):
        runs = rows_without_wall_time(sweep / folder / "routes.csv")
        rc = [float(r["route_completion"]) for r in runs]
        assert float(row["rc_mean"]) == pytest.approx(np.mean(rc), abs=1e-4)
        assert float(row["rc_std"]) == pytest.approx(np.std(rc, ddof=1), abs=1e-4)  # one route: per rep = per run
        assert row["repetitions"] == "2" and row["routes"] == "1"
    assert float(table[1]["rc_mean"]) < float(table[0]["rc_mean"])  # half the throttle: less far in 200 ticks
    image = cv2.imread(str(sweep / "comparison.png"))
    assert image is not None and image.shape[2] == 3


def test_a_sweep_takes_several_agents_or_several_checkpoints(capsys):
    assert main([str(SHORT), "--agent", "expert", "--agent", "policy", "--checkpoint", "a.pt",
                 "--checkpoint", "b.pt"]) == 2
    assert "several --agent or several --checkpoint" in capsys.readouterr().err


def test_progress_draws_one_line_per_running_job():
    """On a terminal, a parallel run's running jobs each hold a line below the finished ones."""
    import io

    from ctxdrive_sumo.cli.progress import ProgressCallback
    from ctxdrive_sumo.hooks import RouteStart, RunInfo
    run = RunInfo(scenario="s", scenario_path=Path("s"), out_dir=Path("o"), agent="a", seed=0,
                  protocol="leaderboard-1.0", route_ids=("1", "2", "3"), repetitions=1)
    routes = [RouteStart(run=run, route_id=r, repetition=0, index=i, plan=None, world=None, timeout_s=0.0)
              for i, r in enumerate(run.route_ids)]
    stream = io.StringIO()
    progress = ProgressCallback(stream=stream, force=True)
    progress.on_run_start(run)
    progress.on_job_progress(routes[0], 10.0, 5.0, 1.0)
    progress.on_job_progress(routes[1], 20.0, 8.0, 1.0)
    assert redraw(stream) == ["[1/3] route 1", "[2/3] route 2"]
    progress.on_route_end(routes[0], _Record())  # finished: its line is printed above the running ones
    assert redraw(stream) == ["[1/3] route 1 Completed", "[2/3] route 2"]
    assert stream.getvalue().endswith("\x1b[J")


def redraw(stream) -> list[str]:
    """The lines of the last redraw (cursor-up to erase-below), as 'index route [status]'."""
    import re
    last = re.split(r"\x1b\[\d+F|\r", stream.getvalue().rsplit("\x1b[J", 2)[-2])[-1]
    lines = [line.replace("\x1b[K", "") for line in last.split("\n") if line]
    return [f"{line.split(' |')[0]}{' ' + line.split('  ')[-1] if 'Completed' in line else ''}" for line in lines]


class _Record:
    status, route_completion_pct, sim_time_s, wall_time_s, extra = "Completed", 100.0, 60.0, 2.0, {}
