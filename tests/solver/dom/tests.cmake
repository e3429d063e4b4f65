# solver/dom: discrete ordinates on tetrahedra. Meshes come from the structured test generator
# (no TetGen). The validation cases against exact solutions are manifest rows (validation/).
vst_test_library(vst_test_dom_scenes SOURCES ${CMAKE_CURRENT_LIST_DIR}/dom_scenes.cpp LIBS vst_solver_dom vst_test_structured_mesh)
foreach(t angular_set phase_matrix sweep)
  vst_test(dom_${t}_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}_test.cpp
           LIBS vst_test_dom_scenes vst_solver_dom LABELS unit)
endforeach()
foreach(t dom_solver dom_stiff)
  vst_test(${t}_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}_test.cpp
           LIBS vst_test_dom_scenes vst_solver_dom OpenMP::OpenMP_CXX LABELS unit)
endforeach()
# Sweep throughput (cell-direction updates per second per core); not a ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(dom_sweep_benchmark ${CMAKE_CURRENT_LIST_DIR}/sweep_benchmark.cpp)
  target_link_libraries(dom_sweep_benchmark PRIVATE vst_test_dom_scenes vst_solver_dom benchmark::benchmark OpenMP::OpenMP_CXX vst_warnings)
  target_include_directories(dom_sweep_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
endif()
