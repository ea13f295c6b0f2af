"""The SUMO session: the only module that talks to SUMO (libsumo in this process, or traci for
sumo-gui).

One session drives one route: it starts SUMO on the scenario's sumocfg with a
seed, inserts the ego as a SUMO vehicle of a dedicated type (so background
traffic sees and follows it), moves it every tick with ``moveToXY(keepRoute=2)``
from the ego dynamics, with the lane of its own plan at that place as the lane hint (see
:class:`PlanLanes`), and turns each tick into a frozen
:class:`~ctxdrive_sumo.sim.snapshot.WorldSnapshot` from subscriptions (a context
subscription around the ego for vehicles, the ego included, and persons; one per
traffic light near it), never by polling actors one by one.
"""

from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import sumo

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.errors import SimulationError
from ctxdrive_sumo.frames import centre_to_front, front_to_centre, sumo_angle_to_yaw, yaw_to_sumo_angle
from ctxdrive_sumo.routes.plan import RoutePlan
from ctxdrive_sumo.scenario import Scenario
from ctxdrive_sumo.sim.dynamics import EgoDynamicsState, EgoVehicleSpec
from ctxdrive_sumo.sim.snapshot import Actors, ActorKind, EgoState, WorldSnapshot

EGO_ID = "ego"
EGO_TYPE = "ctxdrive_ego"
EGO_ROUTE = "ctxdrive_ego_route"
#: The lights subscribed are those with a stop line within ``light_radius_m`` plus this margin of
#: where the ego was when the set was last chosen; it is chosen again once the ego is farther than
#: the margin from there, so every light within ``light_radius_m`` of the ego is always subscribed.
LIGHT_MARGIN_M = 30.0
#: moveToXY looks for a lane within this distance of the ego (SUMO's default, 100 m, is slow
#: on big nets); farther off the road the ego is placed off-network (lane ''), route kept.
MATCH_THRESHOLD_M = 5.0
#: a car behind the ego's start that needs more than its gap to stop at this deceleration is removed
CLEAR_DECEL_MPS2 = 4.5
#: the plan's lane is handed to moveToXY as the hint while the ego's front is within this
#: distance of the plan; farther off SUMO maps it to the nearest lane unhinted.
HINT_RADIUS_M = 3.0
#: how many plan points (~1 m apart) behind / ahead of the last match the next one is looked for
HINT_BACK, HINT_AHEAD = 5, 40

_KIND_OF_VCLASS = {
    "pedestrian": ActorKind.PEDESTRIAN, "bicycle": ActorKind.BICYCLE, "moped": ActorKind.MOTORCYCLE,
    "motorcycle": ActorKind.MOTORCYCLE, "truck": ActorKind.TRUCK, "trailer": ActorKind.TRUCK,
    "bus": ActorKind.TRUCK, "coach": ActorKind.TRUCK, "delivery": ActorKind.TRUCK,
}


@dataclass(frozen=True)
class SessionConfig:
    """How SUMO is run.

    Attributes:
        seed: SUMO's random seed (overrides the sumocfg's).
        gui: run sumo-gui through traci instead of libsumo, camera following the ego.
        context_radius_m: actors within this distance of the ego are in the snapshot.
        light_radius_m: traffic lights with a stop line within this distance of the ego are in the
            snapshot (a few more may be); at least the cameras' far plane (100 m), which lights lamps.
        clear_start_m: background vehicles whose boxes come closer than this to the ego's start box
            are removed (see :meth:`SumoSession.spawn_ego`).
    """

    seed: int = 0
    gui: bool = False
    context_radius_m: float = 60.0
    light_radius_m: float = 120.0
    clear_start_m: float = 6.0

    def __post_init__(self):
        if self.context_radius_m <= 0 or self.light_radius_m <= 0 or self.clear_start_m < 0:
            raise ValueError("SessionConfig radii must be positive")


