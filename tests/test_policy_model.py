"""The paper's network: shapes at every stage, the velocity embedding, torchvision weights, checkpoints."""

from __future__ import annotations

import pytest

torch = pytest.importorskip("torch")
torchvision = pytest.importorskip("torchvision")

from ctxdrive_sumo.errors import UserError  # noqa: E402
from ctxdrive_policy.checkpoint import load_checkpoint, save_checkpoint  # noqa: E402
from ctxdrive_policy.config import TrainConfig, preset, preset_sensor_config, sensor_config_from_dict, \
    sensor_config_to_dict  # noqa: E402
from ctxdrive_policy.model import ContextDriveNet, load_pretrained_backbones  # noqa: E402


def inputs(cfg, sensor_cfg, batch=2, seed=0):
    g = torch.Generator().manual_seed(seed)
    cam = sensor_cfg.cameras[0]
    sensors = {}
    for name in cfg.sensors:
        if name == "bev":
            sensors[name] = torch.randint(0, 9, (batch, sensor_cfg.bev.height_px, sensor_cfg.bev.width_px),
                                          generator=g)
        else:
            sensors[name] = torch.rand(batch, 3, cam.crop_height_px, cam.crop_width_px, generator=g)
    speed = torch.linspace(0.0, 8.0, batch)
    target = torch.tensor([[12.0, 2.0]]).repeat(batch, 1)
    return sensors, speed, target


@pytest.mark.parametrize("name", ["tiny", "paper"])
def test_shapes_at_every_stage(name):
    torch.manual_seed(0)
    cfg, sensor_cfg = preset(name), preset_sensor_config(name)
    model = ContextDriveNet(cfg).eval()
    sensors, speed, target = inputs(cfg, sensor_cfg, batch=1 if name == "paper" else 2)
    b = speed.shape[0]
    with torch.inference_mode():
        feats = {n: model.backbones[n](model._input(n, sensors[n])) for n in cfg.sensors}
        assert all(f.shape == (b, 512 if name == "paper" else 1024) for f in feats.values())  # ShuffleNet: 1024
        grid = model.grid(sensors)
        assert grid.shape == (b, 1, 40, 40)  # 4 x 400 = 1600
        tokens = model.encoder.tokens(grid, speed)
        assert tokens.shape == (b, 100, 16)  # 4x4 patches of a 40x40 grid
        context = model.encoder(grid, speed)
        assert context.shape == (b, 16)
        assert torch.allclose(context, tokens.sum(dim=1))
        assert model.decoder.hidden(context).shape == (b, 64)
        wps = model(sensors, speed, target)
        assert wps.shape == (b, 4, 2)
    expected_size = 256 if name == "paper" else 64
    assert sensor_cfg.bev.width_px == sensor_cfg.cameras[0].crop_width_px == expected_size


def test_missing_modality_fills_its_slots_with_zeros():
    cfg = preset("tiny", "cameras")
    model = ContextDriveNet(cfg).eval()
    assert set(model.backbones) == {"rgb_left", "rgb_front", "rgb_right"}
    sensors, _, _ = inputs(cfg, preset_sensor_config("tiny"))
    with torch.inference_mode():
        flat = model.grid(sensors).flatten(1)
    assert torch.count_nonzero(flat[:, 1200:]) == 0 and torch.count_nonzero(flat[:, :1200]) > 0


def test_velocity_embedding_changes_the_output():
    torch.manual_seed(0)
    cfg = preset("tiny")
    model = ContextDriveNet(cfg).eval()
    sensors, _, target = inputs(cfg, preset_sensor_config("tiny"), batch=1)
    with torch.inference_mode():
        slow = model(sensors, torch.tensor([0.0]), target)
        fast = model(sensors, torch.tensor([10.0]), target)
        model.encoder.velocity.weight.zero_()
        model.encoder.velocity.bias.zero_()
        still = model(sensors, torch.tensor([0.0]), target), model(sensors, torch.tensor([10.0]), target)
    assert (slow - fast).abs().max() > 1e-4
    assert torch.equal(still[0], still[1])  # with the embedding zeroed the speed has no path in


def test_torchvision_state_dict_loads_into_every_backbone(tmp_path):
    torch.manual_seed(1)
    ref = torchvision.models.resnet18(weights=None)
    path = tmp_path / "resnet18-imagenet.pth"
    torch.save(ref.state_dict(), path)
    model = ContextDriveNet(preset("tiny", backbone="resnet18"))
    load_pretrained_backbones(model, path)
    for name, net in model.backbones.items():
        assert torch.equal(net.layer4[1].conv2.weight, ref.layer4[1].conv2.weight), name
        if name == "bev":  # 9 one-hot channels: the RGB kernels' mean, scaled by 3/9
            want = ref.conv1.weight.mean(dim=1, keepdim=True) / 3.0
            assert torch.allclose(net.conv1.weight, want.repeat(1, 9, 1, 1))
        else:
            assert torch.equal(net.conv1.weight, ref.conv1.weight)
    with pytest.raises(UserError, match="does not fit|not a torchvision"):
        load_pretrained_backbones(ContextDriveNet(preset("tiny", backbone="resnet10")), path)  # no layer1.1
    with pytest.raises(UserError, match="does not fit|not a torchvision"):
        load_pretrained_backbones(ContextDriveNet(preset("tiny")), path)  # a ResNet into ShuffleNet
    with pytest.raises(UserError, match="not found"):
        load_pretrained_backbones(model, tmp_path / "missing.pth")


