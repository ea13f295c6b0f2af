"""The torch side of the training data: a ``Dataset`` over ``ctxdrive_sumo.collect.SceneLogDataset``.

Samples stay compact across worker processes: ``rgb_*`` as (3, H, W) uint8 and ``bev`` as (H, W)
uint8 class ids; :func:`model_inputs` moves a batch to the device (the model scales and one-hots).
Augmentation re-renders a frame from a perturbed ego pose (the loader corrects the labels
exactly); the perturbation of sample i in epoch e is drawn from (seed, e, i) alone, so it does not
depend on which worker renders it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
import torch

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_policy.config import ModelConfig, TrainConfig


def open_logs(roots: Sequence[str | Path], model_cfg: ModelConfig, sensor_cfg: SensorConfig):
    """The SceneLogDataset for this network's sensors and horizon; bad or empty data -> UserError."""
    from ctxdrive_sumo.collect import SceneLogDataset
    roots = [Path(r) for r in roots]
    for root in roots:
        if not root.is_dir():
            raise UserError(f"{root}: data folder not found")
    where = ", ".join(map(str, roots))
    try:
        logs = SceneLogDataset(roots, sensors=model_cfg.sensors, sensor_config=sensor_cfg,
                               horizon=model_cfg.horizon)
    except ValueError as exc:
        raise UserError(f"{where}: {exc}") from None
    if len(logs) == 0:
        raise UserError(f"{where}: no usable frames (no finished sumo-collect routes, or every route failed)")
    return logs


def route_of_frames(logs) -> np.ndarray:
    """(N,) int route index of every frame (frames of one route are contiguous in the loader)."""
    return np.array([logs.route_and_frame(i)[0] for i in range(len(logs))], dtype=np.int64)


def split_frames(logs, val_towns: Sequence[str] = ()) -> tuple[np.ndarray, np.ndarray, str]:
    """(train indices, validation indices, a line saying how they were split).

    Town-held-out: the towns ``val_towns``, by default the last town in sorted order. Data from a
    single town is split by route instead (every fifth route held out); a single route is not
    split (validation empty).
    """
    towns = np.asarray(logs.towns_of_frames)
    names = sorted(set(towns.tolist()))
    unknown = sorted(set(val_towns) - set(names))
    if unknown:
        raise UserError(f"--val-towns {', '.join(unknown)}: not in the data (towns: {', '.join(names)})")
    if len(names) >= 2:
        held = tuple(val_towns) or (names[-1],)
        if set(held) >= set(names):
            raise UserError(f"--val-towns {', '.join(held)}: leaves no town to train on")
        val = np.isin(towns, held)
        return np.flatnonzero(~val), np.flatnonzero(val), f"validation towns: {', '.join(held)}"
    routes = route_of_frames(logs)
    uniq = np.unique(routes)
    if len(uniq) < 2:
        return np.arange(len(logs)), np.zeros(0, np.int64), "one route: no validation split"
    held_routes = uniq[4::5] if len(uniq) >= 5 else uniq[-1:]
    val = np.isin(routes, held_routes)
    return (np.flatnonzero(~val), np.flatnonzero(val),
            f"one town ({names[0]}): {len(held_routes)} of {len(uniq)} routes held out for validation")


class FrameDataset(torch.utils.data.Dataset):
    """Frames ``indices`` of ``logs`` as tensors; with ``augment``, perturbed re-renders."""

    def __init__(self, logs, indices: Sequence[int], train_cfg: TrainConfig, augment: bool = False):
        self.logs = logs
        self.indices = np.asarray(indices, dtype=np.int64)
        self.cfg = train_cfg
        self.augment = augment
        self.epoch = 0

    def set_epoch(self, epoch: int) -> None:
        """Perturbations of the next pass are drawn for ``epoch`` (call before iterating)."""
        self.epoch = int(epoch)

    def __len__(self) -> int:
        return len(self.indices)

    def _perturbation(self, i: int):
        from ctxdrive_sumo.collect import Perturbation
        rng = np.random.default_rng((self.cfg.seed, self.epoch, i))
        if rng.random() >= self.cfg.augment_prob:
            return None
        return Perturbation(lateral_m=float(rng.uniform(-self.cfg.max_lateral_m, self.cfg.max_lateral_m)),
                            yaw_deg=float(rng.uniform(-self.cfg.max_yaw_deg, self.cfg.max_yaw_deg)))

    def __getitem__(self, k: int) -> dict:
        i = int(self.indices[k])
        s = self.logs.sample(i, self._perturbation(i) if self.augment else None)
        return to_tensors(s)


def to_tensors(s: dict) -> dict:
    """A loader sample -> tensors (rgb (3, H, W) uint8, bev (H, W) uint8, labels float32)."""
    sensors = {}
    for name, arr in s["sensors"].items():
        t = torch.from_numpy(np.ascontiguousarray(arr))
        sensors[name] = t.permute(2, 0, 1).contiguous() if t.ndim == 3 else t
    return {"sensors": sensors,
            "waypoints": torch.from_numpy(np.asarray(s["waypoints"], dtype=np.float32)),
            "target_point": torch.from_numpy(np.asarray(s["target_point"], dtype=np.float32)),
            "speed_mps": torch.tensor(float(s["speed_mps"]), dtype=torch.float32)}


def model_inputs(batch: dict, device: torch.device) -> tuple[dict, torch.Tensor, torch.Tensor]:
    """(sensors, speed_mps (B,), target_point (B, 2)) on ``device``; rgb scaled to [0, 1]."""
    sensors = {}
    for name, t in batch["sensors"].items():
        t = t.to(device, non_blocking=True)
        sensors[name] = t.long() if name == "bev" else t.float().div_(255.0)
    return sensors, batch["speed_mps"].to(device), batch["target_point"].to(device)


def worker_init(_worker_id: int) -> None:
    """Each DataLoader worker renders single-threaded (the main process trains)."""
    import cv2
    cv2.setNumThreads(1)
    torch.set_num_threads(1)
