"""nbval in `make test`: a notebook whose input is absent is skipped with the reason and
the command that gets it (``lsa.study.reproduce.NEEDS``), as tests/data/test_paperdata.py does. Under
CI the input must be there, so nothing is skipped and a missing input fails."""

import os
from pathlib import Path

import pytest

from lsa.study.reproduce import NEEDS


def pytest_collection_modifyitems(config, items):
    if os.environ.get("CI"):
        return
    for item in items:
        need = NEEDS.get(Path(str(item.fspath)).name)
        if need is not None:
            what, find, command = need
            if find() is None:
                item.add_marker(pytest.mark.skip(reason=f"needs {what}: run `{command}`"))
