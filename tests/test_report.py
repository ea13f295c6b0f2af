"""Reports: CSV/JSON write and read back, LB1 layout, atomic writes, resume, and the recompute check."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import pytest

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.hooks import RouteStart, RunInfo
from ctxdrive_sumo.monitor import EventType, RouteRecord
from ctxdrive_sumo.report import (
    INFRACTIONS_CSV, LB1_LABELS, RESULTS_JSON, ROUTES_COLUMNS, ROUTES_CSV, SUMMARY_CSV, ReportWriter, load_resume,
    read_routes_csv, verify_run,
)
from ctxdrive_sumo.sim.snapshot import ActorKind
from tests.test_monitor_support import actor, drive, ego, make_plan, new_monitor, straight_poses

LANE_Y = -4.8


@pytest.fixture(scope="module")
def plans(world):
    return {rid: make_plan(world, (10, LANE_Y, 0), (290, LANE_Y, 0), rid=rid, town="Straight") for rid in "123"}


def run_info(out_dir: Path, route_ids=("1", "2", "3"), repetitions=1) -> RunInfo:
    return RunInfo(scenario="straight", scenario_path=out_dir / "straight.sumocfg", out_dir=out_dir,
                   agent="tests.BadAgent", seed=7, protocol="leaderboard-1.0", route_ids=tuple(route_ids),
                   repetitions=repetitions)


def route_start(run: RunInfo, plans, world, rid: str, rep: int = 0) -> RouteStart:
    index = rep * len(run.route_ids) + run.route_ids.index(rid)
    return RouteStart(run=run, route_id=rid, repetition=rep, index=index, plan=plans[rid], world=world,
                      timeout_s=229.0)


def drive_route(world, plan, kind: str) -> RouteRecord:
    """Real monitor records: 'clean' completes, 'messy' completes with a crash, a pedestrian and off-lane
    driving, 'deviate' leaves the road."""
    m = new_monitor(world, plan)
    if kind == "clean":
        drive(m, straight_poses(10.0, 295.0, LANE_Y, 10.0))
    elif kind == "messy":
        actors = [actor("car9", 60.0, LANE_Y), actor("p3", 120.0, 4.8, kind=ActorKind.PEDESTRIAN, length=0.5,
                                                       width=0.5, height=1.8)]
        poses = (straight_poses(10.0, 100.0, LANE_Y, 10.0) + straight_poses(100.0, 150.0, 4.8, 10.0)
                 + straight_poses(150.0, 295.0, LANE_Y, 10.0))
        drive(m, poses, actors=actors)
    else:
        drive(m, straight_poses(10.0, 80.0, LANE_Y, 10.0) + [ego(80.0, LANE_Y + 31.0)])
    return m.finish()


def full_run(out_dir, world, plans, kinds=("clean", "messy", "deviate"), finish=True) -> ReportWriter:
    run = run_info(out_dir)
    writer = ReportWriter(out_dir, sensors=("rgb_front", "bev"))
    writer.on_run_start(run)
    for rid, kind in zip(run.route_ids, kinds):
        start = route_start(run, plans, world, rid)
        record = drive_route(world, plans[rid], kind).with_run_info(start, wall_time_s=1.5)
        writer.on_route_end(start, record)
    if finish:
        writer.on_run_end(run, writer.records)
    return writer


def test_routes_csv_round_trip_and_recompute(tmp_path, world, plans):
    writer = full_run(tmp_path, world, plans)
    rows = read_routes_csv(tmp_path / ROUTES_CSV)
    assert [r["route_id"] for r in rows] == ["1", "2", "3"] and list(rows[0]) == list(ROUTES_COLUMNS)
    for row, r in zip(rows, writer.records):
        assert row["driving_score"] == r.driving_score and row["route_completion"] == r.route_completion_pct
        assert row["infraction_penalty"] == r.infraction_penalty and row["status"] == r.status
        assert (row["scenario"], row["town"], row["seed"], row["agent"]) == ("straight", "Straight", 7,
                                                                            "tests.BadAgent")
        assert row["wall_time_s"] == 1.5 and row["sim_time_s"] == r.sim_time_s
    clean, messy, deviate = rows
    assert clean["status"] == "Completed" and clean["driving_score"] == 100.0
    assert (messy["collisions_vehicle"], messy["collisions_pedestrian"]) == (1, 1)
    assert 0 < messy["outside_route_lanes_pct"] < 30
    assert deviate["status"] == "Failed - Agent deviated from the route" and deviate["route_deviation"] == 1
    got = verify_run(tmp_path)
    assert got.driving_score[1] == pytest.approx(messy["route_completion"] * 0.5 * 0.6
                                                 * (1 - messy["outside_route_lanes_pct"] / 100))


def test_verify_run_catches_a_tampered_score(tmp_path, world, plans):
    full_run(tmp_path, world, plans)
    text = (tmp_path / ROUTES_CSV).read_text().splitlines()
    cells = text[2].split(",")
    cells[ROUTES_COLUMNS.index("driving_score")] = "99.0"
    text[2] = ",".join(cells)
    (tmp_path / ROUTES_CSV).write_text("\n".join(text) + "\n")
    with pytest.raises(ValueError, match="route 2 rep 0"):
        verify_run(tmp_path)


def test_infractions_and_summary_csv(tmp_path, world, plans):
    writer = full_run(tmp_path, world, plans)
    import csv
    with open(tmp_path / INFRACTIONS_CSV, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == sum(len(r.events) for r in writer.records)
    types = [(r["route_id"], r["type"]) for r in rows]
    assert ("2", "collisions_vehicle") in types and ("2", "collisions_pedestrian") in types
    assert ("2", "outside_route_lanes") in types and ("3", "route_dev") in types
    car = next(r for r in rows if r["type"] == "collisions_vehicle")
    assert (car["other_actor_id"], float(car["penalty"])) == ("car9", 0.6) and float(car["x"]) > 50
    with open(tmp_path / SUMMARY_CSV, newline="") as f:
        summary = {r["name"]: (r["unit"], float("nan") if r["value"] == "n/a" else float(r["value"]))
                   for r in csv.DictReader(f)}
    ds = [r.driving_score for r in writer.records]
    assert summary["driving_score_mean"][1] == pytest.approx(sum(ds) / 3)
    assert summary["collisions_vehicle_count"][1] == 1 and summary["collisions_vehicle_per_km"][0] == "1/km"


def test_results_json_has_the_lb1_layout(tmp_path, world, plans):
    writer = full_run(tmp_path, world, plans)
    doc = json.loads((tmp_path / RESULTS_JSON).read_text())
    assert set(doc) >= {"_checkpoint", "values", "labels", "entry_status", "eligible", "sensors"}
    cp = doc["_checkpoint"]
    assert cp["progress"] == [3, 3] and len(cp["records"]) == 3
    assert doc["labels"] == list(LB1_LABELS) and len(doc["values"]) == 12
    assert doc["entry_status"] == "Finished with agent errors" and doc["eligible"] is True  # the deviation
    first = cp["records"][0]
    assert first["route_id"] == "RouteScenario_1" and first["index"] == 0 and first["status"] == "Completed"
    assert set(first["infractions"]) == {t.value for t in EventType}
    assert set(first["scores"]) == {"score_route", "score_penalty", "score_composed"}
    assert set(first["meta"]) == {"duration_system", "duration_game", "route_length"}
    messy = cp["records"][1]
    assert len(messy["infractions"]["collisions_vehicle"]) == 1
    assert messy["infractions"]["outside_route_lanes"][0].startswith("Agent went outside its route lanes")
    glob = cp["global_record"]
    assert glob["scores"]["score_composed"] == pytest.approx(sum(r.driving_score for r in writer.records) / 3)
    assert float(doc["values"][0]) == pytest.approx(glob["scores"]["score_composed"], abs=5e-4)
    assert doc["sensors"] == ["rgb_front", "bev"]


def test_killed_run_resumes_without_duplicates(tmp_path, world, plans):
    # the process dies after route 1 finished, while route 2 was running
    run = run_info(tmp_path)
    writer = ReportWriter(tmp_path)
    writer.on_run_start(run)
    start = route_start(run, plans, world, "1")
    writer.on_route_end(start, drive_route(world, plans["1"], "clean").with_run_info(start, 1.0))
    doc = json.loads((tmp_path / RESULTS_JSON).read_text())
    assert doc["entry_status"] == "Started" and doc["_checkpoint"]["progress"] == [1, 3]

    planned = [("1", 0), ("2", 0), ("3", 0)]
    state = load_resume(tmp_path, planned, protocol="leaderboard-1.0")
    assert state.done == {("1", 0)} and state.todo == (("2", 0), ("3", 0)) and state.ignored == ()
    assert repr(state.records[0].to_dict()) == repr(writer.records[0].to_dict())  # lossless reload (NaN too)

    writer2 = ReportWriter(tmp_path, prior_records=state.records)
    writer2.on_run_start(run)
    for rid, kind in (("2", "messy"), ("3", "deviate"), ("1", "clean")):  # "1" again: replaced, not added
        start = route_start(run, plans, world, rid)
        writer2.on_route_end(start, drive_route(world, plans[rid], kind).with_run_info(start, 1.0))
    writer2.on_run_end(run, [])
    doc = json.loads((tmp_path / RESULTS_JSON).read_text())
    ids = [r["route_id"] for r in doc["_checkpoint"]["records"]]
    assert ids == ["RouteScenario_1", "RouteScenario_2", "RouteScenario_3"]
    assert len(read_routes_csv(tmp_path / ROUTES_CSV)) == 3
    verify_run(tmp_path)
    assert load_resume(tmp_path, planned).todo == ()


def test_repetitions_are_separate_entries(tmp_path, world, plans):
    run = run_info(tmp_path, route_ids=("1",), repetitions=2)
    writer = ReportWriter(tmp_path)
    writer.on_run_start(run)
    for rep in (0, 1):
        start = route_start(run, plans, world, "1", rep)
        writer.on_route_end(start, drive_route(world, plans["1"], "clean").with_run_info(start, 1.0))
    writer.on_run_end(run, [])
    rows = read_routes_csv(tmp_path / ROUTES_CSV)
    assert [(r["route_id"], r["repetition"], r["index"]) for r in rows] == [("1", 0, 0), ("1", 1, 1)]
    assert load_resume(tmp_path, [("1", 0), ("1", 1), ("1", 2)]).todo == (("1", 2),)


@pytest.mark.parametrize("content", ["{not json", '{"_checkpoint": {}}', '{"_checkpoint": {"records": [{}]}}',
                                     '[1, 2]'])
def test_corrupt_results_json_is_a_one_line_user_error(tmp_path, content):
    (tmp_path / RESULTS_JSON).write_text(content)
    with pytest.raises(UserError) as info:
        load_resume(tmp_path, [("1", 0)])
    message = str(info.value)
    assert str(tmp_path / RESULTS_JSON) in message and "\n" not in message


def test_resume_rejects_another_protocol(tmp_path, world, plans):
    full_run(tmp_path, world, plans)
    with pytest.raises(UserError, match="leaderboard-1.0, not longest6"):
        load_resume(tmp_path, [("1", 0)], protocol="longest6")


def test_no_results_file_means_nothing_done(tmp_path):
    state = load_resume(tmp_path, [("a", 0), ("b", 0)])
    assert state.done == frozenset() and state.todo == (("a", 0), ("b", 0))


def test_a_failed_write_keeps_the_previous_files_intact(tmp_path, world, plans):
    writer = full_run(tmp_path, world, plans, finish=False)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    run = run_info(tmp_path)
    start = route_start(run, plans, world, "1")
    bad = writer.records[0].with_run_info(start, 1.0, unserialisable=object())  # json.dumps fails
    with pytest.raises(TypeError):
        writer.on_route_end(start, bad)
    after = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert after == before  # every file unchanged, no temp file left behind
    assert not any(name.endswith(".tmp") for name in os.listdir(tmp_path))
    assert writer.records[0].extra == {}  # the failed record was not kept in memory either
    assert load_resume(tmp_path, [("1", 0)]).done == {("1", 0)}


def test_nan_wall_time_is_strict_json(tmp_path, world, plans):
    run = run_info(tmp_path, route_ids=("1",))
    writer = ReportWriter(tmp_path)
    writer.on_run_start(run)
    start = route_start(run, plans, world, "1")
    record = drive_route(world, plans["1"], "clean")  # no run info: wall time NaN, seed None
    writer.on_route_end(start, record)
    text = (tmp_path / RESULTS_JSON).read_text()
    assert "NaN," not in text.replace('"NaN"', "")
    back = load_resume(tmp_path, [("1", 0)]).records[0]
    assert math.isnan(back.wall_time_s) and back.seed is None and back.events == record.events


# -- the metric columns: written, verified, and an old run folder without them ----------------
METRIC_COLUMNS = ("success", "efficiency_pct", "comfort_pct")


def strip_metrics(run_dir: Path) -> None:
    """Make ``run_dir`` look like a folder written before the metric columns and rows existed."""
    import csv
    with open(run_dir / ROUTES_CSV, newline="") as f:
        rows = list(csv.DictReader(f))
    keep = [c for c in ROUTES_COLUMNS if c not in METRIC_COLUMNS]
    (run_dir / ROUTES_CSV).write_text(",".join(keep) + "\n" + "".join(
        ",".join(row[c] for c in keep) + "\n" for row in rows))
    lines = (run_dir / SUMMARY_CSV).read_text().splitlines()
    cut = next(i for i, line in enumerate(lines) if line.startswith("success_count,"))
    (run_dir / SUMMARY_CSV).write_text("\n".join(lines[:cut]) + "\n")
    doc = json.loads((run_dir / RESULTS_JSON).read_text())
    for item in doc["_checkpoint"]["records"]:
        del item["metrics"], item["_ctxdrive"]["metrics"]
    del doc["_checkpoint"]["global_record"]["metrics"]
    (run_dir / RESULTS_JSON).write_text(json.dumps(doc))


def test_metric_columns_are_written_and_verified(tmp_path, world, plans):
    writer = full_run(tmp_path, world, plans)
    rows = read_routes_csv(tmp_path / ROUTES_CSV)
    assert [r["success"] for r in rows] == [1.0, 0.0, 0.0] and rows[0]["comfort_pct"] == 100.0
    assert all(math.isnan(r["efficiency_pct"]) for r in rows)  # no moving traffic anywhere
    got = verify_run(tmp_path)
    assert got.success == (1.0, 0.0, 0.0) and got.metrics["success_rate"] == pytest.approx(100.0 / 3)
    assert math.isnan(got.metrics["driving_score_ci95_low"])  # one repetition: n/a
    summary = (tmp_path / SUMMARY_CSV).read_text()
    assert "driving_score_ci95_low,score 0-100,n/a" in summary and "success_rate,% of entries,33.3" in summary
    doc = json.loads((tmp_path / RESULTS_JSON).read_text())
    assert doc["_checkpoint"]["records"][0]["metrics"]["success"] == 1.0
    assert doc["_checkpoint"]["global_record"]["metrics"]["ci95"]["driving_score"] == "n/a"
    assert writer.records[1].metrics["success"] == 0.0


def test_verify_run_catches_a_tampered_success(tmp_path, world, plans):
    full_run(tmp_path, world, plans)
    text = (tmp_path / ROUTES_CSV).read_text().splitlines()
    cells = text[2].split(",")
    cells[ROUTES_COLUMNS.index("success")] = "1"
    text[2] = ",".join(cells)
    (tmp_path / ROUTES_CSV).write_text("\n".join(text) + "\n")
    with pytest.raises(ValueError, match="route 2 rep 0: success 1.0 vs 0.0"):
        verify_run(tmp_path)


def test_an_old_run_folder_verifies_and_resumes_by_running_its_routes_again(tmp_path, world, plans):
    full_run(tmp_path, world, plans)
    strip_metrics(tmp_path)
    got = verify_run(tmp_path)  # the Leaderboard columns still check out
    assert got.success is None and got.metrics is None
    planned = [("1", 0), ("2", 0), ("3", 0)]
    state = load_resume(tmp_path, planned, protocol="leaderboard-1.0")
    assert state.stale == tuple(planned) and state.todo == tuple(planned) and state.done == frozenset()
    assert [r.metrics for r in state.records] == [{"success": 1.0}, {"success": 0.0}, {"success": 0.0}]
    # the resumed run keeps the old records in the files until each route has run again
    run = run_info(tmp_path)
    writer = ReportWriter(tmp_path, prior_records=state.records)
    writer.on_run_start(run)
    start = route_start(run, plans, world, "1")
    writer.on_route_end(start, drive_route(world, plans["1"], "clean").with_run_info(start, 1.0))
    rows = read_routes_csv(tmp_path / ROUTES_CSV)
    assert [r["route_id"] for r in rows] == ["1", "2", "3"] and [r["success"] for r in rows] == [1.0, 0.0, 0.0]
    assert rows[0]["comfort_pct"] == 100.0 and math.isnan(rows[1]["comfort_pct"])
    verify_run(tmp_path)
    again = load_resume(tmp_path, planned)
    assert again.done == {("1", 0)} and again.stale == (("2", 0), ("3", 0))


def test_sumo_eval_resume_of_an_old_run_folder_runs_its_routes_again(tmp_path, straight_net):
    from ctxdrive_sumo.cli.evaluate import main
    from tests import nets

    cfg = nets.write_scenario(tmp_path, "old", straight_net, {"1": [(10, LANE_Y, 0), (150, LANE_Y, 0)]})
    out = tmp_path / "run"
    args = [str(cfg), "--out", str(out), "-q", "--repetitions", "2"]
    assert main(args) == 0
    before = read_routes_csv(out / ROUTES_CSV)
    strip_metrics(out)
    assert main(args + ["--resume"]) == 0
    after = read_routes_csv(out / ROUTES_CSV)
    assert [(r["route_id"], r["repetition"]) for r in after] == [("1", 0), ("1", 1)]
    for old, new in zip(before, after):  # deterministic: the routes run again score the same
        assert {k: new[k] for k in ROUTES_COLUMNS if k != "wall_time_s"} == pytest.approx(
            {k: old[k] for k in ROUTES_COLUMNS if k != "wall_time_s"}, nan_ok=True)
    verify_run(out)
