"""The privileged expert in closed loop on real nets, judged by the real monitor."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from ctxdrive_sumo.agents.expert import ExpertAgent, ExpertConfig
from ctxdrive_sumo.hooks import Callback, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_routes
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.world.map import load_world
from tests import nets

EAST = {"east": [(-120, -4.8, 0), (120, -4.8, 0)]}  # straight through C on the right lane of W-E


class Trace(Callback):
    """Keeps the ego's pose and speed at every tick."""

    def __init__(self):
        self.xy, self.speed, self.t = [], [], []

    def on_step(self, step):
        self.xy.append(step.snapshot.ego.xy)
        self.speed.append(step.snapshot.ego.speed_mps)
        self.t.append(step.snapshot.time_s)


def drive(cfg: Path, protocol: str = "leaderboard-1.0"):
    scenario = load_scenario(cfg)
    world = load_world(scenario.net_path, scenario.additional_files)
    plans = [plan_route(world, s) for s in scenario.read_routes()]
    run = RunInfo(scenario.name, cfg, cfg.parent, "expert", 0, protocol, tuple(p.route_id for p in plans), 1)
    trace = Trace()
    records = run_routes(run, scenario, world, plans, ExpertAgent(),
                         lambda w, p: Monitor(w, p, protocol_config(protocol), 0.05), None, [trace],
                         EpisodeConfig())
    return records, trace, world


def tls_program(net: Path, phases: list[tuple[float, str]]) -> str:
    """A static program for junction C with every link in the same state per phase."""
    import xml.etree.ElementTree as ET
    n = len(next(ET.parse(net).getroot().iter("tlLogic")).find("phase").get("state"))
    body = "\n".join(f'    <phase duration="{d}" state="{ch * n}"/>' for d, ch in phases)
    return f'<tlLogic id="C" type="static" programID="test" offset="0">\n{body}\n</tlLogic>'


def test_stops_at_red_then_goes_on_green(cross_net, tmp_path):
    add = tls_program(cross_net, [(30, "r"), (3, "y"), (90, "G")])
    records, trace, world = drive(nets.write_scenario(tmp_path, "red", cross_net, EAST, additional=add))
    rec = records[0]
    assert rec.status == "Completed" and rec.events == ()
    xy, speed, t = np.array(trace.xy), np.array(trace.speed), np.array(trace.t)
    stop_x = world.stop_line("WC_1")[0, 0]
    front = xy[:, 0] + 4.9 / 2
    waiting = (t > 5) & (t < 30) & (speed < 0.01)
    assert waiting.sum() * 0.05 > 2.0  # stood still at the red light
    assert np.all(front[t < 30] < stop_x)  # never past the line on red
    assert stop_x - front[waiting].max() < 4.0  # and close to it, as a human would
    assert np.ptp(xy[waiting, 0]) < 0.05  # no creeping while waiting
    assert front[t > 40].max() > stop_x + 50  # went on after green


def test_waits_behind_a_stopped_car(lane_net, tmp_path):
    blocker = """<vType id="car" vClass="passenger" length="4.5"/>
<vehicle id="parked" type="car" depart="0" departPos="150" departLane="1">
  <route edges="WE"/><stop lane="WE_1" endPos="150" duration="25"/>
</vehicle>"""
    route = {"0": [(40, -1.6, 0), (400, -1.6, 0)]}
    records, trace, _ = drive(nets.write_scenario(tmp_path, "block", lane_net, route, blocker))
    rec = records[0]
    assert rec.status == "Completed"
    assert not [e for e in rec.events if e.type.name.startswith("COLLISION")]
    xy, speed = np.array(trace.xy), np.array(trace.speed)
    stopped = speed < 0.05
    stopped[:20] = False
    gap = 150 - 4.5 - (xy[stopped, 0] + 4.9 / 2)  # parked rear (front at 150) to ego front
    assert stopped.sum() > 100 and 1.0 < gap.min() < 6.0


