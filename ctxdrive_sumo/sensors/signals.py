"""Traffic-light geometry shared by the BEV and the cameras.

SUMO gives one state per *link* (one char of the light's state string per link
index), so one incoming lane can show red for its left turn and green straight
ahead.  We draw one stop-line strip per (incoming lane, direction group): the
region just before the lane's stop line is split across the lane width into one
sub-strip per direction, ordered like painted arrows (U-turn and left on the left,
straight in the middle, right on the right), and each sub-strip takes the state of
its links.  When all links agree (the usual case) this is one full-width strip.
Links of one group that disagree are merged to the most restrictive state.

State chars: 'r' red, 's' (stop, then go) and 'u' (red-yellow) count as red;
'y' yellow; 'G'/'g' green; 'o'/'O' (off) and lights missing from the snapshot are
not drawn.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numba
import numpy as np

from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.geometry import end_frame
from ctxdrive_sumo.world.map import WorldMap

#: Left-to-right order of SUMO link directions across a lane.
DIRECTION_ORDER = {"t": 0, "l": 1, "L": 2, "s": 3, "R": 4, "r": 5}

_STATE_CLASS = {"r": BevClass.RED_LIGHT, "s": BevClass.RED_LIGHT, "u": BevClass.RED_LIGHT,
                "y": BevClass.YELLOW_LIGHT,
                "G": BevClass.GREEN_LIGHT, "g": BevClass.GREEN_LIGHT}
_RESTRICTIVENESS = {BevClass.GREEN_LIGHT: 1, BevClass.YELLOW_LIGHT: 2, BevClass.RED_LIGHT: 3}
_CHAR_RANK = np.zeros(256, np.uint8)  # state byte -> restrictiveness (0: not drawn)
for _char, _cls in _STATE_CLASS.items():
    _CHAR_RANK[ord(_char)] = _RESTRICTIVENESS[_cls]
_RANK_CLASS = np.zeros(4, np.uint8)  # restrictiveness -> BevClass (0: not drawn)
for _cls, _rank in _RESTRICTIVENESS.items():
    _RANK_CLASS[_rank] = _cls


@dataclass(frozen=True, eq=False)
class LightStrips:
    """K stop-line strips, struct of arrays, world frame.

    Attributes:
        lane_ids: (K,) incoming lane of each strip.
        edge_ids: (K,) its edge.
        links: (K,) tuple of (tls_id, link_index) pairs the strip shows.
        stop_xy: (K, 2) centre of the strip's piece of the stop line, m.
        heading: (K, 2) unit driving direction at the stop line.
        left: (K, 2) unit normal to the left of the driving direction.
        half_width_m: (K,) half of the strip's width across the lane.
        z_m: (K,) elevation of the lane end.
    """

    lane_ids: tuple[str, ...]
    edge_ids: tuple[str, ...]
    links: tuple[tuple[tuple[str, int], ...], ...]
    stop_xy: np.ndarray
    heading: np.ndarray
    left: np.ndarray
    half_width_m: np.ndarray
    z_m: np.ndarray
    _memo: dict = field(default_factory=dict, repr=False)  # the link table; the last states and classes

    def __len__(self) -> int:
        return len(self.lane_ids)

    def _link_table(self) -> tuple:
        """(light ids, (L,) light of each link, (L,) its index in the state string, (K,) each strip's
        first link): every strip's links, strip after strip."""
        table = self._memo.get("links")
        if table is None:
            tls_ids = tuple(sorted({t for links in self.links for t, _ in links}))
            column = {t: i for i, t in enumerate(tls_ids)}
            flat = [(column[t], index) for links in self.links for t, index in links]
            first = np.cumsum([0] + [len(links) for links in self.links[:-1]]).astype(np.int64)
            arr = np.array(flat, dtype=np.int64).reshape(-1, 2)
            table = self._memo["links"] = (tls_ids, arr[:, 0], arr[:, 1], first)
        return table

    def polygons(self, length_m: float) -> np.ndarray:
        """(K, 4, 2) strip rectangles from the stop line back ``length_m`` along the lane."""
        back = self.heading * length_m
        side = self.left * self.half_width_m[:, None]
        s = self.stop_xy
        return np.stack([s + side, s + side - back, s - side - back, s - side], axis=1)


