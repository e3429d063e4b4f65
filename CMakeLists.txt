cmake_minimum_required(VERSION 3.25)
# FindHDF5 needs the C language enabled (DESIGN.md, Debian 12 quirks).
project(vst VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# What a user needs to run a case is the `vst` target alone (README command 1); the test suite
# and the validation library (vst validate / compare / openfoam) are built when asked for.
option(VST_TESTS "Build the test suite (unit, regression, validation tests; implies VST_VALIDATION)" OFF)
option(VST_VALIDATION "Build the validation library: vst validate, vst compare, vst openfoam" OFF)
if(VST_TESTS)
  set(VST_VALIDATION ON CACHE BOOL "Build the validation library: vst validate, vst compare, vst openfoam" FORCE)
endif()
option(VST_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VST_WERROR "Treat warnings as errors" OFF)
option(VST_FUZZ "Build the libFuzzer targets (clang; tests/fuzz, .ci/fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
# `cmake --install` / cpack install what was built (vst and its data) without first building
# every test program of a -DVST_TESTS=ON tree (CI packages the Release tree it tested).
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
# ccache, when present, unless the user chose a launcher (CI's clean clone gains nothing, a
# developer's rebuild after a branch switch does).
find_program(VST_CCACHE ccache)
if(VST_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${VST_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VST_CCACHE})
endif()
include(VstDependencies)

# Eigen parallelises its own products with OpenMP when _OPENMP is defined. In VST they run
# inside our parallel loops (nested teams, oversubscription), and a product split by thread
# count sums in an order that depends on it: results must not depend on the number of threads
# (DESIGN.md, "Scaling out"). Our loops parallelise over fixed chunks instead; Eigen stays
# serial in every translation unit.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

add_library(vst_warnings INTERFACE)
target_compile_options(vst_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(VST_WERROR)
  target_compile_options(vst_warnings INTERFACE -Werror)
endif()
if(VST_SANITIZE)
  # GCC's flow-sensitive middle-end warnings misfire on sanitizer-instrumented code (inlined
  # libstdc++ and CGAL: array-bounds, maybe-uninitialized, stringop-*, restrict); in this build
  # they stay warnings, every other warning is an error (VST_WERROR).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -Wno-error=array-bounds -Wno-error=maybe-uninitialized -Wno-error=stringop-overflow
                      -Wno-error=stringop-overread -Wno-error=restrict -Wno-error=free-nonheap-object)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VST_FUZZ needs clang (libFuzzer): configure with CC=clang CXX=clang++")
  endif()
  # Coverage instrumentation everywhere, libFuzzer's main only in the fuzz executables.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where tests find ../shared (real FDS output and assets), relative to the project root.
set(VST_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Shared data folder")

add_subdirectory(core)
add_subdirectory(mesh)
add_subdirectory(solver)
add_subdirectory(projection)
if(VST_VALIDATION)
  add_subdirectory(validation)
endif()
add_subdirectory(app)

if(VST_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installed layout: bin/vst, share/vst/ (shipped data, found by core/data_dir.h), share/doc/vst/.
install(DIRECTORY solver/optics/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vst)
install(FILES README.md docs/case-format.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
include(cmake/Packaging.cmake)
