# mesh/geometry: exact boundary (CGAL), triangle-mesh import (OpenMesh), TetGen, patches.
vst_test(mesh_geometry_boundary_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/boundary_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_triangle_mesh_file_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/triangle_mesh_file_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_tetrahedralise_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/tetrahedralise_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_patches_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/patches_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_corridor_mesh_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/corridor_mesh_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_tetgen_failure_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/tetgen_failure_test.cpp LIBS vst_mesh_geometry LABELS regression)
vst_test(mesh_geometry_box_boundary_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/box_boundary_test.cpp LIBS vst_mesh_geometry LABELS unit)
vst_test(mesh_geometry_light_grading_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/light_grading_test.cpp LIBS vst_mesh_geometry LABELS unit)
