#pragma once
// The [solver] choices as types. The case reader (core/case.cpp) parses method, bands, scheme,
// acceleration and quadrature once into the enums and the QuadratureSpec below, so every
// consumer compares enums (a misspelt string comparison cannot compile) and an unknown value
// is refused at its file:line instead of silently becoming a default somewhere downstream.
// to_string gives back the case-file spelling: logs, metrics.json and the solution.h5
// attribute "method" store exactly the strings they stored before these types existed.
// docs/case-format.md ([solver]) documents the values.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/error.h"

namespace vst {

// "auto" (solver/stage/auto_method.h) is resolved to Zone or Dom before a solve.
enum class SolverMethod { Auto, Zone, Dom, MonteCarlo, None };  // "auto", "zone", "dom", "montecarlo", "none"
enum class BandMode { Rgb, Spectral, Grey };              // "rgb", "spectral", "grey"
enum class DomScheme { Step, Exponential };               // "step", "exponential" (solver/dom/sweep.h)
enum class DomAcceleration { Gmres, None };               // "gmres", "none" (plain source iteration)
enum class DirectGather { Deterministic, MonteCarlo };    // [projection] direct: "deterministic", "montecarlo"

// The case-file spellings of an enum, one table per enum (solver_settings.cpp): the reader
// parses with it and to_string prints with it, so each spelling is written down once.
template <class E>
struct Spelling {
  E value;
  const char* name;
};
template <class E>
std::span<const Spelling<E>> spellings();
template <>
std::span<const Spelling<SolverMethod>> spellings<SolverMethod>();
template <>
std::span<const Spelling<BandMode>> spellings<BandMode>();
template <>
std::span<const Spelling<DomScheme>> spellings<DomScheme>();
template <>
std::span<const Spelling<DomAcceleration>> spellings<DomAcceleration>();
template <>
std::span<const Spelling<DirectGather>> spellings<DirectGather>();

const char* to_string(SolverMethod m);
const char* to_string(BandMode b);
const char* to_string(DomScheme s);
const char* to_string(DomAcceleration a);
const char* to_string(DirectGather d);

// A DOM angular set by name (solver/dom/angular_set.h builds the directions and weights).
// This is the one home of the naming rule:
// | name        | family         | fields                 | accepted                                  |
// |-------------|----------------|------------------------|-------------------------------------------|
// | S<N>        | LevelSymmetric | order = N              | N even, 2..16                             |
// | T<N>        | Thurgood       | order = N              | N 1..20                                   |
// | FVM<a>x<b>  | PolarAzimuthal | n_theta = a, n_phi = b | a even 2..64, b a multiple of 4, 4..256   |
// | FDS<n>      | Fds            | order = n              | n 8..10000 (FDS100: FDS's 104 angles)     |
// Numbers are decimal digits only (no sign, no spaces, at most 6 digits).
struct QuadratureSpec {
  enum class Family { LevelSymmetric, Thurgood, PolarAzimuthal, Fds };
  Family family = Family::LevelSymmetric;
  int order = 8;               // S_N, T_N: N; FDS<n>: n; unused (0) for FVM
  int n_theta = 0, n_phi = 0;  // FVM<a>x<b>: a polar bands, b azimuths; 0 otherwise
  bool operator==(const QuadratureSpec&) const = default;
  // Directions of the set, for memory estimates: S_N N (N + 2), T_N 8 N^2, FVM a b; FDS<n>
  // about n (FDS rounds each polar band's count, FDS100 has 104).
  double nominal_directions() const;
};

// nullopt for a name outside the table above.
std::optional<QuadratureSpec> try_parse_quadrature(std::string_view name);
// Throws vst::Error(CaseFile) at `where` (the case file's line and key) naming the accepted forms.
QuadratureSpec parse_quadrature(std::string_view name, const SourceLocation& where = {});
// The canonical name: parse_quadrature(to_string(q)) == q.
std::string to_string(const QuadratureSpec& q);

}  // namespace vst
