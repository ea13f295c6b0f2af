"""Training: L1 on the waypoints, AdamW, lr step decay, a town-held-out validation split.

A run folder holds ``last.pt`` (every epoch, for ``--resume``), ``best.pt`` (lowest validation
L1; the last epoch's when there is no validation split), ``train_log.csv`` (one row per epoch)
and ``loss_curve.png``. Epoch e shuffles and perturbs from ``seed + e``, so a resumed run goes on
exactly as an uninterrupted one would (on the CPU).
"""

from __future__ import annotations

import csv
import io
import math
import os
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Sequence

import numpy as np
import torch

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.paths import atomic_write_text
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_policy.checkpoint import load_checkpoint, save_checkpoint
from ctxdrive_policy.config import ModelConfig, TrainConfig
from ctxdrive_policy.data import FrameDataset, model_inputs, open_logs, split_frames, worker_init
from ctxdrive_policy.model import ContextDriveNet, load_pretrained_backbones
from ctxdrive_policy.plots import line_chart

LOG_FIELDS = ("epoch", "lr", "train_l1_m", "val_l1_m", "val_l2_final_m", "train_samples", "val_samples",
              "epoch_time_s", "samples_per_s")


def default_threads(reserved_cores: int = 1) -> int:
    """Intra-op threads: min(4, cores - reserved), at least 1. OpenMP threads that share a core with
    a busy process spin: on the 2-core machine a ResNet forward took 15x longer with 2 threads than
    with 1 while another process ran, so a core is kept for the renderer or SUMO."""
    return max(1, min(4, (os.cpu_count() or 1) - reserved_cores))


def pick_device() -> torch.device:
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


class Progress:
    """One in-place bar per epoch on a terminal; one line per epoch otherwise."""

    def __init__(self, stream=sys.stderr, enabled: bool = True):
        self.stream = stream
        self.tty = enabled and hasattr(stream, "isatty") and stream.isatty()
        self.enabled = enabled

    def step(self, epoch: int, epochs: int, done: int, total: int, loss: float) -> None:
        if self.tty:
            filled = int(24 * done / max(total, 1))
            self.stream.write(f"\repoch {epoch}/{epochs} |{'#' * filled}{'-' * (24 - filled)}| "
                              f"{done}/{total} L1 {loss:.3f} m")
            self.stream.flush()

    def epoch(self, row: dict) -> None:
        if self.enabled:
            self.stream.write(("\r" if self.tty else "") + f"epoch {row['epoch']}: train L1 {row['train_l1_m']:.3f} m, "
                              f"val L1 {row['val_l1_m']:.3f} m, {row['samples_per_s']:.1f} samples/s\n")
            self.stream.flush()


def _loader(ds: FrameDataset, cfg: TrainConfig, shuffle: bool, epoch: int):
    g = torch.Generator().manual_seed(cfg.seed + epoch)
    return torch.utils.data.DataLoader(ds, batch_size=cfg.batch_size, shuffle=shuffle, generator=g,
                                       num_workers=cfg.workers, worker_init_fn=worker_init if cfg.workers else None,
                                       persistent_workers=False, drop_last=False)


def run_epoch(model, ds: FrameDataset, cfg: TrainConfig, epoch: int, device, optimizer=None,
              progress: Progress | None = None, epochs: int = 0) -> tuple[float, float, int]:
    """One pass; trains when ``optimizer`` is given. Returns (mean L1 m, mean final-waypoint L2 m, samples)."""
    train = optimizer is not None
    ds.set_epoch(epoch)
    model.train(train)
    total_l1 = total_l2 = 0.0
    n = 0
    batches = _loader(ds, cfg, shuffle=train, epoch=epoch)
    with torch.set_grad_enabled(train):
        for b, batch in enumerate(batches):
            sensors, speed, target = model_inputs(batch, device)
            truth = batch["waypoints"].to(device)
            pred = model(sensors, speed, target)
            loss = torch.nn.functional.l1_loss(pred, truth)
            if train:
                optimizer.zero_grad(set_to_none=True)
                loss.backward()
                optimizer.step()
            k = truth.shape[0]
            total_l1 += float(loss.detach()) * k
            total_l2 += float(torch.linalg.norm(pred[:, -1] - truth[:, -1], dim=1).sum().detach())
            n += k
            if progress is not None and train:
                progress.step(epoch + 1, epochs, n, len(ds), total_l1 / n)
    return (total_l1 / n, total_l2 / n, n) if n else (math.nan, math.nan, 0)


def _write_log(out: Path, history: list[dict]) -> None:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=LOG_FIELDS, lineterminator="\n")
    w.writeheader()
    for row in history:
        w.writerow({k: (f"{row[k]:.6g}" if isinstance(row[k], float) else row[k]) for k in LOG_FIELDS})
    atomic_write_text(out / "train_log.csv", buf.getvalue())
    line_chart(out / "loss_curve.png", {"train L1": [r["train_l1_m"] for r in history],
                                        "val L1": [r["val_l1_m"] for r in history]},
               "epoch", "L1 (m)", f"{out.name}: waypoint L1 per epoch")


def _data_summary(roots: Sequence[Path], logs, split_note: str) -> dict:
    import json
    return {"roots": [str(Path(r).resolve()) for r in roots], "towns": sorted(set(logs.towns_of_frames.tolist())),
            "frames": len(logs), "split": split_note, "meta": json.loads(json.dumps(logs.meta))}


