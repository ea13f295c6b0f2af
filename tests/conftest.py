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


# A small training data set (issue 16): three short expert routes of two towns, collected once
# per session with sumo-collect's defaults (2 Hz, horizon 4, seed from the scenario).
SMALL_DATASET_ROUTES = (("town01_train_tiny", ("1", "4")), ("town02_train_tiny", ("0",)))


@pytest.fixture(scope="session")
def small_dataset(tmp_path_factory) -> Path:
    """A sumo-collect data folder: town01_train_tiny routes 1 and 4 and town02_train_tiny route 0
    (about 40 s of driving, 80 frames); read it with ctxdrive_sumo.collect.SceneLogDataset."""
    from ctxdrive_sumo.collect.run import CollectOptions, collect
    out = tmp_path_factory.mktemp("small_dataset")
    for name, ids in SMALL_DATASET_ROUTES:
        collect(CollectOptions(scenarios=(REPO / "scenarios" / f"{name}.sumocfg",), out=out / name, route_ids=ids,
                               quiet=True))
    return out
