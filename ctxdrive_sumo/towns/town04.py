"""town04: a highway loop with on/off ramps around a small town (CARLA Town04).

The loop is a rounded rectangle 900 m x 600 m (corner radius 100 m) with two separate
carriageways of 2 lanes at 80 km/h and a 2 m median carrying a concrete wall.  Two
diamond-like interchanges (west and east, at y = 300): from each carriageway an off-ramp
climbs to a crossroad bridge (z = 7 m, 2 lanes per direction) over the highway and an
on-ramp leaves it; the bridge road descends into the town (signalised ramp terminal on the
town side).  The town inside the loop is a 5 x 3 grid of streets (1 lane, 40 km/h) with a
2-lane arterial on y = 300.
"""

from __future__ import annotations

from ctxdrive_sumo.towns.config import TownConfig, training_sets
from ctxdrive_sumo.towns.grid import (ARTERIAL, HIGHWAY, HW_RAMP, OVERPASS, STREET, arc,
                                      assign_junction_types, grid)
from ctxdrive_sumo.towns.netspec import PRIORITY, SIGNAL, Connection, NetSpec
from ctxdrive_sumo.towns.obstacles import ObstacleStyle
from ctxdrive_sumo.towns.traffic import TrafficParams

NAME = "town04"
W, H, R = 900.0, 600.0, 100.0
Z = 7.0
CROSS_Y = 300.0
TOWN_XS = [200, 325, 450, 575, 700]
TOWN_YS = [150, 300, 450]


def _carriageway(spec: NetSpec, tag: str, off: float, clockwise: bool) -> None:
    """One carriageway as a closed chain; ``off`` is the offset from the loop centre line."""
    d = -off if clockwise else off  # outward offset: the clockwise (inner) one sits inside
    xw, xe, ys, yn = 0.0 - d, W + d, 0.0 - d, H + d
    r = R + d
    pts = {  # node -> (x, y)
        "W0": (xw, R), "Wa": (xw, 160.0), "Wb": (xw, 440.0), "W1": (xw, H - R),
        "N0": (R, yn), "N1": (W - R, yn), "E1": (xe, H - R), "Eb": (xe, 440.0),
        "Ea": (xe, 160.0), "E0": (xe, R), "S1": (W - R, ys), "S0": (R, ys),
    }
    for key, (x, y) in pts.items():
        spec.node(f"{tag}_{key}", x, y)
    ring = ["W0", "Wa", "Wb", "W1", "N0", "N1", "E1", "Eb", "Ea", "E0", "S1", "S0"]
    arcs = {("W1", "N0"): (R, H - R, 180, 90), ("N1", "E1"): (W - R, H - R, 90, 0),
            ("E0", "S1"): (W - R, R, 0, -90), ("S0", "W0"): (R, R, 270, 180)}
    order = ring if clockwise else ring[::-1]
    for a, b in zip(order, order[1:] + order[:1]):
        key = (a, b) if (a, b) in arcs else (b, a)
        shape = None
        if key in arcs:
            cx, cy, a0, a1 = arcs[key]
            shape = arc(cx, cy, r, a0, a1) if (a, b) in arcs else arc(cx, cy, r, a1, a0)
        spec.oneway(f"{tag}_{a}", f"{tag}_{b}", HIGHWAY, shape=shape, name="Loop highway")


def _ramp(spec: NetSpec, frm: str, to: str, via: list[tuple[float, float, float]]) -> str:
    eid = f"ramp_{frm}_{to}"
    spec.oneway(frm, to, HW_RAMP, shape=via, name="Ramp", edge_id=eid)
    return eid


def _diverge(spec: NetSpec, main_in: str, main_out: str, ramp: str) -> None:
    spec.connections += [Connection(main_in, main_out, 0, 0), Connection(main_in, main_out, 1, 1),
                         Connection(main_in, ramp, 0, 0)]


def _merge(spec: NetSpec, main_in: str, main_out: str, ramp: str) -> None:
    spec.connections += [Connection(main_in, main_out, 0, 0), Connection(main_in, main_out, 1, 1),
                         Connection(ramp, main_out, 0, 0)]


