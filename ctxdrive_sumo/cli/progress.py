"""Progress on stderr (one bar per route, one line per running job of a parallel run; only on a
terminal) and the final results table."""

from __future__ import annotations

import sys
import time
from typing import Sequence, TextIO

from ctxdrive_sumo.hooks import Callback, RouteStart, StepInfo

BAR_WIDTH = 24


class ProgressCallback(Callback):
    """One progress line per route: id, completion so far, sim-time / wall-time factor.

    Redrawn in place (carriage return) at most every ``every_s`` of wall time, and only
    when ``stream`` is a terminal unless ``force`` is set.
    """

    def __init__(self, stream: TextIO | None = None, every_s: float = 0.2, force: bool = False):
        stream = self.stream = stream if stream is not None else sys.stderr  # sys.stderr of now, not of import
        self.every_s = every_s
        self.enabled = force or (hasattr(stream, "isatty") and stream.isatty())
        self._last = 0.0
        self._total = 0
        self._running: dict[int, str] = {}  # a parallel run's running jobs: index -> line
        self._block = 0  # the running lines drawn below the cursor's line

    def on_run_start(self, run) -> None:
        self._total = len(run.route_ids) * run.repetitions

    def on_route_start(self, route: RouteStart) -> None:
        self._last = 0.0
        self._route = route

    def on_step(self, step: StepInfo) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self._last < self.every_s:
            return
        self._last = now
        self._draw(step.route, step.route_completion_pct, step.snapshot.time_s, step.wall_time_s, end="")

    def on_route_end(self, route: RouteStart, record) -> None:
        if not self.enabled:
            return
        error = record.extra.get("error", "")
        line = self._line(route, record.route_completion_pct, record.sim_time_s, record.wall_time_s)
        line += f"  {record.status}{f' ({error})' if error else ''}"
        if self._running or self._block:  # a parallel run: the finished line goes above the running ones
            self._running.pop(route.index, None)
            self._redraw(finished=line)
        else:
            self.stream.write(f"\r{line}\n")
            self.stream.flush()

    def on_job_progress(self, route: RouteStart, pct: float, sim_s: float, wall_s: float) -> None:
        """A running job of a parallel run reports (jobs.py): one line per running job, redrawn
        together below the finished ones."""
        if self.enabled:
            self._running[route.index] = self._line(route, pct, sim_s, wall_s)
            self._redraw()

    def _redraw(self, finished: str | None = None) -> None:
        up = f"\x1b[{self._block}F" if self._block else "\r"  # to the first line of the running block
        lines = ([finished] if finished is not None else []) + [self._running[i] for i in sorted(self._running)]
        self.stream.write(up + "".join(f"{line}\x1b[K\n" for line in lines) + "\x1b[J")
        self._block = len(self._running)
        self.stream.flush()

    def _line(self, route: RouteStart, pct: float, sim_s: float, wall_s: float) -> str:
        filled = int(round(BAR_WIDTH * max(0.0, min(100.0, pct)) / 100.0))
        bar = "#" * filled + "-" * (BAR_WIDTH - filled)
        factor = sim_s / wall_s if wall_s > 0 else 0.0
        rep = f" rep {route.repetition}" if route.run.repetitions > 1 else ""
        return (f"[{route.index + 1}/{self._total}] route {route.route_id}{rep} |{bar}| "
                f"{pct:5.1f}%  {sim_s:6.0f} s sim  x{factor:5.1f} real time")

    def _draw(self, route: RouteStart, pct: float, sim_s: float, wall_s: float, end: str) -> None:
        self.stream.write(f"\r{self._line(route, pct, sim_s, wall_s)}{end}")
        self.stream.flush()


def _pct(value: float, width: int) -> str:
    return f"{value:{width}.1f}" if value == value else f"{'n/a':>{width}}"  # NaN: undefined


def results_table(records: Sequence) -> str:
    """A plain-text table of per-route results (what sumo-eval prints at the end).

    Per route: status, DS, RC, IP, success (ok), efficiency and comfort in %, the infractions;
    then the means (success as a rate) and the 95 % bootstrap intervals of DS, RC, IP and
    success rate, or why they are unavailable.
    """
    from ctxdrive_sumo.monitor import EventType, summarise
    from ctxdrive_sumo.monitor.scoring import record_success

    labels = ((EventType.COLLISION_PEDESTRIAN, "ped"), (EventType.COLLISION_VEHICLE, "veh"),
              (EventType.COLLISION_LAYOUT, "layout"), (EventType.RED_LIGHT, "red"), (EventType.STOP_SIGN, "stop"))
    header = (f"{'route':>8} {'rep':>3}  {'status':<40} {'DS':>6} {'RC':>6} {'IP':>5} {'ok':>5} {'eff%':>6} "
              f"{'comf%':>6}  infractions")
    lines = [header, "-" * len(header)]
    for r in records:
        counts = r.counts
        items = [f"{label} {counts[t]}" for t, label in labels if counts[t]]
        if r.outside_lanes_pct > 0:
            items.append(f"off-lane {r.outside_lanes_pct:.1f}%")
        ok = "yes" if record_success(r) else "no"
        lines.append(f"{r.route_id:>8} {r.repetition:>3}  {r.status:<40} {r.driving_score:6.2f} "
                     f"{r.route_completion_pct:6.2f} {r.infraction_penalty:5.3f} {ok:>5} "
                     f"{_pct(r.metrics.get('efficiency_pct', float('nan')), 6)} "
                     f"{_pct(r.metrics.get('comfort_pct', float('nan')), 6)}  {', '.join(items) or '-'}")
    if records:
        s = summarise(records)
        lines.append("-" * len(header))
        lines.append(f"{'mean':>8} {'':>3}  {f'{len(records)} route(s)':<40} {s.driving_score[0]:6.2f} "
                     f"{s.route_completion[0]:6.2f} {s.infraction_penalty[0]:5.3f} {s.success_rate_pct:4.0f}% "
                     f"{_pct(s.efficiency_pct[0], 6)} {_pct(s.comfort_pct[0], 6)}")
        lines.append(confidence_line(s))
    return "\n".join(lines)


def confidence_line(s) -> str:
    """The 95 % intervals of a :class:`~ctxdrive_sumo.monitor.Summary`, or why there are none."""
    if s.ci95 is None:
        return "95% CI: n/a (needs every route run at least twice: --repetitions 2 or more)"
    ci = s.ci95
    parts = [f"DS [{ci['driving_score'][0]:.2f}, {ci['driving_score'][1]:.2f}]",
             f"RC [{ci['route_completion'][0]:.2f}, {ci['route_completion'][1]:.2f}]",
             f"IP [{ci['infraction_penalty'][0]:.3f}, {ci['infraction_penalty'][1]:.3f}]",
             f"success [{ci['success_rate'][0]:.0f}, {ci['success_rate'][1]:.0f}]%"]
    return (f"95% CI ({s.bootstrap.resamples} bootstrap draws of each route's repetitions, seed "
            f"{s.bootstrap.seed}): " + "  ".join(parts))
