"""``--agent policy``: the trained network driving in closed loop.

``--checkpoint CKPT`` (or ``--agent-config``) names a checkpoint, or a JSON file
``{"checkpoint": "run/best.pt", "every_k_ticks": 2, "device": "cpu"}`` (paths relative to the
JSON file). The agent declares the checkpoint's sensors and sensor config (so the evaluator
renders what the network was trained on), runs the network at batch 1 under
``torch.inference_mode()`` every ``every_k_ticks`` ticks (default 1), and hands the waypoints to
the evaluator's PID law (:class:`~ctxdrive_sumo.control.pid.WaypointController`). Between runs
it keeps the last prediction fixed in the world and re-expresses it in the current ego frame
(the ego pose comes from the observation's target point in both frames and the compass).
After a long standstill it creeps forward (:mod:`ctxdrive_policy.unblock`, TransFuser's stuck
detector); ``"unblock": {"stuck_s": 0}`` in the JSON turns that off, other keys of
:class:`~ctxdrive_policy.unblock.UnblockConfig` tune it.

With ``--workers N`` the job processes can share one network (``ctxdrive_sumo.inference``: one
server process batching their requests): ``"shared_model": true`` asks for it, ``false`` gives
each process its own, and the default ``"auto"`` shares it when CUDA is present (one CUDA
context and batched forwards instead of N).  Shared or not, the network is the same
:class:`NetworkRunner`; batched forwards equal batch-1 ones to float32 rounding, not bit for bit.
"""

from __future__ import annotations

import functools
import json
import math
from pathlib import Path
from typing import Mapping

import numpy as np
import torch

from ctxdrive_sumo.agents.api import Agent, Observation
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.control.pid import WaypointController
from ctxdrive_sumo.errors import AgentError, UserError
from ctxdrive_sumo.inference import process_model
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_policy.checkpoint import Checkpoint, load_checkpoint
from ctxdrive_policy.data import model_inputs
from ctxdrive_policy.train import default_threads, pick_device
from ctxdrive_policy.unblock import Unblocker, UnblockConfig, bev_clear_ahead


def _ego_pose(obs: Observation) -> tuple[np.ndarray, float]:
    """World (x, y) of the ego box centre and its yaw (rad, CCW from east)."""
    yaw = math.pi / 2.0 - float(obs.compass_rad)
    c, s = math.cos(yaw), math.sin(yaw)
    tp = obs.target_point
    return obs.target_point_world[:2] - np.array([c * tp[0] - s * tp[1], s * tp[0] + c * tp[1]]), yaw


