"""town05: an original squared-grid town in the spirit of CARLA Town05 (evaluation town).

7 north-south x 6 east-west grid lines, 680 m x 590 m.  Arterials (2 lanes per direction,
50 km/h) on the ring and on x = 220 / 460 and y = 240 / 460 / 590 (the ring), a boulevard
(3 lanes per direction) on x = 350, side streets (1 lane, 30 km/h) elsewhere.  Signalised
approaches on arterials get a 50 m left-turn bay (protected left phase).  An elevated road
(2 lanes per direction, 65 km/h, z = 7 m) runs north-south at x = 285 from the south ring to
the north ring and crosses over the streets y = 130, 240, 350 and 460 without junctions.
"""

from __future__ import annotations

from ctxdrive_sumo.towns.config import TownConfig
from ctxdrive_sumo.towns.egoroutes import RouteSetSpec
from ctxdrive_sumo.towns.grid import (ARTERIAL, BOULEVARD, ELEVATED, RAMP, SIDE,
                                      assign_junction_types, grid)
from ctxdrive_sumo.towns.netspec import SIGNAL, NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town05"
CARLA_TOWN = "Town05"
XS = [0, 110, 220, 350, 460, 570, 680]
YS = [0, 130, 240, 350, 460, 590]
ELEVATED_X = 285.0
ELEVATED_Z = 7.0
COLS = {0: ARTERIAL, 1: SIDE, 2: ARTERIAL, 3: BOULEVARD, 4: ARTERIAL, 5: SIDE, 6: ARTERIAL}
ROWS = {0: ARTERIAL, 1: SIDE, 2: ARTERIAL, 3: SIDE, 4: ARTERIAL, 5: ARTERIAL}


def build_spec() -> NetSpec:
    """The plain-XML description of town05."""
    spec = NetSpec(NAME, bay_length_m=50.0)
    ids = grid(spec, XS, YS, COLS.get, ROWS.get,
               skip=[((2, 0), (3, 0)), ((2, 5), (3, 5))])
    _elevated(spec, ids)
    assign_junction_types(spec, overrides={ids[(5, 3)]: SIGNAL})
    spec.add_left_turn_bays()
    return spec


def _elevated(spec: NetSpec, ids: dict[tuple[int, int], str]) -> None:
    """The ring segments x = 220..350 on y = 0 and y = 590 get a T with the elevated ramps."""
    x, z = ELEVATED_X, ELEVATED_Z
    for j, name in ((0, "south"), (5, "north")):
        y = YS[j]
        t = spec.node(f"EL_{name}_T", x, y)
        spec.road(ids[(2, j)], t.id, ARTERIAL, name="Ring")
        spec.road(t.id, ids[(3, j)], ARTERIAL, name="Ring")
    south_top = spec.node("EL_south_top", x, 110.0, z)
    north_top = spec.node("EL_north_top", x, 480.0, z)
    spec.road("EL_south_T", south_top.id, RAMP, name="Skyway ramp")
    spec.road(south_top.id, north_top.id, ELEVATED, name="Skyway")
    spec.road(north_top.id, "EL_north_T", RAMP, name="Skyway ramp")


CONFIG = TownConfig(
    name=NAME, carla_town=CARLA_TOWN, build_spec=build_spec, seed=5,
    traffic=TrafficParams(initial_vehicles=120, vehicle_period_s=3.0, initial_bikes=6,
                          bike_period_s=30.0, initial_persons=40, person_period_s=8.0, seed=5),
    obstacles=ObstacleStyle(lot_m=24.0, height_min_m=10.0, height_max_m=40.0),
    route_sets=(
        RouteSetSpec("town05_long", NAME, 10, 1000.0, 2000.0, first_id=16, min_junctions=6,
                     min_signals=4, need_turns=True, need_lane_change=True,
                     elevated_ids=(16, 19, 22, 25), seed=5),
        RouteSetSpec("town05_short", NAME, 30, 100.0, 500.0, first_id=0, min_junctions=1,
                     seed=5),
    ),
)
