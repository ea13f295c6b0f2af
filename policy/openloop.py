"""Open-loop L2 (the paper's Table 1 metric) of a checkpoint on held-out logs, beside a
constant-velocity baseline on the same frames.

L2 at t s is the mean over frames of the Euclidean distance (m, ego frame) between the predicted
and the logged box-centre position t s ahead (waypoint t / 0.5 s); the mean is over the horizons
the checkpoint predicts (3 s needs a horizon of at least 6 waypoints, else it is left blank).
The constant-velocity baseline drives straight ahead at the logged speed: waypoint k at
(speed x 0.5 s x k, 0).
"""

from __future__ import annotations

import csv
import io
import math
import sys
from pathlib import Path
from typing import Sequence

import numpy as np
import torch

from ctxdrive_sumo.paths import atomic_write_text
from ctxdrive_policy.checkpoint import load_checkpoint
from ctxdrive_policy.config import TrainConfig
from ctxdrive_policy.data import FrameDataset, model_inputs, open_logs, worker_init
from ctxdrive_policy.train import default_threads, pick_device

WAYPOINT_DT_S = 0.5
HORIZONS_S = (1.0, 2.0, 3.0)
FIELDS = ("model", "modalities", "frames", "l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m")


def l2_row(errors: np.ndarray) -> dict:
    """(N, T) per-waypoint distances -> {"l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m"} (NaN where T is short)."""
    row = {}
    for t in HORIZONS_S:
        k = int(round(t / WAYPOINT_DT_S)) - 1
        row[f"l2_{t:g}s_m"] = float(errors[:, k].mean()) if k < errors.shape[1] and len(errors) else math.nan
    finite = [v for v in row.values() if math.isfinite(v)]
    row["l2_mean_m"] = float(np.mean(finite)) if finite else math.nan
    return row


def constant_velocity(speed_mps: torch.Tensor, horizon: int) -> torch.Tensor:
    """(B,) speeds -> (B, T, 2) waypoints straight ahead, ego frame."""
    steps = torch.arange(1, horizon + 1, dtype=torch.float32, device=speed_mps.device) * WAYPOINT_DT_S
    x = speed_mps.reshape(-1, 1) * steps
    return torch.stack([x, torch.zeros_like(x)], dim=2)


def evaluate_openloop(checkpoint: str | Path, roots: Sequence[str | Path], batch_size: int = 64,
                      workers: int = 0) -> list[dict]:
    """Rows (checkpoint, constant velocity) of L2 on every frame of ``roots``."""
    ckpt = load_checkpoint(checkpoint)
    torch.set_num_threads(default_threads(1 if workers else 0))
    device = pick_device()
    model = ckpt.build_model().to(device).eval()
    logs = open_logs(roots, ckpt.model_config, ckpt.sensor_config)
    ds = FrameDataset(logs, np.arange(len(logs)), TrainConfig(batch_size=batch_size, workers=workers))
    batches = torch.utils.data.DataLoader(ds, batch_size=batch_size, num_workers=workers,
                                          worker_init_fn=worker_init if workers else None)
    err_model, err_cv = [], []
    with torch.inference_mode():
        for batch in batches:
            sensors, speed, target = model_inputs(batch, device)
            truth = batch["waypoints"].to(device)
            pred = model(sensors, speed, target)
            err_model.append(torch.linalg.norm(pred - truth, dim=2).cpu().numpy())
            err_cv.append(torch.linalg.norm(constant_velocity(speed, truth.shape[1]) - truth, dim=2).cpu().numpy())
    m, cv = np.concatenate(err_model), np.concatenate(err_cv)
    name = Path(checkpoint).parent.name or Path(checkpoint).stem
    return [{"model": name, "modalities": ckpt.model_config.modalities, "frames": len(m), **l2_row(m)},
            {"model": "constant velocity", "modalities": "-", "frames": len(cv), **l2_row(cv)}]


def write_rows(path: Path, rows: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=FIELDS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{r[k]:.4f}" if isinstance(r[k], float) else r[k]) for k in FIELDS})
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(Path(path), buf.getvalue())


def format_table(rows: list[dict], stream=sys.stdout) -> None:
    """Table-1 style: L2 (m) at 1 s / 2 s / 3 s and their mean."""
    stream.write(f"{'method':<28} {'frames':>7} {'1s':>7} {'2s':>7} {'3s':>7} {'avg':>7}\n")
    for r in rows:
        cells = " ".join(f"{r[k]:7.3f}" if math.isfinite(r[k]) else f"{'-':>7}"
                         for k in ("l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m"))
        stream.write(f"{r['model']:<28} {r['frames']:>7} {cells}\n")
