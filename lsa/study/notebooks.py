"""Keep the committed notebooks valid and clean and their key-number checks real (``lsa notebooks``);
the notebooks' table display (``wrapped_table``).

A committed notebook stores no outputs, execution counts or widget state,
except the outputs of cells marked ``# NBVAL_CHECK_OUTPUT``: those are what
nbval (``make test``, ``--nbval-lax``) compares a fresh run against, so they
must be present. ``lsa notebooks refresh`` re-executes the notebooks
in fast mode (as ``make test`` does) and stores exactly those outputs.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import tempfile
from pathlib import Path

import nbformat

from lsa.data.logs import LogError, read_json

CHECK = "# NBVAL_CHECK_OUTPUT"
NOTEBOOKS = Path(__file__).resolve().parents[2] / "notebooks"


def wrapped_table(rows, columns=None):
    """``rows`` (dicts) as a notebook table whose long strings wrap, where pandas would cut them
    at 50 characters with "…": left-aligned, without row numbers. Its element ids come from its
    content, so a rerun writes the same bytes (pandas' Styler would pick a random id)."""
    import pandas as pd

    frame = pd.DataFrame(rows)
    frame = frame[columns] if columns is not None else frame
    uid = hashlib.sha256(frame.to_csv().encode()).hexdigest()[:10]
    shown = lambda v: format(v, "g") if isinstance(v, float) else str(v)  # noqa: E731 (1/30 as 0.0333333)
    return (frame.style.hide(axis="index").set_uuid(uid).format(shown, escape="html")
            .set_properties(**{"text-align": "left", "white-space": "normal"})
            .set_table_styles([{"selector": "th", "props": "text-align: left"}]))


def read_notebook(path):
    """A notebook file as nbformat 4 (not yet validated), or LogError naming it: its JSON
    bounded in size and depth as the kit's logs are, then a shape nbformat can load at all."""
    value = read_json(path)
    try:
        if not isinstance(value, dict):
            raise TypeError(f"a JSON {type(value).__name__}, not an object")
        return nbformat.reads(json.dumps(value), as_version=4, capture_validation_error={})
    except (ValueError, KeyError, TypeError, AttributeError, IndexError, nbformat.ValidationError) as exc:
        why = (str(exc).strip().splitlines() or [""])[0]  # nbformat's messages run to many lines
        raise LogError(f"{path}: not a notebook nbformat can read ({type(exc).__name__}: {why})") from None


def is_check_cell(cell) -> bool:
    return cell.cell_type == "code" and cell.source.lstrip().startswith(CHECK)


def strip(nb, keep_checks: bool = True):
    """Remove outputs (but those of check cells), counts and widget state, in place."""
    nb.metadata.pop("widgets", None)
    code_cells = [c for c in nb.cells if c.cell_type == "code"]
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    for number, cell in enumerate(code_cells, start=1):
        kept = keep_checks and is_check_cell(cell)
        # nbval refuses stored outputs without a count: check cells keep their position as one.
        cell.execution_count = number if kept else None
        if not kept:
            cell.outputs = []
        cell.outputs = merge_streams(cell.outputs)
        for out in cell.outputs:
            if out.get("output_type") == "execute_result":  # nbformat requires its count: the cell's
                out["execution_count"] = cell.execution_count
            if isinstance(out.get("metadata"), dict):
                out["metadata"].clear()
    return nb


def merge_streams(outputs: list) -> list:
    """Join consecutive stdout (or stderr) chunks: how a kernel splits a stream varies run to run."""
    merged = []
    for out in outputs:
        if (out.get("output_type") == "stream" and merged and merged[-1].get("output_type") == "stream"
                and merged[-1].get("name") == out.get("name")):
            merged[-1]["text"] = merged[-1]["text"] + out["text"]
        else:
            merged.append(out)
    return merged


def invalid(nb) -> list[str]:
    """Why ``nb`` fails nbformat's schema (empty list when it passes): JupyterLab, nbconvert
    and the book refuse such a notebook."""
    try:
        nbformat.validate(nb)
    except nbformat.ValidationError as err:
        return [err.message]
    return []


def problems(path) -> list[str]:
    """Why a committed notebook is not clean (empty list when it is)."""
    nb = read_notebook(path)
    found = [f"not a valid notebook: {why}" for why in invalid(nb)]
    if "widgets" in nb.metadata:
        found.append("stores widget state")
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if cell.execution_count is not None and not is_check_cell(cell):
            found.append(f"cell {i} has an execution count")
        if is_check_cell(cell) and not cell.outputs:
            found.append(f"cell {i} is a key-number check with no stored output (run `make notebooks`)")
        if cell.outputs and not is_check_cell(cell):
            found.append(f"cell {i} stores outputs")
    return found


@contextlib.contextmanager
def local_kernel():
    """A kernel manager over Unix sockets for executing a notebook here. Over TCP, ipykernel
    warns "Kernel is running over TCP without encryption" for every notebook, which reads
    like an error although the kernel only listens on this machine."""
    from jupyter_client.manager import KernelManager

    with tempfile.TemporaryDirectory(prefix="lsa-kernel-") as sockets:
        km = KernelManager(kernel_name="python3", transport="ipc", ip=str(Path(sockets) / "kernel"))
        try:
            yield km
        finally:  # nbclient shuts down only the kernels it created itself
            if km.has_kernel:
                km.shutdown_kernel(now=True)


def execute(nb, folder):
    """Run ``nb`` (in place) from ``folder`` as ``make test`` does: fast, headless, its outputs to a
    temporary folder. The settings go to the kernel only, not to this process's environment."""
    from nbclient import NotebookClient

    with tempfile.TemporaryDirectory() as out, local_kernel() as km:
        env = {**os.environ, "LSA_FAST": "1", "LSA_HEADLESS": "1", "LSA_OUT": out}
        NotebookClient(nb, km=km, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(folder)}}).execute(env=env)
    return nb


def refresh(paths) -> None:
    from nbclient.exceptions import CellExecutionError

    for path in paths:
        try:
            nb = execute(nbformat.read(path, as_version=4), Path(path).parent)
        except CellExecutionError as err:  # one line for the command, not the cell's whole traceback
            raise ValueError(f"{path}: a cell failed, nothing was written: {err.ename}: {err.evalue}") from None
        why = invalid(strip(nb))
        if why:  # never commit a notebook that nbformat, JupyterLab and the book reject
            raise ValueError(f"{path}: the refreshed notebook is not valid: {why[0]}")
        nbformat.write(nb, path)
        print(f"refreshed {path}")
