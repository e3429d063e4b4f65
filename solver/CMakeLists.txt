# solver/: how light behaves. Optics and lights are their own module so the projection can
# use them without the transport code.
file(GLOB_RECURSE VST_OPTICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/optics/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/lights/*.cpp)
if(VST_OPTICS_SOURCES)
  add_library(vst_solver_optics STATIC ${VST_OPTICS_SOURCES})
  target_link_libraries(vst_solver_optics PUBLIC vst_core PRIVATE vst_warnings PkgConfig::OIIO OpenMP::OpenMP_CXX)
  target_compile_definitions(vst_solver_optics PRIVATE VST_DATA_DIR="${PROJECT_SOURCE_DIR}/solver/optics/data")
else()
  add_library(vst_solver_optics INTERFACE)
endif()

# Direct light (shadow rays, first-collision source) and the Solution type.
file(GLOB VST_DIRECT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/direct/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/solution.cpp)
add_library(vst_solver_direct STATIC ${VST_DIRECT_SOURCES})
target_link_libraries(vst_solver_direct PUBLIC vst_solver_optics vst_mesh_field vst_mesh_core PRIVATE vst_warnings OpenMP::OpenMP_CXX)

# The transport problem every object-space solver receives (solver/transport/problem.h), and
# one library per solver (zone method, discrete ordinates, Monte Carlo), each built only when
# its folder has sources.
file(GLOB VST_TRANSPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/transport/*.cpp)
add_library(vst_solver_transport STATIC ${VST_TRANSPORT_SOURCES})
target_link_libraries(vst_solver_transport PUBLIC vst_solver_direct PRIVATE vst_warnings OpenMP::OpenMP_CXX)
set(VST_SOLVER_METHODS)
# Developer option: leave solver methods out of one build tree (e.g. while one is being written
# in the same checkout); their tests and validation cases are left out with them.
set(VST_SKIP_METHODS "" CACHE STRING "Solver methods (zone;dom;montecarlo) left out of this build tree")
foreach(method zone dom montecarlo)
  file(GLOB VST_METHOD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${method}/*.cpp)
  if(VST_METHOD_SOURCES AND NOT method IN_LIST VST_SKIP_METHODS)
    add_library(vst_solver_${method} STATIC ${VST_METHOD_SOURCES})
    target_link_libraries(vst_solver_${method} PUBLIC vst_solver_transport PRIVATE vst_warnings OpenMP::OpenMP_CXX Eigen3::Eigen)
    list(APPEND VST_SOLVER_METHODS vst_solver_${method})
  endif()
endforeach()

# The solver stage: case + mesh.h5 -> per frame problem (vst_solver_frame: frame problem,
# solution file, its key and what an earlier file lends; no solver) -> chosen solver ->
# solution.h5 (vst_solver_stage).
add_library(vst_solver_frame STATIC ${CMAKE_CURRENT_SOURCE_DIR}/stage/frame_problem.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/stage/solution_file.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stage/solve_key.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/stage/earlier_solution.cpp)
target_link_libraries(vst_solver_frame PUBLIC vst_solver_transport vst_mesh_io PRIVATE vst_warnings hdf5::hdf5)
add_library(vst_solver_stage STATIC ${CMAKE_CURRENT_SOURCE_DIR}/stage/solve_stage.cpp ${CMAKE_CURRENT_SOURCE_DIR}/stage/auto_method.cpp)
target_link_libraries(vst_solver_stage PUBLIC vst_solver_frame PRIVATE ${VST_SOLVER_METHODS} vst_warnings spdlog::spdlog fmt::fmt)
foreach(m ${VST_SOLVER_METHODS})
  string(REPLACE "vst_solver_" "" m ${m})
  string(TOUPPER ${m} M)
  target_compile_definitions(vst_solver_stage PRIVATE VST_HAVE_${M}=1)
endforeach()

add_library(vst_solver INTERFACE)
target_link_libraries(vst_solver INTERFACE vst_mesh vst_solver_optics vst_solver_direct vst_solver_transport
                      vst_solver_frame ${VST_SOLVER_METHODS} vst_solver_stage)
add_library(vst::solver ALIAS vst_solver)