def _resumed(out: Path, resume: bool):
    """The checkpoint to continue (``--resume``), or None for a new run in an unused folder."""
    last = out / "last.pt"
    if resume:
        if not last.exists():
            raise UserError(f"{out}: no last.pt to resume from")
        return load_checkpoint(last)
    if last.exists():
        raise UserError(f"{out}: already holds a training run; continue it with --resume or pick another --out")
    return None


def train(roots: Sequence[str | Path], out: str | Path, model_cfg: ModelConfig, sensor_cfg: SensorConfig,
          cfg: TrainConfig, resume: bool = False, pretrained: str | Path | None = None,
          progress: bool = True, epochs: int | None = None) -> Path:
    """Train (or resume) into ``out``; returns the path of ``best.pt``.

    With ``resume``, the configs come from ``out/last.pt`` (``epochs`` may extend the run) and the
    given ones are ignored.
    """
    out = Path(out)
    ckpt = _resumed(out, resume)
    if ckpt is not None:
        model_cfg, sensor_cfg, cfg = ckpt.model_config, ckpt.sensor_config, ckpt.train_config
        if epochs is not None:
            cfg = replace(cfg, epochs=epochs)
    torch.manual_seed(cfg.seed)
    np.random.seed(cfg.seed)
    torch.set_num_threads(cfg.threads or default_threads(1 if cfg.workers else 0))
    device = pick_device()
    logs = open_logs(roots, model_cfg, sensor_cfg)
    train_idx, val_idx, note = split_frames(logs, cfg.val_towns)
    if len(train_idx) == 0:
        raise UserError(f"{', '.join(map(str, roots))}: no training frames after the validation split ({note})")
    data = _data_summary([Path(r) for r in roots], logs, note)
    if ckpt is not None and ckpt.data.get("frames") != data["frames"]:
        raise UserError(f"{out}: --resume with other data ({data['frames']} frames, the run had "
                        f"{ckpt.data.get('frames')})")
    model = ContextDriveNet(model_cfg)
    if pretrained and ckpt is None:
        load_pretrained_backbones(model, pretrained)
    optimizer = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    scheduler = torch.optim.lr_scheduler.StepLR(optimizer, step_size=cfg.lr_step_epochs, gamma=cfg.lr_gamma)
    history: list[dict] = []
    start = 0
    if ckpt is not None:
        model.load_state_dict(ckpt.build_model().state_dict())
        optimizer.load_state_dict(ckpt.optimizer)
        scheduler.load_state_dict(ckpt.scheduler)
        history, start = list(ckpt.history), ckpt.epoch
    model.to(device)
    if progress:
        print(f"sumo-train: {len(train_idx)} training / {len(val_idx)} validation frames ({note}); "
              f"{model_cfg.name} {model_cfg.backbone} {model_cfg.modalities} on {device}", file=sys.stderr)
    _fit(model, logs, train_idx, val_idx, out, sensor_cfg, cfg, data, optimizer, scheduler, history, start,
         device, Progress(enabled=progress))
    if not (out / "best.pt").exists():
        save_checkpoint(out / "best.pt", model, sensor_cfg, cfg, data, cfg.epochs, history=history)
    return out / "best.pt"


def _fit(model, logs, train_idx, val_idx, out: Path, sensor_cfg, cfg: TrainConfig, data: dict, optimizer,
         scheduler, history: list, start: int, device, bar: Progress) -> None:
    """Epochs ``start`` .. ``cfg.epochs``: train, validate, log, checkpoint (last.pt each, best.pt on
    a lower validation L1, or each epoch without validation)."""
    train_ds = FrameDataset(logs, train_idx, cfg, augment=cfg.augment_prob > 0)
    val_ds = FrameDataset(logs, val_idx, cfg, augment=False)
    out.mkdir(parents=True, exist_ok=True)
    best = min((r["val_l1_m"] for r in history if math.isfinite(r["val_l1_m"])), default=math.inf)
    for epoch in range(start, cfg.epochs):
        t0 = time.perf_counter()
        lr = optimizer.param_groups[0]["lr"]
        tr_l1, _, n_tr = run_epoch(model, train_ds, cfg, epoch, device, optimizer, bar, cfg.epochs)
        scheduler.step()
        va_l1, va_l2, n_va = run_epoch(model, val_ds, cfg, epoch, device) if len(val_ds) else (math.nan, math.nan, 0)
        dt = time.perf_counter() - t0
        row = {"epoch": epoch + 1, "lr": lr, "train_l1_m": tr_l1, "val_l1_m": va_l1, "val_l2_final_m": va_l2,
               "train_samples": n_tr, "val_samples": n_va, "epoch_time_s": dt, "samples_per_s": (n_tr + n_va) / dt}
        history.append(row)
        bar.epoch(row)
        save_checkpoint(out / "last.pt", model, sensor_cfg, cfg, data, epoch + 1, optimizer, scheduler, history)
        if not math.isfinite(va_l1) or va_l1 < best:
            best = va_l1 if math.isfinite(va_l1) else best
            save_checkpoint(out / "best.pt", model, sensor_cfg, cfg, data, epoch + 1, history=history)
        _write_log(out, history)
