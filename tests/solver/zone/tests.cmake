# solver/zone: Hottel's zone method (exchange areas, smoothing, radiosity solve, energy balance).
# Meshes come from the structured test generator (no TetGen); the thread-count checks set the
# OpenMP thread count themselves.
set(VST_ZONE_TEST_SCENE ${CMAKE_CURRENT_LIST_DIR}/zone_scene.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/field/structured_mesh.cpp)
vst_test(zone_exchange_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/exchange_test.cpp ${VST_ZONE_TEST_SCENE}
         LIBS vst_solver_zone OpenMP::OpenMP_CXX Eigen3::Eigen LABELS unit)
vst_test(zone_solver_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/zone_solver_test.cpp ${VST_ZONE_TEST_SCENE}
         LIBS vst_solver_zone OpenMP::OpenMP_CXX Eigen3::Eigen LABELS unit)
