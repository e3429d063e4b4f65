# mesh/field: the tet walker. Meshes come from a test-only structured generator (a box minus
# boxes, Kuhn-split cells), so these tests need no TetGen.
vst_test(tet_walker_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/tet_walker_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/tet_walker_degenerate_test.cpp
          ${CMAKE_CURRENT_LIST_DIR}/walk_checks.cpp
  LIBS vst_test_structured_mesh vst_mesh_field LABELS unit)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(mesh_walk_benchmark ${CMAKE_CURRENT_LIST_DIR}/walk_benchmark.cpp)
  target_link_libraries(mesh_walk_benchmark PRIVATE vst_test_structured_mesh vst_mesh_field benchmark::benchmark vst_warnings)
  target_include_directories(mesh_walk_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
endif()
