"""Export and collect: a class's sessions, exported as zips on their machines, merged into one
dataset and analysed under its name, with every duplicate, mismatch and name refused."""

from __future__ import annotations

import hashlib
import io
import json
import os
import shutil
import zipfile

import pandas as pd
import pytest
from conftest import cr5_data_dir

from lsa import analysis as analysis_cmd
from lsa import cli, study
from lsa import collect as collect_cmd
from lsa.data import collect, export, logs, schema

IDS = ("P01", "P02", "P03")


class Student(study.ScriptedParticipant):
    """The scripted stand-in with its own stick strength and λ-dependent ratings, so that
    sessions differ as people's do (the plain script logs identical trials for everyone)."""

    def __init__(self, gain: float):
        self.gain = gain

    def stick(self, trial):
        return self.gain * super().stick(trial)

    def rate(self, trial):
        score = 3 + int(trial.system.policy.lam * self.gain) // 2
        return min(score, 10), min(score + 1, 10)


def record_session(root, pid, k, synthetic=False):
    """A tiny protocol (1 trial per condition, then the 3 rated ones) on one 'machine'."""
    session = study.StudySession(study.PLANE, root, pid, seed=100 + k, per_condition=1, synthetic=synthetic)
    study.run_session(session, Student(0.7 + 0.1 * k))
    return session.logger.folder


@pytest.fixture(scope="module")
def machines(tmp_path_factory):
    """Three participants, each recorded on their own machine and exported as a zip."""
    base = tmp_path_factory.mktemp("class")
    folders, zips = {}, {}
    for k, pid in enumerate(IDS):
        folders[pid] = record_session(base / f"laptop{k}", pid, k)
        zips[pid] = base / export.archive_name("plane", pid)
        zips[pid].write_bytes(export.export_session(folders[pid], "plane", pid))
    return {"base": base, "folders": folders, "zips": zips}


def run(module, argv, capsys):
    """A command as the shell runs it: exit status and the stderr lines."""
    status = cli.run(module.main, [str(a) for a in argv])
    err = capsys.readouterr().err.strip().splitlines()
    return status, err


def tree(folder):
    """Every file below ``folder`` but the hidden ones (the writer's lock)."""
    return {p.relative_to(folder): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and not any(part.startswith(".") for part in p.relative_to(folder).parts)}


def test_export_is_the_completed_session_with_checksums_and_stable_bytes(machines, tmp_path):
    folder = machines["folders"]["P01"]
    copy = tmp_path / "plane" / "P01"
    shutil.copytree(folder, copy)
    (copy / ".trial-007-frames.csv.interrupted-1234").write_text("t\n0\n")  # set aside by the writer
    (copy / ".trial-007.json.x.tmp").write_text("{")  # a write in progress
    data = export.export_session(copy, "plane", "P01")
    assert data == export.export_session(folder, "plane", "P01") == machines["zips"]["P01"].read_bytes()
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        manifest = json.loads(zf.read(export.MANIFEST))
        names = set(zf.namelist()) - {export.MANIFEST}
        assert names == {f"plane/P01/{p}" for p in tree(folder)}
        assert all(export.sha256(zf.read(n)) == manifest["files"][n] for n in names)
    assert manifest["trials"] == 6 and manifest["participant"] == "P01" and manifest["study"] == "plane"
    (copy / "backup").mkdir()
    with pytest.raises(logs.LogError, match="backup: a folder that is not part of the log layout"):
        export.export_session(copy, "plane", "P01")


