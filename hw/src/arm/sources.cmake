# The arm: URDF (urdfdom) -> KDL chain, kinematics, IK, FCL collision, joint paths, the
# simulated arm and candidate views. Included by hw/CMakeLists.txt.
find_package(orocos_kdl REQUIRED)          # no imported target: orocos_kdl_LIBRARIES = orocos-kdl
find_package(urdfdom REQUIRED CONFIG)      # /usr/lib/<arch>/urdfdom/cmake: urdfdom::urdfdom_model
find_package(fcl 0.7 REQUIRED CONFIG)      # imported target fcl (pulls ccd, octomap)

target_sources(activemap_hw PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/urdf_chain_builder.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stl_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/arm_link_meshes.cpp
  ${CMAKE_CURRENT_LIST_DIR}/arm_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inverse_kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/arm_collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sim_arm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fk_prior.cpp
  ${CMAKE_CURRENT_LIST_DIR}/candidate_views.cpp
  ${CMAKE_CURRENT_LIST_DIR}/wrist_reach.cpp
  ${CMAKE_CURRENT_LIST_DIR}/desk_reach.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_arm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/map_collision_scene.cpp
)
# The public arm headers name KDL types (KDL::Chain), so KDL's include path is public.
target_include_directories(activemap_hw PUBLIC ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(activemap_hw
  PUBLIC ${orocos_kdl_LIBRARIES}
  PRIVATE urdfdom::urdfdom_model fcl)
