#include "projection/lighting_rules.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

namespace vst::projection {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// EN 1838:2013 and NFPA 101 limits (lighting_rules.h).
constexpr double kEnCentreLine = 1.0;    // lx, 4.2
constexpr double kEnCentralBand = 0.5;   // lx, 4.2
constexpr double kEnRouteRatio = 40;     // -, 4.2
constexpr double kEnOpenMin = 0.5;       // lx, 4.3
constexpr double kEnOpenRatio = 40;      // -, 4.3
constexpr double kEnTaskFraction = 0.1;  // -, 4.4: of the task's maintained illuminance
constexpr double kEnTaskFloor = 15;      // lx, 4.4
constexpr double kEnTaskRatio = 10;      // -, 4.4
constexpr double kNfpaAverage = 10.8;    // lx, 7.9.2.1.1 (1 ft-candle)
constexpr double kNfpaMin = 1.1;         // lx, 7.9.2.1.1 (0.1 ft-candle)
constexpr double kNfpaRatio = 40;        // -, 7.9.2.1.3

struct Stats {
  std::size_t n = 0;
  double min = kNan, max = kNan, mean = kNan;
  double ratio() const { return n == 0 ? kNan : min > 0 ? max / min : kInf; }
};

template <class Pick>
Stats stats(const std::vector<EvalPoint>& pts, const std::vector<double>& E, Pick&& pick) {
  Stats s;
  double lo = kInf, hi = -kInf, sum = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pick(pts[i]) || !std::isfinite(E[i])) continue;
    ++s.n;
    lo = std::min(lo, E[i]);
    hi = std::max(hi, E[i]);
    sum += E[i];
  }
  if (s.n == 0) return s;
  s.min = lo;
  s.max = hi;
  s.mean = sum / double(s.n);
  return s;
}

// The fields every row of one target, frame and light shares.
struct RowBase {
  std::string kind, target, exit, light;
  int segment = -1;
  bool total_available = false;
};

RuleRow make_row(const RowBase& b, const char* set, const char* clause, const char* rule, double value, double limit,
                 bool at_least, std::size_t points) {
  RuleRow r;
  r.rule = rule;
  r.set = set;
  r.clause = clause;
  r.kind = b.kind;
  r.target = b.target;
  r.exit = b.exit;
  r.segment = b.segment;
  r.light = b.light;
  r.of_record = r.set == "EN1838" ? b.light == "direct" : (b.light == "total" || !b.total_available);
  r.value = value;
  r.limit = limit;
  r.at_least = at_least;
  r.points = points;
  if (std::isnan(value)) {
    r.margin = kNan;
    r.pass = false;
  } else {
    r.margin = at_least ? value / limit : (value > 0 ? limit / value : kInf);
    if (std::isinf(value)) r.margin = 0;
    r.pass = at_least ? value >= limit : value <= limit;
  }
  return r;
}

// NFPA 101 7.9.2.1.1 and 7.9.2.1.3 on one set of points.
void nfpa_rows(const RowBase& b, const Stats& s, std::vector<RuleRow>& out) {
  out.push_back(make_row(b, "NFPA101", "NFPA 101 7.9.2.1.1", "average", s.mean, kNfpaAverage, true, s.n));
  out.push_back(make_row(b, "NFPA101", "NFPA 101 7.9.2.1.1", "minimum", s.min, kNfpaMin, true, s.n));
  out.push_back(make_row(b, "NFPA101", "NFPA 101 7.9.2.1.3", "uniformity_max_min", s.ratio(), kNfpaRatio, false, s.n));
}

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

std::vector<RuleRow> route_rules(const Route& route, const RoutePoints& rp, const std::vector<double>& E,
                                 const std::string& light, bool total_available, const RuleSettings& rules) {
  std::vector<RuleRow> out;
  // Every segment on its own points (both ends), then the whole route (each station once).
  auto judge = [&](int seg) {
    const RowBase b{"route", route.name, route.exit, light, seg, total_available};
    auto in = [&](const EvalPoint& p) { return seg < 0 ? !p.repeat : p.segment == seg; };
    const Stats centre = stats(rp.points, E, [&](const EvalPoint& p) { return in(p) && p.centre; });
    const Stats band = stats(rp.points, E, in);
    if (rules.en1838) {
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.2", "centre_line_min", centre.min, kEnCentreLine, true, centre.n));
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.2", "central_band_min", band.min, kEnCentralBand, true, band.n));
      out.push_back(
          make_row(b, "EN1838", "EN 1838:2013 4.2", "uniformity_max_min", centre.ratio(), kEnRouteRatio, false, centre.n));
    }
    if (rules.nfpa101) nfpa_rows(b, centre, out);
  };
  for (int seg = 0; seg < int(rp.segment_length.size()); ++seg) judge(seg);
  judge(-1);
  return out;
}

