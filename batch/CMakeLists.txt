# yade-batch (parameter studies) comes with its own issue; nothing is built here yet.