class _InProcess:
    """SUMO in this process: libsumo, or traci for sumo-gui (the same calls on either API).  The
    primitive calls the session is written against."""

    def __init__(self, gui: bool):
        if gui:
            try:
                import traci  # noqa: PLC0415 - optional, only for --gui
            except ImportError:
                raise SimulationError("--gui needs the traci package (pip install traci)") from None
            api = traci
        else:
            import libsumo as api  # noqa: PLC0415 - imported on first use so importing sim/ stays cheap
        self.api, self.gui = api, gui
        self._move = None  # the ego's pose for the next step (see move)
        self.C = C = api.constants if hasattr(api, "constants") else api
        self._tls_var = C.TL_RED_YELLOW_GREEN_STATE

    def start(self, cmd: list[str]) -> None:
        self.api.start(cmd)

    def add_route(self, route_id: str, edges) -> None:
        self.api.route.add(route_id, list(edges))

    def light_stops(self) -> list[tuple[str, list[tuple[float, float]]]]:
        tl, lane = self.api.trafficlight, self.api.lane
        return [(tls, [tuple(lane.getShape(ln)[-1][:2]) for ln in sorted(set(tl.getControlledLanes(tls)))])
                for tls in tl.getIDList()]

    def vehicle_states(self) -> list[tuple[str, float, float, float, float, str, float]]:
        """Every vehicle's (id, front x, front y, SUMO angle, length, lane id, speed)."""
        v = self.api.vehicle
        return [(vid, *v.getPosition(vid), v.getAngle(vid), v.getLength(vid), v.getLaneID(vid), v.getSpeed(vid))
                for vid in v.getIDList()]

    def pending_departures(self) -> list[tuple[str, str]]:
        """(id, first edge of its route) of each vehicle waiting to be inserted."""
        v = self.api.vehicle
        return [(vid, v.getRoute(vid)[0]) for vid in self.api.simulation.getPendingVehicles()]

    def remove_vehicles(self, vids) -> None:
        for vid in vids:
            self.api.vehicle.remove(vid)

    def add_ego(self, vid: str, route_id: str, type_id: str, depart_lane: str) -> None:
        """Insert the ego, the vehicle that ``move`` and ``subscribe_context`` then mean."""
        self._ego, v = vid, self.api.vehicle
        v.add(vid, route_id, typeID=type_id, depart="now", departLane=depart_lane, departSpeed="0",
              arrivalPos="max")
        v.setSpeedMode(vid, 0)
        v.setLaneChangeMode(vid, 0)

    def ego_route_id(self) -> str:
        return self.api.vehicle.getRouteID(self._ego)

    def set_ego_route(self, edges) -> bool:
        """Give the ego the route ``edges`` (the first its current edge); False where SUMO refuses."""
        try:
            self.api.vehicle.setRoute(self._ego, list(edges))
        except self.api.TraCIException:
            return False
        return True

    def subscribe_context(self, radius: float) -> None:
        v, C, vid = self.api.vehicle, self.C, self._ego
        v.subscribeContext(vid, C.CMD_GET_VEHICLE_VARIABLE, radius, [
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION,
            C.VAR_SIGNALS])
        v.subscribeContext(vid, C.CMD_GET_PERSON_VARIABLE, radius, [
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION,
            C.VAR_VEHICLE])
        if self.gui:
            self.api.gui.trackVehicle("View #0", vid)
            self.api.gui.setZoom("View #0", 800)

    def move(self, front_x: float, front_y: float, angle: float, match_threshold: float, speed: float,
             edge_hint: str = "", lane_hint: int = -1) -> None:
        self._move = (front_x, front_y, angle, match_threshold, speed, edge_hint, lane_hint)  # made by step

    def set_lights(self, drop: list[str], add: list[str]) -> None:
        tl = self.api.trafficlight
        for tls in drop:
            tl.unsubscribe(tls)
        for tls in add:
            tl.subscribe(tls, [self._tls_var])

    def step(self) -> None:
        move, self._move = self._move, None
        if move is not None:
            x, y, angle, match_threshold, speed, edge_hint, lane_hint = move
            self.api.vehicle.moveToXY(self._ego, edge_hint, lane_hint, x, y, angle, keepRoute=2,
                                      matchThreshold=match_threshold)
            if self.gui:
                self.api.vehicle.setSpeed(self._ego, max(0.0, speed))
        self.api.simulationStep()

    def run_bare(self, steps: int) -> None:
        for _ in range(steps):
            self.api.simulationStep()

    def results(self):
        """The last step's (own, rows, lights).  own: the ego's (z, lane id, lane position), None
        when it left the simulation.  rows, in id order, the ego and persons riding in a vehicle
        left out: (id, type id, lane id, x, y, z, SUMO angle, speed, lane position, signals), the
        pose SUMO's (a vehicle's front bumper), signals None for a person.  lights: id -> state."""
        C, v, ego = self.C, self.api.vehicle, self._ego
        POS, ANGLE, SPEED, TYPE, LANE, LANEPOS, SIGNALS, VEHICLE = (
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION, C.VAR_SIGNALS,
            C.VAR_VEHICLE)
        results = v.getContextSubscriptionResults(ego)
        mine = results.get(ego)
        if mine is not None:
            own = (mine[POS][2], mine[LANE], mine[LANEPOS])
        elif ego in v.getIDList():  # off the network: the context results of a vehicle on no lane leave it out
            own = (v.getPosition3D(ego)[2], v.getLaneID(ego), v.getLanePosition(ego))
        else:
            own = None
        rows = []
        for aid in sorted(results):
            res = results[aid]
            is_person = VEHICLE in res
            if aid == ego or (is_person and res[VEHICLE]):
                continue
            x, y, z = res[POS]
            rows.append((aid, res[TYPE], res[LANE], x, y, z, res[ANGLE], res[SPEED], res[LANEPOS],
                         None if is_person else res[SIGNALS]))
        tls_var = self._tls_var
        return own, rows, {tid: res[tls_var] for tid, res in self.api.trafficlight.getAllSubscriptionResults().items()}

    def type_info(self, type_id: str) -> tuple[str, float, float, float]:
        vt = self.api.vehicletype
        return vt.getVehicleClass(type_id), vt.getLength(type_id), vt.getWidth(type_id), vt.getHeight(type_id)

    def close(self) -> None:
        try:
            self.api.close()
        except Exception:  # already closed or crashed: nothing left to release
            pass


