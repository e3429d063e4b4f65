# solver/montecarlo: the unbiased path-tracing reference (furnaces, lights, statistics) and its
# projection front end (projection/reference_render). Box meshes from the structured test
# generator, so no TetGen is needed. The statistics test sets the OpenMP thread count itself.
if(TARGET vst_solver_montecarlo)
  set(VST_MC_TEST_SCENES ${CMAKE_CURRENT_LIST_DIR}/mc_scene.cpp ${PROJECT_SOURCE_DIR}/tests/solver/direct/scenes.cpp
                         ${PROJECT_SOURCE_DIR}/tests/mesh/field/structured_mesh.cpp)
  foreach(t furnace lights statistics)
    vst_test(montecarlo_${t}_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/${t}_test.cpp ${VST_MC_TEST_SCENES}
             LIBS vst_solver_montecarlo OpenMP::OpenMP_CXX LABELS unit)
  endforeach()
  vst_test(projection_reference_render_test SOURCES ${PROJECT_SOURCE_DIR}/tests/projection/reference_render_test.cpp
           ${PROJECT_SOURCE_DIR}/tests/projection/scene_fixture.cpp ${PROJECT_SOURCE_DIR}/tests/mesh/field/structured_mesh.cpp
           LIBS vst_projection vst_solver_montecarlo OpenMP::OpenMP_CXX LABELS unit)
endif()