def test_zips_collect_into_one_dataset_that_analyses_under_its_name(machines, tmp_path, capsys):
    out = tmp_path / "class-2026"
    status, err = run(collect_cmd, [*machines["zips"].values(), "--study", "plane", "--out", out], capsys)
    assert status == 0, err
    merged = logs.load_trials(out)
    originals = pd.concat([logs.load_trials(f) for f in machines["folders"].values()], ignore_index=True)
    key = ["participant", "trial"]
    pd.testing.assert_frame_equal(merged.sort_values(key, ignore_index=True),
                                  originals.sort_values(key, ignore_index=True))
    for pid, folder in machines["folders"].items():  # every byte arrived
        assert tree(out / "plane" / pid) == tree(folder)
    manifest = json.loads((out / collect.DESCRIPTOR).read_text())["lsa_dataset"]
    assert manifest["name"] == "class-2026" and not manifest["synthetic"]
    assert sorted(manifest["participants"]) == list(IDS)
    assert "laptop" not in (out / collect.DESCRIPTOR).read_text()  # no machine or person is named

    tests, beside, figs = tmp_path / "tests.csv", tmp_path / "paper.csv", tmp_path / "figs"
    status, err = run(analysis_cmd, ["plane", "--data", out, "--out", tests, "--paper", beside,
                                     "--figures", figs], capsys)
    assert status == 0, err
    table = pd.read_csv(tests)
    assert set(table["data"]) == {"class-2026"} and table[table.test == "friedman"].n.eq(3).all()
    paper = pd.read_csv(beside)
    assert {"paper λ=0", "kit λ=0", "paper χ²(2)", "kit χ²(2)"} <= set(paper.columns)
    assert paper.set_index("measure").loc["understanding_rate", "paper λ=0"] == "38.0 %"
    assert sorted(p.name for p in figs.iterdir()) == ["plane_results_class-2026.pdf", "plane_results_class-2026.png"]
    assert not any("synthetic" in p.read_text() for p in (tests, beside))


def test_collecting_again_counts_nothing_twice_and_adds_only_the_new(machines, tmp_path, capsys):
    out = tmp_path / "ds"
    first = [machines["zips"]["P01"], machines["folders"]["P02"]]
    assert run(collect_cmd, [*first, "--study", "plane", "--out", out], capsys)[0] == 0
    before = tree(out / "plane")
    # the same two again, plus P03 from its machine's log root
    again = [*first, machines["folders"]["P03"].parent.parent]
    assert run(collect_cmd, [*again, "--study", "plane", "--out", out], capsys)[0] == 0
    after = tree(out / "plane")
    assert {k: v for k, v in after.items() if k.parts[0] != "P03"} == before
    assert logs.load_trials(out).groupby("participant").size().to_dict() == {pid: 6 for pid in IDS}


def edited_zip(src, dst, change):
    """Rewrite an export with ``change(name, data) -> data`` applied, manifest untouched."""
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for info in zin.infolist():
            zout.writestr(info, change(info.filename, zin.read(info)))
    return dst


def copy_as(folder, dest, pid, edit_records: bool):
    """A participant folder copied under another ID, records edited to match (checksums too) or not."""
    dest = dest / "plane" / pid
    shutil.copytree(folder, dest)
    if edit_records:
        for rec in dest.glob("trial-*[0-9].json"):
            data = {**json.loads(rec.read_text()), "participant": pid}
            data["record_sha256"] = schema.record_checksum(data)  # a careful forger recomputes it
            rec.write_text(json.dumps(data, indent=1))
    return dest.parent.parent


def refusals(machines, tmp):
    z, f = machines["zips"], machines["folders"]
    yield "twice", [z["P01"], f["P01"]], "participant P01 comes from both"
    yield "edited after export", [edited_zip(z["P02"], tmp / "e.zip", lambda n, d: d.replace(b'"duration": ', b'"duration": 1') if n.endswith("trial-002.json") else d)], "does not match its sha256"
    yield "a name", [copy_as(f["P01"], tmp / "n", "Alice", False)], "Alice: a folder whose name is not a participant ID"
    yield "copied, records say P01", [z["P02"], copy_as(f["P01"], tmp / "c", "P09", False)], "participant 'P01' in a folder named 'P09'"
    yield "copied and edited", [z["P01"], copy_as(f["P01"], tmp / "d", "P09", True)], "is the same trial as"
    gap = copy_as(f["P03"], tmp / "g", "P03", False)
    for p in (gap / "plane" / "P03").glob("trial-003*"):
        p.unlink()
    yield "a lost trial", [gap], "trial 3 is missing"
    stray = copy_as(f["P03"], tmp / "s", "P03", False)
    (stray / "plane" / "P03" / "trial-001 (copy).json").write_bytes((f["P03"] / "trial-001.json").read_bytes())
    yield "a stray copy", [stray], "a file that is not part of the log layout"
    renumbered = copy_as(f["P03"], tmp / "r", "P03", False)
    rec = renumbered / "plane" / "P03" / "trial-002.json"
    data = {**json.loads(rec.read_text()), "trial": 5}
    rec.write_text(json.dumps({**data, "record_sha256": schema.record_checksum(data)}, indent=1))
    yield "name and content disagree", [renumbered], "the file name disagrees with its content (trial 5)"
    yield "no manifest", [_without_manifest(z["P01"], tmp / "m.zip")], "no lsa-export.json"
    yield "a path out of the dataset", [_escaping_zip(tmp / "x.zip")], "participant ID '../../escape' must"
    synthetic = tmp / "syn"
    record_session(synthetic, "S01", 7, synthetic=True)
    yield "synthetic with real", [z["P01"], synthetic], "is synthetic (simulated participants) and"


