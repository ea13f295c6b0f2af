"""Leaderboard 1.0 scoring: per-route scores, statuses, and the global summary.

Per route (LB1 ``compute_route_statistics``): IP = product of the factor of every
event (penalty^count per type, times (1 - pct/100) for the outside-lanes event),
DS = max(RC x IP, 0) with RC in % (so DS is 0-100).

Global (LB1 ``compute_global_statistics``): the mean of each score over all
planned route x repetition entries (an entry with no record counts as 0), the
sample standard deviation (NaN for one entry); per-km rates are total events /
total km driven, km driven = sum of RC/100 x key-point route length (the TF22
result parser's and LB2's definition, with LB2's 0.001 km floor; LB1 itself sums
per-route rates, see README-notes).

Beside them (Bench2Drive's metrics, ``monitor/metrics``): the success rate over the
planned entries (a missing entry is not a success), the mean efficiency and comfort over
the entries where each is defined, and 95 % intervals of the DS, RC, IP and success-rate
means from a percentile bootstrap over repetitions within routes
(:func:`~ctxdrive_sumo.monitor.metrics.stratified_bootstrap_ci`), given only when every
planned entry has a record and every route at least two repetitions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from ctxdrive_sumo.monitor.events import FAILURES, LB1_KEYS, Event, EventType
from ctxdrive_sumo.monitor.metrics.bootstrap import BootstrapConfig, stratified_bootstrap_ci
from ctxdrive_sumo.monitor.metrics.success import route_success
from ctxdrive_sumo.monitor.record import COMPLETED, FAILED, RouteRecord, check_status

#: LB2's floor on the km driven when dividing by it.
MIN_DRIVEN_KM = 0.001
#: The means that get a bootstrap interval: Summary.ci95 keys, with their units.
CI_COLUMNS = (("driving_score", "score 0-100"), ("route_completion", "% of route"),
              ("infraction_penalty", "factor 0-1"), ("success_rate", "% of entries"))
#: What summary.csv writes for a value that is unavailable (an interval with one repetition).
UNAVAILABLE = "n/a"


def infraction_penalty(events: Iterable[Event]) -> float:
    """IP: the product of every event's factor (1.0 with no events)."""
    return float(math.prod(e.penalty for e in events))


def driving_score(route_completion_pct: float, penalty: float) -> float:
    """DS = max(RC x IP, 0): RC in %, so DS is 0-100."""
    return max(route_completion_pct * penalty, 0.0)


def route_status(completed: bool, events: Sequence[Event], status_override: str | None = None) -> str:
    """The LB1 status: 'Completed' wins; else the failure of the last terminating event in
    precedence order (timeout < deviation < blocked), else the override's reason, else plain 'Failed'."""
    if completed:
        return COMPLETED
    failure = ""
    if status_override is not None:
        if check_status(status_override) == COMPLETED:
            raise ValueError("status_override cannot be 'Completed'")
        failure = status_override[len(FAILED) + 3:]  # "Failed - <reason>" -> "<reason>"; "Failed" -> ""
    present = {e.type for e in events}
    for event_type, text in FAILURES:
        if event_type in present:
            failure = text
    return FAILED + (" - " + failure if failure else "")


@dataclass(frozen=True)
class Summary:
    """Global scores of a run.

    Attributes:
        total_entries: planned route x repetition entries; records: how many have a record.
        driving_score / route_completion / infraction_penalty: (mean, sample std) over the entries.
        driven_km: total km driven.  counts: events per type.  rates_per_km: events per km driven.
        outside_lanes_km: total off-lane km; outside_lanes_pct: 100 x off-lane km / km driven.
        success_count / success_rate_pct: successful entries, and their % of the planned entries.
        efficiency_pct / comfort_pct: (mean, entries where defined); mean NaN when none is.
        ci95: :data:`CI_COLUMNS` name -> (low, high) of its mean; None when unavailable.
        bootstrap: the resampling that made ``ci95``.
    """

    protocol: str
    total_entries: int
    records: int
    driving_score: tuple[float, float]
    route_completion: tuple[float, float]
    infraction_penalty: tuple[float, float]
    driven_km: float
    counts: dict[EventType, int]
    rates_per_km: dict[EventType, float]
    outside_lanes_km: float
    outside_lanes_pct: float
    success_count: int = 0
    success_rate_pct: float = float("nan")
    efficiency_pct: tuple[float, int] = (float("nan"), 0)
    comfort_pct: tuple[float, int] = (float("nan"), 0)
    ci95: dict[str, tuple[float, float]] | None = None
    bootstrap: BootstrapConfig = BootstrapConfig()


def record_success(r: RouteRecord) -> float:
    """The record's success, from its status and events where it has no ``success`` metric."""
    value = r.metrics.get("success")
    return route_success(r.status, r.events) if value is None or math.isnan(value) else value


def defined_mean(values) -> tuple[float, int]:
    """(mean of the finite values, how many there are); the mean is NaN when there are none."""
    finite = [v for v in values if math.isfinite(v)]
    return (math.fsum(finite) / len(finite), len(finite)) if finite else (float("nan"), 0)


