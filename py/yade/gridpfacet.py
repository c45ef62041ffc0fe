"""yade.gridpfacet (documentation §2.4): needs grids (GridNode, GridConnection, PFacet), which this version does not have yet (doc/decisions.md)."""
raise ImportError('yade.gridpfacet needs grids (GridNode, GridConnection, PFacet), which are not available in this version yet.')
