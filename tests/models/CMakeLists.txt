add_subdirectory(hand)
