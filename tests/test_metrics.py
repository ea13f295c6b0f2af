"""Route metrics (success, efficiency, comfort): paired fixtures on real plans, and one closed-loop brake."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from ctxdrive_sumo.agents.api import Agent
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor import Monitor, protocol_config
from ctxdrive_sumo.monitor.metrics import DEFAULT_METRICS, METRICS, MetricConfig, savgol_derivative
from ctxdrive_sumo.routes import plan_route
from ctxdrive_sumo.runner import EpisodeConfig, run_episode
from ctxdrive_sumo.scenario import load_scenario
from ctxdrive_sumo.sim.snapshot import ActorKind
from tests import nets
from tests.test_monitor_support import DT, actor, drive, ego, make_plan, new_monitor, straight_poses

LANE_Y = -4.8  # the outer eastbound lane of the straight net


@pytest.fixture(scope="module")
def plan(world):
    return make_plan(world, (10, LANE_Y, 0), (290, LANE_Y, 0), rid="m")


def finished(world, plan, poses, actors=(), **kw):
    """(record, monitor) after feeding ``poses`` as consecutive ticks."""
    m = new_monitor(world, plan, **kw)
    drive(m, poses, actors=actors)
    return m.finish(), m


def profile_poses(speeds, x0=10.0, y=LANE_Y):
    """Straight-line poses with the given per-tick speeds (positions integrated, trapezoid)."""
    x, poses = x0, []
    for i, v in enumerate(speeds):
        if i:
            x += 0.5 * (speeds[i - 1] + v) * DT
        poses.append(ego(x, y, 0.0, v))
    return poses


# -- registry -------------------------------------------------------------------------------
def test_registry_defaults_and_bad_names(world, plan):
    assert DEFAULT_METRICS == ("success", "efficiency_pct", "comfort_pct") and set(DEFAULT_METRICS) <= set(METRICS)
    with pytest.raises(UserError, match="unknown metrics 'speedy'"):
        new_monitor(world, plan, metrics=("success", "speedy"))
    with pytest.raises(UserError, match="listed twice"):
        new_monitor(world, plan, metrics=("success", "success"))
    record, _ = finished(world, plan, straight_poses(10.0, 60.0, LANE_Y, 10.0), metrics=())
    assert record.metrics == {}
    with pytest.raises(ValueError):
        MetricConfig(lon_accel_min_mps2=1.0)
    assert MetricConfig().filter_ticks(DT) == 13 and MetricConfig().window_ticks(DT) == 40


# -- success ----------------------------------------------------------------------------------
def test_clean_completed_route_is_a_success(world, plan):
    record, _ = finished(world, plan, straight_poses(10.0, 295.0, LANE_Y, 10.0))
    assert record.status == "Completed" and record.events == () and record.metrics["success"] == 1.0


def test_one_small_infraction_is_no_success_and_leaves_ds_as_it_was(world, plan):
    # near miss: completed, but 2 m of the route driven in the oncoming lane
    poses = (straight_poses(10.0, 150.0, LANE_Y, 10.0) + straight_poses(150.5, 152.0, 1.6, 10.0)
             + straight_poses(152.5, 295.0, LANE_Y, 10.0))
    record, _ = finished(world, plan, poses)
    baseline, _ = finished(world, plan, poses, metrics=())  # the score without any metric
    assert record.status == "Completed" and [e.type.value for e in record.events] == ["outside_route_lanes"]
    assert record.metrics["success"] == 0.0
    assert (record.driving_score, record.route_completion_pct, record.infraction_penalty, record.events) == (
        baseline.driving_score, baseline.route_completion_pct, baseline.infraction_penalty, baseline.events)
    assert 99.0 < record.driving_score < 100.0


def test_failed_route_without_infraction_is_no_success(world, plan):
    record, _ = finished(world, plan, straight_poses(10.0, 200.0, LANE_Y, 10.0))
    assert record.status == "Failed" and record.events == () and record.metrics["success"] == 0.0


# -- efficiency -------------------------------------------------------------------------------
def test_constant_speed_in_empty_traffic_is_fully_comfortable_and_efficiency_undefined(world, plan):
    record, m = finished(world, plan, straight_poses(10.0, 295.0, LANE_Y, 10.0))
    assert math.isnan(record.metrics["efficiency_pct"]) and m.metric("efficiency_pct").checkpoint_values == []
    assert record.metrics["comfort_pct"] == 100.0
    windows = m.metric("comfort_pct").windows()
    assert len(windows) == len(m.metric("comfort_pct")._speed) // 40 and all(w.ok for w in windows)


def traffic_at(dx_m, speed_mps, kind=ActorKind.CAR, dy_m=0.0):
    """A vehicle ``dx_m`` ahead of the ego (10 m/s from x = 10) at every tick, moving at ``speed_mps``."""
    def rows(tick):
        x = 10.0 + 10.0 * DT * tick + dx_m
        return [actor("t1", x, LANE_Y + dy_m, kind=kind, speed=speed_mps)]
    return rows


def test_half_the_traffic_speed_is_200_pct_and_traffic_beyond_the_radius_is_ignored(world, plan):
    poses = straight_poses(10.0, 295.0, LANE_Y, 10.0)
    record, m = finished(world, plan, poses, actors=traffic_at(40.0, 5.0, dy_m=30.0))  # 50 m away
    values = m.metric("efficiency_pct").checkpoint_values
    assert len(values) == 4 and values == pytest.approx([200.0] * 4) and record.metrics["efficiency_pct"] == 200.0
    far, _ = finished(world, plan, poses, actors=traffic_at(40.0, 5.0, dy_m=30.01))  # near miss: 50.01 m
    assert math.isnan(far.metrics["efficiency_pct"])
    walker, _ = finished(world, plan, poses, actors=traffic_at(5.0, 5.0, kind=ActorKind.PEDESTRIAN, dy_m=9.0))
    assert math.isnan(walker.metrics["efficiency_pct"])


def test_checkpoints_without_traffic_or_with_stopped_traffic_are_left_out(world, plan):
    poses = straight_poses(10.0, 295.0, LANE_Y, 10.0)

    def rows(tick):  # moving traffic only over the first ~40 % of the route, stopped cars after 70 %
        x = 10.0 + 10.0 * DT * tick
        if x < 120.0:
            return [actor("a", x + 20.0, LANE_Y, speed=20.0)]
        return [actor("b", x + 20.0, LANE_Y, speed=0.0)] if x > 210.0 else []
    record, m = finished(world, plan, poses, actors=rows)
    assert m.metric("efficiency_pct").checkpoint_values == pytest.approx([50.0, 50.0])
    assert record.metrics["efficiency_pct"] == pytest.approx(50.0)


def test_the_open_checkpoint_counts_only_above_95_pct(world, plan):
    poses = straight_poses(10.0, 280.0, LANE_Y, 10.0)  # ends near 96 % (not completed)
    record, m = finished(world, plan, poses, actors=traffic_at(20.0, 20.0))
    assert record.status == "Failed" and 95.0 < record.route_completion_pct < 99.0
    assert len(m.metric("efficiency_pct").checkpoint_values) == 3 and record.metrics["efficiency_pct"] == 50.0
    short, m2 = finished(world, plan, straight_poses(10.0, 250.0, LANE_Y, 10.0), actors=traffic_at(20.0, 20.0))
    assert short.route_completion_pct < 95.0 and len(m2.metric("efficiency_pct").checkpoint_values) == 3


# -- comfort ---------------------------------------------------------------------------------
def test_savgol_derivative_is_exact_on_quadratics_up_to_the_edges():
    t = np.arange(60) * DT
    y = 3.0 * t ** 2 - 2.0 * t + 1.0
    assert savgol_derivative(y, 13, 2, DT) == pytest.approx(6.0 * t - 2.0, abs=1e-9)


def decel_profile(decel_mps2, v0=20.0):
    """Cruise, ramp the deceleration in over 1.5 s, hold it, ramp it out, cruise again (per-tick speeds)."""
    ramp, speeds, v, a = decel_mps2 / 1.5, [], v0, 0.0
    for tick in range(400):
        t = tick * DT
        if 2.0 <= t < 3.5:
            a = -ramp * (t - 2.0)
        elif 3.5 <= t < 5.5:
            a = -decel_mps2
        elif 5.5 <= t < 7.0:
            a = -decel_mps2 + ramp * (t - 5.5)
        else:
            a = 0.0
        speeds.append(v)
        v += a * DT
    return speeds


def test_braking_at_4_3_breaks_the_longitudinal_bound_and_3_9_does_not(world, plan):
    hard, m = finished(world, plan, profile_poses(decel_profile(4.3)))
    soft, m2 = finished(world, plan, profile_poses(decel_profile(3.9)))
    assert soft.metrics["comfort_pct"] == 100.0
    broken = [(w.first_tick, w.broken) for w in m.metric("comfort_pct").windows() if not w.ok]
    # the hold (3.5-5.5 s, ticks 70-110) and the filter's reach into the ramps lie in windows 40-79 and 80-119
    assert broken == [(40, ("lon_accel",)), (80, ("lon_accel",))]
    assert hard.metrics["comfort_pct"] == pytest.approx(100.0 * 8 / 10)


def test_yaw_rate_bound_on_a_circle_through_the_yaw_wrap(world, plan):
    def circle(radius_m, speed_mps=3.0, ticks=300):
        w = speed_mps / radius_m
        c = (12.0, LANE_Y + radius_m)  # near the route start: the deviation test stays quiet
        return [ego(c[0] + radius_m * math.sin(w * i * DT), c[1] - radius_m * math.cos(w * i * DT),
                    math.remainder(w * i * DT, 2 * math.pi), speed_mps) for i in range(ticks)]
    tight, m = finished(world, plan, circle(3.0))  # 1.0 rad/s, 3 m/s^2 lateral
    wide, m2 = finished(world, plan, circle(3.3))  # 0.91 rad/s
    assert tight.metrics["comfort_pct"] == 0.0
    assert {b for w in m.metric("comfort_pct").windows() for b in w.broken} == {"yaw_rate"}
    assert wide.metrics["comfort_pct"] == 100.0  # the yaw crosses +-pi twice in 10 s: unwrapped
    sig = m2.metric("comfort_pct").signals()
    assert sig.yaw_rate_radps == pytest.approx(3.0 / 3.3, abs=1e-6)
    assert sig.lat_accel_mps2 == pytest.approx(9.0 / 3.3, abs=1e-5)


def test_a_drive_shorter_than_the_filter_has_undefined_comfort(world, plan):
    record, _ = finished(world, plan, straight_poses(10.0, 15.0, LANE_Y, 10.0))  # 11 ticks
    assert math.isnan(record.metrics["comfort_pct"])


# -- closed loop: a scripted agent brakes at full force ------------------------------------
class RampThenBrake(Agent):
    """Throttle ramped 0 -> 0.4 over 2 s, held, then full brake from tick ``brake_tick``."""

    brake_tick = 208

    def run_step(self, obs):
        if obs.tick >= self.brake_tick:
            return Control(brake=1.0)
        return Control(throttle=min(0.4, 0.2 * obs.time_s))


class Speeds(Callback):
    def __init__(self):
        self.speeds, self.accels = [], []

    def on_step(self, step) -> None:
        self.speeds.append(step.snapshot.ego.speed_mps)
        self.accels.append(step.snapshot.ego.accel_mps2)


def test_full_brake_in_closed_loop_breaks_the_bound_in_its_window_only(tmp_path: Path, straight_net, world):
    cfg = nets.write_scenario(tmp_path, "brake", straight_net, {"b": [(10, LANE_Y, 0), (290, LANE_Y, 0)]})
    scenario = load_scenario(cfg)
    plan = plan_route(world, scenario.read_routes()[0])
    monitor = Monitor(world, plan, protocol_config("leaderboard-1.0"), scenario.step_length_s)
    run = RunInfo(scenario.name, scenario.cfg_path, tmp_path, "brake", 0, "leaderboard-1.0", ("b",), 1)
    route = RouteStart(run, "b", 0, 0, plan, world, monitor.timeout_s)
    speeds = Speeds()
    outcome = run_episode(scenario, world, route, RampThenBrake(), monitor, None, (speeds,),
                          EpisodeConfig(max_ticks=320), 0)
    v, a = np.array(speeds.speeds), np.array(speeds.accels)
    stop = int(np.argmax((np.arange(len(v)) > RampThenBrake.brake_tick) & (v == 0.0)))
    assert v[RampThenBrake.brake_tick] > 8.0 and stop < 234  # the filter's reach stays inside 200-239
    assert a[RampThenBrake.brake_tick + 5:stop - 2] == pytest.approx(-8.0 - 0.15 - 0.012 * v[
        RampThenBrake.brake_tick + 4:stop - 3] ** 2, abs=0.05)  # the dynamics' full brake: ~-9 m/s^2
    comfort = monitor.metric("comfort_pct")
    windows = comfort.windows()
    assert [w.first_tick for w in windows if not w.ok] == [200]
    assert "lon_accel" in windows[5].broken
    sig = comfort.signals()
    mid = (RampThenBrake.brake_tick + stop) // 2
    assert sig.lon_accel_mps2[mid] == pytest.approx(a[mid], abs=0.3)
    assert outcome.record.metrics["comfort_pct"] == pytest.approx(100.0 * (len(windows) - 1) / len(windows))
    assert math.isnan(outcome.record.metrics["efficiency_pct"]) and outcome.record.metrics["success"] == 0.0
