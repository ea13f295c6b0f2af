"""The evaluator without torch, and the policy package's install names."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from importlib import metadata

from tests import nets

LANE_Y = -4.8

NO_TORCH = textwrap.dedent("""
    import sys
    sys.modules["torch"] = None  # any "import torch" now raises ImportError
    sys.modules["torchvision"] = None
    from ctxdrive_sumo.cli.evaluate import main
    rc = main([{cfg!r}, "--out", {out!r}, "-q"])
    assert rc == 0, rc
    assert not any(m.startswith("ctxdrive_policy") for m in sys.modules), "ctxdrive_sumo imported ctxdrive_policy"
    rc = main([{cfg!r}, "--out", {out!r} + "_policy", "--agent", "policy", "--checkpoint", {cfg!r}, "-q"])
    assert rc == 2, rc
    from ctxdrive_policy.cli import train_main
    assert train_main(["data", "--out", "x"]) == 2
""")


def test_evaluator_runs_without_torch(straight_net, tmp_path):
    cfg = nets.write_scenario(tmp_path, "notorch", straight_net, {"a": [(20, LANE_Y, 0), (60, LANE_Y, 0)]})
    code = NO_TORCH.format(cfg=str(cfg), out=str(tmp_path / "run"))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    lines = done.stderr.strip().splitlines()
    assert lines == ['sumo-eval: error: agent \'policy\' needs torch: pip install -e ".[policy]"',
                     'sumo-train: error: needs torch: pip install -e ".[policy]"'], lines


def test_console_scripts_and_import_name():
    scripts = {e.name: e.value for e in metadata.entry_points(group="console_scripts")}
    assert scripts["sumo-train"] == "ctxdrive_policy.cli:train_main"
    assert scripts["sumo-openloop"] == "ctxdrive_policy.cli:openloop_main"
    import ctxdrive_policy
    assert ctxdrive_policy.__file__.replace("\\", "/").endswith("policy/__init__.py")
    from ctxdrive_sumo.agents.loader import load_agent_class
    assert load_agent_class("policy").__name__ == "PolicyAgent"
