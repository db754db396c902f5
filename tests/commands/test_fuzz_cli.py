"""Every command line, fed hostile input: deeply nested JSON, wrong shapes, wrong types.

Each case must end with exit status 2 and one ``error:`` line naming what is wrong, never a
traceback. The commands run in-process through ``lsa.cli.run`` (their ``main(argv)``, as
``python -m`` runs them), so the whole suite costs one import of each; a few cases also run
as real ``python -m`` processes to prove the entry points themselves. No case reaches the
network (``lsa.fetch`` reads ``file://`` URLs) or starts a server (``lsa.serve`` is refused
before it would start Voilà).
"""

from __future__ import annotations

import contextlib
import importlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from test_logs import _frames, _record

from lsa import cli
from lsa.data import export, logs, paperdata
from lsa.study.synthetic import MARKER_TEXT

ROOT = Path(__file__).resolve().parents[2]
DEEP = b"[" * 200000  # the case: json's recursive decoder gives up near depth 1000
SESSION = {"seed": 1, "per_condition": 1, "synthetic": False, "trials": 1}
COMMANDS = ("analysis", "collect", "replay", "fit", "fetch", "cohorts", "serve", "book", "reproduce", "notebooks",
            "precompile", "sweep", "docs", "validate", "__main__")  # __main__: `lsa COMMAND`

# Bad contents by kind: each replaces one file of an otherwise sound input.
JSON_BAD = {"deep": DEEP, "deep object": b'{"a":' * 100000, "a list": b"[]", "a number": b"7", "a string": b'"x"',
            "not UTF-8": b"\xff\xfe{}", "truncated": b'{"seed": 1, ', "NaN": b'{"seed": NaN}'}
RECORD_TYPES = {"trial as text": {"trial": "x"}, "λ as a list": {"lam": [1]}, "duration as an object": {"duration": {}},
                "rating as text": {"intuitiveness": "ten"}, "synthetic as a number": {"synthetic": 3}}
SESSION_TYPES = {"seed as text": {"seed": "x"}, "trials as null": {"trials": None}, "per_condition a list": {"per_condition": []}}
CR5_SHAPES = {"info a list": {"participant_info": [], "rounds": []},
              "rounds an object": {"participant_info": {"participant_id": "P01"}, "rounds": {}},
              "round a number": {"participant_info": {"participant_id": "P01"}, "rounds": [3]},
              "round_num text": {"participant_info": {"participant_id": "P01"}, "rounds": [{"round_num": "x"}]}}
PACKAGE_BAD = {"resources a number": {"resources": 3}, "resource a string": {"resources": ["x"]},
               "lsa_dataset a list": {"resources": [], "lsa_dataset": []},
               "name a number": {"resources": [], "lsa_dataset": {"name": 3, "study": "plane"}}}


def _kit_tree(root: Path) -> Path:
    """A sound one-participant plane log tree (the kit's writer on a hand-made trial)."""
    log = logs.TrialLogger(root, "plane", "P01")
    logs.write_session(log.folder, SESSION)
    log.write(_record(synthetic=False), _frames())
    log.close()
    (log.folder / logs.LOCK_FILE).unlink()
    return root


def _write(path: Path, data) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data if isinstance(data, bytes) else json.dumps(data).encode())
    return path


def _zip(path: Path, members: dict) -> Path:
    with zipfile.ZipFile(path, "w") as zf:
        for name, data in members.items():
            zf.writestr(name, data if isinstance(data, bytes) else json.dumps(data))
    return path


