"""Python-level additions to the classes of :mod:`yade.wrapper`."""
from . import wrapper  # noqa: F401
