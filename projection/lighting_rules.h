#pragma once
// Emergency-lighting rules on escape routes and areas (issue 18), per frame, from the
// illuminance at their evaluation points (route_points.h, route_light.h). Each rule gives a
// value, its limit, the margin (>= 1 passes) and pass / fail, per route segment, per route and
// per area; first_failures() the time each first fails over the frames.
//
// | set     | target    | rule               | value                          | limit              | clause              |
// |---------|-----------|--------------------|--------------------------------|--------------------|---------------------|
// | EN1838  | route     | centre_line_min    | E_min on the centre line       | >= 1 lx            | EN 1838:2013 4.2    |
// | EN1838  | route     | central_band_min   | E_min over the central band    | >= 0.5 lx          | EN 1838:2013 4.2    |
// |         |           |                    | (half the route's width)       |                    |                     |
// | EN1838  | route     | uniformity_max_min | E_max / E_min, centre line     | <= 40              | EN 1838:2013 4.2    |
// | EN1838  | open area | minimum            | E_min, 0.5 m border left out   | >= 0.5 lx          | EN 1838:2013 4.3    |
// | EN1838  | open area | uniformity_max_min | E_max / E_min, same points     | <= 40              | EN 1838:2013 4.3    |
// | EN1838  | high_risk | minimum            | E_min over the area            | >= max(0.1 E_task, | EN 1838:2013 4.4    |
// |         |           |                    |                                | 15 lx)             |                     |
// | EN1838  | high_risk | uniformity_max_min | E_max / E_min                  | <= 10              | EN 1838:2013 4.4    |
// | EN1838  | route     | guidance           | share of centre-line points    | >= 1 (all)         | EN 1838:2013 cl. 5, |
// |         |           |                    | guided by a legible sign       |                    | ISO 3864-1          |
// |         |           |                    | within Z h (route_signs.h;     |                    |                     |
// |         |           |                    | only with [[sign]]s)           |                    |                     |
// | NFPA101 | route,    | average            | E_mean (centre line / area)    | >= 10.8 lx (1 fc)  | NFPA 101 7.9.2.1.1  |
// |         | open area | minimum            | E_min                          | >= 1.1 lx (0.1 fc) | NFPA 101 7.9.2.1.1  |
// |         |           | uniformity_max_min | E_max / E_min                  | <= 40              | NFPA 101 7.9.2.1.3  |
//
// EN 1838 4.4 asks a high-risk task area's uniformity "not less than 0.1"; read here as
// E_min / E_max >= 0.1, i.e. E_max / E_min <= 10 (the 10:1 of the 1999 edition), the stricter
// reading (E_min / E_mean >= 0.1 is always met when E_min / E_max is). NFPA 101's values are
// its initial ones (7.9.2.1.2 lets them decline to 6.5 lx average and 0.65 lx minimum after 90
// minutes of battery operation; not judged). The clause numbers are those of EN 1838:2013 and
// NFPA 101 (2018, 2021 editions).
//
// margin: value / limit for a minimum or an average, limit / value for a ratio (>= 1 passes in
// both). E_min = 0 gives a ratio of +inf (margin 0, fail). A target with no point inside the
// fluid has value NaN and fails. Each rule is judged on both the direct and the total
// illuminance where the total exists (`light`); `of_record` marks the one the standard asks
// for: EN 1838 designs on direct light (EN 1838:2013 4.1: reflected light is not counted),
// NFPA 101 states illumination measured at floor level, so the total where it exists (else the
// direct, a lower bound).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/case.h"
#include "projection/route_points.h"

namespace vst::projection {

struct RuleRow {
  std::string rule, set, clause;  // see the table
  std::string kind, target;       // "route" or "area"; its name
  std::string exit;               // the route's exit ("" for an area)
  int segment = -1;               // polyline segment (points segment .. segment+1); -1: all of it
  std::string light;              // "direct" or "total"
  bool of_record = false;
  double value = 0, limit = 0;  // lx (minimum, average) or - (ratio)
  bool at_least = true;         // value >= limit passes; otherwise value <= limit
  double margin = 0;            // -
  bool pass = false;
  std::size_t points = 0;  // points with a value that entered it
  std::size_t frame = 0;   // medium frame index
  double time = 0;         // s
};

// The rows of one route (every segment, then the whole route) or one area, for one frame and
// one light (E per point as route_points.h orders them, NaN outside the fluid).
// total_available: whether a total is judged too (sets of_record for NFPA 101).
std::vector<RuleRow> route_rules(const Route& route, const RoutePoints& points, const std::vector<double>& E,
                                 const std::string& light, bool total_available, const RuleSettings& rules);
std::vector<RuleRow> area_rules(const Area& area, const AreaPoints& points, const std::vector<double>& E,
                                const std::string& light, bool total_available, const RuleSettings& rules);

// Per row, the earliest frame time at which the same rule (rule, set, target, segment, light)
// fails, over all rows given; nullopt where it never fails.
std::vector<std::optional<double>> first_failures(const std::vector<RuleRow>& rows);

// One line per rule of record on a whole route or area (segment -1), over all frames: its
// worst margin, where, and when it first fails; for the log ("the rule table").
std::vector<std::string> rules_summary(const std::vector<RuleRow>& rows,
                                       const std::vector<std::optional<double>>& first_fail);

// lighting/rules.csv: one line per row (all frames), with its first failure time.
std::string rules_csv(const std::vector<RuleRow>& rows, const std::vector<std::optional<double>>& first_fail);

}  // namespace vst::projection
