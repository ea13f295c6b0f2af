"""The paper's modality ablation on the CPU: does the BEV context help the cameras?

    python experiments/modality_ablation.py --quick        # ~30 min on the 2-core machine
    python experiments/modality_ablation.py                # the full profile (budget: 2 h)
    python experiments/modality_ablation.py --out reports/ablation --quick   # re-run: finished steps are kept

Steps (each skipped when its output exists, so an interrupted run continues):
1. collect expert scene logs on the training towns (town01-04, town06) and held-out logs on
   town05_short (a town never trained on), with the sumo-collect library (horizon 6: L2 up to 3 s);
2. closed loop on town05_short routes for the references: the expert and the README's
   target-point follower (its code block is extracted from README.md and run as a plug-in);
3. for cameras + BEV, cameras only, BEV only (same data, seed, epochs): train the ``tiny``
   config (validation on the last training town, town06, held out), open-loop L2 at 1/2/3 s on
   the town05 logs beside the constant-velocity baseline, and DS / RC / IP in closed loop.

Writes ``OUT/ablation.csv`` and ``OUT/ablation.png`` (bars: L2 mean, DS, RC, IP), rewritten after
each setting so that a run still going has a partial table.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import os
import re
import sys
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
TRAIN_TOWNS = ("town01", "town02", "town03", "town04", "town06")
SETTINGS = ("both", "cameras", "bev")  # run (and table) order: the main comparison first


@dataclass(frozen=True)
class Profile:
    """Sizes of one run.

    lr 1e-3 (not the paper's 1e-4) for all but the last ``epochs - lr_step_epochs`` epochs, which
    run at 1e-4: a few epochs on the CPU leave 1e-4 far from converged, and the last low-lr epoch
    settles the weights. Batch 16 gives more steps per epoch on a small data set. Every training
    sample is re-rendered from a perturbed pose with probability 0.5 (sumo-train's default: the
    loader's exact perturbation, lateral +-1 m, yaw +-10 deg), which shows the network recoveries.
    In closed loop the full profile runs the network every 10th tick (2 Hz, the rate of its
    training frames; the waypoints stay fixed in the world in between): one batch-1 forward takes
    0.1-1 s on the shared 2-core machine, so running it every tick would make the closed loop
    alone longer than the 2 h budget. The stuck detector waits ``stuck_s`` (20 s, not TransFuser's
    55 s): town05_short's routes are 110-440 m long with timeouts of 100-360 s, and a 55 s wait takes
    most of the shortest ones' time (TransFuser's figure was set for 1-2 km routes).
    """

    train_suffix: str  # training scenarios: <town>_train_<suffix>.sumocfg
    train_routes: tuple[str, ...]
    heldout_routes: tuple[str, ...]  # town05_short routes driven in closed loop
    openloop_routes: tuple[str, ...]  # town05_short routes logged for the open-loop L2
    epochs: int
    lr_step_epochs: int  # lr x 0.1 after this many epochs
    every_k_ticks: int  # the network runs every k-th tick in closed loop
    batch_size: int = 16
    lr: float = 1e-3
    stuck_s: float = 20.0  # the agent's stuck detector (policy/unblock.py)


def _ids(n: int) -> tuple[str, ...]:
    return tuple(str(i) for i in range(n))


PROFILES = {
    "smoke": Profile("tiny", ("0",), ("5",), ("5",), epochs=1, lr_step_epochs=1, every_k_ticks=10),  # minutes
    "quick": Profile("tiny", _ids(4), ("1", "5"), ("1", "5"), epochs=3, lr_step_epochs=2, every_k_ticks=2),
    "full": Profile("tiny", _ids(12), ("0", "1", "3", "5", "7", "9"), _ids(12), epochs=4, lr_step_epochs=3,
                    every_k_ticks=10),
}


def log(msg: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def collect_data(out: Path, p: Profile) -> tuple[Path, Path]:
    from ctxdrive_sumo.collect.run import CollectOptions, collect
    train_dir, held_dir = out / "data_train", out / "data_town05"
    scen = tuple(REPO / "scenarios" / f"{t}_train_{p.train_suffix}.sumocfg" for t in TRAIN_TOWNS)
    log(f"collecting {len(p.train_routes)} routes x {len(scen)} training towns -> {train_dir}")
    collect(CollectOptions(scenarios=scen, out=train_dir, route_ids=p.train_routes, horizon=6, quiet=True))
    log(f"collecting town05_short routes {','.join(p.openloop_routes)} -> {held_dir}")
    collect(CollectOptions(scenarios=(REPO / "scenarios" / "town05_short.sumocfg",), out=held_dir,
                           route_ids=p.openloop_routes, horizon=6, quiet=True))
    return train_dir, held_dir


def train_setting(out: Path, data: Path, setting: str, p: Profile) -> Path:
    from ctxdrive_policy.cli import train_main
    run = out / f"tiny_{setting}"
    if (run / "best.pt").exists() and (run / "train_log.csv").read_text().count("\n") > p.epochs:
        return run / "best.pt"
    resume = ["--resume"] if (run / "last.pt").exists() else []
    log(f"training tiny {setting} ({p.epochs} epochs) -> {run}")
    rc = train_main([str(data), "--out", str(run), "--config", "tiny", "--modalities", setting, "--horizon", "6",
                     "--epochs", str(p.epochs), "--batch-size", str(p.batch_size), "--lr", str(p.lr),
                     "--lr-step-epochs", str(p.lr_step_epochs), "--threads", "1", "-q", *resume])
    if rc != 0:
        raise SystemExit(f"training {setting} failed (exit {rc})")
    return run / "best.pt"


def openloop(ckpt: Path, held: Path) -> list[dict]:
    from ctxdrive_policy.openloop import evaluate_openloop
    return evaluate_openloop(ckpt, [held])


def closed_loop(out: Path, name: str, agent: str, p: Profile, checkpoint: Path | None = None) -> dict:
    """Mean DS / RC / IP over the held-out town05_short routes."""
    from ctxdrive_sumo.cli.evaluate import main as sumo_eval
    from ctxdrive_sumo.report import read_routes_csv
    run = out / f"eval_{name}"
    if not (run / "routes.csv").exists() or len(read_routes_csv(run / "routes.csv")) < len(p.heldout_routes):
        args = [str(REPO / "scenarios" / "town05_short.sumocfg"), "--route-ids", ",".join(p.heldout_routes),
                "--agent", agent, "--out", str(run), "-q"]
        if (run / "routes.csv").exists():
            args.append("--resume")
        if checkpoint is not None:
            cfg = out / f"agent_{name}.json"
            cfg.write_text(json.dumps({"checkpoint": str(checkpoint.resolve()), "every_k_ticks": p.every_k_ticks,
                                       "unblock": {"stuck_s": p.stuck_s}}) + "\n")
            args += ["--checkpoint", str(cfg)]
        log(f"closed loop: {name} on town05_short routes {','.join(p.heldout_routes)}")
        if sumo_eval(args) != 0:
            raise SystemExit(f"closed loop {name} failed")
    rows = read_routes_csv(run / "routes.csv")
    mean = lambda k: sum(float(r[k]) for r in rows) / len(rows)  # noqa: E731
    return {"ds": mean("driving_score"), "rc": mean("route_completion"), "ip": mean("infraction_penalty"),
            "routes": len(rows), "crashed": sum(r["status"] == "Failed - Agent crashed" for r in rows)}


def target_follower(out: Path) -> str:
    """The README's 'Writing an agent' example, written out as a plug-in file."""
    section = (REPO / "README.md").read_text().split("## Writing an agent", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    path = out / "readme_target_follower.py"
    path.write_text(code)
    return f"{path}:TargetFollower"


FIELDS = ("method", "modalities", "openloop_frames", "l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m",
          "routes", "driving_score", "route_completion", "infraction_penalty", "agent_crashes")


def write_outputs(out: Path, rows: list[dict], profile: str) -> None:
    from ctxdrive_sumo.paths import atomic_write_text
    from ctxdrive_policy.plots import bar_chart
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=FIELDS, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{r.get(k):.3f}" if isinstance(r.get(k), float) else r.get(k, "")) for k in FIELDS})
    atomic_write_text(out / "ablation.csv", buf.getvalue())
    groups = [r["method"] for r in rows]
    nan = float("nan")
    panels = {"open-loop L2 mean (m)": {r["method"]: r.get("l2_mean_m", nan) for r in rows},
              "driving score": {r["method"]: r.get("driving_score", nan) for r in rows},
              "route completion (%)": {r["method"]: r.get("route_completion", nan) for r in rows},
              "infraction penalty": {r["method"]: r.get("infraction_penalty", nan) for r in rows}}
    bar_chart(out / "ablation.png", groups, panels, f"tiny policy, modality ablation ({profile} profile), "
                                                    f"town05_short (never trained on)")
    sys.stdout.write(buf.getvalue())


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="the ~30 min profile")
    ap.add_argument("--smoke", action="store_true", help="one route per town, one epoch: checks the pipeline")
    ap.add_argument("--out", type=Path, help="output folder (default reports/ablation_<profile>)")
    a = ap.parse_args(argv)
    profile = "smoke" if a.smoke else "quick" if a.quick else "full"
    p = PROFILES[profile]
    out = a.out or REPO / "reports" / f"ablation_{profile}"
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    train_dir, held_dir = collect_data(out, p)
    refs: list[dict] = []
    for name, spec in (("expert", "expert"), ("target follower", target_follower(out))):
        cl = closed_loop(out, name.replace(" ", "_"), spec, p)
        refs.append({"method": name, "modalities": "privileged" if name == "expert" else "-",
                     "routes": cl["routes"], "driving_score": cl["ds"], "route_completion": cl["rc"],
                     "infraction_penalty": cl["ip"], "agent_crashes": cl["crashed"]})
    rows: list[dict] = []
    cv_row: list[dict] = []
    for setting in SETTINGS:  # the table is rewritten after each setting, so a partial run is readable
        ckpt = train_setting(out, train_dir, setting, p)
        model_row, cv = openloop(ckpt, held_dir)
        cv_row = [{"method": "constant velocity", "modalities": "-", "openloop_frames": cv["frames"],
                   **{k: cv[k] for k in ("l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m")}}]
        cl = closed_loop(out, f"tiny_{setting}", "policy", p, ckpt)
        rows.append({"method": f"tiny {setting}", "modalities": setting, "openloop_frames": model_row["frames"],
                     **{k: model_row[k] for k in ("l2_1s_m", "l2_2s_m", "l2_3s_m", "l2_mean_m")},
                     "routes": cl["routes"], "driving_score": cl["ds"], "route_completion": cl["rc"],
                     "infraction_penalty": cl["ip"], "agent_crashes": cl["crashed"]})
        log(f"tiny {setting}: L2 mean {model_row['l2_mean_m']:.3f} m (constant velocity {cv['l2_mean_m']:.3f}), "
            f"DS {cl['ds']:.1f}, RC {cl['rc']:.1f}")
        write_outputs(out, rows + cv_row + refs, profile)
    rows += cv_row + refs
    write_outputs(out, rows, profile)
    log(f"done in {(time.perf_counter() - t0) / 60:.1f} min (load average over 15 min at the end "
        f"{os.getloadavg()[2]:.2f}): {out / 'ablation.csv'}, {out / 'ablation.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
