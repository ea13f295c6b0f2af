"""The stuck detector's timing and its BEV safety box (the closed-loop case: test_policy_train)."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("torch")

from ctxdrive_sumo.sensors.classes import BevClass  # noqa: E402
from ctxdrive_sumo.sensors.config import BevConfig  # noqa: E402
from ctxdrive_policy.unblock import Unblocker, UnblockConfig, bev_clear_ahead  # noqa: E402

BEV = BevConfig(width_px=64, height_px=64, m_per_px=0.5, ego_u_px=32.0, ego_v_px=44.0)  # the tiny rig


def bev_with(cls: BevClass, x_m: float, y_m: float) -> np.ndarray:
    """A road map with one 2 x 2 m blob of ``cls`` centred at ego (x forward, y left)."""
    bev = np.full((64, 64), BevClass.ROAD, dtype=np.uint8)
    v, u = round(BEV.ego_v_px - x_m / BEV.m_per_px), round(BEV.ego_u_px - y_m / BEV.m_per_px)
    bev[v - 2:v + 2, u - 2:u + 2] = cls
    return bev


@pytest.mark.parametrize("cls, x_m, y_m, clear", [
    (BevClass.CAR, 5.0, 0.0, False),  # a car 5 m ahead
    (BevClass.PEDESTRIAN, 7.0, 1.0, False),
    (BevClass.RED_LIGHT, 3.0, 0.0, False),  # the stop strip of a red light
    (BevClass.GREEN_LIGHT, 3.0, 0.0, True),
    (BevClass.CAR, -5.0, 0.0, True),  # behind
    (BevClass.CAR, 5.0, 4.0, True),  # in the lane to the left
    (BevClass.CAR, 12.0, 0.0, True),  # beyond the box
])
def test_safety_box_sees_what_is_ahead_in_the_ego_lane(cls, x_m, y_m, clear):
    assert bev_clear_ahead(bev_with(cls, x_m, y_m), BEV, UnblockConfig()) is clear


def run(unblocker: Unblocker, speeds, clear=None) -> list:
    return [unblocker.step(s, clear if not callable(clear) else clear(i)) for i, s in enumerate(speeds)]


def test_creeps_after_the_standstill_time_for_the_creep_time():
    u = Unblocker(UnblockConfig(stuck_s=1.0, creep_s=0.5, creep_speed_mps=1.5))  # 20 ticks, then 10
    out = run(u, [0.0] * 40)
    assert out[:19] == [None] * 19 and out[19:29] == [1.5] * 10 and out[29:] == [None] * 11
    assert u.creeps == 1
    u.reset()
    moving = run(u, [0.0] * 15 + [0.5] + [0.0] * 19)  # a move restarts the count
    assert moving == [None] * 35 and u.creeps == 0


def test_waits_while_blocked_and_stops_a_creep_when_something_appears():
    u = Unblocker(UnblockConfig(stuck_s=1.0, creep_s=0.5))
    assert run(u, [0.0] * 40, clear=False) == [None] * 40  # a car ahead: never creeps
    assert u.step(0.0, True) == 1.5  # the way clears: creep at once
    assert u.step(0.0, False) is None and u.step(0.0, True) is None  # a walker steps in: the creep ends
    assert Unblocker(UnblockConfig(stuck_s=0.0)).step(0.0, True) is None  # off
