add_subdirectory(hand)
add_subdirectory(forest)
add_subdirectory(fingertip)
add_subdirectory(runtime)
