handforge_test(hf_hand_tests
  SOURCES test_hand_rig.cpp test_hand_kinematics.cpp test_rig_formats.cpp
  LIBS hf_hand assimp::assimp)
