"""The agent plug-in API: ``Agent``, ``Observation``, ``AgentRoute`` (and ``Control``).

A plug-in is a class with::

    setup(config_path)        once, before the first route (config_path may be None)
    sensors() -> list[str]    names of the sensors it wants; only those are rendered
    sensor_config()           optional: the SensorConfig to render them with (rig, resolutions);
                              absent or None: the defaults (a trained network names its own)
    set_route(route)          at the start of each route: the sparse plan (GPS + world + commands)
    run_step(obs) -> Control  every tick (20 Hz)
    destroy()                 once, at the end
    shared_model(config_path, workers)   optional classmethod: with --workers N, a picklable factory
                              of one model for every job process (``ctxdrive_sumo.inference``;
                              each process then finds it with ``inference.process_model()``), or None

Plug-ins never import libsumo.  Frames: world = SUMO network frame (x east, y north, m);
ego frame = x forward, y left, m, origin at the ego's box centre.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, ClassVar, Mapping

import numpy as np

from ctxdrive_sumo.control import Control

if TYPE_CHECKING:
    from ctxdrive_sumo.routes.plan import RoutePlan
    from ctxdrive_sumo.sim.snapshot import WorldSnapshot
    from ctxdrive_sumo.world.map import WorldMap


@dataclass(frozen=True, eq=False)
class AgentRoute:
    """What an agent is told about its route (Leaderboard ``set_global_plan``).

    Attributes:
        route_id: the route's id.
        gps: (M, 3) latitude deg, longitude deg, altitude m of the sparse plan.
        world_xyz: (M, 3) the same points in the world frame, m.
        commands: (M,) int RoadOption of each point.
        dense: the full dense plan, only for privileged agents (None otherwise).
        world: the static map, only for privileged agents (None otherwise).
    """

    route_id: str
    gps: np.ndarray
    world_xyz: np.ndarray
    commands: np.ndarray
    dense: "RoutePlan | None" = None
    world: "WorldMap | None" = None


class _Vector:
    """A dataclass field for a small float vector: it keeps what ``__init__`` is given (a tuple
    of floats or an array) and reads as a float64 array, made on the first read.

    The runner fills these fields with tuples: a privileged agent that never reads them then
    costs no numpy call.  In the closed loop two small ``np.array`` calls a tick cost 2 % of
    the L2 misses of SUMO's step (numpy's long code paths evict SUMO from the cache).
    """

    def __set_name__(self, owner, name: str) -> None:
        self._key = "_" + name

    def __get__(self, obj, objtype=None) -> np.ndarray:
        if obj is None:
            raise AttributeError(self._key[1:])  # no default: the field is required
        value = obj.__dict__[self._key]
        if type(value) is not np.ndarray:
            value = obj.__dict__[self._key] = np.array(value, dtype=np.float64)
        return value

    def __set__(self, obj, value) -> None:
        obj.__dict__[self._key] = value


@dataclass(frozen=True, eq=False)
class Observation:
    """What an agent sees at one tick.

    Attributes:
        tick: integer tick index since the route started; time_s = tick * 0.05.
        speed_mps: forward speed (the Leaderboard speedometer).
        gps: (3,) latitude deg, longitude deg, altitude m (noise-free).
        compass_rad: heading as CARLA's IMU compass: 0 = north, clockwise, in [0, 2*pi).
        target_point: (2,) the next route target in the ego frame (x forward, y left), m.
        target_point_world: (3,) the same point in the world frame, m.
        command: int RoadOption of the target point (1 left, 2 right, 3 straight, 4 follow, 5/6 lane change).
        sensors: sensor name -> array, for the names the agent declared.
        privileged: the world snapshot, only for agents with ``privileged = True``.

    The vector fields (gps, target_point, target_point_world) take tuples or arrays and
    read as float64 arrays, made on first read.
    """

    tick: int
    time_s: float
    speed_mps: float
    gps: np.ndarray = _Vector()
    compass_rad: float
    target_point: np.ndarray = _Vector()
    target_point_world: np.ndarray = _Vector()
    command: int
    sensors: Mapping[str, np.ndarray] = field(default_factory=dict)
    privileged: "WorldSnapshot | None" = None


def yaw_to_compass(yaw_rad: float) -> float:
    """World yaw (rad, CCW from east) -> CARLA compass (rad, clockwise from north, [0, 2*pi))."""
    return (math.pi / 2.0 - yaw_rad) % (2.0 * math.pi)


class Agent:
    """Base class for agents.  Subclasses override ``run_step`` and what else they need.

    Set the class attribute ``privileged = True`` to receive the world snapshot in
    ``Observation.privileged`` and the dense plan and static map in ``AgentRoute``.
    """

    privileged: ClassVar[bool] = False

    def setup(self, config_path: str | None) -> None:
        """Called once before the first route; ``config_path`` is ``--agent-config`` or None."""

    def sensors(self) -> list[str]:
        """Names of the sensors to render each tick (see ctxdrive_sumo.sensors)."""
        return []

    def sensor_config(self):
        """The ``SensorConfig`` the sensors are rendered with; None means the defaults.  A network
        trained at other resolutions returns the one stored in its checkpoint."""
        return None

    def set_route(self, route: AgentRoute) -> None:
        """Called at the start of every route."""

    def run_step(self, obs: Observation) -> Control:
        raise NotImplementedError

    def destroy(self) -> None:
        """Called once after the last route."""
