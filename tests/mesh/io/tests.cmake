# mesh/io: mesh.h5 + mesh.xdmf and the grid field file. The tests also use the HDF5 C API
# directly, to check what the XDMF points at and to craft damaged files.
# grid_file.cpp calls GridField::validate(), which lives in vst_mesh_field; until
# mesh/CMakeLists.txt links vst_mesh_io to vst_mesh_field, the grid test names it itself.
vst_test(mesh_file_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/mesh_file_test.cpp LIBS vst_mesh_io LABELS unit)
target_link_libraries(mesh_file_test PRIVATE hdf5::hdf5)
vst_test(grid_file_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/grid_file_test.cpp LIBS vst_mesh_io vst_mesh_field LABELS unit)
target_link_libraries(grid_file_test PRIVATE hdf5::hdf5)
vst_test(hdf5_util_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/hdf5_util_test.cpp LIBS vst_mesh_io LABELS unit)
target_link_libraries(hdf5_util_test PRIVATE hdf5::hdf5)
