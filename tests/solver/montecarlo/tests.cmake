# solver/montecarlo: the unbiased path-tracing reference (furnaces, lights, statistics) and its
# projection front end (projection/reference_render). Box meshes from the structured test
# generator, so no TetGen is needed. The statistics test sets the OpenMP thread count itself.
if(TARGET vst_solver_montecarlo)
  vst_test_library(vst_test_mc_scene SOURCES ${CMAKE_CURRENT_LIST_DIR}/mc_scene.cpp
                   LIBS vst_solver_montecarlo vst_test_direct_scenes)
  foreach(t furnace lights statistics)
    vst_test(montecarlo_${t}_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}_test.cpp
             LIBS vst_test_mc_scene vst_solver_montecarlo OpenMP::OpenMP_CXX LABELS unit)
  endforeach()
  vst_test(projection_reference_render_test SOURCES ${PROJECT_SOURCE_DIR}/tests/projection/reference_render_test.cpp
           LIBS vst_test_projection_scenes vst_projection vst_solver_montecarlo OpenMP::OpenMP_CXX LABELS unit)
endif()
