find_package(GTest REQUIRED)
include(GoogleTest)

# activemap_add_test(NAME SOURCES a.cpp b.cpp LIBS lib...): one gtest binary, its tests
# registered with ctest. Tests run from the source root so that relative paths such as
# assets/ and ../shared/data/ resolve as they do for a user.
function(activemap_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    ACTIVEMAP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ACTIVEMAP_SHARED_DATA_DIR="${ACTIVEMAP_SHARED_DATA_DIR}"
    ACTIVEMAP_BINARY="$<TARGET_FILE:activemap>")
  activemap_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(slam)
add_subdirectory(render)
add_subdirectory(hw)
add_subdirectory(integration)
add_subdirectory(fuzz)
# Module test folders (tests/<room>/<module>/CMakeLists.txt), e.g. tests/hw/arm.
file(GLOB ACTIVEMAP_TEST_MODULES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*/CMakeLists.txt)
foreach(module ${ACTIVEMAP_TEST_MODULES})
  get_filename_component(dir ${module} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
if(ACTIVEMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
