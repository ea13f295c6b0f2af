"""town02: a compact residential town (CARLA Town02).

4 x 4 grid lines, 250 m x 250 m, side streets (one lane per direction, 30 km/h) with
sidewalks.  An all-way stop at the four-way junction, stop-controlled T-junctions,
two signalised T-junctions.
"""

from __future__ import annotations

from ctxdrive_sumo.towns.config import TownConfig, training_sets
from ctxdrive_sumo.towns.grid import SIDE, assign_junction_types, grid
from ctxdrive_sumo.towns.netspec import SIGNAL, NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town02"
XS = [0, 80, 170, 250]
YS = [0, 90, 160, 250]
SKIP = [((1, 2), (2, 2)), ((0, 1), (1, 1))]


def build_spec() -> NetSpec:
    """The plain-XML description of town02."""
    spec = NetSpec(NAME)
    grid(spec, XS, YS, lambda i: SIDE, lambda j: SIDE, skip=SKIP)
    assign_junction_types(spec, overrides={"J2_2": SIGNAL, "J1_0": SIGNAL})
    return spec


CONFIG = TownConfig(
    name=NAME, carla_town="Town02", build_spec=build_spec, seed=2,
    traffic=TrafficParams(initial_vehicles=40, vehicle_period_s=5.0, initial_bikes=3,
                          bike_period_s=60.0, initial_persons=25, person_period_s=12.0,
                          min_trip_m=150.0, seed=2),
    obstacles=ObstacleStyle(lot_m=18.0, height_min_m=5.0, height_max_m=12.0,
                            tree_spacing_m=11.0),
    route_sets=training_sets(NAME, tiny=250, short=120, long=12, seed=2),
)
