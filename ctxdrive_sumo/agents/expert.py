"""The privileged expert (autopilot): the default agent and the data-collection driver.

It reads the world snapshot, the dense route and the static map, and drives like a
careful human:

* lateral: pure pursuit at the rear axle on the dense route (``control/lateral.py``);
* speed: the lane's speed limit capped at ``cruise_speed_mps``, slower in junctions
  and curves (lateral-acceleration bound), and a comfortable braking profile to every
  stop point ahead;
* traffic lights: stops at the stop line on red and on yellow (unless it can no longer
  stop comfortably on yellow); never enters a junction on red;
* stop signs: comes to a full stop (< 0.1 m/s) at the line, then proceeds;
* right of way: at the next junction it waits while a vehicle approaches (or is on) a
  conflicting link that has priority over the ego's link by the net's right-of-way logic
  (SUMO's junction <request> bits; at traffic lights: while the ego's link is a minor
  green 'g' and the foe's link may go) — privileged knowledge, since SUMO traffic may not
  see an externally moved ego coming;
* vehicles and pedestrians: forecasts every nearby actor over ``hazard_horizon_s`` (at
  constant velocity; a vehicle turning across or against the ego's way on its circle) and
  brakes before the point where a forecast box would enter the ego's swept corridor along
  the route; follows a leader with a kinematic gap law. A vehicle
  coming from behind (its front behind the ego's rear, heading the ego's way) in the ego's
  path, or in the target lane while the ego changes lanes, is left to brake itself: braking
  for it never avoids it, and stopping half-way through a change blocks both lanes;
* lane changes: waits at the start of a planned change while a vehicle is beside the ego in
  the target lane or closes in there; a change counts as begun, and is driven through, only
  once the ego's box reaches over its own lane's edge (a change reached while braking for
  something else is checked again at the speed the ego then has).

All positions: world frame (SUMO network, metres); arc lengths ``s`` along the dense plan.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field

import numpy as np

from ctxdrive_sumo.agents.api import Agent, AgentRoute, Observation
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.control.lateral import PathTracker, PursuitConfig
from ctxdrive_sumo.monitor.geometry import Polyline
from ctxdrive_sumo.routes.plan import RoadOption
from ctxdrive_sumo.sim.dynamics import EgoVehicleSpec
from ctxdrive_sumo.sim.events import ACTOR_PREFIX as EVENT_ACTOR_PREFIX
from ctxdrive_sumo.sim.snapshot import ActorKind, WorldSnapshot

_RED = frozenset("rRu")
_YELLOW = frozenset("yY")
_PEDESTRIAN = int(ActorKind.PEDESTRIAN)  # a plain int: comparing numpy scalars with an IntEnum is slow
_COS_45 = math.cos(math.pi / 4)


@dataclass(frozen=True)
class ExpertConfig:
    """The expert's driving style (speeds m/s, accelerations m/s^2, distances m, times s)."""

    cruise_speed_mps: float = 8.0
    junction_speed_mps: float = 5.5
    max_lat_accel_mps2: float = 2.0
    accel_mps2: float = 1.5
    comfort_decel_mps2: float = 2.5
    hard_decel_mps2: float = 6.0  # the most it brakes for a yellow light before going through
    stop_margin_m: float = 1.0  # front bumper stops this far before a stop line
    gap_m: float = 2.5  # bumper-to-bumper gap kept to a stopped actor
    time_headway_s: float = 1.0
    hazard_horizon_s: float = 3.0
    hazard_step_s: float = 0.5
    lateral_margin_m: float = 0.4
    yield_window_s: float = 1.5  # a priority foe arriving within (ego clear time + this) is waited for
    deadlock_after_s: float = 20.0  # stop yielding to SUMO foes after waiting this long
    lane_change_gap_s: float = 3.0  # a car closing in on the target lane within this time is waited for
    pedestrian_caution_m: float = 2.0  # pedestrians this close to the corridor (beyond its edge) slow the ego
    pedestrian_caution_mps: float = 2.5  # ... to this speed where they are
    stop_sign_wait_s: float = 1.0  # standstill at a stop sign before proceeding
    preview_s: float = 0.5  # speed limits are met where the ego will be this much later
    hazard_period_ticks: int = 2  # forecast actors every this many ticks (10 Hz), reuse in between
    max_forecast_turn_rad: float = math.pi / 2  # a turning vehicle's forecast turns at most this far
    spec: EgoVehicleSpec = field(default_factory=EgoVehicleSpec)
    pursuit: PursuitConfig = field(default_factory=PursuitConfig)

    def __post_init__(self):
        if min(self.cruise_speed_mps, self.comfort_decel_mps2, self.accel_mps2, self.hazard_step_s) <= 0:
            raise ValueError("ExpertConfig speeds, accelerations and steps must be positive")


