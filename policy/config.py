"""Frozen configurations of the network and of training; the ``paper`` and ``tiny`` presets.

The paper (Azam et al., "Exploring Contextual Representation and Multi-Modality for End-to-End
Autonomous Driving", 2022/2024), Method section: one ResNet-34 per modality (left, centre and
right RGB camera, BEV semantic map), global-average-pooled 512 features -> linear 400 each,
concatenated 1600 = (1, 40, 40); a vision transformer over 4x4 patches (100 tokens of 16) with a
velocity embedding added to every token; the summed 16-d context initialises (through an MLP
16 -> 256 -> 128 -> 64) a GRU that predicts T = 4 waypoints 0.5 s apart auto-regressively, fed
with its current position and the target point; L1 loss, AdamW lr 1e-4, weight decay 0.01.
The paper reports an average L2 of 0.67 m open-loop on nuScenes.

Everything here is plain data (no torch), so checkpoints store it as dicts and the agent can
name its sensors before torch builds anything.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from ctxdrive_sumo.errors import UserError
from ctxdrive_sumo.sensors.config import BevConfig, CameraConfig, RasterConfig, SensorConfig

CAMERA_SENSORS = ("rgb_left", "rgb_front", "rgb_right")
MODALITIES = {"cameras": CAMERA_SENSORS, "bev": ("bev",), "both": CAMERA_SENSORS + ("bev",)}
SLOTS = CAMERA_SENSORS + ("bev",)  # the fixed order of the four 400-feature slots of the 40x40 grid
BACKBONES = ("resnet34", "resnet18", "resnet10", "shufflenet05")
BEV_CLASSES = 9  # ctxdrive_sumo.sensors.classes.BevClass ids 0..8


@dataclass(frozen=True)
class ModelConfig:
    """The network's shape.

    Attributes:
        name: preset name (``paper``, ``tiny``) kept in checkpoints.
        backbone: ``resnet34`` (paper), ``resnet18``, ``resnet10`` (torchvision's ResNet class
            with BasicBlock and one block per stage; torchvision fixes BasicBlock widths at 64-512)
            or ``shufflenet05`` (torchvision's ShuffleNet V2 x0.5, the ``tiny`` default: at 64 x 64
            a training step of the four-backbone network is ~1.9x faster than with ``resnet10``
            on one CPU core, which decides how much a CPU experiment can learn).
        modalities: ``cameras``, ``bev`` or ``both``; a missing modality's 400 slots are zeros,
            so every setting has the same transformer and decoder.
        features_per_modality: linear output per backbone (400; four make 1600 = 40 x 40).
        patch_px: ViT patch side on the 40 x 40 grid (4 -> 100 tokens of 16 values).
        token_dim: token width (16: a 4x4 patch, linearly embedded at its own size).
        depth, heads, mlp_dim, dropout: the pre-norm transformer blocks. Defaults 4 blocks of
            4 heads (4 dims per head), MLP 4 x 16 = 64, as in ViT's 4x MLP ratio: the context is
            only 16 wide, so more heads would leave heads of 1-2 dims, and 4 blocks let every
            token see every modality twice over at trivial cost next to the backbones.
        decoder_dims: the MLP from the 16-d context to the GRU's hidden state (last = GRU width).
        horizon: waypoints predicted, 0.5 s apart.
    """

    name: str = "paper"
    backbone: str = "resnet34"
    modalities: str = "both"
    features_per_modality: int = 400
    patch_px: int = 4
    token_dim: int = 16
    depth: int = 4
    heads: int = 4
    mlp_dim: int = 64
    dropout: float = 0.0
    decoder_dims: tuple[int, ...] = (256, 128, 64)
    horizon: int = 4

    def __post_init__(self):
        if self.backbone not in BACKBONES:
            raise UserError(f"backbone {self.backbone!r}: expected one of {', '.join(BACKBONES)}")
        if self.modalities not in MODALITIES:
            raise UserError(f"modalities {self.modalities!r}: expected one of {', '.join(MODALITIES)}")
        side = self.grid_px
        if side * side != 4 * self.features_per_modality or side % self.patch_px:
            raise UserError(f"4 x {self.features_per_modality} features do not make a square grid "
                            f"divisible into {self.patch_px} px patches")
        if self.token_dim % self.heads or self.depth < 1 or self.horizon < 1 or not self.decoder_dims:
            raise UserError("token_dim must divide by heads; depth, horizon >= 1; decoder_dims non-empty")

    @property
    def grid_px(self) -> int:
        """Side of the square feature grid (40 for 4 x 400)."""
        return int(round((4 * self.features_per_modality) ** 0.5))

    @property
    def tokens(self) -> int:
        return (self.grid_px // self.patch_px) ** 2

    @property
    def sensors(self) -> tuple[str, ...]:
        """The SensorSuite names this model reads."""
        return MODALITIES[self.modalities]


def tiny_sensor_config() -> SensorConfig:
    """Small renders for CPU work, same geometry as the defaults.

    Cameras: 100 x 75 sensors with the default 100 deg FOV, centre-cropped to 64 x 64 (the same
    0.64 fraction of the width as 256 of 400), mounted as the defaults. BEV: 64 x 64 at
    0.5 m/px (32 m square; ego at (32, 44): 22 m ahead, 10 m behind, the default's proportions);
    lane markings 0.5 m wide, as the BEV resolution requires.
    """
    cams = tuple(CameraConfig(name, yaw, width_px=100, height_px=75, crop_width_px=64, crop_height_px=64)
                 for name, yaw in (("left", 60.0), ("front", 0.0), ("right", -60.0)))
    return SensorConfig(bev=BevConfig(width_px=64, height_px=64, m_per_px=0.5, ego_u_px=32.0, ego_v_px=44.0),
                        raster=RasterConfig(marking_width_m=0.5), cameras=cams)


PRESETS = {
    "paper": ModelConfig(),
    "tiny": ModelConfig(name="tiny", backbone="shufflenet05", depth=2),
}


def preset(name: str, modalities: str = "both", backbone: str | None = None) -> ModelConfig:
    """The preset ``name`` with the given modalities (and backbone, when given)."""
    if name not in PRESETS:
        raise UserError(f"--config {name!r}: expected one of {', '.join(PRESETS)}")
    cfg = replace(PRESETS[name], modalities=modalities)
    return replace(cfg, backbone=backbone) if backbone else cfg


def preset_sensor_config(name: str) -> SensorConfig:
    """The sensors each preset trains with: ``paper`` the defaults (256 x 256), ``tiny`` 64 x 64."""
    return tiny_sensor_config() if name == "tiny" else SensorConfig()


@dataclass(frozen=True)
class TrainConfig:
    """Training settings (defaults: the paper's).

    Attributes:
        epochs, batch_size: 100 and 64.
        lr, weight_decay: AdamW 1e-4, 0.01.
        lr_step_epochs, lr_gamma: lr x 0.1 every 20 epochs.
        seed: seeds torch, numpy and the sample order; epoch e draws from seed + e, so a resumed
            run continues exactly as an uninterrupted one on the CPU.
        workers: DataLoader worker processes rendering the logs (0: in this process).
        augment_prob: chance a training sample is re-rendered from a perturbed ego pose.
        max_lateral_m, max_yaw_deg: the perturbation is uniform in +-these (exact label correction
            by the loader).
        val_towns: towns held out for validation (empty: the last town in sorted order, or a
            route split when the data has one town).
        threads: torch intra-op threads (0: min(4, cores)).
    """

    epochs: int = 100
    batch_size: int = 64
    lr: float = 1e-4
    weight_decay: float = 0.01
    lr_step_epochs: int = 20
    lr_gamma: float = 0.1
    seed: int = 0
    workers: int = 0
    augment_prob: float = 0.5
    max_lateral_m: float = 1.0
    max_yaw_deg: float = 10.0
    val_towns: tuple[str, ...] = ()
    threads: int = 0

    def __post_init__(self):
        if self.epochs < 1 or self.batch_size < 1 or self.lr_step_epochs < 1:
            raise UserError("--epochs, --batch-size and lr_step_epochs must be at least 1")
        if not self.lr > 0 or self.weight_decay < 0 or self.workers < 0:
            raise UserError("--lr must be > 0, weight decay and --workers >= 0")
        if not 0.0 <= self.augment_prob <= 1.0:
            raise UserError(f"--augment-prob must be in [0, 1], got {self.augment_prob}")


def to_dict(cfg) -> dict:
    """A frozen config as plain data (tuples become lists)."""
    def plain(v):
        if isinstance(v, (tuple, list)):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        if isinstance(v, Path):
            return str(v)
        return v
    return plain(asdict(cfg))


def _build(cls, data: dict, where: str):
    if not isinstance(data, dict):
        raise UserError(f"{where}: expected a mapping, got {type(data).__name__}")
    names = {f.name for f in fields(cls)}
    unknown = sorted(set(data) - names)
    if unknown:
        raise UserError(f"{where}: unknown field(s) {', '.join(unknown)}")
    kw = {k: tuple(v) if isinstance(v, list) else v for k, v in data.items()}
    try:
        return cls(**kw)
    except (TypeError, ValueError) as exc:
        raise UserError(f"{where}: {exc}") from None


def model_config_from_dict(data: dict) -> ModelConfig:
    return _build(ModelConfig, data, "model config")


def train_config_from_dict(data: dict) -> TrainConfig:
    return _build(TrainConfig, data, "train config")


def sensor_config_to_dict(cfg: SensorConfig) -> dict:
    """The SensorConfig as plain data, without the machine-local cache settings."""
    return {"bev": to_dict(cfg.bev), "raster": to_dict(cfg.raster), "cameras": [to_dict(c) for c in cfg.cameras]}


def sensor_config_from_dict(data: dict) -> SensorConfig:
    """Inverse of :func:`sensor_config_to_dict` (the cache settings are this machine's defaults)."""
    if not isinstance(data, dict) or set(data) != {"bev", "raster", "cameras"}:
        raise UserError("sensor config: expected the fields bev, raster, cameras")
    cams = tuple(_build(CameraConfig, c, "sensor config camera") for c in data["cameras"])
    try:
        return SensorConfig(bev=_build(BevConfig, data["bev"], "sensor config bev"),
                            raster=_build(RasterConfig, data["raster"], "sensor config raster"), cameras=cams)
    except ValueError as exc:
        raise UserError(f"sensor config: {exc}") from None
