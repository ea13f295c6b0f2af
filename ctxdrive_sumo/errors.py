"""Named exceptions.  The CLI turns a :class:`UserError` into one line on stderr and exit code 2."""

from __future__ import annotations

from pathlib import Path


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
