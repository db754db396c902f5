"""The published CR5 logs: §V-B reproduced exactly, the importer's checks, the pinned fetch."""

import http.server
import json
import os
import re
import shutil
import threading
import warnings
from functools import partial

import numpy as np
import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa import analysis as analysis_cli
from lsa import cli
from lsa import replay as replay_cli
from lsa.data import fetch, paperdata
from lsa.data.logs import LogError
from lsa.stats import analysis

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
def test_frames_read_in_mm_convert_to_the_floats_a_read_in_metres_gives(published):
    """lsa fit reads the logs once, in mm, and converts them for the forms in metres."""
    _, in_metres = published
    _, in_mm = paperdata.read_cr5_study(DATA, length_unit="mm")
    converted = paperdata.frames_in_unit(in_mm, "m")
    pd.testing.assert_frame_equal(converted, in_metres, check_exact=True)
    assert not converted.s_x.equals(in_mm.s_x) and paperdata.frames_in_unit(in_mm, "mm") is in_mm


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


def _as_id(src, pid, new, *, keep=False):
    """Participant ``pid`` of a CR5 folder under the ID ``new`` (JSON and spreadsheet), moved or
    (``keep``) copied."""
    data = json.loads((src / f"{pid}.json").read_text())
    data["participant_info"]["participant_id"] = new
    (src / f"{new}.json").write_text(json.dumps(data, indent=1))
    sheet = pd.read_excel(src / f"Scores_{pid}.xlsx", sheet_name="Data").assign(Participant_ID=new)
    sheet.to_excel(src / f"Scores_{new}.xlsx", sheet_name="Data", index=False)
    if not keep:
        (src / f"{pid}.json").unlink()
        (src / f"Scores_{pid}.xlsx").unlink()


def _new_ids(tmp_path, keep=2, rename=True):
    """The first ``keep`` published participants alone; ``rename``: as Q<id>, a class's own
    recordings in the authors' format."""
    src = _copy(tmp_path)
    for pid in paperdata.PARTICIPANTS[keep:]:
        (src / f"{pid}.json").unlink()
        (src / f"Scores_{pid}.xlsx").unlink()
    for pid in paperdata.PARTICIPANTS[:keep] if rename else ():
        _as_id(src, pid, "Q" + pid[1:])
    return src


