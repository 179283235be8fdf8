# The layering check (check_layering.cmake): on the source tree it must pass; on a fixture tree
# with two upward includes it must fail and name both.
add_test(NAME layering.source_tree
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
add_test(NAME layering.refuses_upward_includes
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/violation -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(layering.refuses_upward_includes PROPERTIES
  PASS_REGULAR_EXPRESSION "reads_a_model.hpp \\(core\\) includes models/fingertip/hand_model.hpp.*knows_the_hand.hpp \\(forest engine\\) includes models/forest/hand_parts/hand_part_forest.hpp.*2 include\\(s\\) from a lower layer")
