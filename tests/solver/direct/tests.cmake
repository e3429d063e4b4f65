# solver/direct: direct light (shadow rays, point/area sources, single scattering, patch and tet
# sources). Meshes come from the structured test generator, so no TetGen is needed.
vst_test(direct_sampling_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/sampling_test.cpp LIBS vst_solver_direct LABELS unit)
foreach(t medium_optics transmittance direct_light in_scatter scatter_path solution view_direct far_scatter intensity_table)
  vst_test(direct_${t}_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}_test.cpp
           LIBS vst_test_direct_scenes vst_solver_direct LABELS unit)
endforeach()
# The determinism check sets the OpenMP thread count itself.
vst_test(direct_emitter_cells_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/emitter_cells_test.cpp
         LIBS vst_test_direct_scenes vst_solver_direct OpenMP::OpenMP_CXX LABELS unit)
vst_test(direct_tet_source_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/tet_source_test.cpp
         LIBS vst_test_direct_scenes vst_solver_direct OpenMP::OpenMP_CXX LABELS unit)
vst_test(direct_grading_lights_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/grading_lights_test.cpp LIBS vst_solver_direct LABELS unit)
