// The .smv keyword loop (layouts in smv.h). A line starts a keyword when its first token,
// in column 1, is one we know; the keyword's parser then takes exactly its data lines. Every
// other line is skipped, which is how unknown keywords and their data pass by (their data
// lines may begin in column 1 too, e.g. after FDSVERSION, so indentation is not a guide).
#include <filesystem>
#include <functional>
#include <map>

#include "mesh/fds/smv_sections.h"

namespace vst::mesh::fds {

const Mesh& SmvCase::mesh(int number) const {
  if (number < 1 || number > int(meshes.size()))
    throw Error(ErrorCategory::InputFile,
                "no mesh " + std::to_string(number) + " (the case has " + std::to_string(meshes.size()) + ")", {path});
  return meshes[std::size_t(number - 1)];
}

std::vector<Vent> SmvCase::open_vents() const {
  std::vector<Vent> out;
  for (const Mesh& m : meshes)
    for (const Vent& v : m.vents)
      if (v.open && !v.exterior_patch && !v.faces_other_mesh) out.push_back(v);
  return out;
}

SmvCase read_smv(const std::string& path) {
  using namespace detail;
  SmvLines in(path);
  SmvCase c;
  c.path = path;
  c.directory = std::filesystem::path(path).parent_path().string();

  auto one_line = [&](std::string& into, const std::string& what) { into = trim(in.next(what)); };
  using Parser = std::function<void(const std::string&)>;
  const std::map<std::string, Parser> parsers = {
      {"CHID", [&](const std::string&) { one_line(c.chid, "CHID value"); }},
      {"FDSVERSION", [&](const std::string&) { one_line(c.fds_version, "FDSVERSION value"); }},
      {"INPF", [&](const std::string&) { one_line(c.input_file, "INPF file name"); }},
      {"TIMES",
       [&](const std::string&) {
         const auto v = numbers(in, 2, "TIMES line");
         c.t_begin = v[0];
         c.t_end = v[1];
       }},
      {"SURFACE", [&](const std::string&) { parse_surface(in, c); }},
      {"GRID", [&](const std::string& head) { parse_grid(in, head, c); }},
      {"PDIM", [&](const std::string&) { parse_pdim(in, c); }},
      {"TRNX", [&](const std::string&) { parse_trn(in, 0, c); }},
      {"TRNY", [&](const std::string&) { parse_trn(in, 1, c); }},
      {"TRNZ", [&](const std::string&) { parse_trn(in, 2, c); }},
      {"OBST", [&](const std::string&) { parse_obst(in, c); }},
      {"VENT", [&](const std::string&) { parse_vent(in, c); }},
      {"XYZ",
       [&](const std::string&) {
         std::string f;
         one_line(f, "XYZ file name");
         c.xyz_files.push_back((std::filesystem::path(c.directory) / f).string());
       }},
      {"SLCF", [&](const std::string& head) { parse_slice(in, head, false, c); }},
      {"SLCC", [&](const std::string& head) { parse_slice(in, head, true, c); }},
      {"SMOKF3D", [&](const std::string& head) { parse_smoke3d(in, head, true, c); }},
      {"SMOKG3D", [&](const std::string& head) { parse_smoke3d(in, head, true, c); }},
      {"SMOKE3D", [&](const std::string& head) { parse_smoke3d(in, head, false, c); }},
      {"PL3D", [&](const std::string& head) { parse_plot3d(in, head, c); }},
      {"BNDF", [&](const std::string& head) { parse_boundary(in, head, false, c); }},
      {"BNDC", [&](const std::string& head) { parse_boundary(in, head, true, c); }},
  };

  while (!in.at_end()) {
    const std::string line = in.next("a keyword");
    if (line.empty() || line[0] == ' ' || line[0] == '\t') continue;
    const auto t = tokens(line);
    if (t.empty()) continue;  // a comment-only line ("! ..."): no keyword (found by fuzzing)
    const auto p = parsers.find(t.front());
    if (p != parsers.end()) p->second(line);
  }
  if (c.meshes.empty()) in.fail_at("no GRID entry: not an FDS Smokeview file?", 0);
  finish_geometry(in, c);

  // Vent IDs from the input file, when it lies next to the .smv (ordinal k = k-th &VENT).
  if (!c.input_file.empty()) {
    const auto ids = read_vent_ids((std::filesystem::path(c.directory) / c.input_file).string());
    for (Mesh& m : c.meshes)
      for (Vent& v : m.vents)
        if (!v.exterior_patch && v.ordinal >= 1 && v.ordinal <= int(ids.size())) v.id = ids[std::size_t(v.ordinal - 1)];
  }
  return c;
}

}  // namespace vst::mesh::fds