class NetworkRunner:
    """A checkpoint's network as a function of numpy batches (the inference server's protocol).

    In: each sensor the network reads, (B, H, W) uint8 for ``bev`` and (B, H, W, 3) uint8 RGB for
    cameras; ``speed_mps`` (B,); ``target_point`` (B, 2), ego frame.  Out: ``waypoints`` (B, T, 2),
    ego frame (x forward, y left), m."""

    def __init__(self, checkpoint: Checkpoint | str | Path, device: str | None = None):
        try:
            ckpt = checkpoint if isinstance(checkpoint, Checkpoint) else load_checkpoint(checkpoint)
            model = ckpt.build_model()
        except UserError as exc:
            raise AgentError(str(exc)) from None
        self.sensors = tuple(ckpt.model_config.sensors)
        self.device = torch.device(device) if device else pick_device()
        torch.set_num_threads(default_threads(1))
        self.model = model.to(self.device).eval()

    def __call__(self, inputs: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
        sensors = {}  # the training batch's tensors (cameras channel-first, contiguous: the same arithmetic)
        for name in self.sensors:
            t = torch.from_numpy(np.ascontiguousarray(inputs[name]))
            sensors[name] = t if name == "bev" else t.permute(0, 3, 1, 2).contiguous()
        batch = {"sensors": sensors, "speed_mps": torch.as_tensor(inputs["speed_mps"], dtype=torch.float32),
                 "target_point": torch.as_tensor(inputs["target_point"], dtype=torch.float32)}
        with torch.inference_mode():
            return {"waypoints": self.model(*model_inputs(batch, self.device)).cpu().numpy()}


def _read_config(config_path: str | None) -> tuple[Path, dict]:
    """The checkpoint path and the other options of ``--checkpoint`` / ``--agent-config``."""
    if config_path is None:
        raise AgentError("agent 'policy' needs a checkpoint: --checkpoint RUN_DIR/best.pt")
    path = Path(config_path)
    if path.suffix != ".json":
        return path, {}
    try:
        opts = json.loads(path.read_text())
        return (path.parent / opts.pop("checkpoint")).resolve(), opts
    except (ValueError, KeyError, TypeError, AttributeError) as exc:
        raise AgentError(f"{path}: not a policy agent config ({type(exc).__name__}: {exc})") from None


class PolicyAgent(Agent):
    """The paper's network + the evaluator's PID law."""

    @classmethod
    def shared_model(cls, config_path: str | None, workers: int):
        """The factory of the network the ``workers`` job processes share, or None (see the module
        docstring); the evaluator starts the server with it."""
        ckpt_path, opts = _read_config(config_path)
        shared = opts.get("shared_model", "auto")
        if shared not in (True, False, "auto"):
            raise AgentError(f"{config_path}: \"shared_model\" must be true, false or \"auto\", got {shared!r}")
        if shared == "auto":
            shared = workers > 1 and torch.cuda.is_available()
        return functools.partial(NetworkRunner, ckpt_path, opts.get("device")) if shared else None

    def setup(self, config_path: str | None) -> None:
        ckpt_path, opts = _read_config(config_path)
        path = Path(config_path)
        self.every_k_ticks = int(opts.pop("every_k_ticks", 1))
        device = opts.pop("device", None)
        opts.pop("shared_model", None)  # read by shared_model() in the driver
        try:
            self.unblocker = Unblocker(UnblockConfig(**opts.pop("unblock", {})))
        except (TypeError, ValueError) as exc:
            raise AgentError(f"{path}: bad \"unblock\" ({exc})") from None
        if opts or self.every_k_ticks < 1:
            raise AgentError(f"{path}: unknown keys {sorted(opts)} or every_k_ticks < 1")
        try:
            ckpt = load_checkpoint(ckpt_path)
        except UserError as exc:
            raise AgentError(str(exc)) from None
        from ctxdrive_sumo.sensors.suite import sensor_names
        missing = [n for n in ckpt.model_config.sensors if n not in sensor_names(ckpt.sensor_config)]
        if missing:
            raise AgentError(f"{ckpt_path}: trained with sensor(s) {', '.join(missing)} that its sensor config "
                             f"cannot render")
        self.checkpoint = ckpt
        self.network = process_model() or NetworkRunner(ckpt, device)
        self.pid = WaypointController()
        self._world_wps: np.ndarray | None = None

    def sensors(self) -> list[str]:
        return list(self.checkpoint.model_config.sensors)

    def sensor_config(self) -> SensorConfig:
        """The rig and resolutions the network was trained with (the evaluator renders these)."""
        return self.checkpoint.sensor_config

    def set_route(self, route) -> None:
        self.pid.reset()
        self.unblocker.reset()
        self._world_wps = None

    def predict(self, obs: Observation) -> np.ndarray:
        """(T, 2) waypoints, ego frame (x forward, y left), m."""
        inputs = {name: obs.sensors[name][None] for name in self.checkpoint.model_config.sensors}
        inputs["speed_mps"] = np.array([obs.speed_mps], dtype=np.float32)
        inputs["target_point"] = np.asarray(obs.target_point, dtype=np.float32).reshape(1, 2)
        return self.network(inputs)["waypoints"][0].astype(np.float64)

    def run_step(self, obs: Observation) -> Control:
        origin, yaw = _ego_pose(obs)
        c, s = math.cos(yaw), math.sin(yaw)
        rot = np.array([[c, -s], [s, c]])  # ego -> world
        if self._world_wps is None or obs.tick % self.every_k_ticks == 0:
            wps = self.predict(obs)
            self._world_wps = origin + wps @ rot.T
        else:
            wps = (self._world_wps - origin) @ rot
        bev = obs.sensors.get("bev")
        clear = None if bev is None else bev_clear_ahead(bev, self.checkpoint.sensor_config.bev, self.unblocker.cfg)
        forced = self.unblocker.step(obs.speed_mps, clear)
        if forced is not None and float(np.linalg.norm(wps[1])) < 1.0:
            # a standing network's waypoints carry no direction: creep toward the route's target point
            heading = obs.target_point / max(float(np.linalg.norm(obs.target_point)), 1e-6)
            wps = np.outer((0.75, 1.5), heading)
        return self.pid.step(wps, obs.speed_mps, desired_speed_mps=forced)
