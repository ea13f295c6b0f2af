"""Suites: several sumocfgs evaluated as one run (``sumo-eval scenarios/longest6.suite``).

One sumocfg holds one network, so a benchmark over several towns is a plain text file, one
line per sumocfg with the route ids to drive on it::

    # the Longest6-style suite            (a '#' starts a comment, to the end of the line)
    town01_longest6.sumocfg  0-5          # route ids as --route-ids takes them
    town02_longest6.sumocfg               # no ids: every route of its sidecar

Paths are relative to the suite file's folder; each sumocfg's ego routes are its
``<stem>.routes.xml`` sidecar, its events the ``<stem>.events.json`` beside that.  Route ids
are unique over the suite: the run's records, ``--route-ids`` and ``--resume`` key a route by
(route id, repetition), as in a run of one sumocfg.  A bad line is one
:class:`~ctxdrive_sumo.errors.ScenarioError` naming the suite file and the line.

:class:`RunSet` is what an evaluation drives: the routes of one sumocfg, or of a suite's
sumocfgs, each part with its scenario, world and plans.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ctxdrive_sumo.errors import ScenarioError, UserError
from ctxdrive_sumo.scenario import Scenario, load_scenario, parse_route_ids

if TYPE_CHECKING:  # annotations only
    from ctxdrive_sumo.routes.plan import RoutePlan, RouteSpec
    from ctxdrive_sumo.world.map import WorldMap

SUITE_SUFFIX = ".suite"


def is_suite(path: str | Path) -> bool:
    """Whether ``path`` names a suite file (by its ``.suite`` suffix)."""
    return Path(path).suffix == SUITE_SUFFIX


@dataclass(frozen=True)
class SuiteLine:
    """One line of a suite file: a sumocfg (absolute path) and its route ids (None: all)."""

    cfg_path: Path
    route_ids: tuple[str, ...] | None
    line: int


@dataclass(frozen=True)
class Suite:
    """A parsed suite file."""

    path: Path
    lines: tuple[SuiteLine, ...]

    @property
    def name(self) -> str:
        return self.path.stem


def _where(path: Path, line: int) -> str:
    return f"{path}:{line}"


def read_suite(path: str | Path) -> Suite:
    """Parse the suite file ``path`` (see the module docstring); checks its syntax only."""
    given = Path(path)
    try:
        text = given.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ScenarioError(given, "suite file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(given, f"cannot read the suite file: {getattr(exc, 'strerror', None) or exc}") from None
    base, lines, seen = given.resolve().parent, [], {}
    for n, raw in enumerate(text.splitlines(), start=1):
        words = raw.split("#", 1)[0].split()
        if not words:
            continue
        if not words[0].endswith(".sumocfg"):
            raise ScenarioError(_where(given, n), f"expected a .sumocfg path first on the line, got {words[0]!r}")
        cfg = (base / words[0]).resolve()
        if cfg in seen:
            raise ScenarioError(_where(given, n), f"{words[0]} is already on line {seen[cfg]}")
        seen[cfg] = n
        ids = None
        if len(words) > 1:
            try:
                ids = tuple(parse_route_ids(",".join(words[1:])))
            except ValueError as exc:
                raise ScenarioError(_where(given, n), f"route ids: {exc}") from None
            if not ids:
                raise ScenarioError(_where(given, n), "no route ids after the sumocfg")
        lines.append(SuiteLine(cfg_path=cfg, route_ids=ids, line=n))
    if not lines:
        raise ScenarioError(given, "the suite file lists no sumocfg")
    return Suite(path=given, lines=tuple(lines))


@dataclass(frozen=True)
class ScenarioRoutes:
    """A scenario and the route specs of a run to drive on it (before the world is loaded)."""

    scenario: Scenario
    specs: tuple["RouteSpec", ...]


def load_suite(path: str | Path) -> tuple[Suite, list[ScenarioRoutes]]:
    """Read the suite, load every sumocfg and its routes; a problem of any is a ScenarioError
    naming the suite file and the line (a missing sumocfg, an unknown or repeated route id)."""
    suite = read_suite(path)
    parts, owner = [], {}
    for item in suite.lines:
        where = _where(suite.path, item.line)
        try:
            scenario = load_scenario(item.cfg_path)
            specs = scenario.read_routes()
        except ScenarioError as exc:
            raise ScenarioError(where, str(exc)) from None
        if item.route_ids is not None:
            by_id = {s.route_id: s for s in specs}
            unknown = [r for r in item.route_ids if r not in by_id]
            if unknown:
                raise ScenarioError(where, f"unknown route id(s) {', '.join(unknown)} in {scenario.routes_path.name}")
            specs = [by_id[r] for r in item.route_ids]
        for s in specs:
            if s.route_id in owner:
                raise ScenarioError(where, f"route id {s.route_id} is also on line {owner[s.route_id]}: a suite's "
                                           f"route ids must be unique (they key its records)")
            owner[s.route_id] = item.line
        parts.append(ScenarioRoutes(scenario, tuple(specs)))
    return suite, parts


def select(parts: list[ScenarioRoutes], route_ids, source: Path) -> list[ScenarioRoutes]:
    """The parts cut to ``route_ids`` (``--route-ids``; None: all), in suite order; parts left
    without a route are dropped.  An id no part has is a UserError naming ``source``."""
    if route_ids is None:
        return parts
    known = {s.route_id for p in parts for s in p.specs}
    unknown = [r for r in route_ids if r not in known]
    if unknown:
        raise UserError(f"{source}: unknown route id(s) {', '.join(unknown)}; the suite has "
                        f"{len(known)} routes")
    wanted = set(route_ids)
    cut = [ScenarioRoutes(p.scenario, tuple(s for s in p.specs if s.route_id in wanted)) for p in parts]
    return [p for p in cut if p.specs]


@dataclass(frozen=True)
class RunPart:
    """One sumocfg of a run: its scenario, world and the planned routes driven on it."""

    scenario: Scenario
    world: "WorldMap"
    plans: tuple["RoutePlan", ...]


@dataclass(frozen=True)
class RunSet:
    """What one run drives: the routes of a sumocfg (one part), or of a suite's sumocfgs.

    ``name`` and ``path`` are the sumocfg's stem and path, or the suite's; they name the run
    (its default folder, results.json), while each route's record names its own sumocfg.
    """

    name: str
    path: Path
    parts: tuple[RunPart, ...]
    suite: bool = False

    @property
    def plans(self) -> list["RoutePlan"]:
        """Every route's plan, in run order (part by part)."""
        return [plan for part in self.parts for plan in part.plans]

    def part_of(self) -> dict[str, RunPart]:
        """Route id -> the part that drives it."""
        return {plan.route_id: part for part in self.parts for plan in part.plans}
