"""Run reports: routes.csv, infractions.csv, summary.csv and a Leaderboard 1.0 results.json; resume.

:class:`ReportWriter` is a :class:`~ctxdrive_sumo.hooks.Callback`.  After every route
it rewrites all four files from its in-memory records, each atomically (a temp file in
the same folder, then ``os.replace``), results.json last: a run killed at any moment
leaves complete files that describe every finished route, and loses at most the route
in progress.  Records are keyed by (route_id, repetition), so a route run again
replaces its record instead of adding a second one.

The runner's side of resume::

    state = load_resume(out_dir, planned)          # planned: [(route_id, repetition), ...]
    writer = ReportWriter(out_dir, prior_records=state.records, sensors=sensor_names)
    run_routes(..., callbacks=[writer, ...], done=state.done)

Without resume, pass no prior records: the files are then started afresh (as LB1
truncates its checkpoint).  :func:`verify_run` is the acceptance check: it recomputes
every DS, every success and the global means and intervals from routes.csv alone.

A run folder written before the success / efficiency / comfort columns existed still
resumes: its records get their success from the saved status and events, and their routes
are run again for efficiency and comfort (``ResumeState.stale``), the old record staying in
the files until the new one replaces it.
"""

from __future__ import annotations

import csv
import io
import json
import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import Callback, RouteStart, RunInfo
from ctxdrive_sumo.monitor.config import protocol_config
from ctxdrive_sumo.monitor.events import LB1_KEYS, EventType
from ctxdrive_sumo.monitor.metrics import DEFAULT_METRICS, route_success
from ctxdrive_sumo.monitor.record import RouteRecord
from ctxdrive_sumo.paths import atomic_write_text
from ctxdrive_sumo.monitor.scoring import (
    CI_COLUMNS, UNAVAILABLE, Summary, defined_mean, summarise, summary_rows,
)

ROUTES_CSV, INFRACTIONS_CSV, SUMMARY_CSV, RESULTS_JSON = "routes.csv", "infractions.csv", "summary.csv", "results.json"

#: routes.csv count columns -> event type.
COUNT_COLUMNS = {
    "collisions_pedestrian": EventType.COLLISION_PEDESTRIAN, "collisions_vehicle": EventType.COLLISION_VEHICLE,
    "collisions_layout": EventType.COLLISION_LAYOUT, "red_light": EventType.RED_LIGHT,
    "stop_sign": EventType.STOP_SIGN, "route_deviation": EventType.ROUTE_DEVIATION,
    "agent_blocked": EventType.AGENT_BLOCKED, "route_timeout": EventType.ROUTE_TIMEOUT,
}
ROUTES_COLUMNS = (
    "route_id", "repetition", "scenario", "town", "status", "driving_score", "route_completion",
    "infraction_penalty", "collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light",
    "stop_sign", "outside_route_lanes_pct", "route_deviation", "agent_blocked", "route_timeout", "route_length_m",
    "driven_km", "sim_time_s", "wall_time_s", "seed", "agent",
    # beyond the list: what recompute and readers need
    "index", "protocol", "outside_route_lanes_m", "dense_route_length_m", "timeout_s",
    # the route metrics (monitor/metrics): success 0/1, efficiency_pct, comfort_pct (nan: undefined)
    *DEFAULT_METRICS,
)
INFRACTIONS_COLUMNS = ("route_id", "repetition", "sim_time_s", "type", "penalty", "other_actor_id",
                       "other_actor_type", "x", "y", "message")
SUMMARY_COLUMNS = ("name", "unit", "value")

#: results.json ``labels`` (LB1 ``save_global_record``), in order.
LB1_LABELS = ("Avg. driving score", "Avg. route completion", "Avg. infraction penalty", "Collisions with pedestrians",
              "Collisions with vehicles", "Collisions with layout", "Red lights infractions",
              "Stop sign infractions", "Off-road infractions", "Route deviations", "Route timeouts", "Agent blocked")
#: The order of results.json ``values`` 4-12 (LB1 keys).
LB1_VALUE_KEYS = ("collisions_pedestrian", "collisions_vehicle", "collisions_layout", "red_light", "stop_infraction",
                  "outside_route_lanes", "route_dev", "route_timeout", "vehicle_blocked")


