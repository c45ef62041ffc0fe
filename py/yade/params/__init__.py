"""Namespaces of saved variables: ``yade.params.<mark>`` is a module holding the variables saved with
``saveVars(mark, ...)`` and recreated by ``loadVars(mark)``; ``yade.params.table`` is made by
``readParamsFromTable`` (the parameters of the current table line, or their defaults).

Usage::

    from yade.params import table        # table.damping
    from yade.params.table import *       # damping
    from yade.params import *             # every loaded mark: table, geom, ...

The modules are created at run time (see ``yade.utils.loadVars``); this package itself holds nothing else.
The variables of the empty mark ``''`` are set on this package directly.
"""
