"""The SUMO session: the only module that talks to libsumo (or to traci for sumo-gui).

One session drives one route: it starts SUMO on the scenario's sumocfg with a
seed, inserts the ego as a SUMO vehicle of a dedicated type (so background
traffic sees and follows it), moves it every tick with ``moveToXY(keepRoute=2)``
from the ego dynamics, and turns each tick into a frozen
:class:`~ctxdrive_sumo.sim.snapshot.WorldSnapshot` from subscriptions (a context
subscription around the ego for vehicles, the ego included, and persons; one per
traffic light near it), never by polling actors one by one.
"""

from __future__ import annotations

import math
import shutil
from dataclasses import dataclass
from pathlib import Path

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
        clear_start_m: background vehicles closer than this to the ego's start are removed.
    """

    seed: int = 0
    gui: bool = False
    context_radius_m: float = 60.0
    light_radius_m: float = 120.0
    clear_start_m: float = 6.0

    def __post_init__(self):
        if self.context_radius_m <= 0 or self.light_radius_m <= 0 or self.clear_start_m < 0:
            raise ValueError("SessionConfig radii must be positive")


def _api(gui: bool):
    if gui:
        try:
            import traci  # noqa: PLC0415 - optional, only for --gui
        except ImportError:
            raise SimulationError("--gui needs the traci package (pip install traci)") from None
        return traci
    import libsumo  # noqa: PLC0415 - imported on first use so importing sim/ stays cheap
    return libsumo


class SumoSession:
    """One SUMO simulation for one route.  Use as a context manager; ``close`` is idempotent."""

    def __init__(self, scenario: Scenario, config: SessionConfig, ego_spec: EgoVehicleSpec):
        self.scenario = scenario
        self.config = config
        self.ego_spec = ego_spec
        self._api = None
        self._type_cache: dict[str, tuple[float, float, float, int]] = {}

    # -- life cycle ---------------------------------------------------------------------
    def __enter__(self) -> "SumoSession":
        self.start()
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def start(self) -> None:
        api = _api(self.config.gui)
        binary = Path(sumo.SUMO_HOME) / "bin" / ("sumo-gui" if self.config.gui else "sumo")
        # SUMO's collision detection is off: the monitor judges collisions, and SUMO's findings
        # (warnings, under the scenarios' "warn") cost ~10 % of a step and went nowhere.
        cmd = [str(binary), "-c", str(self.scenario.cfg_path), "--seed", str(self.config.seed),
               "--step-length", str(self.scenario.step_length_s), "--no-step-log", "true",
               "--no-warnings", "true", "--duration-log.disable", "true", "--collision.action", "none"]
        if self.config.gui:
            cmd += ["--start", "true", "--quit-on-end", "true"]
            if not shutil.which(str(binary)):
                raise SimulationError(f"sumo-gui not found at {binary}")
        try:
            api.start(cmd)
        except Exception as exc:
            raise SimulationError(f"SUMO failed to start on {self.scenario.cfg_path}: {exc}") from None
        self._api = api
        C = api.constants if hasattr(api, "constants") else api
        self._C = C
        self._tls_var = C.TL_RED_YELLOW_GREEN_STATE
        self._lights: set[str] = set()  # subscribed traffic lights
        self._lights_at: tuple[float, float] | None = None  # the ego position they were chosen for
        self._light_stops: list[tuple[str, list[tuple[float, float]]]] = []  # per light, its stop lines

    def close(self) -> None:
        if self._api is not None:
            api, self._api = self._api, None
            try:
                api.close()
            except Exception:  # already closed or crashed: nothing left to release
                pass

    def run_bare(self, steps: int) -> None:
        """Step the scenario ``steps`` times with no ego and no subscriptions (the benchmark baseline)."""
        for _ in range(steps):
            self._api.simulationStep()

    # -- the ego ------------------------------------------------------------------------
    def spawn_ego(self, plan: RoutePlan) -> EgoDynamicsState:
        """Insert the ego at the plan's first point, heading along the lane, at rest."""
        api, C, spec = self._api, self._C, self.ego_spec
        if EGO_TYPE not in api.vehicletype.getIDList():
            api.vehicletype.copy("DEFAULT_VEHTYPE", EGO_TYPE)
            api.vehicletype.setVehicleClass(EGO_TYPE, "passenger")
            api.vehicletype.setLength(EGO_TYPE, spec.length_m)
            api.vehicletype.setWidth(EGO_TYPE, spec.width_m)
            api.vehicletype.setHeight(EGO_TYPE, spec.height_m)
            api.vehicletype.setColor(EGO_TYPE, (230, 30, 30, 255))
            api.vehicletype.setShapeClass(EGO_TYPE, "passenger/sedan")
        api.route.add(EGO_ROUTE, list(plan.edges))
        self._light_stops = [(tls, [tuple(api.lane.getShape(lane)[-1][:2])
                                    for lane in sorted(set(api.trafficlight.getControlledLanes(tls)))])
                             for tls in api.trafficlight.getIDList()]
        x, y, _ = plan.xyz[0]
        yaw = float(plan.yaw[0])
        self._clear_start(x, y)
        first_lane = plan.lane_ids[0]
        api.vehicle.add(EGO_ID, EGO_ROUTE, typeID=EGO_TYPE, depart="now",
                        departLane=str(first_lane.rsplit("_", 1)[1]), departSpeed="0", arrivalPos="max")
        api.vehicle.setSpeedMode(EGO_ID, 0)
        api.vehicle.setLaneChangeMode(EGO_ID, 0)
        state = EgoDynamicsState(x=float(x), y=float(y), yaw=yaw)
        self.apply_ego(state)
        # the ego's own z and lane come from its entry in its vehicle context (see snapshot)
        r = self.config.context_radius_m
        api.vehicle.subscribeContext(EGO_ID, C.CMD_GET_VEHICLE_VARIABLE, r, [
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION,
            C.VAR_SIGNALS])
        api.vehicle.subscribeContext(EGO_ID, C.CMD_GET_PERSON_VARIABLE, r, [
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION,
            C.VAR_VEHICLE])
        if self.config.gui:
            api.gui.trackVehicle("View #0", EGO_ID)
            api.gui.setZoom("View #0", 800)
        return state

    def _clear_start(self, x: float, y: float) -> None:
        """Remove background vehicles that would overlap the ego's start box."""
        api, r = self._api, self.config.clear_start_m
        for vid in api.vehicle.getIDList():
            px, py = api.vehicle.getPosition(vid)
            if math.hypot(px - x, py - y) < r + self.ego_spec.length_m:
                api.vehicle.remove(vid)

    def apply_ego(self, state: EgoDynamicsState) -> None:
        """Move the SUMO ego to the dynamics pose (moveToXY takes the front bumper and a SUMO angle)."""
        fx, fy = centre_to_front(state.x, state.y, state.yaw, self.ego_spec.length_m)
        self._api.vehicle.moveToXY(EGO_ID, "", -1, fx, fy, yaw_to_sumo_angle(state.yaw),
                                   keepRoute=2, matchThreshold=MATCH_THRESHOLD_M)
        if self.config.gui:
            self._api.vehicle.setSpeed(EGO_ID, max(0.0, state.speed_mps))
        at = self._lights_at
        if at is None or (state.x - at[0]) ** 2 + (state.y - at[1]) ** 2 > LIGHT_MARGIN_M ** 2:
            self._choose_lights(state.x, state.y)

    def _choose_lights(self, x: float, y: float) -> None:
        """Subscribe to the lights near (x, y) (see :data:`LIGHT_MARGIN_M`), before the step that
        fills their results, and drop the others: SUMO then reports only lights that can matter."""
        r2 = (self.config.light_radius_m + LIGHT_MARGIN_M) ** 2
        near = {tls for tls, stops in self._light_stops if any((sx - x) ** 2 + (sy - y) ** 2 <= r2 for sx, sy in stops)}
        for tls in sorted(self._lights - near):
            self._api.trafficlight.unsubscribe(tls)
        for tls in sorted(near - self._lights):
            self._api.trafficlight.subscribe(tls, [self._tls_var])
        self._lights, self._lights_at = near, (x, y)

    def step(self) -> None:
        try:
            self._api.simulationStep()
        except Exception as exc:
            raise SimulationError(f"SUMO step failed: {exc}") from None

    # -- the snapshot -------------------------------------------------------------------
    def snapshot(self, tick: int, ego: EgoDynamicsState, control: Control) -> WorldSnapshot:
        """The world at ``tick``: the ego from the dynamics (SUMO adds z and the lane it mapped
        the ego to), the actors and lights from the subscriptions."""
        C, spec = self._C, self.ego_spec
        results = self._api.vehicle.getContextSubscriptionResults(EGO_ID)
        own = results.get(EGO_ID) or self._ego_off_network()
        ego_state = EgoState(
            x=ego.x, y=ego.y, z=float(own[C.VAR_POSITION3D][2]), yaw=ego.yaw, speed_mps=ego.speed_mps,
            accel_mps2=ego.accel_mps2, steer_rad=ego.steer_rad, length=spec.length_m, width=spec.width_m,
            height=spec.height_m, lane_id=own[C.VAR_LANE_ID], lane_pos=float(own[C.VAR_LANEPOSITION]),
            control=control)
        tls = {tid: res[self._tls_var] for tid, res in self._api.trafficlight.getAllSubscriptionResults().items()}
        return WorldSnapshot(tick=tick, step_length_s=self.scenario.step_length_s, ego=ego_state,
                             actors=self._actors(results), tls_states=tls)

    def _ego_off_network(self) -> dict:
        """The ego's variables when SUMO has it off the network: the context results of a vehicle
        on no lane leave it out (only an agent that leaves the road gets here)."""
        v, C = self._api.vehicle, self._C
        if EGO_ID not in v.getIDList():
            raise SimulationError("the ego vehicle left the SUMO simulation")
        return {C.VAR_POSITION3D: v.getPosition3D(EGO_ID), C.VAR_LANE_ID: v.getLaneID(EGO_ID),
                C.VAR_LANEPOSITION: v.getLanePosition(EGO_ID)}

    def _type(self, type_id: str) -> tuple[float, float, float, int]:
        info = self._type_cache.get(type_id)
        if info is None:
            vt = self._api.vehicletype
            vclass = vt.getVehicleClass(type_id)
            info = (vt.getLength(type_id), vt.getWidth(type_id), vt.getHeight(type_id),
                    int(_KIND_OF_VCLASS.get(vclass, ActorKind.CAR)))
            self._type_cache[type_id] = info
        return info

    def _actors(self, results: dict) -> Actors:
        """Actors from the context results, in id order (deterministic).  Plain math per actor:
        there are a handful, and numpy calls on tiny arrays would cost more than the work."""
        C = self._C
        POS, ANGLE, SPEED, TYPE, LANE, LANEPOS, SIGNALS, VEHICLE = (
            C.VAR_POSITION3D, C.VAR_ANGLE, C.VAR_SPEED, C.VAR_TYPE, C.VAR_LANE_ID, C.VAR_LANEPOSITION, C.VAR_SIGNALS,
            C.VAR_VEHICLE)
        pedestrian, types = int(ActorKind.PEDESTRIAN), self._type_cache
        rows = []
        for aid in sorted(results):
            res = results[aid]
            is_person = VEHICLE in res
            if aid == EGO_ID or (is_person and res[VEHICLE]):
                continue  # the ego; a person riding in a vehicle
            type_id = res[TYPE]
            length, width, height, kind = types.get(type_id) or self._type(type_id)
            x, y, z = res[POS]
            yaw = sumo_angle_to_yaw(res[ANGLE])
            if is_person:  # a person's position is its centre; a vehicle's its front bumper
                kind, signals = pedestrian, 0
            else:
                (x, y), signals = front_to_centre(x, y, yaw, length), res[SIGNALS]
            rows.append((aid, type_id, kind, x, y, z, yaw, res[SPEED], length, width, height, res[LANE],
                         res[LANEPOS], signals))
        return Actors.from_rows(rows)
