#pragma once
// The Smokeview index file (.smv) of an FDS run: meshes, obstructions, vents and the list
// of output files. Text; a keyword starts in column 1 and the lines after it are its data
// (README ".smv (text)"; FDS dump.f90 WRITE_SMOKEVIEW_FILE; Smokeview readsmvfile.c).
// The reader works from known keywords and the number of lines each takes, and skips any
// line that does not start a known keyword (the .smv has many we do not need).
//
// | keyword          | data lines                                                         |
// |------------------|--------------------------------------------------------------------|
// | GRID id          | IBAR JBAR KBAR [6 neighbour meshes, FDS >= 6.10]                   |
// | PDIM             | xmin xmax ymin ymax zmin zmax r g b                                |
// | TRNX/TRNY/TRNZ   | NOC; NOC lines "ideriv cc pc"; IBAR+1 (JBAR+1, KBAR+1) lines "i x" |
// | OBST             | N; N float lines "XB ordinal s1..s6 [tx ty tz] ! ID"; N int lines  |
// |                  | "i1 i2 j1 j2 k1 k2 colour blocktype [r g b a] ! ..."               |
// | VENT             | NV NDUMMY; NV float lines "XB ordinal surf [t]"; NV int lines      |
// |                  | "i1 i2 j1 j2 k1 k2 colour type [r g b a] [! IOR]"                  |
// | SURFACE          | id; "T emissivity"; "type w h r g b a"; texture                     |
// | SLCF / SLCC      | "M # STRUCTURED [%ID] & i1 i2 j1 j2 k1 k2 ! index cc ior"; file,    |
// |                  | long label, short label, units                                     |
// | SMOKF3D/SMOKE3D/ | "M [K_m]"; file, long label, short label, units                    |
// |   SMOKG3D        |                                                                    |
// | PL3D             | "time M"; file; 5 x (long label, short label, units)                |
// | BNDF / BNDC      | "M version"; file, long label, short label, units                  |
// | XYZ              | file                                                                |
//
// Obstruction and vent coordinates: the float lines hold the input XB clipped to the mesh,
// NOT snapped to the grid; the integer node indices are what FDS computed with. The exact
// bounds here are x[i1]..x[i2] etc. from TRNX/TRNY/TRNZ (printed F14.5, so exact to 1e-5 m;
// the .xyz has the float32 values).
#include <array>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace vst::mesh::fds {

struct Box {
  glm::dvec3 lo{0}, hi{0};
};

struct Obstruction {
  std::string id;                      // OBST ID, or FDS's made-up "OB_<mesh>_<n>"
  int ordinal = 0;                     // FDS's ordinal (input order)
  int mesh = 0;                        // 1-based mesh it belongs to (a straddling OBST appears per mesh)
  std::array<int, 6> ijk{};            // node indices i1 i2 j1 j2 k1 k2: what FDS used
  Box bounds;                          // exact: TRN coordinates of ijk
  Box input_bounds;                    // float line: the input XB clipped to the mesh, unsnapped
  std::array<int, 6> surface_index{};  // 0-based into SmvCase::surfaces, faces -x +x -y +y -z +z
  std::array<std::string, 6> surface_id{};
};

struct Vent {
  int ordinal = 0;  // input order of the &VENT line (mesh-boundary patches: Smokeview's)
  int mesh = 0;
  std::array<int, 6> ijk{};
  Box bounds;        // exact, from ijk and TRN
  Box input_bounds;  // float line, unsnapped (the corridor burner: 0.75..1.25)
  int surface_index = 0;
  std::string surface_id;       // "OPEN", "BURNER", "INERT", ...
  std::string id;               // &VENT ID from the .fds input when known (see read_smv), else ""
  int ior = 0;                  // ±1..±3 where written (real vents), else 0
  bool open = false;            // surface OPEN: the boundary lets smoke and light out
  bool exterior_patch = false;  // one of Smokeview's NDUMMY mesh-wall patches, not a user vent
  // On a mesh face where another mesh abuts (two_mesh: MB='XMAX' also lands on mesh 1's x=1
  // face): FDS exchanges flow with the neighbour there, so it is no opening of the domain.
  bool faces_other_mesh = false;
};

struct Mesh {
  std::string id;
  int number = 0;                    // 1-based
  int ibar = 0, jbar = 0, kbar = 0;  // cells
  Box pdim;                          // PDIM bounds
  std::vector<double> x, y, z;       // node coordinates from TRNX/TRNY/TRNZ (IBAR+1, ...)
  std::vector<Obstruction> obstructions;
  std::vector<Vent> vents;  // real vents first, then exterior patches
  Box bounds() const { return {{x.front(), y.front(), z.front()}, {x.back(), y.back(), z.back()}}; }
};

// One output file listed in the .smv (paths resolved against the .smv's folder).
struct OutputEntry {
  std::string file;
  int mesh = 0;
  std::string label, short_label, units;
  int line = 0;  // .smv line of the keyword, for messages
};

struct SliceEntry : OutputEntry {
  bool cell_centred = false;  // SLCC
  std::array<int, 6> ijk{};
  int slcf_index = 0;    // order of the &SLCF line in the input
  int ior = 0;           // plane normal 1/2/3, 0 = 3D
  std::string slice_id;  // %ID if given
  bool is_3d() const { return ior == 0 && ijk[0] != ijk[1] && ijk[2] != ijk[3] && ijk[4] != ijk[5]; }
};

struct Smoke3dEntry : OutputEntry {
  double mass_extinction = -1;  // K_m from SMOKF3D (m^2/kg); -1 where not written (SMOKE3D)
  std::string density_file;     // the .s3dd next to a soot .s3d, "" if absent on disk
  std::string size_file;        // the .s3d.sz, "" if absent on disk
};

struct Plot3dEntry {
  std::string file;
  int mesh = 0;
  double time = 0;                        // s, from the file name (the PL3D line drops zero padding)
  std::array<OutputEntry, 5> quantities;  // label, short label, units of q[0..4]
  int line = 0;
};

struct BoundaryEntry : OutputEntry {
  bool cell_centred = false;  // BNDC
};

struct Surface {
  std::string id;
};

struct SmvCase {
  std::string path, directory;  // the .smv and its folder
  std::string chid, fds_version, input_file;
  std::vector<Surface> surfaces;
  std::vector<Mesh> meshes;
  std::vector<SliceEntry> slices;
  std::vector<Smoke3dEntry> smoke3d;
  std::vector<Plot3dEntry> plot3d;
  std::vector<BoundaryEntry> boundaries;
  std::vector<std::string> xyz_files;  // per mesh, "" where none
  double t_begin = 0, t_end = 0;       // TIMES

  const Mesh& mesh(int number) const;    // 1-based; throws InputFile if absent
  std::vector<Vent> open_vents() const;  // user OPEN vents of all meshes, less those facing another mesh
};

// Reads the .smv. Unknown keywords are skipped; a known keyword with bad data throws
// vst::Error(InputFile, file + line). Vent IDs are taken from the .fds input named by INPF
// when it sits next to the .smv (the .smv has none): the k-th &VENT line has ordinal k.
SmvCase read_smv(const std::string& path);

}  // namespace vst::mesh::fds
