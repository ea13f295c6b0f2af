"""town03: a town with a central roundabout and curved roads (CARLA Town03).

480 m x 480 m.  A ring road with rounded corners (radius 90 m, 2 lanes per direction),
two arterials crossing at a two-lane roundabout (radius 28 m), side streets (1 lane,
30 km/h) of which two have curved (S-shaped) sections.  Signalised where arterials meet,
all-way stops where side streets cross, stop signs where side streets meet the ring.
"""

from __future__ import annotations

import math

from ctxdrive_sumo.towns.config import TownConfig, training_sets
from ctxdrive_sumo.towns.grid import (ARTERIAL, SIDE, arc, assign_junction_types, grid,
                                      set_shape)
from ctxdrive_sumo.towns.netspec import NetSpec, RoadType
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town03"
L = [0, 90, 240, 390, 480]
TYPES = {0: ARTERIAL, 1: SIDE, 2: ARTERIAL, 3: SIDE, 4: ARTERIAL}
CX = CY = 240.0
R_ROUND = 28.0
ROUND2 = RoadType("roundabout", 2, 30 / 3.6, 6, sidewalk_width_m=2.0)
CORNERS = {  # removed corner node -> (neighbour a, neighbour b, arc centre, angles)
    (0, 0): ((1, 0), (0, 1), (90, 90), (270, 180)),
    (0, 4): ((0, 3), (1, 4), (90, 390), (180, 90)),
    (4, 4): ((3, 4), (4, 3), (390, 390), (90, 0)),
    (4, 0): ((4, 1), (3, 0), (390, 90), (0, -90)),
}


def build_spec() -> NetSpec:
    """The plain-XML description of town03."""
    spec = NetSpec(NAME, bay_length_m=45.0)
    skip = [((2, 1), (2, 2)), ((2, 2), (2, 3)), ((1, 2), (2, 2)), ((2, 2), (3, 2))]
    for c, (a, b, _, _) in CORNERS.items():
        skip += [(c, a), (c, b)]
    ids = grid(spec, L, L, TYPES.get, TYPES.get, skip=skip)
    for a, b, (cx, cy), (a0, a1) in CORNERS.values():
        spec.road(ids[a], ids[b], ARTERIAL, shape=arc(cx, cy, 90.0, a0, a1), name="Ring")
    _roundabout(spec, ids)
    _curves(spec, ids)
    assign_junction_types(spec)
    spec.add_left_turn_bays()
    return spec


def _roundabout(spec: NetSpec, ids: dict[tuple[int, int], str]) -> None:
    arms = {"S": (270, (2, 1)), "E": (0, (3, 2)), "N": (90, (2, 3)), "W": (180, (1, 2))}
    for key, (ang, _) in arms.items():
        a = math.radians(ang)
        spec.node(f"RB_{key}", CX + R_ROUND * math.cos(a), CY + R_ROUND * math.sin(a))
    order = ["S", "E", "N", "W"]
    for k, key in enumerate(order):  # counter-clockwise: right-hand traffic
        nxt = order[(k + 1) % 4]
        a0 = arms[key][0]
        spec.oneway(f"RB_{key}", f"RB_{nxt}", ROUND2,
                    shape=arc(CX, CY, R_ROUND, a0, a0 + 90, 15.0), name="Roundabout")
    for key, (_, ij) in arms.items():
        spec.road(ids[ij], f"RB_{key}", ARTERIAL)


def _curves(spec: NetSpec, ids: dict[tuple[int, int], str]) -> None:
    """S-curves on the side streets y = 390 (x 90..240) and x = 390 (y 90..240)."""
    pts = [(90 + 150 * t, 390 + 18 * math.sin(2 * math.pi * t), 0.0)
           for t in [k / 12 for k in range(1, 12)]]
    set_shape(spec, ids[(1, 3)], ids[(2, 3)], pts)
    pts = [(390 + 18 * math.sin(2 * math.pi * t), 90 + 150 * t, 0.0)
           for t in [k / 12 for k in range(1, 12)]]
    set_shape(spec, ids[(3, 1)], ids[(3, 2)], pts)


CONFIG = TownConfig(
    name=NAME, carla_town="Town03", build_spec=build_spec, seed=3,
    traffic=TrafficParams(initial_vehicles=80, vehicle_period_s=4.0, initial_bikes=5,
                          bike_period_s=40.0, initial_persons=30, person_period_s=10.0,
                          seed=3),
    obstacles=ObstacleStyle(lot_m=24.0, height_min_m=8.0, height_max_m=30.0),
    route_sets=training_sets(NAME, seed=3),
)
