"""Fuzzing the loaders with damaged copies of real and synthetic log folders.

Each case applies one to three operations (truncate, flip a bit, duplicate, delete,
rename, reorder, nest) to a fresh copy of a log tree and loads it. It must either
give exactly the statistics of the undamaged tree or fail with the kit's LogError
naming a file or folder. Different numbers without an error fail the test.

Trees: a kit-format synthetic tree (three participants written by TrialLogger, with its
datapackage.json roster), a
CR5 folder of three published participants under new IDs (the importer's
cross-checks, no manifest), and the published CR5 logs themselves (the manifest).
"""

import json
import os
import random
import shutil
import time

import pandas as pd
import pytest
from conftest import cr5_data_dir
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lsa.data import logs, paperdata
from lsa.study import synthetic

OPS = ("truncate", "flip", "duplicate", "delete", "rename", "reorder", "nest")
CASES = {"kit": 150, "cr5": 30, "published": 10}
DATA = cr5_data_dir()
COUNT = {}


def _kit_tree(root):
    from test_logs import SESSION, _frames, _record  # the kit's writer on small hand-made trials

    for pid in ("S01", "S02", "S03"):
        log = logs.TrialLogger(root, "plane", pid)
        (log.folder / logs.SYNTHETIC_MARKER).write_text(synthetic.MARKER_TEXT)
        logs.write_session(log.folder, SESSION | {"trials": 3})
        for k in range(3):
            log.write(_record(duration=10.0 + k + int(pid[1:]) / 10, intuitiveness=k + 1, collaboration=9 - k),
                      _frames(3 + k, mark=int(pid[1:])))
        log.close()
        (log.folder / logs.LOCK_FILE).unlink()  # the writer's lock is not part of the tree under test
    (root / "datapackage.json").write_text(json.dumps(logs.datapackage(root), indent=1))  # its roster


def _other_cr5_tree(root):
    """Three published participants as a new study's logs (IDs Q...), so no manifest applies."""
    root.mkdir()
    for path in sorted(DATA.glob("P*.json"))[:3]:
        new = "Q" + path.stem[1:]
        data = json.loads(path.read_text())
        data["participant_info"]["participant_id"] = new
        (root / f"{new}.json").write_text(json.dumps(data, indent=1))
        sheet = pd.read_excel(DATA / f"Scores_{path.stem}.xlsx", sheet_name="Data").assign(Participant_ID=new)
        sheet.to_excel(root / f"Scores_{new}.xlsx", sheet_name="Data", index=False)


def _load(kind, root):
    if kind == "kit":
        return logs.load_trials(root), logs.load_frames(root)
    return paperdata.read_cr5_study(root)[0], None


def _canonical(table):
    return None if table is None else table.sort_values(["participant", "trial"]).reset_index(drop=True)


@pytest.fixture(scope="module")
def trees(tmp_path_factory):
    base = tmp_path_factory.mktemp("fuzz-base")
    made = {"kit": base / "kit"}
    _kit_tree(made["kit"])
    if DATA is not None:
        made["cr5"] = base / "cr5"
        _other_cr5_tree(made["cr5"])
        made["published"] = base / "published"
        shutil.copytree(DATA, made["published"])
        os.chmod(made["published"], 0o755)
    return {kind: (root, *map(_canonical, _load(kind, root))) for kind, root in made.items()}


def _files(root):
    return sorted(p for p in root.rglob("*") if p.is_file())


def _other_name(rnd, path, root):
    """A plausible wrong name: another trial number, a copy suffix, another participant's folder."""
    stem, suffix = path.name.split(".", 1)
    folders = sorted({p.parent for p in _files(root)})
    choices = [path.with_name(f"{stem} (copy).{suffix}"), rnd.choice(folders) / path.name]
    if stem.startswith("trial-"):
        choices.append(path.with_name(path.name.replace(stem[6:9], f"{rnd.randint(1, 5):03d}", 1)))
    if stem.startswith(("P", "Q", "Scores_")):
        choices.append(path.with_name(path.name.replace("_19", "_20", 1)))
    return rnd.choice(choices)


def _apply(op, rnd, root):
    files = _files(root)
    path = rnd.choice(files)
    data = path.read_bytes()
    if op == "truncate":
        path.write_bytes(data[: rnd.randrange(len(data))])
    elif op == "flip":
        i = rnd.randrange(len(data))
        path.write_bytes(data[:i] + bytes([data[i] ^ (1 << rnd.randrange(8))]) + data[i + 1:])
    elif op in ("duplicate", "rename"):
        target = _other_name(rnd, path, root)
        if target != path:
            target.parent.mkdir(parents=True, exist_ok=True)
            (shutil.copy if op == "duplicate" else os.replace)(path, target)
    elif op == "delete":
        path.unlink()
    elif op == "reorder":
        if path.suffix == ".json":
            try:
                value = json.loads(data)
            except ValueError:
                return
            if isinstance(value, dict):
                items = list(value.items())
                rnd.shuffle(items)
                value = dict(items)
                if isinstance(value.get("rounds"), list):
                    rnd.shuffle(value["rounds"])
            path.write_text(json.dumps(value, indent=1))
        elif path.suffix == ".csv":
            head, *rows = data.decode(errors="replace").splitlines(keepends=True)
            rnd.shuffle(rows)
            path.write_text(head + "".join(rows))
    elif op == "nest":
        folder = rnd.choice(sorted({p.parent for p in files}))
        moved = rnd.choice([path, folder]) if folder != root else path
        target = rnd.choice([moved.parent, rnd.choice(sorted({p.parent for p in files}))]) / "backup" / moved.name
        if root not in target.parents or moved in target.parents:
            return
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(moved, target)


