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
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import torch

from ctxdrive_sumo.agents.api import Agent, Observation
from ctxdrive_sumo.control import Control
from ctxdrive_sumo.control.pid import WaypointController
from ctxdrive_sumo.errors import AgentError, UserError
from ctxdrive_sumo.sensors.config import SensorConfig
from ctxdrive_policy.checkpoint import load_checkpoint
from ctxdrive_policy.train import default_threads
from ctxdrive_policy.unblock import Unblocker, UnblockConfig, bev_clear_ahead


def _ego_pose(obs: Observation) -> tuple[np.ndarray, float]:
    """World (x, y) of the ego box centre and its yaw (rad, CCW from east)."""
    yaw = math.pi / 2.0 - float(obs.compass_rad)
    c, s = math.cos(yaw), math.sin(yaw)
    tp = obs.target_point
    return obs.target_point_world[:2] - np.array([c * tp[0] - s * tp[1], s * tp[0] + c * tp[1]]), yaw


class PolicyAgent(Agent):
    """The paper's network + the evaluator's PID law."""

    def setup(self, config_path: str | None) -> None:
        if config_path is None:
            raise AgentError("agent 'policy' needs a checkpoint: --checkpoint RUN_DIR/best.pt")
        path, opts = Path(config_path), {}
        if path.suffix == ".json":
            try:
                opts = json.loads(path.read_text())
                ckpt_path = (path.parent / opts.pop("checkpoint")).resolve()
            except (ValueError, KeyError, TypeError, AttributeError) as exc:
                raise AgentError(f"{path}: not a policy agent config ({type(exc).__name__}: {exc})") from None
        else:
            ckpt_path = path
        self.every_k_ticks = int(opts.pop("every_k_ticks", 1))
        device = opts.pop("device", None)
        try:
            self.unblocker = Unblocker(UnblockConfig(**opts.pop("unblock", {})))
        except (TypeError, ValueError) as exc:
            raise AgentError(f"{path}: bad \"unblock\" ({exc})") from None
        if opts or self.every_k_ticks < 1:
            raise AgentError(f"{path}: unknown keys {sorted(opts)} or every_k_ticks < 1")
        try:
            ckpt = load_checkpoint(ckpt_path)
            model = ckpt.build_model()
        except UserError as exc:
            raise AgentError(str(exc)) from None
        from ctxdrive_sumo.sensors.suite import sensor_names
        missing = [n for n in ckpt.model_config.sensors if n not in sensor_names(ckpt.sensor_config)]
        if missing:
            raise AgentError(f"{ckpt_path}: trained with sensor(s) {', '.join(missing)} that its sensor config "
                             f"cannot render")
        self.checkpoint = ckpt
        self.device = torch.device(device or ("cuda" if torch.cuda.is_available() else "cpu"))
        torch.set_num_threads(default_threads(1))
        self.model = model.to(self.device).eval()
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
        sensors = {}
        for name in self.checkpoint.model_config.sensors:
            t = torch.from_numpy(np.ascontiguousarray(obs.sensors[name])).unsqueeze(0)
            sensors[name] = (t.long() if name == "bev" else t.permute(0, 3, 1, 2).float().div_(255.0)).to(self.device)
        speed = torch.tensor([float(obs.speed_mps)], dtype=torch.float32, device=self.device)
        target = torch.as_tensor(obs.target_point, dtype=torch.float32, device=self.device).reshape(1, 2)
        with torch.inference_mode():
            return self.model(sensors, speed, target)[0].cpu().numpy().astype(np.float64)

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
