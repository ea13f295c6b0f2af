"""town06: long multi-lane boulevards (CARLA Town06).

6 x 4 grid lines, 750 m x 390 m.  Two east-west boulevards (3 lanes per direction plus a
50 m left-turn bay, 50 km/h), arterials (2 lanes) on the ring and on x = 300 / 450, side
streets (1 lane, 30 km/h) elsewhere.  Signalised wherever a boulevard or arterial is
crossed, all-way stops where side streets meet.
"""

from __future__ import annotations

from ctxdrive_sumo.towns.config import TownConfig, training_sets
from ctxdrive_sumo.towns.grid import ARTERIAL, BOULEVARD, SIDE, assign_junction_types, grid
from ctxdrive_sumo.towns.netspec import NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town06"
XS = [0, 150, 300, 450, 600, 750]
YS = [0, 130, 260, 390]
COLS = {0: ARTERIAL, 1: SIDE, 2: ARTERIAL, 3: ARTERIAL, 4: SIDE, 5: ARTERIAL}
ROWS = {0: ARTERIAL, 1: BOULEVARD, 2: BOULEVARD, 3: ARTERIAL}


def build_spec() -> NetSpec:
    """The plain-XML description of town06."""
    spec = NetSpec(NAME, bay_length_m=50.0)
    grid(spec, XS, YS, COLS.get, ROWS.get, skip=[((1, 2), (1, 3)), ((4, 0), (4, 1))])
    assign_junction_types(spec)
    spec.add_left_turn_bays()
    return spec


CONFIG = TownConfig(
    name=NAME, carla_town="Town06", build_spec=build_spec, seed=6,
    traffic=TrafficParams(initial_vehicles=110, vehicle_period_s=3.0, initial_bikes=5,
                          bike_period_s=40.0, initial_persons=30, person_period_s=10.0,
                          seed=6),
    obstacles=ObstacleStyle(lot_m=26.0, height_min_m=10.0, height_max_m=45.0),
    route_sets=training_sets(NAME, seed=6),
)
