#pragma once
/// EASY OO, the display (seed Vol. II §4.6.3, printed there as "00"): chosen variables shown
/// as a table on a stream while a simulation runs.
///
///   easy::simulation_options opts{.t1 = 5, .print_interval = 0.1};
///   easy::run_display show(std::cout, easy::instance_signals(sys, "fm"));  // or any names
///   show.attach(sys, opts);
///   const auto run = easy::simulate(sys, opts);   // rows appear as the run reaches them
///
///               t          fm.z      fm.theta
///             [s]          [ft]         [deg]
///               0          -0.5             0
///             0.1     -0.478123      0.123456
///
/// The seed's OO "was developed to display variables of interest during program execution"
/// with its Foster-Miller trunk FM. Here it serves any model: the names are states, outputs,
/// derivatives "d(state)" or external inputs, as in simulation_options::record.
///
/// Design. The display is not a component in the model. A component's hooks see the state at
/// the integrator's step ends: an adaptive run would show values at irregular times, or the
/// display would have to declare its print times as time events, which restart the integrator
/// and so change the run it shows. easy::simulate already evaluates the model at every print
/// time (from the integrator's dense output) to record the time_history; the display prints
/// those rows as they are recorded, through simulation_options::on_row (a function pointer and
/// this display as its context: no std::function, no global state). So it shows exactly what
/// the recording holds, costs no model evaluation and does not touch the integration; a failed
/// run has shown its rows up to the failure. The table is the one easy::write_time_listing
/// (easy/io/time_listing.hpp, the seed's OUTFM) writes after a run.
///
/// attach() adds the displayed names to opts.record (an empty record, which records every
/// state and output, is first filled with those if a displayed name is neither) and points
/// opts.on_row at the display. The display must outlive the runs that use those options; one
/// display serves one run at a time (not the parallel runs of easy::monte_carlo). A new run
/// (its first recorded row) starts a new table. At an event the recording, and so the display,
/// holds two rows of the same time: the values just before and just after.

#include <algorithm>
#include <cstddef>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "easy/analysis/simulate.hpp"
#include "easy/analysis/time_history.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/system.hpp"
#include "easy/io/time_listing.hpp"

namespace easy {

/// The states and then the outputs of one instance, "instance.port", in the model's order;
/// an unknown instance throws easy::name_error.
template <class Model, class T>
std::vector<std::string> instance_signals(const system<Model, T>& sys, std::string_view instance) {
  (void)sys;
  using sys_t = system<Model, T>;
  const std::string prefix = std::string(instance) + ".";
  std::vector<std::string> out;
  for (auto names : {sys_t::state_names(), sys_t::output_names()})
    for (auto& n : names)
      if (n.starts_with(prefix)) out.push_back(std::move(n));
  if (out.empty())
    throw name_error("easy::instance_signals: the model has no instance '" + std::string(instance) +
                     "' with states or outputs");
  return out;
}

struct run_display_options {
  int digits = 6;                ///< significant digits (1 to 17)
  std::size_t every = 1;         ///< show one recorded row in `every` (the first of each group)
  std::size_t heading_every = 0; ///< repeat the heading after this many rows (0: once per run)
  std::string title{};           ///< a line before each run's table, if not empty
};

class run_display {
 public:
  run_display(std::ostream& os, std::vector<std::string> signals, run_display_options options = {})
      : os_(&os), signals_(std::move(signals)), options_(std::move(options)) {
    if (signals_.empty()) throw std::invalid_argument("easy::run_display: no signals to display");
    if (options_.every == 0) throw std::invalid_argument("easy::run_display: every must be at least 1");
    detail::time_table_writer check(signals_, signals_, options_.digits);  // validates digits
    (void)check;
  }
  run_display(const run_display&) = delete;  // options point at this object
  run_display& operator=(const run_display&) = delete;

  /// Makes the runs of `opts` show this display: records its signals (checked against the
  /// model: an unknown name throws easy::name_error listing the model's names) and sets
  /// opts.on_row.
  template <class Model>
  void attach(const system<Model, double>& sys, simulation_options& opts) {
    (void)sys;
    using sys_t = system<Model, double>;
    bool all_recorded = true;  // by an empty record: every state and output
    for (const auto& n : signals_) {
      const signal_kind k = sys_t::signal(n).kind;
      all_recorded = all_recorded && (k == signal_kind::state || k == signal_kind::output);
    }
    if (opts.record.empty() && !all_recorded) {
      opts.record = sys_t::state_names();
      for (auto& n : sys_t::output_names()) opts.record.push_back(std::move(n));
    }
    if (!opts.record.empty())
      for (const auto& n : signals_)
        if (std::find(opts.record.begin(), opts.record.end(), n) == opts.record.end()) opts.record.push_back(n);
    opts.on_row = {&run_display::on_row, this};
  }

  /// Rows shown in the current (or last) run.
  [[nodiscard]] std::size_t rows_shown() const { return shown_; }

 private:
  static void on_row(void* self, const time_history& h) { static_cast<run_display*>(self)->show(h); }

  void show(const time_history& h) {
    if (h.rows() == 1) start(h);
    const std::size_t r = h.rows() - 1;
    if (r % options_.every != 0) return;
    if (options_.heading_every != 0 && shown_ > 0 && shown_ % options_.heading_every == 0) table_.heading(*os_);
    for (std::size_t c = 0; c < columns_.size(); ++c) row_[c] = h.column(columns_[c])[r];
    table_.row(*os_, h.time()[r], row_.data());
    os_->flush();
    ++shown_;
  }

  void start(const time_history& h) {
    columns_.clear();
    std::vector<std::string> units;
    for (const auto& n : signals_) {
      columns_.push_back(h.column_index(n));
      units.push_back(h.units()[columns_.back()]);
    }
    table_ = detail::time_table_writer(signals_, units, options_.digits);
    row_.assign(columns_.size(), 0.0);
    shown_ = 0;
    if (!options_.title.empty()) *os_ << options_.title << '\n';
    table_.heading(*os_);
  }

  std::ostream* os_;
  std::vector<std::string> signals_;
  run_display_options options_;
  std::vector<std::size_t> columns_;
  std::vector<double> row_;
  detail::time_table_writer table_{};
  std::size_t shown_ = 0;
};

}  // namespace easy
