"""yade.polyhedra_utils (documentation §2.4): needs polyhedra (Polyhedra, its functors and laws), which this version does not have yet (doc/decisions.md)."""
raise ImportError('yade.polyhedra_utils needs polyhedra (Polyhedra, its functors and laws), which are not available in this version yet.')