def _interchange(spec: NetSpec, side: str, town_node: str) -> None:
    """Bridge over the highway at y = CROSS_Y with ramps to both carriageways."""
    s = -1.0 if side == "W" else 1.0
    x0 = 0.0 if side == "W" else W
    j_in = spec.node(f"X{side}_in", x0 - s * 70, CROSS_Y, Z, PRIORITY).id
    j_out = spec.node(f"X{side}_out", x0 + s * 70, CROSS_Y, Z, PRIORITY).id
    spec.road(j_out, j_in, OVERPASS, name=f"{side} bridge")
    spec.road(j_in, town_node, OVERPASS, name=f"{side} bridge road")
    ya, yb = (160.0, 440.0)
    # inner carriageway: clockwise = north on the west side, south on the east side
    first, second = ("Wa", "Wb") if side == "W" else ("Eb", "Ea")
    y1, y2 = (ya, yb) if side == "W" else (yb, ya)
    xi = x0 - s * 1.0
    off = _ramp(spec, f"I_{first}", j_in, [(xi - s * 30, y1 + (y2 - y1) * 0.18, 2.0),
                                           (xi - s * 60, y1 + (y2 - y1) * 0.36, 5.0)])
    on = _ramp(spec, j_in, f"I_{second}", [(xi - s * 60, y2 - (y2 - y1) * 0.36, 5.0),
                                           (xi - s * 30, y2 - (y2 - y1) * 0.18, 2.0)])
    prev_i, next_i = _neighbours("I", first, second, clockwise=True)
    _diverge(spec, f"{prev_i}_I_{first}", f"I_{first}_I_{second}", off)
    _merge(spec, f"I_{first}_I_{second}", f"I_{second}_{next_i}", on)
    # outer carriageway: counter-clockwise = south on the west side, north on the east
    first, second = ("Wb", "Wa") if side == "W" else ("Ea", "Eb")
    y1, y2 = (yb, ya) if side == "W" else (ya, yb)
    xo = x0 + s * 1.0
    off = _ramp(spec, f"O_{first}", j_out, [(xo + s * 30, y1 + (y2 - y1) * 0.18, 2.0),
                                            (xo + s * 60, y1 + (y2 - y1) * 0.36, 5.0)])
    on = _ramp(spec, j_out, f"O_{second}", [(xo + s * 60, y2 - (y2 - y1) * 0.36, 5.0),
                                            (xo + s * 30, y2 - (y2 - y1) * 0.18, 2.0)])
    prev_o, next_o = _neighbours("O", first, second, clockwise=False)
    _diverge(spec, f"{prev_o}_O_{first}", f"O_{first}_O_{second}", off)
    _merge(spec, f"O_{first}_O_{second}", f"O_{second}_{next_o}", on)


def _neighbours(tag: str, first: str, second: str, clockwise: bool) -> tuple[str, str]:
    ring = ["W0", "Wa", "Wb", "W1", "N0", "N1", "E1", "Eb", "Ea", "E0", "S1", "S0"]
    order = ring if clockwise else ring[::-1]
    i, j = order.index(first), order.index(second)
    return f"{tag}_{order[i - 1]}", f"{tag}_{order[(j + 1) % len(order)]}"


def build_spec() -> NetSpec:
    """The plain-XML description of town04."""
    spec = NetSpec(NAME, bay_length_m=40.0)
    _carriageway(spec, "I", 1.0, clockwise=True)
    _carriageway(spec, "O", 1.0, clockwise=False)
    ids = grid(spec, TOWN_XS, TOWN_YS, lambda i: STREET,
               lambda j: ARTERIAL if j == 1 else STREET, prefix="T")
    _interchange(spec, "W", ids[(0, 1)])
    _interchange(spec, "E", ids[(4, 1)])
    kinds = {n: PRIORITY for n in spec.nodes if n.startswith(("I_", "O_", "X"))}
    kinds.update({"XW_in": SIGNAL, "XE_in": SIGNAL})  # ramp terminals on the town side
    assign_junction_types(spec, overrides=kinds)
    spec.add_left_turn_bays()
    return spec


CONFIG = TownConfig(
    name=NAME, carla_town="Town04", build_spec=build_spec, seed=4,
    traffic=TrafficParams(initial_vehicles=110, vehicle_period_s=3.5, initial_bikes=3,
                          bike_period_s=60.0, initial_persons=20, person_period_s=12.0,
                          min_trip_m=600.0, seed=4),
    obstacles=ObstacleStyle(lot_m=22.0, height_min_m=6.0, height_max_m=20.0,
                            elevated_types=("overpass", "highway_ramp"), wall_edge_prefix="O_"),
    route_sets=training_sets(NAME, seed=4),
    elevated_types=("overpass",),
)
