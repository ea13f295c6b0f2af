"""The ego bicycle model's limits and the TransFuser PID law in closed loop on it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.control.pid import PIDController, PIDGains, WaypointController
from ctxdrive_sumo.frames import world_to_ego
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState, EgoVehicleSpec, step_bicycle

DT = 0.05
SPEC = EgoVehicleSpec()


def drive(control: Control, seconds: float, state=None, spec=SPEC):
    state = state or EgoDynamicsState(0.0, 0.0, 0.0)
    for _ in range(int(round(seconds / DT))):
        state = step_bicycle(state, control, spec, DT)
    return state


def test_control_rejects_out_of_range_and_nan():
    with pytest.raises(ValueError):
        Control(steer=1.5)
    with pytest.raises(ValueError):
        Control(throttle=float("nan"))
    assert Control.clipped(2.0, -1.0, float("nan")) == Control(1.0, 0.0, 0.0)


def test_full_throttle_acceleration_and_top_speed():
    s = drive(Control(throttle=1.0), 1.0)
    assert 3.0 < s.speed_mps < SPEC.max_accel_mps2  # minus rolling and drag
    top = math.sqrt((SPEC.max_accel_mps2 - SPEC.rolling_mps2) / SPEC.drag_per_m)
    assert drive(Control(throttle=1.0), 60.0).speed_mps == pytest.approx(top, rel=0.02)


def test_full_brake_stops_within_kinematic_distance_and_never_reverses():
    moving = EgoDynamicsState(0.0, 0.0, 0.0, speed_mps=10.0)
    s = drive(Control(brake=1.0), 3.0, moving)
    assert s.speed_mps == 0.0
    assert s.x < 10.0 ** 2 / (2 * SPEC.max_brake_mps2) + 0.5
    assert drive(Control(brake=1.0), 2.0, s).x == s.x  # stays put


def test_backwards_only_in_reverse_gear():
    assert drive(Control(brake=1.0), 2.0).x == 0.0  # braking at rest never rolls back
    s = drive(Control(throttle=1.0, reverse=True), 3.0)
    assert s.speed_mps == pytest.approx(-SPEC.max_reverse_mps) and s.x < 0
    slowing = drive(Control(throttle=0.5), 0.5, s)
    assert -SPEC.max_reverse_mps < slowing.speed_mps < 0  # forward gear first brakes the reversing car
    assert drive(Control(throttle=0.5), 3.0, s).speed_mps > 0


def test_steer_right_turns_clockwise_with_limited_radius():
    start = EgoDynamicsState(0.0, 0.0, 0.0, speed_mps=3.0)
    hold = Control(steer=1.0, throttle=0.0)
    s = step_bicycle(start, hold, SPEC, DT)
    assert s.steer_rad == pytest.approx(-SPEC.max_steer_rad)
    assert s.yaw < 0  # clockwise = right
    beta = math.atan(0.5 * math.tan(SPEC.max_steer_rad))
    radius = 0.5 * SPEC.wheelbase_m / math.sin(beta)
    yaw_rate = (s.yaw - start.yaw) / DT
    assert -yaw_rate == pytest.approx(2.9 / radius, rel=0.05)  # v averaged over the step


def test_pid_window_mean_and_derivative():
    pid = PIDController(PIDGains(kp=1.0, ki=1.0, kd=1.0, window=4))
    assert pid.step(2.0) == pytest.approx(2.0 + 0.5 + 2.0)
    assert pid.step(2.0) == pytest.approx(2.0 + 1.0 + 0.0)


def reference_path():
    """30 m straight east, a 90-degree left arc of radius 15 m, then 40 m north: (N, 2) every 0.1 m."""
    straight = np.stack([np.arange(0, 30, 0.1), np.zeros(300)], -1)
    a = np.linspace(0, math.pi / 2, 236)
    arc = np.stack([30 + 15 * np.sin(a), 15 - 15 * np.cos(a)], -1)
    north = np.stack([np.full(400, 45.0), 15 + np.arange(0.1, 40.1, 0.1)], -1)
    return np.concatenate([straight, arc, north])


def waypoints(path, s_path, state, speed_ref):
    """Four waypoints 0.5 s apart at speed_ref ahead of the closest path point, ego frame."""
    i = int(np.argmin(np.hypot(*(path - [state.x, state.y]).T)))
    s0 = s_path[i]
    pts = [path[min(len(path) - 1, int(np.searchsorted(s_path, s0 + speed_ref * 0.5 * k)))] for k in (1, 2, 3, 4)]
    return world_to_ego(np.array(pts), (state.x, state.y), state.yaw)


def test_pid_tracks_straight_and_90_degree_turn_in_closed_loop():
    path = reference_path()
    s_path = np.concatenate([[0], np.cumsum(np.hypot(*np.diff(path, axis=0).T))])
    ctl = WaypointController()
    state = EgoDynamicsState(0.0, 0.0, 0.0)
    speed_ref = 5.0
    lateral, speeds = [], []
    for tick in range(int(40 / DT)):
        wp = waypoints(path, s_path, state, speed_ref)
        state = step_bicycle(state, ctl.step(wp, state.speed_mps), SPEC, DT)
        lateral.append(np.min(np.hypot(*(path - [state.x, state.y]).T)))
        if 8.0 < tick * DT < 12.0:  # on the straight, after the speed settled
            speeds.append(state.speed_mps)
        if state.y > 50:
            break
    # tolerances: within 0.5 m/s of the reference speed (brake_ratio 1.1 lets it run 10 % over)
    assert abs(np.mean(speeds) - speed_ref) < 0.5 and np.max(speeds) < speed_ref * 1.1 + 0.3
    assert max(lateral) < 0.8  # the 15 m arc is cut by well under a lane's half width
    assert state.y > 50 and abs(state.yaw - math.pi / 2) < math.radians(5)


def arc_path(radius_m: float):
    """20 m east, a 90-degree left arc, 30 m north: fine (0.05 m) and ~1 m samples with arc lengths."""
    straight = np.stack([np.arange(-20, 0, 0.05), np.zeros(400)], -1)
    th = np.arange(0, math.pi / 2, 0.05 / radius_m)
    arc = np.stack([radius_m * np.sin(th), radius_m - radius_m * np.cos(th)], -1)
    north = np.stack([np.full(600, radius_m), np.arange(radius_m, radius_m + 30, 0.05)], -1)
    fine = np.concatenate([straight, arc, north])
    s = np.concatenate([[0], np.cumsum(np.hypot(*np.diff(fine, axis=0).T))])
    idx = np.searchsorted(s, np.arange(0, s[-1], 1.0))
    return fine, fine[idx], s[idx]


@pytest.mark.parametrize("radius_m, speed_mps, tolerance_m", [(8.0, 3.0, 0.25), (15.0, 5.0, 0.2), (40.0, 10.0, 0.2)])
def test_pure_pursuit_holds_the_ego_on_a_turn(radius_m, speed_mps, tolerance_m):
    from dataclasses import replace
    from ctxdrive_sumo.control.lateral import PathTracker
    fine, xy, s = arc_path(radius_m)
    tracker = PathTracker(xy, s, SPEC)
    state = EgoDynamicsState(-20.0, 0.4, 0.0, speed_mps=speed_mps)  # starts 0.4 m off the path
    worst = 0.0
    for tick in range(int(60 / DT)):
        tracker.locate((state.x, state.y))
        steer = tracker.steer((state.x, state.y), state.yaw, speed_mps)
        state = replace(step_bicycle(state, Control(steer=steer), SPEC, DT), speed_mps=speed_mps)
        if tick * DT > 2.0:  # after the initial offset is taken out
            worst = max(worst, float(np.min(np.hypot(*(fine - [state.x, state.y]).T))))
        if state.y > radius_m + 25:
            break
    assert state.y > radius_m + 25 and worst < tolerance_m
