# validation/: the `vst validate` runner, its evaluators, the manifest and its cases.
file(GLOB VST_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
set(VST_VALIDATION_SKIPPED)
foreach(m ${VST_SKIP_METHODS})  # solver/CMakeLists.txt: methods left out of this build tree
  list(FILTER VST_VALIDATION_SOURCES EXCLUDE REGEX "/${m}_cases\\.cpp$")
  list(FILTER VST_VALIDATION_SOURCES EXCLUDE REGEX "/cross_cases\\.cpp$")  # needs every method
  string(TOUPPER ${m} M)
  list(APPEND VST_VALIDATION_SKIPPED VST_SKIP_${M}=1)
endforeach()
add_library(vst_validation STATIC ${VST_VALIDATION_SOURCES})
target_include_directories(vst_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vst_validation PUBLIC vst_projection vst_solver vst_mesh PRIVATE vst_warnings tomlplusplus::tomlplusplus)
target_compile_definitions(vst_validation PUBLIC VST_VALIDATION_DIR="${CMAKE_CURRENT_SOURCE_DIR}" PRIVATE ${VST_VALIDATION_SKIPPED})
