#include "projection/svg_plot.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "projection/tone_map.h"

namespace vst::projection {
namespace {

std::string hex(double r, double g, double b) {
  char buf[8];
  auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 255.0))); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(r), byte(g), byte(b));
  return buf;
}

// Heat: piecewise linear in sRGB through four stops, luminance rising with f.
std::string heat(double f) {
  static constexpr std::array<std::array<double, 3>, 4> stops{
      {{103, 0, 31}, {214, 47, 39}, {253, 174, 97}, {255, 255, 191}}};
  const double x = std::clamp(f, 0.0, 1.0) * double(stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double u = x - double(i);
  auto mix = [&](int c) { return stops[i][c] + u * (stops[i + 1][c] - stops[i][c]); };
  return hex(mix(0), mix(1), mix(2));
}

std::string stroke_attributes(const Svg::Stroke& s) {
  if (s.colour.empty()) return " stroke=\"none\"";
  std::string a = " stroke=\"" + s.colour + "\" stroke-width=\"" + svg_number(s.width) + "\"";
  if (!s.dash.empty()) a += " stroke-dasharray=\"" + s.dash + "\"";
  return a;
}

std::string point(glm::dvec2 p) { return svg_number(p.x) + "," + svg_number(p.y); }

}  // namespace

std::string svg_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string svg_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

ColourScale::ColourScale(double lo, double hi, bool log, Map map) : lo_(lo), hi_(hi), log_(log), map_(map) {
  if (!(hi > lo) || (log && !(lo > 0)))
    throw Error(ErrorCategory::Internal, "colour scale " + svg_number(lo) + " .. " + svg_number(hi) + " is empty");
}

ColourScale ColourScale::log_over(const std::vector<double>& values, int decades, Map map) {
  double hi = 0, lo = std::numeric_limits<double>::infinity();
  for (double v : values)
    if (std::isfinite(v) && v > 0) hi = std::max(hi, v), lo = std::min(lo, v);
  if (hi <= 0) return ColourScale(0.1, 10, true, map);
  const double top = std::ceil(std::log10(hi));
  const double span = std::clamp(top - std::floor(std::log10(lo)), 1.0, double(std::max(decades, 1)));
  return ColourScale(std::pow(10.0, top - span), std::pow(10.0, top), true, map);
}

double ColourScale::fraction(double v) const {
  if (std::isnan(v)) return v;
  double f = 0;
  if (log_) f = v > 0 ? (std::log10(v) - std::log10(lo_)) / (std::log10(hi_) - std::log10(lo_)) : 0.0;
  else f = (v - lo_) / (hi_ - lo_);
  return std::clamp(f, 0.0, 1.0);
}

std::string ColourScale::colour(double v) const {
  const double f = fraction(v);
  if (std::isnan(f)) return kNoValueColour;
  if (map_ == Map::Heat) return heat(f);
  const auto c = turbo(f);
  return hex(c[0], c[1], c[2]);
}

std::vector<double> ColourScale::ticks() const {
  std::vector<double> t;
  if (log_) {
    for (int e = int(std::lround(std::log10(lo_))); e <= int(std::lround(std::log10(hi_))); ++e) t.push_back(std::pow(10.0, e));
    if (t.empty() || t.front() > lo_ * (1 + 1e-9)) t.insert(t.begin(), lo_);
    if (t.back() < hi_ * (1 - 1e-9)) t.push_back(hi_);
    return t;
  }
  for (int i = 0; i <= 5; ++i) t.push_back(lo_ + (hi_ - lo_) * i / 5.0);
  return t;
}

Svg::Svg(double width, double height) : w_(width), h_(height) {}

void Svg::line(glm::dvec2 a, glm::dvec2 b, const Stroke& s) {
  body_ << "<line x1=\"" << svg_number(a.x) << "\" y1=\"" << svg_number(a.y) << "\" x2=\"" << svg_number(b.x) << "\" y2=\"" <<
      svg_number(b.y) << "\"" << stroke_attributes(s) << "/>\n";
}

