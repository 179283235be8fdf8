# scripts/: the shell entry points are checked for syntax as part of the suite.
foreach(script setup test demo)
  add_test(NAME scripts.syntax.${script} COMMAND bash -n ${CMAKE_CURRENT_SOURCE_DIR}/${script})
endforeach()
