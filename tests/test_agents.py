"""Loading agents from --agent specs, and what happens when they misbehave at set-up."""

from __future__ import annotations

import textwrap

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
