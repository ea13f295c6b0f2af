"""``sumo-train`` and ``sumo-openloop``.

    sumo-train DATA_DIR [DATA_DIR ...] --out RUN_DIR [--config paper|tiny] [--modalities both|cameras|bev]
               [--epochs 100] [--batch-size 64] [--resume] [--pretrained-backbone resnet34.pth] ...
    sumo-openloop RUN_DIR/best.pt DATA_DIR [DATA_DIR ...] [--csv openloop.csv]

Bad input (missing or foreign checkpoint, empty or mismatched data) is one line on stderr, exit 2.
Without torch both say in one line how to install it.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ctxdrive_sumo.errors import UserError, run_command

INSTALL = 'needs torch: pip install -e ".[policy]"'


def _has_torch(prog: str) -> bool:
    try:
        import torch  # noqa: F401
        import torchvision  # noqa: F401
    except ImportError:
        print(f"{prog}: error: {INSTALL}", file=sys.stderr)
        return False
    return True


def train_parser() -> argparse.ArgumentParser:
    from ctxdrive_policy.config import BACKBONES
    p = argparse.ArgumentParser(prog="sumo-train", description="Train the paper's network on sumo-collect logs.")
    p.add_argument("data", nargs="+", type=Path, help="data folders written by sumo-collect")
    p.add_argument("--out", type=Path, required=True, help="run folder (checkpoints, train_log.csv, loss_curve.png)")
    p.add_argument("--config", default="paper", choices=("paper", "tiny"),
                   help="paper: ResNet-34, 256x256 inputs; tiny: ResNet-10, 64x64 inputs (CPU)")
    p.add_argument("--modalities", default="both", choices=("both", "cameras", "bev"))
    p.add_argument("--backbone", choices=BACKBONES, help="override the config's")
    p.add_argument("--horizon", type=int, help="waypoints to predict (default 4; 6 gives L2 at 3 s)")
    p.add_argument("--epochs", type=int, help="default 100 (with --resume: the run's, or extend it to this)")
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-4)
    p.add_argument("--lr-step-epochs", type=int, default=20, help="lr x 0.1 every this many epochs")
    p.add_argument("--workers", type=int, default=0, help="DataLoader processes rendering the logs")
    p.add_argument("--augment-prob", type=float, default=0.5, help="share of perturbed re-renders")
    p.add_argument("--val-towns", default="", help="comma list of towns held out (default: the last town)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: min(4, cores - 1 if workers))")
    p.add_argument("--pretrained-backbone", type=Path, help="torchvision ImageNet state dict for every backbone")
    p.add_argument("--resume", action="store_true", help="continue the run in --out (--epochs may extend it)")
    p.add_argument("-q", "--quiet", action="store_true", help="no progress output")
    return p


def _train(argv) -> int:
    from dataclasses import replace

    from ctxdrive_policy.config import TrainConfig, preset, preset_sensor_config
    from ctxdrive_policy.train import train
    a = train_parser().parse_args(argv)
    model_cfg = preset(a.config, a.modalities, a.backbone)
    if a.horizon is not None:
        if a.horizon < 1:
            raise UserError("--horizon must be at least 1")
        model_cfg = replace(model_cfg, horizon=a.horizon)
    cfg = TrainConfig(epochs=a.epochs or 100, batch_size=a.batch_size, lr=a.lr, lr_step_epochs=a.lr_step_epochs,
                      seed=a.seed, workers=a.workers, augment_prob=a.augment_prob, threads=a.threads,
                      val_towns=tuple(t for t in a.val_towns.split(",") if t))
    best = train(a.data, a.out, model_cfg, preset_sensor_config(a.config), cfg, resume=a.resume,
                 pretrained=a.pretrained_backbone, progress=not a.quiet,
                 epochs=a.epochs)
    if not a.quiet:
        print(f"checkpoint: {best}", file=sys.stderr)
    return 0


def _openloop(argv) -> int:
    from ctxdrive_policy.openloop import evaluate_openloop, format_table, write_rows
    p = argparse.ArgumentParser(prog="sumo-openloop", description="Open-loop L2 of a checkpoint on held-out logs.")
    p.add_argument("checkpoint", type=Path)
    p.add_argument("data", nargs="+", type=Path, help="held-out data folders written by sumo-collect")
    p.add_argument("--csv", type=Path, help="CSV to write (default: openloop.csv beside the checkpoint)")
    p.add_argument("--batch-size", type=int, default=64)
    p.add_argument("--workers", type=int, default=0)
    a = p.parse_args(argv)
    rows = evaluate_openloop(a.checkpoint, a.data, a.batch_size, a.workers)
    format_table(rows)
    out = a.csv or a.checkpoint.parent / "openloop.csv"
    write_rows(out, rows)
    print(f"written: {out}", file=sys.stderr)
    return 0


def _main(prog: str, fn, argv) -> int:
    if not _has_torch(prog):
        return 2
    return run_command(prog, lambda: fn(argv))


def train_main(argv: list[str] | None = None) -> int:
    return _main("sumo-train", _train, argv)


def openloop_main(argv: list[str] | None = None) -> int:
    return _main("sumo-openloop", _openloop, argv)