def test_full_stop_at_stop_sign(stop_net, tmp_path):
    records, trace, world = drive(nets.write_scenario(tmp_path, "stop", stop_net, EAST))
    rec = records[0]
    assert rec.status == "Completed" and rec.events == ()
    xy, speed = np.array(trace.xy), np.array(trace.speed)
    stop_x = world.stop_line("WC_1")[0, 0]
    near = (xy[:, 0] + 4.9 / 2 > stop_x - 5) & (xy[:, 0] + 4.9 / 2 < stop_x)
    assert speed[near].min() < 0.1


TRAFFIC = """<vType id="car" vClass="passenger"/>
<flow id="ns" type="car" begin="0" end="400" period="7"
      departLane="best" departSpeed="max"><route edges="NC CS"/></flow>
<flow id="sn" type="car" begin="3" end="400" period="9"
      departLane="best" departSpeed="max"><route edges="SC CN"/></flow>
<flow id="ew" type="car" begin="0" end="400" period="6"
      departLane="best" departSpeed="max"><route edges="EC CW"/></flow>
<flow id="lead" type="car" begin="0" end="400" period="11"
      departLane="best" departSpeed="max"><route edges="WC CE"/></flow>
<personFlow id="walk_n" begin="0" end="400" period="9"><walk edges="WC CN"/></personFlow>
<personFlow id="walk_s" begin="2" end="400" period="13"><walk edges="EC CS"/></personFlow>"""


@pytest.mark.parametrize("junction", ["traffic_light", "priority"])
def test_completes_routes_in_traffic_without_infractions(junction, tmp_path):
    net = nets.build_cross(tmp_path, junction_type=junction, name=f"x_{junction}")
    routes = {"east": EAST["east"],
              "left": [(-120, -4.8, 0), (-40, -4.8, 0), (4.8, 40, 0), (4.8, 120, 0)],
              "minor": [(1.6, -120, 0), (1.6, -30, 0), (-40, 4.8, 0), (-120, 4.8, 0)]}
    records, _, _ = drive(nets.write_scenario(tmp_path, f"traffic_{junction}", net, routes, TRAFFIC))
    for rec in records:
        assert rec.status == "Completed", (rec.route_id, rec.status, rec.events)
        assert rec.events == (), (rec.route_id, [e.message for e in rec.events])


class Closest(Callback):
    """The closest the ego's centre came to one actor's centre (m)."""

    def __init__(self, actor: str):
        self.actor, self.gap = actor, float("inf")

    def on_step(self, step):
        a = step.snapshot.actors
        if self.actor in a.ids:
            self.gap = min(self.gap, float(np.hypot(*(a.xy[a.ids.index(self.actor)] - step.snapshot.ego.xy))))


def test_a_car_turning_across_the_ego_is_forecast_along_its_turn(cross_net, tmp_path):
    """An oncoming car turns left across the ego's way without yielding (SUMO's junction model
    ignoring its foes); both have green. Forecast on its circle, it holds the ego back sooner than
    the straight forecast of its heading does (``max_forecast_turn_rad=0``)."""
    rude = """<vType id="car" vClass="passenger" length="4.5" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50"/>
<vehicle id="turner" type="car" depart="7" departLane="best" departSpeed="max"><route edges="EC CS"/></vehicle>"""
    cfg = nets.write_scenario(tmp_path, "turn", cross_net, EAST, rude,
                              additional=tls_program(cross_net, [(300, "G")]))
    scenario = load_scenario(cfg)
    world = load_world(scenario.net_path, scenario.additional_files)
    plans = [plan_route(world, s) for s in scenario.read_routes()]
    run = RunInfo(scenario.name, cfg, cfg.parent, "expert", 0, "leaderboard-1.0", ("east",), 1)
    gaps = {}
    for cap in (0.0, ExpertConfig().max_forecast_turn_rad):
        closest = Closest("turner")
        rec = run_routes(run, scenario, world, plans, ExpertAgent(ExpertConfig(max_forecast_turn_rad=cap)),
                         lambda w, p: Monitor(w, p, protocol_config("leaderboard-1.0"), 0.05), None, [closest],
                         EpisodeConfig())[0]
        assert rec.status == "Completed" and rec.events == ()
        gaps[cap] = closest.gap
    assert gaps[ExpertConfig().max_forecast_turn_rad] > gaps[0.0] + 1.0  # 6.4 m against 4.9 m
