# Fuzz targets (docs/reliability.md): one per parser of user files. Each defines
# LLVMFuzzerTestOneInput calling the real parser.
#  - normal build: each target is linked with corpus_driver.cpp and the project's libraries
#    into fuzz_<name>_corpus; ctest runs it once over tests/fuzz/corpus/<name>/ (the
#    regression test);
#  - ACTIVEMAP_FUZZ=ON (clang, `make fuzz`): each target is linked with libFuzzer into
#    fuzz_<name> from the parser's own sources (listed below), compiled with ASan, UBSan and
#    coverage instrumentation. Only those sources are compiled (about 30 files, not the
#    whole tree: the machine has 2 cores), so the libFuzzer build stays a few minutes.
set(S ${CMAKE_SOURCE_DIR})
if(ACTIVEMAP_FUZZ)  # imported targets of the libraries' folders are not visible here
  find_package(TinyGLTF REQUIRED)
  find_package(orocos_kdl REQUIRED)
  find_package(urdfdom REQUIRED CONFIG)
endif()
set(ACTIVEMAP_FUZZ_IO_SOURCES ${S}/slam/src/io/regular_file.cpp ${S}/slam/src/io/image_header.cpp)

# name | library (normal build) | parser sources (fuzz build) | third-party libraries (fuzz build)
set(fuzz_map_json_LIB activemap_slam)
set(fuzz_map_json_SRC ${S}/slam/src/map/map_json.cpp ${S}/slam/src/map/object_map.cpp ${S}/slam/src/geometry/pose.cpp
    ${S}/slam/src/io/atomic_file.cpp)
set(fuzz_map_json_DEPS nlohmann_json::nlohmann_json)

set(fuzz_shape_table_LIB activemap_slam)
set(fuzz_shape_table_SRC ${S}/slam/src/objects/shape_table.cpp)
set(fuzz_shape_table_DEPS yaml-cpp)

set(fuzz_detections_LIB activemap_hw)
set(fuzz_detections_SRC ${S}/hw/src/replay/detection_file.cpp)
set(fuzz_detections_DEPS)

set(fuzz_pcd_LIB activemap_hw)
set(fuzz_pcd_SRC ${S}/hw/src/replay/labelled_pcd_reader.cpp)
set(fuzz_pcd_DEPS)

set(fuzz_image_LIB activemap_hw)
set(fuzz_image_SRC ${S}/hw/src/replay/image_file.cpp)
set(fuzz_image_DEPS opencv_imgcodecs)

set(fuzz_tum_lists_LIB activemap_hw)
set(fuzz_tum_lists_SRC ${S}/hw/src/replay/tum_folder_reader.cpp ${S}/hw/src/replay/timestamp_association.cpp
    ${S}/hw/src/replay/image_file.cpp)
set(fuzz_tum_lists_DEPS yaml-cpp opencv_imgcodecs)

set(fuzz_gltf_LIB activemap_render)
set(fuzz_gltf_SRC ${S}/render/src/gltf_loader.cpp ${S}/render/src/mesh_data.cpp ${S}/slam/src/geometry/solid_mesh.cpp
    ${S}/slam/src/geometry/pose.cpp)
set(fuzz_gltf_DEPS TinyGLTF::TinyGLTF opencv_imgproc opencv_imgcodecs)

set(fuzz_urdf_LIB activemap_hw)
set(fuzz_urdf_SRC ${S}/hw/src/arm/urdf_chain_builder.cpp ${S}/hw/src/arm/stl_mesh.cpp ${S}/hw/src/asset_paths.cpp)
set(fuzz_urdf_DEPS urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES})

set(fuzz_scene_yaml_LIB activemap_hw)
set(fuzz_scene_yaml_SRC ${S}/hw/src/sim/scene_loader.cpp ${S}/hw/src/sim/yaml_field_reader.cpp
    ${S}/hw/src/sim/obj_mesh_loader.cpp ${S}/hw/src/sim/scene.cpp ${S}/hw/src/asset_paths.cpp
    ${S}/slam/src/geometry/footprint.cpp ${S}/slam/src/geometry/pose.cpp ${S}/render/src/mesh_data.cpp
    ${S}/slam/src/geometry/solid_mesh.cpp)
set(fuzz_scene_yaml_DEPS yaml-cpp tinyobjloader::tinyobjloader)

set(fuzz_bag_LIB activemap_hw)
set(fuzz_bag_SRC ${S}/hw/src/replay/rosbag_frame_source.cpp ${S}/hw/src/replay/rosbag_record_check.cpp ${S}/hw/src/replay/ros_image_messages.cpp
    ${S}/hw/src/replay/timestamp_association.cpp)
set(fuzz_bag_DEPS activemap_rosbag_storage opencv_imgproc)

set(ACTIVEMAP_FUZZ_NAMES map_json shape_table detections pcd image tum_lists gltf urdf scene_yaml bag)

if(ACTIVEMAP_FUZZ)
  add_library(activemap_fuzz_io OBJECT ${ACTIVEMAP_FUZZ_IO_SOURCES})
  target_include_directories(activemap_fuzz_io PRIVATE ${S}/slam/include)
  activemap_target_defaults(activemap_fuzz_io)
endif()

set(ACTIVEMAP_FUZZ_ALL)
foreach(name ${ACTIVEMAP_FUZZ_NAMES})
  if(ACTIVEMAP_FUZZ)
    set(exe fuzz_${name})
    add_executable(${exe} fuzz_${name}.cpp ${fuzz_${name}_SRC} $<TARGET_OBJECTS:activemap_fuzz_io>)
    target_include_directories(${exe} PRIVATE ${S}/slam/include ${S}/render/include ${S}/hw/include
                                              ${S}/physics/include ${orocos_kdl_INCLUDE_DIRS})
    target_compile_definitions(${exe} PRIVATE ACTIVEMAP_ASSET_DIR="${ACTIVEMAP_ASSET_DIR}"
                                              ACTIVEMAP_SHARED_DATA_DIR="${ACTIVEMAP_SHARED_DATA_DIR}")
    target_link_libraries(${exe} PRIVATE Eigen3::Eigen opencv_core ${fuzz_${name}_DEPS})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(exe fuzz_${name}_corpus)
    add_executable(${exe} fuzz_${name}.cpp corpus_driver.cpp)
    target_link_libraries(${exe} PRIVATE ${fuzz_${name}_LIB})
    add_test(NAME fuzz_corpus_${name}
             COMMAND ${exe} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
             WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(fuzz_corpus_${name} PROPERTIES TIMEOUT 300 LABELS fuzz)
  endif()
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  activemap_target_defaults(${exe})
  list(APPEND ACTIVEMAP_FUZZ_ALL ${exe})
endforeach()
add_custom_target(fuzz_all DEPENDS ${ACTIVEMAP_FUZZ_ALL})
