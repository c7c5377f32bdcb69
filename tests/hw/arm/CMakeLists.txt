# The arm: URDF chain, FK, IK, collision, joint paths, SimArm, candidate views, desk reach.
# KDL, urdfdom and FCL run for real; the MICO URDF and meshes come from assets/robot.
activemap_add_test(arm_tests
  SOURCES
    test_urdf_chain.cpp
    test_forward_kinematics.cpp
    test_inverse_kinematics.cpp
    test_arm_collision.cpp
    test_joint_path.cpp
    test_sim_arm.cpp
    test_candidate_views.cpp
    test_wrist_reach.cpp
    test_arm_link_meshes.cpp
  LIBS activemap_hw)
