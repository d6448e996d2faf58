#include "plot_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "echo.hpp"
#include "format.hpp"

namespace gaitcycle::cli {
namespace {

const std::map<std::string, std::string>& greek() {
  static const std::map<std::string, std::string> letters = {
      {"alpha", "α"}, {"beta", "β"},  {"gamma", "γ"}, {"delta", "δ"}, {"epsilon", "ε"},
      {"zeta", "ζ"},  {"eta", "η"},   {"theta", "θ"}, {"kappa", "κ"}, {"lambda", "λ"},
      {"mu", "μ"},    {"nu", "ν"},    {"xi", "ξ"},    {"rho", "ρ"},   {"sigma", "σ"},
      {"tau", "τ"},   {"phi", "φ"},   {"chi", "χ"},   {"psi", "ψ"},   {"omega", "ω"}};
  return letters;
}

std::string letter(const std::string& word) {
  const auto it = greek().find(word);
  return it == greek().end() ? enhanced_literal(word) : it->second;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  const auto b = s.find_last_not_of(' ');
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::string gp_safe_text(const std::string& text) {
  static const char kReplacement[] = "\xEF\xBF\xBD";  // U+FFFD
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8_sequence_length(text, i);
    const auto c = static_cast<unsigned char>(text[i]);
    if (length == 0 || (length == 1 && (c < 0x20 || c == 0x7f))) {
      out += kReplacement;
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

bool is_printable_utf8(const std::string& text) { return gp_safe_text(text) == text; }

std::string gp_quote(const std::string& text) {
  std::string q = "'";
  for (char c : gp_safe_text(text)) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

std::string gp_title(const std::string& text, std::size_t width) {
  // Characters as shown: UTF-8 continuation bytes take no room.
  const auto shown = [](const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    return n;
  };
  std::vector<std::string> lines(1);
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t comma = text.find(", ", start);
    const std::size_t end = comma == std::string::npos ? text.size() : comma + 2;
    const std::string piece = text.substr(start, end - start);
    if (!lines.back().empty() && shown(lines.back()) + shown(piece) > width) lines.emplace_back();
    lines.back() += piece;
    start = end;
  }
  std::string expression;
  for (std::size_t i = 0; i < lines.size(); ++i) expression += (i ? ".\"\\n\"." : "") + gp_quote(lines[i]);
  return expression;
}

std::string enhanced_literal(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (std::string("^_@&~{}\\").find(c) != std::string::npos) out += '\\';
    out += c;
  }
  return out;
}

bool is_rate(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, "_dot") == 0;
}

std::string symbol(const std::string& name) {
  if (is_rate(name)) return "d" + symbol(name.substr(0, name.size() - 4)) + "/dt";
  const auto underscore = name.find('_');
  if (underscore == std::string::npos) return letter(name);
  std::string sub;
  for (std::size_t start = underscore + 1; start <= name.size();) {
    const auto end = std::min(name.find('_', start), name.size());
    sub += (sub.empty() ? "" : ",") + letter(name.substr(start, end - start));
    start = end + 1;
  }
  return letter(name.substr(0, underscore)) + "_{" + sub + "}";
}

std::string parameter_axis_label(const ParameterSpec& spec) {
  std::string head = spec.description.substr(0, spec.description.find(','));
  // A closing remark in parentheses is not part of what the quantity is.
  head = trim(head);
  if (!head.empty() && head.back() == ')') {
    const auto open = head.rfind('(');
    if (open != std::string::npos && open > 0) head = trim(head.substr(0, open));
  }
  if (head.empty()) return symbol(spec.name);
  const auto bracket = head.find(" [");
  if (bracket != std::string::npos)
    return enhanced_literal(head.substr(0, bracket)) + " " + symbol(spec.name) + " " +
           enhanced_literal(head.substr(bracket + 1));
  return symbol(spec.name) + " = " + enhanced_literal(head);
}

std::string parameters_text(const std::vector<std::string>& names, const Eigen::VectorXd& values) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i ? ", " : "") + symbol(names[i]) + " = " +
            format_number(values[static_cast<Eigen::Index>(i)]);
  return text;
}

std::string tics_command(const std::string& axis, double lo, double hi, int count) {
  const double span = std::abs(hi - lo);
  if (!(span > 0) || count < 1) return "";
  // The step 1, 2 or 5 times a power of ten nearest to span / count.
  const double raw = span / count, decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {2.0, 5.0, 10.0})
    if (std::abs(m * decade - raw) < std::abs(step - raw)) step = m * decade;
  char text[96];
  std::snprintf(text, sizeof text, "set %stics %.3g\n", axis.c_str(), step);
  return text;
}

std::string range_command(const std::string& axis, double lo, double hi, bool log_scale) {
  // Spans within a few ulps of the values are what gnuplot calls empty.
  const double scale = std::max({std::abs(lo), std::abs(hi), 1e-300});
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi - lo > 1e-9 * scale)
    return "";
  const double mid = 0.5 * (lo + hi);
  const double a = log_scale ? mid / 1.1 : mid - std::max(1e-3 * std::abs(mid), 1e-3);
  const double b = log_scale ? mid * 1.1 : mid + std::max(1e-3 * std::abs(mid), 1e-3);
  char text[128];
  std::snprintf(text, sizeof text, "set %srange [%.17g:%.17g]\n", axis.c_str(), a, b);
  return text;
}

std::string plot_command(const std::vector<std::string>& clauses) {
  std::string s = "plot \\\n";
  for (std::size_t i = 0; i < clauses.size(); ++i)
    s += "  " + clauses[i] + (i + 1 < clauses.size() ? ", \\\n" : "\n");
  return s;
}

std::string script_head(const PictureFiles& files, const std::string& what, int width_px,
                        int height_px) {
  return "# " + gp_safe_text(files.script) + ": " + what + ", written by gaitcycle plot.\n" +
         "# Redraw it from this folder: gnuplot " + gp_safe_text(files.script) + "  (reads " +
         gp_safe_text(files.data) + ", writes " + gp_safe_text(files.image) + ")\n" +
         "if (!exists('datafile')) datafile = " + gp_quote(files.data) + "\n" +
         "if (!exists('outfile')) outfile = " + gp_quote(files.image) + "\n" +
         "set encoding utf8\n" + terminal_command(files.format, width_px, height_px) + "\n" +
         "set output outfile\n" +
         "set style line 100 lc rgb '#d0d0d0' lw 0.5\n"
         "set grid back ls 100\n"
         "set key box opaque samplen 2.5 spacing 1.1\n";
}

}  // namespace gaitcycle::cli
