#include "projection/lighting_study.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "projection/gather.h"
#include "projection/route_light.h"
#include "projection/sampling.h"

namespace vst::projection {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// min, mean, max of the finite values (null in JSON when there are none).
Json stats_json(const std::vector<double>& E) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, sum = 0;
  std::size_t n = 0;
  for (double v : E)
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v), sum += v, ++n;
  if (n == 0) return Json::object().set("min", nullptr).set("mean", nullptr).set("max", nullptr);
  return Json::object().set("min", lo).set("mean", sum / double(n)).set("max", hi);
}

void csv_rows(std::ostringstream& o, const std::string& kind, const std::string& name, const std::vector<EvalPoint>& pts,
              const PointIlluminance& E) {
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const EvalPoint& p = pts[i];
    const char* role = kind == "area" ? "area" : p.centre ? "centre" : "band";
    o << kind << ',' << name << ',' << p.segment << ',' << role << ',' << number(p.s) << ',' << number(p.offset) << ','
      << number(p.x.x) << ',' << number(p.x.y) << ',' << number(p.x.z) << ',' << number(E.direct[i]) << ','
      << number(E.total[i]) << '\n';
  }
}

void keep(std::vector<PointSample>& out, const std::string& kind, const std::string& name,
          const std::vector<EvalPoint>& pts, const PointIlluminance& E, glm::dvec2 cell) {
  for (std::size_t i = 0; i < pts.size(); ++i) out.push_back({kind, name, pts[i], cell, E.direct[i], E.total[i]});
}

}  // namespace

LightingStudy::LightingStudy(const Case& c, const mesh::TetMesh& mesh, const solver::Solution* solution, bool reference,
                             const optics::BandSet& bands, const SurfaceShading& surfaces,
                             const mesh::TetWalker& walker, const std::vector<SignInfo>& signs,
                             std::vector<std::string>& notes)
    : c_(c), bands_(bands) {
  if (c.routes.empty() && c.areas.empty()) return;
  if (!bands.photometric()) {
    notes.push_back("emergency-lighting rules left out: grey (thermal) band set has no photometry");
    return;
  }
  for (const Route& r : c.routes) {
    routes_.push_back(route_points(r));
    if (r.width > 2)
      notes.push_back("route '" + r.name + "': " + number(r.width) +
                      " m wide; EN 1838:2013 4.2 states its rule for routes up to 2 m (wider ones as 2 m strips or "
                      "as an open area): judged as one route");
  }
  for (const Area& a : c.areas) areas_.push_back(area_points(a));
  guidance_.emplace(c, mesh, surfaces, walker, signs, notes);
  if (guidance_->empty()) guidance_.reset();
  bool all_on = true;
  for (const Light& l : c.lights) {
    const bool on = c.rules.mode == RuleSettings::Mode::All || l.emergency;
    all_on = all_on && on;
    if (on) lights_on_.push_back(l.name);
  }
  if (!all_on) {
    Case emergency = c;
    emergency.lights.clear();
    for (const Light& l : c.lights)
      if (l.emergency) emergency.lights.push_back(l);
    emergency_lights_ = std::make_unique<direct::SceneLights>(direct::SceneLights::from_case(emergency, bands, mesh));
  }
  const bool solved = solution && !solution->empty() && !reference;
  total_ = solved && all_on;
  indirect_ = total_ ? "solution"
      : !solved      ? std::string("left out: no stored solution (") +
          (reference ? "[solver] method = \"montecarlo\"" : "no solver run") + "), so E_total is not available"
                : "left out: the solution was solved with every light on and [rules] mode = \"emergency\" turns the "
                  "mains lights off; E_total is not available (solve a case whose only lights are the emergency ones)";
  if (!total_) notes.push_back("emergency-lighting rules: indirect light " + indirect_ + "; rules judged on direct light");
  if (guidance_ && emergency_lights_)
    notes.push_back("sign guidance in emergency mode: surrounds lit by the emergency luminaires' direct light "
                    "(stochastic shadow rays, fixed seeds)" + std::string(total_ ? " and the solution" : ""));
}