def _escaping_zip(dst):
    """A well-formed export whose participant would be a path outside the dataset."""
    name, data = "plane/../../escape/session.json", b'{"seed": 1}'
    manifest = {"format": export.FORMAT, "study": "plane", "participant": "../../escape", "trials": 0,
                "files": {name: export.sha256(data)}}
    with zipfile.ZipFile(dst, "w") as zf:
        zf.writestr(export.MANIFEST, json.dumps(manifest))
        zf.writestr(name, data)
    return dst


def _without_manifest(src, dst):
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for info in zin.infolist():
            if info.filename != export.MANIFEST:
                zout.writestr(info, zin.read(info))
    return dst


def test_duplicates_mismatches_and_names_are_refused_in_one_line_and_nothing_is_written(machines, tmp_path, capsys):
    seen = []
    for what, sources, message in refusals(machines, tmp_path):
        out = tmp_path / f"out-{len(seen)}"
        status, err = run(collect_cmd, [*sources, "--study", "plane", "--out", out], capsys)
        assert status == cli.BAD_INPUT and len(err) == 1 and err[0].startswith("error: "), (what, err)
        assert message in err[0], (what, err[0])
        assert not out.exists(), f"{what}: a refused collect left {out}"
        seen.append(what)
    assert len(seen) == 11


def test_a_dataset_is_never_overwritten_by_a_different_copy(machines, tmp_path, capsys):
    out = tmp_path / "ds"
    assert run(collect_cmd, [machines["zips"]["P01"], "--study", "plane", "--out", out], capsys)[0] == 0
    before = tree(out)
    other = record_session(tmp_path / "elsewhere", "P01", 5)  # another person given the same ID
    status, err = run(collect_cmd, [other.parent.parent, "--study", "plane", "--out", out], capsys)
    assert status == cli.BAD_INPUT and "differs from the one already in" in err[0]
    assert tree(out) == before
    status, err = run(collect_cmd, [machines["zips"]["P02"], "--study", "plane", "--out", out, "--name", "x"], capsys)
    assert status == cli.BAD_INPUT and "is the dataset 'ds', not 'x'" in err[0]
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "notes.txt").write_text("mine")
    status, err = run(collect_cmd, [machines["zips"]["P02"], "--study", "plane", "--out", tmp_path / "busy"], capsys)
    assert status == cli.BAD_INPUT and "holds no datapackage.json" in err[0]


def test_a_live_session_with_a_fresh_seed_loads_and_collects(tmp_path, capsys):
    """A live session draws its seed from entropy; each trial's seed (seed * 1000 + trial) must
    still be an int64, or the loader and the collect step cannot type the records."""
    for k in range(2):
        session = study.StudySession(study.PLANE, tmp_path / "live", f"P2{k}", per_condition=1)
        study.run_session(session, Student(1.0 + 0.1 * k))
    assert logs.load_trials(tmp_path / "live")["seed"].notna().all()
    status, err = run(collect_cmd, [tmp_path / "live", "--study", "plane", "--out", tmp_path / "ds"], capsys)
    assert status == 0, err


@pytest.mark.skipif(cr5_data_dir() is None and not os.environ.get("CI"),
                    reason="published CR5 logs not found (set LSA_CR5_DATA)")
def test_beside_the_paper_the_published_cr5_logs_print_the_paper_numbers(tmp_path, capsys):
    """The side-by-side table is checked where the answer is known: §V-B from the authors' logs."""
    tests, beside = tmp_path / "tests.csv", tmp_path / "paper.csv"
    status, err = run(analysis_cmd, ["cr5", "--data", cr5_data_dir(), "--out", tests, "--paper", beside], capsys)
    assert status == 0, err
    table = pd.read_csv(beside, dtype=str)
    assert len(table) == 4 and "data" not in table  # the authors' logs: no dataset name, not synthetic
    for column in ("λ=0", "λ=1", "p"):
        assert table[f"paper {column}"].tolist() == table[f"kit {column}"].tolist()
    assert table["paper W"].astype(float).tolist() == table["kit W"].astype(float).tolist()