@dataclass(frozen=True)
class ExpertFlags:
    """Why the expert drives as it does at one tick (read-only; for data collection statistics).

    Attributes:
        junction: the ego's place on the route is inside a junction (an internal lane).
        light: a red or yellow light or a stop sign ahead is what slows or holds the ego.
        vehicle: a vehicle (a leader, a forecast crossing, a priority foe at the junction, traffic
            in the target lane of a lane change) is what slows or holds the ego.
        pedestrian: a pedestrian near or in the ego's corridor is what slows or holds the ego.

    "Slows or holds": that limit is the lowest of the tick and lies below the ego's speed (or
    the ego stands).  Several can be set at once when their limits are equal.
    """

    junction: bool = False
    light: bool = False
    vehicle: bool = False
    pedestrian: bool = False


def _interp(x: float, xp: list[float], fp: list[float]) -> float:
    """``np.interp`` for one point (same arithmetic, so the same result bit for bit)."""
    j = bisect.bisect_right(xp, x) - 1
    if j < 0:
        return fp[0]
    if j >= len(xp) - 1 or xp[j] == x:
        return fp[j]
    return (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j]) * (x - xp[j]) + fp[j]


class ExpertAgent(Agent):
    """Privileged rule-based driver (see module docstring)."""

    privileged = True

    def __init__(self, config: ExpertConfig | None = None):
        self.config = config or ExpertConfig()
        self._route: AgentRoute | None = None
        self._v_now = 0.0
        self._hazard_v: float | None = None
        self._hazard_ped = False  # whether a pedestrian set _hazard_v
        self._yaw_seen: tuple[int, dict[str, float]] = (-1, {})  # (tick, vehicle id -> yaw) of the last forecast
        self.flags = ExpertFlags()  # of the last run_step

    # -- route set-up ---------------------------------------------------------------------
    def set_route(self, route: AgentRoute) -> None:
        if route.dense is None or route.world is None:
            raise ValueError("the expert is privileged and needs the dense plan and the map")
        cfg, plan, world = self.config, route.dense, route.world
        self._route = route
        self._xy = plan.xyz[:, :2].copy()
        self._s = plan.s_m
        self._tracker = PathTracker(self._xy, self._s, cfg.spec, cfg.pursuit)
        speed = np.array([min(cfg.cruise_speed_mps, world.lanes[lid].speed_mps) for lid in plan.lane_ids])
        internal = np.array([world.lanes[lid].is_internal for lid in plan.lane_ids])
        self._internal = internal.tolist()
        speed = np.where(internal, np.minimum(speed, cfg.junction_speed_mps), speed)
        curvature = self._curvature(plan.yaw, plan.s_m)
        self._v_limit = np.minimum(speed, np.sqrt(cfg.max_lat_accel_mps2 / np.maximum(curvature, 1e-4)))
        self._v_limit2 = (self._v_limit ** 2).tolist()
        self._s_list = self._s.tolist()
        # junction entries, one per plan link: (s of the stop line, link)
        self._entries = [(float(plan.s_m[i]), link) for i, link in zip(plan.link_start_index, plan.links)]
        self._entry_s = [s for s, _ in self._entries]  # ascending: the plan meets its junctions in order
        self._exits = [float(plan.s_m[min(len(plan.s_m) - 1, i + self._link_len(plan, k))])
                       for k, i in enumerate(plan.link_start_index)]
        self._foes = [self._foe_links(world, link) for link in plan.links]
        self._stopped_at: set[int] = set()  # entries whose stop sign was honoured
        self._given_up: set = set()  # ("junction", k) / ("lane_change", j) where waiting deadlocked
        change = np.isin(plan.options, (RoadOption.CHANGELANELEFT, RoadOption.CHANGELANERIGHT))
        starts = np.flatnonzero(change & ~np.r_[False, change[:-1]])
        ends = np.flatnonzero(change & ~np.r_[change[1:], False])
        self._changes = [(float(plan.s_m[a]), float(plan.s_m[b]), plan.lane_ids[a]) for a, b in zip(starts, ends)]
        self._changing = change.tolist()
        self._change_geom = [self._change_frame(plan, world, a) for a in starts]
        self._change_s = [s0 for s0, _, _ in self._changes]
        self._x_list, self._y_list = self._xy[:, 0].tolist(), self._xy[:, 1].tolist()
        self._yaw_list = np.unwrap(plan.yaw).tolist()
        self._hazard_v: float | None = None
        self._hazard_ped = False
        self._yaw_seen = (-1, {})
        self.flags = ExpertFlags()
        self._stop_timer = 0.0
        self._wait_time = 0.0

    @staticmethod
    def _link_len(plan, k: int) -> int:
        start = int(plan.link_start_index[k])
        link = plan.links[k]
        n = start
        while n < len(plan.lane_ids) and plan.lane_ids[n] in link.via_lanes:
            n += 1
        return max(0, n - start)

    @staticmethod
    def _curvature(yaw: np.ndarray, s: np.ndarray, span_m: float = 4.0) -> np.ndarray:
        """|d yaw / d s| smoothed over about ``span_m`` (1/m)."""
        dyaw = np.abs(np.angle(np.exp(1j * np.diff(yaw))))
        ds = np.maximum(np.diff(s), 1e-3)
        k = np.concatenate([dyaw / ds, [0.0]])
        n = max(1, int(span_m))
        return np.convolve(k, np.ones(n) / n, mode="same")

    # -- per tick ---------------------------------------------------------------------------
    def run_step(self, obs: Observation) -> Control:
        snap = obs.privileged
        if snap is None or self._route is None:
            raise RuntimeError("the expert needs set_route() and a privileged observation")
        cfg = self.config
        ego = snap.ego
        s_ego = self._tracker.locate((ego.x, ego.y))
        v = max(0.0, ego.speed_mps)
        self._v_now = v
        s_front = s_ego + 0.5 * ego.length
        limits = [self._profile_speed(s_ego, v)]
        limits.append(self._light_and_stop_speed(snap, s_front, v))
        if snap.tick % cfg.hazard_period_ticks == 0 or self._hazard_v is None:
            self._hazard_v = self._actor_speed(snap, s_ego, s_front, v)
        limits.append(self._hazard_v)
        change_v, change_key = self._lane_change_speed(snap, s_ego, s_front, v)
        yield_v, wait_for = min(self._yield_speed(snap, s_front, v), (change_v, change_key), key=lambda t: t[0])
        self._wait_time = self._wait_time + snap.step_length_s if (v < 0.1 and yield_v < 0.1) else 0.0
        if self._wait_time >= cfg.deadlock_after_s:  # give up waiting here; the hazard check still guards
            self._given_up.add(wait_for)
            self._wait_time = 0.0
        limits.append(yield_v)
        target = max(0.0, min(limits))
        self.flags = self._flags(limits, target, v)
        if change_v < math.inf:  # waiting for a gap to change lanes: keep to the lane the plan leaves
            x, y, c, sn, _, _ = self._change_geom[change_key[1]]
            steer = self._tracker.steer_along_line((ego.x, ego.y), ego.yaw, v, x, y, c, sn)
        else:
            steer = self._tracker.steer((ego.x, ego.y), ego.yaw, v)
        return self._longitudinal(target, v, steer)

    def _flags(self, limits: list[float], target: float, v: float) -> ExpertFlags:
        """The :class:`ExpertFlags` of this tick from its speed limits (profile, light/stop, actors,
        yield/lane change); reads only, so the driving is unchanged."""
        low = min(limits)
        slows = target < v - 1e-3 or target < 0.05
        binds = [slows and lim == low for lim in limits]
        return ExpertFlags(junction=self._internal[self._tracker.index], light=binds[1],
                           vehicle=binds[3] or (binds[2] and not self._hazard_ped),
                           pedestrian=binds[2] and self._hazard_ped)

    def _profile_speed(self, s_ego: float, v: float) -> float:
        """Fastest speed now from which every limit ahead can be met at comfortable braking."""
        b = self.config.comfort_decel_mps2
        i0 = self._tracker.index
        i1 = max(i0 + 1, bisect.bisect_left(self._s_list, s_ego + v * v / (2 * b) + 10.0))
        lead, b2, best = v * self.config.preview_s, 2 * b, math.inf
        for s, v2 in zip(self._s_list[i0:i1], self._v_limit2[i0:i1]):
            d = s - s_ego - lead
            d = (d * b2 if d > 0.0 else 0.0) + v2
            if d < best:
                best = d
        return math.sqrt(best)

    def _stop_speed(self, distance_m: float) -> float:
        """Speed now from which the front stops within ``distance_m`` at comfortable braking,
        measured from where the ego will be after ``preview_s`` (so the speed law leads the car)."""
        if distance_m < 1.0:
            return 0.0  # hold: no creeping up to the line
        d = distance_m - self._v_now * self.config.preview_s
        return math.sqrt(2.0 * self.config.comfort_decel_mps2 * max(0.0, d))

    def _light_and_stop_speed(self, snap: WorldSnapshot, s_front: float, v: float) -> float:
        cfg = self.config
        first = bisect.bisect_left(self._entry_s, s_front - 0.5)  # the stop lines passed are committed
        for k, (s_line, link) in enumerate(self._entries[first:], start=first):
            if s_line - s_front > 80.0:
                break
            dist = s_line - cfg.stop_margin_m - s_front
            state = snap.tls_states.get(link.tls_id, "")[link.tls_index:link.tls_index + 1] if link.tls_id else ""
            if state and state in _RED:
                return self._stop_speed(dist)
            if state and state in _YELLOW:
                needed = v * v / (2 * max(dist, 0.1))
                return v if needed > cfg.hard_decel_mps2 else self._stop_speed(dist)
            if link.is_stop or state == "s":
                if k in self._stopped_at:
                    continue
                if v < 0.05 and dist < 3.0:
                    self._stop_timer += snap.step_length_s
                    if self._stop_timer >= cfg.stop_sign_wait_s:
                        self._stopped_at.add(k)
                        self._stop_timer = 0.0
                        continue
                return self._stop_speed(dist)
            # no light or sign here; CARLA's roads are cut into pieces joined by junctions that only
            # continue the lanes, so a light may stand a metre beyond one: look on, up to 80 m
        return math.inf

    def _foe_links(self, world, link) -> list:
        """Links of the same junction that conflict with ``link``, with the static yield bit."""
        junction = world.junctions.get(link.junction_id)
        if junction is None or link.junction_index < 0:
            return []
        return [(other, junction.must_yield(link.junction_index, other.junction_index))
                for other in world.links
                if other.junction_id == link.junction_id and other.from_lane != link.from_lane
                and junction.conflicts(link.junction_index, other.junction_index)]

    def _ego_yields(self, snap: WorldSnapshot, link, foe, static_yield: bool) -> bool:
        if not link.tls_id:
            return static_yield
        ego_state = snap.tls_states.get(link.tls_id, "G")[link.tls_index:link.tls_index + 1]
        foe_state = snap.tls_states.get(foe.tls_id, "r")[foe.tls_index:foe.tls_index + 1] if foe.tls_id else "O"
        if foe_state not in ("G", "g", "y", "Y", "O", "o"):
            return False  # the foe has red
        return ego_state not in ("G",) and (static_yield or foe_state == "G")

    def _yield_speed(self, snap: WorldSnapshot, s_front: float, v: float) -> float:
        """Stop before the next junction while a foe with priority approaches or is inside it."""
        cfg = self.config
        k = bisect.bisect_left(self._entry_s, s_front - 0.5)  # the next junction
        key = ("junction", k)
        if k == len(self._entries) or key in self._given_up or self._entries[k][0] - s_front > 50.0:
            return math.inf, None
        s_line, link = self._entries[k]
        actors = snap.actors
        # privileged: the cars of hazard events ignore lights and right of way, so they are yielded to always
        rogue = {i for i, aid in enumerate(actors.ids) if aid.startswith(EVENT_ACTOR_PREFIX)}
        foes = [(f, yes) for f, yes in ((f, self._ego_yields(snap, link, f, y)) for f, y in self._foes[k])
                if yes or rogue]
        if not foes:
            return math.inf, None
        lanes = {}
        for i, lane in enumerate(actors.lane_ids):
            lanes.setdefault(lane, []).append(i)
        dist = self._exits[k] - s_front + snap.ego.length
        a = cfg.accel_mps2
        t_clear = (-v + math.sqrt(v * v + 2 * a * dist)) / a  # accelerating through from the current speed
        world = self._route.world
        for foe, yes in foes:
            for i in (i for via in foe.via_lanes for i in lanes.get(via, ())):
                if yes or i in rogue:
                    return self._stop_speed(s_line - cfg.stop_margin_m - s_front), key  # a foe is inside
            length = world.lanes[foe.from_lane].length_m
            for i in lanes.get(foe.from_lane, ()):
                if actors.boxes[i][9] == _PEDESTRIAN or not (yes or i in rogue):  # a pedestrian on a shared
                    continue  # lane is no junction foe
                dist, speed = length - actors.lane_positions[i], actors.boxes[i][8]
                if speed < 0.5 and dist > 3.0:
                    continue  # waiting at its line (light, sign, or for us)
                if dist / max(speed, 0.5) < t_clear + cfg.yield_window_s:
                    return self._stop_speed(s_line - cfg.stop_margin_m - s_front), key
        return math.inf, None

    def _lane_change_speed(self, snap: WorldSnapshot, s_ego: float, s_front: float, v: float):
        """Wait before a planned lane change while a vehicle is beside the ego in the target lane,
        or closes in on it from behind there within ``lane_change_gap_s``; once begun (the ego's
        box over its own lane's edge), a change is driven through (stopping half-way would block
        both lanes).  Until then the ego may be past the change's start (it slowed there for
        something else): it then holds where it is, still in its own lane.  While it waits it
        steers along the lane it would leave (``run_step``), not along the plan's shift into the
        target lane, which would carry it across the lane edge as it brakes."""
        j = bisect.bisect_right(self._change_s, s_ego)  # the next change whose start is ahead of the centre
        if j > 0 and s_ego < self._changes[j - 1][1] and not self._change_begun(snap.ego, j - 1):
            j -= 1  # the centre is past its start, the box still in its own lane
        key = ("lane_change", j)  # a change already begun is finished, never halted half-way
        if j == len(self._changes) or key in self._given_up or self._changes[j][0] - s_front > 40.0:
            return math.inf, None
        s0, s1, lane = self._changes[j]
        actors, ego, cfg = snap.actors, snap.ego, self.config
        idx = [i for i, lid in enumerate(actors.lane_ids) if lid == lane and actors.boxes[i][9] != _PEDESTRIAN]
        if not idx:
            return math.inf, None
        lo = bisect.bisect_left(self._s_list, s_ego - 40.0)
        hi = bisect.bisect_left(self._s_list, s1 + 20.0) + 1
        if hi - lo < 2:
            return math.inf, None
        poly = Polyline(self._x_list[lo:hi], self._y_list[lo:hi], self._s_list[lo:hi])
        i0, i1 = bisect.bisect_left(self._s_list, s0), bisect.bisect_left(self._s_list, s1)
        v_change = min(v, float(np.min(self._v_limit[i0:max(i1, i0 + 1)])))  # it may slow down while changing
        for i in idx:
            sa, _, _ = poly.project(*actors.boxes[i][:2])
            half = 0.5 * (ego.length + actors.boxes[i][3]) + cfg.gap_m
            ahead, v_a = sa - s_ego, actors.boxes[i][8]
            beside = -half < ahead < half + max(0.0, v - v_a) * cfg.lane_change_gap_s
            closing = ahead <= -half and (v_a - v_change) * cfg.lane_change_gap_s > -ahead - half
            if beside or closing:
                return self._stop_speed(s0 - s_front), key
        return math.inf, None

    @staticmethod
    def _change_frame(plan, world, a: int) -> tuple[float, float, float, float, float, float]:
        """Where the lane change starting at plan point ``a`` leaves its lane: (x, y, cos, sin of the old
        lane's heading there, +1 left / -1 right, half the old lane's width m); world frame."""
        back = max(a - 1, 0)
        yaw = float(plan.yaw[back])
        side = 1.0 if plan.options[a] == RoadOption.CHANGELANELEFT else -1.0
        half = 0.5 * world.lanes[plan.lane_ids[back]].width_m
        return float(plan.xyz[a, 0]), float(plan.xyz[a, 1]), math.cos(yaw), math.sin(yaw), side, half

    def _change_begun(self, ego, j: int) -> bool:
        """Whether the ego's box (centre, yaw: world frame) reaches over the edge of the lane that
        change ``j`` leaves, toward the target lane (the old lane taken as straight near the start)."""
        x, y, c, s, side, half = self._change_geom[j]
        toward = side * ((ego.y - y) * c - (ego.x - x) * s)
        rel = ego.yaw - math.atan2(s, c)
        reach = 0.5 * ego.width * abs(math.cos(rel)) + 0.5 * ego.length * abs(math.sin(rel))
        return toward + reach > half

    def _turn_rates(self, snap: WorldSnapshot) -> list[float]:
        """Each actor's yaw rate (rad/s) since the last forecast, 0 for pedestrians, for actors not seen
        then, and below 0.05 rad/s (a vehicle keeping its lane); at most 1 rad/s."""
        actors, (tick0, seen) = snap.actors, self._yaw_seen
        now = {aid: box[2] for aid, box in zip(actors.ids, actors.boxes) if box[9] != _PEDESTRIAN}
        self._yaw_seen = (snap.tick, now)
        dt = (snap.tick - tick0) * snap.step_length_s
        if not seen or not 0 < dt <= 2 * self.config.hazard_period_ticks * snap.step_length_s:
            return [0.0] * len(actors)
        rates = []
        for aid in actors.ids:
            w = 0.0
            if aid in now and aid in seen:
                w = math.remainder(now[aid] - seen[aid], math.tau) / dt
                w = 0.0 if abs(w) < 0.05 else max(-1.0, min(1.0, w))
            rates.append(w)
        return rates

    def _forecast(self, x: float, y: float, yaw: float, speed: float, w: float, t: float) -> tuple[float, float, float]:
        """Where an actor at (x, y, yaw) moving at ``speed`` and turning at ``w`` rad/s is after ``t`` s:
        (x, y, yaw) on a circle until it has turned ``max_forecast_turn_rad``, straight on after that."""
        if w == 0.0:
            return x + speed * t * math.cos(yaw), y + speed * t * math.sin(yaw), yaw
        cap = self.config.max_forecast_turn_rad
        turn = max(-cap, min(cap, w * t))
        r = speed / w
        yaw1 = yaw + turn
        x1, y1 = x + r * (math.sin(yaw1) - math.sin(yaw)), y - r * (math.cos(yaw1) - math.cos(yaw))
        rest = speed * (t - turn / w)  # after the turn's end
        return x1 + rest * math.cos(yaw1), y1 + rest * math.sin(yaw1), yaw1

    def _actor_speed(self, snap: WorldSnapshot, s_ego: float, s_front: float, v: float) -> float:
        """Speed limit from actors forecast into the ego's corridor along the route: pedestrians and
        vehicles that keep their heading at constant velocity; a turning vehicle (a yaw rate since the
        last forecast) that crosses or meets the ego's way (heading over 45 degrees off the ego's) on
        its circle, up to a quarter turn."""
        cfg, actors, ego = self.config, snap.actors, snap.ego
        self._hazard_ped = False
        rates = self._turn_rates(snap)
        if len(actors) == 0:
            return math.inf
        reach = max(25.0, v * cfg.hazard_horizon_s + v * v / (2 * cfg.comfort_decel_mps2) + 10.0)
        i0 = self._tracker.index
        i1 = min(len(self._s_list), bisect.bisect_left(self._s_list, s_ego + reach) + 1)
        if i1 - i0 < 2:
            return math.inf
        step = 2 if i1 - i0 > 4 else 1  # ~2 m spacing is plenty
        xs, ys = self._x_list[i0:i1:step], self._y_list[i0:i1:step]
        poly = None  # built for the first actor that needs it
        x_lo, x_hi, y_lo, y_hi = min(xs) - 12.0, max(xs) + 12.0, min(ys) - 12.0, max(ys) + 12.0  # coarse box
        horizon, n_times = cfg.hazard_horizon_s, math.ceil((cfg.hazard_horizon_s + 1e-9) / cfg.hazard_step_s)
        half_ego = 0.5 * ego.width
        ex, ey = math.cos(ego.yaw), math.sin(ego.yaw)
        rear, changing = -0.5 * ego.length, self._changing[i0]
        limit = ped_s = math.inf  # ped_s: nearest pedestrian (forecast) near the corridor ahead
        for (x, y, yaw, length, width, _, _, radius, speed, kind), w in zip(actors.boxes, rates):
            if not (x_lo < x < x_hi and y_lo < y < y_hi):
                continue
            is_ped = kind == _PEDESTRIAN
            hx, hy = math.cos(yaw), math.sin(yaw)
            if not is_ped and hx * ex + hy * ey > 0.7 and (x - ego.x) * ex + (y - ego.y) * ey + 0.5 * length < rear:
                lateral = abs((y - ego.y) * ex - (x - ego.x) * ey)
                if changing or lateral < half_ego + 0.5 * width + cfg.lateral_margin_m:
                    continue  # coming from behind in the ego's path or its target lane: it must brake
            if w and hx * ex + hy * ey > _COS_45:
                w = 0.0  # going the ego's way: a turn beside the ego is forecast straight (braking for a
                # vehicle that converges alongside never avoids it)
            poly = poly or Polyline(xs, ys, self._s_list[i0:i1:step])
            # exact skip: no forecast point (all within half the path's length of its midpoint, the path
            # being straight or an arc and a straight) comes near the corridor
            travel = speed * horizon
            near_m = half_ego + max(radius + cfg.lateral_margin_m, cfg.pedestrian_caution_m if is_ped else 0.0)
            mx, my, _ = self._forecast(x, y, yaw, speed, w, 0.5 * horizon)
            if poly.distance_lower_bound(mx, my) - 0.5 * travel > near_m + 1e-6:
                continue
            half_len, half_wid, decided = 0.5 * length, 0.5 * width, False
            for k in range(n_times):
                t = k * cfg.hazard_step_s
                fx, fy, f_yaw = self._forecast(x, y, yaw, speed, w, t)
                s, dist, _ = poly.project(fx, fy)
                rel = f_yaw - _interp(s, self._s_list, self._yaw_list)
                if is_ped and dist < half_ego + cfg.pedestrian_caution_m and s > s_front - 1.0:
                    ped_s = min(ped_s, s)
                c, sn = abs(math.cos(rel)), abs(math.sin(rel))
                if decided or not (dist < half_ego + (sn * half_len + c * half_wid) + cfg.lateral_margin_m
                                   and s_front - 0.5 < s < poly.s[-1] - 1e-6):
                    continue
                decided = True  # the first forecast inside the corridor decides
                along = c * half_len + sn * half_wid
                gap = s - along - s_front - cfg.gap_m
                if k == 0:
                    v_par = speed * math.cos(rel)
                    if v_par > 0.5 and c > 0.7:  # a leader: keep a time gap
                        new = math.sqrt(max(0.0, v_par * v_par + 2 * cfg.comfort_decel_mps2 *
                                            (gap - cfg.time_headway_s * v)))
                    else:
                        new = self._stop_speed(gap)
                elif max(0.0, s - along - s_front) / max(v, 1.0) > t - 1.5:  # it gets there before the ego
                    new = self._stop_speed(gap)
                else:
                    new = math.inf
                if new < limit:  # min(limit, new), noting who set it
                    limit, self._hazard_ped = new, is_ped
                if not is_ped:
                    break  # pedestrians go on feeding ped_s
        if ped_s < math.inf:  # pedestrians change their mind faster than a car can stop
            b = cfg.comfort_decel_mps2
            new = math.sqrt(cfg.pedestrian_caution_mps ** 2 +
                            2 * b * max(0.0, (ped_s - s_front) - self._v_now * cfg.preview_s))
            if new < limit:
                limit, self._hazard_ped = new, True
        return limit

    def _longitudinal(self, target: float, v: float, steer: float) -> Control:
        cfg, spec = self.config, self.config.spec
        if target < 0.05 and v < 0.5:
            return Control.clipped(steer=steer, throttle=0.0, brake=1.0)
        accel = min(max((target - v) / cfg.preview_s, -spec.max_brake_mps2), cfg.accel_mps2)
        resist = spec.rolling_mps2 + spec.drag_per_m * v * v if v > 0 else 0.0
        if accel >= -resist:
            return Control.clipped(steer=steer, throttle=(accel + resist) / spec.max_accel_mps2, brake=0.0)
        return Control.clipped(steer=steer, throttle=0.0, brake=(-accel - resist) / spec.max_brake_mps2)
