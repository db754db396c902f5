"""What every layer above the core shares: the trial-log schema, where files go, the protocols."""

from importlib.metadata import version

__version__ = version("lsa")  # logged with every trial as its source
