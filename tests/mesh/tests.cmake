vst_test(tet_mesh_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/tet_mesh_test.cpp LIBS vst_mesh_core)
