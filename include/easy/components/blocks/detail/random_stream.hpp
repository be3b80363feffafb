#pragma once
// Counter-based random numbers for RN, RA and the random terrain profile: draw k of a stream
// is a pure function of (seed, k), so a component holds only its seed and an index (copying,
// rebinding and rerunning cannot disturb the stream, and no generator is shared or global).
//
// Words: the SplitMix64 sequence (Steele, Lea & Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014): word i of a stream is mix(key + (i + 1)·γ), γ = 0x9E3779B97F4A7C15,
// mix = the 64-bit finalizer with the multipliers of Stafford's variant 13. Each seed selects
// its own starting point key = mix(seed + γ) on the common 2^64 cycle, so two seeds' first n
// words overlap only if their keys lie within n·γ⁻¹ of each other (chance about 2n / 2^64).
// Normal deviates: the Box–Muller transform of words 2k and 2k + 1 (Box & Muller, Ann. Math.
// Statist. 29 (1958) 610): z = sqrt(−2 ln u1)·cos(2π u2), u1 ∈ (0, 1], u2 ∈ [0, 1).
// The integer stream is bit-identical on every platform; the normal deviates go through the
// math library's log and cos, which may differ in the last bit between platforms.

#include <cmath>
#include <cstdint>
#include <string>

#include "easy/core/errors.hpp"

namespace easy::detail {

inline constexpr std::uint64_t splitmix_gamma = 0x9E3779B97F4A7C15ULL;

constexpr std::uint64_t splitmix_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// One reproducible stream of random numbers, indexed by draw number.
class random_stream {
 public:
  constexpr explicit random_stream(std::uint64_t seed = 0)
      : key_(splitmix_mix(seed + splitmix_gamma)) {}

  /// Word i of the stream (uniform on [0, 2^64)).
  [[nodiscard]] constexpr std::uint64_t word(std::uint64_t i) const {
    return splitmix_mix(key_ + (i + 1) * splitmix_gamma);
  }
  /// Uniform on [0, 1) with 53 random bits, from word i.
  [[nodiscard]] constexpr double uniform(std::uint64_t i) const {
    return static_cast<double>(word(i) >> 11) * 0x1.0p-53;
  }
  /// Standard normal deviate number k (uses words 2k and 2k + 1).
  [[nodiscard]] double normal(std::uint64_t k) const {
    const double u1 = static_cast<double>((word(2 * k) >> 11) + 1) * 0x1.0p-53;  // (0, 1]
    const double u2 = uniform(2 * k + 1);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

 private:
  std::uint64_t key_;
};

}  // namespace easy::detail

namespace easy::detail {

/// The hold grid of a sample-and-hold random source (RN, RA): sample k is held on
/// [k·dt, (k + 1)·dt), the grid anchored at t = 0. `update` advances the held index after each
/// accepted step; `index_at` is the index to use at time t during a step, which keeps the held
/// sample on the whole closed step [k·dt, (k + 1)·dt] (so the last stage of a fixed step still
/// sees the sample it started with) and otherwise follows the time (a new run from t = 0 starts
/// again at sample 0).
struct hold_grid {
  double dt = 0.01;
  long long held = 0;

  [[nodiscard]] static constexpr double tolerance(double x) {
    return 1e-9 * (x < 0 ? (x < -1 ? -x : 1.0) : (x > 1 ? x : 1.0));
  }
  [[nodiscard]] long long index_of(double t) const {
    const double x = t / dt;
    return static_cast<long long>(std::floor(x + tolerance(x)));
  }
  [[nodiscard]] long long index_at(double t) const {
    const double x = t / dt;
    const double h = static_cast<double>(held);
    if (x >= h - tolerance(x) && x <= h + 1 + tolerance(x)) return held;
    return index_of(t);
  }
  /// The first multiple of dt after t (beyond the tolerance): the next sample time.
  [[nodiscard]] double next_after(double t) const { return static_cast<double>(index_of(t) + 1) * dt; }
  /// True when t lies on the grid (a step that ends there did not split a hold interval).
  [[nodiscard]] bool on_grid(double t) const {
    const double x = t / dt;
    return std::abs(x - std::round(x)) <= tolerance(x);
  }
  /// The discrete update after an accepted step ending at c.time(): moves to the sample of the
  /// new hold interval; warns ("hold_grid") when the step crossed a multiple of dt inside itself.
  /// Returns true when the held sample changed.
  template <class Ctx>
  bool advance(Ctx& c) {
    const double t = c.time();
    const long long k = index_of(t);
    if (k == held) return false;
    if (k > held + 1 || !on_grid(t)) {
      c.warn("hold_grid", [&] {
        return std::string("the step ending at t = ") + format_number(t) +
               " s crossed a multiple of the hold time DT = " + format_number(dt) +
               " s inside the step; use the fixed-step integrator (rk4) with a step that divides "
               "DT";
      });
    }
    held = k;
    return true;
  }
};

}  // namespace easy::detail
