# projection/: what an observer sees and measures. Uses the solver's optics, lights, direct
# light and Solution, never its zone/ or dom/ internals. OpenImageIO (EXR/PNG writers) and
# OpenMP (pixels in parallel) stay private.
file(GLOB_RECURSE VST_PROJECTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The Monte Carlo reference renderer needs the path tracer (solver/montecarlo).
if(NOT TARGET vst_solver_montecarlo)
  list(FILTER VST_PROJECTION_SOURCES EXCLUDE REGEX "/reference_render\\.cpp$")
endif()
if(VST_PROJECTION_SOURCES)
  add_library(vst_projection STATIC ${VST_PROJECTION_SOURCES})
  # Only what the projection may use (DESIGN.md, layout): the solver's optics, lights, direct
  # light and Solution, the mesh's file and walker, core. No zone/, dom/ or solver stage; the
  # path tracer only for the reference renderer. .ci/layering checks the includes too.
  target_link_libraries(vst_projection PUBLIC vst_solver_direct vst_solver_optics vst_mesh_io vst_mesh_field vst_core
                        PRIVATE vst_warnings PkgConfig::OIIO OpenMP::OpenMP_CXX)
  if(TARGET vst_solver_montecarlo)
    target_link_libraries(vst_projection PRIVATE vst_solver_montecarlo)
    target_compile_definitions(vst_projection PRIVATE VST_HAVE_MONTECARLO=1)
  endif()
else()
  add_library(vst_projection INTERFACE)
  target_link_libraries(vst_projection INTERFACE vst_solver_direct vst_solver_optics vst_mesh_io vst_mesh_field vst_core)
endif()
add_library(vst::projection ALIAS vst_projection)
