#pragma once
// Text in gnuplot scripts: quoting, enhanced-text symbols for state and parameter names,
// axis units, titles, and the head every script starts with.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/parameters.hpp"
#include "plot_files.hpp"

namespace gaitcycle::cli {

// Units of the built-in walkers (README, Model conventions): leg length 1, gravity 1.
inline constexpr const char* kTimeUnit = "[√(l/g)]";
inline constexpr const char* kAngleUnit = "[rad]";
inline constexpr const char* kRateUnit = "[rad/√(l/g)]";

// Okabe-Ito colours: told apart with every common colour-vision deficiency.
inline const std::vector<std::string> kColours = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                  "#E69F00", "#56B4E9", "#000000", "#F0E442"};
inline const std::string& colour(int i) { return kColours[static_cast<std::size_t>(i) % kColours.size()]; }

/// `text` as one line of valid UTF-8: every control byte (below 0x20, and 0x7f) and every
/// byte that is not part of a valid UTF-8 character becomes U+FFFD. The one place text
/// reaching a gnuplot script or data file is made safe: gnuplot ends a command at a
/// newline, so a newline inside a string would start a command of the text's choosing.
std::string gp_safe_text(const std::string& text);

/// gnuplot's single-quoted string of gp_safe_text(text): a quote doubled, nothing else
/// special (gnuplot expands backquotes and macros only outside single quotes).
std::string gp_quote(const std::string& text);

/// A picture's title as a gnuplot string expression: gp_quote'd lines of at most about
/// `width` characters, broken after ", " and joined by "\n" (a long model's parameters would
/// run past the picture's edges on one line).
std::string gp_title(const std::string& text, std::size_t width = 110);

/// Whether `text` is printable UTF-8: no control byte, no invalid sequence.
bool is_printable_utf8(const std::string& text);

/// `text` shown literally in enhanced mode (its ^ _ @ & ~ { } \ escaped), for a
/// single-quoted string.
std::string enhanced_literal(const std::string& text);

/// A state or parameter name as an enhanced-text symbol: greek words become letters, what
/// follows the first underscore a subscript, a trailing `_dot` a time derivative:
/// theta_st -> θ_{st}, theta_st_dot -> dθ_{st}/dt, gamma -> γ, c -> c.
std::string symbol(const std::string& name);

/// Whether the name is a rate (ends in `_dot`).
bool is_rate(const std::string& name);

/// Axis label of a parameter: its symbol in its description's first clause, e.g.
/// "slope angle γ [rad]", "r = foot radius / leg length".
std::string parameter_axis_label(const ParameterSpec& spec);

/// "γ = 0.009, β = 0.5, a = 0.5" for a title (shortest round-trip numbers).
std::string parameters_text(const std::vector<std::string>& names, const Eigen::VectorXd& values);

/// `set Xtics` for about `count` round-numbered tics over [lo, hi] (gnuplot's own choice
/// crowds narrow panels of a multiplot).
std::string tics_command(const std::string& axis, double lo, double hi, int count);

/// `set Xrange` padded around data spanning [lo, hi] if that span is empty to gnuplot, else
/// "" (autoscale draws it): gnuplot warns on an empty range, and a picture whose gnuplot
/// says anything is a failure, which a one-point branch or a constant component would be.
std::string range_command(const std::string& axis, double lo, double hi, bool log_scale = false);

/// "plot \\\n  a, \\\n  b\n": a plot command of these clauses, one per line.
std::string plot_command(const std::vector<std::string>& clauses);

/// The script's first lines: what it draws and how to redraw it, the `datafile` and
/// `outfile` defaults, the encoding, the terminal at the given size and the output.
std::string script_head(const PictureFiles& files, const std::string& what, int width_px,
                        int height_px);

}  // namespace gaitcycle::cli