def confidence_intervals(records: Sequence[RouteRecord], total: int,
                         config: BootstrapConfig = BootstrapConfig()) -> dict[str, tuple[float, float]] | None:
    """95 % bootstrap intervals of the DS, RC, IP and success-rate means (see module docstring)."""
    if len(records) != total or not records:
        return None
    values = np.array([(r.driving_score, r.route_completion_pct, r.infraction_penalty, 100.0 * record_success(r))
                       for r in records], dtype=np.float64)
    ci = stratified_bootstrap_ci(values, [r.route_id for r in records], config)
    if ci is None:
        return None
    return {name: (float(lo), float(hi)) for (name, _), (lo, hi) in zip(CI_COLUMNS, ci)}


def _mean_std(values: np.ndarray) -> tuple[float, float]:
    if len(values) == 0:
        return float("nan"), float("nan")
    std = float(np.std(values, ddof=1)) if len(values) > 1 else float("nan")
    return float(np.mean(values)), std


def summarise(records: Sequence[RouteRecord], total_entries: int | None = None, protocol: str = "") -> Summary:
    """The global summary of ``records`` over ``total_entries`` planned entries (default: len(records))."""
    total = len(records) if total_entries is None else int(total_entries)
    if total < len(records):
        raise ValueError(f"{len(records)} records but only {total} planned entries")
    missing = np.zeros(total - len(records))

    def col(name: str) -> np.ndarray:
        return np.concatenate([np.array([getattr(r, name) for r in records], dtype=np.float64), missing])

    driven_km = float(sum(r.driven_km for r in records))
    counts = {t: sum(r.counts[t] for r in records) for t in LB1_KEYS}
    km = max(driven_km, MIN_DRIVEN_KM)
    off_km = float(sum(r.outside_lanes_m for r in records)) / 1000.0
    successes = int(sum(record_success(r) for r in records))
    return Summary(
        protocol=protocol or (records[0].protocol if records else ""), total_entries=total, records=len(records),
        driving_score=_mean_std(col("driving_score")), route_completion=_mean_std(col("route_completion_pct")),
        infraction_penalty=_mean_std(col("infraction_penalty")), driven_km=driven_km, counts=counts,
        rates_per_km={t: counts[t] / km for t in LB1_KEYS}, outside_lanes_km=off_km,
        outside_lanes_pct=100.0 * off_km / km, success_count=successes,
        success_rate_pct=100.0 * successes / total if total else float("nan"),
        efficiency_pct=defined_mean(r.metrics.get("efficiency_pct", float("nan")) for r in records),
        comfort_pct=defined_mean(r.metrics.get("comfort_pct", float("nan")) for r in records),
        ci95=confidence_intervals(records, total),
    )


def summary_rows(s: Summary) -> list[tuple[str, str, float | str]]:
    """(name, unit, value) rows of summary.csv, one metric each; the rows after the Leaderboard ones
    write an unavailable value as :data:`UNAVAILABLE`."""
    rows = [("entries_planned", "count", float(s.total_entries)), ("entries_recorded", "count", float(s.records))]
    for name, unit, (mean, std) in (("driving_score", "score 0-100", s.driving_score),
                                    ("route_completion", "% of route", s.route_completion),
                                    ("infraction_penalty", "factor 0-1", s.infraction_penalty)):
        rows += [(f"{name}_mean", unit, mean), (f"{name}_std", unit, std)]
    rows.append(("driven_km", "km", s.driven_km))
    for t in LB1_KEYS:
        rows.append((f"{t.value}_count", "count", float(s.counts[t])))
        rows.append((f"{t.value}_per_km", "1/km", s.rates_per_km[t]))
    rows += [("outside_route_lanes_km", "km", s.outside_lanes_km),
             ("outside_route_lanes_pct", "% of km driven", s.outside_lanes_pct)]
    return rows + [(n, u, v if math.isfinite(v) else UNAVAILABLE) for n, u, v in metric_rows(s)]


def metric_rows(s: Summary) -> list[tuple[str, str, float]]:
    """summary.csv's rows of the success, efficiency and comfort aggregates and the intervals (NaN: n/a)."""
    rows = [("success_count", "count", float(s.success_count)), ("success_rate", "% of entries", s.success_rate_pct),
            ("efficiency_mean", "% of traffic speed", s.efficiency_pct[0]),
            ("efficiency_entries", "count", float(s.efficiency_pct[1])),
            ("comfort_mean", "% of windows", s.comfort_pct[0]), ("comfort_entries", "count", float(s.comfort_pct[1]))]
    for name, unit in CI_COLUMNS:
        lo, hi = s.ci95[name] if s.ci95 else (float("nan"), float("nan"))
        rows += [(f"{name}_ci95_low", unit, lo), (f"{name}_ci95_high", unit, hi)]
    rows += [("ci95_resamples", "count", float(s.bootstrap.resamples)), ("ci95_seed", "seed", float(s.bootstrap.seed))]
    return rows
