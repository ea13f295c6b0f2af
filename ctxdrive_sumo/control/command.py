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
        s, t, b = self.steer, self.throttle, self.brake
        if type(s) is float and type(t) is float and type(b) is float and -1.0 <= s <= 1.0 and 0.0 <= t <= 1.0 \
                and 0.0 <= b <= 1.0:
            return  # the common case, checked once per tick: plain floats in range (NaN fails the range)
        for name, lo in (("steer", -1.0), ("throttle", 0.0), ("brake", 0.0)):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and lo <= value <= 1.0):
                raise ValueError(f"Control.{name} must be a finite number in [{lo:g}, 1], got {value!r}")

    @classmethod
    def clipped(cls, steer: float, throttle: float, brake: float, reverse: bool = False) -> "Control":
        """Build a Control, clipping each value into its range (NaN becomes 0)."""
        return cls(_clip(steer, -1.0), _clip(throttle, 0.0), _clip(brake, 0.0), bool(reverse))


def _clip(value, lo: float) -> float:
    """``value`` as a float in [lo, 1]; NaN becomes 0."""
    value = float(value)
    return 0.0 if math.isnan(value) else min(1.0, max(lo, value))
