"""Resolve ``--agent`` specs into agent instances.

Specs: ``expert`` (the privileged autopilot), ``policy`` (the paper's network, needs
the ``policy`` extra), ``path/to/file.py:ClassName`` or ``package.module:ClassName``.
Every failure is an :class:`~ctxdrive_sumo.errors.AgentError` with a one-line message.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from pathlib import Path

from ctxdrive_sumo.errors import AgentError

BUILTIN_AGENTS = {
    "expert": "ctxdrive_sumo.agents.expert:ExpertAgent",
    "policy": "ctxdrive_policy.agent:PolicyAgent",  # policy/ in the source tree
}


def _import_file(path: Path):
    """Import an agent file once per process, as ``import`` does a module (the driver checks the
    class and asks it for a shared model; a second execution would redo the file's top level);
    its folder joins ``sys.path`` (as the Leaderboard's agent loading does), so the file may
    import modules beside it."""
    if not path.is_file():
        raise AgentError(f"{path}: agent file not found")
    folder = str(path.resolve().parent)
    if folder not in sys.path:
        sys.path.insert(0, folder)
    name = f"ctxdrive_plugin_{path.stem}_{abs(hash(str(path.resolve()))) % 10**8}"
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise AgentError(f"{path}: cannot import agent file")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        del sys.modules[name]  # a failed import leaves nothing behind: the next try runs the file again
        raise AgentError(f"{path}: importing the agent failed: {type(exc).__name__}: {exc}") from None
    return module


def load_agent_class(spec: str) -> type:
    """The class named by ``spec`` (see module docstring)."""
    target = BUILTIN_AGENTS.get(spec, spec)
    if ":" not in target:
        raise AgentError(f"agent {spec!r}: expected 'expert', 'policy', 'file.py:Class' or 'module:Class'")
    where, cls_name = target.rsplit(":", 1)
    if where.endswith(".py") or "/" in where or "\\" in where:
        module = _import_file(Path(where))
    else:
        try:
            module = importlib.import_module(where)
        except ImportError as exc:
            if spec == "policy" and getattr(exc, "name", "") in ("torch", "torchvision", "ctxdrive_policy"):
                raise AgentError("agent 'policy' needs torch: pip install -e \".[policy]\"") from None
            raise AgentError(f"agent {spec!r}: cannot import module {where!r}: {exc}") from None
    cls = getattr(module, cls_name, None)
    if not isinstance(cls, type):
        raise AgentError(f"agent {spec!r}: {where} has no class {cls_name!r}")
    if not callable(getattr(cls, "run_step", None)):
        raise AgentError(f"agent {spec!r}: class {cls_name} has no run_step(observation) method")
    return cls


def create_agent(spec: str, config_path: str | None = None):
    """Instantiate the agent and call ``setup(config_path)``; a raise becomes AgentError."""
    cls = load_agent_class(spec)
    if config_path is not None and not Path(config_path).exists():
        raise AgentError(f"{config_path}: agent config not found")
    try:
        agent = cls()
        setup = getattr(agent, "setup", None)
        if setup is not None:
            setup(config_path)
    except AgentError:
        raise
    except Exception as exc:
        raise AgentError(f"agent {spec!r} failed in setup: {type(exc).__name__}: {exc}") from None
    sensors = getattr(agent, "sensors", lambda: [])()
    if not isinstance(sensors, (list, tuple)) or not all(isinstance(s, str) for s in sensors):
        raise AgentError(f"agent {spec!r}: sensors() must return a list of sensor names, got {sensors!r}")
    return agent
