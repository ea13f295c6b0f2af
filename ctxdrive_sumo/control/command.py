"""The actuation command an agent returns each tick (CARLA's VehicleControl conventions)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Control:
    """Steer in [-1, 1] (+1 = full right, as in CARLA), throttle and brake in [0, 1].

    ``reverse`` selects reverse gear (the throttle then drives backwards); without it
    the ego never moves backwards.
    Out-of-range values are rejected, NaN included, so a broken agent fails loudly.
    """

    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0
    reverse: bool = False

    def __post_init__(self):
        for name, lo in (("steer", -1.0), ("throttle", 0.0), ("brake", 0.0)):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and lo <= value <= 1.0):
                raise ValueError(f"Control.{name} must be a finite number in [{lo:g}, 1], got {value!r}")

    @classmethod
    def clipped(cls, steer: float, throttle: float, brake: float, reverse: bool = False) -> "Control":
        """Build a Control, clipping each value into its range (NaN becomes 0)."""
        def clip(v, lo):
            v = float(v)
            return 0.0 if math.isnan(v) else min(1.0, max(lo, v))
        return cls(clip(steer, -1.0), clip(throttle, 0.0), clip(brake, 0.0), bool(reverse))
