"""Training-data collection: scene logs recorded from the expert, and a numpy-only loader that
renders training frames from them (with exact pose perturbation).  See docs/training-data.md.

``SceneLogDataset`` is imported on first use, so importing this package loads no renderer.
"""

from ctxdrive_sumo.collect.labels import Perturbation
from ctxdrive_sumo.collect.log import DatasetError

__all__ = ["DatasetError", "Perturbation", "SceneLogDataset"]


def __getattr__(name: str):
    if name == "SceneLogDataset":
        from ctxdrive_sumo.collect.loader import SceneLogDataset
        return SceneLogDataset
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