def light_strips(world: WorldMap) -> LightStrips:
    """The stop-line strips of every traffic-light-controlled incoming lane of ``world``."""
    rows = []
    for lane_id in sorted(world.links_from):
        links = [k for k in world.links_from[lane_id] if k.tls_id and k.tls_index >= 0]
        lane = world.lanes.get(lane_id)
        if not links or lane is None or len(lane.shape) < 2:
            continue
        groups: dict[int, list[tuple[str, int]]] = {}
        for k in links:
            groups.setdefault(DIRECTION_ORDER.get(k.direction, 3), []).append((k.tls_id, k.tls_index))
        end, heading, left = end_frame(lane.shape[:, :2])
        n = len(groups)
        part = lane.width_m / n
        for j, order in enumerate(sorted(groups)):
            lateral = lane.width_m / 2.0 - (j + 0.5) * part  # + is left
            rows.append((lane_id, lane.edge_id, tuple(groups[order]), end + left * lateral, heading, left,
                         part / 2.0, float(lane.shape[-1, 2])))
    if not rows:
        z = np.zeros((0, 2))
        return LightStrips((), (), (), z, z, z, np.zeros(0), np.zeros(0))
    cols = list(zip(*rows))
    return LightStrips(tuple(cols[0]), tuple(cols[1]), tuple(cols[2]), np.array(cols[3]), np.array(cols[4]),
                       np.array(cols[5]), np.array(cols[6], dtype=np.float64), np.array(cols[7]))


def state_class(tls_states: Mapping[str, str], links: tuple[tuple[str, int], ...]) -> int:
    """The BevClass a strip shows for these link states (most restrictive), 0 when unknown/off."""
    best, rank = 0, 0
    for tls_id, index in links:
        state = tls_states.get(tls_id)
        if state is None or index >= len(state):
            continue
        cls = _STATE_CLASS.get(state[index])
        if cls is not None and _RESTRICTIVENESS[cls] > rank:
            best, rank = int(cls), _RESTRICTIVENESS[cls]
    return best


def strip_classes(strips: LightStrips, tls_states: Mapping[str, str], which: np.ndarray) -> np.ndarray:
    """(len(which),) uint8 BevClass of strips ``which`` (indices) under ``tls_states``: what
    :func:`state_class` gives for each, from one vectorised pass over every strip, kept for the
    next call with equal states (the BEV and the cameras of a frame ask for the same ones)."""
    return all_strip_classes(strips, tls_states)[np.asarray(which, dtype=np.int64)]


def all_strip_classes(strips: LightStrips, tls_states: Mapping[str, str]) -> np.ndarray:
    """(K,) uint8 BevClass of every strip under ``tls_states`` (see :func:`state_class`); the
    returned array is shared with later calls: read it, do not write it."""
    memo = strips._memo.get("last")
    if memo is not None and memo[0] == tls_states:
        return memo[1]
    tls_ids, link_tls, link_index, first = strips._link_table()
    states = [tls_states.get(t) or "" for t in tls_ids]
    length = np.array([len(state) for state in states], dtype=np.int64)
    chars = np.frombuffer("".join(states).encode("latin-1", "replace"), dtype=np.uint8)  # one byte per char
    classes = _link_classes(chars, length, link_tls, link_index, first, _CHAR_RANK, _RANK_CLASS)
    strips._memo["last"] = (dict(tls_states), classes)
    return classes


@numba.njit(cache=True, nogil=True)
def _link_classes(chars: np.ndarray, length: np.ndarray, link_tls: np.ndarray, link_index: np.ndarray,
                  first: np.ndarray, char_rank: np.ndarray, rank_class: np.ndarray) -> np.ndarray:
    """(K,) uint8 class of each strip: of its links (``first[k]`` on, up to the next strip's), the
    most restrictive state char; ``chars``: the lights' state strings one after the other, light t
    ``length[t]`` chars long.  A link past its light's string shows nothing."""
    offset = np.empty(len(length), np.int64)
    total = 0
    for t in range(len(length)):
        offset[t], total = total, total + length[t]
    out = np.zeros(len(first), np.uint8)
    for s in range(len(first)):
        end = first[s + 1] if s + 1 < len(first) else len(link_tls)
        best = 0
        for k in range(first[s], end):
            t, i = link_tls[k], link_index[k]
            if i < length[t]:
                best = max(best, char_rank[chars[offset[t] + i]])
        out[s] = rank_class[best]
    return out
