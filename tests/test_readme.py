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
    install = 'python3 -m venv .venv && . .venv/bin/activate && pip install -e ".[policy,test]"'
    assert install in text and 'pip install -e ".[policy,test]"' in ci
    assert "python -m pytest" in text and "python -m pytest" in ci
    assert "sumo-eval scenarios/town05_long.sumocfg" in text


@pytest.mark.skipif(not TOWN05_SHORT.exists(), reason="scenario assets not built")
def test_readme_agent_example_drives_a_route(tmp_path):
    (tmp_path / "my_agent.py").write_text(example_agent())
    assert main([str(TOWN05_SHORT), "--agent", f"{tmp_path / 'my_agent.py'}:TargetFollower", "--route-ids", "1",
                 "--out", str(tmp_path / "run"), "-q"]) == 0
    (row,) = read_routes_csv(tmp_path / "run" / "routes.csv")
    assert row["status"] == "Completed" and row["agent"].startswith("TargetFollower")


def test_readme_links_resolve_and_docs_carry_no_history():
    """Every relative link of the README and of docs/ names a file that exists; the manual stays
    under 25 KB and says what the project does, not in which work session it changed."""
    pages = [README, *sorted((REPO / "docs").glob("*.md"))]
    assert README.stat().st_size < 25_000
    for page in pages:
        text = page.read_text()
        for target in re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", text):
            assert (page.parent / target).exists(), f"{page.name}: link to missing {target}"
        assert not re.search(r"\bsessions? \d", text, re.I), f"{page.name} dates a figure by a work session"
