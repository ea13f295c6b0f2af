"""A scenario: a plain SUMO ``.sumocfg`` plus its ego routes in the sidecar ``<stem>.routes.xml``.

The sumocfg is read only for the files it names and its step length and seed;
SUMO itself loads it unchanged (so ``sumo-gui -c`` opens the same scenario).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from ctxdrive_sumo.errors import ScenarioError
from ctxdrive_sumo.routes.plan import RouteSpec
from ctxdrive_sumo.routes.xml import parse_xml, read_routes

STEP_LENGTH_S = 0.05  # 20 Hz, as the Leaderboard


@dataclass(frozen=True)
class Scenario:
    """Paths and settings of one scenario (all paths absolute)."""

    name: str
    cfg_path: Path
    net_path: Path
    route_files: tuple[Path, ...]  # background traffic (vehicles, persons)
    additional_files: tuple[Path, ...]  # obstacles etc.
    step_length_s: float
    seed: int
    routes_path: Path  # the ego routes (Leaderboard schema)

    def read_routes(self) -> list[RouteSpec]:
        return read_routes(self.routes_path)


def _option(root: ET.Element, name: str) -> str | None:
    for elem in root.iter(name):
        value = elem.get("value")
        if value is not None:
            return value
    return None


def _files(cfg: Path, value: str | None) -> tuple[Path, ...]:
    if not value:
        return ()
    return tuple((cfg.parent / item.strip()).resolve() for item in value.split(",") if item.strip())


def load_scenario(cfg_path: str | Path, routes_path: str | Path | None = None) -> Scenario:
    """Read and validate a sumocfg; ``routes_path`` overrides the ``<stem>.routes.xml`` sidecar."""
    cfg = Path(cfg_path).resolve()
    root = parse_xml(cfg, cfg_path, "scenario file not found", "malformed sumocfg")
    if root.tag not in ("configuration", "sumoConfiguration"):
        raise ScenarioError(cfg_path, f"not a SUMO configuration (root element <{root.tag}>)")
    nets = _files(cfg, _option(root, "net-file"))
    if len(nets) != 1:
        raise ScenarioError(cfg_path, "needs exactly one <net-file>")
    route_files = _files(cfg, _option(root, "route-files"))
    additional = _files(cfg, _option(root, "additional-files"))
    for path in (*nets, *route_files, *additional):
        if not path.is_file():
            raise ScenarioError(cfg_path, f"names a file that does not exist: {path}")
    step = _option(root, "step-length")
    try:
        step_s = float(step) if step is not None else STEP_LENGTH_S
        seed = int(_option(root, "seed") or 0)
    except ValueError as exc:
        raise ScenarioError(cfg_path, f"bad <step-length> or <seed>: {exc}") from None
    if abs(step_s - STEP_LENGTH_S) > 1e-9:
        raise ScenarioError(cfg_path, f"step-length must be {STEP_LENGTH_S} s (20 Hz), got {step_s}")
    sidecar = Path(routes_path).resolve() if routes_path else cfg.with_name(cfg.stem + ".routes.xml")
    if not sidecar.is_file():
        raise ScenarioError(sidecar, "route file not found" + ("" if routes_path else
                                                              f" (the ego routes sidecar of {cfg.name})"))
    return Scenario(name=cfg.stem, cfg_path=cfg, net_path=nets[0], route_files=route_files,
                    additional_files=additional, step_length_s=step_s, seed=seed, routes_path=sidecar)


def sumocfg_text(net_file: str, route_files: tuple[str, ...], additional_files: tuple[str, ...] = (),
                 time_to_teleport_s: int = 240) -> str:
    """A plain SUMO configuration (paths relative to it) as this project writes them: step 0.05 s,
    begin 0, seed 0, collisions only warned about; ``sumo`` and ``sumo-gui`` open it unchanged."""
    additional = f'\n        <additional-files value="{",".join(additional_files)}"/>' if additional_files else ""
    return f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="{net_file}"/>
        <route-files value="{",".join(route_files)}"/>{additional}
    </input>
    <time>
        <begin value="0"/>
        <step-length value="{STEP_LENGTH_S}"/>
    </time>
    <processing>
        <time-to-teleport value="{time_to_teleport_s}"/>
        <collision.action value="warn"/>
        <collision.check-junctions value="true"/>
    </processing>
    <random_number>
        <seed value="0"/>
    </random_number>
</configuration>
"""


def parse_route_ids(text: str) -> list[str]:
    """'16,18-20' -> ['16', '18', '19', '20'] (ranges need integer ids)."""
    ids: list[str] = []
    for part in (p.strip() for p in text.split(",")):
        if not part:
            continue
        if "-" in part.lstrip("-"):
            lo, hi = part.split("-", 1)
            try:
                a, b = int(lo), int(hi)
            except ValueError:
                raise ValueError(f"bad route id range {part!r}") from None
            if b < a:
                raise ValueError(f"empty route id range {part!r}")
            ids.extend(str(i) for i in range(a, b + 1))
        else:
            ids.append(part)
    return ids
