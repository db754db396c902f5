"""The old name of ``lsa.study.teach`` (the notebooks' exercises), for copies of the notebooks that import it."""

import sys

from lsa.study import teach as _teach

sys.modules[__name__] = _teach  # `from lsa import teach` gives the one module, not a copy of its names
