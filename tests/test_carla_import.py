"""Importing real CARLA data (../shared/carla): Town01's OpenDRIVE map and a Leaderboard route."""

from __future__ import annotations

import numpy as np
import pytest

from ctxdrive_sumo.carla_import import carla_to_sumo_xyz, read_net_offset
from ctxdrive_sumo.cli.evaluate import main as sumo_eval
from ctxdrive_sumo.cli.scenario_tool import main as sumo_scenario
from ctxdrive_sumo.report import read_routes_csv
from ctxdrive_sumo.routes.xml import read_routes
from tests.conftest import SHARED

CARLA = SHARED / "carla"
needs_carla = pytest.mark.skipif(not (CARLA / "Town01.xodr").exists(), reason="../shared/carla is absent")


def test_carla_frame_conversion_flips_y_and_adds_the_offset():
    pts = carla_to_sumo_xyz(np.array([[10.0, 20.0, 1.0]]), (0.06, 328.61))
    assert pts[0] == pytest.approx([10.06, 308.61, 1.0])


@needs_carla
def test_import_town01_and_drive_a_leaderboard_route(tmp_path, capsys):
    out = tmp_path / "carla"
    assert sumo_scenario(["import-map", str(CARLA / "Town01.xodr"), "--out", str(out), "--vehicles", "60",
                          "--persons", "30"]) == 0
    net = out / "Town01.net.xml"
    assert read_net_offset(net) == pytest.approx((0.06, 328.61), abs=0.01)
    assert sumo_scenario(["import-routes", str(CARLA / "routes_devtest.xml"), "--net", str(net),
                          "--out", str(out / "Town01.routes.xml"), "--town", "Town01"]) == 0
    (route,) = read_routes(out / "Town01.routes.xml")
    assert route.route_id == "0" and route.town == "Town01"
    assert route.keypoints[0, :2] == pytest.approx([338.70 + 0.06, -226.75 + 328.61], abs=0.01)
    assert sumo_scenario(["check", str(out / "Town01.sumocfg")]) == 0
    assert "0" in capsys.readouterr().out
    assert sumo_eval([str(out / "Town01.sumocfg"), "--out", str(tmp_path / "run"), "-q"]) == 0
    (row,) = read_routes_csv(tmp_path / "run" / "routes.csv")
    assert row["status"] == "Completed", row
    assert row["driving_score"] >= 60.0  # the expert on a real CARLA town, in traffic


def test_import_without_net_or_bad_xodr_is_a_one_line_error(tmp_path, capsys):
    bad = tmp_path / "bad.xodr"
    bad.write_text("<OpenDRIVE><road></OpenDRIVE>")
    assert sumo_scenario(["import-map", str(bad), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("sumo-scenario: error:") and "bad.xodr" in err and len(err.splitlines()) == 1
    with pytest.raises(SystemExit) as exc:  # --net is required: argparse exits 2 with its usage line
        sumo_scenario(["import-routes", str(tmp_path / "r.xml"), "--out", str(tmp_path / "x.routes.xml")])
    assert exc.value.code == 2
    assert sumo_scenario(["import-routes", str(tmp_path / "r.xml"), "--net", str(tmp_path / "none.net.xml"),
                          "--out", str(tmp_path / "x.routes.xml")]) == 2
    assert "none.net.xml: network file not found" in capsys.readouterr().err
