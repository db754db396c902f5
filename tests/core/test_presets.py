"""lsa.core.presets: every value with its unit and source; PAPER and AUTHORS presets."""

import dataclasses

import numpy as np
import pytest

import lsa


@pytest.mark.parametrize("preset", [lsa.PAPER_2D, lsa.PAPER_CR5], ids=["2d", "cr5"])
def test_every_preset_value_has_a_unit_and_a_source(preset):
    rows = preset.table()
    assert {r["parameter"] for r in rows} == {f.name for f in dataclasses.fields(preset)} - {"sources"}
    for row in rows:
        assert row["source"].startswith(("paper §", "chosen:", "authors' code", "label")), row
    chosen = {r["parameter"] for r in rows if r["source"].startswith("chosen")}
    assert {"beta_r", "lambda_e", "eps", "cone_half_angle", "n_candidates", "n_directions"} <= chosen


@pytest.mark.parametrize("preset", [lsa.AUTHORS_2D, lsa.AUTHORS_CR5], ids=["2d", "cr5"])
def test_authors_presets_cite_the_authors_code(preset):
    for row in preset.table():
        assert row["source"].startswith(("authors' code: ", "unused: ", "chosen: ", "label")), row
    said = [r for r in preset.table() if r["source"].startswith("authors' code: ")]
    assert len(said) >= len(preset.table()) - 4  # only the label, the unused Z grid and the timeout are not theirs


def test_a_preset_needs_a_source_for_every_field():
    entries = {r["parameter"]: (r["value"], r["source"]) for r in lsa.PAPER_2D.table()}
    entries["beta_r"] = (3.0, "")
    with pytest.raises(ValueError, match=r"gives no source for \['beta_r'\]"):
        lsa.StudyPreset.of(**entries)
    with pytest.raises(TypeError, match="missing"):
        lsa.StudyPreset(name="bare")


def test_paper_2d_values():
    p = lsa.PAPER_2D
    assert p.d_workspace == pytest.approx(1000.0)
    assert (p.d_min, p.d_max) == pytest.approx((100.0, 800.0))
    assert p.goals == ((650.0, 290.0), (680.0, 310.0)) and p.start == (100.0, 300.0)
    assert (p.vmax, p.dt, p.lambdas) == (50.0, 1 / 30, (0.0, 5.0, 10.0))


def test_paper_cr5_values_keep_the_2d_behaviour_in_metres():
    p, q = lsa.PAPER_CR5, lsa.PAPER_2D
    g = p.goals_array()
    assert np.linalg.norm(g[0] - g[1]) == pytest.approx(0.08, abs=1e-5)  # 8 cm apart, §V-A
    assert p.beta_r * p.vmax == pytest.approx(q.beta_r * q.vmax)  # same evidence per second
    assert p.lambdas == (0.0, 1.0) and p.vmax == 0.05
    lo, hi = np.array(p.workspace_lo), np.array(p.workspace_hi)
    np.testing.assert_allclose(hi - lo, [0.6, 0.4, 0.3])  # ~60 × 40 × 30 cm, §V-A
    assert np.all((g > lo) & (g < hi)) and np.all((p.start_array() > lo) & (p.start_array() < hi))
    to_goals = g - p.start_array()
    cos = to_goals[0] @ to_goals[1] / np.prod(np.linalg.norm(to_goals, axis=1))
    assert np.degrees(np.arccos(cos)) < 12  # nearly identical approach directions


def test_replace_records_what_changed():
    p = lsa.PAPER_2D.replace(beta_r=5.0)
    assert p.beta_r == 5.0 and p.sources["beta_r"] == "changed from 3.0 of paper-2d"
    with pytest.raises(ValueError, match=r"goals must be \(n_goals, 2\)"):
        lsa.PAPER_2D.replace(goals=((1.0, 2.0, 3.0),))
