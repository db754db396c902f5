"""lsa.core.authority: Eqs. 10-13."""

import numpy as np
import pytest

import lsa

E = np.e


def test_beta_hand_worked():
    auth = lsa.Authority(beta_base=0.6, beta_min=0.2, b_thresh=0.6, d_min=100.0, d_max=800.0, eps=1.0)
    # α(0.8) = 0.5, γ(450) = 0.5 → β = 0.6 − 0.25·0.4
    assert auth.beta(0.8, 450.0) == pytest.approx(0.5)
    assert auth.beta(0.5, 0.0) == pytest.approx(0.6)  # below threshold: user keeps baseline
    assert auth.beta(1.0, 900.0) == pytest.approx(0.6)  # far away: baseline
    assert auth.beta(1.0, 50.0) == pytest.approx(0.2)
    np.testing.assert_allclose(auth.beta(np.array([0.6, 0.8, 1.0]), 100.0), [0.6, 0.4, 0.2])


def test_blend_hand_worked():
    auth = lsa.Authority(beta_base=0.6, beta_min=0.2, b_thresh=0.6, d_min=100.0, d_max=800.0, eps=1.0)
    a_h, a_r = np.array([10.0, 0.0]), np.array([0.0, 20.0])
    np.testing.assert_allclose(auth.blend(a_h, a_r, 0.25), [2.5, 15.0])
    np.testing.assert_allclose(auth.blend(np.array([0.5, 0.0]), a_r, 0.25), a_r)  # released stick


@pytest.mark.parametrize("kwargs, match", [
    (dict(beta_min=0.7), "beta_min=0.7 must not exceed beta_base=0.6"),
    (dict(beta_base=1.2), r"beta_base must be in \[0.0, 1.0\], got 1.2"),
    (dict(beta_min=-0.1), r"beta_min must be in \[0.0, 1.0\], got -0.1"),
    (dict(b_thresh=1.0), r"b_thresh must be in \[0.0, 1.0\), got 1.0"),
    (dict(d_min=800.0), "d_min=800.0 must be less than d_max=800.0"),
    (dict(eps=-1.0), "eps must be >= 0, got -1.0"),
])
def test_bad_authority_parameters_name_themselves(kwargs, match):
    args = dict(beta_base=0.6, beta_min=0.2, b_thresh=0.6, d_min=100.0, d_max=800.0, eps=1.0) | kwargs
    with pytest.raises(ValueError, match=match):
        lsa.Authority(**args)
