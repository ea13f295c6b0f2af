"""Scoring arithmetic against hand-computed values (LB1 statistics_manager semantics)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from ctxdrive_sumo.monitor import EventType, RouteRecord, protocol_config, summarise
from ctxdrive_sumo.monitor.events import Event, penalty_factor
from ctxdrive_sumo.monitor.metrics import BootstrapConfig, stratified_bootstrap_ci
from ctxdrive_sumo.monitor.scoring import driving_score, infraction_penalty, summary_rows

LB = protocol_config("leaderboard-1.0")


def ev(t: EventType, pct: float = 0.0, cfg=LB) -> Event:
    return Event(type=t, tick=1, sim_time_s=0.05, penalty=penalty_factor(cfg, t, pct), x_m=0.0, y_m=0.0, value=pct)


def rec(rid: str, rc: float, events=(), length_m: float = 1000.0, rep: int = 0, status="Failed") -> RouteRecord:
    ip = infraction_penalty(events)
    off_pct = next((e.value for e in events if e.type == EventType.OUTSIDE_ROUTE_LANES), 0.0)
    return RouteRecord(route_id=rid, status=status, route_completion_pct=rc, infraction_penalty=ip,
                       driving_score=driving_score(rc, ip), events=tuple(events), protocol="leaderboard-1.0",
                       route_length_m=length_m, dense_route_length_m=length_m * 1.05, timeout_s=845.0,
                       sim_time_s=100.0, ticks=2000, outside_lanes_pct=off_pct,
                       outside_lanes_m=off_pct / 100.0 * rc / 100.0 * length_m, repetition=rep)


def test_every_penalty_once_hand_computed():
    events = [ev(EventType.COLLISION_PEDESTRIAN), ev(EventType.COLLISION_VEHICLE), ev(EventType.COLLISION_VEHICLE),
              ev(EventType.COLLISION_LAYOUT), ev(EventType.RED_LIGHT), ev(EventType.STOP_SIGN),
              ev(EventType.OUTSIDE_ROUTE_LANES, 25.0), ev(EventType.ROUTE_TIMEOUT)]
    ip = infraction_penalty(events)
    assert ip == pytest.approx(0.5 * 0.6 * 0.6 * 0.65 * 0.7 * 0.8 * 0.75)  # = 0.04914
    assert ip == pytest.approx(0.04914, abs=1e-12)
    assert driving_score(80.0, ip) == pytest.approx(3.9312, abs=1e-9)
    assert infraction_penalty([]) == 1.0


def test_longest6_stop_factor_is_one_others_unchanged():
    l6 = protocol_config("longest6")
    assert penalty_factor(l6, EventType.STOP_SIGN) == 1.0
    assert [penalty_factor(l6, t) for t in (EventType.COLLISION_PEDESTRIAN, EventType.COLLISION_VEHICLE,
                                            EventType.COLLISION_LAYOUT, EventType.RED_LIGHT)] == [0.5, 0.6, 0.65, 0.7]
    assert penalty_factor(l6, EventType.ROUTE_DEVIATION) == 1.0


def test_global_means_std_and_per_km_rates():
    records = [
        rec("1", 100.0, [], status="Completed"),  # DS 100
        rec("2", 50.0, [ev(EventType.COLLISION_VEHICLE), ev(EventType.COLLISION_VEHICLE)]),  # DS 18, 0.5 km
        rec("3", 40.0, [ev(EventType.RED_LIGHT), ev(EventType.OUTSIDE_ROUTE_LANES, 10.0)], length_m=2000.0),
    ]
    ds3 = 40.0 * 0.7 * 0.9  # 25.2
    s = summarise(records)
    assert s.driving_score[0] == pytest.approx((100.0 + 18.0 + ds3) / 3)
    mean = (100.0 + 18.0 + ds3) / 3
    std = math.sqrt(((100 - mean) ** 2 + (18 - mean) ** 2 + (ds3 - mean) ** 2) / 2)  # sample std (n - 1)
    assert s.driving_score[1] == pytest.approx(std)
    assert s.route_completion == pytest.approx(((100 + 50 + 40) / 3, s.route_completion[1]))
    assert s.infraction_penalty[0] == pytest.approx((1.0 + 0.36 + 0.63) / 3)
    assert s.driven_km == pytest.approx(1.0 + 0.5 + 0.8)  # RC/100 x key-point length
    assert s.rates_per_km[EventType.COLLISION_VEHICLE] == pytest.approx(2 / 2.3)
    assert s.rates_per_km[EventType.RED_LIGHT] == pytest.approx(1 / 2.3)
    assert s.rates_per_km[EventType.OUTSIDE_ROUTE_LANES] == pytest.approx(1 / 2.3)
    assert s.outside_lanes_km == pytest.approx(0.08) and s.outside_lanes_pct == pytest.approx(100 * 0.08 / 2.3)


def test_missing_entries_count_as_zero_and_one_entry_has_nan_std():
    records = [rec("1", 100.0, [], status="Completed"), rec("2", 50.0, [])]
    s = summarise(records, total_entries=4)
    assert s.driving_score[0] == pytest.approx(150.0 / 4) and s.infraction_penalty[0] == pytest.approx(2.0 / 4)
    one = summarise(records[:1])
    assert one.driving_score == (100.0, one.driving_score[1]) and math.isnan(one.driving_score[1])
    with pytest.raises(ValueError):
        summarise(records, total_entries=1)


def test_zero_km_driven_uses_lb2_floor():
    s = summarise([rec("1", 0.0, [ev(EventType.COLLISION_PEDESTRIAN)])])
    assert s.driven_km == 0.0 and s.rates_per_km[EventType.COLLISION_PEDESTRIAN] == pytest.approx(1000.0)


def test_summary_rows_have_units_and_one_metric_each():
    rows = summary_rows(summarise([rec("1", 100.0, [], status="Completed")]))
    names = [r[0] for r in rows]
    assert len(names) == len(set(names))
    assert {"driving_score_mean", "driving_score_std", "collisions_vehicle_per_km", "driven_km",
            "outside_route_lanes_pct"} <= set(names)
    assert all(isinstance(unit, str) and unit for _, unit, _ in rows)


def test_record_rejects_bad_values():
    with pytest.raises(ValueError):
        rec("1", 101.0)
    with pytest.raises(ValueError):
        RouteRecord(route_id="1", status="Crashed", route_completion_pct=0.0, infraction_penalty=1.0,
                    driving_score=0.0, events=(), protocol="leaderboard-1.0", route_length_m=1.0,
                    dense_route_length_m=1.0, timeout_s=5.0, sim_time_s=0.0, ticks=0)


# -- success rate, efficiency / comfort means, bootstrap intervals --------------------------
def metric_rec(rid, rc, rep, status="Completed", events=(), eff=float("nan"), comfort=100.0):
    r = rec(rid, rc, events, rep=rep, status=status)
    success = 1.0 if status == "Completed" and not events else 0.0
    return dataclasses.replace(r, metrics={"success": success, "efficiency_pct": eff, "comfort_pct": comfort})


def test_identical_repetitions_give_a_zero_width_interval():
    records = [metric_rec(rid, rc, rep, status="Completed" if rc == 100.0 else "Failed")
               for rep in range(3) for rid, rc in (("1", 100.0), ("2", 50.0), ("3", 20.0))]
    s = summarise(records)
    assert s.success_rate_pct == pytest.approx(100.0 / 3) and s.success_count == 3
    for name, (lo, hi) in s.ci95.items():
        mean = {"driving_score": s.driving_score[0], "route_completion": s.route_completion[0],
                "infraction_penalty": s.infraction_penalty[0], "success_rate": s.success_rate_pct}[name]
        assert lo == hi == pytest.approx(mean, abs=1e-12)


def test_two_repetitions_0_and_100_span_the_whole_range_and_the_draw_is_fixed():
    # means of a resample are 0, 50, 100 with probabilities 1/4, 1/2, 1/4: percentiles 2.5 / 97.5 -> 0 / 100
    records = [metric_rec("1", 0.0, 0, status="Failed"), metric_rec("1", 100.0, 1)]
    s = summarise(records)
    assert s.ci95["driving_score"] == (0.0, 100.0) and s.ci95["success_rate"] == (0.0, 100.0)
    assert summarise(records).ci95 == s.ci95
    values = np.array([[0.0], [100.0]])
    lo_hi = stratified_bootstrap_ci(values, ["a", "a"], BootstrapConfig(resamples=5000, seed=3))
    assert lo_hi.tolist() == [[0.0, 100.0]]


def test_interval_is_unavailable_with_one_repetition_or_missing_entries():
    one_rep = [metric_rec(rid, 100.0, 0) for rid in "123"]
    s = summarise(one_rep)
    assert s.ci95 is None
    rows = {name: value for name, _, value in summary_rows(s)}
    assert rows["driving_score_ci95_low"] == "n/a" and rows["success_rate_ci95_high"] == "n/a"
    assert rows["driving_score_mean"] == 100.0 and rows["success_rate"] == 100.0
    assert rows["efficiency_mean"] == "n/a" and rows["efficiency_entries"] == 0.0  # no traffic anywhere
    two_reps = [metric_rec("1", 100.0, 0), metric_rec("1", 90.0, 1, status="Failed")]
    assert summarise(two_reps).ci95 is not None and summarise(two_reps, total_entries=3).ci95 is None


def test_efficiency_and_comfort_means_skip_undefined_entries():
    records = [metric_rec("1", 100.0, 0, eff=120.0, comfort=90.0), metric_rec("2", 100.0, 0, eff=float("nan")),
               metric_rec("3", 100.0, 0, eff=80.0, comfort=float("nan"))]
    s = summarise(records, total_entries=4)
    assert s.efficiency_pct == (100.0, 2) and s.comfort_pct == (95.0, 2)
    assert s.success_rate_pct == 75.0  # the missing entry is not a success
