#include "core/solver_settings.h"

#include <array>

namespace vst {

namespace {

// Table order is the order the reader lists the accepted values in its error message.
constexpr std::array<Spelling<SolverMethod>, 5> kMethods{{{SolverMethod::Auto, "auto"},
                                                          {SolverMethod::Zone, "zone"},
                                                          {SolverMethod::Dom, "dom"},
                                                          {SolverMethod::MonteCarlo, "montecarlo"},
                                                          {SolverMethod::None, "none"}}};
constexpr std::array<Spelling<BandMode>, 3> kBands{
    {{BandMode::Rgb, "rgb"}, {BandMode::Grey, "grey"}, {BandMode::Spectral, "spectral"}}};
constexpr std::array<Spelling<DomScheme>, 2> kSchemes{{{DomScheme::Step, "step"}, {DomScheme::Exponential, "exponential"}}};
constexpr std::array<Spelling<DomAcceleration>, 2> kAccelerations{
    {{DomAcceleration::Gmres, "gmres"}, {DomAcceleration::None, "none"}}};
constexpr std::array<Spelling<DirectGather>, 2> kDirectGather{
    {{DirectGather::Deterministic, "deterministic"}, {DirectGather::MonteCarlo, "montecarlo"}}};

template <class E, std::size_t N>
const char* name_in(const std::array<Spelling<E>, N>& table, E v) {
  for (const auto& s : table)
    if (s.value == v) return s.name;
  require(false, "solver_settings: an enum value without a spelling");
  return "";
}

// Decimal digits [from, to) of s as an int; nullopt if empty, longer than 6 digits or not digits.
std::optional<int> whole_number(std::string_view s, std::size_t from, std::size_t to) {
  if (from >= to || to > s.size() || to - from > 6) return std::nullopt;
  int v = 0;
  for (std::size_t i = from; i < to; ++i) {
    if (s[i] < '0' || s[i] > '9') return std::nullopt;
    v = v * 10 + (s[i] - '0');
  }
  return v;
}

}  // namespace

template <>
std::span<const Spelling<SolverMethod>> spellings<SolverMethod>() {
  return kMethods;
}
template <>
std::span<const Spelling<BandMode>> spellings<BandMode>() {
  return kBands;
}
template <>
std::span<const Spelling<DomScheme>> spellings<DomScheme>() {
  return kSchemes;
}
template <>
std::span<const Spelling<DomAcceleration>> spellings<DomAcceleration>() {
  return kAccelerations;
}
template <>
std::span<const Spelling<DirectGather>> spellings<DirectGather>() {
  return kDirectGather;
}

const char* to_string(SolverMethod m) { return name_in(kMethods, m); }
const char* to_string(BandMode b) { return name_in(kBands, b); }
const char* to_string(DomScheme s) { return name_in(kSchemes, s); }
const char* to_string(DomAcceleration a) { return name_in(kAccelerations, a); }
const char* to_string(DirectGather d) { return name_in(kDirectGather, d); }

double QuadratureSpec::nominal_directions() const {
  switch (family) {
    case Family::LevelSymmetric: return double(order) * (order + 2);
    case Family::Thurgood: return 8.0 * order * order;
    case Family::PolarAzimuthal: return double(n_theta) * n_phi;
    case Family::Fds: return double(order);
  }
  return 0;
}

std::optional<QuadratureSpec> try_parse_quadrature(std::string_view q) {
  using F = QuadratureSpec::Family;
  QuadratureSpec s;
  s.order = 0;
  if (q.starts_with("FVM")) {
    const auto x = q.find('x', 3);
    if (x == std::string_view::npos) return std::nullopt;
    const auto a = whole_number(q, 3, x), b = whole_number(q, x + 1, q.size());
    if (!a || !b || *a < 2 || *a > 64 || *a % 2 != 0 || *b < 4 || *b > 256 || *b % 4 != 0) return std::nullopt;
    s.family = F::PolarAzimuthal;
    s.n_theta = *a;
    s.n_phi = *b;
    return s;
  }
  if (q.starts_with("FDS")) {
    const auto n = whole_number(q, 3, q.size());
    if (!n || *n < 8 || *n > 10000) return std::nullopt;
    s.family = F::Fds;
    s.order = *n;
    return s;
  }
  if (q.starts_with("S")) {
    const auto n = whole_number(q, 1, q.size());
    if (!n || *n < 2 || *n > 16 || *n % 2 != 0) return std::nullopt;
    s.family = F::LevelSymmetric;
    s.order = *n;
    return s;
  }
  if (q.starts_with("T")) {
    const auto n = whole_number(q, 1, q.size());
    if (!n || *n < 1 || *n > 20) return std::nullopt;
    s.family = F::Thurgood;
    s.order = *n;
    return s;
  }
  return std::nullopt;
}

QuadratureSpec parse_quadrature(std::string_view name, const SourceLocation& where) {
  if (auto q = try_parse_quadrature(name)) return *q;
  throw Error(ErrorCategory::CaseFile,
              "quadrature '" + std::string(name) +
                  "': expected S2..S16 (even), T1..T20, FVM<a>x<b> (a even 2..64, b a multiple of 4 up to 256) "
                  "or FDS<n> (n 8..10000)",
              where);
}

std::string to_string(const QuadratureSpec& q) {
  using F = QuadratureSpec::Family;
  const char* prefix = q.family == F::LevelSymmetric ? "S"
      : q.family == F::Thurgood                      ? "T"
      : q.family == F::Fds                           ? "FDS"
                                                     : "FVM";
  // Reserved and appended piecewise: GCC 12 -O3 warns (-Wrestrict, a false positive) on
  // "S" + std::to_string(..) and on assigning a short literal.
  std::string s;
  s.reserve(24);
  s.append(prefix);
  if (q.family == F::PolarAzimuthal) {
    s.append(std::to_string(q.n_theta));
    s.push_back('x');
    s.append(std::to_string(q.n_phi));
  } else {
    s.append(std::to_string(q.order));
  }
  return s;
}

}  // namespace vst