@pytest.fixture(scope="module")
def bad(tmp_path_factory):
    """name -> a path holding one kind of bad input, made once for every command."""
    base = tmp_path_factory.mktemp("fuzz-cli")
    sound = _kit_tree(base / "sound")
    made = {"a file": _write(base / "a-file", b"x"), "nowhere": base / "nowhere"}
    record = sound / "plane" / "P01" / "trial-001.json"
    good_record = json.loads(record.read_bytes())
    for what, data in [*JSON_BAD.items(), *((k, {**good_record, **v}) for k, v in RECORD_TYPES.items())]:
        tree = base / f"record {what}"
        shutil.copytree(sound, tree)
        _write(tree / record.relative_to(sound), data)
        made[f"kit record: {what}"] = tree
    for what, data in [*JSON_BAD.items(), *((k, {**SESSION, **v}) for k, v in SESSION_TYPES.items())]:
        tree = base / f"session {what}"
        shutil.copytree(sound, tree)
        _write(tree / "plane" / "P01" / logs.SESSION_FILE, data)
        made[f"kit session.json: {what}"] = tree
    for what, data in [*JSON_BAD.items(), *PACKAGE_BAD.items()]:
        tree = base / f"package {what}"
        shutil.copytree(sound, tree)
        _write(tree / "datapackage.json", data)
        made[f"kit datapackage.json: {what}"] = tree
    for what, data in [*JSON_BAD.items(), *CR5_SHAPES.items()]:
        made[f"cr5 log: {what}"] = _write(base / f"cr5 {what}" / "P01.json", data).parent
    export_members = {n: (sound / "plane" / "P01" / n.split("/")[-1]).read_bytes()
                      for n in ("plane/P01/session.json", "plane/P01/trial-001.json", "plane/P01/trial-001-frames.csv")}
    manifests = {**JSON_BAD, "files a list": {"format": export.FORMAT, "study": "plane", "participant": "P01", "files": [1]},
                 "participant a number": {"format": export.FORMAT, "study": "plane", "participant": 7, "files": {}},
                 "study a list": {"format": export.FORMAT, "study": ["plane"], "participant": "P01", "files": {}}}
    for what, data in manifests.items():
        made[f"export manifest: {what}"] = _zip(base / f"manifest {what}.zip", {export.MANIFEST: data, **export_members})
    made["export: not a zip"] = _write(base / "garbage.zip", b"PK\x03\x04 not really")
    first = next(iter(paperdata.manifest()))  # lsa.fetch downloads this one first
    for what, data in JSON_BAD.items():
        made[f"download: {what}"] = _write(base / f"download {what}" / first, data).parent
    for what, data in [*JSON_BAD.items(), ("cells a number", {"cells": 3, "nbformat": 4, "nbformat_minor": 5, "metadata": {}})]:
        made[f"notebook: {what}"] = _write(base / f"notebook {what}" / "x.ipynb", data).parent
    synthetic = base / "synthetic"  # a simulated participant to resume, whose session.json is deep
    _write(synthetic / "plane" / "S01" / logs.SYNTHETIC_MARKER, MARKER_TEXT.encode())
    _write(synthetic / "plane" / "S01" / logs.SESSION_FILE, DEEP)
    made["synthetic cohort: deep session.json"] = synthetic
    made["base"] = base
    return made


def cases():
    """(command, argv with {name} placeholders for ``bad`` paths, what is bad)."""
    for kind in ("kit record", "kit session.json", "kit datapackage.json"):
        names = [*JSON_BAD, *{"kit record": RECORD_TYPES, "kit session.json": SESSION_TYPES,
                              "kit datapackage.json": PACKAGE_BAD}[kind]]
        for what in names:
            src = f"{{{kind}: {what}}}"
            yield "analysis", ["plane", "--data", src, "--out", "{base}/o.csv"], f"{kind}: {what}"
            if kind != "kit datapackage.json":
                yield "collect", [src, "--study", "plane", "--out", "{base}/ds-new"], f"{kind}: {what}"
    for what in PACKAGE_BAD:  # a dataset to add to whose descriptor is bad
        yield "collect", ["{sound}", "--study", "plane", "--out", f"{{kit datapackage.json: {what}}}"], f"dataset: {what}"
    for what in [*JSON_BAD, "files a list", "participant a number", "study a list"]:
        yield "collect", [f"{{export manifest: {what}}}", "--study", "plane", "--out", "{base}/ds-new"], f"manifest: {what}"
    yield "collect", ["{export: not a zip}", "--study", "plane", "--out", "{base}/ds-new"], "not a zip"
    yield "collect", ["{a file}", "--study", "plane", "--out", "{base}/ds-new"], "a file as a source"
    yield "collect", ["{sound}", "--study", "plane", "--out", "{a file}"], "a file as the dataset"
    for what in [*JSON_BAD, *CR5_SHAPES]:
        src = f"{{cr5 log: {what}}}"
        yield "analysis", ["cr5", "--data", src, "--out", "{base}/o.csv"], f"cr5: {what}"
        yield "replay", ["cr5", "--data", src, "--out", "{base}/o.csv"], f"cr5: {what}"
        yield "fit", ["cr5", "--data", src, "--out", "{base}/o.csv"], f"cr5: {what}"
    for what in JSON_BAD:
        yield "fetch", ["--dest", "{base}/fetched", "--base-url", f"file://{{download: {what}}}"], f"download: {what}"
    yield "fetch", ["--dest", "{a file}"], "a file as the destination"
    for what in [*JSON_BAD, "cells a number"]:
        yield "book", ["--notebooks", f"{{notebook: {what}}}", "--out", "{base}/book"], f"notebook: {what}"
        yield "notebooks", ["check", f"{{notebook: {what}}}/x.ipynb"], f"notebook: {what}"
    yield "cohorts", ["plane", "--root", "{synthetic cohort: deep session.json}", "--participants", "1"], "deep session"
    # wrong types and values on the command line itself
    for command, argv in [("analysis", ["plane"]), ("analysis", ["x", "--data", "d", "--out", "o"]),
                          ("analysis", ["plane", "--data", "{nowhere}", "--out", "o"]),
                          ("analysis", ["plane", "--data", "{sound}", "--out", "o", "--include", "{nowhere}"]),
                          ("collect", ["{sound}", "--study", "arm", "--out", "o"]),
                          ("replay", ["cr5", "--data", "{sound}", "--out", "o", "--preset", "nope"]),
                          ("fit", ["cr5", "--data", "{sound}", "--out", "o", "--presets", ",,"]),
                          ("fit", ["cr5", "--data", "{sound}", "--out", "o", "--presets", "nope"]),
                          ("cohorts", ["plane", "--participants", "x"]), ("cohorts", ["plane", "--seed", "1.5"]),
                          ("cohorts", ["zzz"]), ("cohorts", ["plane", "--root", "{base}/humans"]),
                          ("serve", ["--port", "x"]), ("serve", ["--port", "70000"]), ("serve", ["--port", "0"]),
                          ("serve", ["--root", "{a file}"]), ("serve", ["--study", "arm"]),
                          ("serve", ["--protocol", "long"]), ("book", ["--notebooks", "{nowhere}"]),
                          ("reproduce", ["--fast"]), ("reproduce", ["notebooks"]), ("precompile", ["--all"]),
                          ("notebooks", ["zap"]), ("notebooks", ["check", "{nowhere}/x.ipynb"]),
                          ("fetch", ["--dest", "{base}/f", "--base-url", "not a url"]),
                          ("sweep", ["--grid", "lam", "--out", "o"]), ("sweep", ["--grid", "nope=1", "--out", "o"]),
                          ("sweep", ["--grid", "lam=0", "--seeds", "x", "--out", "o"]),
                          ("docs", ["--readme", "{nowhere}"]), ("docs", ["--readme", "{a file}"]),
                          ("validate", ["--out", "o", "--seed", "-1"]), ("validate", ["--out", "o", "--data", "{nowhere}"]),
                          ("validate", ["--out", "o", "--data", "{sound}"]),
                          ("__main__", ["no-such-command"]), ("__main__", ["data", "zzz"])]:
        yield command, argv, f"argument {' '.join(argv)}"


