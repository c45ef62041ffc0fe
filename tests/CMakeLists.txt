find_package(GTest REQUIRED)
file(GLOB YADE_GTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(yade-unittests ${YADE_GTEST_SOURCES})
target_link_libraries(yade-unittests PRIVATE yadecore GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(yade-unittests DISCOVERY_TIMEOUT 60)
# the Python regression suite, through the executable as a user runs it
add_test(NAME yade--test COMMAND yade --test)
# installing gives a yade that runs from any directory, with the package beside it
add_test(NAME install-and-run
	COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
	        -DEXAMPLE=${CMAKE_SOURCE_DIR}/examples/hello-scene.py -P ${CMAKE_CURRENT_SOURCE_DIR}/install-and-run.cmake)