void Svg::polyline(const std::vector<glm::dvec2>& pts, const Stroke& s) {
  if (pts.size() < 2) return;
  body_ << "<polyline fill=\"none\" points=\"";
  for (std::size_t i = 0; i < pts.size(); ++i) body_ << (i ? " " : "") << point(pts[i]);
  body_ << "\"" << stroke_attributes(s) << "/>\n";
}

void Svg::circle(glm::dvec2 c, double r, const std::string& fill, const Stroke& s) {
  body_ << "<circle cx=\"" << svg_number(c.x) << "\" cy=\"" << svg_number(c.y) << "\" r=\"" << svg_number(r) << "\" fill=\"" <<
      fill << "\"" << stroke_attributes(s) << "/>\n";
}

void Svg::rect(glm::dvec2 corner, glm::dvec2 size, const std::string& fill, const Stroke& s) {
  body_ << "<rect x=\"" << svg_number(corner.x) << "\" y=\"" << svg_number(corner.y) << "\" width=\"" << svg_number(size.x) <<
      "\" height=\"" << svg_number(size.y) << "\" fill=\"" << fill << "\"" << stroke_attributes(s) << "/>\n";
}

void Svg::text(glm::dvec2 at, const std::string& s, double size, const std::string& anchor, bool bold,
               const std::string& colour) {
  body_ << "<text x=\"" << svg_number(at.x) << "\" y=\"" << svg_number(at.y) << "\" font-size=\"" << svg_number(size) << "\"";
  if (anchor != "start") body_ << " text-anchor=\"" << anchor << "\"";
  if (bold) body_ << " font-weight=\"bold\"";
  if (colour != "#000000") body_ << " fill=\"" << colour << "\"";
  body_ << ">" << svg_escape(s) << "</text>\n";
}

void Svg::cross(glm::dvec2 c, double r, const Stroke& s) {
  line(c + glm::dvec2(-r, -r), c + glm::dvec2(r, r), s);
  line(c + glm::dvec2(-r, r), c + glm::dvec2(r, -r), s);
}

void Svg::legend(glm::dvec2 corner, glm::dvec2 size, const ColourScale& scale, const std::string& title) {
  // 32 bands from the bottom (lo) up, each in the colour of its midpoint.
  constexpr int kBands = 32;
  const double step = size.y / kBands;
  for (int i = 0; i < kBands; ++i) {
    const double f = (i + 0.5) / kBands;
    const double v = scale.log() ? scale.lo() * std::pow(scale.hi() / scale.lo(), f) : scale.lo() + f * (scale.hi() - scale.lo());
    rect({corner.x, corner.y + size.y - (i + 1) * step}, {size.x, step + 0.5}, scale.colour(v));
  }
  rect(corner, size, "none", {"#000000", 0.5, ""});
  for (double t : scale.ticks()) {
    const double y = corner.y + size.y * (1 - scale.fraction(t));
    line({corner.x + size.x, y}, {corner.x + size.x + 4, y}, {"#000000", 0.5, ""});
    text({corner.x + size.x + 6, y + 4}, svg_number(t), 10);
  }
  text({corner.x, corner.y - 8}, title, 11, "start", true);
}

std::string Svg::str() const {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\""
    << svg_number(w_) << "\" height=\"" << svg_number(h_) << "\" viewBox=\"0 0 " << svg_number(w_) << ' ' << svg_number(h_)
    << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << body_.str() << "</svg>\n";
  return o.str();
}

TimeAxes::TimeAxes(glm::dvec2 corner, glm::dvec2 size, std::pair<double, double> t, std::pair<double, double> y, bool log_y)
    : c_(corner), s_(size), t_lo_(t.first), t_hi_(t.second), y_lo_(y.first), y_hi_(y.second), log_(log_y) {
  if (!(t_hi_ > t_lo_)) t_lo_ -= 0.5, t_hi_ = t_lo_ + 1;  // a single frame: one point in the middle
  if (log_ && !(y_lo_ > 0)) y_lo_ = y_hi_ > 0 ? y_hi_ / 10 : 0.1;
  if (!(y_hi_ > y_lo_)) y_hi_ = log_ ? y_lo_ * 10 : y_lo_ + 1;
}

