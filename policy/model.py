"""The paper's network: a ResNet per modality -> vision transformer -> GRU waypoints.

Shapes (B = batch, T = horizon), for both presets::

    per modality: image -> torchvision backbone (fc removed) -> (B, 512) -> linear -> (B, 400)
                  (``tiny``: ShuffleNet V2 x0.5, (B, 1024) -> linear -> (B, 400))
    4 slots (left, front, right, bev; a missing modality is zeros) -> (B, 1600) -> (B, 1, 40, 40)
    4x4 patches, linear embedding -> (B, 100, 16) + position embedding + velocity embedding
    pre-norm transformer blocks -> (B, 100, 16) -> sum over tokens -> context (B, 16)
    MLP 16 -> 256 -> 128 -> 64 = GRU hidden state; T GRU steps, input (position, target point)
    -> cumulative waypoints (B, T, 2), ego frame (x forward, y left, m), 0.5 s apart

Inputs are the loader's arrays as tensors: ``rgb_*`` (B, 3, H, W) float in [0, 1] (the model
applies ImageNet normalisation, so torchvision ImageNet weights fit), ``bev`` (B, H, W) int64
class ids, which enter as 9 one-hot channels: the classes are unordered categories, and a
one-hot input makes the first convolution a learned filter bank per class (an embedding would
be the same thing with a narrower first layer; one-hot keeps the backbone a plain torchvision
ResNet). ``speed_mps`` (B,), ``target_point`` (B, 2) ego frame, m.
"""

from __future__ import annotations

from pathlib import Path

import torch
from torch import nn
from torchvision.models import resnet18, resnet34, shufflenet_v2_x0_5
from torchvision.models.resnet import BasicBlock, ResNet

from ctxdrive_sumo.errors import UserError
from ctxdrive_policy.config import BEV_CLASSES, SLOTS, ModelConfig

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
FEATURES = {"resnet34": 512, "resnet18": 512, "resnet10": 512, "shufflenet05": 1024}  # pooled backbone output
FIRST_CONV = {"shufflenet05": "conv1.0.weight"}  # state-dict key of the first convolution (others: conv1.weight)


def make_backbone(name: str, in_channels: int = 3) -> nn.Module:
    """A torchvision backbone with ``fc`` replaced by Identity: (B, C, H, W) -> (B, FEATURES[name]).

    ``resnet34`` / ``resnet18``: torchvision's models; ``resnet10``: torchvision's ResNet class with
    one BasicBlock per stage; ``shufflenet05``: torchvision's ShuffleNet V2 x0.5 (its global
    average pool over the 1024-channel last stage is built in).
    """
    if name == "shufflenet05":
        net = shufflenet_v2_x0_5(weights=None)
        if in_channels != 3:
            net.conv1[0] = nn.Conv2d(in_channels, 24, kernel_size=3, stride=2, padding=1, bias=False)
    else:
        if name == "resnet34":
            net = resnet34(weights=None)
        elif name == "resnet18":
            net = resnet18(weights=None)
        else:  # resnet10: torchvision's ResNet class, one BasicBlock per stage
            net = ResNet(BasicBlock, [1, 1, 1, 1])
        if in_channels != 3:
            net.conv1 = nn.Conv2d(in_channels, 64, kernel_size=7, stride=2, padding=3, bias=False)
    net.fc = nn.Identity()
    return net


class ViTEncoder(nn.Module):
    """(B, 1, 40, 40) grid + speed -> (B, 16) context: patches, embeddings, pre-norm blocks, sum."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        d = cfg.token_dim
        self.patch = nn.Conv2d(1, d, kernel_size=cfg.patch_px, stride=cfg.patch_px)  # linear per patch
        self.position = nn.Parameter(torch.zeros(1, cfg.tokens, d))
        nn.init.trunc_normal_(self.position, std=0.02)
        self.velocity = nn.Linear(1, d)
        layer = nn.TransformerEncoderLayer(d, cfg.heads, cfg.mlp_dim, cfg.dropout, activation="gelu",
                                           batch_first=True, norm_first=True)
        self.blocks = nn.TransformerEncoder(layer, cfg.depth, enable_nested_tensor=False)
        self.norm = nn.LayerNorm(d)

    def tokens(self, grid: torch.Tensor, speed_mps: torch.Tensor) -> torch.Tensor:
        """(B, 1, 40, 40), (B,) -> (B, 100, 16) output tokens."""
        x = self.patch(grid).flatten(2).transpose(1, 2)  # (B, 100, 16), row-major patches
        x = x + self.position + self.velocity(speed_mps.reshape(-1, 1)).unsqueeze(1)
        return self.norm(self.blocks(x))

    def forward(self, grid: torch.Tensor, speed_mps: torch.Tensor) -> torch.Tensor:
        return self.tokens(grid, speed_mps).sum(dim=1)


class WaypointGRU(nn.Module):
    """Context (B, 16) + target point (B, 2) -> cumulative waypoints (B, T, 2), ego frame, m."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        dims = (cfg.token_dim, *cfg.decoder_dims)
        layers: list[nn.Module] = []
        for a, b in zip(dims[:-1], dims[1:]):
            layers += [nn.Linear(a, b), nn.ReLU(inplace=True)]
        self.init_hidden = nn.Sequential(*layers)
        hidden = dims[-1]
        self.cell = nn.GRUCell(input_size=4, hidden_size=hidden)
        self.delta = nn.Linear(hidden, 2)
        self.horizon = cfg.horizon

    def hidden(self, context: torch.Tensor) -> torch.Tensor:
        return self.init_hidden(context)

    def forward(self, context: torch.Tensor, target_point: torch.Tensor) -> torch.Tensor:
        h = self.hidden(context)
        pos = torch.zeros_like(target_point)
        out = []
        for _ in range(self.horizon):
            h = self.cell(torch.cat([pos, target_point], dim=1), h)
            pos = pos + self.delta(h)
            out.append(pos)
        return torch.stack(out, dim=1)