def _check(kind, trees, tmp_path, ops, seed):
    root0, trials0, frames0 = trees[kind]
    root = tmp_path / f"case-{time.monotonic_ns()}"
    shutil.copytree(root0, root)
    rnd = random.Random(seed)
    for op in ops:
        _apply(op, rnd, root)
    try:
        trials, frames = map(_canonical, _load(kind, root))
    except logs.LogError as exc:
        message = str(exc)
        assert str(root) in message or any(p.name in message for p in _files(root0)), message
        COUNT[kind] = COUNT.get(kind, 0) + 1
        return
    finally:
        COUNT[f"{kind}-cases"] = COUNT.get(f"{kind}-cases", 0) + 1
    gone = sorted(set(trials0.participant) - set(trials.participant))
    if kind == "cr5" and gone:
        # A participant whose every file is gone looks like one never recorded: without a roster
        # (the manifest of the published logs) no loader can tell. The others must be untouched.
        assert not [p for p in _files(root) if any(pid in p.name for pid in gone)], (ops, gone)
        trials0 = _canonical(trials0[~trials0.participant.isin(gone)])
        COUNT["cr5-removed-wholesale"] = COUNT.get("cr5-removed-wholesale", 0) + 1
    pd.testing.assert_frame_equal(trials, trials0, check_exact=True, obj=f"{kind} trials after {ops}")
    if frames0 is not None:
        pd.testing.assert_frame_equal(frames, frames0, check_exact=True, obj=f"{kind} frames after {ops}")
    shutil.rmtree(root)


operations = st.lists(st.sampled_from(OPS), min_size=1, max_size=3)


def common(kind):
    return settings(max_examples=CASES[kind], deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.function_scoped_fixture])


@common("kit")
@given(ops=operations, seed=st.integers(0, 2**32))
def test_synthetic_kit_logs_load_the_same_or_fail_by_name(trees, tmp_path, ops, seed):
    _check("kit", trees, tmp_path, ops, seed)


@pytest.mark.skipif(DATA is None, reason="published CR5 logs not found (set LSA_CR5_DATA)")
@common("cr5")
@given(ops=operations, seed=st.integers(0, 2**32))
def test_cr5_logs_in_the_authors_format_load_the_same_or_fail_by_name(trees, tmp_path, ops, seed):
    _check("cr5", trees, tmp_path, ops, seed)


@pytest.mark.skipif(DATA is None, reason="published CR5 logs not found (set LSA_CR5_DATA)")
@common("published")
@given(ops=operations, seed=st.integers(0, 2**32))
def test_the_published_logs_load_the_same_or_fail_by_name(trees, tmp_path, ops, seed):
    _check("published", trees, tmp_path, ops, seed)


def test_the_fuzz_ran_every_case_and_saw_both_outcomes(trees):
    """Runs last (file order): every case ran, and both outcomes occurred, so neither branch is dead.
    ``pytest -s`` prints the counts."""
    seen = {k: (COUNT.get(f"{k}-cases", 0), COUNT.get(k, 0)) for k in CASES if k in trees}
    print("\nfuzz cases (run, refused with a named LogError):", seen,
          "| CR5 participants removed wholesale:", COUNT.get("cr5-removed-wholesale", 0))
    ran = {kind: counts for kind, counts in seen.items() if counts[0]}  # those selected in this run
    for kind, (run, refused) in ran.items():
        assert run >= CASES[kind] and 0 < refused, (kind, run, refused)
    if "kit" in ran:
        assert ran["kit"][1] < ran["kit"][0]  # some damage (key order, the marker) leaves the numbers as they were


@pytest.mark.parametrize("name", ["trial-002.json", "session.json", "datapackage.json"])
@pytest.mark.parametrize("data", [b"[" * 200000, b'{"a":' * 100000, b'{"a": ' * 40 + b'"' + b"[" * 30 + b'"' + b"}" * 40])
def test_deep_json_anywhere_in_a_tree_is_a_named_log_error(trees, tmp_path, name, data):
    """json's recursive decoder dies with a RecursionError near depth 1000; the loaders refuse by
    depth before parsing (brackets inside strings do not count), naming the file."""
    root = tmp_path / "kit"
    shutil.copytree(trees["kit"][0], root)
    path = root / name if name == "datapackage.json" else root / "plane" / "S02" / name
    path.write_bytes(data)
    deep = data.startswith((b"[[", b'{"a":{'))  # the last: 40 deep, and 30 more inside a string
    with pytest.raises(logs.LogError, match=str(path)) as refused:
        logs.load_trials(root)
    assert ("JSON nested" in str(refused.value)) == deep, refused.value  # refused as deep only when it is


def test_json_is_bounded_in_depth_and_size_before_it_is_parsed(tmp_path):
    assert logs.json_depth(b'{"a": [1, {"b": "]]]][[[["}], "c": "\\\\"}') == 3
    assert logs.json_depth(b'"\\"[[[["') == 0 and logs.json_depth(b"") == 0
    nested = b"[" * logs.MAX_JSON_DEPTH + b"]" * logs.MAX_JSON_DEPTH
    assert logs.parse_json(nested, "ok") is not None
    with pytest.raises(logs.LogError, match=f"too: JSON nested {logs.MAX_JSON_DEPTH + 1} deep"):
        logs.parse_json(b"[" + nested + b"]", "too")
    big = tmp_path / "big.json"
    big.write_bytes(b'"' + b"x" * logs.MAX_JSON_BYTES + b'"')
    with pytest.raises(logs.LogError, match=f"{big}: over {logs.MAX_JSON_BYTES >> 20} MiB"):
        logs.read_json(big)
