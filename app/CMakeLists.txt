# app/: the thin vst CLI. No physics here.
file(GLOB VST_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# vst validate / compare / openfoam are the validation library's front ends: left out of a
# build without it (they then say so, with the option that builds them).
if(VST_VALIDATION)
  list(FILTER VST_APP_SOURCES EXCLUDE REGEX "/without_validation\\.cpp$")
else()
  list(FILTER VST_APP_SOURCES EXCLUDE REGEX "/(compare|openfoam|validate)_command\\.cpp$")
endif()

# `vst --version`: version and commit, regenerated every build (cmake/write_version.cmake).
set(VST_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/generated/version.cpp)
add_custom_target(vst_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${VST_VERSION_SOURCE}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${VST_VERSION_SOURCE}
  COMMENT "vst version info")

add_executable(vst ${VST_APP_SOURCES} ${VST_VERSION_SOURCE})
add_dependencies(vst vst_version_info)
target_link_libraries(vst PRIVATE vst_projection vst_solver vst_mesh vst_warnings CLI11::CLI11 spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX)
if(VST_VALIDATION)
  target_link_libraries(vst PRIVATE vst_validation)
  target_compile_definitions(vst PRIVATE VST_HAVE_VALIDATION=1)
endif()
target_include_directories(vst PRIVATE ${PROJECT_SOURCE_DIR})

install(TARGETS vst RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
