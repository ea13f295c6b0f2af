"""Scenario assets: generators for the towns, their obstacles, traffic and ego route sets.

Each town module (``town01`` ... ``town06``) defines ``CONFIG`` (a
:class:`~ctxdrive_sumo.towns.config.TownConfig`).  :func:`load` imports one lazily;
:mod:`ctxdrive_sumo.towns.build` turns a config into the files under ``scenarios/``.
"""

from __future__ import annotations

import importlib

TOWN_NAMES = ("town01", "town02", "town03", "town04", "town05", "town06")


def load(name: str):
    """The ``TownConfig`` of town ``name`` (one of :data:`TOWN_NAMES`)."""
    if name not in TOWN_NAMES:
        raise KeyError(f"unknown town {name!r}; known: {', '.join(TOWN_NAMES)}")
    return importlib.import_module(f"ctxdrive_sumo.towns.{name}").CONFIG
