vst_test(case_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/case_test.cpp LIBS vst_core)
vst_test(atomic_file_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/atomic_file_test.cpp LIBS vst_core)
vst_test(file_exists_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/file_exists_test.cpp LIBS vst_core)
vst_test(parallel_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/parallel_test.cpp LIBS vst_core OpenMP::OpenMP_CXX)
