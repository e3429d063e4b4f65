# solver/zone: Hottel's zone method (exchange areas, smoothing, radiosity solve, energy balance).
# Meshes come from the structured test generator (no TetGen); the thread-count checks set the
# OpenMP thread count themselves.
vst_test_library(vst_test_zone_scene SOURCES ${CMAKE_CURRENT_LIST_DIR}/zone_scene.cpp LIBS vst_solver_zone vst_test_structured_mesh)
vst_test(zone_exchange_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/exchange_test.cpp
         LIBS vst_test_zone_scene vst_solver_zone OpenMP::OpenMP_CXX Eigen3::Eigen LABELS unit)
vst_test(zone_solver_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/zone_solver_test.cpp
         LIBS vst_test_zone_scene vst_solver_zone OpenMP::OpenMP_CXX Eigen3::Eigen LABELS unit)
