# Tests mirror the source folders: tests/<stage>/<module>_test.cpp. Each file is one
# executable; GoogleTest cases are discovered at test time so ctest lists every case.
# Labels: unit (default), regression, validation, slow. CI's default run excludes slow.
find_package(GTest REQUIRED)
include(GoogleTest)

# CI runs every test once (cmake/test-all.sh): the unit and regression tests in the sanitizer
# tree (.ci/sanitize: -O1 with ASan + UBSan), the validation tests in the Release tree.
# Each tree builds only its own programs and the vst binary they run:
#   vst_unit_regression_tests   unit + regression programs (sanitizer tree)
#   vst_validation_tests        validation programs that are not slow (Release tree)
# `cmake --build build` (all) still builds every test program for a local `ctest`.
add_custom_target(vst_unit_regression_tests)
add_dependencies(vst_unit_regression_tests vst)
add_custom_target(vst_validation_tests)
add_dependencies(vst_validation_tests vst)

# CI runs a test only through one of these labels: a test with none of them would run nowhere.
function(vst_check_test_labels name labels)
  if(NOT labels MATCHES "unit|regression|validation|slow")
    message(FATAL_ERROR "test ${name}: labels '${labels}' include none of unit, regression, validation, slow")
  endif()
endfunction()

# vst_test(<name> SOURCES ... LIBS ... [LABELS ...])
function(vst_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  vst_check_test_labels(${name} "${T_LABELS}")
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main vst_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VST_SHARED_DIR="${VST_SHARED_DIR}" VST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VST_BINARY="$<TARGET_FILE:vst>")
  if(VST_SANITIZE)
    # The sanitizer tree (.ci/sanitize) builds every unit and regression test: a test's own
    # code (assertions, fixtures) unoptimised compiles in 0.6x the time of -O1 (measured
    # 6.4 -> 4.1 s and 7.1 -> 3.7 s under ASan + UBSan), while the code it tests keeps -O1.
    target_compile_options(${name} PRIVATE -O0)
  endif()
  if(T_LABELS MATCHES "unit|regression")
    add_dependencies(vst_unit_regression_tests ${name})
  elseif(T_LABELS MATCHES "validation" AND NOT T_LABELS MATCHES "slow")
    add_dependencies(vst_validation_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${T_LABELS}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

# vst_test_library(<name> SOURCES ... LIBS ...): a test-only helper (scene builders, fixtures)
# compiled once and linked into every test program that uses it, instead of once per program.
function(vst_test_library name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${name} STATIC ${T_SOURCES})
  target_link_libraries(${name} PUBLIC ${T_LIBS} PRIVATE vst_warnings)
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()
# The structured test mesher (no TetGen) and the scenes several folders share.
vst_test_library(vst_test_structured_mesh SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mesh/field/structured_mesh.cpp LIBS vst_mesh_core)
vst_test_library(vst_test_direct_scenes SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/solver/direct/scenes.cpp
                 LIBS vst_solver_direct vst_test_structured_mesh)
vst_test_library(vst_test_projection_scenes SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/projection/scene_fixture.cpp
                 LIBS vst_projection vst_test_structured_mesh)

file(GLOB_RECURSE VST_TEST_CMAKE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests.cmake)
foreach(f ${VST_TEST_CMAKE_FILES})
  foreach(m ${VST_SKIP_METHODS})
    if(f MATCHES "/tests/solver/${m}/")
      set(f "")
    endif()
  endforeach()
  if(f)
    include(${f})
  endif()
endforeach()

# The include layering (DESIGN.md): core <- mesh <- solver <- projection <- app.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/.ci/layering)
set_tests_properties(layering PROPERTIES LABELS unit)

# The tests added directly (add_test, not vst_test) are checked the same way.
get_property(vst_direct_tests DIRECTORY PROPERTY TESTS)
foreach(t ${vst_direct_tests})
  get_test_property(${t} LABELS t_labels)
  vst_check_test_labels(${t} "${t_labels}")
endforeach()