class PlanLanes:
    """The lane of the ego's plan at the ego's front bumper: the hint for ``moveToXY``.

    Unhinted, ``moveToXY(keepRoute=2)`` maps the ego to the nearest lane.  On CARLA's geometry the
    internal lanes of a junction's connections lie on top of one another, and the nearest is often
    another connection's (a turn where the ego goes straight, or a neighbour's), so the car behind
    the ego, whose next lane is the ego's own connection, does not see the ego as its leader and
    drives into it.  The plan's lane at the ego's position is the connection the ego takes.

    The match is the nearest plan point in a window around the last one (the plan's points are
    ~1 m apart, the ego moves < 2 m a tick), so a route that passes one place twice keeps its order;
    the hint is the lane of the point after it once the front has passed it.
    """

    def __init__(self, plan: RoutePlan):
        self._xy = np.ascontiguousarray(plan.xyz[:, :2], dtype=np.float64)
        self._lanes = [tuple(lid.rsplit("_", 1)) for lid in plan.lane_ids]
        self._i = 0

    def hint(self, front_x: float, front_y: float) -> tuple[str, int]:
        """(edge id, lane index) of the plan at (front_x, front_y) (world frame, m); ("", -1) when the
        front is farther than :data:`HINT_RADIUS_M` from the plan there."""
        lo = max(0, self._i - HINT_BACK)
        d = self._xy[lo:self._i + HINT_AHEAD + 1]
        d2 = (d[:, 0] - front_x) ** 2 + (d[:, 1] - front_y) ** 2
        k = int(np.argmin(d2))
        if d2[k] > HINT_RADIUS_M ** 2:
            return "", -1
        i = self._i = lo + k
        xy = self._xy
        if i + 1 < len(xy) and ((front_x - xy[i, 0]) * (xy[i + 1, 0] - xy[i, 0])
                                + (front_y - xy[i, 1]) * (xy[i + 1, 1] - xy[i, 1])) > 0.0:
            i += 1  # past point i: the lane ahead (at a lane's end, the next lane rather than a neighbour)
        edge, index = self._lanes[i]
        return edge, int(index)

    @property
    def index(self) -> int:
        """The plan point last matched to the ego's front."""
        return self._i


