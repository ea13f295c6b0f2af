"""Hazard events scripted in SUMO: the actors of the Leaderboard's scenario types, added, moved
and removed through the session's SUMO API as the ego reaches each event's trigger.

An :class:`EventDirector` drives the events attached to one route
(:class:`~ctxdrive_sumo.events.spec.RouteEvent`).  Once per tick, after the ego's pose is handed
to SUMO and before SUMO steps, :meth:`EventDirector.update` advances every event; each event

* *prepares* (adds its standing actors, e.g. a parked car and the pedestrian behind it) when the
  ego is ``PREPARE_BEFORE_M`` before the trigger along the route;
* *starts* when the ego's route position comes within ``TRIGGER_DISTANCE_M`` of the trigger
  (LB1 ``scenario_trigger_distance`` = 1.5 m);
* is *completed* when its script has run (its actors then go back to SUMO or are removed).

Event actors have ids ``ctxdrive_event.<event id>.<role>`` (:data:`ACTOR_PREFIX`).  Vehicles that
drive (a leader that brakes hard, a car that runs the red light) are SUMO vehicles, with speed
and lane-change modes set where the event needs rules broken.  Actors that stand beside the lanes
or cross them (a parked car, a pedestrian, a cyclist) are scripted here: SUMO reports nothing off
its lanes, so the director hands their poses to the session as extra snapshot rows
(:meth:`EventDirector.extra_rows`); sensors, monitor and contact model see them like any actor,
and background traffic does not.  Everything is a function of the route, the ego's motion and
the seed.

Frames: world = SUMO network frame (x east, y north, m); yaw rad CCW from east; arc lengths
``s`` along the route's dense plan, m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import shapely

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.frames import centre_to_front, yaw_to_sumo_angle

ACTOR_PREFIX = "ctxdrive_event."
#: the role of DynamicObjectCrossing's parked car: CARLA spawns a static prop there, so the monitor
#: scores a collision with it as one with the layout (:func:`is_static_prop`)
PARKED_ROLE = "parked"
TRIGGER_DISTANCE_M = 1.5
PREPARE_BEFORE_M = 45.0
EVENT_TIMEOUT_S = 40.0  # an event not completed this long after its start is completed anyway
#: SUMO speed mode of a crossing car: its acceleration and deceleration limits kept; red lights, right
#: of way and safe gaps ignored (it is placed on a free approach lane, see _free_foe)
_RUN_RED_SPEED_MODE = 38


def is_static_prop(actor_id: str) -> bool:
    """Whether ``actor_id`` is a scripted actor that stands for one of CARLA's static props (the
    parked car of DynamicObjectCrossing)."""
    return actor_id.startswith(ACTOR_PREFIX) and actor_id.endswith("." + PARKED_ROLE)


@dataclass
class EventState:
    """What happened to one event on this drive (see :meth:`EventDirector.outcomes`)."""

    event: object  # RouteEvent
    phase: str = "waiting"  # waiting -> prepared -> started -> completed
    start_tick: int = -1
    end_tick: int = -1
    note: str = ""
    actors: list = field(default_factory=list)
    data: dict = field(default_factory=dict)


class _Route:
    """The dense plan as plain lists, with the ego's position along it."""

    def __init__(self, plan, world):
        self.plan, self.world = plan, world
        self.xy = plan.xyz[:, :2]
        self.s = plan.s_m
        self.index = 0

    def locate(self, x: float, y: float) -> float:
        """The ego's arc length: nearest plan point in a window ahead of the last one."""
        lo, hi = max(0, self.index - 5), min(len(self.s), self.index + 60)
        d = np.hypot(self.xy[lo:hi, 0] - x, self.xy[lo:hi, 1] - y)
        self.index = lo + int(np.argmin(d))
        return float(self.s[self.index])

    def at(self, s_m: float) -> tuple[int, float, float, float]:
        """(index, x, y, yaw) of the plan point at arc length ``s_m`` (clipped to the plan)."""
        i = int(min(len(self.s) - 1, np.searchsorted(self.s, s_m)))
        return i, float(self.xy[i, 0]), float(self.xy[i, 1]), float(self.plan.yaw[i])

    def normal_lane_at(self, s_m: float) -> int:
        """The first plan index at or after ``s_m`` on a normal (not junction-internal) lane."""
        i = self.at(s_m)[0]
        while i < len(self.s) - 1 and self.world.lanes[self.plan.lane_ids[i]].is_internal:
            i += 1
        return i

    def lane_position(self, i: int, lane=None) -> float:
        """Position of plan point ``i`` along its lane (or along ``lane``), m (SUMO's lane position)."""
        lane = lane or self.world.lanes[self.plan.lane_ids[i]]
        return float(shapely.LineString(lane.shape[:, :2]).project(shapely.Point(*self.xy[i])))


