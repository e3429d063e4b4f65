#include "mesh/fds/fds_case.h"

#include <sstream>

#include "core/error.h"
#include "mesh/fds/medium.h"
#include "mesh/fds/smv.h"

namespace vst::mesh::fds {

namespace {

const char* const kFaceNames[6] = {"-x", "+x", "-y", "+y", "-z", "+z"};

bool zero_thickness(const Obstruction& o) { return o.ijk[0] == o.ijk[1] || o.ijk[2] == o.ijk[3] || o.ijk[4] == o.ijk[5]; }

// The rectangle of face f (0..5 = -x +x -y +y -z +z) of a box.
void face_rectangle(const fds::Box& b, int f, glm::dvec3& lo, glm::dvec3& hi) {
  lo = b.lo;
  hi = b.hi;
  const int axis = f / 2;
  if (f % 2 == 0) hi[axis] = lo[axis];
  else lo[axis] = hi[axis];
}

}  // namespace

void resolve_fds_case(Case& c, std::vector<std::string>* notes) {
  if (c.fds.smv.empty()) return;
  const SmvCase smv = read_smv(c.fds.smv.string());
  auto note = [&](const std::string& n) {
    if (notes) notes->push_back(n);
  };
  // Rules by OBST id; every rule must name an OBST of the run.
  for (const FdsObstructionRule& rule : c.fds.rules) {
    bool found = false;
    for (const Mesh& m : smv.meshes)
      for (const Obstruction& o : m.obstructions) found = found || o.id == rule.obstruction;
    if (!found) {
      std::ostringstream ids;
      for (const Mesh& m : smv.meshes)
        for (const Obstruction& o : m.obstructions) ids << (ids.tellp() > 0 ? ", " : "") << o.id;
      SourceLocation w = rule.where;
      w.key += ".obstruction";
      throw Error(ErrorCategory::CaseFile,
                  "the FDS run has no OBST '" + rule.obstruction + "' (its OBSTs: " + ids.str() + ")", w);
    }
  }
  for (const Mesh& m : smv.meshes) {
    const fds::Box b = m.bounds();
    c.enclosures.push_back(
        {"FDS mesh " + (m.id.empty() ? std::to_string(m.number) : m.id), b.lo, b.hi, c.fds.material, c.fds.where});
    for (const Obstruction& o : m.obstructions) {
      if (zero_thickness(o)) {
        note("FDS OBST '" + o.id + "' (mesh " + std::to_string(m.number) +
             "): zero thickness (a thin wall), which a tetrahedral air volume cannot hold; light passes there");
        continue;
      }
      std::string material = c.fds.material;
      for (const FdsObstructionRule& rule : c.fds.rules)
        if (rule.obstruction == o.id && rule.face.empty()) material = rule.material;
      c.obstructions.push_back({o.id, o.bounds.lo, o.bounds.hi, material, c.fds.where});
      for (const FdsObstructionRule& rule : c.fds.rules) {
        if (rule.obstruction != o.id || rule.face.empty()) continue;
        int f = 0;
        while (rule.face != kFaceNames[f]) ++f;
        SurfaceRegion r;
        r.name = o.id + " " + rule.face;
        face_rectangle(o.bounds, f, r.lo, r.hi);
        r.material = rule.material;
        r.where = rule.where;
        c.surfaces.push_back(r);
      }
    }
  }
  // OPEN vents: openings of the domain (light leaves; ambient light enters if the material says).
  std::string open = c.fds.open_material;
  const std::vector<Vent> vents = smv.open_vents();
  if (open.empty() && !vents.empty()) {
    open = "fds_open";
    if (c.material_index(open) < 0) {
      Material m;
      m.name = open;
      m.open = true;
      m.reflectance = Rgb(0.0);
      m.where = c.fds.where;
      c.materials.push_back(m);
    }
  }
  for (const Vent& v : vents) {
    SurfaceRegion r;
    r.name = v.id.empty() ? "FDS open vent " + std::to_string(v.ordinal) : v.id;
    r.lo = v.bounds.lo;
    r.hi = v.bounds.hi;
    r.material = open;
    r.where = c.fds.where;
    c.surfaces.push_back(r);
  }
}

std::vector<GridField> fds_medium_fields(const Case& c, std::vector<std::string>* notes) {
  require(c.medium.type == MediumSettings::Type::Fds, "fds_medium_fields: not an FDS medium");
  const SmvCase smv = read_smv(c.medium.file.string());
  MediumRequest req;
  switch (c.medium.fds_quantity) {
    case MediumSettings::FdsQuantity::SootDensity: req.quantity = MediumQuantity::SootDensity; break;
    case MediumSettings::FdsQuantity::Extinction: req.quantity = MediumQuantity::Extinction; break;
    case MediumSettings::FdsQuantity::OpticalDensity: req.quantity = MediumQuantity::OpticalDensity; break;
    case MediumSettings::FdsQuantity::Visibility: req.quantity = MediumQuantity::Visibility; break;
  }
  if (!c.medium.frames.empty()) req.times = TimeSelection::list(c.medium.frames, 0.05, c.medium.interpolate);
  else if (c.medium.frame_step > 0) req.times = TimeSelection::every(c.medium.frame_step, 0.05, c.medium.interpolate);
  req.conversion.target = c.medium.quantity;
  req.conversion.mass_extinction = c.medium.mass_extinction;
  req.conversion.visibility_factor = c.medium.visibility_factor;
  std::vector<GridField> out;
  for (MediumImport& m : import_fds_medium(smv, req)) {
    if (notes) {
      std::ostringstream s;
      s << "FDS mesh " << m.mesh << ": " << to_string(m.source);
      for (const auto& f : m.files) s << " " << f;
      if (m.visibility_capped_values > 0)
        s << "; " << m.visibility_capped_values << " values at the visibility cap taken as clear air";
      notes->push_back(s.str());
    }
    out.push_back(std::move(m.field));
  }
  return out;
}

}  // namespace vst::mesh::fds
