#pragma once
// The random numbers of every stage: counter-based seeds derived from stable indices (light,
// tet, pixel, sample, frame), never from a thread or a global state, so results do not
// depend on the number of threads or the schedule (DESIGN.md, "Scaling out").
//
// | tool                  | returns                                | method                                 |
// |-----------------------|----------------------------------------|----------------------------------------|
// | mix_seed(a, b, ...)   | seed of item b (then c, ...) of key a  | SplitMix64 finaliser of an odd-gamma   |
// |                       |                                        | Weyl step (below); more indices chain  |
// | Rng                   | uniform doubles in [0, 1), 64-bit bits | SplitMix64 stream (Steele, Lea & Flood |
// |                       |                                        | 2014), 53-bit mantissa                 |
//
// mix_seed is the one seed mixer. For a fixed key a the seeds of b = 0, 1, 2, ... are a
// SplitMix64 sequence with gamma 0x632BE59BD9B4E019 (odd, 31 bit transitions: a good gamma by
// SplitMix's own criterion) started at a hash of a, so neighbouring indices enter the
// finaliser many bits apart. (Until this header the projection chained the finaliser over
// a ^ b, which feeds it inputs that differ in a few low bits only; that input pattern is the
// one where the finaliser's avalanche is weakest, so the solver's construction was kept.)
#include <cstdint>

#include <glm/vec2.hpp>

namespace vst {

namespace detail {
// SplitMix64's output function (Stafford's "Mix13" variant): a bijective 64-bit mix.
constexpr std::uint64_t splitmix_finalise(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
constexpr std::uint64_t kGoldenGamma = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio, odd
}  // namespace detail

// Seed of item b in the family keyed by a; distinct for distinct b (a bijection in b).
constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  return detail::splitmix_finalise(detail::splitmix_finalise(a ^ detail::kGoldenGamma) + 0x632BE59BD9B4E019ull * (b + 1));
}
// More indices: mix_seed(a, b, c) = mix_seed(mix_seed(a, b), c), and so on.
template <class... More>
constexpr std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b, std::uint64_t c, More... more) {
  return mix_seed(mix_seed(a, b), c, std::uint64_t(more)...);
}

// One stream of uniform numbers from a seed (mix_seed of the item's indices).
class Rng {
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t bits() { return detail::splitmix_finalise(state_ += detail::kGoldenGamma); }
  double uniform() { return double(bits() >> 11) * 0x1p-53; }  // [0, 1)
  glm::dvec2 uniform2() {
    const double a = uniform();  // x first: the order of the two draws is fixed
    return {a, uniform()};
  }

private:
  std::uint64_t state_;
};

}  // namespace vst
