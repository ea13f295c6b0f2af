"""Shared helpers of the sensor tests (no tests here): hand-built snapshots on the real fixture nets."""

from __future__ import annotations

from ctxdrive_sumo.sim.snapshot import ActorKind, Actors, EgoState, WorldSnapshot

CAR_SIZE = (4.6, 1.9, 1.5)
TRUCK_SIZE = (8.0, 2.5, 3.2)
PED_SIZE = (0.3, 0.5, 1.7)


def ego(x: float, y: float, yaw: float = 0.0, z: float = 0.0) -> EgoState:
    return EgoState(float(x), float(y), z, yaw, 5.0, 0.0, 0.0, 4.6, 1.9, 1.5, "", 0.0)


def actor(actor_id: str, kind: ActorKind, x: float, y: float, yaw: float = 0.0, z: float = 0.0,
          size: tuple[float, float, float] | None = None) -> tuple:
    """One row for ``Actors.from_rows``."""
    if size is None:
        size = {ActorKind.PEDESTRIAN: PED_SIZE, ActorKind.TRUCK: TRUCK_SIZE}.get(kind, CAR_SIZE)
    return (actor_id, "t", int(kind), float(x), float(y), float(z), float(yaw), 0.0, *size, "", 0.0, 0)


def snapshot(ego_state: EgoState, rows: list[tuple] = (), tls_states: dict[str, str] | None = None,
             tick: int = 0) -> WorldSnapshot:
    return WorldSnapshot(tick, 0.05, ego_state, Actors.from_rows(list(rows)), dict(tls_states or {}))


def write_obstacles(path, polys: list[tuple[str, str, list[tuple[float, float]], float, float]]):
    """Write a scenario obstacles file: polys = [(id, type, [(x, y), ...], z_m, height_m)]."""
    lines = ["<additional>"]
    for pid, ptype, pts, z, h in polys:
        shape = " ".join(f"{x},{y}" for x, y in pts)
        lines.append(f'  <poly id="{pid}" type="{ptype}" shape="{shape}" color="0.5,0.5,0.5" layer="1">'
                     f'<param key="z" value="{z}"/><param key="height" value="{h}"/></poly>')
    lines.append("</additional>")
    path.write_text("\n".join(lines) + "\n")
    return path
