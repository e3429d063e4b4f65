vst_test(cli_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/cli_test.cpp LIBS vst_mesh_io LABELS regression)
add_dependencies(cli_test vst)
# The validation manifest's comparisons, run through the CLI as a user would.
add_test(NAME validate_manifest COMMAND vst validate)
set_tests_properties(validate_manifest PROPERTIES LABELS validation TIMEOUT 900)
# SIGKILL at many moments of a run: outputs complete or absent (issue 9).
vst_test(kill_test SOURCES ${CMAKE_CURRENT_LIST_DIR}/kill_test.cpp LIBS vst_mesh_io PkgConfig::OIIO LABELS regression)
add_dependencies(kill_test vst)
