"""Suites (``sumo-eval X.suite``): the file's syntax and errors, one run over several sumocfgs
(records, global summary, resume, --workers, --route-ids), and the committed Longest6-style suite."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from ctxdrive_sumo.cli.evaluate import main
from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.hooks import Callback
from ctxdrive_sumo.report import read_routes_csv, verify_run
from ctxdrive_sumo.suite import load_suite, read_suite
from tests import nets

REPO = Path(__file__).resolve().parents[1]
SCEN = REPO / "scenarios"
TRAFFIC = """<vType id="car" vClass="passenger" sigma="0.5"/>
<flow id="ns" type="car" begin="0" end="300" period="6"
      departLane="best" departSpeed="max"><route edges="NC CS"/></flow>"""


# -- the file -----------------------------------------------------------------------------------
def test_read_suite_takes_comments_blank_lines_ranges_and_lines_without_ids(tmp_path):
    path = tmp_path / "s.suite"
    path.write_text("# a suite\n\n  a.sumocfg  0-2, 5   # three and one\nsub/b.sumocfg\n")
    suite = read_suite(path)
    assert suite.name == "s"
    assert [(ln.cfg_path, ln.route_ids, ln.line) for ln in suite.lines] == [
        ((tmp_path / "a.sumocfg").resolve(), ("0", "1", "2", "5"), 3),
        ((tmp_path / "sub" / "b.sumocfg").resolve(), None, 4)]


@pytest.mark.parametrize("text, line, problem", [
    ("a.sumocfg 1\nroutes.xml 2\n", 2, "expected a .sumocfg path first"),
    ("a.sumocfg 3-1\n", 1, "route ids: empty route id range"),
    ("a.sumocfg x-y\n", 1, "route ids: bad route id range"),
    ("a.sumocfg 1\n# c\na.sumocfg 2\n", 3, "a.sumocfg is already on line 1"),
])
def test_a_bad_line_names_the_file_and_the_line(tmp_path, text, line, problem):
    path = tmp_path / "bad.suite"
    path.write_text(text)
    with pytest.raises(ScenarioError) as err:
        read_suite(path)
    assert str(err.value).startswith(f"{path}:{line}: ") and problem in str(err.value)


def test_an_empty_or_missing_suite_is_an_error(tmp_path):
    (tmp_path / "empty.suite").write_text("# nothing\n\n")
    with pytest.raises(ScenarioError, match="lists no sumocfg"):
        read_suite(tmp_path / "empty.suite")
    with pytest.raises(ScenarioError, match="suite file not found"):
        read_suite(tmp_path / "none.suite")


@pytest.fixture()
def two_towns(tmp_path, cross_net, lane_net) -> Path:
    """A suite of two sumocfgs on two networks, one short route each (ids unique over the suite)."""
    nets.write_scenario(tmp_path, "cross", cross_net, {"1": [(-120, -4.8, 0), (60, -4.8, 0)]}, TRAFFIC)
    nets.write_scenario(tmp_path, "lane", lane_net, {"7": [(40, -1.6, 0), (200, -1.6, 0)],
                                                     "8": [(60, -1.6, 0), (220, -1.6, 0)]})
    path = tmp_path / "two.suite"
    path.write_text("# two networks\ncross.sumocfg\nlane.sumocfg 7   # not route 8\n")
    return path


@pytest.mark.parametrize("lines, line, problem", [
    (["cross.sumocfg", "gone.sumocfg 1"], 2, "scenario file not found"),
    (["cross.sumocfg 1,4"], 1, "unknown route id(s) 4 in cross.routes.xml"),
    (["cross.sumocfg", "lane.sumocfg 7", "dup.sumocfg"], 3, "route id 1 is also on line 1"),
])
def test_a_bad_sumocfg_or_route_id_exits_2_naming_the_suite_line(two_towns, capsys, lines, line, problem):
    folder = two_towns.parent
    (folder / "dup.sumocfg").write_text((folder / "cross.sumocfg").read_text())
    (folder / "dup.routes.xml").write_text((folder / "cross.routes.xml").read_text())
    path = folder / "bad.suite"
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ScenarioError):
        load_suite(path)
    assert main([str(path), "--check"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and err.startswith(f"sumo-eval: error: {path}:{line}: ") and problem in err


def test_sumo_scenario_check_takes_a_suite_as_sumo_eval_does(two_towns, capsys):
    from ctxdrive_sumo.cli.scenario_tool import main as sumo_scenario
    assert main([str(two_towns), "--check"]) == 0
    by_eval = capsys.readouterr().out
    assert sumo_scenario(["check", str(two_towns)]) == 0
    assert capsys.readouterr().out == by_eval and "cross.sumocfg" in by_eval and "lane.sumocfg" in by_eval


def test_suite_options_that_do_not_fit_exit_2(two_towns, capsys):
    assert main([str(two_towns), "--route-ids", "8", "--check"]) == 2  # left out by the suite line
    assert f"{two_towns}: unknown route id(s) 8" in capsys.readouterr().err
    assert main([str(two_towns), "--routes", str(two_towns.with_name("lane.routes.xml")), "--check"]) == 2
    assert "--routes takes the routes of one sumocfg" in capsys.readouterr().err


# -- a run over a suite -------------------------------------------------------------------------
def rows_of(out: Path) -> list[dict]:
    verify_run(out)  # every DS and the global means recompute from routes.csv
    return [{k: "nan" if v != v else v for k, v in r.items() if k != "wall_time_s"}  # NaN == NaN here
            for r in read_routes_csv(out / "routes.csv")]


class StopAfterFirstRoute(Callback):
    """Ctrl-C right after the first record is written (the report writer runs first)."""

    def on_route_end(self, route, record) -> None:
        raise KeyboardInterrupt


def test_a_suite_drives_to_one_summary_and_resumes(two_towns, tmp_path):
    """Both sumocfgs' routes in one run folder: a record each naming its sumocfg, one global
    summary over both; a run stopped after its first route resumes to the same reports, and
    --workers 2 and --ray (each job process or actor loading the part it is handed) give them too."""
    from ctxdrive_sumo.agents.loader import create_agent
    from ctxdrive_sumo.cli.evaluate import load_runset, parse_options
    from ctxdrive_sumo.evaluation import evaluate

    args = [str(two_towns), "-q", "--max-ticks", "400", "--protocol", "longest6"]
    whole = tmp_path / "whole"
    assert main([*args, "--out", str(whole)]) == 0
    rows = rows_of(whole)
    assert [(r["route_id"], r["scenario"], r["town"]) for r in rows] == [("1", "cross", "cross"),
                                                                         ("7", "lane", "lane")]
    assert all(r["route_completion"] > 20 and r["protocol"] == "longest6" for r in rows)
    doc = json.loads((whole / "results.json").read_text())
    assert doc["_checkpoint"]["progress"] == [2, 2] and doc["_ctxdrive"]["scenario"] == "two"
    assert [r["_ctxdrive"]["scenario"] for r in doc["_checkpoint"]["records"]] == ["cross", "lane"]
    summary = dict(line.split(",")[::2] for line in (whole / "summary.csv").read_text().splitlines()[1:])
    mean_ds = sum(r["driving_score"] for r in rows) / 2
    assert float(summary["driving_score_mean"]) == pytest.approx(mean_ds)

    stopped = tmp_path / "stopped"
    opts = parse_options([*args, "--out", str(stopped)])
    with pytest.raises(KeyboardInterrupt):
        evaluate(opts, load_runset(opts), create_agent(opts.agent), stopped, extra_callbacks=[StopAfterFirstRoute()])
    assert [r["route_id"] for r in read_routes_csv(stopped / "routes.csv")] == ["1"]
    assert main([*args, "--out", str(stopped), "--resume"]) == 0
    parallel = tmp_path / "parallel"
    assert main([*args, "--out", str(parallel), "--workers", "2"]) == 0
    outs = [stopped, parallel]
    try:
        import ray  # noqa: F401  (the test extra installs it where a wheel exists)
    except ImportError:
        pass
    else:  # --ray: the actors load the suite's parts as the job processes do
        outs.append(tmp_path / "ray")
        assert main([*args, "--out", str(outs[-1]), "--ray", "--workers", "2"]) == 0
    for out in outs:
        assert rows_of(out) == rows
        assert (out / "summary.csv").read_text() == (whole / "summary.csv").read_text()


# -- the committed Longest6-style suite ---------------------------------------------------------
def test_the_committed_longest6_suite_checks_clean(capsys):
    assert main([str(SCEN / "longest6.suite"), "--check"]) == 0
    out = capsys.readouterr().out
    routes = [w for w in map(str.split, out.splitlines()) if len(w) == 12 and w[0].isdigit() and w[1][0].isdigit()]
    assert [int(r[0]) for r in routes] == list(range(36))
    assert all(r[-1] == "-" and 1000.0 <= float(r[1]) <= 2000.0 for r in routes)
    suite, parts = load_suite(SCEN / "longest6.suite")
    assert [p.scenario.name for p in parts] == [f"town0{k}_longest6" for k in range(1, 7)]
    assert [len(p.specs) for p in parts] == [6] * 6
    assert all(p.scenario.routes_path.with_name(f"{p.scenario.name}.events.json").is_file() for p in parts)


def _initial_vehicles(path: Path) -> int:
    return sum(v.get("id").startswith("init_") for v in ET.parse(path).getroot().iter("vehicle"))  # not bikes


def test_longest6_traffic_is_twice_town05_density():
    """town05's reference density is what its config and net give, and the suite's town05 file
    starts about twice as many vehicles as town05_long's; town01 keeps its own (already denser)."""
    import sumolib

    from ctxdrive_sumo import towns
    from ctxdrive_sumo.towns.longest6 import REFERENCE_VEHICLES_PER_LANE_KM, density_factor, passenger_lane_km

    net = sumolib.net.readNet(str(SCEN / "town05.net.xml"))
    cfg = towns.load("town05")
    assert cfg.traffic.initial_vehicles / passenger_lane_km(net) == pytest.approx(REFERENCE_VEHICLES_PER_LANE_KM,
                                                                                   abs=0.005)
    assert density_factor(cfg.traffic, passenger_lane_km(net)) == 2.0
    ratio = _initial_vehicles(SCEN / "town05_longest6.vehicles.rou.xml") / _initial_vehicles(
        SCEN / "town05.vehicles.rou.xml")
    assert 1.8 <= ratio <= 2.2
    assert _initial_vehicles(SCEN / "town01_longest6.vehicles.rou.xml") == _initial_vehicles(
        SCEN / "town01.vehicles.rou.xml")
