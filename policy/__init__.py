"""ctxdrive_policy: the paper's network (torch side of ctxdrive-sumo).

Modules: :mod:`~ctxdrive_policy.config` (frozen model/train configs, ``paper`` and ``tiny``),
:mod:`~ctxdrive_policy.model` (ResNet per modality -> vision transformer -> GRU waypoints),
:mod:`~ctxdrive_policy.checkpoint` (save/load with checks), :mod:`~ctxdrive_policy.data` (a torch
``Dataset`` over ``ctxdrive_sumo.collect.SceneLogDataset``), :mod:`~ctxdrive_policy.train`,
:mod:`~ctxdrive_policy.openloop`, :mod:`~ctxdrive_policy.agent` (``--agent policy``) and
:mod:`~ctxdrive_policy.cli` (``sumo-train``, ``sumo-openloop``).

Nothing in ``ctxdrive_sumo`` imports this package; the evaluator loads the agent lazily.
Importing this package itself imports no torch.
"""
