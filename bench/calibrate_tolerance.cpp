// Where IntegratorOptions::kToleranceScale comes from: the simplest walker's long gait at
// slope 0.009 found by Newton on its step map (on the section phi = 2 theta, central
// differences for the Jacobian: Newton converges to the fixed point of the computed map
// whatever its Jacobian's accuracy) with each integrator, every integrator tolerance,
// against the same with DOP853 at 1e-14. Integrators: Boost.Odeint's dense-output
// Dormand-Prince 5 (what gaitcycle used before DOP853, with which its accuracies were set)
// and DOP853 (src/dop853_stepper.hpp) with dop853.f's root-mean-square norm or the max
// norm, at the nominal tolerance times 1, 1/2, 1/4 and 1/8. Events as in
// src/phase_integrator.cpp: a sign change of g = 2 theta - phi between step ends, refined
// with TOMS 748 on the dense output. Prints the fixed point's and the period's errors and
// the integrator steps of one step of the walker.

#include <Eigen/Dense>
#include <array>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <utility>

#include "../src/dop853_stepper.hpp"

namespace {

using S4 = std::array<double, 4>;
constexpr double kGamma = 0.009;

struct Simplest {
  void operator()(const S4& x, S4& dx, double) const {
    const double s = std::sin(x[0] - kGamma), c = std::cos(x[0] - kGamma), sp = std::sin(x[1]);
    dx[0] = x[2];
    dx[1] = x[3];
    dx[2] = s;
    dx[3] = s + x[2] * x[2] * sp - c * sp;
  }
};

double guard(const S4& x) { return 2.0 * x[0] - x[1]; }

struct StepEnd {
  double period;
  S4 x_plus;
  long steps;
};

// One step from x0 (on the guard): to the heel strike, then Garcia's impact.
template <class Dense>
StepEnd step(Dense& dense, const S4& x0) {
  Simplest system;
  dense.initialize(x0, 0.0, 1e-3);
  double g_prev = 0.0;  // starts on the guard: the zero being left
  S4 z;
  long steps = 0;
  while (true) {
    dense.do_step(std::ref(system));
    ++steps;
    const double g1 = guard(dense.current_state());
    if (g_prev > 0.0 && g1 <= 0.0) {
      auto g_at = [&](double t) {
        dense.calc_state(t, z);
        return guard(z);
      };
      std::uintmax_t iterations = 100;
      const auto root = boost::math::tools::toms748_solve(
          g_at, dense.previous_time(), dense.current_time(), g_prev, g1,
          boost::math::tools::eps_tolerance<double>(std::numeric_limits<double>::digits - 3),
          iterations);
      dense.calc_state(root.second, z);
      const double c = std::cos(2.0 * z[0]);
      return {root.second, {-z[0], -2.0 * z[0], c * z[2], c * (1.0 - c) * z[2]}, steps};
    }
    g_prev = g1;
  }
}

enum class Kind { kDopri5, kDop853Rms, kDop853Max };

StepEnd step(Kind kind, double tol, const S4& x0) {
  if (kind == Kind::kDopri5) {
    auto dense = boost::numeric::odeint::make_dense_output(
        tol, tol, boost::numeric::odeint::runge_kutta_dopri5<S4>());
    return step(dense, x0);
  }
  gaitcycle::detail::Dop853DenseOutput<S4> dense(tol, tol);
  dense.set_max_norm(kind == Kind::kDop853Max);
  return step(dense, x0);
}

struct FixedPoint {
  Eigen::Vector3d u;  // theta, theta_dot, phi_dot (phi = 2 theta)
  double period;
  long steps;
};

FixedPoint fixed_point(Kind kind, double tol) {
  auto state = [](const Eigen::Vector3d& u) { return S4{u[0], 2.0 * u[0], u[1], u[2]}; };
  auto defect = [&](const Eigen::Vector3d& u) {
    const StepEnd e = step(kind, tol, state(u));
    return Eigen::Vector3d(e.x_plus[0] - u[0], e.x_plus[2] - u[1], e.x_plus[3] - u[2]);
  };
  Eigen::Vector3d u(0.2003109, -0.1998325, -0.0158230);
  for (int it = 0; it < 8; ++it) {
    Eigen::Matrix3d J;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d a = u, b = u;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      J.col(j) = (defect(a) - defect(b)) / 2e-6;
    }
    u -= J.lu().solve(defect(u));
  }
  const StepEnd e = step(kind, tol, state(u));
  return {u, e.period, e.steps};
}

}  // namespace

int main() {
  const FixedPoint ref = fixed_point(Kind::kDop853Max, 1e-14);
  std::printf("reference (DOP853, max norm, 1e-14): theta* = %.14f, T = %.12f\n", ref.u[0],
              ref.period);
  std::printf("%-8s %-22s %10s %10s %6s\n", "tol", "integrator", "|dx*|", "dT", "steps");
  for (const double tol : {1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
    const FixedPoint d = fixed_point(Kind::kDopri5, tol);
    std::printf("%-8.0e %-22s %10.2e %10.2e %6ld\n", tol, "odeint dopri5",
                (d.u - ref.u).lpNorm<Eigen::Infinity>(), d.period - ref.period, d.steps);
    for (const Kind kind : {Kind::kDop853Rms, Kind::kDop853Max})
      for (const double scale : {1.0, 0.5, 0.25, 0.125}) {
        const FixedPoint r = fixed_point(kind, tol * scale);
        char label[64];
        std::snprintf(label, sizeof label, "DOP853 %s x %g", kind == Kind::kDop853Rms ? "rms" : "max",
                      scale);
        std::printf("%-8s %-22s %10.2e %10.2e %6ld\n", "", label,
                    (r.u - ref.u).lpNorm<Eigen::Infinity>(), r.period - ref.period, r.steps);
      }
  }
}
