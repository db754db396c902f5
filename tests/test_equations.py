"""lsa.core.equations: the README's equation table is the one the docstrings give."""

import re
from pathlib import Path

from lsa.core import equations

README = Path(__file__).resolve().parents[1] / "README.md"


def test_every_equation_of_the_paper_has_a_home():
    numbers = {eq for eq, _, _ in equations.equation_table()}
    assert numbers == {1, 2, 4, 5, 7, 8, 9, 10, 11, 12, 13, 14}


def test_the_readme_table_is_generated_from_the_docstrings():
    block = re.search(r"<!-- equations:.*?-->\n(.*?)\n<!-- /equations -->", README.read_text(), re.S).group(1)
    assert block == equations.markdown()