class EventDirector:
    """Runs the events of one route in a SUMO simulation (see module docstring).

    Args:
        api: the session's SUMO API (libsumo, or traci under --gui).
        world, plan: the static map and the route's dense plan.
        events: the route's :class:`~ctxdrive_sumo.events.spec.RouteEvent` s.
        seed: the repetition's SUMO seed (ControlLoss noise is drawn from it).
        step_length_s: the tick, s.
    """

    def __init__(self, api, world, plan, events, seed: int, step_length_s: float):
        self.api, self.world, self.dt = api, world, step_length_s
        self.route = _Route(plan, world)
        self.states = [EventState(e) for e in events]
        self.seed = seed
        self._noise: tuple[int, np.ndarray] | None = None  # ControlLoss: (end tick, per-tick steer offsets)

    # -- per tick ----------------------------------------------------------------------
    @property
    def active_type(self) -> str:
        """The type of the event running now ('' when none)."""
        for st in self.states:
            if st.phase == "started":
                return st.event.spec.type
        return ""

    def perturb(self, tick: int, control: Control) -> Control:
        """The agent's control with ControlLoss noise added while that event runs."""
        if self._noise is None:
            return control
        end, offsets = self._noise
        if tick >= end:
            self._noise = None
            return control
        k = len(offsets) - (end - tick)
        return Control.clipped(steer=control.steer + float(offsets[k]), throttle=control.throttle,
                               brake=control.brake, reverse=control.reverse)

    def update(self, tick: int, x: float, y: float, yaw: float, speed_mps: float, length_m: float) -> None:
        """Advance every event for the ego's next pose (box centre x, y, yaw; speed; length)."""
        s_ego = self.route.locate(x, y)
        ego = (s_ego, s_ego + 0.5 * length_m, max(0.0, speed_mps))
        for st in self.states:
            if st.phase == "completed":
                continue
            spec = st.event.spec
            if st.phase == "waiting" and s_ego >= st.event.s_m - PREPARE_BEFORE_M:
                _PREPARE.get(spec.type, _nothing)(self, st)
                st.phase = "prepared"
            if st.phase == "prepared" and s_ego >= st.event.s_m - TRIGGER_DISTANCE_M:
                st.phase, st.start_tick = "started", tick
                _START[spec.type](self, st, tick, ego)
            if st.phase == "started":
                done = _UPDATE[spec.type](self, st, tick, ego)
                if done or (tick - st.start_tick) * self.dt > EVENT_TIMEOUT_S:
                    self._finish(st, tick, "" if done else "timed out")

    def _finish(self, st: EventState, tick: int, note: str) -> None:
        st.phase, st.end_tick = "completed", tick
        st.note = st.note or note
        _FINISH.get(st.event.spec.type, _nothing)(self, st)

    def outcomes(self) -> list[dict]:
        """One dict per event: id, type, trigger x/y, triggered, completed, start/end tick, note."""
        return [{"event_id": st.event.spec.event_id, "type": st.event.spec.type,
                 "x": round(st.event.spec.x, 2), "y": round(st.event.spec.y, 2),
                 "triggered": st.start_tick >= 0, "completed": st.phase == "completed",
                 "start_tick": st.start_tick, "end_tick": st.end_tick, "note": st.note} for st in self.states]

    # -- helpers for the scripts --------------------------------------------------------
    def actor_id(self, st: EventState, role: str) -> str:
        """``ctxdrive_event.<event id>.<role>``."""
        return f"{ACTOR_PREFIX}{st.event.spec.event_id}.{role}"

    def extra_rows(self) -> list[tuple]:
        """The scripted actors (see module docstring) as the session's snapshot rows: (id, SUMO type,
        lane '', x, y, z, SUMO angle, speed, lane position 0, signals: None for a person), a vehicle's
        x, y its front bumper as SUMO gives it."""
        rows = []
        for st in self.states:
            for aid, type_id, length, x, y, z, yaw, speed in st.data.get("scripted", ()):
                person = type_id == "DEFAULT_PEDTYPE"
                fx, fy = (x, y) if person else centre_to_front(x, y, yaw, length)
                rows.append((aid, type_id, "", fx, fy, z, yaw_to_sumo_angle(yaw), speed, 0.0, None if person else 0))
        return rows

    def add_vehicle(self, aid: str, edges, type_id: str, lane_index: int | None = None, pos_m: float = 0.0,
                    speed_mps: float = 0.0) -> None:
        """Add a vehicle on ``edges`` (``lane_index`` None: the lane SUMO finds best for it)."""
        api = self.api
        api.route.add(aid + ".route", list(edges))
        lane = "best" if lane_index is None else str(lane_index)
        api.vehicle.add(aid, aid + ".route", typeID=type_id, depart="now", departLane=lane,
                        departPos=f"{pos_m:.2f}", departSpeed=f"{speed_mps:.2f}")


    @staticmethod
    def time_to(s_target: float, ego) -> float:
        """Seconds until the ego's front reaches ``s_target`` at its present speed (at least 0.5 m/s)."""
        return max(0.0, s_target - ego[1]) / max(ego[2], 0.5)


