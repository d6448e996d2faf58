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

namespace {

// The order that sorts `values` by decreasing modulus (ties: real, then imaginary part).
std::vector<Eigen::Index> modulus_order(const Eigen::VectorXcd& values) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(values.size()));
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<Eigen::Index>(i);
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index i, Eigen::Index j) {
    const std::complex<double> a = values[i], b = values[j];
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  return order;
}

// Unit length, largest component real and positive: one representative per direction, so
// that outputs do not depend on the eigensolver's arbitrary complex phase.
void normalise_columns(Eigen::MatrixXcd& vectors) {
  for (Eigen::Index c = 0; c < vectors.cols(); ++c) {
    auto v = vectors.col(c);
    Eigen::Index big = 0;
    v.cwiseAbs().maxCoeff(&big);
    const double norm = v.norm();
    if (norm == 0.0 || std::abs(v[big]) == 0.0) continue;
    v *= std::conj(v[big]) / (std::abs(v[big]) * norm);
  }
}

}  // namespace

Eigen::VectorXcd sort_by_modulus(const Eigen::VectorXcd& values) {
  const std::vector<Eigen::Index> order = modulus_order(values);
  Eigen::VectorXcd sorted(values.size());
  for (std::size_t i = 0; i < order.size(); ++i) sorted[static_cast<Eigen::Index>(i)] = values[order[i]];
  return sorted;
}

void sorted_eigen_pairs(const Eigen::MatrixXd& A, Eigen::VectorXcd& values,
                        Eigen::MatrixXcd& vectors) {
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(A, true);
  const std::vector<Eigen::Index> order = modulus_order(eig.eigenvalues());
  values.resize(A.rows());
  vectors.resize(A.rows(), A.rows());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    values[k] = eig.eigenvalues()[order[i]];
    vectors.col(k) = eig.eigenvectors().col(order[i]);
  }
  normalise_columns(vectors);
}

Stability analyze_stability(const Eigen::MatrixXd& dP_dx, const Eigen::VectorXd& flow) {
  const Eigen::Index n = dP_dx.rows();
  Stability s;
  sorted_eigen_pairs(dP_dx, s.multipliers, s.eigenvectors);
  // Householder QR of f gives an orthonormal basis whose first vector is f / |f|.
  const Eigen::MatrixXd basis = Eigen::HouseholderQR<Eigen::MatrixXd>(flow).householderQ();
  const Eigen::MatrixXd Q = basis.rightCols(n - 1);
  s.section_jacobian = Q.transpose() * dP_dx * Q;
  sorted_eigen_pairs(s.section_jacobian, s.section_multipliers, s.section_eigenvectors);
  // DP Q w = mu Q w + c f with DP f = 0, so DP Q w / mu is an eigenvector of DP (mu != 0).
  const Eigen::MatrixXcd Qw = Q * s.section_eigenvectors;
  s.section_eigenvectors = dP_dx * Qw;
  for (Eigen::Index i = 0; i < Qw.cols(); ++i)
    if (s.section_multipliers[i] == 0.0) s.section_eigenvectors.col(i) = Qw.col(i);
  normalise_columns(s.section_eigenvectors);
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
  sorted_eigen_pairs(dP_dx, s.multipliers, s.eigenvectors);
  // The step map sends everything into the section's tangent space V (n - 1 dims): in the
  // basis [V, w] it is [[V^T DP V, *], [0, 0]], so its spectrum is V^T DP V's and one zero.
  const Eigen::MatrixXd& V = section_basis;
  s.section_jacobian = V.transpose() * dP_dx * V;
  // DP V = V (V^T DP V) since DP maps into span V: V w is an eigenvector of DP itself.
  sorted_eigen_pairs(s.section_jacobian, s.section_multipliers, s.section_eigenvectors);
  s.section_eigenvectors = V * s.section_eigenvectors;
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
