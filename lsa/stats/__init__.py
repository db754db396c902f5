"""The paper's statistics and figures, the authors' published data, and what the paper reports."""
