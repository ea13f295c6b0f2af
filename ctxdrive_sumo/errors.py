"""Named exceptions.  The CLI turns a :class:`UserError` into one line on stderr and exit code 2."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable


class UserError(Exception):
    """Bad input from the user: reported as one line, exit code 2, no traceback."""


class ScenarioError(UserError):
    """A scenario, network, route or additional file is missing or wrong."""

    def __init__(self, path: str | Path, problem: str):
        self.path = Path(path)
        self.problem = problem
        super().__init__(f"{self.path}: {problem}")


class RouteError(ScenarioError):
    """A route cannot be planned (key point off the network, no path between key points)."""


class AgentError(UserError):
    """The agent cannot be loaded or set up."""


class SimulationError(RuntimeError):
    """libsumo failed during a route (the route is recorded as 'Failed - Simulation crashed')."""


class JobProcessDied(RuntimeError):
    """A job process of a parallel run ended without returning its job (killed, out of memory)."""


def run_command(prog: str, body: Callable[[], int], resume_hint: str = "") -> int:
    """Run a command line's ``body`` and turn the way it ends into an exit code: a
    :class:`UserError` is one line on stderr and 2; a dead job process one line and 1; Ctrl-C
    one line and 130.  ``resume_hint`` says how to continue a stopped run (e.g. "continue with
    --resume"); without it a stopped command says only that it was interrupted."""
    try:
        return body()
    except UserError as exc:
        print(f"{prog}: error: {exc}", file=sys.stderr)
        return 2
    except JobProcessDied as exc:
        print(f"{prog}: error: {exc} ({resume_hint})", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        saved = f"; finished routes are saved ({resume_hint})" if resume_hint else ""
        print(f"{prog}: interrupted{saved}", file=sys.stderr)
        return 130
