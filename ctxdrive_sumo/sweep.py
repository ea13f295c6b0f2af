"""Sweeps: one evaluation per agent (or per checkpoint), side by side, and a comparison table.

``sumo-eval SCENARIO --agent A --agent B`` (or ``--agent policy --checkpoint c1 --checkpoint c2``)
runs each entry into its own run folder under one sweep folder, then writes::

    SWEEP_DIR/<label>/                 an ordinary run folder per entry (routes.csv, summary.csv, ...)
    SWEEP_DIR/comparison.csv           one row per entry: DS, RC, IP means and std over repetitions
    SWEEP_DIR/comparison.png           a bar chart of the same, with std error bars

The mean of a metric is the mean over every route and repetition; its std is the standard
deviation (ddof 1) of the per-repetition means (the mean over the routes of repetition r), the
paper's "mean +- std over repetitions"; with one repetition it is empty.
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from ctxdrive_sumo.errors import UserError

COMPARISON_CSV = "comparison.csv"
COMPARISON_PNG = "comparison.png"
METRICS = (("DS", "driving_score"), ("RC", "route_completion_pct"), ("IP", "infraction_penalty"))
COLUMNS = ("label", "agent", "agent_config", "routes", "repetitions",
           "ds_mean", "ds_std", "rc_mean", "rc_std", "ip_mean", "ip_std")


@dataclass(frozen=True)
class SweepEntry:
    """One evaluation of a sweep: the agent spec, its config (checkpoint), its folder name."""

    agent: str
    agent_config: str | None
    label: str


def sweep_entries(agents: Sequence[str], configs: Sequence[str]) -> list[tuple[str, str | None]]:
    """The (agent, config) pairs asked for by repeated ``--agent`` and ``--checkpoint``: several
    agents share one config (or none); several configs belong to one agent."""
    agents = list(agents) or ["expert"]
    if len(agents) > 1 and len(configs) > 1:
        raise UserError("a sweep takes several --agent or several --checkpoint values, not both")
    if len(configs) > 1:
        return [(agents[0], c) for c in configs]
    return [(a, configs[0] if configs else None) for a in agents]


def _label(agent: str, config: str | None, by_config: bool) -> str:
    if by_config and config is not None:
        name = Path(config).stem
    else:
        name = agent.rsplit(":", 1)[1] if ":" in agent else Path(agent).stem
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "agent"


def labelled(pairs: Sequence[tuple[str, str | None]]) -> list[SweepEntry]:
    """Entries with unique folder names: the class (or built-in) name, or the checkpoint's stem
    when the entries differ by checkpoint; repeats get ``_2``, ``_3``."""
    by_config = len({c for _, c in pairs}) > 1
    seen: dict[str, int] = {}
    entries = []
    for agent, config in pairs:
        base = _label(agent, config, by_config)
        seen[base] = seen.get(base, 0) + 1
        entries.append(SweepEntry(agent, config, base if seen[base] == 1 else f"{base}_{seen[base]}"))
    return entries


def comparison_row(entry: SweepEntry, records: Sequence) -> dict:
    """The comparison table's row of one entry (see module docstring)."""
    reps = sorted({r.repetition for r in records})
    row = {"label": entry.label, "agent": entry.agent, "agent_config": entry.agent_config or "",
           "routes": len({r.route_id for r in records}), "repetitions": len(reps)}
    for short, attr in METRICS:
        values = [float(getattr(r, attr)) for r in records]
        per_rep = [np.mean([float(getattr(r, attr)) for r in records if r.repetition == k]) for k in reps]
        row[f"{short.lower()}_mean"] = float(np.mean(values)) if values else math.nan
        row[f"{short.lower()}_std"] = float(np.std(per_rep, ddof=1)) if len(per_rep) > 1 else math.nan
    return row


def comparison_csv(rows: Sequence[dict]) -> str:
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: (f"{v:.4f}" if isinstance(v, float) and v == v else ("" if isinstance(v, float) else v))
                         for k, v in row.items()})
    return out.getvalue()


