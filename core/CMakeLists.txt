# core/: what every stage shares — vst::Error, the case model and its strict reader, progress,
# atomic files, file checks. Depends on no stage (core <- mesh <- solver <- projection <- app).
file(GLOB VST_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vst_core STATIC ${VST_CORE_SOURCES})
target_include_directories(vst_core PUBLIC ${PROJECT_SOURCE_DIR})
# OpenMP is PUBLIC: core/parallel.h holds the exception-safe loops as templates whose omp
# pragmas compile in each includer.
target_link_libraries(vst_core PUBLIC glm::glm OpenMP::OpenMP_CXX PRIVATE vst_warnings tomlplusplus::tomlplusplus spdlog::spdlog fmt::fmt)
add_library(vst::core ALIAS vst_core)
