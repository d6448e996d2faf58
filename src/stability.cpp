#include "gaitcycle/stability.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Householder>
#include <Eigen/QR>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

Eigen::VectorXcd sort_by_modulus(const Eigen::VectorXcd& values) {
  std::vector<std::complex<double>> v(values.data(), values.data() + values.size());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  return Eigen::Map<Eigen::VectorXcd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Stability analyze_stability(const Eigen::MatrixXd& dP_dx, const Eigen::VectorXd& flow) {
  const Eigen::Index n = dP_dx.rows();
  Stability s;
  s.multipliers = sort_by_modulus(Eigen::EigenSolver<Eigen::MatrixXd>(dP_dx, false).eigenvalues());
  // Householder QR of f gives an orthonormal basis whose first vector is f / |f|.
  const Eigen::MatrixXd basis = Eigen::HouseholderQR<Eigen::MatrixXd>(flow).householderQ();
  const Eigen::MatrixXd Q = basis.rightCols(n - 1);
  s.section_jacobian = Q.transpose() * dP_dx * Q;
  s.section_multipliers =
      sort_by_modulus(Eigen::EigenSolver<Eigen::MatrixXd>(s.section_jacobian, false).eigenvalues());
  s.max_abs_multiplier = n > 1 ? std::abs(s.section_multipliers[0]) : 0.0;
  s.stable = s.max_abs_multiplier < 1.0;
  return s;
}

Stability analyze_stability_on_section(const Eigen::MatrixXd& dP_dx,
                                       const Eigen::MatrixXd& section_basis) {
  const Eigen::Index n = dP_dx.rows();
  if (dP_dx.cols() != n || section_basis.rows() != n || section_basis.cols() != n - 1)
    throw std::invalid_argument("analyze_stability_on_section: dP_dx is " + std::to_string(n) +
                                " x " + std::to_string(dP_dx.cols()) + " and the section basis " +
                                std::to_string(section_basis.rows()) + " x " +
                                std::to_string(section_basis.cols()) + "; accepted: n x n and n x (n - 1)");
  Stability s;
  s.multipliers = sort_by_modulus(Eigen::EigenSolver<Eigen::MatrixXd>(dP_dx, false).eigenvalues());
  // The step map sends everything into the section's tangent space V (n - 1 dims): in the
  // basis [V, w] it is [[V^T DP V, *], [0, 0]], so its spectrum is V^T DP V's and one zero.
  const Eigen::MatrixXd& V = section_basis;
  s.section_jacobian = V.transpose() * dP_dx * V;
  s.section_multipliers =
      sort_by_modulus(Eigen::EigenSolver<Eigen::MatrixXd>(s.section_jacobian, false).eigenvalues());
  s.max_abs_multiplier = s.section_multipliers.size() ? std::abs(s.section_multipliers[0]) : 0.0;
  s.stable = s.max_abs_multiplier < 1.0;
  return s;
}

Stability analyze_stability(const HybridModel& model, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& p, const Eigen::MatrixXd& dP_dx,
                            const IntegratorOptions& integrator) {
  const StepResult step = simulate_step(model, x, p, integrator, Sensitivity::kState);
  if (step.completed()) return analyze_stability_on_section(dP_dx, step.section_basis);
  // No step from x (not a gait): the flow direction, for models whose phase 0 uses the
  // section's coordinates.
  if (model.info().phase_dim(0) != x.size())
    throw InvalidInput("analyze_stability: no step completes from the state given, and the "
                       "model's phase 0 does not use the section's coordinates");
  Eigen::VectorXd f(x.size());
  model.flow(0, x.data(), p.data(), f.data(), nullptr, nullptr);
  return analyze_stability(dP_dx, f);
}

}  // namespace gaitcycle