def bar_chart(rows: Sequence[dict], width: int = 720, height: int = 420) -> np.ndarray:
    """A BGR image: per metric (DS, RC, IP x 100, all on 0..100) one bar per entry, a std error bar
    where there are repetitions, and a legend of the labels."""
    import cv2
    colors = [(180, 119, 31), (14, 127, 255), (44, 160, 44), (40, 39, 214), (189, 103, 148), (75, 86, 140)]
    img = np.full((height, width, 3), 255, np.uint8)
    left, right, top, bottom = 50, width - 10, 20, height - 60
    font = cv2.FONT_HERSHEY_SIMPLEX
    for v in range(0, 101, 20):  # the 0..100 axis
        y = int(bottom - (bottom - top) * v / 100)
        cv2.line(img, (left, y), (right, y), (220, 220, 220), 1)
        cv2.putText(img, str(v), (8, y + 4), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    group_w = (right - left) / len(METRICS)
    bar_w = max(4, int(group_w * 0.8 / max(1, len(rows))))
    for g, (short, _) in enumerate(METRICS):
        scale = 100.0 if short == "IP" else 1.0
        x0 = int(left + g * group_w + group_w * 0.1)
        for i, row in enumerate(rows):
            mean, std = row[f"{short.lower()}_mean"], row[f"{short.lower()}_std"]
            if mean != mean:
                continue
            x = x0 + i * bar_w
            y = int(bottom - (bottom - top) * min(100.0, mean * scale) / 100)
            cv2.rectangle(img, (x, y), (x + bar_w - 2, bottom), colors[i % len(colors)], -1)
            if std == std:
                cx, dy = x + bar_w // 2 - 1, int((bottom - top) * std * scale / 100)
                cv2.line(img, (cx, max(top, y - dy)), (cx, min(bottom, y + dy)), (0, 0, 0), 1)
        cv2.putText(img, "IP x100" if short == "IP" else short, (x0, bottom + 18), font, 0.5, (0, 0, 0), 1,
                    cv2.LINE_AA)
    for i, row in enumerate(rows):  # the legend
        x = left + (i % 4) * ((right - left) // 4)
        y = bottom + 38 + (i // 4) * 14
        cv2.rectangle(img, (x, y - 9), (x + 10, y), colors[i % len(colors)], -1)
        cv2.putText(img, row["label"][:24], (x + 14, y), font, 0.4, (0, 0, 0), 1, cv2.LINE_AA)
    return img


def write_comparison(sweep_dir: Path, rows: Sequence[dict]) -> None:
    """``comparison.csv`` and ``comparison.png`` into ``sweep_dir``, each written atomically."""
    import cv2

    from ctxdrive_sumo.paths import atomic_write, atomic_write_text
    atomic_write_text(sweep_dir / COMPARISON_CSV, comparison_csv(rows))
    _, data = cv2.imencode(".png", bar_chart(rows))
    atomic_write(sweep_dir / COMPARISON_PNG, lambda f: f.write(data.tobytes()))


def run_sweep(opts, sweep_dir: Path, entries: Sequence[SweepEntry],
              evaluate_one: Callable[[object], Sequence | None]) -> list[dict]:
    """Evaluate every entry with ``evaluate_one(options)`` (sumo-eval's single run) into
    ``sweep_dir/<label>``, then write the comparison; returns its rows.  With ``opts.resume`` an
    entry whose folder holds a run continues it, and a missing one starts."""
    from ctxdrive_sumo.report import RESULTS_JSON
    rows = []
    for entry in entries:
        out = sweep_dir / entry.label
        sub = replace(opts, agent=entry.agent, agent_config=entry.agent_config, out=out, sweep=(),
                      resume=opts.resume and (out / RESULTS_JSON).exists())
        records = evaluate_one(sub)
        if records is None:
            return rows
        rows.append(comparison_row(entry, records))
    write_comparison(sweep_dir, rows)
    return rows
