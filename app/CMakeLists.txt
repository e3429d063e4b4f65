# app/: the thin vst CLI. No physics here.
file(GLOB VST_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vst ${VST_APP_SOURCES})
target_link_libraries(vst PRIVATE vst_validation vst_projection vst_solver vst_mesh vst_warnings CLI11::CLI11 spdlog::spdlog fmt::fmt OpenMP::OpenMP_CXX)
target_include_directories(vst PRIVATE ${PROJECT_SOURCE_DIR})