@needs_data
def test_other_cr5_logs_in_the_same_format_skip_only_the_manifest(tmp_path):
    """A class's own recordings: new IDs, not in the manifest, every other check applies."""
    src = _new_ids(tmp_path)
    trials, _ = paperdata.read_cr5_study(src)
    assert sorted(trials.participant.unique()) == ["Q20260223_193332", "Q20260223_194028"]
    (src / "notes.txt").write_text("room 2")
    with pytest.raises(LogError, match="notes.txt: not a CR5 participant file"):
        paperdata.read_cr5_study(src)
    assert len(paperdata.read_cr5_study(src, include=[src / "notes.txt"])[0]) == 20
    narrowed = [src / "Q20260223_194028.json", src / "Scores_Q20260223_194028.xlsx", src / "notes.txt"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # not the published release: include may narrow it, silently
        assert paperdata.read_cr5_study(src, include=narrowed)[0].participant.unique().tolist() == ["Q20260223_193332"]


def _cli(module, argv, capsys):
    """A command as the shell runs it: exit status, stderr lines, stdout."""
    status = cli.run(module.main, [str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, err.strip().splitlines(), out


@needs_data
def test_include_cannot_silently_drop_a_published_participant(tmp_path, capsys):
    """Issue 22, failure 2: --include on the published release left a participant unread, exit 0, n = 14."""
    src = _copy(tmp_path)
    left_out = [src / f"{FIRST}.json", src / f"Scores_{FIRST}.xlsx"]
    with pytest.raises(LogError, match=rf"{FIRST}.json is left unread \(named in include\).*--allow-modified"):
        paperdata.read_cr5_study(src, include=left_out)
    out = tmp_path / "x.csv"
    argv = ["cr5", "--data", src, "--out", out, *(a for p in left_out for a in ("--include", p))]
    status, err, _ = _cli(analysis_cli, argv, capsys)
    assert status == cli.BAD_INPUT and len(err) == 1 and f"{FIRST}.json is left unread" in err[0]
    assert not out.exists()
    status, err, _ = _cli(analysis_cli, [*argv, "--allow-modified"], capsys)  # on purpose: said, and labelled
    assert status == 0 and len(err) == 1 and err[0].startswith("warning:") and "left unread" in err[0]
    table = pd.read_csv(out)
    assert set(table["data"]) == {analysis.SUBSET_LABEL} and table.n.iloc[0] == 14
    (src / f"{FIRST}.json").unlink()  # removed rather than left out: the same label
    (src / f"Scores_{FIRST}.xlsx").unlink()
    status, err, _ = _cli(analysis_cli, ["cr5", "--data", src, "--out", out, "--allow-modified"], capsys)
    assert status == 0 and set(pd.read_csv(out)["data"]) == {analysis.SUBSET_LABEL}


@needs_data
def test_one_participant_under_two_new_ids_is_counted_once(tmp_path, capsys):
    """Issue 22, failure 3: a CR5-format folder holding one participant twice (files not
    identical: another ID inside) was read as two people."""
    src = _new_ids(tmp_path)
    _as_id(src, "Q20260223_193332", "Q20990101_000000", keep=True)
    _rounds(src / "Q20990101_000000.json", lambda d: d.update(completion_time="later"))  # provenance, not content
    with pytest.raises(LogError, match=r"Q20990101_000000.json: round 1 is the same trial as .*Q20260223_193332.json: "
                                       r"round 1 \(same frames and answers\)"):
        paperdata.read_cr5_study(src)
    status, err, _ = _cli(analysis_cli, ["cr5", "--data", src, "--out", tmp_path / "x.csv"], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1 and "is the same trial as" in err[0]


@needs_data
def test_durations_agree_within_the_stated_tolerance(tmp_path):
    """Issue 22, failure 11: a spreadsheet saved again rounds a duration's last bit
    (7.350000000000001 against 7.3500000000000005) and was refused; a real difference still is."""
    src = _copy(tmp_path)
    path = src / f"Scores_{FIRST}.xlsx"
    sheet = pd.read_excel(path, sheet_name="Data")
    resaved = sheet.assign(Duration_sec=np.nextafter(sheet.Duration_sec, np.inf))
    assert (resaved.Duration_sec != sheet.Duration_sec).all()
    resaved.to_excel(path, sheet_name="Data", index=False)
    with pytest.warns(paperdata.ModifiedDataWarning):  # a changed file, but the same durations
        trials, _ = paperdata.read_cr5_study(src, allow_modified=True)
    assert len(trials) == 150
    sheet.assign(Duration_sec=sheet.Duration_sec + 0.01).to_excel(path, sheet_name="Data", index=False)
    with pytest.raises(LogError, match=rf"Scores_{FIRST}.xlsx: Round \d+ Duration_sec=.* but the JSON has"), \
            pytest.warns(paperdata.ModifiedDataWarning):
        paperdata.read_cr5_study(src, allow_modified=True)
    assert 0 < paperdata.DURATION_TOLERANCE_S < 1 / 30  # well under a frame


def _every_frame(key, value):
    def edit(data):
        for fr in data["rounds"][1]["frames"]:
            fr[key] = value(fr[key])
    return edit


@needs_data
@pytest.mark.parametrize("edit, message", [
    (_every_frame("position", lambda v: v[:2]), r"'position' is \[[^]]*\], expected 3 numbers"),
    (_every_frame("user_input", lambda v: v + [0.0]), r"'user_input' is .*, expected 3 numbers"),
    (_every_frame("beliefs", lambda v: v[0]), r"'beliefs' is [0-9.]+, expected 2 numbers \(one per goal\)"),
    (_every_frame("beliefs", lambda v: [v[0]]), r"'beliefs' is \[[0-9.]+\], expected 2 numbers"),
    (_every_frame("beta", lambda v: [v, v]), r"'beta' is \[.*\], expected one number"),
])
@pytest.mark.parametrize("command", ["analysis", "replay"])
def test_frames_of_the_wrong_shape_are_one_line(tmp_path, capsys, edit, message, command):
    """Issue 22, failure 8: 2-element positions or scalar beliefs in every frame of a round
    were an IndexError in lsa.analysis and lsa.replay."""
    src = _new_ids(tmp_path, keep=2, rename=False)
    _rounds(src / f"{FIRST}.json", edit)
    module = {"analysis": analysis_cli, "replay": replay_cli}[command]
    status, err, _ = _cli(module, ["cr5", "--data", src, "--out", tmp_path / "x.csv", "--allow-modified"], capsys)
    assert status == cli.BAD_INPUT and len(err) == 2 and err[0].startswith("warning: "), err  # 2 of 15: said
    assert re.search(rf"^error: .*{FIRST}.json: round 2 has a frame whose {message}", err[1]), err[1]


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
