# physics: Bullet worlds built from the object map. May use slam/geometry and slam/map.
# Every src/*.cpp is part of the library (the AR world, the grasp world, ...).
#
# Debian's libbullet-dev ships two builds: BulletConfig.cmake (float, libLinearMath.so)
# and BulletConfig-float64.cmake (double, libLinearMath-float64.so). We use the double
# build; the headers must then be compiled with BT_USE_DOUBLE_PRECISION, or every
# btVector3 / btRigidBody has another layout than in the library and memory is silently
# corrupted. The definition is PUBLIC so that any code reaching Bullet through this target
# gets it too; tests/physics/world checks the layout against the library.
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
if(NOT BULLET_DEFINITIONS MATCHES "BT_USE_DOUBLE_PRECISION")
  message(FATAL_ERROR "Bullet: ${Bullet_CONFIG} is not the double-precision build")
endif()
find_path(ACTIVEMAP_BULLET_INCLUDE_DIR btBulletDynamicsCommon.h
          HINTS ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR} REQUIRED)
set(ACTIVEMAP_BULLET_LIBRARIES "")
foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
  find_library(ACTIVEMAP_BULLET_${lib} ${lib} HINTS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED)
  list(APPEND ACTIVEMAP_BULLET_LIBRARIES ${ACTIVEMAP_BULLET_${lib}})
endforeach()

file(GLOB ACTIVEMAP_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(activemap_physics STATIC ${ACTIVEMAP_PHYSICS_SOURCES})
target_include_directories(activemap_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(activemap_physics SYSTEM PUBLIC ${ACTIVEMAP_BULLET_INCLUDE_DIR})
target_compile_definitions(activemap_physics PUBLIC BT_USE_DOUBLE_PRECISION)
target_link_libraries(activemap_physics PUBLIC activemap_slam ${ACTIVEMAP_BULLET_LIBRARIES})
activemap_target_defaults(activemap_physics)
# A false positive inside Bullet's btBoxShape::getPlane, seen where we derive from it.
set_source_files_properties(src/padded_box_shape.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
