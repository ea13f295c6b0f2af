"""Bad input to sumo-eval: one line on stderr naming the file and the problem, exit code 2."""

from __future__ import annotations

import os
from pathlib import Path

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


# -- output paths that cannot be created or written ----------------------------------------
# The tests run as root, for whom permission bits do not stop a write, so the unwritable
# places are /proc (a virtual file system that takes no new entries) and a path under a file.
def unwritable(tmp_path):
    """Three output folders that cannot be used, and the file that one of them sits under."""
    blocker = tmp_path / "blocker.txt"
    blocker.write_text("kept\n")
    return [Path("/proc/x"), Path("/proc"), blocker / "sub"], blocker


@pytest.fixture()
def marker_agent(tmp_path):
    """An agent whose setup leaves a file, to show that no agent was set up and no route ran."""
    plugin = tmp_path / "marker.py"
    plugin.write_text("from pathlib import Path\nfrom ctxdrive_sumo.agents.expert import ExpertAgent\n\n"
                      "class Marker(ExpertAgent):\n    def setup(self, c):\n"
                      f"        Path({str(tmp_path / 'setup_ran')!r}).write_text('x')\n"
                      "        super().setup(c)\n")
    return f"{plugin}:Marker", tmp_path / "setup_ran"


def test_eval_out_unwritable(cfg, tmp_path, marker_agent, capsys):
    agent, setup_ran = marker_agent
    folders, blocker = unwritable(tmp_path)
    reasons = {}
    for out in folders:
        line = run([cfg, "--agent", agent, "--out", out], capsys)
        assert line.startswith(f"sumo-eval: error: --out {out}: cannot "), line
        reasons[out] = line.rsplit(": ", 1)[1]
    assert reasons == {Path("/proc/x"): "No such file or directory", Path("/proc"): "No such file or directory",
                       blocker / "sub": "Not a directory"}
    assert "cannot use the folder: it is a file" in run([cfg, "--out", blocker], capsys)
    assert blocker.read_text() == "kept\n" and not setup_ran.exists()


def test_eval_default_reports_folder_unwritable(cfg, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    Path("reports").write_text("not a folder\n")
    line = run([cfg.resolve()], capsys)
    assert line.startswith("sumo-eval: error: --out reports/s_") and line.endswith("Not a directory"), line
    assert Path("reports").read_text() == "not a folder\n"


def test_view_outputs_unwritable(cfg, tmp_path, marker_agent, capsys):
    from ctxdrive_sumo.cli.view import main as view
    agent, setup_ran = marker_agent
    folders, blocker = unwritable(tmp_path)
    for folder in folders:
        for flag, name in (("--out", "v.png"), ("--video", "v.mp4")):
            assert view([str(cfg), "--agent", agent, flag, str(folder / name)]) == 2
            err = capsys.readouterr().err.strip()
            assert err.startswith(f"sumo-view: error: {flag} {folder / name}: cannot ") and "\n" not in err, err
            assert f"its folder {folder}" in err, err
    assert view([str(cfg), "--out", str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip().endswith(f"--out {tmp_path}: cannot write the file: it is a folder")
    assert blocker.read_text() == "kept\n" and not setup_ran.exists()


@pytest.mark.parametrize("command", [["build", "town05", "--parts", "routes"], ["make-routes", "town05"],
                                     ["import-map", "missing.xodr"], ["import-routes", "r.xml", "--net", "n.xml"]])
def test_scenario_outputs_unwritable(command, tmp_path, capsys):
    from ctxdrive_sumo.cli.scenario_tool import main as sumo_scenario
    folders, blocker = unwritable(tmp_path)
    for folder in folders:
        out = folder / "r.routes.xml" if command[0] == "import-routes" else folder
        assert sumo_scenario([*command, "--out", str(out)]) == 2
        err = capsys.readouterr().err.strip()
        assert err.startswith(f"sumo-scenario: error: --out {out}: cannot ") and "\n" not in err, err
    assert blocker.read_text() == "kept\n"


def test_writable_dir_creates_parents_and_leaves_nothing(tmp_path):
    from ctxdrive_sumo.paths import writable_dir, writable_file_parent
    assert writable_dir(tmp_path / "a" / "b") == tmp_path / "a" / "b"
    assert (tmp_path / "a" / "b").is_dir() and not any((tmp_path / "a" / "b").iterdir())
    assert writable_file_parent(tmp_path / "c" / "x.png", "--out") == tmp_path / "c" / "x.png"
    assert (tmp_path / "c").is_dir() and not any((tmp_path / "c").iterdir())
    # keep=False: proved writable, then the folders made for the proof are gone again
    writable_dir(tmp_path / "d" / "e", keep=False)
    writable_file_parent(tmp_path / "a" / "f" / "x.png", "--out", keep=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a", "c"]
    assert [p.name for p in (tmp_path / "a").iterdir()] == ["b"]


def test_eval_bad_input_after_the_out_check_leaves_no_folder(cfg, tmp_path, capsys):
    out = tmp_path / "new" / "run"
    assert "agent file not found" in run([cfg, "--agent", tmp_path / "x.py:A", "--out", out], capsys)
    assert not (tmp_path / "new").exists()


@pytest.mark.parametrize("umask", [0o022, 0o027])
def test_atomic_write_gives_the_permissions_open_would(tmp_path, umask):
    from ctxdrive_sumo.paths import atomic_write_text

    old = os.umask(umask)
    try:
        atomic_write_text(tmp_path / "routes.csv", "a\n")
        with open(tmp_path / "plain.csv", "w") as f:
            f.write("a\n")
    finally:
        os.umask(old)
    assert (tmp_path / "routes.csv").stat().st_mode & 0o777 == 0o666 & ~umask
    assert (tmp_path / "routes.csv").stat().st_mode == (tmp_path / "plain.csv").stat().st_mode
