vst_test(cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cli_test.cpp LIBS vst_solver_frame vst_mesh_io LABELS regression)
add_dependencies(cli_test vst)
# The validation manifest's comparisons, run through the CLI as a user would.
add_test(NAME validate_manifest COMMAND vst validate)
set_tests_properties(validate_manifest PROPERTIES LABELS validation TIMEOUT 1800)  # ~5 min alone on 2 cores
# SIGKILL at many moments of a run: outputs complete or absent (issue 9); a killed solve resumes (issue 19).
vst_test(kill_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/kill_test.cpp LIBS vst_solver_frame vst_mesh_io PkgConfig::OIIO
         LABELS regression)
add_dependencies(kill_test vst)
# Identical results for 1 and 2 threads and across runs: mesh, solve, project (issue 9).
vst_test(determinism_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/determinism_test.cpp
         LIBS vst_solver_frame vst_mesh_io PkgConfig::OIIO LABELS regression)
add_dependencies(determinism_test vst)
vst_test(resource_check_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/resource_check_test.cpp
         ${PROJECT_SOURCE_DIR}/app/resource_check.cpp LIBS vst_core LABELS unit)
# --view and its options (issue 16): the cameras they add, their defaults and errors.
vst_test(views_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/views_test.cpp ${PROJECT_SOURCE_DIR}/app/views.cpp LIBS vst_core
         LABELS unit)
# Frames one at a time (issue 19): vst solve --frame, vst run --resume, settings that must not mix.
vst_test(resume_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/resume_test.cpp LIBS vst_solver_frame vst_mesh_io LABELS regression)
add_dependencies(resume_test vst)
