cmake_minimum_required(VERSION 3.25)
project(activemap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when installed: a rebuild of unchanged sources (another checkout below the same
# parent folder included: paths are hashed relative to it) comes from the cache.
find_program(ACTIVEMAP_CCACHE ccache)
if(ACTIVEMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  get_filename_component(ACTIVEMAP_CCACHE_BASE "${CMAKE_SOURCE_DIR}/.." ABSOLUTE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${ACTIVEMAP_CCACHE_BASE}
                                  CCACHE_SLOPPINESS=pch_defines,time_macros ${ACTIVEMAP_CCACHE})
endif()

option(ACTIVEMAP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(ACTIVEMAP_BUILD_TESTS "Build the test suite" ON)
option(ACTIVEMAP_BUILD_BENCH "Build the benchmarks" ON)
# libFuzzer build (`make fuzz`, clang only, its own build folder): the libraries with ASan,
# UBSan and fuzzer coverage, the fuzz targets of tests/fuzz, no test suite.
option(ACTIVEMAP_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(ACTIVEMAP_FUZZ)
  set(ACTIVEMAP_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(ACTIVEMAP_BUILD_BENCH OFF CACHE BOOL "" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warnings as errors for our own code (applied per target by activemap_target_defaults).
function(activemap_target_defaults target)
  if(ACTIVEMAP_FUZZ)
    # clang's warnings differ from the gcc build's (which keeps -Werror).
    target_compile_options(${target} PRIVATE -Wall -Wextra -g -fno-omit-frame-pointer
                                             -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined)
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    return()
  endif()
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  # GCC 12 at -O3 reports false -Wrestrict positives inside libstdc++ for
  # `"literal" + std::string` (GCC bug 105329); keep the warning on for other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(ACTIVEMAP_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    # Under ASan, Eigen switches to its handmade aligned allocator (Memory.h checks
    # __SANITIZE_ADDRESS__), while PCL, Ceres and OpenCV were built without ASan and use
    # plain malloc: an Eigen vector allocated inside libpcl and freed by a RANSAC
    # destructor inlined here would be freed with the wrong scheme. glibc's malloc on
    # x86-64 is 16-byte aligned, which is all Eigen asks for without AVX.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# The project's asset folder, compiled in as the default; ACTIVEMAP_ASSETS overrides at run time.
set(ACTIVEMAP_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets")
set(ACTIVEMAP_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(tinyobjloader REQUIRED)
find_package(Threads REQUIRED)

if(ACTIVEMAP_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(slam)
add_subdirectory(render)
add_subdirectory(physics)
add_subdirectory(hw)
add_subdirectory(pipeline)
add_subdirectory(app)
add_subdirectory(examples)

if(ACTIVEMAP_BUILD_TESTS)
  add_subdirectory(tests)
elseif(ACTIVEMAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
