"""What each town module declares: its generator, traffic, obstacle style and route sets."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ctxdrive_sumo.towns.egoroutes import RouteSetSpec
from ctxdrive_sumo.towns.netspec import NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams


@dataclass(frozen=True)
class TownConfig:
    """One town: ``build_spec`` makes its plain XML; ``route_sets`` map a sumocfg stem to
    the route-set spec written beside it as ``<stem>.routes.xml``."""

    name: str
    carla_town: str
    build_spec: Callable[[], NetSpec]
    traffic: TrafficParams
    obstacles: ObstacleStyle
    route_sets: tuple[RouteSetSpec, ...]
    seed: int = 0
    elevated_types: tuple[str, ...] = field(default=("elevated",))

    def __post_init__(self):
        stems = [r.stem for r in self.route_sets]
        if len(set(stems)) != len(stems):
            raise ValueError(f"{self.name}: duplicate route-set stems {stems}")
        for r in self.route_sets:
            if r.town != self.name:
                raise ValueError(f"{r.stem}: town {r.town} != {self.name}")


def training_sets(town: str, tiny: int = 300, short: int = 150, long: int = 15,
                  seed: int = 0) -> tuple[RouteSetSpec, ...]:
    """The paper's three kinds of training routes: tiny, short and long."""
    return (
        RouteSetSpec(f"{town}_train_tiny", town, tiny, 50.0, 150.0, 0, min_junctions=1,
                     max_turns=1, seed=seed),
        RouteSetSpec(f"{town}_train_short", town, short, 100.0, 500.0, 0, min_junctions=1,
                     seed=seed),
        RouteSetSpec(f"{town}_train_long", town, long, 1000.0, 2000.0, 0, min_junctions=4,
                     seed=seed),
    )
