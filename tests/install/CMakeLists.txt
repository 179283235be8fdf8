# tests/install/: the installed package works for a project outside this tree (issue 22).
add_test(NAME install.consumer_builds
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_builds.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(install.consumer_builds PROPERTIES TIMEOUT 600)
