"""The published CR5 logs: §V-B reproduced exactly, the importer's checks, the pinned fetch."""

import http.server
import json
import os
import shutil
import threading
from functools import partial

import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa import analysis as analysis_cli
from lsa.data.logs import LogError
from lsa.stats import fetch, paperdata

DATA = cr5_data_dir()
needs_data = pytest.mark.skipif(DATA is None and not os.environ.get("CI"),
                                reason="published CR5 logs not found (set LSA_CR5_DATA)")


@pytest.fixture(scope="module")
def published():
    if DATA is None:
        pytest.fail("CI must have the published CR5 logs at ../shared/paper-data/cr5-study")
    return paperdata.read_cr5_study(DATA)


@needs_data
def test_section_v_b_is_reproduced_exactly(published, tmp_path):
    out = tmp_path / "cr5.csv"
    assert analysis_cli.main(["cr5", "--data", str(DATA), "--out", str(out)]) == 0
    table = pd.read_csv(out).set_index(["measure", "test"])
    paper = {  # §V-B: mean ± sd (λ=0) → mean ± sd (λ=1), W, p
        "intuitiveness": (5.08, 1.48, 8.25, 2.06, 5.50, "0.003"),
        "collaboration": (5.28, 1.49, 8.17, 1.92, 5.00, "0.003"),
        "control_effort": (19.96, 10.39, 14.50, 13.41, 12.00, "0.004"),
        "duration": (9.91, 1.12, 11.13, 1.46, 0.00, "<0.001"),
    }
    for measure, (m0, s0, m1, s1, w, p) in paper.items():
        row = table.loc[(measure, "wilcoxon")]
        assert [round(row[c], 2) for c in ("mean_0", "sd_0", "mean_1", "sd_1", "statistic")] == [m0, s0, m1, s1, w]
        assert row.n == 15
        assert (f"{row.p:.3f}" == p) if p[0] != "<" else row.p < 0.001
    assert round(table.loc[("rating_correlation", "pearson"), "statistic"], 3) == 0.926
    assert round(table.loc[("rating_correlation", "spearman"), "statistic"], 3) == 0.910
    assert (table.loc["rating_correlation"].p < 0.001).all()
    assert (table.loc["rating_correlation"].n == 150).all()
    changes = table.xs("wilcoxon", level="test").change_pct.round().tolist()
    assert changes == [62, 55, -27, 12]  # the paper's 62 %, 55 %, 27 % and 12 %


@needs_data
def test_import_keeps_ids_only_and_converts_to_metres(published):
    trials, frames = published
    assert len(trials) == 150 and trials.participant.nunique() == 15
    assert (trials.groupby("participant").lam.value_counts() == 5).all()
    assert not {"name", "age", "gender", "start_time"} & (set(trials.columns) | set(frames.columns))
    first = frames[(frames.participant == "P20260223_193332") & (frames.trial == 1)].iloc[0]
    assert (first.s_x, first.s_y, first.s_z) == pytest.approx((0.300, -0.025, 0.500))
    assert not trials.synthetic.any() and (trials.length_unit == "m").all()


@needs_data
def test_checksums_of_the_shared_copy_match_the_manifest():
    paperdata.verify(DATA)


def _copy(tmp_path, name="src"):
    if DATA is None:
        pytest.skip("needs the published logs")
    dst = tmp_path / name
    shutil.copytree(DATA, dst)
    return dst


@needs_data
def test_malformed_files_name_the_file_and_field(tmp_path):
    src = _copy(tmp_path)
    path = src / "P20260224_102004.json"
    data = json.loads(path.read_text())
    del data["rounds"][3]["task_weight"]
    path.write_text(json.dumps(data))
    with pytest.raises(LogError, match=r"P20260224_102004.json: round 4 has no field 'task_weight'"):
        paperdata.read_cr5_study(src)
    data["rounds"][3]["task_weight"] = 7
    path.write_text(json.dumps(data))
    with pytest.raises(LogError, match=r"Scores_P20260224_102004.xlsx: Round 4 Task_Weight=\d+ but the JSON has 7"):
        paperdata.read_cr5_study(src)


@pytest.fixture
def upstream(tmp_path):
    """A loopback server playing the authors' repository: JSON files with names, as published."""
    root = _copy(tmp_path, "upstream")
    for path in root.glob("P*.json"):
        data = json.loads(path.read_text())
        data["participant_info"] = {"name": "Somebody", **data["participant_info"]}
        path.write_text(json.dumps(data, indent=4))
    handler = partial(http.server.SimpleHTTPRequestHandler, directory=str(root))
    handler.log_message = lambda *a: None
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield root, f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


@needs_data
def test_fetch_verifies_and_strips_names(upstream, tmp_path):
    _, url = upstream
    dest = tmp_path / "external"
    written = fetch.fetch(dest, base_url=url)
    assert len(written) == 30
    paperdata.verify(dest)
    assert all("Somebody" not in p.read_text() for p in dest.glob("P*.json"))
    assert fetch.fetch(dest, base_url=url) == []  # verified files are kept, not re-downloaded


@needs_data
def test_fetch_refuses_a_tampered_file(upstream, tmp_path):
    root, url = upstream
    (root / "Scores_P20260225_100846.xlsx").write_bytes(b"not the published spreadsheet")
    dest = tmp_path / "external"
    with pytest.raises(LogError, match="Scores_P20260225_100846.xlsx: sha256 .* does not match"):
        fetch.fetch(dest, base_url=url)
    assert not (dest / "Scores_P20260225_100846.xlsx").exists()
