"""Run hooks: the runner calls these; callbacks do all I/O (reports, frames, progress, video).

Every method has a no-op default, so a callback overrides only what it needs.
Callbacks must not mutate what they receive.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Sequence

if TYPE_CHECKING:  # imported for annotations only; keeps this module dependency-free
    from ctxdrive_sumo.agents.api import Observation
    from ctxdrive_sumo.control import Control
    from ctxdrive_sumo.routes import RoutePlan
    from ctxdrive_sumo.sim.snapshot import WorldSnapshot
    from ctxdrive_sumo.world.map import WorldMap


@dataclass(frozen=True)
class RunInfo:
    """What a whole evaluation run is: scenario, output folder, agent, seed, protocol, routes."""

    scenario: str  # scenario stem, e.g. "town05_long"
    scenario_path: Path
    out_dir: Path
    agent: str
    seed: int
    protocol: str  # "leaderboard-1.0" | "longest6"
    route_ids: tuple[str, ...]
    repetitions: int
    extra: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RouteStart:
    """A route (one repetition of it) that is about to be driven."""

    run: RunInfo
    route_id: str
    repetition: int
    index: int  # position in the run: 0 .. len(route_ids) * repetitions - 1
    plan: "RoutePlan"
    world: "WorldMap"
    timeout_s: float


@dataclass(frozen=True)
class StepInfo:
    """One tick: the snapshot judged, what the agent saw and did, and new monitor events."""

    route: RouteStart
    snapshot: "WorldSnapshot"
    observation: "Observation"
    control: "Control"
    events: Sequence[Any]  # monitor events raised at this tick
    route_completion_pct: float
    wall_time_s: float
    event: str = ""  # the type of the hazard event running at this tick ('' when none)


class Callback:
    """Base class of run hooks (see module docstring)."""

    def on_run_start(self, run: RunInfo) -> None:
        pass

    def on_route_start(self, route: RouteStart) -> None:
        pass

    def on_step(self, step: StepInfo) -> None:
        pass

    def on_route_end(self, route: RouteStart, record: Any) -> None:
        """``record`` is the finished route's record (monitor/ defines its type)."""

    def on_run_end(self, run: RunInfo, records: Sequence[Any]) -> None:
        pass
