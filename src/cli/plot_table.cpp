#include "plot_table.hpp"

#include <cmath>

#include "format.hpp"

namespace gaitcycle::cli {

void PlotTable::comment(const std::string& text) { out_ << "# " << text << "\n"; }

void PlotTable::begin_set(const std::string& name, const std::vector<std::string>& columns) {
  if (sets_ > 0) out_ << (curve_open_ ? "\n\n" : "\n");
  curve_open_ = false;
  out_ << "# index " << sets_ << ": " << name << "\n#";
  for (const std::string& c : columns) out_ << " " << c;
  out_ << "\n";
  ++sets_;
}

void PlotTable::row(const std::vector<double>& values, const std::vector<std::string>& texts) {
  bool first = true;
  for (double v : values) {
    out_ << (first ? "" : " ") << (std::isfinite(v) ? format_number(v) : std::string("NaN"));
    first = false;
  }
  for (const std::string& t : texts) {
    out_ << (first ? "\"" : " \"") << t << "\"";
    first = false;
  }
  out_ << "\n";
  curve_open_ = true;
}

void PlotTable::break_curve() {
  if (curve_open_) out_ << "\n";
  curve_open_ = false;
}

}  // namespace gaitcycle::cli
