# The minimal check (the documentation's checkTestDummy.py): a check is a regular script that raises
# YadeCheckError when a result is wrong. This one checks nothing but that it runs with checksPath defined.
import os
if not os.path.isdir(checksPath):
    raise YadeCheckError('checksPath is not a folder: %r' % checksPath)