LightingStudy::FrameResult LightingStudy::evaluate(const LightingFrame& f) const {
  const auto start = std::chrono::steady_clock::now();
  FrameResult out;
  std::optional<direct::DirectLight> emergency;
  RouteLightScene scene;
  scene.walker = f.gather.walker;
  scene.grid = c_.rules.indirect_grid;
  scene.direct = f.gather.direct;
  if (emergency_lights_) {
    if (!emergency_lights_->empty())
      emergency.emplace(*f.gather.walker, *f.gather.medium, *emergency_lights_, f.direct);
    scene.direct = emergency ? &*emergency : nullptr;
  }
  std::optional<Gatherer> gatherer;
  if (total_) {
    GatherScene g = f.gather;
    g.skip_region_emission = true;  // the signs' light is in the direct part
    gatherer.emplace(g);
    scene.indirect = &*gatherer;
  }
  std::ostringstream csv;
  csv << "# vst emergency-lighting evaluation points, " << f.label << "\n";
  csv << "# E_direct_lux: direct illuminance (lx) on the horizontal plane (normal +z) from the luminaires on ([rules] "
         "mode = \""
      << (c_.rules.mode == RuleSettings::Mode::All ? "all" : "emergency") << "\"); E_total_lux: direct + indirect ("
      << indirect_ << "); nan = outside the fluid or not available\n";
  csv << "# segment: polyline segment of a route (-1 in an area); role: centre (centre line), band (central band), "
         "area; s_m: arc length, offset_m: distance left of the centre line; x, y, z in m\n";
  csv << "kind,target,segment,role,s_m,offset_m,x,y,z,E_direct_lux,E_total_lux\n";
  Json targets = Json::array();
  auto record = [&](const std::string& kind, const std::string& name, const PointIlluminance& E) {
    targets.push(Json::object()
                     .set("kind", kind)
                     .set("target", name)
                     .set("points", std::uint64_t(E.direct.size()))
                     .set("points_outside", std::uint64_t(E.outside))
                     .set("E_direct", stats_json(E.direct))
                     .set("E_total", stats_json(E.total)));
  };
  auto add = [&](std::vector<RuleRow> rows) {
    for (RuleRow& r : rows) {
      r.frame = f.index;
      r.time = f.time;
      out.rows.push_back(std::move(r));
    }
  };
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& r = c_.routes[i];
    const PointIlluminance E = illuminance_at(routes_[i].points, scene, bands_, mix_seed(name_hash(r.name), f.index));
    csv_rows(csv, "route", r.name, routes_[i].points, E);
    record("route", r.name, E);
    keep(out.samples, "route", r.name, routes_[i].points, E, glm::dvec2(0));
    add(route_rules(r, routes_[i], E.direct, "direct", total_, c_.rules));
    if (total_) add(route_rules(r, routes_[i], E.total, "total", total_, c_.rules));
  }
  for (std::size_t i = 0; i < areas_.size(); ++i) {
    const Area& a = c_.areas[i];
    const PointIlluminance E = illuminance_at(areas_[i].points, scene, bands_, mix_seed(name_hash(a.name), f.index));
    csv_rows(csv, "area", a.name, areas_[i].points, E);
    record("area", a.name, E);
    const AreaPoints& ap = areas_[i];
    keep(out.samples, "area", a.name, ap.points, E,
         glm::dvec2((a.hi.x - a.lo.x - 2 * ap.border) / ap.n_x, (a.hi.y - a.lo.y - 2 * ap.border) / ap.n_y));
    add(area_rules(a, areas_[i], E.direct, "direct", total_, c_.rules));
    if (total_) add(area_rules(a, areas_[i], E.total, "total", total_, c_.rules));
  }
  if (guidance_) {
    // The signs as the views see them, with the luminaires of the mode on (emergency: their own
    // direct engine, no mains light in the surround) and the solution only where it holds.
    GatherScene g = f.gather;
    if (emergency_lights_) {
      g.direct = scene.direct;
      g.view_direct = nullptr;
    }
    if (!total_) g.solution = nullptr;
    out.guidance = guidance_->evaluate(g, bands_, f.criteria, f.index, f.time, f.label);
    add(guidance_->rule_rows(*out.guidance, f.index, total_ ? "total" : "direct"));
  }
  out.points_csv = csv.str();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.record = Json::object()
                   .set("frame", std::uint64_t(f.index))
                   .set("time_s", f.time)
                   .set("seconds", seconds)
                   .set("targets", targets);
  return out;
}