def _nothing(*_args):
    return None


# -- ControlLoss (Leaderboard scenario 1) ----------------------------------------------------
def _control_loss_start(d: EventDirector, st: EventState, tick: int, ego) -> None:
    """Steering noise for ``duration_s``: offsets held for 0.5 s each, N(0, ``steer_std``)."""
    spec = st.event.spec
    n = int(round(spec.param("duration_s", 3.0) / d.dt))
    hold = max(1, int(round(0.5 / d.dt)))
    rng = np.random.default_rng([d.seed, int(st.event.s_m * 100)])
    draws = rng.normal(0.0, spec.param("steer_std", 0.12), size=(n + hold - 1) // hold)
    d._noise = (tick + n, np.repeat(draws, hold)[:n])
    st.data["end"] = tick + n


def _control_loss_update(d: EventDirector, st: EventState, tick: int, ego) -> bool:
    return tick >= st.data["end"]


# -- FollowLeadingVehicle (2, 5) ---------------------------------------------------------------
def _leader_start(d: EventDirector, st: EventState, tick: int, ego) -> None:
    """A car appears ``gap_m`` ahead on the ego's lane at ``speed_mps``, keeping its lane."""
    spec, route = st.event.spec, d.route
    i = route.normal_lane_at(ego[1] + spec.param("gap_m", 25.0))
    lane = d.world.lanes[route.plan.lane_ids[i]]
    edges = list(route.plan.edges)
    edges = edges[edges.index(lane.edge_id):] if lane.edge_id in edges else [lane.edge_id]
    aid = d.actor_id(st, "leader")
    speed = spec.param("speed_mps", 8.0)
    d.add_vehicle(aid, edges, "DEFAULT_VEHTYPE", lane.index, route.lane_position(i), speed)
    d.api.vehicle.setLaneChangeMode(aid, 0)
    d.api.vehicle.setSpeed(aid, speed)
    st.actors.append(aid)
    st.data.update(aid=aid, brake_at=tick + int(round(spec.param("brake_after_s", 3.0) / d.dt)), stopped=-1)


def _leader_update(d: EventDirector, st: EventState, tick: int, ego) -> bool:
    """Brake at ``decel_mps2`` after ``brake_after_s``; stand ``stop_s``; then drive on."""
    api, aid, spec = d.api, st.data["aid"], st.event.spec
    if aid not in api.vehicle.getIDList():
        if tick - st.start_tick > 20:
            st.note = st.note or "the leading vehicle left or was not inserted"
            return True
        return False
    if tick == st.data["brake_at"]:
        decel = spec.param("decel_mps2", 8.0)
        api.vehicle.setDecel(aid, decel)
        api.vehicle.setEmergencyDecel(aid, max(decel, 9.0))
        api.vehicle.setSpeed(aid, 0.0)
    if tick > st.data["brake_at"] and st.data["stopped"] < 0 and api.vehicle.getSpeed(aid) < 0.1:
        st.data["stopped"] = tick
    if st.data["stopped"] >= 0 and (tick - st.data["stopped"]) * d.dt >= spec.param("stop_s", 4.0):
        api.vehicle.setSpeed(aid, -1.0)  # back to SUMO's car following
        api.vehicle.setLaneChangeMode(aid, 1621)  # SUMO's default
        return True
    return False


# -- DynamicObjectCrossing (3) and VehicleTurningRoute (4) ------------------------------------
def _crossing_point(d: EventDirector, st: EventState) -> float:
    """Arc length where the crosser meets the ego's path."""
    ev, plan = st.event, d.route.plan
    if ev.spec.type == "VehicleTurningRoute":  # just past the end of the turn
        i = int(plan.link_start_index[ev.link_index])
        while i < len(plan.s_m) - 1 and d.world.lanes[plan.lane_ids[i]].is_internal:
            i += 1
        return float(plan.s_m[i]) + ev.spec.param("after_turn_m", 6.0)
    return ev.s_m + ev.spec.param("ahead_m", 22.0)


def _crossing_prepare(d: EventDirector, st: EventState) -> None:
    """The crosser (a pedestrian; a cyclist for VehicleTurningRoute or ``bicycle`` = 1) waits
    beside the ego's lane on the right; for DynamicObjectCrossing a parked car stands between it
    and the approaching ego (``blocker`` = 0: none).  Both are scripted (extra snapshot rows)."""
    spec, route = st.event.spec, d.route
    s_c = _crossing_point(d, st)
    i, x, y, yaw = route.at(s_c)
    z = float(route.plan.xyz[i, 2])
    lane = d.world.lanes[route.plan.lane_ids[route.normal_lane_at(s_c)]]
    half = 0.5 * lane.width_m
    nx, ny, tx, ty = math.sin(yaw), -math.cos(yaw), math.cos(yaw), math.sin(yaw)  # right normal, tangent
    walker = spec.type == "DynamicObjectCrossing" and spec.param("bicycle", 0.0) == 0.0
    side, far = half + spec.param("start_offset_m", 1.3), half + 2.0
    start, end = (x + nx * side, y + ny * side), (x - nx * far, y - ny * far)
    cross_yaw = math.atan2(-ny, -nx)
    type_id = "DEFAULT_PEDTYPE" if walker else "DEFAULT_BIKETYPE"
    length = d.api.vehicletype.getLength(type_id)
    scripted = [[d.actor_id(st, "crosser"), type_id, length, start[0], start[1], z, cross_yaw, 0.0]]
    if spec.type == "DynamicObjectCrossing" and spec.param("blocker", 1.0) > 0:
        back, off = spec.param("blocker_back_m", 5.0), half + 1.2
        scripted.append([d.actor_id(st, PARKED_ROLE), "DEFAULT_VEHTYPE", d.api.vehicletype.getLength("DEFAULT_VEHTYPE"),
                         x - tx * back + nx * off, y - ty * back + ny * off, z, yaw, 0.0])
    st.data.update(scripted=scripted, s_c=s_c, start=start, end=end, walking=-1, reach=side,
                   speed=spec.param("speed_mps", 2.0 if walker else 4.0),
                   lead_s=spec.param("lead_s", 0.4 if walker else 0.0))


def _crossing_start(d: EventDirector, st: EventState, tick: int, ego) -> None:
    return None  # the crosser goes once the ego is close enough (see _crossing_update)


def _crossing_update(d: EventDirector, st: EventState, tick: int, ego) -> bool:
    """The crosser steps out when the ego would reach the crossing point about when the crosser
    reaches the middle of the ego's lane (``lead_s`` earlier), then crosses to the far side."""
    data = st.data
    v, crosser = data["speed"], data["scripted"][0]
    if data["walking"] < 0:
        if ego[1] > data["s_c"] + 2.0:
            st.note = "the ego passed before the crossing began"
            return True
        if d.time_to(data["s_c"], ego) > data["reach"] / v + data["lead_s"]:
            return False
        data["walking"] = tick
    (x0, y0), (x1, y1) = data["start"], data["end"]
    f = min(1.0, (tick - data["walking"]) * d.dt * v / math.hypot(x1 - x0, y1 - y0))
    crosser[3], crosser[4], crosser[7] = x0 + f * (x1 - x0), y0 + f * (y1 - y0), v if f < 1.0 else 0.0
    return f >= 1.0 and ego[0] > data["s_c"] + 5.0


def _crossing_finish(d: EventDirector, st: EventState) -> None:
    st.data["scripted"] = []  # the crosser and the parked car leave the scene



# -- SignalJunctionCrossingRoute (7, 8, 9) and NoSignalJunctionCrossingRoute (10) ---------------
def _junction_start(d: EventDirector, st: EventState, tick: int, ego) -> None:
    """A car approaches the junction on the foe link, timed to meet the ego there, ignoring red
    lights and right of way; at a traffic light the ego's link turns green and every link that
    conflicts with it red."""
    ev, world, api = st.event, d.world, d.api
    link = d.route.plan.links[ev.link_index]
    foe = _free_foe(d, link, ev.foe)
    from_lane = world.lanes[foe.from_lane]
    aid = d.actor_id(st, "crossing")
    s_conflict, foe_via_m = _conflict(d, link, foe)
    speed = ev.spec.param("speed_mps", 8.0)
    # where the car would meet the ego at ``speed`` (the ego's centre, at no less than ``speed``)
    approach = speed * max(0.0, s_conflict - ego[0]) / max(ego[2], speed) - foe_via_m
    pos = max(1.0, from_lane.length_m - min(ev.spec.param("approach_max_m", 60.0), max(15.0, approach)))
    d.add_vehicle(aid, [from_lane.edge_id, world.lanes[foe.to_lane].edge_id], "DEFAULT_VEHTYPE",
                  from_lane.index, pos, speed)
    api.vehicle.setSpeedMode(aid, _RUN_RED_SPEED_MODE)
    api.vehicle.setLaneChangeMode(aid, 0)
    api.vehicle.setSpeedFactor(aid, 2.0)  # it may go above the limit to meet the ego
    st.actors.append(aid)
    i = int(d.route.plan.link_start_index[ev.link_index])
    while i < len(d.route.s) - 1 and world.lanes[d.route.plan.lane_ids[i]].is_internal:
        i += 1
    st.data.update(aid=aid, foe=foe, s_conflict=s_conflict, foe_via_m=foe_via_m, entered=-1, through=False,
                   s_exit=float(d.route.s[i]))
    if link.tls_id:
        junction = world.junctions[link.junction_id]
        state = list(api.trafficlight.getRedYellowGreenState(link.tls_id))
        for other in world.tls_links(link.tls_id):
            if other.tls_index < len(state) and junction.conflicts(link.junction_index, other.junction_index):
                state[other.tls_index] = "r"
        state[link.tls_index] = "G"
        st.data["tls"] = (link.tls_id, api.trafficlight.getProgram(link.tls_id))
        api.trafficlight.setRedYellowGreenState(link.tls_id, "".join(state))


def _free_foe(d: EventDirector, link, preferred):
    """The crossing link whose approach lane holds no vehicle (a car queued there would hold the
    runner back), in the order of ``events.spec.crossing_foes``; ``preferred`` when all are busy."""
    from ctxdrive_sumo.events.spec import crossing_foes
    for foe in crossing_foes(d.world, link, bool(link.tls_id)):
        if not d.api.lane.getLastStepVehicleIDs(foe.from_lane):
            return foe
    return preferred


def _conflict(d: EventDirector, link, foe) -> tuple[float, float]:
    """Where the two paths through the junction cross: (the ego's arc length there, the foe's
    distance there from the end of its approach lane), from the internal lanes' centre lines
    (their midpoints where the lines do not cross)."""
    world, plan = d.world, d.route.plan
    ego_line = shapely.LineString(np.concatenate([world.lanes[v].shape[:, :2] for v in link.via_lanes]))
    foe_line = shapely.LineString(np.concatenate([world.lanes[v].shape[:, :2] for v in foe.via_lanes]))
    hit = ego_line.intersection(foe_line)
    if hit.is_empty:
        return _plan_s_near(plan, ego_line.interpolate(0.5, normalized=True)), 0.5 * foe_line.length
    point = hit if isinstance(hit, shapely.Point) else shapely.Point(shapely.get_coordinates(hit)[0])
    return _plan_s_near(plan, point), foe_line.project(point)


def _plan_s_near(plan, point) -> float:
    i = int(np.argmin(np.hypot(plan.xyz[:, 0] - point.x, plan.xyz[:, 1] - point.y)))
    return float(plan.s_m[i])


def _junction_update(d: EventDirector, st: EventState, tick: int, ego) -> bool:
    """Drive the crossing car (see :func:`_crossing_car`); done once it is through (or gone) and the
    ego's rear has left the junction, so a forced light holds while the ego is inside."""
    data = st.data
    if not data["through"]:
        data["through"] = _crossing_car(d, st, tick, ego)
    return data["through"] and 2.0 * ego[0] - ego[1] > data["s_exit"]


def _crossing_car(d: EventDirector, st: EventState, tick: int, ego) -> bool:
    """Match the crossing car's arrival to the ego's until it enters the junction; True once it is
    15 m into its exit lane (handed back to SUMO and its rules) or gone."""
    api, data = d.api, st.data
    aid = data["aid"]
    if aid not in api.vehicle.getIDList():
        if data["entered"] < 0 and tick - st.start_tick < 20:
            return False  # not inserted yet
        if data["entered"] < 0:
            st.note = "the crossing vehicle was not inserted"
        return True
    lane_id = api.vehicle.getLaneID(aid)
    foe = data["foe"]
    if lane_id == foe.from_lane and data["entered"] < 0:
        dist = d.world.lanes[foe.from_lane].length_m - api.vehicle.getLanePosition(aid) + data["foe_via_m"]
        v = dist / max(max(0.0, data["s_conflict"] - ego[0]) / max(ego[2], 0.5), 0.1)  # the ego's centre
        api.vehicle.setSpeed(aid, min(12.0, max(3.0, v)))
    elif data["entered"] < 0:
        data["entered"] = tick
    if lane_id == foe.to_lane and api.vehicle.getLanePosition(aid) > 15.0:
        api.vehicle.setSpeed(aid, -1.0)
        api.vehicle.setSpeedMode(aid, 31)  # SUMO's default
        api.vehicle.setSpeedFactor(aid, 1.0)
        return True
    return False


def _junction_finish(d: EventDirector, st: EventState) -> None:
    tls = st.data.get("tls")
    if tls is not None:
        d.api.trafficlight.setProgram(*tls)  # back to the light's own program


_PREPARE = {"DynamicObjectCrossing": _crossing_prepare, "VehicleTurningRoute": _crossing_prepare}
_START = {"ControlLoss": _control_loss_start, "FollowLeadingVehicle": _leader_start,
          "DynamicObjectCrossing": _crossing_start, "VehicleTurningRoute": _crossing_start,
          "SignalJunctionCrossingRoute": _junction_start, "NoSignalJunctionCrossingRoute": _junction_start}
_UPDATE = {"ControlLoss": _control_loss_update, "FollowLeadingVehicle": _leader_update,
           "DynamicObjectCrossing": _crossing_update, "VehicleTurningRoute": _crossing_update,
           "SignalJunctionCrossingRoute": _junction_update, "NoSignalJunctionCrossingRoute": _junction_update}
_FINISH = {"DynamicObjectCrossing": _crossing_finish, "VehicleTurningRoute": _crossing_finish,
           "SignalJunctionCrossingRoute": _junction_finish}