TimeAxes TimeAxes::fit(glm::dvec2 corner, glm::dvec2 size, std::pair<double, double> t, const std::vector<double>& ys) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, pos_lo = lo;
  for (double y : ys)
    if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y), pos_lo = y > 0 ? std::min(pos_lo, y) : pos_lo;
  if (!std::isfinite(lo)) return TimeAxes(corner, size, t, {0, 1}, false);
  const bool log = std::isfinite(pos_lo) && hi / pos_lo > 10;
  if (log) return TimeAxes(corner, size, t, {std::pow(10.0, std::floor(std::log10(pos_lo))), std::pow(10.0, std::ceil(std::log10(hi)))}, true);
  // From 0 (or below) to a whole number of round steps (1, 2 or 5 times a power of ten, four
  // or so steps) above the largest value, so the tick labels read as round numbers.
  const double base = std::min(0.0, lo), span = std::max(hi - base, std::max(std::abs(hi), 1e-12) * 0.1);
  const double raw = span / 4, decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double step = raw <= decade ? decade : raw <= 2 * decade ? 2 * decade : raw <= 5 * decade ? 5 * decade : 10 * decade;
  TimeAxes axes(corner, size, t, {std::floor(base / step) * step, std::ceil(hi * 1.05 / step) * step}, false);
  axes.y_step_ = step;
  return axes;
}

void TimeAxes::hline(Svg& svg, double y, const Svg::Stroke& s) const {
  const glm::dvec2 a = at(t_lo_, y);
  svg.line(a, {c_.x + s_.x, a.y}, s);
}

glm::dvec2 TimeAxes::at(double t, double y) const {
  const double ft = std::clamp((t - t_lo_) / (t_hi_ - t_lo_), 0.0, 1.0);
  double fy = 0;
  if (log_) fy = y > 0 ? (std::log10(y) - std::log10(y_lo_)) / (std::log10(y_hi_) - std::log10(y_lo_)) : 0.0;
  else fy = (y - y_lo_) / (y_hi_ - y_lo_);
  if (std::isnan(fy)) fy = 0;
  if (std::isinf(y)) fy = y > 0 ? 1 : 0;
  return {c_.x + s_.x * ft, c_.y + s_.y * (1 - std::clamp(fy, 0.0, 1.0))};
}

void TimeAxes::draw(Svg& svg, const std::string& title, const std::string& y_unit) const {
  svg.rect(c_, s_, "none", {"#888888", 1, ""});
  svg.text({c_.x, c_.y - 6}, title, 11, "start", true);
  std::vector<double> ys;
  if (log_)
    for (double e = std::log10(y_lo_); e <= std::log10(y_hi_) + 1e-9; e += 1) ys.push_back(std::pow(10.0, e));
  else {
    // At the round step where fit() chose one (at most a dozen ticks), else at quarters.
    const double step = y_step_ > 0 && (y_hi_ - y_lo_) / y_step_ <= 12 ? y_step_ : (y_hi_ - y_lo_) / 4;
    for (int i = 0; y_lo_ + i * step <= y_hi_ + 1e-9 * step; ++i) {
      const double y = y_lo_ + i * step;
      ys.push_back(std::abs(y) < 1e-9 * step ? 0.0 : y);
    }
  }
  for (double y : ys) {
    const glm::dvec2 p = at(t_lo_, y);
    svg.line(p, {c_.x + s_.x, p.y}, {"#dddddd", 0.5, ""});
    svg.text({p.x - 4, p.y + 4}, svg_number(y), 10, "end");
  }
  svg.text({c_.x - 4, c_.y + s_.y + 28}, y_unit, 10, "end");
  for (int i = 0; i <= 4; ++i) {
    const double t = t_lo_ + (t_hi_ - t_lo_) * i / 4.0;
    svg.text({at(t, y_lo_).x, c_.y + s_.y + 14}, svg_number(t), 10, "middle");
  }
  svg.text({c_.x + s_.x, c_.y + s_.y + 28}, "t (s)", 10, "end");
}

}  // namespace vst::projection
