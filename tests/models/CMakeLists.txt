add_subdirectory(hand)
add_subdirectory(forest)