def tree_digest(folder):
    """sha256 over every entry below ``folder``, hidden ones too: names, kinds, bytes, links."""
    h = hashlib.sha256()
    for p in sorted(folder.rglob("*")):
        kind = "link" if p.is_symlink() else "dir" if p.is_dir() else "file"
        h.update(f"{p.relative_to(folder)}\0{kind}\0".encode())
        h.update(os.readlink(p).encode() if kind == "link" else p.read_bytes() if kind == "file" else b"")
    return h.hexdigest()


def test_a_refused_collect_leaves_the_dataset_byte_identical_and_names_the_users_paths(machines, tmp_path, capsys):
    """The issue's two cases: a stray notes.txt in the dataset, and a file where a participant's
    folder goes. Each refusal comes before anything changes, and names the dataset's own path."""
    z, f = machines["zips"], machines["folders"]
    for what, stray, named in [("a stray file", "notes.txt", "notes.txt: a file that is not part of"),
                               ("a file in place of a participant", "plane/P02", "plane/P02: in the way of")]:
        out = tmp_path / what.replace(" ", "-")
        assert run(collect_cmd, [z["P01"], "--study", "plane", "--out", out], capsys)[0] == 0
        (out / stray).write_text("mine")
        before = tree_digest(out)
        status, err = run(collect_cmd, [z["P02"], f["P03"], "--study", "plane", "--out", out], capsys)
        assert status == cli.BAD_INPUT and len(err) == 1 and f"{out / stray}{named[len(stray):]}" in err[0], err
        assert tree_digest(out) == before, what
        assert [p.name for p in tmp_path.iterdir() if ".collect-" in p.name] == []  # no work left beside it
        (out / stray).unlink()
        assert run(collect_cmd, [z["P02"], f["P03"], "--study", "plane", "--out", out], capsys)[0] == 0
        assert sorted(logs.load_trials(out).participant.unique()) == list(IDS)


