# yade-batch (parameter studies): a Python 3 script run by the interpreter yade embeds; the program itself lives in the
# yade package (py/yade/batchmain.py, tables.py, batchdb.py, batchweb.py), found relative to bin/ as lib/yade/py.
configure_file(yade-batch.in ${CMAKE_BINARY_DIR}/bin/yade-batch @ONLY
	FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
install(PROGRAMS ${CMAKE_BINARY_DIR}/bin/yade-batch DESTINATION bin)
