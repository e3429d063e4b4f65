#pragma once
// A small SVG writer for the study report's figures (study_report.h): lines, polylines,
// circles, rectangles and text in user units (px), colour scales with their legends, and the
// axes of a time plot. Plain SVG 1.1 text, no dependency; every number is written with six
// significant digits so files diff cleanly.
//
// Colour scales (ColourScale):
// | map     | for                     | fraction f of a value v                       | colours            |
// |---------|-------------------------|-----------------------------------------------|--------------------|
// | Turbo   | illuminance (lx)        | (log10 v - log10 lo) / (log10 hi - log10 lo)  | Turbo (tone_map.h),|
// |         |                         | (log) or (v - lo) / (hi - lo) (linear)        | as the sensor maps |
// | Heat    | time of first failure   | as above                                      | dark red (early)   |
// |         | (s)                     |                                               | to pale yellow     |
// f is clamped to [0, 1] (v <= 0 on a log scale: 0); NaN has no colour (kNoValueColour).
// Heat's luminance rises with f, so an early failure reads darker in print as on screen.
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

namespace vst::projection {

inline constexpr const char* kNoValueColour = "#000000";  // NaN: no value (outside the fluid)
inline constexpr const char* kNeverColour = "#b0b0b0";    // grey: never fails

std::string svg_number(double v);           // six significant digits; "nan" / "inf" spelt out
std::string svg_escape(const std::string&);  // &, <, >, " as entities

class ColourScale {
public:
  enum class Map { Turbo, Heat };
  ColourScale(double lo, double hi, bool log, Map map);
  // Decade-aligned log scale over the finite positive values (hi = 10^ceil(log10 max), at most
  // `decades` decades, at least one); no such value: 0.1 .. 10.
  static ColourScale log_over(const std::vector<double>& values, int decades, Map map);

  double fraction(double v) const;      // f in [0, 1]; NaN stays NaN
  std::string colour(double v) const;   // "#rrggbb"; NaN: kNoValueColour
  double lo() const { return lo_; }
  double hi() const { return hi_; }
  bool log() const { return log_; }
  // Tick values: each decade (log) or five even steps (linear), lo and hi included.
  std::vector<double> ticks() const;

private:
  double lo_, hi_;
  bool log_;
  Map map_;
};

class Svg {
public:
  Svg(double width, double height);
  double width() const { return w_; }
  double height() const { return h_; }

  struct Stroke {
    std::string colour = "#000000";
    double width = 1;
    std::string dash;  // e.g. "4 3"; empty: solid
  };
  void line(glm::dvec2 a, glm::dvec2 b, const Stroke& s);
  void polyline(const std::vector<glm::dvec2>& pts, const Stroke& s);
  // fill "none" for an outline; stroke colour empty for none.
  void circle(glm::dvec2 c, double r, const std::string& fill, const Stroke& s = {"", 0, ""});
  void rect(glm::dvec2 corner, glm::dvec2 size, const std::string& fill, const Stroke& s = {"", 0, ""});
  // anchor: "start", "middle" or "end".
  void text(glm::dvec2 at, const std::string& s, double size = 11, const std::string& anchor = "start",
            bool bold = false, const std::string& colour = "#000000");
  // A cross (two lines) of half-size r: marks a failing point over its colour.
  void cross(glm::dvec2 c, double r, const Stroke& s);
  // A vertical colour bar at corner (width x height), low values at the bottom, a label per
  // tick on its right and `title` above it.
  void legend(glm::dvec2 corner, glm::dvec2 size, const ColourScale& scale, const std::string& title);
  std::string str() const;  // the whole document

private:
  double w_, h_;
  std::ostringstream body_;
};

// The axes of one time plot: a frame at corner (size), x linear in time t_lo..t_hi, y linear
// or log over y_lo..y_hi, with tick labels and a title. The mapping clamps values outside. A
// single time (t_lo == t_hi) sits in the middle of a one-second axis.
class TimeAxes {
public:
  TimeAxes(glm::dvec2 corner, glm::dvec2 size, std::pair<double, double> t, std::pair<double, double> y, bool log_y);
  // Log y when the finite positive values span more than a decade; the range covers them all.
  static TimeAxes fit(glm::dvec2 corner, glm::dvec2 size, std::pair<double, double> t, const std::vector<double>& ys);
  glm::dvec2 at(double t, double y) const;
  bool log_y() const { return log_; }
  std::pair<double, double> y_range() const { return {y_lo_, y_hi_}; }
  void draw(Svg& svg, const std::string& title, const std::string& y_unit) const;
  // A horizontal line across the frame at y (a limit).
  void hline(Svg& svg, double y, const Svg::Stroke& s) const;

private:
  glm::dvec2 c_, s_;
  double t_lo_, t_hi_, y_lo_, y_hi_;
  bool log_;
  double y_step_ = 0;  // linear ticks' spacing (fit()); 0: quarters of the range
};

}  // namespace vst::projection