CASES = list(cases())


def _argv(argv, bad):
    paths = {**bad, "sound": bad["base"] / "sound"}
    return [re.sub(r"\{([^{}]+)\}", lambda m: str(paths[m.group(1)]), a) for a in argv]


def run_in_process(command: str, argv: list[str]) -> tuple[int, str]:
    """``python -m lsa.<command> argv`` in this process (as its ``__main__`` block runs it):
    exit status and stderr."""
    main = importlib.import_module(f"lsa.{command}").main
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        try:
            status = main(argv) if command == "precompile" else cli.run(main, argv)
        except SystemExit as stop:  # argparse, as the real entry point would exit
            status = stop.code
    return status, err.getvalue()


def one_line(status, err) -> bool:
    """Exit status 2 and one line of message; cohorts' progress bars (``\\r``-redrawn) are not messages."""
    lines = [x for x in re.split(r"[\r\n]+", err.replace("error: ", "\nerror: ")) if x.strip() and "%|" not in x]
    return status == cli.BAD_INPUT and "Traceback" not in err and len(lines) == 1


@pytest.mark.parametrize("command, argv, what", CASES, ids=[f"{c}-{w}" for c, _, w in CASES])
def test_bad_input_is_one_line_and_exit_status_2(bad, command, argv, what):
    status, err = run_in_process(command, _argv(argv, bad))
    assert one_line(status, err), (status, err[-2000:])


def test_the_fuzz_feeds_every_command_line_entry_point():
    """Every module with a ``python -m`` entry point is in COMMANDS, and each gets cases."""
    entry = {p.stem for p in (ROOT / "lsa").glob("*.py")
             if 'if __name__ == "__main__":' in p.read_text() or "alias(__name__, __spec__)" in p.read_text()}
    assert entry == set(COMMANDS)
    assert {c for c, _, _ in CASES} == set(COMMANDS)


def test_the_real_entry_points_print_one_line(bad):
    """A few cases as real processes (``sys.exit(cli.run(main))``), run side by side."""
    picked = [("collect", "kit record: deep"), ("replay", "cr5: deep")]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    procs = []
    for command, what in picked:
        argv = next(a for c, a, w in CASES if c == command and w.startswith(what))
        procs.append(subprocess.Popen([sys.executable, "-m", f"lsa.{command}", *_argv(argv, bad)], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True))
    for (command, what), proc in zip(picked, procs, strict=True):
        _, err = proc.communicate(timeout=300)
        assert one_line(proc.returncode, err), (command, what, proc.returncode, err[-2000:])
