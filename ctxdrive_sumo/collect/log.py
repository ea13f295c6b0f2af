"""The scene-log file format: one compressed ``.npz`` per route, written atomically, read validated.

A scene log holds, per saved frame, everything the sensors read from a
:class:`~ctxdrive_sumo.sim.snapshot.WorldSnapshot` (so a frame rebuilt from the log renders
exactly as it did live) plus the labels' raw material (ego pose, control, target point,
command, expert flags).  Poses are in the world frame (SUMO network x east, y north, m; box
centres; yaw rad CCW from east) and stored as float64, the snapshot's own numbers, so the
rebuilt frame is bit-identical.  Strings (actor, type, lane and light ids, light states) are
stored once per route in ``strings`` and referenced by index.

Arrays (F frames, A actor rows over all frames, L light rows):

==================  =============  ==========================================================
``tick``            (F,) int64     tick of the frame (0 = the ego's start)
``ego``             (F, 11) f8     x, y, z, yaw, speed_mps, accel_mps2, steer_rad, length,
                                   width, height, lane_pos (``EGO_COLUMNS``)
``ego_lane``        (F,) int32     string index of the ego's lane id
``control``         (F, 3) f8      the expert's steer, throttle, brake (the label)
``applied``         (F, 3) f8      the control applied (differs inside noise bursts)
``target``          (F, 4) f8      target point world x, y and ego-frame x, y
``command``         (F,) int8      RoadOption of the target point
``flags``           (F,) uint8     ``FLAG_*`` bits
``actor_start``     (F + 1,) int64 frame f's actors are rows actor_start[f]:actor_start[f + 1]
``actor_f``         (A, 9) f8      x, y, z, yaw, speed, length, width, height, lane_pos
``actor_i``         (A, 5) int32   id, type id, kind, lane id, signals (ids: string indices)
``tls_start``       (F + 1,) int64 frame f's lights are rows tls_start[f]:tls_start[f + 1]
``tls``             (L, 2) int32   light id, link-state string (string indices)
``strings``         (S,) unicode   the string table
==================  =============  ==========================================================
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from ctxdrive_sumo.control import Control
from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.paths import atomic_write
from ctxdrive_sumo.sim.snapshot import Actors, EgoState, WorldSnapshot

LOG_FORMAT = 1
EGO_COLUMNS = ("x", "y", "z", "yaw", "speed_mps", "accel_mps2", "steer_rad", "length", "width", "height", "lane_pos")
FLAG_JUNCTION, FLAG_LIGHT, FLAG_VEHICLE, FLAG_PEDESTRIAN, FLAG_NOISE = 1, 2, 4, 8, 16
#: a hazard event runs at the frame (its type: the route's meta.json "events", by tick)
FLAG_EVENT = 32
FLAG_NAMES = {FLAG_JUNCTION: "junction", FLAG_LIGHT: "light", FLAG_VEHICLE: "vehicle",
              FLAG_PEDESTRIAN: "pedestrian", FLAG_NOISE: "noise", FLAG_EVENT: "event"}
_SHAPES = {"tick": (1, np.int64), "ego": (2, np.float64), "ego_lane": (1, np.int32), "control": (2, np.float64),
           "applied": (2, np.float64), "target": (2, np.float64), "command": (1, np.int8), "flags": (1, np.uint8),
           "actor_start": (1, np.int64), "actor_f": (2, np.float64), "actor_i": (2, np.int32),
           "tls_start": (1, np.int64), "tls": (2, np.int32), "strings": (1, None)}


class DatasetError(UserError):
    """A scene log or data folder that cannot be read: names the file and the problem."""

    def __init__(self, path: str | Path, problem: str):
        self.path, self.problem = Path(path), problem
        super().__init__(f"{self.path}: {problem}")


class LogBuilder:
    """Collects the frames of one route (the recorder appends, :meth:`arrays` makes the file's arrays)."""

    def __init__(self):
        self._index: dict[str, int] = {}
        self.tick: list[int] = []
        self.ego: list[tuple] = []
        self.ego_lane: list[int] = []
        self.control: list[tuple] = []
        self.applied: list[tuple] = []
        self.target: list[tuple] = []
        self.command: list[int] = []
        self.flags: list[int] = []
        self.actor_start = [0]
        self.actor_f: list[tuple] = []
        self.actor_i: list[tuple] = []
        self.tls_start = [0]
        self.tls: list[tuple] = []

    def _s(self, text: str) -> int:
        i = self._index.get(text)
        if i is None:
            i = self._index[text] = len(self._index)
        return i

    def __len__(self) -> int:
        return len(self.tick)

    def add(self, snap: WorldSnapshot, control: Control, applied: Control, target_world, target_ego,
            command: int, flags: int) -> None:
        """Append the frame of ``snap``; ``target_world`` / ``target_ego``: (2,) the target point in
        the world / ego frame, m."""
        e = snap.ego
        self.tick.append(snap.tick)
        self.ego.append((e.x, e.y, e.z, e.yaw, e.speed_mps, e.accel_mps2, e.steer_rad, e.length, e.width, e.height,
                         e.lane_pos))
        self.ego_lane.append(self._s(e.lane_id))
        self.control.append((control.steer, control.throttle, control.brake))
        self.applied.append((applied.steer, applied.throttle, applied.brake))
        self.target.append((float(target_world[0]), float(target_world[1]), float(target_ego[0]), float(target_ego[1])))
        self.command.append(int(command))
        self.flags.append(int(flags))
        # the rows the snapshot's Actors was made from (session order): the same numbers, no arrays built
        for row in snap.actors.rows:
            aid, type_id, kind, x, y, z, yaw, speed, length, width, height, lane, lane_pos, signals = row
            self.actor_f.append((x, y, z, yaw, speed, length, width, height, lane_pos))
            self.actor_i.append((self._s(aid), self._s(type_id), int(kind), self._s(lane), int(signals)))
        self.actor_start.append(len(self.actor_f))
        for tls_id, state in snap.tls_states.items():
            self.tls.append((self._s(tls_id), self._s(state)))
        self.tls_start.append(len(self.tls))

    def mark(self, flag: int) -> None:
        """Set ``flag`` on the last frame (e.g. a noise burst during the ticks it stands for)."""
        self.flags[-1] |= flag

    def arrays(self) -> dict[str, np.ndarray]:
        def arr(rows, dtype, width):
            return np.array(rows, dtype=dtype).reshape(-1, width) if width else np.array(rows, dtype=dtype)
        strings = np.array(list(self._index), dtype=str) if self._index else np.zeros(0, dtype="<U1")
        return {"tick": arr(self.tick, np.int64, 0), "ego": arr(self.ego, np.float64, len(EGO_COLUMNS)),
                "ego_lane": arr(self.ego_lane, np.int32, 0), "control": arr(self.control, np.float64, 3),
                "applied": arr(self.applied, np.float64, 3), "target": arr(self.target, np.float64, 4),
                "command": arr(self.command, np.int8, 0), "flags": arr(self.flags, np.uint8, 0),
                "actor_start": arr(self.actor_start, np.int64, 0), "actor_f": arr(self.actor_f, np.float64, 9),
                "actor_i": arr(self.actor_i, np.int32, 5), "tls_start": arr(self.tls_start, np.int64, 0),
                "tls": arr(self.tls, np.int32, 2), "strings": strings}


def _write_npz(f, arrays: dict[str, np.ndarray]) -> None:
    """What ``np.savez_compressed`` writes, with a fixed timestamp per member (numpy stamps the
    time of writing), so equal arrays give equal bytes."""
    with zipfile.ZipFile(f, mode="w", compression=zipfile.ZIP_DEFLATED) as zf:
        for key, value in arrays.items():
            info = zipfile.ZipInfo(f"{key}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            with zf.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, np.asanyarray(value), allow_pickle=False)


def write_log(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Write a scene log atomically (a deflated ``.npz`` that ``np.load`` reads; equal arrays
    give equal bytes)."""
    atomic_write(path, lambda f: _write_npz(f, arrays))


@dataclass(frozen=True, eq=False)
class SceneLog:
    """A validated scene log in memory (the arrays of the module docstring)."""

    path: Path
    arrays: dict

    def __len__(self) -> int:
        return len(self.arrays["tick"])

    def __getattr__(self, name: str) -> np.ndarray:
        """The array ``name`` (``log.ego`` is ``log.arrays["ego"]``)."""
        try:
            return self.__dict__["arrays"][name]
        except KeyError:
            raise AttributeError(name) from None

    @cached_property
    def string_list(self) -> list[str]:
        """``strings`` as Python strings (indexing a numpy string array makes a numpy scalar each time)."""
        return self.arrays["strings"].tolist()

    def ego_state(self, i: int, x: float | None = None, y: float | None = None, yaw: float | None = None) -> EgoState:
        """The ego of frame ``i`` (optionally moved to box centre ``x``, ``y`` and ``yaw``, world frame)."""
        e = self.arrays["ego"][i].tolist()
        steer, throttle, brake = self.arrays["applied"][i].tolist()
        return EgoState(x=e[0] if x is None else x, y=e[1] if y is None else y, z=e[2],
                        yaw=e[3] if yaw is None else yaw, speed_mps=e[4], accel_mps2=e[5], steer_rad=e[6],
                        length=e[7], width=e[8], height=e[9], lane_id=self.string_list[int(self.ego_lane[i])],
                        lane_pos=e[10], control=Control(steer, throttle, brake))

    def snapshot(self, i: int, step_length_s: float, ego: EgoState | None = None) -> WorldSnapshot:
        """The :class:`WorldSnapshot` of frame ``i`` as the sensors saw it (``ego``: another ego state)."""
        a = self.arrays
        strings = self.string_list
        lo, hi = int(a["actor_start"][i]), int(a["actor_start"][i + 1])
        rows = []
        for f, (aid, tid, kind, lane, signals) in zip(a["actor_f"][lo:hi].tolist(), a["actor_i"][lo:hi].tolist()):
            x, y, z, yaw, speed, length, width, height, lane_pos = f
            rows.append((strings[aid], strings[tid], kind, x, y, z, yaw, speed, length, width, height,
                         strings[lane], lane_pos, signals))
        lo, hi = int(a["tls_start"][i]), int(a["tls_start"][i + 1])
        tls = {strings[t]: strings[s] for t, s in a["tls"][lo:hi].tolist()}
        return WorldSnapshot(tick=int(a["tick"][i]), step_length_s=step_length_s,
                             ego=ego if ego is not None else self.ego_state(i),
                             actors=Actors.from_rows(rows), tls_states=tls)


def _check(path: Path, a: dict) -> None:
    """Raise DatasetError unless the arrays are those of a whole log (shapes, dtypes, offsets)."""
    for key, (ndim, dtype) in _SHAPES.items():
        if key not in a:
            raise DatasetError(path, f"not a scene log: array {key!r} missing")
        if a[key].ndim != ndim or (dtype is not None and a[key].dtype != dtype):
            raise DatasetError(path, f"array {key!r} is {a[key].ndim}-D {a[key].dtype}, expected {ndim}-D {dtype}")
    n = len(a["tick"])
    for key in ("ego", "ego_lane", "control", "applied", "target", "command", "flags"):
        if len(a[key]) != n:
            raise DatasetError(path, f"array {key!r} has {len(a[key])} rows for {n} frames")
    for start, rows in (("actor_start", "actor_f"), ("tls_start", "tls")):
        s = a[start]
        if len(s) != n + 1 or s[0] != 0 or s[-1] != len(a[rows]) or np.any(np.diff(s) < 0):
            raise DatasetError(path, f"array {start!r} does not index {rows!r}")
    if len(a["actor_i"]) != len(a["actor_f"]):
        raise DatasetError(path, "arrays 'actor_i' and 'actor_f' differ in length")
    if n > 1 and np.any(np.diff(a["tick"]) <= 0):
        raise DatasetError(path, "frame ticks are not increasing")
    n_str = len(a["strings"])
    for key in ("ego_lane", "actor_i", "tls"):
        ids = a[key] if key != "actor_i" else a[key][:, [0, 1, 3]]
        if ids.size and (ids.min() < 0 or ids.max() >= n_str):
            raise DatasetError(path, f"array {key!r} refers past the string table")


def read_log(path: str | Path) -> SceneLog:
    """Read and validate a scene log; a truncated, corrupt or foreign file raises :class:`DatasetError`."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except FileNotFoundError:
        raise DatasetError(path, "scene log not found") from None
    except (zipfile.BadZipFile, ValueError, OSError, EOFError, KeyError) as exc:
        raise DatasetError(path, f"truncated or corrupt scene log ({type(exc).__name__}: {exc})") from None
    _check(path, arrays)
    return SceneLog(path, arrays)
