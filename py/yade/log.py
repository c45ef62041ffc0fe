"""The interface to yade's logging: per-class filter levels (see :mod:`yade._log`, where the functions live).

Example::

    import yade.log
    yade.log.setLevel('PeriTriaxController', yade.log.TRACE)

The constants ``TRACE`` (6), ``DEBUG`` (5), ``INFO`` (4), ``WARN`` (3), ``ERROR`` (2), ``FATAL`` (1) and
``NOFILTER`` (0) are the filter levels; ``Default`` (``yade -f N``, WARN unless given) applies to every logger that has
no level of its own. Python code of the package logs with ``yade.log.logger('file.py').warn(...)``; its
``warnings.warn`` messages go through the logger of the file that issued them.
"""
from yade._log import *  # noqa: F401,F403
from yade._log import __all__ as _all, logger, Logger, isEnabled  # noqa: F401

__all__ = list(_all) + ['logger', 'Logger', 'isEnabled']
