"""End-to-end runs of sumo-eval: bad agents on the real town05, crash isolation, resume, determinism."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from ctxdrive_sumo.cli.evaluate import main
from ctxdrive_sumo.report import read_routes_csv, verify_run
from tests import nets

REPO = Path(__file__).resolve().parents[1]
TOWN05_SHORT = REPO / "scenarios" / "town05_short.sumocfg"

BAD_AGENTS = '''
from ctxdrive_sumo.agents import Agent, Control
from ctxdrive_sumo.agents.expert import ExpertAgent


class Parked(Agent):
    """Never moves."""
    def run_step(self, obs):
        return Control(brake=1.0)


class Floored(Agent):
    """Full throttle, wheel straight."""
    def run_step(self, obs):
        return Control(throttle=1.0)


class RedLightRunner(ExpertAgent):
    """The expert with its traffic-light rule switched off."""
    def _light_and_stop_speed(self, snap, s_front, v):
        return float("inf")


class RejectsFirstRoute(ExpertAgent):
    """Raises in set_route on its first route only."""
    seen = 0
    def set_route(self, route):
        RejectsFirstRoute.seen += 1
        if RejectsFirstRoute.seen == 1:
            raise ValueError("no map for this town")
        super().set_route(route)


class CrashesLater(ExpertAgent):
    """Drives well, then raises on tick 200 of its first route only."""
    routes = 0
    def set_route(self, route):
        CrashesLater.routes += 1
        super().set_route(route)
    def run_step(self, obs):
        if obs.tick == 200 and CrashesLater.routes == 1:
            raise RuntimeError("boom")
        return super().run_step(obs)
'''


@pytest.fixture(scope="module")
def agents(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("agents") / "bad_agents.py"
    path.write_text(textwrap.dedent(BAD_AGENTS))
    return path


def evaluate(cfg: Path, out: Path, *args) -> list[dict]:
    """sumo-eval in this process (the agents here count routes in class attributes)."""
    assert main([str(cfg), "--out", str(out), "-q", "--workers", "1", *map(str, args)]) == 0
    verify_run(out)  # DS and the global means recompute from routes.csv to 1e-6
    return read_routes_csv(out / "routes.csv")


def all_red(cfg: Path, folder: Path) -> Path:
    """A copy of ``cfg`` whose traffic lights stay red: a red-light runner must be caught at each one."""
    import xml.etree.ElementTree as ET
    net = REPO / "scenarios" / "town05.net.xml"
    lights = []
    for tl in ET.parse(net).getroot().iter("tlLogic"):
        n = len(tl.find("phase").get("state"))
        lights.append(f'<tlLogic id="{tl.get("id")}" type="static" programID="allred" offset="0">'
                      f'<phase duration="1000" state="{"r" * n}"/></tlLogic>')
    add = folder / "allred.add.xml"
    add.write_text("<additional>\n" + "\n".join(lights) + "\n</additional>\n")
    text = cfg.read_text()
    for name in ("town05.net.xml", "town05.vehicles.rou.xml", "town05.persons.rou.xml", "town05.obstacles.add.xml"):
        path = REPO / "scenarios" / name
        text = text.replace(f'"{name}', f'"{path}').replace(f",{name}", f",{path}")
    text = text.replace('town05.obstacles.add.xml"/>', f'town05.obstacles.add.xml,{add}"/>')
    out = folder / "town05_allred.sumocfg"
    out.write_text(text)
    (folder / "town05_allred.routes.xml").write_text(cfg.with_name("town05_short.routes.xml").read_text())
    return out


@pytest.mark.skipif(not TOWN05_SHORT.exists(), reason="scenario assets not built")
class TestBadAgentsOnTown05:
    def test_parked_agent_gets_blocked(self, agents, tmp_path):
        # route 0 is 448 m long: its timeout (0.8 s/m) comes after the 180 s blocked limit
        (row,) = evaluate(TOWN05_SHORT, tmp_path / "run", "--agent", f"{agents}:Parked", "--route-ids", "0")
        assert row["status"] == "Failed - Agent got blocked"
        assert row["route_completion"] < 2.0 and row["agent_blocked"] == 1
        assert 180.0 <= row["sim_time_s"] < 181.0

    def test_floored_agent_crashes_or_leaves_the_road(self, agents, tmp_path):
        (row,) = evaluate(TOWN05_SHORT, tmp_path / "run", "--agent", f"{agents}:Floored", "--route-ids", "0")
        assert row["status"] in ("Failed - Agent deviated from the route", "Failed - Agent got blocked",
                                 "Failed - Agent timed out")
        hit = row["collisions_layout"] + row["collisions_vehicle"] + row["collisions_pedestrian"]
        assert hit >= 1 or row["outside_route_lanes_pct"] > 0
        assert row["driving_score"] < row["route_completion"] or row["route_completion"] == 0

    def test_red_light_runner_is_caught_once_per_light(self, agents, tmp_path):
        cfg = all_red(TOWN05_SHORT, tmp_path)
        rows = evaluate(cfg, tmp_path / "run", "--agent", f"{agents}:RedLightRunner", "--route-ids", "1,3")
        from ctxdrive_sumo.scenario import load_scenario
        from ctxdrive_sumo.routes import plan_route
        from ctxdrive_sumo.world.map import load_world
        scenario = load_scenario(cfg)
        world = load_world(scenario.net_path)
        for row, spec in zip(rows, [s for s in scenario.read_routes() if s.route_id in ("1", "3")]):
            lights = {link.tls_id + "@" + world.lanes[link.from_lane].edge_id
                      for link in plan_route(world, spec).links if link.tls_id}
            assert row["status"] == "Completed"
            assert row["red_light"] == len(lights) >= 1
            assert abs(row["infraction_penalty"] - 0.7 ** row["red_light"]) < 1e-9


def test_agent_crash_ends_only_that_route(agents, cross_net, tmp_path):
    routes = {"a": [(-120, -4.8, 0), (120, -4.8, 0)], "b": [(-120, -1.6, 0), (120, -1.6, 0)]}
    cfg = nets.write_scenario(tmp_path, "crash", cross_net, routes)
    rows = evaluate(cfg, tmp_path / "run", "--agent", f"{agents}:CrashesLater")
    assert [r["status"] for r in rows] == ["Failed - Agent crashed", "Completed"]
    assert 0 < rows[0]["route_completion"] < 100 and rows[0]["driving_score"] == rows[0]["route_completion"]


def test_agent_raising_in_set_route_fails_only_that_route(agents, cross_net, tmp_path):
    routes = {"a": [(-120, -4.8, 0), (120, -4.8, 0)], "b": [(-120, -1.6, 0), (120, -1.6, 0)]}
    cfg = nets.write_scenario(tmp_path, "setroute", cross_net, routes)
    rows = evaluate(cfg, tmp_path / "run", "--agent", f"{agents}:RejectsFirstRoute")
    assert [r["status"] for r in rows] == ["Failed - Agent crashed", "Completed"]
    assert rows[0]["route_completion"] == 0.0


TRAFFIC = """<vType id="car" vClass="passenger" sigma="0.5"/>
<flow id="ns" type="car" begin="0" end="300" period="5"
      departLane="best" departSpeed="max"><route edges="NC CS"/></flow>
