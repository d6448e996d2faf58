#pragma once
// The data file beside a picture, in gnuplot's own layout: whitespace-separated columns,
// numbers in shortest round-trip form ("NaN" for none), a comment naming each data set and
// its columns, one blank line between curves and two between data sets (gnuplot's
// `index`), text fields in double quotes.

#include <sstream>
#include <string>
#include <vector>

namespace gaitcycle::cli {

class PlotTable {
 public:
  /// A comment line ("# text") at the current place.
  void comment(const std::string& text);
  /// Starts data set number `sets()` (gnuplot `index`) named `name` with these columns.
  void begin_set(const std::string& name, const std::vector<std::string>& columns);
  /// One row of numbers, then optional text fields.
  void row(const std::vector<double>& values, const std::vector<std::string>& texts = {});
  /// Ends the current curve: gnuplot does not join the rows on either side of it.
  void break_curve();
  /// Data sets begun so far.
  int sets() const { return sets_; }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
  int sets_ = 0;
  bool curve_open_ = false;
};

}  // namespace gaitcycle::cli
