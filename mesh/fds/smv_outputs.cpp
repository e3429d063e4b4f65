// .smv output-file keywords: SLCF/SLCC, SMOKF3D/SMOKE3D/SMOKG3D, PL3D, BNDF/BNDC (smv.h).
#include <cmath>
#include <filesystem>

#include "mesh/fds/smv_sections.h"
#include "core/file_exists.h"

namespace vst::mesh::fds::detail {
namespace {

std::string resolve(const SmvCase& c, const std::string& name) {
  return (std::filesystem::path(c.directory) / name).string();
}

int mesh_number(SmvLines& in, const SmvCase& c, const std::string& token, const std::string& keyword) {
  const int m = to_int(in, token, keyword + " mesh number");
  if (m < 1 || m > int(c.meshes.size()))
    in.fail(keyword + " names mesh " + std::to_string(m) + ", but " + std::to_string(c.meshes.size()) +
            " GRID entries precede it");
  return m;
}

// The four lines file, long label, short label, units that follow most output keywords.
void read_file_and_labels(SmvLines& in, const SmvCase& c, OutputEntry& e, const std::string& keyword) {
  const std::string file = trim(in.next(keyword + " file name"));
  if (file.empty()) in.fail(keyword + " file name is blank");
  e.file = resolve(c, file);
  e.label = trim(in.next(keyword + " long label"));
  e.short_label = trim(in.next(keyword + " short label"));
  e.units = trim(in.next(keyword + " units"));
}

// PLOT3D time from the file name CHID_M_<seconds>p<hundredths>.q: the PL3D line drops the
// zero padding of the hundredths (10.01 s is written "10.1"), the name does not.
bool time_from_plot3d_name(const std::string& file, double& t) {
  const std::string stem = std::filesystem::path(file).stem().string();
  const auto us = stem.rfind('_');
  if (us == std::string::npos) return false;
  const std::string tag = stem.substr(us + 1);
  const auto p = tag.find('p');
  if (p == std::string::npos || p == 0 || tag.size() - p - 1 != 2) return false;
  for (std::size_t i = 0; i < tag.size(); ++i)
    if (i != p && !std::isdigit(static_cast<unsigned char>(tag[i]))) return false;
  t = std::stod(tag.substr(0, p)) + std::stod(tag.substr(p + 1)) / 100.0;
  return true;
}

}  // namespace

void parse_slice(SmvLines& in, const std::string& head, bool cell_centred, SmvCase& c) {
  const std::string keyword = cell_centred ? "SLCC" : "SLCF";
  SliceEntry e;
  e.line = in.line_number();
  e.cell_centred = cell_centred;
  // "SLCF  M # STRUCTURED [%ID] & i1 i2 j1 j2 k1 k2 ! slcf_index cellcentred ior"
  const auto amp = head.find('&');
  const auto bang = head.find('!');
  if (amp == std::string::npos || bang == std::string::npos || bang < amp)
    throw Error(ErrorCategory::NotImplemented,
                keyword + " line without '& i1 i2 j1 j2 k1 k2 ! index cellcentred ior' (an FDS version before 6.10?)",
                {in.path(), e.line});
  const auto lead = tokens(head.substr(0, amp));
  if (lead.size() < 2) in.fail(keyword + " line lacks the mesh number");
  e.mesh = mesh_number(in, c, lead[1], keyword);
  for (const auto& t : lead)
    if (t.size() > 1 && t[0] == '%') e.slice_id = t.substr(1);
  const auto ijk = tokens(head.substr(amp + 1, bang - amp - 1));
  if (ijk.size() != 6) in.fail(keyword + " line needs 6 indices after '&'");
  for (int a = 0; a < 6; ++a) e.ijk[a] = to_int(in, ijk[a], keyword + " indices");
  const auto tail = tokens(head.substr(bang + 1));
  if (tail.size() < 3) in.fail(keyword + " line needs 'slcf_index cellcentred ior' after '!'");
  e.slcf_index = to_int(in, tail[0], keyword + " slice index");
  e.ior = to_int(in, tail[2], keyword + " ior");
  if (e.ior < 0 || e.ior > 3) in.fail(keyword + " ior must be 0 (3D) or 1..3");
  read_file_and_labels(in, c, e, keyword);
  c.slices.push_back(std::move(e));
}

void parse_smoke3d(SmvLines& in, const std::string& head, bool has_mass_extinction, SmvCase& c) {
  const auto t = tokens(head);
  Smoke3dEntry e;
  e.line = in.line_number();
  if (t.size() < 2) in.fail(t[0] + " line lacks the mesh number");
  e.mesh = mesh_number(in, c, t[1], t[0]);
  if (has_mass_extinction && t.size() >= 3) {
    e.mass_extinction = to_double(in, t[2], t[0] + " mass extinction coefficient");
    if (e.mass_extinction < 0) in.fail(t[0] + " mass extinction coefficient is negative");
  }
  read_file_and_labels(in, c, e, t[0]);
  // Smokeview finds the density file by swapping .s3d for .s3dd (FDS >= 6.10).
  const std::string s3dd = e.file + "d";
  const SourceLocation here{in.path(), e.line + 1};  // the line naming the file
  if (file_exists(s3dd, here)) e.density_file = s3dd;
  if (file_exists(e.file + ".sz", here)) e.size_file = e.file + ".sz";
  c.smoke3d.push_back(std::move(e));
}

void parse_plot3d(SmvLines& in, const std::string& head, SmvCase& c) {
  const auto t = tokens(head);
  Plot3dEntry e;
  e.line = in.line_number();
  if (t.size() < 3) in.fail("PL3D line needs the time and the mesh number");
  const double line_time = to_double(in, t[1], "PL3D time");
  e.mesh = mesh_number(in, c, t[2], "PL3D");
  const std::string file = trim(in.next("PL3D file name"));
  if (file.empty()) in.fail("PL3D file name is blank");
  e.file = resolve(c, file);
  if (!time_from_plot3d_name(file, e.time)) e.time = line_time;
  for (auto& q : e.quantities) {
    q.file = e.file;
    q.mesh = e.mesh;
    q.line = e.line;
    q.label = trim(in.next("PL3D long label"));
    q.short_label = trim(in.next("PL3D short label"));
    q.units = trim(in.next("PL3D units"));
  }
  c.plot3d.push_back(std::move(e));
}

void parse_boundary(SmvLines& in, const std::string& head, bool cell_centred, SmvCase& c) {
  const auto t = tokens(head);
  BoundaryEntry e;
  e.line = in.line_number();
  e.cell_centred = cell_centred;
  if (t.size() < 2) in.fail(t[0] + " line lacks the mesh number");
  e.mesh = mesh_number(in, c, t[1], t[0]);
  read_file_and_labels(in, c, e, t[0]);
  c.boundaries.push_back(std::move(e));
}

}  // namespace vst::mesh::fds::detail
