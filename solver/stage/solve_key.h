#pragma once
// What a frame of solution.h5 is solved from, so that a later solve can tell which stored
// frames still hold (`vst solve --frame`, `--resume`; core/stage_key.h says how keys work):
//
// | part                       | in the key as                      | why                             |
// |----------------------------|------------------------------------|---------------------------------|
// | the case's stated keys     | solver.*, medium.*, material.*,    | everything the solve reads but  |
// | but title, mesh.*, camera*,| light.*, surface.*, fds.*, ...     | the mesh settings (they reach   |
// | sensor, output, projection,|                                    | it only through the mesh, below)|
// | medium.frames, .frame_step |                                    | and which frames exist          |
// | the files the solve reads  | file:PATH = hash (light files,     | a photometric file or texture   |
// |                            | textures)                          | edited in place                 |
// | the mesh solved on         | mesh_file.fingerprint, .patches    | points, tets, patch assignment, |
// |                            | .medium_quantity                   | patch materials and regions     |
// | each frame's medium        | frame attribute medium_hash        | a frame's own input: frames are |
// |                            | (FrameReport::medium_hash)         | reused one by one               |
//
// The key is one per file (/provenance, attribute stage_key); the medium hash one per frame,
// so that frames added to the medium (a longer FDS run, another frame list) leave the stored
// ones valid while a changed medium at a stored time does not.
#include <cstddef>

#include "core/case.h"
#include "core/stage_key.h"
#include "mesh/io/mesh_file.h"

namespace vst::solver {

StageKey solve_key(const Case& c, const mesh::MeshFile& m);

// FNV-1a 64-bit of the frame's time and per-tet medium values, 16 hex digits ("none" for a
// file without medium frames).
std::string medium_hash(const mesh::MeshFile& m, std::size_t frame);

}  // namespace vst::solver
