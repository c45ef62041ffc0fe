"""The C++ half of yade.libVersions in the documentation (``yade._libVersions.getAllVersionsCpp``)."""
from yade.libVersions import getAllVersionsCpp  # noqa: F401

__all__ = ['getAllVersionsCpp']
