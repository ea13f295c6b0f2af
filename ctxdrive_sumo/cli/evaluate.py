"""``sumo-eval``: evaluate an agent on a scenario's routes, Leaderboard 1.0 style.

    sumo-eval scenarios/town05_long.sumocfg                      # the expert on all ten routes
    sumo-eval scenarios/town05_long.sumocfg --agent my_agent.py:MyAgent --route-ids 16,18-20
    sumo-eval scenarios/town05_long.sumocfg --check              # plan and describe, do not drive
    sumo-eval scenarios/town05_long.sumocfg --out reports/run1 --resume
    sumo-eval scenarios/town05_long.sumocfg --workers 2 --repetitions 3   # two routes at a time
    sumo-eval scenarios/town05_long.sumocfg --agent expert --agent my_agent.py:MyAgent   # a sweep
    sumo-eval scenarios/town05_long.sumocfg --ray ray-head:6379 --workers 32      # on a Ray cluster
    sumo-eval scenarios/longest6.suite --protocol longest6      # a suite: 36 routes over six sumocfgs

Bad input is reported as one line on stderr with exit code 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from dataclasses import dataclass, replace
from datetime import datetime, timezone
from pathlib import Path

from ctxdrive_sumo.errors import UserError, run_command
from ctxdrive_sumo.jobs import add_job_arguments, workers_of

DEFAULT_REPORTS = Path("reports")


@dataclass(frozen=True)
class EvalOptions:
    """The parsed command line."""

    scenario: Path
    routes: Path | None
    route_ids: tuple[str, ...] | None
    repetitions: int
    seed: int | None
    out: Path | None
    agent: str
    agent_config: str | None
    protocol: str
    resume: bool
    gui: bool
    check: bool
    video: bool
    quiet: bool
    workers: int | None = 1  # job processes; None: jobs.default_workers (the command line's default)
    max_ticks: int | None = None  # stop every route after this many ticks (tests, smoke runs)
    ray: str | None = None  # --ray: a Ray cluster's address, '' for a local Ray; None: no Ray
    sweep: tuple[tuple[str, str | None], ...] = ()  # several (agent, config): one run each (sweep.py)
    no_events: bool = False  # --no-events: leave out the hazard events of <stem>.events.json

    def __post_init__(self):
        if self.repetitions < 1:
            raise UserError("--repetitions must be at least 1")
        from ctxdrive_sumo.jobs import check_job_options
        check_job_options(self.workers, self.ray)
        if self.gui and (self.workers not in (1, None) or self.ray is not None):
            raise UserError("--gui shows one simulation: use it with --workers 1, without --ray")
        if self.resume and self.out is None:
            raise UserError("--resume needs --out DIR: the folder of the run to continue")


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="sumo-eval", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario", type=Path, help="a .sumocfg (its ego routes are <stem>.routes.xml beside it), or a "
                                               ".suite file listing sumocfgs and their route ids (one run over all)")
    p.add_argument("--routes", type=Path, help="ego route file instead of the sidecar (Leaderboard XML)")
    p.add_argument("--route-ids", help="comma list and ranges of route ids, e.g. 16,18-20 (default: all)")
    p.add_argument("--repetitions", type=int, default=1, help="runs per route; repetition r uses seed S + r")
    p.add_argument("--seed", type=int, help="SUMO seed S (default: the sumocfg's <seed>, else 0)")
    p.add_argument("--out", type=Path, help="run folder (default: reports/<scenario>_<UTC timestamp>/)")
    p.add_argument("--agent", action="append",
                   help="expert (default) | policy | path/to/file.py:ClassName | package.module:ClassName; "
                        "give it again for a sweep: one run folder per agent and a comparison")
    p.add_argument("--agent-config", help="path handed to the agent's setup()")
    p.add_argument("--checkpoint", action="append",
                   help="the policy's checkpoint (shorthand for --agent-config, with --agent policy); "
                        "give it again for a sweep over checkpoints")
    p.add_argument("--protocol", default="leaderboard-1.0", choices=("leaderboard-1.0", "longest6"),
                   help="scoring protocol (longest6: stop-sign penalty 1.0)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out; finished routes are kept")
    p.add_argument("--gui", action="store_true", help="watch the run in sumo-gui (needs the gui extra)")
    add_job_arguments(p)
    p.add_argument("--max-ticks", type=int, help=argparse.SUPPRESS)  # smoke runs: cut every route
    p.add_argument("--check", action="store_true", help="plan and describe the routes without driving them")
    p.add_argument("--video", action="store_true", help="write an MP4 per route (BEV + cameras) into the run folder")
    p.add_argument("--no-events", action="store_true",
                   help="leave out the hazard events of <stem>.events.json beside the route file")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress bars, no table")
    return p


def parse_options(argv: list[str] | None) -> EvalOptions:
    from ctxdrive_sumo.scenario import parse_route_ids
    a = build_parser().parse_args(argv)
    try:
        ids = tuple(parse_route_ids(a.route_ids)) if a.route_ids else None
    except ValueError as exc:
        raise UserError(f"--route-ids: {exc}") from None
    if a.checkpoint is not None and a.agent_config is not None:
        raise UserError("--checkpoint is shorthand for --agent-config: give one of them")
    from ctxdrive_sumo.sweep import sweep_entries
    pairs = sweep_entries(a.agent or [], a.checkpoint or ([a.agent_config] if a.agent_config else []))
    workers = workers_of(a)
    return EvalOptions(scenario=a.scenario, routes=a.routes, route_ids=ids, repetitions=a.repetitions, seed=a.seed,
                       out=a.out, agent=pairs[0][0], agent_config=pairs[0][1], protocol=a.protocol,
                       resume=a.resume, gui=a.gui, check=a.check, video=a.video, quiet=a.quiet,
                       workers=workers, max_ticks=a.max_ticks, ray=a.ray,
                       sweep=tuple(pairs) if len(pairs) > 1 else (), no_events=a.no_events)


def select_routes(specs, route_ids, source: Path):
    if route_ids is None:
        return list(specs)
    by_id = {s.route_id: s for s in specs}
    unknown = [r for r in route_ids if r not in by_id]
    if unknown:
        raise UserError(f"{source}: unknown route id(s) {', '.join(unknown)}; the file has "
                        f"{', '.join(by_id) if len(by_id) <= 12 else f'{len(by_id)} routes'}")
    return [by_id[r] for r in route_ids]


def check_routes(scenario, world, specs, out=None, events=()) -> int:
    """Plan every route and print its summary (with its length against its key-point polyline)
    and the hazard ``events`` (EventSpecs) attached to it; returns 0, or 2 when any route has a
    problem (it cannot be planned, or it has a detour)."""
    from ctxdrive_sumo.errors import RouteError
    from ctxdrive_sumo.events.spec import attach_events
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.routes.summary import summarize
    out = out or sys.stdout  # looked up at the call: a redirected stdout (tests, callers) is honoured
    out.write(f"{scenario.cfg_path.name}: {len(specs)} route(s) in {scenario.routes_path.name}\n")
    out.write(f"{'route':>8} {'length_m':>9} {'keypts':>6} {'kp_len_m':>9} {'ratio':>5} {'junct':>5} "
              f"{'lights':>6} {'stops':>5} {'left':>4} {'right':>5} {'lanechg':>7}  problem\n")
    problems, lines = 0, []
    for spec in specs:
        try:
            plan = plan_route(world, spec)
            s = summarize(plan, world)
        except RouteError as exc:
            problems += 1
            out.write(f"{spec.route_id:>8} {'-':>9} {len(spec.keypoints):>6} {'':>9} {'':>5} {'':>5} {'':>6} "
                      f"{'':>5} {'':>4} {'':>5} {'':>7}  {exc.problem}\n")
            continue
        problem = "; ".join(f"detour between key points {k} and {k + 1}" for k in s.detours) or "-"
        problems += bool(s.detours)
        out.write(f"{s.route_id:>8} {s.length_m:9.1f} {s.keypoints:>6} {s.keypoint_length_m:9.1f} "
                  f"{s.length_ratio:5.2f} {s.junctions:>5} {s.signalized:>6} {s.stop_controlled:>5} "
                  f"{s.left_turns:>4} {s.right_turns:>5} {s.lane_changes:>7}  {problem}\n")
        attached = attach_events(plan, world, events) if events else ()
        lines.append(f"{s.route_id:>8}  " + (", ".join(f"{e.spec.event_id} {e.spec.type} at {e.s_m:.0f} m"
                                                       for e in attached) or "-") + "\n")
    if events:
        out.write(f"hazard events ({len(events)} in the events file):\n" + "".join(lines))
    return 2 if problems else 0


def default_out_dir(scenario_name: str) -> Path:
    stamp = datetime.now(timezone.utc).strftime("%Y%m%d-%H%M%S")
    return DEFAULT_REPORTS / f"{scenario_name}_{stamp}"


def load_inputs(opts: EvalOptions):
    """(name, path, [ScenarioRoutes], is a suite) of the command line's sumocfg or suite file, cut
    to ``--route-ids``."""
    from ctxdrive_sumo.scenario import load_scenario
    from ctxdrive_sumo.suite import ScenarioRoutes, is_suite, load_suite, select
    if is_suite(opts.scenario):
        if opts.routes is not None:
            raise UserError("--routes takes the routes of one sumocfg; a suite file names each sumocfg's routes")
        suite, parts = load_suite(opts.scenario)
        return suite.name, suite.path.resolve(), select(parts, opts.route_ids, suite.path), True
    scenario = load_scenario(opts.scenario, opts.routes)
    specs = select_routes(scenario.read_routes(), opts.route_ids, scenario.routes_path)
    return scenario.name, scenario.cfg_path, [ScenarioRoutes(scenario, tuple(specs))], False


def load_runset(opts: EvalOptions, inputs=None, worlds=None):
    """The :class:`~ctxdrive_sumo.suite.RunSet` of the command line: every route planned, so a bad
    route fails before anything runs (``inputs`` and ``worlds``: :func:`load_inputs`'s, if loaded)."""
    from ctxdrive_sumo.routes import plan_route
    from ctxdrive_sumo.suite import RunPart, RunSet
    from ctxdrive_sumo.world.map import load_world
    name, path, parts, suite = inputs or load_inputs(opts)
    worlds = worlds or [load_world(p.scenario.net_path, p.scenario.additional_files) for p in parts]
    return RunSet(name, path, tuple(RunPart(p.scenario, world, tuple(plan_route(world, s) for s in p.specs))
                                    for p, world in zip(parts, worlds)), suite=suite)


def run(opts: EvalOptions) -> int:
    from ctxdrive_sumo.paths import writable_dir
    from ctxdrive_sumo.world.map import load_world

    if opts.gui and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise UserError("--gui needs a display: set DISPLAY, or run under xvfb-run")
    inputs = load_inputs(opts)
    worlds = [load_world(p.scenario.net_path, p.scenario.additional_files) for p in inputs[2]]
    if opts.check:
        from ctxdrive_sumo.events.spec import scenario_events
        codes = [check_routes(p.scenario, world, list(p.specs),
                              events=() if opts.no_events else scenario_events(p.scenario.routes_path))
                 for p, world in zip(inputs[2], worlds)]
        return max(codes)
    runset = load_runset(opts, inputs, worlds)
    if opts.workers is None:
        from ctxdrive_sumo.jobs import default_workers
        opts = replace(opts, workers=1 if opts.gui else default_workers(len(runset.plans) * opts.repetitions))
    if opts.sweep:
        return _run_sweep(opts, runset)
    # and so does a bad --out; the folder itself is made by the report writer, once every input is checked
    out_dir = writable_dir(opts.out or default_out_dir(runset.name), "--out", keep=False)
    return 0 if _evaluate_one(opts, runset, out_dir) is not None else 1


def _check_agent(spec: str, config: str | None) -> None:
    """An agent spec that cannot be imported, or a missing config, fails before anything runs
    (job processes set the agent up)."""
    from ctxdrive_sumo.agents.loader import load_agent_class
    from ctxdrive_sumo.errors import AgentError
    load_agent_class(spec)
    if config is not None and not Path(config).exists():
        raise AgentError(f"{config}: agent config not found")


def _evaluate_one(opts: EvalOptions, runset, out_dir: Path):
    """One run folder: the agent set up here (one process), or in the job processes only."""
    from ctxdrive_sumo.agents.loader import create_agent
    from ctxdrive_sumo.evaluation import evaluate
    if opts.workers > 1 or opts.ray is not None:
        _check_agent(opts.agent, opts.agent_config)
        return evaluate(opts, runset, None, out_dir=out_dir)
    agent = create_agent(opts.agent, opts.agent_config)
    try:
        return evaluate(opts, runset, agent, out_dir=out_dir)
    finally:
        destroy = getattr(agent, "destroy", None)
        if destroy is not None:
            destroy()


def _run_sweep(opts: EvalOptions, runset) -> int:
    """Every (agent, config) of ``opts.sweep`` into its folder of one sweep folder, then the comparison."""
    from ctxdrive_sumo.paths import writable_dir
    from ctxdrive_sumo.sweep import COMPARISON_CSV, labelled, run_sweep
    for agent, config in opts.sweep:
        _check_agent(agent, config)
    sweep_dir = writable_dir(opts.out or default_out_dir(f"{runset.name}_sweep"), "--out", keep=False)
    entries = labelled(opts.sweep)
    rows = run_sweep(opts, sweep_dir, entries, lambda sub: _evaluate_one(sub, runset, sub.out))
    if len(rows) < len(entries):
        return 1
    if not opts.quiet:
        print((sweep_dir / COMPARISON_CSV).read_text(), end="")
        print(f"sweep: {sweep_dir}", file=sys.stderr)
    return 0


def main(argv: list[str] | None = None) -> int:
    return run_command("sumo-eval", lambda: run(parse_options(argv)), "continue with --resume")