Json LightingStudy::record(const std::vector<Json>& frames, const std::vector<RuleRow>& rows,
                           const std::vector<std::optional<double>>& first_fail,
                           const std::vector<std::string>& points_csv,
                           const std::vector<GuidanceFrame>& guidance) const {
  Json sets = Json::array(), on = Json::array(), routes = Json::array(), areas = Json::array(), fr = Json::array(),
       rr = Json::array(), csvs = Json::array();
  if (c_.rules.en1838) sets.push("EN1838");
  if (c_.rules.nfpa101) sets.push("NFPA101");
  for (const std::string& n : lights_on_) on.push(n);
  for (std::size_t i = 0; i < routes_.size(); ++i) {
    const Route& r = c_.routes[i];
    routes.push(Json::object()
                    .set("route", r.name)
                    .set("exit", r.exit)
                    .set("length_m", routes_[i].length)
                    .set("width_m", r.width)
                    .set("segments", std::uint64_t(routes_[i].segment_length.size()))
                    .set("points", std::uint64_t(routes_[i].points.size()))
                    .set("band_lines", routes_[i].band_lines)
                    .set("height_m", r.height));
  }
  for (std::size_t i = 0; i < areas_.size(); ++i) {
    const Area& a = c_.areas[i];
    Json j = Json::object()
                 .set("area", a.name)
                 .set("kind", a.kind == Area::Kind::Open ? "open" : "high_risk")
                 .set("border_m", areas_[i].border)
                 .set("grid", Json(Json::Array{Json(areas_[i].n_x), Json(areas_[i].n_y)}))
                 .set("height_m", a.height);
    if (a.kind == Area::Kind::HighRisk) j.set("task_illuminance_lx", a.task_illuminance);
    areas.push(j);
  }
  for (const Json& j : frames) fr.push(j);
  for (const std::string& s : points_csv) csvs.push(s);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RuleRow& r = rows[i];
    rr.push(Json::object()
                .set("rule", r.rule)
                .set("set", r.set)
                .set("clause", r.clause)
                .set("kind", r.kind)
                .set("target", r.target)
                .set("exit", r.exit)
                .set("segment", r.segment)
                .set("light", r.light)
                .set("of_record", r.of_record)
                .set("frame", std::uint64_t(r.frame))
                .set("time_s", r.time)
                .set("points", std::uint64_t(r.points))
                .set("value", r.value)
                .set("relation", r.at_least ? ">=" : "<=")
                .set("limit", r.limit)
                .set("margin", r.margin)
                .set("pass", r.pass)
                .set("first_fail_time_s", first_fail[i] ? Json(*first_fail[i]) : Json(nullptr)));
  }
  return Json::object()
      .set("mode", c_.rules.mode == RuleSettings::Mode::All ? "all" : "emergency")
      .set("sets", sets)
      .set("lights_on", on)
      .set("illuminance", "horizontal, normal +z; E_direct: direct light of the luminaires on; E_total: direct + indirect")
      .set("indirect", indirect_)
      .set("indirect_directions", c_.rules.indirect_grid * c_.rules.indirect_grid)
      .set("routes", routes)
      .set("areas", areas)
      .set("points_csv", csvs)
      .set("rules_csv", "lighting/rules.csv")
      .set("frames", fr)
      .set("rules", rr)
      .set("guidance", guidance_ ? guidance_->record(guidance) : Json(nullptr));
}

}  // namespace vst::projection
