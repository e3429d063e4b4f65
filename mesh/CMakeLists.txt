# mesh/: where things are. The stage exports one target, vst::mesh. Internally its modules
# are separate static libraries so that the CGAL-heavy translation units (geometry/) build
# apart from the rest and tests link only what they exercise.
# vst_mesh_core: the tetrahedral mesh type every mesh module shares (on top of vst_core).
file(GLOB VST_MESH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(vst_mesh_core STATIC ${VST_MESH_CORE_SOURCES})
target_include_directories(vst_mesh_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vst_mesh_core PUBLIC vst_core glm::glm PRIVATE vst_warnings)

file(GLOB VST_MESH_FIELD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp)
add_library(vst_mesh_field STATIC ${VST_MESH_FIELD_SOURCES})
target_link_libraries(vst_mesh_field PUBLIC vst_mesh_core PRIVATE vst_warnings OpenMP::OpenMP_CXX)

file(GLOB VST_MESH_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(vst_mesh_io STATIC ${VST_MESH_IO_SOURCES})
target_link_libraries(vst_mesh_io PUBLIC vst_mesh_core vst_mesh_field PRIVATE vst_warnings hdf5::hdf5)

file(GLOB VST_MESH_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp)
add_library(vst_mesh_geometry STATIC ${VST_MESH_GEOMETRY_SOURCES})
target_link_libraries(vst_mesh_geometry PUBLIC vst_mesh_core
  PRIVATE vst_warnings CGAL::CGAL OpenMeshCore vst_tetgen Eigen3::Eigen spdlog::spdlog)
# CGAL headers warn under -Wpedantic, and GCC 12's -Wmaybe-uninitialized misfires inside
# CGAL/boost::optional when AddressSanitizer instruments them (the sanitizer build treats
# warnings as errors); keep our own warnings on our code only.
target_compile_options(vst_mesh_geometry PRIVATE -Wno-pedantic -Wno-maybe-uninitialized)

file(GLOB VST_MESH_STAGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stage/*.cpp)
add_library(vst_mesh_stage STATIC ${VST_MESH_STAGE_SOURCES})
target_link_libraries(vst_mesh_stage PUBLIC vst_mesh_core vst_mesh_field vst_mesh_io vst_mesh_geometry vst_mesh_fds
  PRIVATE vst_warnings spdlog::spdlog fmt::fmt)

file(GLOB VST_MESH_FDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fds/*.cpp)
add_library(vst_mesh_fds STATIC ${VST_MESH_FDS_SOURCES})
target_link_libraries(vst_mesh_fds PUBLIC vst_mesh_core vst_mesh_field PRIVATE vst_warnings fmt::fmt)

add_library(vst_mesh INTERFACE)
target_link_libraries(vst_mesh INTERFACE vst_mesh_core vst_mesh_field vst_mesh_io vst_mesh_geometry vst_mesh_stage vst_mesh_fds)
add_library(vst::mesh ALIAS vst_mesh)