<flow id="ew" type="car" begin="0" end="300" probability="0.15"
      departLane="best" departSpeed="max"><route edges="EC CW"/></flow>
<personFlow id="walk" begin="0" end="300" period="10"><walk edges="WC CN"/></personFlow>"""

ROUTES = {"1": [(-120, -4.8, 0), (120, -4.8, 0)],
          "2": [(-120, -4.8, 0), (-40, -4.8, 0), (4.8, 40, 0), (4.8, 120, 0)]}


def comparable(rows: list[dict]) -> list[dict]:
    return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in rows]


def test_same_command_twice_gives_identical_results(cross_net, tmp_path):
    cfg = nets.write_scenario(tmp_path, "det", cross_net, ROUTES, TRAFFIC)
    a = evaluate(cfg, tmp_path / "a", "--repetitions", "2")
    b = evaluate(cfg, tmp_path / "b", "--repetitions", "2")
    assert comparable(a) == comparable(b)
    assert (tmp_path / "a" / "infractions.csv").read_text() == (tmp_path / "b" / "infractions.csv").read_text()
    assert [r["seed"] for r in a] == [0, 0, 1, 1]  # repetition r runs with seed S + r


def test_killed_run_resumes_to_the_same_report(cross_net, tmp_path):
    cfg = nets.write_scenario(tmp_path, "res", cross_net, ROUTES, TRAFFIC)
    whole = evaluate(cfg, tmp_path / "whole")
    out = tmp_path / "killed"
    cmd = [sys.executable, "-c", "import sys; from ctxdrive_sumo.cli.evaluate import main; sys.exit(main())",
           str(cfg), "--out", str(out), "-q"]
    proc = subprocess.Popen(cmd, env={**os.environ, "PYTHONPATH": str(REPO)}, start_new_session=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        csv = out / "routes.csv"
        if csv.exists() and len(csv.read_text().splitlines()) >= 2:  # header + the first route
            os.killpg(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.02)
    proc.wait()
    first = read_routes_csv(out / "routes.csv")
    assert len(first) == 1, "the run must be killed after its first route"
    resumed = evaluate(cfg, out, "--resume")
    assert comparable(resumed) == comparable(whole)


WALL = """<poly id="wall" type="wall" color="gray" fill="1" layer="5"
      shape="150,-4 151,-4 151,1 150,1 150,-4"><param key="z" value="0"/><param key="height" value="2"/></poly>"""


def test_ego_is_stopped_by_a_wall_not_driven_through(agents, lane_net, tmp_path):
    cfg = nets.write_scenario(tmp_path, "wall", lane_net, {"0": [(40, -1.6, 0), (400, -1.6, 0)]}, additional=WALL)
    (row,) = evaluate(cfg, tmp_path / "run", "--agent", f"{agents}:Floored")
    assert row["collisions_layout"] == 1  # it hit the wall once and stayed there
    assert row["status"] == "Failed - Agent got blocked"
    assert row["route_completion"] < (150 - 40) / 360 * 100


@pytest.mark.skipif(shutil.which("xvfb-run") is None or not TOWN05_SHORT.exists(),
                    reason="needs xvfb-run (a virtual display) for sumo-gui")
def test_gui_run_through_traci_gives_the_same_result(tmp_path):
    """--gui drives sumo-gui through traci; the scores equal the libsumo run's."""
    cmd = ["xvfb-run", "-a", sys.executable, "-c",
           "import sys; from ctxdrive_sumo.cli.evaluate import main; sys.exit(main())",
           str(TOWN05_SHORT), "--route-ids", "1", "--gui", "-q", "--out", str(tmp_path / "gui")]
    subprocess.run(cmd, check=True, timeout=300, capture_output=True, env={**os.environ, "PYTHONPATH": str(REPO)})
    plain = evaluate(TOWN05_SHORT, tmp_path / "plain", "--route-ids", "1")
    assert comparable(read_routes_csv(tmp_path / "gui" / "routes.csv")) == comparable(plain)


def test_simulation_crash_ends_only_that_route(cross_net, tmp_path):
    """A libsumo error (here: a vehicle SUMO cannot insert) is recorded per route; the run goes on."""
    bad = """<vType id="car" vClass="passenger"/>
<vehicle id="bad" type="car" depart="2" departLane="0"><route edges="WC CE"/></vehicle>"""  # lane 0 is a sidewalk
    cfg = nets.write_scenario(tmp_path, "simcrash", cross_net, ROUTES, bad)
    rows = evaluate(cfg, tmp_path / "run")
    assert [r["status"] for r in rows] == ["Failed - Simulation crashed"] * 2
    assert all(0 < r["route_completion"] < 100 for r in rows)  # scored as reached
