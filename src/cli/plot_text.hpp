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

/// gnuplot's single-quoted string: no escapes, a quote doubled.
std::string gp_quote(const std::string& text);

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

/// "plot \\\n  a, \\\n  b\n": a plot command of these clauses, one per line.
std::string plot_command(const std::vector<std::string>& clauses);

/// The script's first lines: what it draws and how to redraw it, the `datafile` and
/// `outfile` defaults, the encoding, the terminal at the given size and the output.
std::string script_head(const PictureFiles& files, const std::string& what, int width_px,
                        int height_px);

}  // namespace gaitcycle::cli
