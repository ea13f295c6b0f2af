"""Checkpoints: the weights plus everything needed to rebuild and check the network.

A checkpoint is one ``torch.save`` dict of plain data and tensors, read back with
``torch.load(weights_only=True)`` (no pickled objects)::

    format        "ctxdrive-policy/1"
    model_config  ModelConfig as a dict (preset name, backbone, modalities, ...)
    sensor_config SensorConfig as a dict (the rig and resolutions it was trained on)
    train_config  TrainConfig as a dict
    data          {"roots": [...], "towns": [...], "frames": int, "meta": [meta.json dicts]}
    epoch         epochs finished
    state_dict    the model's weights
    optimizer, scheduler   state for --resume
    history       per-epoch rows (the CSV log), for the loss curve on resume

Written atomically (a temp file in the same folder, then os.replace). Every read problem is a
UserError naming the file.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import torch

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.paths import atomic_write
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_policy.config import (ModelConfig, TrainConfig, model_config_from_dict, sensor_config_from_dict,
                                    sensor_config_to_dict, to_dict, train_config_from_dict)
from ctxdrive_policy.model import ContextDriveNet

FORMAT = "ctxdrive-policy/1"
REQUIRED = ("format", "model_config", "sensor_config", "train_config", "data", "epoch", "state_dict")


@dataclass
class Checkpoint:
    """A checkpoint read back: configs rebuilt, weights still a state dict."""

    path: Path
    model_config: ModelConfig
    sensor_config: SensorConfig
    train_config: TrainConfig
    data: dict
    epoch: int
    state_dict: dict
    optimizer: dict | None
    scheduler: dict | None
    history: list

    def build_model(self) -> ContextDriveNet:
        """The network with these weights (a key or shape mismatch is a UserError)."""
        model = ContextDriveNet(self.model_config)
        try:
            model.load_state_dict(self.state_dict, strict=True)
        except RuntimeError as exc:
            lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
            raise UserError(f"{self.path}: weights do not fit a {self.model_config.name} "
                            f"{self.model_config.backbone} network: {lines[1] if len(lines) > 1 else lines[0]}"
                            ) from None
        return model


def save_checkpoint(path: str | Path, model: ContextDriveNet, sensor_config: SensorConfig,
                    train_config: TrainConfig, data: dict, epoch: int, optimizer=None, scheduler=None,
                    history: list | None = None) -> Path:
    """Write a checkpoint atomically; returns its path."""
    path = Path(path)
    payload = {
        "format": FORMAT,
        "model_config": to_dict(model.cfg),
        "sensor_config": sensor_config_to_dict(sensor_config),
        "train_config": to_dict(train_config),
        "data": data,
        "epoch": int(epoch),
        "state_dict": model.state_dict(),
        "optimizer": optimizer.state_dict() if optimizer is not None else None,
        "scheduler": scheduler.state_dict() if scheduler is not None else None,
        "history": list(history or []),
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    return atomic_write(path, lambda f: torch.save(payload, f))


def load_checkpoint(path: str | Path) -> Checkpoint:
    """Read and check a checkpoint (missing, truncated, foreign or malformed -> UserError)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: checkpoint not found")
    try:
        raw = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        first = (str(exc).strip().splitlines() or [""])[0][:160]
        raise UserError(f"{path}: not a readable checkpoint (truncated or not a torch file): "
                        f"{type(exc).__name__}: {first}") from None
    if not isinstance(raw, dict) or raw.get("format") != FORMAT:
        found = raw.get("format") if isinstance(raw, dict) else type(raw).__name__
        raise UserError(f"{path}: not a ctxdrive-policy checkpoint (format {found!r}, expected {FORMAT!r})")
    missing = [k for k in REQUIRED if k not in raw]
    if missing:
        raise UserError(f"{path}: checkpoint lacks {', '.join(missing)}")
    try:
        model_cfg = model_config_from_dict(raw["model_config"])
        sensor_cfg = sensor_config_from_dict(raw["sensor_config"])
        train_cfg = train_config_from_dict(raw["train_config"])
    except UserError as exc:
        raise UserError(f"{path}: {exc}") from None
    return Checkpoint(path=path, model_config=model_cfg, sensor_config=sensor_cfg, train_config=train_cfg,
                      data=raw["data"], epoch=int(raw["epoch"]), state_dict=raw["state_dict"],
                      optimizer=raw.get("optimizer"), scheduler=raw.get("scheduler"),
                      history=list(raw.get("history") or []))