def test_errors_about_a_zip_name_the_zip_not_a_staging_folder(machines, tmp_path, capsys):
    unfinished = tmp_path / "plane" / "P01"
    shutil.copytree(machines["folders"]["P01"], unfinished)
    for p in unfinished.glob("trial-006*"):
        p.unlink()
    archive = tmp_path / "lsa-plane-P01.zip"
    archive.write_bytes(export.export_session(unfinished, "plane", "P01"))
    status, err = run(collect_cmd, [archive, "--study", "plane", "--out", tmp_path / "ds"], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1
    assert f"{archive}:plane/P01: 5 of the session's 6 trials" in err[0] and f"include=['{archive}']" in err[0], err
    assert "staging" not in err[0] and ".collect-" not in err[0]
    assert run(collect_cmd, [archive, "--study", "plane", "--out", tmp_path / "ds", "--include", archive], capsys)[0] == 0


def _declaring(src, dst, member, size):
    """A copy of a zip whose central directory says ``member`` unpacks to ``size`` bytes (a zip
    bomb's header: nothing of that size is made)."""
    data = bytearray(src.read_bytes())
    at = 0
    while (at := data.find(b"PK\x01\x02", at + 1)) != -1:
        n = int.from_bytes(data[at + 28:at + 30], "little")
        if data[at + 46:at + 46 + n].decode() == member:
            data[at + 24:at + 28] = size.to_bytes(4, "little")
    dst.write_bytes(bytes(data))
    return dst


def test_zip_bombs_are_refused_by_their_declared_sizes_before_anything_is_unpacked(machines, tmp_path, capsys,
                                                                                monkeypatch):
    def unpacked(*args):
        raise AssertionError("a member was unpacked")
    z = machines["zips"]
    bomb = _declaring(z["P01"], tmp_path / "bomb.zip", "plane/P01/trial-003-frames.csv", 960 << 20)
    monkeypatch.setattr(zipfile.ZipFile, "open", unpacked)
    status, err = run(collect_cmd, [bomb, "--study", "plane", "--out", tmp_path / "a"], capsys)
    assert status == cli.BAD_INPUT and "'plane/P01/trial-003-frames.csv' unpacks to 960 MiB" in err[0], err
    # across all inputs: one session fits the cap, all three together do not (sizes as declared)
    sizes = {pid: collect.declared_size(z[pid]) for pid in IDS}
    monkeypatch.setattr(collect, "MAX_INPUT_BYTES", sizes["P01"] + sizes["P02"] + 1)
    status, err = run(collect_cmd, [*z.values(), "--study", "plane", "--out", tmp_path / "b"], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1 and err[0].startswith(f"error: {z['P03']}: with it the "
                                                                         "sources unpack to over"), err
    folders = list(machines["folders"].values())  # a folder's files count by their size on disk
    status, err = run(collect_cmd, [z["P01"], *folders[1:], "--study", "plane", "--out", tmp_path / "c"], capsys)
    assert status == cli.BAD_INPUT and f"{folders[2]}: with it the sources unpack to over" in err[0], err
    assert not any((tmp_path / d).exists() for d in "abc")
    monkeypatch.undo()
    assert run(collect_cmd, [*z.values(), "--study", "plane", "--out", tmp_path / "d"], capsys)[0] == 0


def test_deeply_nested_json_is_one_line_in_collect(machines, tmp_path, capsys):
    deep = b"[" * 200000
    folder = tmp_path / "logs" / "plane" / "P01"
    shutil.copytree(machines["folders"]["P01"], folder)
    (folder / "trial-002.json").write_bytes(deep)
    no_manifest = edited_zip(machines["zips"]["P02"], tmp_path / "m.zip",
                             lambda n, d: deep if n == export.MANIFEST else d)
    out = tmp_path / "ds"
    assert run(collect_cmd, [machines["zips"]["P03"], "--study", "plane", "--out", out], capsys)[0] == 0
    for source, named in [(folder.parent.parent, f"{folder}/trial-002.json"), (no_manifest, f"{no_manifest}:lsa-export.json")]:
        status, err = run(collect_cmd, [source, "--study", "plane", "--out", out], capsys)
        assert status == cli.BAD_INPUT and len(err) == 1 and f"{named}: JSON nested 200000 deep" in err[0], err
    (out / collect.DESCRIPTOR).write_bytes(deep)
    status, err = run(collect_cmd, [machines["zips"]["P01"], "--study", "plane", "--out", out], capsys)
    assert status == cli.BAD_INPUT and len(err) == 1 and "datapackage.json: JSON nested" in err[0], err


def forged(src, dst):
    """An export with one rating changed and every checksum recomputed, as a careful forger would."""
    with zipfile.ZipFile(src) as zin:
        members = {i.filename: zin.read(i) for i in zin.infolist()}
    manifest = json.loads(members.pop(export.MANIFEST))
    name = next(n for n in members if n.endswith("trial-006.json"))
    record = json.loads(members[name])
    record["intuitiveness"] = 10 if record["intuitiveness"] != 10 else 1
    record["record_sha256"] = schema.record_checksum(record)
    members[name] = json.dumps(record, indent=1).encode()
    manifest["files"] = {n: export.sha256(d) for n, d in members.items()}
    with zipfile.ZipFile(dst, "w") as zout:
        for n, d in [(export.MANIFEST, json.dumps(manifest).encode()), *members.items()]:
            zout.writestr(n, d)
    return dst


def test_with_the_class_key_a_forged_edit_is_refused(machines, tmp_path, capsys, monkeypatch):
    """The checksums catch damage; a forger recomputes them. The class key's HMAC catches that."""
    folder = machines["folders"]["P01"]
    unsigned = machines["zips"]["P01"]
    fake = forged(unsigned, tmp_path / "forged.zip")
    assert run(collect_cmd, [fake, "--study", "plane", "--out", tmp_path / "no-key"], capsys)[0] == 0  # as the README says
    monkeypatch.setenv("LSA_CLASS_KEY", "class of 2026: a long random secret")
    signed = tmp_path / "signed.zip"
    signed.write_bytes(export.export_session(folder, "plane", "P01"))
    assert signed.read_bytes() == export.export_session(folder, "plane", "P01")  # same key, same bytes
    refused = {"forged": (fake, "not signed with the class key (LSA_CLASS_KEY)"),
               "unsigned": (unsigned, "not signed with the class key"),
               "signed, then forged": (forged(signed, tmp_path / "re.zip"), "its signature does not match")}
    for what, (source, message) in refused.items():
        status, err = run(collect_cmd, [source, "--study", "plane", "--out", tmp_path / "key"], capsys)
        assert status == cli.BAD_INPUT and len(err) == 1 and message in err[0], (what, err)
    assert run(collect_cmd, [signed, "--study", "plane", "--out", tmp_path / "key"], capsys)[0] == 0
    monkeypatch.setenv("LSA_CLASS_KEY", "another class's key")
    status, err = run(collect_cmd, [signed, "--study", "plane", "--out", tmp_path / "other"], capsys)
    assert status == cli.BAD_INPUT and "its signature does not match" in err[0]
