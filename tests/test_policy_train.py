"""Training, resume, open-loop and closed-loop runs of the tiny network on real collected logs."""

from __future__ import annotations

import csv
import json
import math

import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("torchvision")

from ctxdrive_sumo.cli.evaluate import main as sumo_eval  # noqa: E402
from ctxdrive_sumo.report import read_routes_csv  # noqa: E402
from ctxdrive_policy.checkpoint import load_checkpoint  # noqa: E402
from ctxdrive_policy.cli import openloop_main, train_main  # noqa: E402
from ctxdrive_policy.config import TrainConfig, preset, preset_sensor_config  # noqa: E402
from ctxdrive_policy.data import FrameDataset, model_inputs, open_logs  # noqa: E402
from ctxdrive_policy.model import ContextDriveNet  # noqa: E402
from tests import nets  # noqa: E402

LANE_Y = -4.8  # the outer eastbound lane of the straight net
TRAIN = ["--config", "tiny", "--modalities", "bev", "--batch-size", "16", "--threads", "1", "-q"]


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_tiny_network_overfits_a_handful_of_logged_frames(small_dataset):
    torch.manual_seed(0)
    torch.set_num_threads(1)
    cfg = preset("tiny")
    logs = open_logs([small_dataset], cfg, preset_sensor_config("tiny"))
    frames = FrameDataset(logs, range(0, len(logs), max(1, len(logs) // 4))[:4], TrainConfig())
    batch = torch.utils.data.default_collate([frames[i] for i in range(len(frames))])
    sensors, speed, target = model_inputs(batch, torch.device("cpu"))
    model = ContextDriveNet(cfg)
    opt = torch.optim.AdamW(model.parameters(), lr=1e-3, weight_decay=0.01)
    losses = []
    for _ in range(30):
        loss = torch.nn.functional.l1_loss(model(sensors, speed, target), batch["waypoints"])
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(float(loss.detach()))
    assert min(losses[-5:]) <= 0.2 * losses[0], losses  # L1 falls by at least 80 %


@pytest.fixture(scope="module")
def bev_run(small_dataset, tmp_path_factory):
    """One epoch, then resumed to two; and two epochs straight, for comparison."""
    base = tmp_path_factory.mktemp("bev_run")
    assert train_main([str(small_dataset), "--out", str(base / "resumed"), "--epochs", "1", *TRAIN]) == 0
    assert train_main([str(small_dataset), "--out", str(base / "resumed"), "--resume", "--epochs", "2", "-q"]) == 0
    assert train_main([str(small_dataset), "--out", str(base / "straight"), "--epochs", "2", *TRAIN]) == 0
    return base


def test_training_writes_its_log_and_resumes_exactly(bev_run):
    log = rows(bev_run / "resumed" / "train_log.csv")
    assert [r["epoch"] for r in log] == ["1", "2"]
    assert all(math.isfinite(float(r["train_l1_m"])) and math.isfinite(float(r["val_l1_m"])) for r in log)
    assert (bev_run / "resumed" / "loss_curve.png").stat().st_size > 1000
    resumed, straight = (load_checkpoint(bev_run / n / "last.pt") for n in ("resumed", "straight"))
    assert resumed.epoch == straight.epoch == 2
    assert resumed.data["towns"] == ["town01", "town02"] and "town02" in resumed.data["split"]
    for k, v in straight.state_dict.items():  # seeds fixed per epoch: the resumed run is the same run
        assert torch.equal(v, resumed.state_dict[k]), k


def test_openloop_reports_l2_beside_constant_velocity(bev_run, small_dataset, tmp_path, capsys):
    out = tmp_path / "ol.csv"
    assert openloop_main([str(bev_run / "straight" / "best.pt"), str(small_dataset), "--csv", str(out)]) == 0
    table = rows(out)
    assert [r["model"] for r in table] == ["straight", "constant velocity"]
    assert table[0]["frames"] == table[1]["frames"] and int(table[0]["frames"]) > 50
    for r in table:  # horizon 4 = 2 s: L2 at 1 s and 2 s, 3 s left blank
        assert float(r["l2_1s_m"]) < float(r["l2_2s_m"]) and math.isnan(float(r["l2_3s_m"]))
    assert "constant velocity" in capsys.readouterr().out


def test_bad_training_input_is_one_line(small_dataset, bev_run, tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    assert train_main([str(tmp_path / "empty"), "--out", str(tmp_path / "r"), *TRAIN]) == 2
    assert train_main([str(tmp_path / "missing"), "--out", str(tmp_path / "r"), *TRAIN]) == 2
    assert train_main([str(small_dataset), "--out", str(bev_run / "straight"), *TRAIN]) == 2  # holds a run
    assert train_main([str(small_dataset), "--out", str(tmp_path / "r"), "--horizon", "9", *TRAIN]) == 2
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 4 and all(e.startswith("sumo-train: error: ") for e in errors), errors
    assert "no usable frames" in errors[0] or "no finished route" in errors[0]
    assert "not found" in errors[1] and "--resume" in errors[2] and "horizon" in errors[3]


def test_tiny_checkpoint_drives_a_route_through_sumo_eval(bev_run, straight_net, tmp_path, capsys):
    cfg = nets.write_scenario(tmp_path, "policy", straight_net, {"p": [(20, LANE_Y, 0), (60, LANE_Y, 0)]})
    agent_cfg = tmp_path / "agent.json"
    agent_cfg.write_text(json.dumps({"checkpoint": str(bev_run / "straight" / "best.pt"), "every_k_ticks": 5}))
    shape_check = tmp_path / "shape_check.py"
    shape_check.write_text(
        "from ctxdrive_policy.agent import PolicyAgent\n\n"
        "class ShapeCheck(PolicyAgent):\n"
        "    def run_step(self, obs):\n"
        "        assert obs.sensors['bev'].shape == (64, 64), obs.sensors['bev'].shape  # the checkpoint's rig\n"
        "        return super().run_step(obs)\n")
    for spec, n in (("policy", 1), (f"{shape_check}:ShapeCheck", 2)):
        assert sumo_eval([str(cfg), "--agent", spec, "--checkpoint", str(agent_cfg), "--out", str(tmp_path / f"r{n}"),
                          "-q"]) == 0
        (row,) = read_routes_csv(tmp_path / f"r{n}" / "routes.csv")
        assert row["status"] != "Failed - Agent crashed", row.get("error")
    # a missing or foreign checkpoint: one line, exit 2, before anything is driven
    (tmp_path / "foreign.pt").write_bytes(b"not a checkpoint")
    for bad in (tmp_path / "missing.pt", tmp_path / "foreign.pt"):
        assert sumo_eval([str(cfg), "--agent", "policy", "--checkpoint", str(bad), "--out", str(tmp_path / "x"),
                          "-q"]) == 2
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 2 and "not found" in errors[0] and "not a readable checkpoint" in errors[1], errors


STANDSTILL_AGENT = """import numpy as np
from ctxdrive_policy.agent import PolicyAgent

class Standstill(PolicyAgent):
    '''A network that never predicts moving (the inertia problem at its worst).'''
    def predict(self, obs):
        return np.zeros((4, 2))
"""


def test_unblock_creeps_a_standing_network_forward_but_not_into_a_car(bev_run, straight_net, tmp_path):
    agent = tmp_path / "standstill.py"
    agent.write_text(STANDSTILL_AGENT)
    agent_cfg = tmp_path / "agent.json"
    agent_cfg.write_text(json.dumps({"checkpoint": str(bev_run / "straight" / "best.pt"), "every_k_ticks": 5,
                                     "unblock": {"stuck_s": 2.0}}))
    parked = ('<vType id="car" length="4.5" width="1.8"/>\n<vehicle id="parked" type="car" depart="0" '
              'departPos="45" departLane="1"><route edges="WE"/><stop lane="WE_1" endPos="45" duration="1000"/>'
              '</vehicle>')
    routes = {"p": [(20, LANE_Y, 0), (60, LANE_Y, 0)]}
    results = {}
    for name, traffic in (("free", None), ("parked", parked)):
        (tmp_path / name).mkdir()
        cfg = nets.write_scenario(tmp_path / name, name, straight_net, routes, traffic=traffic)
        assert sumo_eval([str(cfg), "--agent", f"{agent}:Standstill", "--checkpoint", str(agent_cfg),
                          "--out", str(tmp_path / f"run_{name}"), "-q", "--no-events"]) == 0
        (results[name],) = read_routes_csv(tmp_path / f"run_{name}" / "routes.csv")
    driven_m = {n: float(r["route_completion"]) / 100 * float(r["route_length_m"]) for n, r in results.items()}
    # the route's 37 s timeout ends both runs; a network standing still alone would drive 0 m
    assert driven_m["free"] > 15.0 and float(results["free"]["driving_score"]) > 35.0, results["free"]
    # the parked car's rear is at 40.5 m: creeping stops while it is in the 8 m safety box ahead
    assert int(results["parked"]["collisions_vehicle"]) == 0, results["parked"]
    assert 5.0 < driven_m["parked"] < 40.5 - 20.0 - 2.25 - 4.0 < driven_m["free"]


def test_the_served_network_answers_as_the_local_one(bev_run):
    from functools import partial

    import numpy as np

    from ctxdrive_sumo.inference import InferenceServer, connect
    from ctxdrive_policy.agent import NetworkRunner
    ckpt = bev_run / "straight" / "best.pt"
    rng = np.random.default_rng(0)
    inputs = {"bev": rng.integers(0, 9, (2, 64, 64), dtype=np.uint8),
              "speed_mps": np.array([0.0, 6.0], dtype=np.float32),
              "target_point": np.array([[20.0, 0.0], [15.0, -3.0]], dtype=np.float32)}
    local = NetworkRunner(ckpt, "cpu")(inputs)["waypoints"]
    server = InferenceServer(partial(NetworkRunner, ckpt, "cpu"))
    try:
        remote = connect(server.address)
        served = [remote({k: v[i:i + 1] for k, v in inputs.items()})["waypoints"][0] for i in range(2)]
        remote.close()
    finally:
        server.close()
    assert local.shape == (2, 4, 2) and abs(local[1, -1, 0] - local[0, -1, 0]) > 0.1  # the speed matters
    np.testing.assert_allclose(np.stack(served), local, rtol=1e-5, atol=1e-5)
    assert server.requests == 2


def test_job_processes_share_one_network(bev_run, straight_net, tmp_path, capsys):
    routes = {"a": [(20, LANE_Y, 0), (60, LANE_Y, 0)], "b": [(25, LANE_Y, 0), (65, LANE_Y, 0)]}
    cfg = nets.write_scenario(tmp_path, "policy", straight_net, routes)
    rows = {}
    for shared in (False, True):
        agent_cfg = tmp_path / f"agent_{shared}.json"
        agent_cfg.write_text(json.dumps({"checkpoint": str(bev_run / "straight" / "best.pt"), "every_k_ticks": 5,
                                         "shared_model": shared}))
        capsys.readouterr()
        assert sumo_eval([str(cfg), "--agent", "policy", "--checkpoint", str(agent_cfg), "--workers", "2",
                          "--out", str(tmp_path / f"run_{shared}")]) == 0
        err = capsys.readouterr().err
        assert ("shared model:" in err) == shared, err
        rows[shared] = read_routes_csv(tmp_path / f"run_{shared}" / "routes.csv")
    for alone, served in zip(rows[False], rows[True]):
        assert alone["status"] == served["status"] != "Failed - Agent crashed", served.get("error")
        assert abs(float(alone["route_completion"]) - float(served["route_completion"])) < 1.0
    # a bad value, or a checkpoint the server cannot load: one line, exit 2, nothing written
    (tmp_path / "foreign.pt").write_bytes(b"not a checkpoint")
    for name, ckpt, shared, words in (("bad_value", bev_run / "straight" / "best.pt", "yes", "shared_model"),
                                      ("bad_ckpt", tmp_path / "foreign.pt", True, "not a readable checkpoint")):
        bad = tmp_path / f"agent_{name}.json"
        bad.write_text(json.dumps({"checkpoint": str(ckpt), "shared_model": shared}))
        assert sumo_eval([str(cfg), "--agent", "policy", "--checkpoint", str(bad), "--workers", "2",
                          "--out", str(tmp_path / f"run_{name}"), "-q"]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and words in err[0], err
        assert not (tmp_path / f"run_{name}" / "results.json").exists()
