"""Loading agents from --agent specs, and what happens when they misbehave at set-up."""

from __future__ import annotations

import dataclasses
import sys
import textwrap

import numpy as np
import pytest

from ctxdrive_sumo.agents.expert import ExpertAgent
from ctxdrive_sumo.agents.loader import create_agent, load_agent_class
from ctxdrive_sumo.errors import AgentError

PLUGIN = '''
from ctxdrive_sumo.agents import Agent, Control

class Straight(Agent):
    def setup(self, config_path):
        self.throttle = 0.4 if config_path is None else float(open(config_path).read())

    def sensors(self):
        return ["bev"]

    def run_step(self, obs):
        return Control(steer=0.0, throttle=self.throttle, brake=0.0)

class Broken(Agent):
    def setup(self, config_path):
        raise RuntimeError("weights missing")

class NoStep:
    pass
'''


@pytest.fixture()
def plugin(tmp_path):
    path = tmp_path / "my_agent.py"
    path.write_text(textwrap.dedent(PLUGIN))
    return path


def test_builtin_expert():
    assert load_agent_class("expert") is ExpertAgent
    assert create_agent("expert").privileged


def test_plugin_from_file_with_config(plugin, tmp_path):
    cfg = tmp_path / "agent.cfg"
    cfg.write_text("0.25")
    agent = create_agent(f"{plugin}:Straight", str(cfg))
    assert agent.throttle == 0.25 and agent.sensors() == ["bev"]


def test_plugin_file_imports_a_module_beside_it(tmp_path, monkeypatch):
    monkeypatch.setattr(sys, "path", list(sys.path))  # the loader adds the file's folder
    (tmp_path / "speeds_beside.py").write_text("THROTTLE = 0.3\n")
    (tmp_path / "uses_sibling.py").write_text(
        "from speeds_beside import THROTTLE\nfrom ctxdrive_sumo.agents import Agent, Control\n\n"
        "class Sibling(Agent):\n    def run_step(self, obs):\n        return Control(throttle=THROTTLE)\n")
    agent = create_agent(f"{tmp_path / 'uses_sibling.py'}:Sibling")
    assert agent.run_step(None).throttle == 0.3


def test_plugin_file_runs_once_per_process(tmp_path, monkeypatch):
    """The driver resolves a file agent more than once (checks, shared model); its top level runs
    once, as an import does; a file whose import failed runs again on the next try."""
    monkeypatch.setattr(sys, "path", list(sys.path))
    runs = tmp_path / "runs.txt"
    agent_file = tmp_path / "counted.py"
    agent_file.write_text(f"open({str(runs)!r}, 'a').write('x')\n"
                          "from ctxdrive_sumo.agents import Agent, Control\n\n"
                          "class Counted(Agent):\n    def run_step(self, obs):\n        return Control()\n")
    first, again = load_agent_class(f"{agent_file}:Counted"), load_agent_class(f"{agent_file}:Counted")
    assert first is again and runs.read_text() == "x"
    broken = tmp_path / "flaky.py"
    broken.write_text(f"open({str(runs)!r}, 'a').write('y')\nraise ImportError('not yet')\n")
    for _ in range(2):
        with pytest.raises(AgentError, match="not yet"):
            load_agent_class(f"{broken}:Flaky")
    assert runs.read_text() == "xyy"


def test_plugin_from_module(plugin, monkeypatch):
    monkeypatch.syspath_prepend(str(plugin.parent))
    assert create_agent("my_agent:Straight").throttle == 0.4


@pytest.mark.parametrize("spec, message", [
    ("missing_file.py:Agent", "missing_file.py: agent file not found"),
    ("{plugin}:Nope", "has no class 'Nope'"),
    ("{plugin}:NoStep", "has no run_step"),
    ("{plugin}:Broken", "failed in setup: RuntimeError: weights missing"),
    ("no_such_module_xyz:Agent", "cannot import module 'no_such_module_xyz'"),
    ("justaname", "expected 'expert', 'policy'"),
])
def test_bad_agents_get_one_line_errors(plugin, spec, message):
    with pytest.raises(AgentError) as err:
        create_agent(spec.format(plugin=plugin))
    assert message in str(err.value) and "\n" not in str(err.value)


def test_observation_vectors_read_as_float_arrays():
    """The runner hands the vector fields over as tuples; agents read float64 arrays, made once."""
    from ctxdrive_sumo.agents.api import Observation
    obs = Observation(3, 0.15, 1.0, (42.0, 2.0, 0.5), 0.0, (5, -1), (10.0, 20.0, 0.0), 4)
    assert obs.gps.dtype == np.float64 and obs.gps.tolist() == [42.0, 2.0, 0.5]
    assert obs.target_point.tolist() == [5.0, -1.0] and obs.target_point is obs.target_point
    assert np.array_equal(dataclasses.replace(obs, command=3).target_point_world, [10.0, 20.0, 0.0])
    with pytest.raises(dataclasses.FrozenInstanceError):
        obs.gps = np.zeros(3)
