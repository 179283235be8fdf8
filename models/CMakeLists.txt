# models/: one sub-folder per model family.
add_subdirectory(hand)