def test_torchvision_shufflenet_state_dict_loads_into_the_tiny_backbones(tmp_path):
    torch.manual_seed(2)
    ref = torchvision.models.shufflenet_v2_x0_5(weights=None)
    path = tmp_path / "shufflenetv2_x0.5-imagenet.pth"
    torch.save(ref.state_dict(), path)
    model = ContextDriveNet(preset("tiny"))
    load_pretrained_backbones(model, path)
    for name, net in model.backbones.items():
        assert torch.equal(net.conv5[0].weight, ref.conv5[0].weight), name
        first = ref.conv1[0].weight
        want = (first.mean(dim=1, keepdim=True) / 3.0).repeat(1, 9, 1, 1) if name == "bev" else first
        assert torch.allclose(net.conv1[0].weight, want), name


def test_checkpoint_round_trip_gives_identical_outputs(tmp_path):
    torch.manual_seed(2)
    cfg, sensor_cfg = preset("tiny", "bev"), preset_sensor_config("tiny")
    model = ContextDriveNet(cfg).eval()
    path = save_checkpoint(tmp_path / "run" / "best.pt", model, sensor_cfg, TrainConfig(epochs=3),
                           {"roots": [], "frames": 0}, epoch=3)
    ckpt = load_checkpoint(path)
    assert ckpt.model_config == cfg and ckpt.sensor_config == sensor_cfg and ckpt.epoch == 3
    again = ckpt.build_model().eval()
    sensors, speed, target = inputs(cfg, sensor_cfg)
    with torch.inference_mode():
        assert torch.equal(model(sensors, speed, target), again(sensors, speed, target))
    assert sensor_config_from_dict(sensor_config_to_dict(sensor_cfg)) == sensor_cfg


def test_agent_network_answers_as_the_training_batch_does(tmp_path):
    """The closed-loop runner feeds the network the tensors training builds from the same loader
    sample (cameras channel-first and contiguous, not a channels-last view): equal outputs.  ResNet
    convolutions take another kernel on a channels-last view (outputs differ by ~1e-6)."""
    import dataclasses

    import numpy as np

    from ctxdrive_policy.agent import NetworkRunner
    from ctxdrive_policy.data import model_inputs, to_tensors
    torch.manual_seed(3)
    cfg, sensor_cfg = dataclasses.replace(preset("tiny"), backbone="resnet10"), preset_sensor_config("tiny")
    model = ContextDriveNet(cfg).eval()
    path = save_checkpoint(tmp_path / "run" / "best.pt", model, sensor_cfg, TrainConfig(epochs=1),
                           {"roots": [], "frames": 0}, epoch=1)
    rng, cam, bev = np.random.default_rng(0), sensor_cfg.cameras[0], sensor_cfg.bev
    samples = [{"sensors": {n: rng.integers(0, 256 if n != "bev" else 9,
                                            (bev.height_px, bev.width_px) if n == "bev" else
                                            (cam.crop_height_px, cam.crop_width_px, 3), dtype=np.uint8)
                            for n in cfg.sensors},
                "waypoints": np.zeros((cfg.horizon, 2)), "target_point": np.array([12.0, -1.5 * k]),
                "speed_mps": 3.0 * k} for k in range(2)]
    batch = torch.utils.data.default_collate([to_tensors(s) for s in samples])
    with torch.inference_mode():
        trained = model(*model_inputs(batch, torch.device("cpu"))).numpy()
    inputs = {n: np.stack([s["sensors"][n] for s in samples]) for n in cfg.sensors}
    inputs["speed_mps"] = np.array([s["speed_mps"] for s in samples], np.float32)
    inputs["target_point"] = np.stack([s["target_point"] for s in samples]).astype(np.float32)
    assert np.array_equal(NetworkRunner(path, "cpu")(inputs)["waypoints"], trained)


def test_bad_checkpoints_are_one_line_errors(tmp_path):
    good = save_checkpoint(tmp_path / "good.pt", ContextDriveNet(preset("tiny")), preset_sensor_config("tiny"),
                           TrainConfig(), {}, epoch=1)
    truncated = tmp_path / "truncated.pt"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    foreign = tmp_path / "foreign.pt"
    torch.save({"weights": torch.zeros(3)}, foreign)
    with pytest.raises(UserError, match="checkpoint not found"):
        load_checkpoint(tmp_path / "nope.pt")
    with pytest.raises(UserError, match="truncated"):
        load_checkpoint(truncated)
    with pytest.raises(UserError, match="not a ctxdrive-policy checkpoint"):
        load_checkpoint(foreign)
    # another config's weights under this config's name: a mismatch named in one line
    raw = torch.load(good, weights_only=True)
    raw["model_config"]["backbone"] = "resnet18"
    torch.save(raw, tmp_path / "other.pt")
    with pytest.raises(UserError, match="weights do not fit") as info:
        load_checkpoint(tmp_path / "other.pt").build_model()
    assert "\n" not in str(info.value)


def test_agent_refuses_a_checkpoint_whose_sensors_its_rig_cannot_render(tmp_path):
    from dataclasses import replace

    from ctxdrive_sumo.errors import AgentError
    from ctxdrive_policy.agent import PolicyAgent
    front_only = replace(preset_sensor_config("tiny"), cameras=preset_sensor_config("tiny").cameras[1:2])
    path = save_checkpoint(tmp_path / "front.pt", ContextDriveNet(preset("tiny", "cameras")), front_only,
                           TrainConfig(), {}, epoch=1)
    with pytest.raises(AgentError, match="rgb_left, rgb_right that its sensor config cannot render"):
        PolicyAgent().setup(str(path))
    good = save_checkpoint(tmp_path / "good.pt", ContextDriveNet(preset("tiny", "bev")), preset_sensor_config("tiny"),
                           TrainConfig(), {}, epoch=1)
    agent = PolicyAgent()
    agent.setup(str(good))
    assert agent.sensors() == ["bev"] and agent.sensor_config() == preset_sensor_config("tiny")
