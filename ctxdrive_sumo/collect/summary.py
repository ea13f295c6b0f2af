"""``sumo-collect summary DATA_DIR``: what a data folder holds, as text and one PNG of histograms.

Counts every finished route (a ``meta.json`` with its log) under the folder: hours of saved
frames (frames / hz), frames, km driven, failed routes; per town; per command (RoadOption)
and per expert flag.  The PNG shows the histograms of the ego speed and of the command.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from ctxdrive_sumo.collect.loader import find_routes
from ctxdrive_sumo.collect.log import FLAG_NAMES, DatasetError, read_log
from ctxdrive_sumo.routes.plan import RoadOption

SUMMARY_PNG = "summary.png"
SPEED_BIN_MPS = 1.0
_SHORT = {1: "left", 2: "right", 3: "straight", 4: "follow", 5: "chg left", 6: "chg right"}


@dataclass
class _Totals:
    routes: int = 0
    failed: int = 0
    frames: int = 0
    hours: float = 0.0
    km: float = 0.0

    def add(self, meta: dict) -> None:
        self.routes += 1
        self.failed += bool(meta["failed"])
        self.frames += int(meta["frames"])
        self.hours += int(meta["frames"]) / float(meta["hz"]) / 3600.0
        self.km += float(meta["driven_m"]) / 1000.0


@dataclass
class DatasetSummary:
    """Totals of a data folder (see module docstring)."""

    total: _Totals = field(default_factory=_Totals)
    towns: dict[str, _Totals] = field(default_factory=dict)
    commands: Counter = field(default_factory=Counter)
    flags: Counter = field(default_factory=Counter)
    speeds_mps: list[np.ndarray] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    def text(self) -> str:
        t = self.total
        lines = [f"{t.routes} route(s) ({t.failed} failed by the expert), {t.frames} frames, {t.hours:.3f} h, "
                 f"{t.km:.2f} km", "", f"{'town':<10} {'routes':>6} {'failed':>6} {'frames':>8} {'hours':>7} {'km':>7}"]
        for town, v in sorted(self.towns.items()):
            lines.append(f"{town:<10} {v.routes:>6} {v.failed:>6} {v.frames:>8} {v.hours:7.3f} {v.km:7.2f}")
        n = max(1, t.frames)
        lines += ["", "command          frames   share"]
        for cmd in sorted(self.commands):
            name = RoadOption(cmd).name if cmd in RoadOption._value2member_map_ else str(cmd)
            lines.append(f"{name:<15} {self.commands[cmd]:>7} {100.0 * self.commands[cmd] / n:6.1f}%")
        lines += ["", "flag             frames   share"]
        for bit, name in FLAG_NAMES.items():
            lines.append(f"{name:<15} {self.flags[name]:>7} {100.0 * self.flags[name] / n:6.1f}%")
        lines += [f"skipped: {s}" for s in self.skipped]
        return "\n".join(lines)


def summarize(data_dir: str | Path) -> DatasetSummary:
    """Read every route under ``data_dir`` (a damaged one is listed as skipped)."""
    out = DatasetSummary()
    for meta_path in find_routes([data_dir]):
        try:
            meta = json.loads(meta_path.read_text(encoding="utf-8"))
            log = read_log(meta_path.parent / meta["log"])
        except (DatasetError, ValueError, KeyError) as exc:
            out.skipped.append(str(exc) if isinstance(exc, DatasetError) else f"{meta_path}: {exc}")
            continue
        out.total.add(meta)
        out.towns.setdefault(str(meta["town"]), _Totals()).add(meta)
        out.commands.update(log.command.tolist())
        for bit, name in FLAG_NAMES.items():
            out.flags[name] += int(np.count_nonzero(log.flags & bit))
        out.speeds_mps.append(log.ego[:, 4])
    return out


def _bars(values: np.ndarray, labels: list[str], title: str, size=(480, 300)) -> np.ndarray:
    """A bar chart as a BGR image (white background)."""
    w, h = size
    img = np.full((h, w, 3), 255, np.uint8)
    cv2.putText(img, title, (10, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    n, top = max(1, len(values)), max(1.0, float(np.max(values)) if len(values) else 1.0)
    x0, y0, y1, bw = 40, 35, h - 35, (w - 50) / n
    cv2.line(img, (x0, y1), (w - 10, y1), (0, 0, 0), 1)
    for i, v in enumerate(values):
        a, b = int(x0 + i * bw + 1), int(x0 + (i + 1) * bw - 1)
        cv2.rectangle(img, (a, int(y1 - (y1 - y0) * v / top)), (max(a, b), y1), (180, 110, 40), -1)
        if len(labels) <= 12 or i % max(1, len(labels) // 10) == 0:
            cv2.putText(img, labels[i], (a, y1 + 14), cv2.FONT_HERSHEY_SIMPLEX, 0.33, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.putText(img, f"max {int(top)}", (x0, y0 - 2), cv2.FONT_HERSHEY_SIMPLEX, 0.35, (0, 0, 0), 1, cv2.LINE_AA)
    return img


def histogram_png(summary: DatasetSummary) -> np.ndarray:
    """The summary figure (BGR): speed histogram (1 m/s bins) beside the command histogram."""
    speeds = np.concatenate(summary.speeds_mps) if summary.speeds_mps else np.zeros(0)
    edges = np.arange(0.0, max(1.0, float(speeds.max(initial=0.0))) + SPEED_BIN_MPS, SPEED_BIN_MPS)
    counts, _ = np.histogram(speeds, bins=edges)
    cmds = [int(c) for c in RoadOption if c > 0]
    return np.hstack([_bars(counts, [f"{e:.0f}" for e in edges[:-1]], "frames per ego speed (m/s)"),
                      _bars(np.array([summary.commands[c] for c in cmds]), [_SHORT[c] for c in cmds],
                            "frames per command")])
