#pragma once
/// easy::time_function: a forcing function of time (step, ramp, pulse, sine, table), a plain
/// value type used by the signal source component and the single-component harness.
///
///   constant(v)                         y = v
///   step(a, t0, y0)                     y = y0 before t0, y0 + a from t0 on
///   ramp(slope, t0, y0)                 y = y0 before t0, y0 + slope·(t − t0) after
///   pulse(area, t0, width)              y = area/width on [t0, t0 + width), else 0: an impulse
///                                       of the given area as width → 0 (seed Fig. 7(b))
///   sine(a, omega, phase, offset, t0)   y = offset + a·sin(omega·(t − t0) + phase) from t0 on,
///                                       offset before; omega in rad/s, phase in rad
///   table(times, values)                piecewise linear through the points, held constant
///                                       outside them
///
/// Discontinuities and kinks are time events: a simulation lands on them exactly.

#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "easy/core/errors.hpp"

namespace easy {

class time_function {
 public:
  enum class kind { constant, step, ramp, pulse, sine, table };

  time_function() = default;

  static time_function constant(double value) {
    time_function f;
    f.kind_ = kind::constant;
    f.a_ = value;
    f.check();
    return f;
  }
  static time_function step(double amplitude, double t0 = 0, double initial = 0) {
    time_function f;
    f.kind_ = kind::step;
    f.a_ = amplitude;
    f.t0_ = t0;
    f.y0_ = initial;
    f.check();
    return f;
  }
  static time_function ramp(double slope, double t0 = 0, double initial = 0) {
    time_function f;
    f.kind_ = kind::ramp;
    f.a_ = slope;
    f.t0_ = t0;
    f.y0_ = initial;
    f.check();
    return f;
  }
  static time_function pulse(double area, double t0, double width) {
    time_function f;
    f.kind_ = kind::pulse;
    f.a_ = area;
    f.t0_ = t0;
    f.width_ = width;
    f.check();
    return f;
  }
  static time_function sine(double amplitude, double omega, double phase = 0, double offset = 0,
                            double t0 = 0) {
    time_function f;
    f.kind_ = kind::sine;
    f.a_ = amplitude;
    f.omega_ = omega;
    f.phase_ = phase;
    f.y0_ = offset;
    f.t0_ = t0;
    f.check();
    return f;
  }
  static time_function table(std::vector<double> times, std::vector<double> values) {
    time_function f;
    f.kind_ = kind::table;
    f.times_ = std::move(times);
    f.values_ = std::move(values);
    f.check();
    return f;
  }

  [[nodiscard]] kind type() const { return kind_; }

  /// The value at t; `reached(te)` says whether an event at te has happened (see
  /// context::reached), so that a step is exact at its event.
  template <class Reached>
  [[nodiscard]] double value(double t, Reached&& reached) const {
    switch (kind_) {
      case kind::constant: return a_;
      case kind::step: return reached(t0_) ? y0_ + a_ : y0_;
      case kind::ramp: return reached(t0_) ? y0_ + a_ * (t - t0_) : y0_;
      case kind::pulse: return (reached(t0_) && !reached(t0_ + width_)) ? a_ / width_ : 0.0;
      case kind::sine:
        return reached(t0_) ? y0_ + a_ * std::sin(omega_ * (t - t0_) + phase_) : y0_;
      case kind::table: return interpolate(t);
    }
    return 0.0;
  }
  /// The value at t, with events taken as happened at their own time.
  [[nodiscard]] double operator()(double t) const {
    return value(t, [t](double te) { return t >= te; });
  }

  /// The times of discontinuities and kinks.
  template <class Sink>
  void time_events(Sink&& at) const {
    switch (kind_) {
      case kind::constant: break;
      case kind::step:
      case kind::ramp:
      case kind::sine: at(t0_); break;
      case kind::pulse:
        at(t0_);
        at(t0_ + width_);
        break;
      case kind::table:
        for (double t : times_) at(t);
        break;
    }
  }

 private:
  void check() const {
    const component_info who{"time_function", "", "easy"};
    require_finite(who, "amplitude", a_);
    require_finite(who, "t0", t0_);
    require_finite(who, "initial", y0_);
    require_finite(who, "omega", omega_);
    require_finite(who, "phase", phase_);
    if (kind_ == kind::pulse) require(who, width_ > 0, "width", width_, "a pulse width must be positive");
    if (kind_ == kind::table) {
      require(who, !times_.empty(), "times", times_.size(), "a table needs at least one point");
      require(who, times_.size() == values_.size(), "values", values_.size(),
              "a table needs as many values as times (" + std::to_string(times_.size()) + ")");
      for (std::size_t k = 0; k < times_.size(); ++k) {
        require_finite(who, "times", times_[k]);
        require_finite(who, "values", values_[k]);
        if (k > 0)
          require(who, times_[k] > times_[k - 1], "times", times_[k],
                  "table times must increase strictly (entry " + std::to_string(k) + ")");
      }
    }
  }
  [[nodiscard]] double interpolate(double t) const {
    if (t <= times_.front()) return values_.front();
    if (t >= times_.back()) return values_.back();
    std::size_t lo = 0, hi = times_.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = (lo + hi) / 2;
      (times_[mid] <= t ? lo : hi) = mid;
    }
    const double w = (t - times_[lo]) / (times_[hi] - times_[lo]);
    return values_[lo] + w * (values_[hi] - values_[lo]);
  }

  kind kind_ = kind::constant;
  double a_ = 0, t0_ = 0, y0_ = 0, width_ = 0, omega_ = 0, phase_ = 0;
  std::vector<double> times_, values_;
};

}  // namespace easy
