"""The README's agent example is real code: run it as a plug-in on town05."""

from __future__ import annotations

import re

import pytest

from ctxdrive_sumo.cli.evaluate import main
from ctxdrive_sumo.report import read_routes_csv
from tests.conftest import REPO

README = REPO / "README.md"
TOWN05_SHORT = REPO / "scenarios" / "town05_short.sumocfg"


def example_agent() -> str:
    section = README.read_text().split("## Writing an agent", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_install_and_test_commands_match_ci():
    text = README.read_text()
    ci = (REPO / ".ci" / "run").read_text()
    assert 'pip install -e ".[test]"' in text and 'pip install -e ".[test]"' in ci
    assert "python -m pytest" in text and "python -m pytest" in ci
    assert "sumo-eval scenarios/town05_long.sumocfg" in text


@pytest.mark.skipif(not TOWN05_SHORT.exists(), reason="scenario assets not built")
def test_readme_agent_example_drives_a_route(tmp_path):
    (tmp_path / "my_agent.py").write_text(example_agent())
    assert main([str(TOWN05_SHORT), "--agent", f"{tmp_path / 'my_agent.py'}:TargetFollower", "--route-ids", "1",
                 "--out", str(tmp_path / "run"), "-q"]) == 0
    (row,) = read_routes_csv(tmp_path / "run" / "routes.csv")
    assert row["status"] == "Completed" and row["agent"].startswith("TargetFollower")