def _csv_text(header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in rows:
        w.writerow(["" if v is None else repr(v) if isinstance(v, float) else v for v in row])
    return buf.getvalue()


def _read_csv(path: Path) -> list[dict[str, str]]:
    try:
        with open(path, newline="", encoding="utf-8") as f:
            return list(csv.DictReader(f))
    except OSError as exc:
        raise UserError(f"{path}: cannot read: {exc.strerror or exc}") from None


# -- rows -------------------------------------------------------------------------------------
def route_row(r: RouteRecord) -> list[Any]:
    counts = r.counts
    values = {
        "route_id": r.route_id, "repetition": r.repetition, "scenario": r.scenario, "town": r.town,
        "status": r.status, "driving_score": r.driving_score, "route_completion": r.route_completion_pct,
        "infraction_penalty": r.infraction_penalty, "outside_route_lanes_pct": r.outside_lanes_pct,
        "route_length_m": r.route_length_m, "driven_km": r.driven_km, "sim_time_s": r.sim_time_s,
        "wall_time_s": r.wall_time_s, "seed": r.seed, "agent": r.agent, "index": r.index, "protocol": r.protocol,
        "outside_route_lanes_m": r.outside_lanes_m, "dense_route_length_m": r.dense_route_length_m,
        "timeout_s": r.timeout_s,
        **{col: counts[t] for col, t in COUNT_COLUMNS.items()},
        **{name: r.metrics.get(name, float("nan")) for name in DEFAULT_METRICS},
    }
    if math.isfinite(values["success"]):
        values["success"] = int(values["success"])
    return [values[c] for c in ROUTES_COLUMNS]


def infraction_rows(r: RouteRecord) -> list[list[Any]]:
    return [[r.route_id, r.repetition, round(e.sim_time_s, 6), e.type.value, e.penalty, e.other_actor_id,
             e.other_actor_type, e.x_m, e.y_m, e.message] for e in r.events]


def read_routes_csv(path: Path) -> list[dict[str, Any]]:
    """routes.csv back as typed dicts (numbers as float/int, empty cells as None)."""
    ints = {"repetition", "index", *COUNT_COLUMNS}
    texts = {"route_id", "scenario", "town", "status", "agent", "protocol"}
    out = []
    for row in _read_csv(path):
        typed: dict[str, Any] = {}
        for k, v in row.items():
            if k in texts:
                typed[k] = v
            elif v == "":
                typed[k] = None
            else:
                typed[k] = int(v) if k in ints or k == "seed" else float(v)
        out.append(typed)
    return out


# -- results.json (LB1 checkpoint layout) -----------------------------------------------------
def _json_safe(value):
    """NaN / inf -> None, recursively, so the file is strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def lb1_record(r: RouteRecord) -> dict[str, Any]:
    """One LB1 route record; ``_ctxdrive`` carries the full record for resume (LB parsers ignore it)."""
    infractions = {k.value: [] for k in LB1_KEYS}
    for e in r.events:
        infractions[e.type.value].append(e.message)
    return {
        "route_id": f"RouteScenario_{r.route_id}", "index": r.index, "repetition": r.repetition,
        "status": r.status, "infractions": infractions,
        "scores": {"score_route": r.route_completion_pct, "score_penalty": r.infraction_penalty,
                   "score_composed": r.driving_score},
        "meta": {"duration_system": r.wall_time_s, "duration_game": r.sim_time_s,
                 "route_length": r.route_length_m},
        "metrics": {name: r.metrics.get(name) for name in DEFAULT_METRICS},
        "_ctxdrive": r.to_dict(),
    }


def lb1_global_record(s: Summary, records: Sequence[RouteRecord]) -> dict[str, Any]:
    """LB1 ``global_record``; infraction values are events per km driven (see monitor/scoring.py)."""
    def std(v: float):
        return "NaN" if s.total_entries == 1 else v
    failed = [(f"RouteScenario_{r.route_id}", r.index, r.status) for r in records if r.status != "Completed"]
    return {
        "index": -1, "route_id": -1, "status": "Failed" if failed or s.records < s.total_entries else "Completed",
        "infractions": {t.value: s.rates_per_km[t] for t in LB1_KEYS},
        "scores": {"score_route": s.route_completion[0], "score_penalty": s.infraction_penalty[0],
                   "score_composed": s.driving_score[0]},
        "scores_std_dev": {"score_route": std(s.route_completion[1]), "score_penalty": std(s.infraction_penalty[1]),
                           "score_composed": std(s.driving_score[1])},
        "meta": {"exceptions": failed, "driven_km": s.driven_km, "protocol": s.protocol},
        "metrics": {"success_rate": s.success_rate_pct, "efficiency_mean": s.efficiency_pct[0],
                    "comfort_mean": s.comfort_pct[0],
                    "ci95": {name: (list(s.ci95[name]) if s.ci95 else UNAVAILABLE) for name, _ in CI_COLUMNS},
                    "ci95_method": {"bootstrap": "percentile, repetitions resampled within each route",
                                    "resamples": s.bootstrap.resamples, "seed": s.bootstrap.seed}},
    }


def results_document(records: Sequence[RouteRecord], total: int, sensors: Sequence[str], finished: bool,
                     run_meta: dict[str, Any]) -> dict[str, Any]:
    s = summarise(records, total, run_meta.get("protocol", ""))
    glob = lb1_global_record(s, records)
    values = [glob["scores"]["score_composed"], glob["scores"]["score_route"], glob["scores"]["score_penalty"]]
    values += [glob["infractions"][k] for k in LB1_VALUE_KEYS]
    entry_status, eligible = "Started", False
    if finished:
        entry_status, eligible = "Finished", True
        if len(records) != total:
            entry_status, eligible = "Finished with missing data", False
        elif any("Agent" in r.status for r in records):  # LB1: timed out / blocked / deviated count too
            entry_status = "Finished with agent errors"
    return _json_safe({
        "_checkpoint": {"progress": [len(records), total], "records": [lb1_record(r) for r in records],
                        "global_record": glob},
        "values": [f"{v:.3f}" if isinstance(v, float) and math.isfinite(v) else "NaN" for v in values],
        "labels": list(LB1_LABELS), "entry_status": entry_status, "eligible": eligible, "sensors": list(sensors),
        "_ctxdrive": run_meta,
    })


# -- the callback -------------------------------------------------------------------------------
class ReportWriter(Callback):
    """Writes the four report files into ``out_dir`` as routes end (see module docstring).

    Args:
        out_dir: the run folder (created if missing).
        prior_records: records of a resumed run (:func:`load_resume`); kept unless re-run.
        sensors: sensor descriptions for results.json ``sensors``.
    """

    def __init__(self, out_dir: str | Path, prior_records: Sequence[RouteRecord] = (), sensors: Sequence[str] = ()):
        self.out_dir = Path(out_dir)
        self.sensors = tuple(sensors)
        self._records: dict[tuple[str, int], RouteRecord] = {r.key: r for r in prior_records}
        self._planned: list[tuple[str, int]] = []
        self._meta: dict[str, Any] = {}

    @property
    def records(self) -> list[RouteRecord]:
        """The records, in planned order (then any not planned, by index)."""
        order = {k: i for i, k in enumerate(self._planned)}
        return sorted(self._records.values(), key=lambda r: (order.get(r.key, len(order)), r.index))

    def on_run_start(self, run: RunInfo) -> None:
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self._planned = [(rid, rep) for rep in range(run.repetitions) for rid in run.route_ids]
        self._records = {k: r for k, r in self._records.items() if k in set(self._planned)}
        self._meta = {"scenario": run.scenario, "agent": run.agent, "seed": run.seed, "protocol": run.protocol,
                      "route_ids": list(run.route_ids), "repetitions": run.repetitions}
        self._write(finished=False)

    def on_route_end(self, route: RouteStart, record: RouteRecord) -> None:
        if (record.route_id, record.repetition, record.index) != (route.route_id, route.repetition, route.index):
            record = replace(record, route_id=route.route_id, repetition=route.repetition, index=route.index)
        previous = self._records.get(record.key)
        self._records[record.key] = record
        try:
            self._write(finished=False)
        except BaseException:  # keep memory and files consistent with each other
            if previous is None:
                del self._records[record.key]
            else:
                self._records[record.key] = previous
            raise

    def on_run_end(self, run: RunInfo, records: Sequence[Any]) -> None:
        self._write(finished=True)

    def _write(self, finished: bool) -> None:
        recs = self.records
        total = max(len(self._planned), len(recs))
        summary = summarise(recs, total, self._meta.get("protocol", ""))
        doc = results_document(recs, total, self.sensors, finished, self._meta)
        # every text is built before any file is touched: a failure changes nothing on disk
        texts = (
            (ROUTES_CSV, _csv_text(ROUTES_COLUMNS, (route_row(r) for r in recs))),
            (INFRACTIONS_CSV, _csv_text(INFRACTIONS_COLUMNS, (row for r in recs for row in infraction_rows(r)))),
            (SUMMARY_CSV, _csv_text(SUMMARY_COLUMNS, summary_rows(summary))),
            (RESULTS_JSON, json.dumps(doc, indent=2, allow_nan=False) + "\n"),  # last: resume reads it
        )
        for name, text in texts:
            atomic_write_text(self.out_dir / name, text)


# -- resume -------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ResumeState:
    """What a resumed run finds: records of finished planned entries, and what is left to run.

    ``stale`` are the entries whose saved record predates the efficiency / comfort metrics:
    they are in ``records`` (success filled in from status and events, so the files keep them
    until they are replaced) and in ``todo``, not in ``done``, so their routes run again.
    """

    records: tuple[RouteRecord, ...]
    done: frozenset[tuple[str, int]]
    todo: tuple[tuple[str, int], ...]
    ignored: tuple[tuple[str, int], ...]  # saved records that are not in the plan
    stale: tuple[tuple[str, int], ...] = ()


def load_resume(run_dir: str | Path, planned: Sequence[tuple[str, int]], protocol: str | None = None) -> ResumeState:
    """Reload the finished routes of ``run_dir``/results.json.

    A missing file means nothing is done.  A file that cannot be read or parsed, or
    that was scored under another protocol, is a :class:`UserError` naming the file.
    """
    path = Path(run_dir) / RESULTS_JSON
    planned = [(str(r), int(k)) for r, k in planned]
    if not path.exists():
        return ResumeState((), frozenset(), tuple(planned), ())
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
        raw = doc["_checkpoint"]["records"]
        records = [RouteRecord.from_dict(item["_ctxdrive"]) for item in raw]
    except (OSError, ValueError, KeyError, TypeError, AttributeError) as exc:
        problem = f"{type(exc).__name__}: {exc}".splitlines()[0]
        raise UserError(f"{path}: cannot resume from this file ({problem})") from None
    if protocol is not None:
        other = sorted({r.protocol for r in records} - {protocol})
        if other:
            raise UserError(f"{path}: records were scored under {', '.join(other)}, not {protocol}")
    by_key = {r.key: _with_success(r) for r in records}
    planned_set = set(planned)
    kept = tuple(by_key[k] for k in planned if k in by_key)
    stale = tuple(r.key for r in kept if not set(DEFAULT_METRICS) <= set(r.metrics))
    return ResumeState(records=kept, done=frozenset(r.key for r in kept) - set(stale),
                       todo=tuple(k for k in planned if k not in by_key or k in stale),
                       ignored=tuple(k for k in by_key if k not in planned_set), stale=stale)


def _with_success(r: RouteRecord) -> RouteRecord:
    """A record saved without the ``success`` metric gets it from its status and events (exact)."""
    if "success" in r.metrics:
        return r
    return replace(r, metrics={**r.metrics, "success": route_success(r.status, r.events)})


# -- independent recomputation (the acceptance check) --------------------------------------
@dataclass(frozen=True)
class Recomputed:
    """DS and IP of every routes.csv row, recomputed from RC, the counts and the penalties; global means."""

    infraction_penalty: tuple[float, ...]
    driving_score: tuple[float, ...]
    means: dict[str, float]
    rates_per_km: dict[str, float]
    success: tuple[float, ...] | None = None  # None: routes.csv predates the metric columns
    metrics: dict[str, float] | None = None  # summary.csv's success / efficiency / comfort / interval rows


def recompute(run_dir: str | Path) -> Recomputed:
    """Recompute every route's IP and DS and the global means from routes.csv alone.

    IP = 0.5^ped x 0.6^veh x 0.65^layout x 0.7^red x stop^stops x (1 - pct/100), with the
    penalties of the row's protocol; DS = RC x IP.  Means are over the planned entries
    (from results.json ``progress``; missing entries count 0).  The CSV is read with
    pandas, a path independent of the writer's own reader.
    """
    import pandas as pd

    run_dir = Path(run_dir)
    df = pd.read_csv(run_dir / ROUTES_CSV)
    configs = {name: protocol_config(name) for name in df["protocol"].unique()} if len(df) else {}
    factor = {col: df["protocol"].map({n: getattr(c, attr) for n, c in configs.items()}).astype(float)
              for col, attr in (("collisions_pedestrian", "penalty_pedestrian"),
                                ("collisions_vehicle", "penalty_vehicle"), ("collisions_layout", "penalty_layout"),
                                ("red_light", "penalty_red_light"), ("stop_sign", "penalty_stop"))}
    ip = (1.0 - df["outside_route_lanes_pct"] / 100.0).astype(float)
    for col, f in factor.items():
        ip = ip * f ** df[col]
    ds = (df["route_completion"] * ip).clip(lower=0.0)
    total = len(df)
    results = run_dir / RESULTS_JSON
    if results.exists():
        total = int(json.loads(results.read_text(encoding="utf-8"))["_checkpoint"]["progress"][1])
    n = max(total, 1)
    km = max(float((df["route_completion"] / 100.0 * df["route_length_m"] / 1000.0).sum()), 0.001)
    success, metrics = _recompute_metrics(run_dir, df, ds, ip, total) if "success" in df else (None, None)
    return Recomputed(
        infraction_penalty=tuple(ip.tolist()), driving_score=tuple(ds.tolist()),
        means={"driving_score_mean": float(ds.sum()) / n, "infraction_penalty_mean": float(ip.sum()) / n,
               "route_completion_mean": float(df["route_completion"].sum()) / n},
        rates_per_km={f"{COUNT_COLUMNS[c].value}_per_km": float(df[c].sum()) / km for c in COUNT_COLUMNS},
        success=success, metrics=metrics,
    )


def _recompute_metrics(run_dir: Path, df, ds, ip, total: int) -> tuple[tuple[float, ...], dict[str, float]]:
    """Every row's success (Completed, every count 0 and no off-lane share) and the summary's metric rows.

    The intervals are drawn again with the resamples and seed summary.csv names, from the
    recomputed DS, IP and success and the RC of routes.csv.
    """
    from ctxdrive_sumo.monitor.metrics import BootstrapConfig, stratified_bootstrap_ci

    clean = (df["status"] == "Completed") & (df["outside_route_lanes_pct"] == 0)
    for col in COUNT_COLUMNS:
        clean &= df[col] == 0
    success = clean.astype(float)
    summary = _read_summary(run_dir)
    config = BootstrapConfig(resamples=int(summary.get("ci95_resamples", BootstrapConfig.resamples)),
                             seed=int(summary.get("ci95_seed", BootstrapConfig.seed)))
    out = {"success_count": float(success.sum()), "success_rate": 100.0 * float(success.sum()) / total
           if total else float("nan")}
    for name in ("efficiency", "comfort"):
        mean, count = defined_mean(df[f"{name}_pct"].astype(float).tolist())
        out.update({f"{name}_mean": mean, f"{name}_entries": float(count)})
    ci = None
    if len(df) == total and total:
        values = np.column_stack([ds, df["route_completion"], ip, 100.0 * success]).astype(np.float64)
        ci = stratified_bootstrap_ci(values, df["route_id"].astype(str).tolist(), config)
    for i, (name, _) in enumerate(CI_COLUMNS):
        lo, hi = (float(ci[i, 0]), float(ci[i, 1])) if ci is not None else (float("nan"), float("nan"))
        out.update({f"{name}_ci95_low": lo, f"{name}_ci95_high": hi})
    return tuple(success.tolist()), out


def _read_summary(run_dir: Path) -> dict[str, float]:
    """summary.csv as name -> value; an unavailable value ('n/a') is NaN."""
    return {row["name"]: float("nan") if row["value"] == UNAVAILABLE else float(row["value"])
            for row in _read_csv(run_dir / SUMMARY_CSV)}


def _differ(a: float, b: float, tol: float) -> bool:
    return math.isnan(a) != math.isnan(b) or abs(a - b) > tol


def verify_run(run_dir: str | Path, tol: float = 1e-6) -> Recomputed:
    """Check routes.csv and summary.csv against :func:`recompute`; raises ValueError listing mismatches."""
    run_dir = Path(run_dir)
    got = recompute(run_dir)
    rows = read_routes_csv(run_dir / ROUTES_CSV)
    summary = _read_summary(run_dir)
    bad = []
    for i, (row, ip, ds) in enumerate(zip(rows, got.infraction_penalty, got.driving_score)):
        if abs(row["infraction_penalty"] - ip) > tol or abs(row["driving_score"] - ds) > tol:
            bad.append(f"route {row['route_id']} rep {row['repetition']}: IP {row['infraction_penalty']} vs {ip}, "
                       f"DS {row['driving_score']} vs {ds}")
        if got.success is not None and _differ(row["success"], got.success[i], tol):
            bad.append(f"route {row['route_id']} rep {row['repetition']}: success {row['success']} vs "
                       f"{got.success[i]}")
    for name, value in {**got.means, **got.rates_per_km, **(got.metrics or {})}.items():
        if name not in summary or _differ(summary[name], value, tol):
            bad.append(f"summary {name}: {summary.get(name, 'missing')} vs {value}")
    if bad:
        raise ValueError(f"{run_dir}: reports disagree with the recomputation: " + "; ".join(bad))
    return got
