#pragma once
/// easy::time_history: recorded signals at print times, written as CSV.
///
/// Column 0 is time in s; each further column is a named signal with its unit. The CSV header is
/// `t [s],servo.fo [deg],...`; values are written with 17 significant digits so that a file
/// read back reproduces the numbers exactly.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "easy/core/errors.hpp"
#include "easy/detail/inline.hpp"

namespace easy {

/// What time_history::value_at does at a time outside the recorded run.
enum class outside_run {
  error,  ///< throw std::out_of_range naming the recorded span (the default)
  hold,   ///< the first (before the run) or last (after it) recorded value
};

class time_history {
 public:
  time_history() = default;
  time_history(std::vector<std::string> names, std::vector<std::string> units)
      : names_(std::move(names)), units_(std::move(units)), data_(names_.size()) {
    if (units_.size() != names_.size())
      throw std::invalid_argument("easy::time_history: names and units differ in count");
  }

  /// Appends one row: time and one value per column.
  void append(double t, const std::vector<double>& row) {
    if (row.size() != names_.size())
      throw std::invalid_argument("easy::time_history::append: row has the wrong size");
    time_.push_back(t);
    for (std::size_t c = 0; c < row.size(); ++c) data_[c].push_back(row[c]);
  }
  /// Appends one row gathered from `values` at `index[c]` for column c (the driver's recording
  /// of states: no row buffer and no size check, the caller built `index` for these columns).
  template <class Values, class Index>
  void append_gathered(double t, const Values& values, const Index* index) {
    time_.push_back(t);
    for (auto& column : data_) column.push_back(values[*index++]);
  }
  void reserve(std::size_t rows) {
    time_.reserve(rows);
    for (auto& col : data_) col.reserve(rows);
  }

  [[nodiscard]] std::size_t rows() const { return time_.size(); }
  [[nodiscard]] std::size_t columns() const { return names_.size(); }
  [[nodiscard]] bool empty() const { return time_.empty(); }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::vector<std::string>& units() const { return units_; }
  [[nodiscard]] const std::vector<double>& time() const { return time_; }

  [[nodiscard]] std::size_t column_index(std::string_view name) const {
    for (std::size_t c = 0; c < names_.size(); ++c)
      if (names_[c] == name) return c;
    std::string known;
    for (const auto& n : names_) known += (known.empty() ? "'" : ", '") + n + "'";
    throw name_error("easy::time_history: no column named '" + std::string(name) +
                     "'; the columns are " + (known.empty() ? "(none)" : known));
  }
  [[nodiscard]] bool has(std::string_view name) const {
    return std::find(names_.begin(), names_.end(), name) != names_.end();
  }
  [[nodiscard]] const std::vector<double>& column(std::string_view name) const {
    return data_[column_index(name)];
  }
  [[nodiscard]] const std::vector<double>& column(std::size_t c) const { return data_.at(c); }
  [[nodiscard]] double at(std::size_t row, std::string_view name) const {
    return column(name).at(row);
  }
  [[nodiscard]] double final(std::string_view name) const {
    const auto& col = column(name);
    if (col.empty()) throw simulation_error("easy::time_history::final: the history is empty");
    return col.back();
  }

  /// Linear interpolation of a column at time t, inside the recorded span [first, last row]
  /// (within 1e-12 of its length). At a time that was recorded twice (an event), the later
  /// value. Outside the span it throws std::out_of_range naming the span, unless `outside` is
  /// outside_run::hold (the first or last recorded value, said explicitly).
  [[nodiscard]] double value_at(double t, std::string_view name, outside_run outside = outside_run::error) const {
    const auto& col = column(name);
    if (time_.empty()) throw simulation_error("easy::time_history::value_at: the history is empty");
    const double slack = 1e-12 * std::max(1.0, std::max(std::abs(time_.front()), std::abs(time_.back())));
    if (outside == outside_run::error && !(t >= time_.front() - slack && t <= time_.back() + slack))
      throw std::out_of_range("easy::time_history::value_at: '" + std::string(name) + "' at t = " +
                              detail::format_number(t) + " s is outside the recorded run, t = " +
                              detail::format_number(time_.front()) + " to " + detail::format_number(time_.back()) +
                              " s; ask within it, or pass easy::outside_run::hold for the end value");
    if (t <= time_.front()) return col.front();
    if (t >= time_.back()) return col.back();
    const auto it = std::upper_bound(time_.begin(), time_.end(), t);
    const std::size_t k = static_cast<std::size_t>(it - time_.begin());
    const double t0 = time_[k - 1], t1 = time_[k];
    if (t1 == t0) return col[k];
    const double w = (t - t0) / (t1 - t0);
    return col[k - 1] + w * (col[k] - col[k - 1]);
  }

  /// Writes the history as CSV (header of names with units).
  void write_csv(const std::string& path) const {
    std::ofstream out(path);
    if (!out) throw simulation_error("easy::time_history::write_csv: cannot open '" + path + "'");
    write_csv(out);
    if (!out) throw simulation_error("easy::time_history::write_csv: failed writing '" + path + "'");
  }
  void write_csv(std::ostream& out) const {
    out << "t [s]";
    for (std::size_t c = 0; c < names_.size(); ++c) out << ',' << names_[c] << " [" << units_[c] << ']';
    out << '\n';
    char buf[40];
    for (std::size_t r = 0; r < time_.size(); ++r) {
      std::snprintf(buf, sizeof buf, "%.17g", time_[r]);
      out << buf;
      for (std::size_t c = 0; c < names_.size(); ++c) {
        std::snprintf(buf, sizeof buf, "%.17g", data_[c][r]);
        out << ',' << buf;
      }
      out << '\n';
    }
  }

 private:
  std::vector<std::string> names_, units_;
  std::vector<double> time_;
  std::vector<std::vector<double>> data_;
};

}  // namespace easy