def _edge_index_per_point(plan: RoutePlan) -> list[int]:
    """Per plan point, the index in ``plan.edges`` of the normal edge it lies on (for a point inside
    a junction, of the edge before it); plan.edges lists the edges of the lanes in order."""
    out, k = [], 0
    for lane in plan.lane_ids:
        edge = lane.rsplit("_", 1)[0]
        if not edge.startswith(":") and edge != plan.edges[k] and k + 1 < len(plan.edges) \
                and edge == plan.edges[k + 1]:
            k += 1
        out.append(k)
    return out


class SumoSession:
    """One SUMO simulation for one route.  Use as a context manager; ``close`` is idempotent.

    SUMO runs in this process; the logic here is written against the engine's primitive calls
    (:class:`_InProcess`: libsumo, or traci for ``--gui``).
    """

    def __init__(self, scenario: Scenario, config: SessionConfig, ego_spec: EgoVehicleSpec):
        self.scenario = scenario
        self.config = config
        self.ego_spec = ego_spec
        self._engine = None
        self._plan_lanes: PlanLanes | None = None
        self._type_cache: dict[str, tuple[float, float, float, int]] = {}

    # -- life cycle ---------------------------------------------------------------------
    def __enter__(self) -> "SumoSession":
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def start(self) -> None:
        gui = self.config.gui
        binary = Path(sumo.SUMO_HOME) / "bin" / ("sumo-gui" if gui else "sumo")
        # SUMO's collision detection is off: the monitor judges collisions, and SUMO's findings
        # (warnings, under the scenarios' "warn") cost ~10 % of a step and went nowhere.
        cmd = [str(binary), "-c", str(self.scenario.cfg_path), "--seed", str(self.config.seed),
               "--step-length", str(self.scenario.step_length_s), "--no-step-log", "true",
               "--no-warnings", "true", "--duration-log.disable", "true", "--collision.action", "none"]
        if gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
            if not shutil.which(str(binary)):
                raise SimulationError(f"sumo-gui not found at {binary}")
        engine = _InProcess(gui)
        with tempfile.TemporaryDirectory(prefix="ctxdrive-ego-") as tmp:  # read by SUMO as it starts
            ego_type = Path(tmp) / "ego.type.xml"
            ego_type.write_text(self._ego_type_xml(), encoding="utf-8")
            additional = ",".join(str(p) for p in (*self.scenario.additional_files, ego_type))
            try:
                engine.start([*cmd, "--additional-files", additional])
            except BaseException as exc:
                engine.close()
                if not isinstance(exc, Exception):  # KeyboardInterrupt
                    raise
                raise SimulationError(f"SUMO failed to start on {self.scenario.cfg_path}: {exc}") from None
        self._engine = engine
        self._lights: set[str] = set()  # subscribed traffic lights
        self._lights_at: tuple[float, float] | None = None  # the ego position they were chosen for
        self._light_stops: list[tuple[str, list[tuple[float, float]]]] = []  # per light, its stop lines

    def _ego_type_xml(self) -> str:
        """The ego's vehicle type.  ``timeToTeleport="-1"``: SUMO never teleports the ego (it would
        take it off its route), whatever the scenario's ``time-to-teleport`` does to the traffic."""
        spec = self.ego_spec
        return (f'<additional>\n    <vType id="{EGO_TYPE}" vClass="passenger" length="{spec.length_m!r}" '
                f'width="{spec.width_m!r}" height="{spec.height_m!r}" color="230,30,30" '
                f'guiShape="passenger/sedan" timeToTeleport="-1"/>\n</additional>\n')

    def close(self) -> None:
        if self._engine is not None:
            engine, self._engine = self._engine, None
            engine.close()

    @property
    def api(self):
        """The running simulation's SUMO API (libsumo, or traci under ``--gui``), for the scripted
        hazard events of :mod:`ctxdrive_sumo.sim.events`."""
        return self._engine.api

    def run_bare(self, steps: int) -> None:
        """Step the scenario ``steps`` times with no ego and no subscriptions (the benchmark baseline)."""
        self._engine.run_bare(steps)

    # -- the ego ------------------------------------------------------------------------
    def spawn_ego(self, plan: RoutePlan) -> EgoDynamicsState:
        """Insert the ego at the plan's first point, heading along the lane, at rest."""
        engine = self._engine
        engine.add_route(EGO_ROUTE, plan.edges)
        self._light_stops = engine.light_stops()
        self._plan_lanes = PlanLanes(plan)
        self._plan_edges, self._edge_at = plan.edges, _edge_index_per_point(plan)
        x, y, _ = plan.xyz[0]
        self._clear_start(float(x), float(y), float(plan.yaw[0]), plan.lane_ids[0].rsplit("_", 1)[0])
        engine.add_ego(EGO_ID, EGO_ROUTE, EGO_TYPE, plan.lane_ids[0].rsplit("_", 1)[1])
        state = EgoDynamicsState(x=float(x), y=float(y), yaw=float(plan.yaw[0]))
        self.apply_ego(state)
        # the ego's own z and lane come from its entry in its vehicle context (see snapshot)
        engine.subscribe_context(self.config.context_radius_m)
        self._route_id = engine.ego_route_id()
        return state

    def _keep_route(self, lane_id: str) -> None:
        """Give the ego back the rest of its plan as its SUMO route where SUMO replaced it.

        ``moveToXY(keepRoute=2)`` replaces a vehicle's route when it maps it to a lane off the route
        (on CARLA-like geometry, or cutting a junction's corner, another connection's internal lane),
        with that connection's two edges.  A vehicle with no edges ahead approaches no junction
        link, so the background traffic stops yielding to it at every junction that follows: cars
        from minor roads pull out in front of it (SUMO's #6140).  Once the ego is back on an edge of
        its plan, the route is the plan from there on."""
        route_id = self._engine.ego_route_id()
        if route_id == self._route_id or not lane_id or lane_id.startswith(":"):
            return  # unchanged, or inside a junction / off the network: mended once on an edge
        edge = lane_id.rsplit("_", 1)[0]
        edges, k = self._plan_edges, self._edge_at[self._plan_lanes.index]
        near = [j for j in (k, k + 1, k - 1) if 0 <= j < len(edges) and edges[j] == edge]
        if not near:
            return  # an edge off the plan: looked at again next tick, until the ego is back on it
        if self._engine.set_ego_route(edges[near[0]:]):
            route_id = self._engine.ego_route_id()
        self._route_id = route_id  # (where SUMO refused, its route stands: no retry every tick)

    def _clear_start(self, x: float, y: float, yaw: float, edge: str) -> None:
        """Remove the background vehicles that would touch the ego at its start (centre x, y, heading
        yaw; world frame) before it drives: those whose box comes within ``clear_start_m`` of the
        ego's (ahead, behind, on any lane, measured between centres along the boxes' lengths); those
        behind it on its start edge that could not stop in front of it (braking at
        :data:`CLEAR_DECEL_MPS2`); and those waiting to depart on that edge, which SUMO would insert
        in the ego's own step without seeing the ego yet (randomly placed, at full speed)."""
        half, margin = self.ego_spec.length_m / 2.0, self.config.clear_start_m
        c, s = math.cos(yaw), math.sin(yaw)
        gone = []
        for vid, fx, fy, angle, length, lane, speed in self._engine.vehicle_states():
            cx, cy = front_to_centre(fx, fy, sumo_angle_to_yaw(angle), length)
            dx, dy = cx - x, cy - y  # its centre, from the ego's
            gap = math.hypot(dx, dy) - half - 0.5 * length
            behind = lane.rsplit("_", 1)[0] == edge and dx * c + dy * s < 0.0
            if gap < margin or (behind and gap < margin + speed * speed / (2.0 * CLEAR_DECEL_MPS2)):
                gone.append(vid)
        gone += [vid for vid, first in self._engine.pending_departures() if first == edge]
        self._engine.remove_vehicles(gone)

    def apply_ego(self, state: EgoDynamicsState) -> None:
        """Move the SUMO ego to the dynamics pose (moveToXY takes the front bumper and a SUMO angle)."""
        fx, fy = centre_to_front(state.x, state.y, state.yaw, self.ego_spec.length_m)
        edge, lane = self._plan_lanes.hint(fx, fy) if self._plan_lanes is not None else ("", -1)
        self._engine.move(fx, fy, yaw_to_sumo_angle(state.yaw), MATCH_THRESHOLD_M, state.speed_mps, edge, lane)
        at = self._lights_at
        if at is None or (state.x - at[0]) ** 2 + (state.y - at[1]) ** 2 > LIGHT_MARGIN_M ** 2:
            self._choose_lights(state.x, state.y)

    def _choose_lights(self, x: float, y: float) -> None:
        """Subscribe to the lights near (x, y) (see :data:`LIGHT_MARGIN_M`), before the step that
        fills their results, and drop the others: SUMO then reports only lights that can matter."""
        r2 = (self.config.light_radius_m + LIGHT_MARGIN_M) ** 2
        near = {tls for tls, stops in self._light_stops if any((sx - x) ** 2 + (sy - y) ** 2 <= r2 for sx, sy in stops)}
        self._engine.set_lights(sorted(self._lights - near), sorted(near - self._lights))
        self._lights, self._lights_at = near, (x, y)

    def step(self) -> None:
        """SUMO's step to the next tick, with the ego where :meth:`apply_ego` put it; its results
        make the next snapshot."""
        try:
            self._engine.step()
        except Exception as exc:  # libsumo's or traci's errors
            raise SimulationError(f"SUMO step failed: {exc}") from None

    # -- the snapshot -------------------------------------------------------------------
    def snapshot(self, tick: int, ego: EgoDynamicsState, control: Control, extra_rows=()) -> WorldSnapshot:
        """The world at ``tick``: the ego from the dynamics (SUMO adds z and the lane it mapped
        the ego to), the actors and lights from the subscriptions.  ``extra_rows``: actors SUMO
        does not hold (the scripted ones of :mod:`ctxdrive_sumo.sim.events`), as
        :meth:`_InProcess.results` rows."""
        spec = self.ego_spec
        own, rows, tls = self._engine.results()
        if extra_rows:
            rows = sorted([*rows, *extra_rows], key=lambda row: row[0])
        if own is None:
            raise SimulationError("the ego vehicle left the SUMO simulation")
        z, lane_id, lane_pos = own
        if self._plan_lanes is not None:
            self._keep_route(lane_id)
        ego_state = EgoState(
            x=ego.x, y=ego.y, z=float(z), yaw=ego.yaw, speed_mps=ego.speed_mps, accel_mps2=ego.accel_mps2,
            steer_rad=ego.steer_rad, length=spec.length_m, width=spec.width_m, height=spec.height_m,
            lane_id=lane_id, lane_pos=float(lane_pos), control=control)
        return WorldSnapshot(tick=tick, step_length_s=self.scenario.step_length_s, ego=ego_state,
                             actors=self._actors(rows), tls_states=tls)

    def _type(self, type_id: str) -> tuple[float, float, float, int]:
        vclass, length, width, height = self._engine.type_info(type_id)
        info = self._type_cache[type_id] = (length, width, height, int(_KIND_OF_VCLASS.get(vclass, ActorKind.CAR)))
        return info

    def _actors(self, rows) -> Actors:
        """Actors from the engine's rows (see :meth:`_InProcess.results`), in id order.  Plain math
        per actor: there are a handful, and numpy calls on tiny arrays would cost more than the work."""
        pedestrian, types = int(ActorKind.PEDESTRIAN), self._type_cache
        actors = []
        for aid, type_id, lane, x, y, z, angle, speed, lane_pos, signals in rows:
            length, width, height, kind = types.get(type_id) or self._type(type_id)
            yaw = sumo_angle_to_yaw(angle)
            if signals is None:  # a person: its position is its centre; a vehicle's its front bumper
                kind, signals = pedestrian, 0
            else:
                x, y = front_to_centre(x, y, yaw, length)
            actors.append((aid, type_id, kind, x, y, z, yaw, speed, length, width, height, lane, lane_pos, signals))
        return Actors.from_rows(actors)