class ContextDriveNet(nn.Module):
    """The whole network (see the module docstring for shapes)."""

    def __init__(self, cfg: ModelConfig):
        super().__init__()
        self.cfg = cfg
        self.backbones = nn.ModuleDict()
        self.heads = nn.ModuleDict()
        for name in cfg.sensors:
            self.backbones[name] = make_backbone(cfg.backbone, BEV_CLASSES if name == "bev" else 3)
            self.heads[name] = nn.Linear(FEATURES[cfg.backbone], cfg.features_per_modality)
        self.register_buffer("mean", torch.tensor(IMAGENET_MEAN).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("std", torch.tensor(IMAGENET_STD).view(1, 3, 1, 1), persistent=False)
        self.encoder = ViTEncoder(cfg)
        self.decoder = WaypointGRU(cfg)

    def _input(self, name: str, x: torch.Tensor) -> torch.Tensor:
        if name == "bev":
            return nn.functional.one_hot(x.long(), BEV_CLASSES).permute(0, 3, 1, 2).float()
        return (x - self.mean) / self.std

    def grid(self, sensors: dict[str, torch.Tensor]) -> torch.Tensor:
        """The four 400-feature slots (zeros for a missing modality) as (B, 1, 40, 40)."""
        feats = {n: self.heads[n](self.backbones[n](self._input(n, sensors[n]))) for n in self.cfg.sensors}
        ref = next(iter(feats.values()))
        zeros = ref.new_zeros(ref.shape)
        flat = torch.cat([feats.get(n, zeros) for n in SLOTS], dim=1)
        side = self.cfg.grid_px
        return flat.view(-1, 1, side, side)

    def context(self, sensors: dict[str, torch.Tensor], speed_mps: torch.Tensor) -> torch.Tensor:
        return self.encoder(self.grid(sensors), speed_mps)

    def forward(self, sensors: dict[str, torch.Tensor], speed_mps: torch.Tensor,
                target_point: torch.Tensor) -> torch.Tensor:
        """-> (B, T, 2) cumulative waypoints, ego frame (x forward, y left), m."""
        return self.decoder(self.context(sensors, speed_mps), target_point)


def load_pretrained_backbones(model: ContextDriveNet, path: str | Path) -> None:
    """Load a torchvision-format ImageNet state dict (e.g. resnet34-*.pth) into every backbone.

    ``fc.*`` is ignored (the backbones end at the pooled features). The BEV backbone's first
    convolution takes 9 one-hot channels: it gets the RGB kernel's channel mean, repeated and
    scaled by 3/9 so a uniform input gives the activations an RGB input of the same mean would.
    Any other missing or mismatched key is a UserError naming the file.
    """
    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: pretrained backbone file not found")
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:
        raise UserError(f"{path}: cannot read a torch state dict: {type(exc).__name__}: {exc}") from None
    if isinstance(state, dict) and "state_dict" in state:
        state = state["state_dict"]
    if not isinstance(state, dict):
        raise UserError(f"{path}: expected a torchvision ResNet state dict")
    state = {k: v for k, v in state.items() if not k.startswith("fc.")}
    first = FIRST_CONV.get(model.cfg.backbone, "conv1.weight")
    for name, net in model.backbones.items():
        own = dict(state)
        if name == "bev" and first in own:
            w = own[first]
            own[first] = w.mean(dim=1, keepdim=True).repeat(1, BEV_CLASSES, 1, 1) * (3.0 / BEV_CLASSES)
        try:
            missing, unexpected = net.load_state_dict(own, strict=False)
        except RuntimeError as exc:
            first = str(exc).strip().splitlines()[-1].strip()
            raise UserError(f"{path}: does not fit the {model.cfg.backbone} backbone: {first}") from None
        if missing or unexpected:
            keys = (missing or unexpected)[:3]
            raise UserError(f"{path}: not a torchvision {model.cfg.backbone} state dict "
                            f"({'missing' if missing else 'unexpected'} keys {', '.join(keys)} ...)")
