"""yade.mpy (documentation §2.4): needs MPI (parallel runs over several processes), which this version does not have yet (doc/decisions.md)."""
raise ImportError('yade.mpy needs MPI (parallel runs over several processes), which is not available in this version yet.')
