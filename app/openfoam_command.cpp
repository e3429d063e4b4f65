// `vst openfoam export CASE DIR` and `vst openfoam compare CASE DIR` (docs/openfoam.md): the
// OpenFOAM v1912 round trip of a grey case. No physics here: load the case, mesh it, call
// validation/openfoam_export.h or openfoam_import.h, print.
#include <cmath>
#include <cstdio>

#include "app/commands.h"
#include "app/resource_check.h"
#include "core/file_exists.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "mesh/stage/mesh_stage.h"
#include "validation/openfoam_export.h"
#include "validation/openfoam_import.h"

namespace vst::app {

int cmd_openfoam_export(const Options& o, const OpenFoamOptions& f) {
  const Case c = mesh::load_stage_case(o.case_file, o.overrides);
  check_resources(c);
  refuse_overwrite_of_inputs(f.dir, {o.case_file});
  if (const auto owner = f.dir / "constant" / "polyMesh" / "owner";
      file_exists(owner, {owner.string()}, ErrorCategory::Io) && !o.overwrite)
    throw Error(ErrorCategory::Io, "the folder already holds an OpenFOAM mesh; pass --overwrite to replace it",
                {f.dir.string()});
  const mesh::MeshFile file = mesh::build_mesh(c);
  validation::openfoam::ExportSettings s;
  s.model = f.model;
  s.n_phi = f.n_phi;
  s.n_theta = f.n_theta;
  const auto sum = validation::openfoam::export_case(c, file, f.dir, s);
  std::printf("OpenFOAM case %s: %zu cells, %zu points, %zu faces (%zu internal), %zu patches:", f.dir.string().c_str(),
              sum.cells, sum.points, sum.faces, sum.internal_faces, sum.patches.size());
  for (const auto& p : sum.patches) std::printf(" %s", p.c_str());
  std::printf("\n  %s, kappa %g 1/m, sigma_s %g 1/m", s.model.c_str(), sum.kappa, sum.sigma_s);
  if (s.model == "fvDOM") std::printf(", nPhi %d nTheta %d = %d rays", s.n_phi, s.n_theta, 4 * s.n_phi * s.n_theta);
  std::printf("\n  run: thermoFoam -case %s  (frozen energy: radiation only; docs/openfoam.md)\n", f.dir.string().c_str());
  for (const auto& n : sum.notes) std::printf("  note: %s\n", n.c_str());
  return 0;
}

int cmd_openfoam_compare(const Options& o, const OpenFoamOptions& f) {
  const Case c = mesh::load_stage_case(o.case_file, o.overrides);
  check_resources(c);
  validation::openfoam::CompareSettings s;
  s.region = f.region;
  if (f.exact >= 0) s.exact = f.exact;
  s.zone = !f.no_zone;
  const auto cmp = validation::openfoam::compare(c, f.dir, s);
  std::string text =
      "Region `" + cmp.region + "`, " + std::to_string(cmp.cells) + " cells, OpenFOAM time folder " + cmp.time_folder;
  char buf[96];
  std::snprintf(buf, sizeof buf, ", max |T - T_exported| = %.3g K", cmp.max_dT);
  text += std::string(buf) + (std::isnan(s.exact) ? "" : ", exact E/σT⁴ = " + std::to_string(s.exact)) + "\n\n" +
      validation::openfoam::format_table(cmp);
  for (const auto& n : cmp.notes) text += "\nnote: " + n + "\n";
  std::fputs(text.c_str(), stdout);
  if (!f.table.empty()) write_text_atomically(f.table, text);
  return 0;
}

}  // namespace vst::app
