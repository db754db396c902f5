"""lsa.sim.stick: the three dead-zone mappings of the presets."""

import numpy as np
import pytest

import lsa
from lsa.sim.stick import apply_dead_zone, user_input


def test_radial_rescales_and_clips():
    assert np.all(apply_dead_zone([0.06, 0.06], 0.1) == 0)  # |v| = 0.085 < 0.1
    np.testing.assert_allclose(apply_dead_zone([0.55, 0.0], 0.1), [0.5, 0.0])  # (0.55 − 0.1) / 0.9
    np.testing.assert_allclose(np.linalg.norm(apply_dead_zone([3.0, 4.0], 0.1)), 1.0)


def test_the_authors_2d_rule_passes_both_axes_once_either_is_past_the_zone():
    np.testing.assert_array_equal(apply_dead_zone([0.11, 0.05], 0.1, "either-axis"), [0.11, 0.05])
    np.testing.assert_array_equal(apply_dead_zone([0.09, -0.09], 0.1, "either-axis"), [0.0, 0.0])


def test_the_authors_cr5_rule_zeroes_each_axis_alone_and_does_not_clip():
    np.testing.assert_array_equal(apply_dead_zone([1.0, 0.1, -1.0], 0.15, "per-axis"), [1.0, 0.0, -1.0])
    a_h = user_input([1.0, 0.1, -1.0], lsa.AUTHORS_CR5)
    assert np.linalg.norm(a_h) == pytest.approx(50.0 * np.sqrt(2))  # ~71 mm/s on a diagonal, as logged


def test_an_unknown_mapping_is_named():
    with pytest.raises(ValueError, match="'square'"):
        apply_dead_zone([0.5, 0.5], 0.1, "square")
