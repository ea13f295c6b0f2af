"""Shared fixtures: small real SUMO networks (see tests/nets.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from ctxdrive_sumo.world.map import load_world
from tests import nets

REPO = Path(__file__).resolve().parents[1]
SHARED = REPO.parent / "shared"


@pytest.fixture(scope="session")
def net_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("nets")


@pytest.fixture(scope="session")
def straight_net(net_dir) -> Path:
    return nets.build_straight(net_dir)


@pytest.fixture(scope="session")
def lane_net(net_dir) -> Path:
    """A 500 m road with one lane each way (y = -1.6 eastbound)."""
    return nets.build_straight(net_dir, lanes=1, name="onelane", length_m=500.0)


@pytest.fixture(scope="session")
def cross_net(net_dir) -> Path:
    return nets.build_cross(net_dir)


@pytest.fixture(scope="session")
def stop_net(net_dir) -> Path:
    return nets.build_cross(net_dir, junction_type="allway_stop", name="stopcross")


@pytest.fixture(scope="session")
def grid_net(net_dir) -> Path:
    return nets.build_grid(net_dir)


# The WorldMaps of those nets: immutable, so one per session serves every module (a module
# that needs other layers, e.g. obstacles, defines its own fixture of the same name).
@pytest.fixture(scope="session")
def world(straight_net):
    return load_world(straight_net)


@pytest.fixture(scope="session")
def cross(cross_net):
    return load_world(cross_net)


@pytest.fixture(scope="session")
def grid(grid_net):
    return load_world(grid_net)
