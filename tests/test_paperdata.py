"""The published CR5 logs: §V-B reproduced exactly, the importer's checks, the pinned fetch."""

import http.server
import json
import os
import shutil
import threading
import warnings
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
    with pytest.raises(LogError, match=r"P20260224_102004.json differs from the pinned release"):
        paperdata.read_cr5_study(src)
    with pytest.raises(LogError, match=r"P20260224_102004.json: round 4 has no field 'task_weight'"), \
            pytest.warns(paperdata.ModifiedDataWarning):
        paperdata.read_cr5_study(src, allow_modified=True)
    data["rounds"][3]["task_weight"] = 7
    path.write_text(json.dumps(data))
    with pytest.raises(LogError, match=r"Scores_P20260224_102004.xlsx: Round 4 Task_Weight=\d+ but the JSON has 7"), \
            pytest.warns(paperdata.ModifiedDataWarning):
        paperdata.read_cr5_study(src, allow_modified=True)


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


# -- the importer's cross-checks (always on) and the pinned manifest -------------------

FIRST = "P20260223_193332"


def _rounds(path, edit):
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data, indent=1))


@needs_data
@pytest.mark.parametrize("attack, message", [
    (lambda d: shutil.copy(d / f"{FIRST}.json", d / "P20260301_120000.json"),
     rf"P20260301_120000.json and .*{FIRST}.json: identical files under two names"),
    (lambda d: shutil.copy(d / f"{FIRST}.json", d / "P20260301_120000.json")
     and _rounds(d / "P20260301_120000.json", lambda x: x.update(completion_time="later")),
     r"P20260301_120000.json: the file name disagrees with its participant_id 'P20260223_193332'"),
    (lambda d: shutil.copy(d / f"{FIRST}.json", d / f"{FIRST} (copy).json"), r"not a CR5 participant file"),
    (lambda d: _rounds(d / f"{FIRST}.json", lambda x: x["rounds"][2]["frames"].pop(5)),
     rf"{FIRST}.json: round 3 has 189 frames but says num_frames=190"),
    (lambda d: _rounds(d / f"{FIRST}.json", lambda x: x["rounds"][3].update(round_num=3)),
     rf"{FIRST}.json: round 3 is repeated"),
    (lambda d: _rounds(d / f"{FIRST}.json", lambda x: x.update(rounds=[])), rf"{FIRST}.json: the file has no rounds"),
    (lambda d: (d / f"{FIRST}.json").write_bytes(b"\xff\xfe garbage"), rf"{FIRST}.json: not valid UTF-8 JSON"),
    (lambda d: (d / "backup").mkdir(), r"backup: not a CR5 participant file.*include="),
])
def test_the_importer_refuses_what_would_change_the_numbers(tmp_path, attack, message):
    """The cross-checks run always, also on a copy that may differ from the release."""
    src = _copy(tmp_path)
    attack(src)
    with pytest.raises(LogError, match=message), warnings.catch_warnings():
        warnings.simplefilter("ignore", paperdata.ModifiedDataWarning)
        paperdata.read_cr5_study(src, allow_modified=True)


@needs_data
def test_a_missing_published_participant_is_named_with_the_way_past(tmp_path):
    src = _copy(tmp_path)
    (src / f"{FIRST}.json").unlink()
    (src / f"Scores_{FIRST}.xlsx").unlink()
    with pytest.raises(LogError, match=rf"{FIRST}.json is missing \(and 1 more\).*allow_modified=True \(--allow-modified\)"):
        paperdata.read_cr5_study(src)
    with pytest.warns(paperdata.ModifiedDataWarning, match=f"{FIRST}.json is missing"):
        assert paperdata.read_cr5_study(src, allow_modified=True)[0].participant.nunique() == 14


@needs_data
def test_a_removed_frame_with_its_effort_recomputed_is_caught_by_the_manifest(tmp_path):
    src = _copy(tmp_path)

    def drop_a_frame(data):
        rnd = data["rounds"][0]
        del rnd["frames"][7]
        rnd["num_frames"] -= 1
        import numpy as np
        a_h = np.array([f["user_input"] for f in rnd["frames"]])
        rnd["avg_user_effort"] = float(np.linalg.norm(a_h, axis=1).mean())
    _rounds(src / f"{FIRST}.json", drop_a_frame)
    with pytest.raises(LogError, match=rf"{FIRST}.json differs from the pinned release.*--allow-modified"):
        paperdata.read_cr5_study(src)
    with pytest.warns(paperdata.ModifiedDataWarning, match=r"MODIFIED copy.*P20260223_193332.json differs"):
        trials, _ = paperdata.read_cr5_study(src, allow_modified=True)
    assert len(trials) == 150


@needs_data
def test_other_cr5_logs_in_the_same_format_skip_only_the_manifest(tmp_path):
    """A class's own recordings: new IDs, not in the manifest, every other check applies."""
    src = _copy(tmp_path)
    for path in sorted(src.glob("P*.json"))[2:]:
        pid = path.stem
        path.unlink()
        (src / f"Scores_{pid}.xlsx").unlink()
    for path in sorted(src.glob("P*.json")):
        new = "Q" + path.stem[1:]
        _rounds(path, lambda d, new=new: d["participant_info"].update(participant_id=new))
        path.rename(src / f"{new}.json")
        sheet = pd.read_excel(src / f"Scores_{path.stem}.xlsx", sheet_name="Data").assign(Participant_ID=new)
        sheet.to_excel(src / f"Scores_{new}.xlsx", sheet_name="Data", index=False)
        (src / f"Scores_{path.stem}.xlsx").unlink()
    trials, _ = paperdata.read_cr5_study(src)
    assert sorted(trials.participant.unique()) == ["Q20260223_193332", "Q20260223_194028"]
    (src / "notes.txt").write_text("room 2")
    with pytest.raises(LogError, match="notes.txt: not a CR5 participant file"):
        paperdata.read_cr5_study(src)
    assert len(paperdata.read_cr5_study(src, include=[src / "notes.txt"])[0]) == 20


@needs_data
def test_an_extra_participant_beside_the_published_ones_is_named(tmp_path):
    src = _copy(tmp_path)
    _rounds(src / f"{FIRST}.json", lambda d: d["participant_info"].update(participant_id="P20990101_000000"))
    (src / f"{FIRST}.json").rename(src / "P20990101_000000.json")
    sheet = pd.read_excel(src / f"Scores_{FIRST}.xlsx", sheet_name="Data").assign(Participant_ID="P20990101_000000")
    sheet.to_excel(src / "Scores_P20990101_000000.xlsx", sheet_name="Data", index=False)
    (src / f"Scores_{FIRST}.xlsx").unlink()
    with pytest.raises(LogError, match=r"P20260223_193332.json is missing \(and 2 more\)"):
        paperdata.read_cr5_study(src)


def test_a_download_cut_short_is_one_error_naming_the_url(tmp_path):
    """The server promises more bytes than it sends (http.client.IncompleteRead)."""
    class Short(http.server.BaseHTTPRequestHandler):
        def do_GET(self):
            self.send_response(200)
            self.send_header("Content-Length", "1000")
            self.end_headers()
            self.wfile.write(b"{}")

        def log_message(self, *a):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Short)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}"
    try:
        with pytest.raises(LogError, match=rf"could not download {url}/P20260223_193332.json into .*IncompleteRead"):
            fetch.fetch(tmp_path / "external", base_url=url, timeout=5)
    finally:
        server.shutdown()
    assert not list((tmp_path / "external").iterdir())
