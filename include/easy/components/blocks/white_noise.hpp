#pragma once
/// EASY RA, band-limited white noise for the gust model (seed Vol. II §3.5.15): a zero-mean
/// normal sample held over each fixed step, of variance chosen so that the held sequence
/// approximates a white noise of the given intensity. Fixed-step integration only (the seed:
/// "RA can only be used with the fixed step integrator ... INT MODE = 3").
///
///   RA = sqrt(Q / DT)·z_k,   z_k ~ N(0, 1) independent,   held on [k·DT, (k + 1)·DT)
///
/// Intensity convention (stated once, used by GW): Q is the two-sided intensity of the white
/// noise w(t) it stands for, E[w(t)·w(t + τ)] = Q·δ(τ), i.e. the two-sided power spectral
/// density S(ω) = Q on −∞ < ω < ∞ (rad/s) with var y = (1/2π)∫|H(jω)|²·S(ω) dω for a filter
/// output y. The same noise has one-sided PSD Q/π per rad/s on [0, ∞), or 2Q per Hz on [0, ∞).
///
/// Why sigma² = Q/DT: a sample-and-hold sequence of variance sigma² and period DT has the
/// (random-phase) autocorrelation sigma²·(1 − |τ|/DT) for |τ| < DT, whose area is sigma²·DT;
/// its PSD is sigma²·DT·sinc²(ω·DT/2), flat at sigma²·DT for ω ≪ 1/DT. It stands for Q·δ(τ)
/// when sigma²·DT = Q. Check (the test does this): a first-order lag ẋ = (w − x)/τ driven by
/// white noise of intensity Q has var x = Q/(2τ); driven by the held sequence and integrated
/// exactly over each step, var x = sigma²·tanh(DT/(2τ)) = Q·tanh(DT/(2τ))/DT → Q/(2τ) as
/// DT/τ → 0.
///
/// Seed erratum: §3.5.15 says "discrete random variables with mean zero and variance equal to
/// twice the time increment approximate a unit variance white noise". A variance proportional to
/// the increment vanishes as the increment shrinks, so it cannot approximate white noise; the
/// variance must scale as 1/DT. The intended normalisation cannot be recovered from the text
/// (1/(2·DT) would be unit one-sided PSD per Hz), so easy uses sigma² = Q/DT with Q stated, and
/// GW is normalised for Q = 1 (the default here).
///
/// Stream and hold as for RN (easy/components/blocks/normal_random.hpp): counter-based stream
/// selected by SEED, one per instance, reproducible; the sample changes in the discrete update
/// after a step that reaches the next multiple of DT (grid anchored at t = 0). easy::simulate ends
/// every step on that grid, whatever the method (`next_sample_time`, below), so the adaptive and
/// stiff integrators may drive RA too; a step that crosses a multiple of DT inside itself (a
/// driver of the user's own that ignores next_sample_time) is reported once as the warning
/// "hold_grid". Give each RA its own seed: equal seeds give identical (fully correlated) noises.
///
/// ports   out: ra [sqrt(Q)/sqrt(s)]
/// params  seed [-], intensity Q [any²·s] (≥ 0), dt [s] (hold time = the fixed step, > 0)

#include <cmath>
#include <cstdint>

#include "easy/components/blocks/detail/random_stream.hpp"
#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"
#include "easy/core/scalar.hpp"

namespace easy {

template <class T = double>
class white_noise {
 public:
  static constexpr component_info info{"white_noise", "RA", "easy"};

  static constexpr output<"ra", "any", no_feedthrough> ra{};
  static constexpr port_list ports{ra};

  struct params {
    std::uint64_t seed = 1;  ///< SEED: selects the stream [-]
    T intensity = 1;         ///< Q, two-sided intensity, E[w(t)w(t+τ)] = Q·δ(τ) [any²·s], ≥ 0
    double dt = 0.01;        ///< DT, hold time = the fixed integration step [s], > 0
  };
  static constexpr parameter_table<3> parameter_info{
      {{"seed", "-"}, {"intensity", "any^2*s"}, {"dt", "s"}}};

  explicit white_noise(const params& p = {}) : p_(p), stream_(p.seed), grid_{p.dt, 0} {
    require_finite(info, "intensity", p.intensity);
    require(info, value_of(p.intensity) >= 0, "intensity", p.intensity,
            "the white-noise intensity Q must not be negative");
    require(info, p.dt > 0 && std::isfinite(p.dt), "dt", p.dt,
            "the hold time DT must be a positive number of seconds (the fixed integration step)");
  }
  /// The same component on another scalar, keeping the stream position.
  template <class U>
  explicit white_noise(const white_noise<U>& other)
      : p_{other.p_.seed, T(value_of(other.p_.intensity)), other.p_.dt},
        stream_(other.stream_),
        grid_(other.grid_) {}

  [[nodiscard]] const params& parameters() const { return p_; }

  /// The standard deviation of each held sample, sqrt(Q/DT).
  [[nodiscard]] T sample_sigma() const {
    using std::sqrt;
    return sqrt(p_.intensity / p_.dt);
  }

  template <class Ctx>
  void outputs(Ctx& c) const {
    c[ra] = sample_sigma() *
            stream_.normal(static_cast<std::uint64_t>(grid_.index_at(c.time())));
  }

  template <class Ctx>
  bool update(Ctx& c) {
    return grid_.advance(c);
  }

  /// The next sample time after t [s]: the simulation driver ends a step there (see
  /// system::next_sample_time), so the sample changes exactly on its grid whatever the method.
  [[nodiscard]] double next_sample_time(double t) const { return grid_.next_after(t); }

 private:
  template <class>
  friend class white_noise;

  params p_;
  detail::random_stream stream_;
  detail::hold_grid grid_;
};

}  // namespace easy
