"""Locate and run SUMO's command-line tools (netconvert, duarouter, randomTrips.py).

SUMO is found through the ``sumo`` python package (eclipse-sumo wheel), never via a
hard-coded path.  Every call is a subprocess with ``SUMO_HOME`` set for that call only.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from ctxdrive_sumo.errors import ScenarioError


def sumo_home() -> Path:
    """The SUMO installation directory of the eclipse-sumo wheel."""
    import sumo  # imported lazily: no import-time side effects

    return Path(sumo.SUMO_HOME)


def binary(name: str) -> Path:
    """Path of a SUMO binary such as ``netconvert`` or ``duarouter``."""
    path = sumo_home() / "bin" / name
    if not path.exists():
        raise ScenarioError(path, "SUMO binary not found (is eclipse-sumo installed?)")
    return path


def tool(rel: str) -> Path:
    """Path of a SUMO python tool such as ``randomTrips.py``."""
    path = sumo_home() / "tools" / rel
    if not path.exists():
        raise ScenarioError(path, "SUMO tool not found")
    return path


def run(cmd: list[str], cwd: Path | None = None) -> str:
    """Run ``cmd``; raise :class:`ScenarioError` with its stderr when it fails."""
    env = dict(os.environ, SUMO_HOME=str(sumo_home()))
    proc = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                          text=True, check=False)
    if proc.returncode != 0:
        raise ScenarioError(cmd[0], f"failed ({proc.returncode}): {proc.stderr.strip()[-2000:]}")
    return proc.stdout + proc.stderr


def netconvert(netccfg: Path, out_net: Path) -> str:
    """Build ``out_net`` from a ``.netccfg`` (paths in it are relative to its folder)."""
    return run([binary("netconvert"), "-c", netccfg.name, "-o", out_net.resolve()],
               cwd=netccfg.parent)


def python_tool(rel: str, args: list[str], cwd: Path | None = None) -> str:
    """Run a SUMO python tool with the current interpreter."""
    return run([sys.executable, tool(rel), *args], cwd=cwd)
