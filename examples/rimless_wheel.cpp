// Example: a user-defined walker (the rimless wheel) found and analysed with gaitcycle's
// core, then compared with its closed-form fixed point and multiplier.

#include <cmath>
#include <cstdio>

#include "gaitcycle/newton.hpp"
#include "gaitcycle/stability.hpp"
#include "rimless_wheel.hpp"

int main() {
  const rimless::RimlessWheelModel model;
  Eigen::VectorXd p(2);
  p << 0.08, M_PI / 8;  // gamma, alpha
  const double gamma = p[0], alpha = p[1];
  Eigen::VectorXd guess(2);
  guess << gamma - alpha, 0.5;

  const auto fp = gaitcycle::find_fixed_point_newton(model, guess, p, gaitcycle::NewtonOptions{},
                                                     gaitcycle::IntegratorOptions{});
  if (!fp.converged()) {
    std::fprintf(stderr, "no gait: %s\n", fp.message.c_str());
    return 1;
  }
  const auto stability = gaitcycle::analyze_stability(model, fp.x, p, fp.dP_dx);
  const double exact_rate =
      std::sqrt(4 * std::sin(alpha) * std::sin(gamma)) / std::tan(2 * alpha);
  std::printf("theta_dot* = %.12f (closed form %.12f)\n", fp.x[1], exact_rate);
  std::printf("multiplier = %.12f (closed form cos^2(2 alpha) = %.12f)\n",
              stability.section_multipliers[0].real(), std::pow(std::cos(2 * alpha), 2));
  std::printf("period     = %.12f, %s\n", fp.period, stability.stable ? "stable" : "unstable");
  return 0;
}
