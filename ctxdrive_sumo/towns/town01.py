"""town01: a small town of one-lane-per-direction streets and T-junctions (CARLA Town01).

5 x 4 grid lines, 400 m x 320 m, streets 40 km/h with sidewalks.  Four segments are left
out so most junctions are T-junctions; most are signalised, a few are stop-controlled.
"""

from __future__ import annotations

from ctxdrive_sumo.towns.config import TownConfig, training_sets
from ctxdrive_sumo.towns.grid import STREET, assign_junction_types, grid
from ctxdrive_sumo.towns.netspec import SIGNAL, NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town01"
XS = [0, 100, 210, 320, 400]
YS = [0, 110, 200, 320]
SKIP = [((1, 1), (1, 2)), ((3, 1), (3, 2)), ((2, 2), (2, 3)), ((2, 0), (2, 1))]
SIGNALS = ["J1_1", "J1_2", "J2_1", "J3_1", "J3_2", "J0_1", "J4_2", "J2_2"]


def build_spec() -> NetSpec:
    """The plain-XML description of town01."""
    spec = NetSpec(NAME)
    grid(spec, XS, YS, lambda i: STREET, lambda j: STREET, skip=SKIP)
    assign_junction_types(spec, overrides={n: SIGNAL for n in SIGNALS})
    return spec


CONFIG = TownConfig(
    name=NAME, carla_town="Town01", build_spec=build_spec, seed=1,
    traffic=TrafficParams(initial_vehicles=60, vehicle_period_s=5.0, initial_bikes=4,
                          bike_period_s=40.0, initial_persons=30, person_period_s=10.0,
                          min_trip_m=200.0, seed=1),
    obstacles=ObstacleStyle(lot_m=20.0, height_min_m=6.0, height_max_m=16.0),
    route_sets=training_sets(NAME, seed=1),
)
