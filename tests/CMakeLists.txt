# Tests mirror the source folders: tests/<stage>/<module>_test.cpp. Each file is one
# executable; GoogleTest cases are discovered at test time so ctest lists every case.
# Labels: unit (default), regression, validation, slow. CI's default run excludes slow.
find_package(GTest REQUIRED)
include(GoogleTest)

# What the sanitizer tree builds (.ci/sanitize): the unit and regression test programs and the
# vst binary they run, nothing only the validation or slow tests need.
add_custom_target(vst_unit_regression_tests)
add_dependencies(vst_unit_regression_tests vst)

# vst_test(<name> SOURCES ... LIBS ... [LABELS ...])
function(vst_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main vst_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    VST_SHARED_DIR="${VST_SHARED_DIR}" VST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VST_BINARY="$<TARGET_FILE:vst>")
  if(T_LABELS MATCHES "unit|regression")
    add_dependencies(vst_unit_regression_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${T_LABELS}"
                       DISCOVERY_TIMEOUT 60)
endfunction()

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
