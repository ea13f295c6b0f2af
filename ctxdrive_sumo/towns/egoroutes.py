"""Ego route sets in the CARLA Leaderboard route XML schema (SUMO network frame, metres).

A route is a seeded random walk over passenger edges (no edge twice, no U-turns), with the
lane to use on every edge chosen from the connections (left turns from the leftmost lane
that reaches the next edge, right turns from the rightmost; sometimes a voluntary lane
change on long multi-lane edges).  Key points are placed like the Leaderboard's sparse
routes: the start, the end, a point on the lane centre (>= 5 m from the lane ends) before
and after every junction where the route turns or changes lane, and one every ~80 m
otherwise.  Each key point must snap unambiguously to its lane within 10 m with no lane at
another height nearby, and sumolib's shortest path between consecutive key points must be
the intended edge sequence; otherwise the plan is rejected and another drawn.  The length is the
dense-plan arc length: lane lengths plus the internal lanes of the connections used.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from pathlib import Path

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.towns.roadgraph import RoadGraph

END_MARGIN_M = 6.0  # key points keep at least this far from the lane ends
LENGTH_SLACK = 0.02
TURN_WEIGHTS = {"s": 1.5, "l": 0.7, "r": 0.7}


@dataclass(frozen=True)
class RouteSetSpec:
    """What a route set must contain; lengths are dense-plan lengths (m)."""

    stem: str
    town: str
    count: int
    min_length_m: float
    max_length_m: float
    first_id: int = 0
    min_junctions: int = 1
    max_turns: int = 99
    min_signals: int = 0
    need_turns: bool = False  # at least one left and one right turn
    need_lane_change: bool = False
    elevated_ids: tuple[int, ...] = ()  # routes that must use the elevated road
    lane_change_prob: float = 0.3
    seed: int = 0


@dataclass
class Plan:
    """A route: edges, the lane used on each (arrival lane, exit lane), start/end pos."""

    edges: list[str]
    arrive: list[int]
    leave: list[int]
    start_pos: float
    end_pos: float
    length_m: float = 0.0
    turns: str = ""
    signals: int = 0
    junctions: int = 0
    lane_changes: int = 0


# -- random walk ------------------------------------------------------------------------
def _walk(g: RoadGraph, rng: random.Random, start: str, target_m: float) -> list[str] | None:
    """Random walk of at least ``target_m`` metres; the same turn twice running is rare."""
    edges, used = [start], {start}
    total, last_turn = g.length(start) / 2, "s"
    while total < target_m:
        cur = edges[-1]
        options = sorted(n for n in g.succ[cur] if n not in used)
        if not options:
            return None
        turns = [g.direction(cur, n) if g.is_decision(cur) else "s" for n in options]
        weights = [TURN_WEIGHTS.get(t, 0.5) * (0.25 if t == last_turn != "s" else 1.0)
                   for t in turns]
        k = rng.choices(range(len(options)), weights=weights)[0]
        edges.append(options[k])
        used.add(options[k])
        total += g.length(options[k])
        if g.is_decision(cur):
            last_turn = turns[k]
    return edges


def _change_cost(g: RoadGraph, eid: str, a: int, b: int, last: bool) -> float:
    """Cost of changing from lane ``a`` to ``b`` on ``eid``: dear on short edges."""
    if a == b:
        return 0.0
    length = g.length(eid)
    if last or length < 2 * END_MARGIN_M + 6:
        return math.inf
    return abs(a - b) * (1.0 + 40.0 / length)


def _future_costs(g: RoadGraph, edges: list[str]) -> list[dict[int, float]]:
    """cost[i][lane]: fewest (weighted) lane changes to finish when leaving edge i on lane."""
    n = len(edges)
    cost: list[dict[int, float]] = [{} for _ in range(n)]
    cost[-1] = {ln: 0.0 for ln in g.passenger_lanes(edges[-1])}
    for i in range(n - 2, -1, -1):
        nxt = edges[i + 1]
        for ln in g.lanes_to(edges[i], nxt):
            cost[i][ln] = min((_change_cost(g, nxt, c.to_lane, l2, i + 1 == n - 1) + f
                               for c in g.conns(edges[i], nxt, ln)
                               for l2, f in cost[i + 1].items()), default=math.inf)
    return cost


def _assign_lanes(g: RoadGraph, rng: random.Random, edges: list[str],
                  change_prob: float) -> tuple[list[int], list[int]] | None:
    """Arrival and exit lane on every edge (fewest lane changes, on the longest edges);
    with probability ``change_prob`` a free lane change on a long multi-lane edge."""
    n = len(edges)
    cost = _future_costs(g, edges)
    best0 = min(cost[0].values(), default=math.inf)
    if math.isinf(best0):
        return None
    first = rng.choice(sorted(ln for ln, c in cost[0].items() if c <= best0 + 1e-9))
    arrive, leave = [first], [first]
    for i in range(1, n):
        eid, last = edges[i], i == n - 1
        options = []
        for c in g.conns(edges[i - 1], eid, leave[-1]):
            for l2, f in cost[i].items():
                options.append((_change_cost(g, eid, c.to_lane, l2, last) + f, c.to_lane, l2))
        best = min(o[0] for o in options)
        if math.isinf(best):
            return None
        _, a, pick = rng.choice(sorted(o for o in options if o[0] <= best + 1e-9))
        if a == pick and not last and g.length(eid) > 70 and rng.random() < change_prob:
            alt = [o for o in options if o[1] == a and o[2] != a
                   and o[0] <= best + 1.0 + 40.0 / g.length(eid) + 1e-9]
            if alt:
                pick = rng.choice(sorted(alt))[2]
        arrive.append(a)
        leave.append(pick)
    return arrive, leave


def _measure(g: RoadGraph, p: Plan) -> None:
    total = 0.0
    for i, eid in enumerate(p.edges):
        ln = g.lane_length(eid, p.leave[i])
        lo = p.start_pos if i == 0 else 0.0
        hi = p.end_pos if i == len(p.edges) - 1 else ln
        total += hi - lo
        if i + 1 < len(p.edges):
            conns = g.conns(eid, p.edges[i + 1], p.leave[i])
            conn = next((c for c in conns if c.to_lane == p.arrive[i + 1]), conns[0])
            total += conn.via_length_m
            if g.is_decision(eid):
                p.junctions += 1
                d = g.direction(eid, p.edges[i + 1])
                p.turns += d if d in "lr" else "s"
                p.signals += g.node_type(eid) == "traffic_light"
        p.lane_changes += p.arrive[i] != p.leave[i]
    p.length_m = total


def make_plan(g: RoadGraph, rng: random.Random, spec: RouteSetSpec, starts: list[str],
              fringe: list[tuple[float, float]]) -> Plan | None:
    """One random plan meeting the length bounds (not yet the set's other constraints)."""
    target = rng.uniform(spec.min_length_m, spec.max_length_m)
    start = rng.choice(starts)
    edges = _walk(g, rng, start, target)
    if edges is None or len(edges) < 2:
        return None
    lanes = _assign_lanes(g, rng, edges, spec.lane_change_prob)
    if lanes is None:
        return None
    arrive, leave = lanes
    l0 = g.lane_length(start, leave[0])
    start_pos = rng.uniform(END_MARGIN_M, max(END_MARGIN_M, l0 - 2 * END_MARGIN_M))
    x, y, _, _ = g.point(start, leave[0], start_pos)
    if any(math.dist((x, y), f) < 30.0 for f in fringe):
        return None
    plan = Plan(edges, arrive, leave, start_pos, g.lane_length(edges[-1], leave[-1]) / 2)
    _measure(g, plan)
    excess = plan.length_m - target
    last = g.lane_length(edges[-1], leave[-1])
    plan.end_pos = min(last - END_MARGIN_M, max(END_MARGIN_M, plan.end_pos - excess))
    plan.junctions, plan.signals, plan.turns, plan.lane_changes = 0, 0, "", 0
    _measure(g, plan)
    slack = LENGTH_SLACK * (spec.max_length_m - spec.min_length_m)
    if not spec.min_length_m + slack <= plan.length_m <= spec.max_length_m - slack:
        return None  # a little inside the bounds: other planners' lane choices differ
    return plan


def accepts(spec: RouteSetSpec, p: Plan, elevated: bool, uses_elevated: bool) -> bool:
    """Whether a plan meets the route set's constraints."""
    turns = sum(t in "lr" for t in p.turns)
    if p.junctions < spec.min_junctions or turns > spec.max_turns or p.signals < spec.min_signals:
        return False
    if spec.need_turns and not ("l" in p.turns and "r" in p.turns):
        return False
    if spec.need_lane_change and p.lane_changes == 0:
        return False
    return uses_elevated == elevated if spec.elevated_ids else True


def start_edges(g: RoadGraph) -> list[str]:
    """Edges long enough to start on (key point >= END_MARGIN_M from both lane ends)."""
    return sorted(e for e in g.edges if g.length(e) >= 2 * END_MARGIN_M + 8 and g.succ[e])


def generate(g: RoadGraph, spec: RouteSetSpec,
             elevated_edges: set[str]) -> list[tuple[int, Plan, list]]:
    """``spec.count`` routes: (id, plan, key points)."""
    from ctxdrive_sumo.towns.keypoints import key_points  # local: keeps modules small

    rng = random.Random(f"{spec.town}:{spec.stem}:{spec.seed}")
    starts, fringe = start_edges(g), g.fringe_points()
    out: list[tuple[int, Plan, list]] = []
    seen: set[tuple] = set()  # edge sequence + start and end pos (10 m bins)
    for attempt in range(400 * spec.count + 2000):
        if len(out) == spec.count:
            break
        rid = spec.first_id + len(out)
        plan = make_plan(g, rng, spec, starts, fringe)
        key = (tuple(plan.edges), int(plan.start_pos // 10), int(plan.end_pos // 10)) \
            if plan is not None else None
        if plan is None or key in seen:
            continue
        uses = bool(elevated_edges.intersection(plan.edges))
        if not accepts(spec, plan, rid in spec.elevated_ids, uses):
            continue
        kps = key_points(g, plan)
        if kps is None:
            continue
        seen.add(key)
        out.append((rid, plan, kps))
    if len(out) < spec.count:
        raise ScenarioError(spec.stem, f"only {len(out)} of {spec.count} routes found")
    return out


def write(path: Path, town: str, routes: list[tuple[int, Plan, list]]) -> None:
    """Write the Leaderboard-schema route file (yaw in CARLA degrees: -heading)."""
    lines = ["<?xml version='1.0' encoding='UTF-8'?>", "<routes>"]
    for rid, plan, kps in routes:
        lines.append(f'    <route id="{rid}" town="{town}" length="{plan.length_m:.1f}">')
        for x, y, z, heading in kps:
            yaw = -math.degrees(heading)
            yaw = (yaw + 180.0) % 360.0 - 180.0
            lines.append(f'        <waypoint x="{x:.2f}" y="{y:.2f}" z="{z:.2f}" pitch="0.0" '
                         f'roll="0.0" yaw="{yaw:.1f}"/>')
        lines.append("    </route>")
    lines.append("</routes>")
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
