"""Bad input to sumo-eval: one line on stderr naming the file and the problem, exit code 2."""

from __future__ import annotations

import pytest

from ctxdrive_sumo.cli.evaluate import main
from tests import nets

GOOD = {"1": [(-120, -4.8, 0), (120, -4.8, 0)]}


@pytest.fixture()
def cfg(cross_net, tmp_path):
    return nets.write_scenario(tmp_path, "s", cross_net, GOOD)


def run(argv, capsys) -> str:
    code = main([str(a) for a in argv])
    err = capsys.readouterr().err
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def test_missing_sumocfg(tmp_path, capsys):
    assert "nope.sumocfg: scenario file not found" in run([tmp_path / "nope.sumocfg"], capsys)


def test_malformed_sumocfg(tmp_path, capsys):
    bad = tmp_path / "bad.sumocfg"
    bad.write_text("<configuration><input>")
    assert "bad.sumocfg: malformed sumocfg" in run([bad], capsys)


def test_net_file_missing(cfg, capsys):
    cfg.write_text(cfg.read_text().replace("cross.net.xml", "gone.net.xml"))
    assert "s.sumocfg: names a file that does not exist" in run([cfg], capsys)


def test_routes_file_missing_and_empty(cfg, capsys):
    routes = cfg.with_name("s.routes.xml")
    routes.write_text("<routes>\n</routes>\n")
    assert "s.routes.xml: no <route> elements" in run([cfg], capsys)
    routes.write_text("<routes><route id='1'>")
    assert "s.routes.xml: malformed XML" in run([cfg], capsys)
    routes.unlink()
    assert "s.routes.xml: route file not found" in run([cfg], capsys)


def test_unknown_route_id(cfg, capsys):
    assert "unknown route id(s) 7" in run([cfg, "--route-ids", "1,7"], capsys)


def test_keypoint_off_road_names_route_and_point(cross_net, tmp_path, capsys):
    cfg = nets.write_scenario(tmp_path, "far", cross_net, {"9": [(-120, -4.8, 0), (-60, -60, 0)]})
    line = run([cfg], capsys)
    assert "far.routes.xml: route 9: key point 1" in line and "farther than 10 m" in line


def test_keypoints_without_path(cross_net, tmp_path, capsys):
    cfg = nets.write_scenario(tmp_path, "nopath", cross_net, {"3": [(-120, -4.8, 0), (-100, 4.8, 0)]})
    assert "route 3: no drivable path from key point 0 to key point 1" in run([cfg], capsys)


def test_agent_problems(cfg, tmp_path, capsys):
    assert "agent file not found" in run([cfg, "--agent", tmp_path / "x.py:A"], capsys)
    plugin = tmp_path / "p.py"
    plugin.write_text("class A:\n    def setup(self, c):\n        raise OSError('no weights')\n"
                      "    def run_step(self, obs):\n        pass\n")
    assert "has no class 'B'" in run([cfg, "--agent", f"{plugin}:B"], capsys)
    assert "failed in setup: OSError: no weights" in run([cfg, "--agent", f"{plugin}:A"], capsys)


def test_resume_needs_out(cfg, capsys):
    assert "--resume needs --out" in run([cfg, "--resume"], capsys)
