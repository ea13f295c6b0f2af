"""95 % confidence intervals of a run's means: a percentile bootstrap over repetitions, by route.

Resampling unit: the (route, repetition) record.  Each resample draws, for every route
separately, as many of that route's repetitions as it has, with replacement, and takes the
mean over all drawn records; the interval is the 2.5th and 97.5th percentiles of that mean
over ``resamples`` resamples from ``numpy.random.default_rng(seed)``.  Drawing within each
route keeps every route's weight fixed, so the interval says how far the score moves from
one run of the same routes to the next (the repetitions' spread), not how it would move on
other routes.  One draw serves every column, so the intervals of DS, RC, IP and success
rate come from the same resamples.  With one repetition of some route there is nothing to
resample: the interval is unavailable (None), never a zero width.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Hashable, Sequence

import numpy as np


@dataclass(frozen=True)
class BootstrapConfig:
    """resamples: bootstrap draws; seed: of numpy's default generator; level: two-sided coverage."""

    resamples: int = 2000
    seed: int = 0
    level: float = 0.95

    def __post_init__(self):
        if self.resamples < 1 or not 0.0 < self.level < 1.0:
            raise ValueError("BootstrapConfig needs resamples >= 1 and 0 < level < 1")


def stratified_bootstrap_ci(values: np.ndarray, strata: Sequence[Hashable],
                            config: BootstrapConfig = BootstrapConfig()) -> np.ndarray | None:
    """(low, high) of the mean of every column of ``values``, resampled within ``strata``.

    Args:
        values: (N, M) float64, one row per (route, repetition) record, one column per score.
        strata: (N,) the route of each row; strata are visited in order of first appearance,
            so the same rows in the same order give the same interval.
    Returns:
        (M, 2) float64 low/high, or None when there are no rows or a stratum has fewer than two.
    """
    values = np.asarray(values, dtype=np.float64)
    if values.ndim != 2 or len(values) != len(strata):
        raise ValueError(f"values must be (N, M) with N = {len(strata)} strata labels, got {values.shape}")
    groups: dict[Hashable, list[int]] = {}
    for i, s in enumerate(strata):
        groups.setdefault(s, []).append(i)
    if not groups or min(len(g) for g in groups.values()) < 2:
        return None
    rng = np.random.default_rng(config.seed)
    sums = np.zeros((config.resamples, values.shape[1]))
    for rows in groups.values():
        rows = np.asarray(rows)
        draws = rng.integers(0, len(rows), size=(config.resamples, len(rows)))
        sums += values[rows[draws]].sum(axis=1)
    means = sums / len(values)
    tail = 50.0 * (1.0 - config.level)
    return np.percentile(means, [tail, 100.0 - tail], axis=0).T
