"""Speed of the paper's network on this machine (prints; never part of the test run).

    python bench/bench_policy.py [--data DATA_DIR] [--threads 1] [--repeats 3]

1. Forward time (inference mode) at batch 1 and batch 64 for the ``tiny`` config (ShuffleNet
   V2 x0.5 backbones, and the ResNet-10 it replaced) and the ``paper`` config (cameras + BEV),
   median of ``--repeats`` after one warm-up, on CUDA when present, else the CPU; then training
   steps of the two tiny backbones alternated ``--rounds`` times (median ratio).
2. With ``--data`` (a sumo-collect folder): training samples per second of the tiny config
   including rendering from the scene logs (the DataLoader of sumo-train, ``--train-batches``
   batches of 16), and rendering alone, for the ``tiny`` backbone (ShuffleNet V2 x0.5) and the
   ResNet-10 it replaced, side by side in one run.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import time

import torch

from ctxdrive_policy.config import TrainConfig, preset, preset_sensor_config
from ctxdrive_policy.model import ContextDriveNet


def fake_batch(name: str, batch: int, device, backbone: str | None = None):
    cfg, sc = preset(name, backbone=backbone), preset_sensor_config(name)
    cam = sc.cameras[0]
    sensors = {n: torch.rand(batch, 3, cam.crop_height_px, cam.crop_width_px, device=device)
               for n in cfg.sensors if n != "bev"}
    sensors["bev"] = torch.randint(0, 9, (batch, sc.bev.height_px, sc.bev.width_px), device=device)
    return cfg, sensors, torch.rand(batch, device=device) * 8, torch.rand(batch, 2, device=device) * 20


def forward_times(device, repeats: int) -> None:
    for name, backbone in (("tiny", None), ("tiny", "resnet10"), ("paper", None)):
        for batch in (1, 64):
            cfg, sensors, speed, target = fake_batch(name, batch, device, backbone)
            model = ContextDriveNet(cfg).to(device).eval()
            times = []
            with torch.inference_mode():
                for r in range(repeats + 1):
                    if device.type == "cuda":
                        torch.cuda.synchronize()
                    t0 = time.perf_counter()
                    model(sensors, speed, target)
                    if device.type == "cuda":
                        torch.cuda.synchronize()
                    if r:
                        times.append(time.perf_counter() - t0)
            med = statistics.median(times)
            print(f"forward {name:5s} ({cfg.backbone:12s}) batch {batch:2d}: {med * 1e3:8.1f} ms "
                  f"({med / batch * 1e3:7.2f} ms/sample)")


def train_step_ratio(device, rounds: int) -> None:
    """Training steps (batch 16, fake inputs, no rendering) of the tiny network with its ShuffleNet
    backbones and with ResNet-10, alternated ``rounds`` times: the median per-round ratio is robust
    to the load of a shared machine drifting during the run."""
    nets = {}
    for backbone in ("resnet10", "shufflenet05"):
        cfg, sensors, speed, target = fake_batch("tiny", 16, device, backbone)
        model = ContextDriveNet(cfg).to(device)
        nets[backbone] = (model, torch.optim.AdamW(model.parameters(), lr=1e-4), sensors, speed, target)

    def step(backbone: str) -> float:
        model, opt, sensors, speed, target = nets[backbone]
        t0 = time.perf_counter()
        loss = model(sensors, speed, target).abs().mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        return 16 / (time.perf_counter() - t0)

    for backbone in nets:
        step(backbone)  # warm-up
    rates = {b: [] for b in nets}
    for _ in range(rounds):
        for backbone in nets:
            rates[backbone].append(step(backbone))
    ratios = [s / r for s, r in zip(rates["shufflenet05"], rates["resnet10"])]
    print(f"tiny training step, batch 16, {rounds} alternated rounds: resnet10 "
          f"{statistics.median(rates['resnet10']):.1f} samples/s, shufflenet05 "
          f"{statistics.median(rates['shufflenet05']):.1f} samples/s; median ratio {statistics.median(ratios):.2f}x")


def train_throughput(data: str, device, batches: int, backbone: str) -> None:
    from ctxdrive_policy.data import FrameDataset, model_inputs, open_logs
    cfg, sc = preset("tiny", backbone=backbone), preset_sensor_config("tiny")
    logs = open_logs([data], cfg, sc)
    tc = TrainConfig(batch_size=16)
    ds = FrameDataset(logs, range(len(logs)), tc, augment=True)
    ds[0]  # build the static raster and the suites before timing
    n = min(len(ds) - tc.batch_size, batches * tc.batch_size)
    t0 = time.perf_counter()
    for i in range(n):
        ds[i]
    render_s = time.perf_counter() - t0
    model = ContextDriveNet(cfg).to(device)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=0.01)
    loader = torch.utils.data.DataLoader(torch.utils.data.Subset(ds, range(n + tc.batch_size)),
                                         batch_size=tc.batch_size)
    for b, batch in enumerate(loader):
        if b == 1:  # the first batch warms up the kernels, untimed
            t0 = time.perf_counter()
        sensors, speed, target = model_inputs(batch, device)
        loss = torch.nn.functional.l1_loss(model(sensors, speed, target), batch["waypoints"].to(device))
        opt.zero_grad()
        loss.backward()
        opt.step()
    train_s = time.perf_counter() - t0
    print(f"tiny ({backbone}) training incl. rendering: {n / train_s:6.1f} samples/s; "
          f"rendering alone (perturbed half): {n / render_s:6.1f} samples/s; "
          f"rendering share {render_s / train_s:.0%} ({n} samples)")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--data", help="a sumo-collect folder for the training throughput")
    ap.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--train-batches", type=int, default=8)
    ap.add_argument("--skip-forward", action="store_true", help="only the training throughput")
    ap.add_argument("--rounds", type=int, default=10, help="alternated training steps per backbone")
    a = ap.parse_args()
    if a.threads:
        torch.set_num_threads(a.threads)
    device = torch.device("cuda" if torch.cuda.is_available() else "cpu")
    name = torch.cuda.get_device_name(0) if device.type == "cuda" else platform.processor() or platform.machine()
    print(f"device {device} ({name}), {os.cpu_count()} cores, torch {torch.__version__}, "
          f"{torch.get_num_threads()} threads")
    if not a.skip_forward:
        forward_times(device, a.repeats)
    train_step_ratio(device, a.rounds)
    if a.data:
        for backbone in ("resnet10", "shufflenet05", "resnet10", "shufflenet05"):  # twice: load drifts
            train_throughput(a.data, device, a.train_batches, backbone)


if __name__ == "__main__":
    main()
