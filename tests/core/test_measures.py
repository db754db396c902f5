"""lsa.core.measures: Eq. 14."""

import pytest

from lsa.core import measures


def test_control_effort_is_eq14():
    assert measures.control_effort([[3.0, 4.0], [0.0, 0.0], [0.0, 1.5]]) == pytest.approx(6.5 / 3)
    with pytest.raises(ValueError, match=r"shape \(0,\)"):
        measures.control_effort([])
