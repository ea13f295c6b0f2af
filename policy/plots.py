"""Small charts drawn with OpenCV (the project has no matplotlib): a loss curve and grouped bars.

Both write PNGs atomically (temp file in the same folder, then os.replace).
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import cv2
import numpy as np

from ctxdrive_sumo.paths import atomic_write

COLOURS = [(180, 119, 31), (14, 127, 255), (44, 160, 44), (40, 39, 214), (189, 103, 148), (75, 86, 140),
           (194, 119, 227), (127, 127, 127)]  # BGR, the tab10 palette


def _write_png(path: Path, img: np.ndarray) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise RuntimeError(f"{path}: PNG encoding failed")
    return atomic_write(path, lambda f: f.write(buf.tobytes()))


def _text(img, s, xy, scale=0.45, colour=(0, 0, 0)):
    cv2.putText(img, s, (int(xy[0]), int(xy[1])), cv2.FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv2.LINE_AA)


def line_chart(path: Path, series: dict[str, Sequence[float]], x_label: str, y_label: str,
               title: str, size=(720, 420)) -> Path:
    """One line per series over x = 1..n (NaNs skipped)."""
    w, h = size
    left, right, top, bottom = 70, 20, 40, 50
    img = np.full((h, w, 3), 255, np.uint8)
    vals = np.array([v for s in series.values() for v in s], dtype=float)
    vals = vals[np.isfinite(vals)]
    n = max((len(s) for s in series.values()), default=1)
    lo, hi = (float(vals.min()), float(vals.max())) if len(vals) else (0.0, 1.0)
    lo = min(lo, 0.0)
    hi = hi if hi > lo else lo + 1.0
    px = lambda i: left + (w - left - right) * (i / max(n - 1, 1))  # noqa: E731
    py = lambda v: top + (h - top - bottom) * (1 - (v - lo) / (hi - lo))  # noqa: E731
    cv2.rectangle(img, (left, top), (w - right, h - bottom), (0, 0, 0), 1)
    for t in np.linspace(lo, hi, 5):
        _text(img, f"{t:.3g}", (5, py(t) + 4), 0.4)
    _text(img, "1", (px(0) - 3, h - bottom + 18), 0.4)
    _text(img, str(n), (px(n - 1) - 8, h - bottom + 18), 0.4)
    _text(img, x_label, (w / 2 - 30, h - 12))
    _text(img, y_label, (5, top - 10))
    _text(img, title, (left + 80, 22), 0.55)
    for c, (name, s) in enumerate(series.items()):
        colour = COLOURS[c % len(COLOURS)]
        pts = [(px(i), py(v)) for i, v in enumerate(s) if np.isfinite(v)]
        for a, b in zip(pts[:-1], pts[1:]):
            cv2.line(img, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])), colour, 2, cv2.LINE_AA)
        for p in pts:
            cv2.circle(img, (int(p[0]), int(p[1])), 3, colour, -1)
        _text(img, name, (w - right - 160, top + 20 + 18 * c), 0.45, colour)
    return _write_png(path, img)


def bar_chart(path: Path, groups: Sequence[str], panels: dict[str, dict[str, float]], title: str,
              size_per_panel=(330, 360)) -> Path:
    """One panel per metric (``panels[metric][group] = value``), one bar per group, NaN = no bar."""
    pw, h = size_per_panel
    img = np.full((h + 60, pw * len(panels), 3), 255, np.uint8)
    _text(img, title, (10, 22), 0.6)
    for p, (metric, values) in enumerate(panels.items()):
        x0, top, bottom = p * pw + 40, 60, h - 10
        vals = [values.get(g, float("nan")) for g in groups]
        finite = [v for v in vals if np.isfinite(v)]
        hi = max(finite + [1e-9]) * 1.15
        cv2.line(img, (x0, bottom), (x0 + pw - 60, bottom), (0, 0, 0), 1)
        _text(img, metric, (x0, top - 15), 0.5)
        bw = (pw - 70) / max(len(groups), 1)
        for g, v in enumerate(vals):
            if not np.isfinite(v):
                continue
            x = int(x0 + 5 + g * bw)
            y = int(bottom - (bottom - top) * v / hi)
            cv2.rectangle(img, (x, y), (int(x + bw - 6), bottom), COLOURS[g % len(COLOURS)], -1)
            _text(img, f"{v:.3g}", (x, y - 4), 0.38)
    for g, name in enumerate(groups):
        _text(img, name, (10 + 170 * (g % 4), h + 20 + 20 * (g // 4)), 0.45, COLOURS[g % len(COLOURS)])
    return _write_png(path, img)
