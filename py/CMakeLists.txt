# The Boost.Python binding (few translation units: the heavy templates live only here) and the Python package.
add_library(yadepy OBJECT pySerializable.cpp pyOmega.cpp pyPkg.cpp pyControllers.cpp minieigen.cpp PyRunner.cpp)
target_link_libraries(yadepy PUBLIC yadecore Boost::python${Python3_VERSION_MAJOR}${Python3_VERSION_MINOR} Python3::Python)

# the package is copied into the build tree (lib/yade/py/yade) at every build, so edits to .py files take effect
configure_file(yade/config.py.in ${CMAKE_CURRENT_BINARY_DIR}/config.py @ONLY)
file(GLOB_RECURSE YADE_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/yade/*.py ${CMAKE_CURRENT_SOURCE_DIR}/yade/*/data/*)
set(YADE_PY_STAMP ${CMAKE_CURRENT_BINARY_DIR}/pypackage.stamp)
add_custom_command(OUTPUT ${YADE_PY_STAMP}
	COMMAND ${CMAKE_COMMAND} -E remove_directory ${YADE_PY_DIR}/yade
	COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/yade ${YADE_PY_DIR}/yade
	COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_BINARY_DIR}/config.py ${YADE_PY_DIR}/yade/config.py
	COMMAND ${CMAKE_COMMAND} -E touch ${YADE_PY_STAMP}
	DEPENDS ${YADE_PY_FILES} ${CMAKE_CURRENT_BINARY_DIR}/config.py
	COMMENT "Copying the yade Python package")
add_custom_target(yade-pypackage ALL DEPENDS ${YADE_PY_STAMP})

install(DIRECTORY yade DESTINATION lib/yade/py PATTERN "*.in" EXCLUDE PATTERN "__pycache__" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/config.py DESTINATION lib/yade/py/yade)