std::vector<RuleRow> area_rules(const Area& area, const AreaPoints& ap, const std::vector<double>& E,
                                const std::string& light, bool total_available, const RuleSettings& rules) {
  std::vector<RuleRow> out;
  const RowBase b{"area", area.name, "", light, -1, total_available};
  const Stats s = stats(ap.points, E, [](const EvalPoint&) { return true; });
  const bool open = area.kind == Area::Kind::Open;
  if (rules.en1838) {
    if (open) {
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.3", "minimum", s.min, kEnOpenMin, true, s.n));
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.3", "uniformity_max_min", s.ratio(), kEnOpenRatio, false, s.n));
    } else {
      const double limit = std::max(kEnTaskFraction * area.task_illuminance, kEnTaskFloor);
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.4", "minimum", s.min, limit, true, s.n));
      out.push_back(make_row(b, "EN1838", "EN 1838:2013 4.4", "uniformity_max_min", s.ratio(), kEnTaskRatio, false, s.n));
    }
  }
  if (rules.nfpa101 && open) nfpa_rows(b, s, out);
  return out;
}

std::vector<std::optional<double>> first_failures(const std::vector<RuleRow>& rows) {
  using Key = std::tuple<std::string, std::string, std::string, std::string, int, std::string>;
  std::map<Key, double> first;
  auto key = [](const RuleRow& r) { return Key{r.rule, r.set, r.kind, r.target, r.segment, r.light}; };
  for (const RuleRow& r : rows) {
    if (r.pass) continue;
    auto [it, fresh] = first.emplace(key(r), r.time);
    if (!fresh) it->second = std::min(it->second, r.time);
  }
  std::vector<std::optional<double>> out;
  for (const RuleRow& r : rows) {
    auto it = first.find(key(r));
    out.push_back(it == first.end() ? std::nullopt : std::optional<double>(it->second));
  }
  return out;
}

std::vector<std::string> rules_summary(const std::vector<RuleRow>& rows,
                                       const std::vector<std::optional<double>>& first_fail) {
  // The worst frame of each rule of record, in the rows' order of first appearance.
  std::vector<std::size_t> worst;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RuleRow& r = rows[i];
    if (!r.of_record || r.segment != -1) continue;
    auto same = [&](std::size_t j) {
      const RuleRow& q = rows[j];
      return q.rule == r.rule && q.set == r.set && q.kind == r.kind && q.target == r.target;
    };
    auto it = std::find_if(worst.begin(), worst.end(), same);
    const double m = std::isnan(r.margin) ? -1 : r.margin;
    if (it == worst.end()) worst.push_back(i);
    else if (m < (std::isnan(rows[*it].margin) ? -1 : rows[*it].margin)) *it = i;
  }
  std::vector<std::string> out;
  for (std::size_t i : worst) {
    const RuleRow& r = rows[i];
    std::string segs;  // the route's failing segments at that frame
    for (const RuleRow& q : rows)
      if (q.kind == "route" && q.segment >= 0 && !q.pass && q.frame == r.frame && q.rule == r.rule && q.set == r.set &&
          q.target == r.target && q.light == r.light)
        segs += (segs.empty() ? "" : ", ") + std::to_string(q.segment);
    out.push_back(r.set + " " + r.rule + ", " + r.kind + " '" + r.target + "' (" + r.light + "): worst " + number(r.value) +
                  " " + (r.at_least ? ">=" : "<=") + " " + number(r.limit) + " at t = " + number(r.time) + " s, margin " +
                  number(r.margin) + (segs.empty() ? "" : " (failing segments: " + segs + ")") +
                  (first_fail[i] ? ", fails first at t = " + number(*first_fail[i]) + " s" : ", passes in every frame"));
  }
  return out;
}

std::string rules_csv(const std::vector<RuleRow>& rows, const std::vector<std::optional<double>>& first_fail) {
  std::ostringstream o;
  o << "# vst emergency-lighting rules: one line per rule, target, segment (-1: the whole route or area), light and "
       "frame\n";
  o << "# light: direct = uncollided light of the luminaires on (EN 1838 design basis), total = direct + indirect "
       "(the solution's interreflected and scattered light); of_record: the light the rule set judges\n";
  o << "# value and limit in lx (minimum, average) or - (uniformity_max_min = E_max/E_min; guidance = the share of centre-line points guided by a legible sign "
       "within its viewing distance, route_signs.h); margin = value/limit "
       "(minimum, average) or limit/value (ratio), >= 1 passes; first_fail_time_s: the earliest frame it fails\n";
  o << "rule,set,clause,kind,target,exit,segment,light,of_record,frame,time_s,points,value,relation,limit,margin,pass,"
       "first_fail_time_s\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RuleRow& r = rows[i];
    o << r.rule << ',' << r.set << ',' << r.clause << ',' << r.kind << ',' << r.target << ',' << r.exit << ',' << r.segment
      << ',' << r.light << ',' << (r.of_record ? "true" : "false") << ',' << r.frame << ',' << number(r.time) << ','
      << r.points << ',' << number(r.value) << ',' << (r.at_least ? ">=" : "<=") << ',' << number(r.limit) << ','
      << number(r.margin) << ',' << (r.pass ? "pass" : "fail") << ','
      << (i < first_fail.size() && first_fail[i] ? number(*first_fail[i]) : "") << '\n';
  }
  return o.str();
}

}  // namespace vst::projection
