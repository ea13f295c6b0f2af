"""Light strips' classes: the vectorised pass over every strip gives what state_class gives strip by strip."""

from __future__ import annotations

import numpy as np

from ctxdrive_sumo.sensors.classes import BevClass
from ctxdrive_sumo.sensors.signals import light_strips, state_class, strip_classes
from ctxdrive_sumo.world.map import load_world


def test_strip_classes_equal_state_class_for_short_missing_and_odd_states(grid_net, cross_net):
    rng = np.random.default_rng(5)
    for net in (grid_net, cross_net):
        strips = light_strips(load_world(net))
        ids = sorted({t for links in strips.links for t, _ in links})
        assert len(strips) and ids
        for _ in range(60):
            states = {}
            for t in ids:
                if rng.random() < 0.2:
                    continue  # a light the snapshot does not hold
                n = 1 + max(i for links in strips.links for tt, i in links if tt == t) + int(rng.integers(-3, 2))
                states[t] = "".join(rng.choice(list("rsuyGgoO?é"), max(n, 0)))
            which = rng.permutation(len(strips))[:int(rng.integers(0, len(strips) + 1))]
            expected = np.array([state_class(states, strips.links[i]) for i in which], np.uint8)
            assert np.array_equal(strip_classes(strips, states, which), expected)
            assert np.array_equal(strip_classes(strips, dict(states), which), expected)  # equal states: kept result


def test_changed_states_are_not_served_from_the_last_call(cross_net):
    strips = light_strips(load_world(cross_net))
    states = {t: "r" * 32 for links in strips.links for t, _ in links}
    everything = np.arange(len(strips))
    assert np.all(strip_classes(strips, states, everything) == BevClass.RED_LIGHT)
    for t in states:  # the same dict, changed in place
        states[t] = "G" * 32
    assert np.all(strip_classes(strips, states, everything) == BevClass.GREEN_LIGHT)
