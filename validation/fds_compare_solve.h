#pragma once
// `vst compare`, part 2: one frame of FDS's grey radiation problem as a VST transport problem,
// and its solution by the zone method and discrete ordinates.
//
// | input            | value                                                   | unit          |
// |------------------|---------------------------------------------------------|---------------|
// | kappa (per tet)  | volume average of FDS's ABSORPTION COEFFICIENT          | 1/m           |
// | sigma_s          | 0 (FDS's grey gas+soot model does not scatter)          | 1/m           |
// | emission         | <kappa sigma T^4> / pi (Modest eq. 10.5; VST keeps it   | W m^-3 sr^-1  |
// |                  | as given, FDS rescales it in flame cells: see report)   |               |
// | wall rho, M_e    | 1 - eps, eps sigma <T_w^4> (T_w from WALL TEMPERATURE;  | -, W/m^2      |
// |                  | the material temperature where the .bf has no value)    |               |
// | opening          | open = 1, M_e = sigma T_inf^4, T_inf = 293.15 K (FDS's  | W/m^2         |
// |                  | OPEN boundary radiates at ambient, radi.f90 TMPA4)      |               |
// | direct light     | none: all of it is thermal emission, the collided field |               |
//
// Methods: "zone" (the case's [solver] zone keys), "dom" (the case's DOM keys), "dom_fds"
// (DOM with FDS's own angular set FDS104 = the 112 directions FDS 6.10.1 printed for
// NUMBER_RADIATION_ANGLES=104, and the step scheme: FDS's first-order upwind). A suffix "_fc"
// (e.g. "dom_fc") solves the problem with FDS's flame-zone emission correction instead.
#include <string>
#include <vector>

#include "core/case.h"
#include "mesh/field/tet_walker.h"
#include "mesh/io/mesh_file.h"
#include "solver/direct/medium_optics.h"
#include "solver/transport/problem.h"
#include "validation/fds_compare_fields.h"

namespace vst::validation::fds_compare {

inline constexpr double kAmbientTemperature = 293.15;  // K, FDS's default TMPA (20 C)

// What one frame puts on the tets and patches, FDS's answer sampled the same way included.
struct FrameFields {
  double time = 0;                                // s
  std::vector<double> kappa, temperature, G_fds;  // per tet: 1/m, K (emission-weighted), W/m^2
  std::vector<double> emission;                   // per tet, W m^-3 sr^-1
  // The same with FDS's flame-zone correction (flame_correction(): C in flame cells); empty
  // without HRRPUV data.
  std::vector<double> emission_fc;
  double flame_C = 1;                    // FDS's correction factor C (estimated)
  std::size_t flame_cells = 0;           // FDS cells with chi_r q''' > QR_CLIP
  std::vector<double> wall_temperature;  // per patch, K ((<T_w^4>)^(1/4)); NaN: opening
  std::vector<double> q_inc_fds;         // per patch, W/m^2 (area average); NaN: none
  std::vector<double> face_q_inc_fds;    // per boundary face, W/m^2; NaN: none
  std::size_t fallback_faces = 0;        // wall faces without a WALL TEMPERATURE value
};

// Everything FDS gives at slice frame `frame`, on the mesh.
FrameFields map_frame(const FdsRadiation& f, const TetSamples& samples, const std::vector<FaceMatch>& faces,
                      const mesh::MeshFile& file, const Case& c, std::size_t frame);

// Owns what its `problem` points to (not movable).
struct FrameTransport {
  // flame_corrected: the emission with FDS's flame-zone correction (FrameFields::emission_fc).
  FrameTransport(const Case& c, const mesh::MeshFile& file, const mesh::TetWalker& walker, const FrameFields& fields,
                 bool flame_corrected = false);
  FrameTransport(const FrameTransport&) = delete;
  FrameTransport& operator=(const FrameTransport&) = delete;
  direct::MediumOptics medium;
  transport::TransportProblem problem;
};

struct MethodResult {
  std::string method;            // zone | dom | dom_fds
  std::string settings;          // human-readable solver settings
  std::vector<double> G, q_inc;  // per tet, per patch: W/m^2
  double seconds = 0, balance = 0, residual = 0;
  int iterations = 0;
  bool converged = false;
};

// True for the method names solve_method accepts (with or without "_fc").
bool known_method(const std::string& method);
bool flame_corrected(const std::string& method);  // ends in "_fc"

// vst::Error(Usage) for an unknown method name.
MethodResult solve_method(const std::string& method, const Case& c, const transport::TransportProblem& p);

}  // namespace vst::validation::fds_compare
