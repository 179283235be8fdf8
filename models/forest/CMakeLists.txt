# models/forest/: the decision-forest engine (engine/: interfaces, level-wise trainer, node and leaf
# tables, statistics) and the problems it is applied to, one sub-folder each (hand_parts/: the
# per-pixel hand-part classifier).
add_subdirectory(engine)
add_subdirectory(hand_parts)
