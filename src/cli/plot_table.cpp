#include "plot_table.hpp"

#include <cmath>

#include "format.hpp"
#include "plot_text.hpp"

namespace gaitcycle::cli {

void PlotTable::comment(const std::string& text) { out_ << "# " << gp_safe_text(text) << "\n"; }

void PlotTable::begin_set(const std::string& name, const std::vector<std::string>& columns) {
  if (sets_ > 0) out_ << (curve_open_ ? "\n\n" : "\n");
  curve_open_ = false;
  out_ << "# index " << sets_ << ": " << gp_safe_text(name) << "\n#";
  for (const std::string& c : columns) out_ << " " << gp_safe_text(c);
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
    std::string field = gp_safe_text(t);  // one line, and no quote that would end it early
    for (char& c : field)
      if (c == '"') c = '\'';
    out_ << (first ? "\"" : " \"") << field << "\"";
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
