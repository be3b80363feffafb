#pragma once
/// EASY OUTFM, the time outputs (seed Vol. II §3.8.10): the chosen variables of a run as a
/// listing with a heading of names and units, or as CSV.
///
///   const auto run = easy::simulate(sys, {.t1 = 2, .print_interval = 0.1});
///   easy::write_time_listing(std::cout, run.history, {.columns = {"fm.z", "fm.theta"}});
///
///               t          fm.z      fm.theta
///             [s]          [ft]         [deg]
///               0          -0.5             0
///             0.1     -0.478123      0.123456
///
/// The seed's OUTFM (written by Boeing to replace the Foster-Miller program's OUTPUT) computes
/// the time-dependent variables of the FM trunk for EASY's print-out. In easy the variables are
/// the model's states and outputs, recorded at the print interval into an easy::time_history
/// (simulation_options::record, ::print_interval); this header formats a recording: a right-
/// aligned table (each column as wide as `digits` significant digits in %g form need, or its
/// name or unit if longer, two spaces apart), or CSV (`format = time_listing_format::csv`:
/// time_history::write_csv of the chosen columns, 17 significant digits). The same table rows
/// are what easy::run_display (easy/io/run_display.hpp, the seed's display OO) prints while a
/// run progresses.

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "easy/analysis/time_history.hpp"

namespace easy {

enum class time_listing_format {
  table,  ///< right-aligned columns under a heading of names and [units]
  csv,    ///< time_history::write_csv of the chosen columns
};

struct time_listing_options {
  std::vector<std::string> columns{};  ///< the signals to list, in this order (empty: every one)
  int digits = 6;                      ///< significant digits in the table (1 to 17)
  time_listing_format format = time_listing_format::table;
  std::string title{};                 ///< a first line, if not empty
};

namespace detail {

/// The table form shared by write_time_listing and run_display: a time column and one column
/// per signal, right-aligned, %.{digits}g.
class time_table_writer {
 public:
  time_table_writer() = default;
  time_table_writer(const std::vector<std::string>& names, const std::vector<std::string>& units,
                    int digits)
      : digits_(digits) {
    if (digits < 1 || digits > 17)
      throw std::invalid_argument("easy::time_listing: digits = " + std::to_string(digits) +
                                  " must be 1 to 17 (significant digits of a double)");
    if (names.size() != units.size())
      throw std::invalid_argument("easy::time_listing: names and units differ in count");
    // "-d.ddddde-308": sign, point, 'e', exponent sign and three exponent digits.
    const std::size_t number = static_cast<std::size_t>(digits) + 7;
    names_.push_back("t");
    units_.push_back("[s]");
    for (std::size_t c = 0; c < names.size(); ++c) {
      names_.push_back(names[c]);
      units_.push_back("[" + units[c] + "]");
    }
    for (std::size_t c = 0; c < names_.size(); ++c)
      width_.push_back(std::max({number, names_[c].size(), units_[c].size()}));
  }

  /// The two heading lines: names, then units in brackets.
  void heading(std::ostream& os) const {
    line(os, names_);
    line(os, units_);
  }
  /// One row: time, then the values (as many as names given to the constructor).
  void row(std::ostream& os, double t, const double* values) const {
    std::string s;
    cell(s, 0, number(t));
    for (std::size_t c = 1; c < width_.size(); ++c) cell(s, c, number(values[c - 1]));
    os << s << '\n';
  }

 private:
  [[nodiscard]] std::string number(double v) const {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*g", digits_, v);
    return buf;
  }
  void cell(std::string& s, std::size_t c, const std::string& text) const {
    if (c > 0) s += "  ";
    if (text.size() < width_[c]) s.append(width_[c] - text.size(), ' ');
    s += text;
  }
  void line(std::ostream& os, const std::vector<std::string>& texts) const {
    std::string s;
    for (std::size_t c = 0; c < texts.size(); ++c) cell(s, c, texts[c]);
    os << s << '\n';
  }

  int digits_ = 6;
  std::vector<std::string> names_, units_;
  std::vector<std::size_t> width_;
};

}  // namespace detail

/// The chosen columns of `h` as a time_history of their own (every column when `columns` is
/// empty); an unknown name throws easy::name_error listing the recorded ones.
inline time_history select_columns(const time_history& h, const std::vector<std::string>& columns) {
  if (columns.empty()) return h;
  std::vector<std::size_t> index;
  std::vector<std::string> units;
  for (const auto& n : columns) {
    index.push_back(h.column_index(n));
    units.push_back(h.units()[index.back()]);
  }
  time_history out(columns, units);
  out.reserve(h.rows());
  std::vector<double> row(columns.size());
  for (std::size_t r = 0; r < h.rows(); ++r) {
    for (std::size_t c = 0; c < index.size(); ++c) row[c] = h.column(index[c])[r];
    out.append(h.time()[r], row);
  }
  return out;
}

/// Writes the chosen columns of a recorded run (see the top of this header).
inline void write_time_listing(std::ostream& os, const time_history& h, const time_listing_options& options = {}) {
  const time_history chosen = select_columns(h, options.columns);
  if (!options.title.empty()) os << options.title << '\n';
  if (options.format == time_listing_format::csv) {
    chosen.write_csv(os);
    return;
  }
  const detail::time_table_writer table(chosen.names(), chosen.units(), options.digits);
  table.heading(os);
  std::vector<double> row(chosen.columns());
  for (std::size_t r = 0; r < chosen.rows(); ++r) {
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = chosen.column(c)[r];
    table.row(os, chosen.time()[r], row.data());
  }
}

}  // namespace easy
