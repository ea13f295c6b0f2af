"""sumo-collect bad input: one line naming the file and the problem, exit code 2, nothing lost."""

from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys

import pytest

from ctxdrive_sumo.cli.collect import main
from tests.conftest import REPO

TOWN01 = str(REPO / "scenarios" / "town01_train_tiny.sumocfg")


def _error(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("sumo-collect: error: ") and "\n" not in err
    return err


def test_missing_scenario_unknown_route_and_bad_hz(capsys, tmp_path):
    assert "nope.sumocfg" in _error(capsys, [str(tmp_path / "nope.sumocfg"), "--out", str(tmp_path / "d")])
    err = _error(capsys, [TOWN01, "--out", str(tmp_path / "d"), "--route-ids", "1,9999"])
    assert "town01_train_tiny.routes.xml" in err and "9999" in err
    assert "does not divide" in _error(capsys, [TOWN01, "--out", str(tmp_path / "d"), "--hz", "3"])
    assert "--noise" in _error(capsys, [TOWN01, "--out", str(tmp_path / "d"), "--noise", "2"])
    assert not (tmp_path / "d").exists()  # bad input is found before anything is written


def test_unwritable_out_and_foreign_folders(capsys, tmp_path):
    a_file = tmp_path / "file"
    a_file.write_text("keep me")
    assert "it is a file" in _error(capsys, [TOWN01, "--out", str(a_file), "--route-ids", "1"])
    assert a_file.read_text() == "keep me"
    full = tmp_path / "other"
    full.mkdir()
    (full / "notes.txt").write_text("mine")
    assert "not empty" in _error(capsys, [TOWN01, "--out", str(full), "--route-ids", "1"])
    data = tmp_path / "data"
    data.mkdir()
    (data / "dataset.json").write_text(json.dumps({"format": 1, "scenarios": ["town01_train_tiny"], "hz": 4.0,
                                                   "horizon": 4, "seed": None, "noise": 0.0, "render": False}))
    err = _error(capsys, [TOWN01, "--out", str(data), "--route-ids", "1"])
    assert str(data) in err and "different dataset" in err and "hz" in err
    assert json.loads((data / "dataset.json").read_text())["hz"] == 4.0


def test_summary_of_a_folder_without_data(capsys, tmp_path):
    assert "no finished route" in _error(capsys, ["summary", str(tmp_path)])


@pytest.mark.parametrize("argv", [["--help"], ["summary", "--help"]])
def test_help(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 0 and "sumo-collect" in capsys.readouterr().out


def test_summary_counts(capsys, small_dataset):
    assert main(["summary", str(small_dataset), "--png", str(small_dataset.parent / "s.png")]) == 0
    out = capsys.readouterr().out
    assert out.startswith("3 route(s) (0 failed by the expert)") and "town01" in out and "town02" in out
    assert (small_dataset.parent / "s.png").stat().st_size > 1000


def _limited_file_size(limit_bytes: int):
    """For a subprocess: files may grow to ``limit_bytes``; a write past it fails with EFBIG (SIGXFSZ,
    which would kill the process, ignored), as a write to a full disk fails with ENOSPC."""
    def set_limit():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    return set_limit


def test_write_error_names_the_file_keeps_finished_routes_and_resumes(capsys, small_dataset, tmp_path):
    done = small_dataset / "town01_train_tiny" / "town01_train_tiny"
    size4, size1 = ((done / f"route{r}_rep0" / "log.npz").stat().st_size for r in ("4", "1"))
    assert size4 < size1  # route 4 is driven first and fits under the limit, route 1's log does not
    out = tmp_path / "data"
    argv = [TOWN01, "--out", str(out), "--route-ids", "4,1", "-q", "--workers", "1"]  # one after the other
    run = subprocess.run([sys.executable, "-c", "import sys; from ctxdrive_sumo.cli.collect import main; "
                          "sys.exit(main())", *argv], capture_output=True, text=True, cwd=REPO,
                         env={**os.environ, "PYTHONDONTWRITEBYTECODE": "1"},
                         preexec_fn=_limited_file_size((size4 + size1) // 2))
    err = run.stderr.strip()
    assert run.returncode == 2 and "\n" not in err, run.stderr
    assert err == f"sumo-collect: error: {out / 'town01_train_tiny' / 'route1_rep0' / 'log.npz'}: cannot write " \
                  "the file: file too large (over the file-size limit of the process or the file system)"
    folder = out / "town01_train_tiny"
    assert (folder / "route4_rep0" / "log.npz").read_bytes() == (done / "route4_rep0" / "log.npz").read_bytes()
    assert not list(folder.rglob("*.tmp")) and not (folder / "route1_rep0" / "meta.json").exists()
    assert main(argv) == 0  # the same command, with room, finishes the dataset
    for route in ("4", "1"):
        name = f"route{route}_rep0/log.npz"
        assert (folder / name).read_bytes() == (done / name).read_bytes()
