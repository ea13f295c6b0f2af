"""Sparse Leaderboard-style key points for a route plan (SUMO network frame, metres).

See :mod:`ctxdrive_sumo.towns.egoroutes` for the placement rules.  A key point is
(edge index in the plan, SUMO lane index, position along the lane in m); the output is
(x, y, z, heading_rad) per key point.
"""

from __future__ import annotations

from dataclasses import dataclass

from ctxdrive_sumo.towns.roadgraph import RoadGraph

MARGIN_M = 6.0       # distance of a key point from the lane ends
NEAR_JUNCTION_M = 8.0
SPACING_M = 80.0


@dataclass
class KeyPoint:
    idx: int      # index into plan.edges
    lane: int
    pos: float    # metres along the lane
    required: bool


def _edge_offsets(g: RoadGraph, plan) -> list[float]:
    """Route distance (m) of position 0 of every plan edge, measured from edge 0 pos 0."""
    offs, acc = [], 0.0
    for i, eid in enumerate(plan.edges):
        offs.append(acc)
        acc += g.lane_length(eid, plan.leave[i])
        if i + 1 < len(plan.edges):
            conns = g.conns(eid, plan.edges[i + 1], plan.leave[i])
            acc += next((c.via_length_m for c in conns if c.to_lane == plan.arrive[i + 1]),
                        conns[0].via_length_m)
    return offs


def _required(g: RoadGraph, plan) -> list[KeyPoint]:
    n = len(plan.edges)
    kps = [KeyPoint(0, plan.arrive[0], plan.start_pos, True)]
    for i, eid in enumerate(plan.edges):
        length = g.lane_length(eid, plan.leave[i])
        turn_out = i + 1 < n and g.is_decision(eid) and \
            g.direction(eid, plan.edges[i + 1]) in "lr"
        turn_in = i > 0 and g.is_decision(plan.edges[i - 1]) and \
            g.direction(plan.edges[i - 1], eid) in "lr"
        change = plan.arrive[i] != plan.leave[i]
        lo = plan.start_pos if i == 0 else 0.0
        hi = plan.end_pos if i == n - 1 else length
        if (turn_in or change) and i > 0:
            pos = min(NEAR_JUNCTION_M, length / 2)
            if lo + 1.0 < pos < hi - 1.0 and pos >= MARGIN_M:
                kps.append(KeyPoint(i, plan.arrive[i], pos, True))
        if (turn_out or change) and i < n - 1:
            pos = max(length - NEAR_JUNCTION_M, length / 2)
            if change and pos < MARGIN_M + 3.0:
                return []  # lane change on an edge too short to mark it
            if lo + 1.0 < pos <= length - MARGIN_M:
                kps.append(KeyPoint(i, plan.leave[i], pos, True))
            elif change:
                return []
    kps.append(KeyPoint(n - 1, plan.arrive[-1], plan.end_pos, True))
    return kps


def _fill(g: RoadGraph, plan, kps: list[KeyPoint], offs: list[float]) -> list[KeyPoint]:
    """Add a key point wherever consecutive ones are more than SPACING_M apart."""
    out = [kps[0]]
    for nxt in kps[1:]:
        prev = out[-1]
        d0, d1 = offs[prev.idx] + prev.pos, offs[nxt.idx] + nxt.pos
        k = int((d1 - d0) // SPACING_M)
        for m in range(1, k + 1):
            cand = _at_distance(g, plan, offs, d0 + m * (d1 - d0) / (k + 1),
                                out[-1].idx, nxt.idx)
            if cand is not None and (out[-1].idx, out[-1].pos + 1.0) < (cand.idx, cand.pos) \
                    < (nxt.idx, nxt.pos - 1.0):
                out.append(cand)
        out.append(nxt)
    return out


def _at_distance(g: RoadGraph, plan, offs: list[float], d: float, lo_idx: int,
                 hi_idx: int) -> KeyPoint | None:
    """A fill point near route distance ``d`` on an edge of index lo_idx..hi_idx that is
    long enough (short edges such as turn-bay stubs are skipped for a neighbour)."""
    i0 = max(k for k, o in enumerate(offs) if o <= d)
    for i in sorted(range(lo_idx, hi_idx + 1), key=lambda k: (abs(k - i0), k)):
        eid = plan.edges[i]
        length = g.lane_length(eid, plan.leave[i])
        lo = max(MARGIN_M, plan.start_pos + 1 if i == 0 else 0.0)
        hi = min(length - MARGIN_M, plan.end_pos - 1 if i == len(plan.edges) - 1 else length)
        if hi <= lo:
            continue
        pos = min(max(d - offs[i], lo), hi)
        # on an edge with a lane change: the arrival lane in its first half, the exit lane after
        lane = plan.arrive[i] if pos < length / 2 else plan.leave[i]
        return KeyPoint(i, lane, pos, False)
    return None


def _snap_ok(g: RoadGraph, plan, kp: KeyPoint, lo: float, hi: float) -> bool:
    """Move ``kp`` within (lo, hi) metres along its lane until it snaps unambiguously."""
    eid = plan.edges[kp.idx]
    base = kp.pos
    for shift in [0.0] + [s * sign for s in range(3, 400, 3) for sign in (1, -1)]:
        pos = base + shift
        if not lo < pos < hi:
            continue
        x, y, z, _ = g.point(eid, kp.lane, pos)
        if g.snaps_to(x, y, z, eid, kp.lane):
            kp.pos = pos
            return True
    return False


def _bounds(g: RoadGraph, plan, kps: list[KeyPoint], k: int) -> tuple[float, float]:
    kp = kps[k]
    length = g.lane_length(plan.edges[kp.idx], kp.lane)
    lo, hi = MARGIN_M - 1e-6, length - MARGIN_M + 1e-6
    if k == 0 or k == len(kps) - 1:
        lo = hi = None
    for other in (kps[k - 1] if k > 0 else None, kps[k + 1] if k + 1 < len(kps) else None):
        if other is not None and other.idx == kp.idx and lo is not None:
            if other.pos < kp.pos:
                lo = max(lo, other.pos + 1.0)
            else:
                hi = min(hi, other.pos - 1.0)
    if lo is None:
        return kp.pos - 1e-3, kp.pos + 1e-3
    return lo, hi


def key_points(g: RoadGraph, plan) -> list[tuple[float, float, float, float]] | None:
    """Key points of ``plan`` as (x, y, z, heading_rad), or None if it cannot be marked."""
    req = _required(g, plan)
    if not req:
        return None
    req.sort(key=lambda kp: (kp.idx, kp.pos))
    offs = _edge_offsets(g, plan)
    kps = _fill(g, plan, req, offs)
    checked: list[KeyPoint] = []
    for k, kp in enumerate(kps):
        lo, hi = _bounds(g, plan, kps, k)
        if _snap_ok(g, plan, kp, lo, hi):
            checked.append(kp)
        elif kp.required:
            return None
    if not _paths_ok(g, plan, checked):
        return None
    return [g.point(plan.edges[kp.idx], kp.lane, kp.pos) for kp in checked]


def _paths_ok(g: RoadGraph, plan, kps: list[KeyPoint]) -> bool:
    for a, b in zip(kps, kps[1:]):
        if a.idx == b.idx:
            if b.pos <= a.pos:
                return False
            continue
        want = plan.edges[a.idx:b.idx + 1]
        if g.shortest_path(want[0], want[-1]) != want:
            return False
    return True
