#pragma once
/// @file
/// Floquet multipliers of a period-one gait: the eigenvalues of the Jacobian of the step
/// map P at its fixed point x*.
///
/// P maps every state to the post-impact section, and a perturbation along the flow f(x*)
/// only shifts the step in time, so DP f = 0: one structural zero, with eigenvector f. With
/// an orthonormal basis [f/|f|, Q] of R^n, Q^T DP Q is the Jacobian of the map restricted to
/// the section (n - 1 multipliers, the structural zero removed); its eigenvalues are the
/// nonzero-by-construction part of DP's spectrum. For the simplest walker a second zero
/// remains (massless swing leg: the post-impact state ignores the swing rate).

#include <Eigen/Core>

#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// Multipliers of a gait and their verdict.
struct Stability {
  Eigen::VectorXcd multipliers;          ///< eigenvalues of DP (n), by decreasing modulus
  /// n x n: column i is a unit eigenvector of DP for multipliers[i] (DP v = mu v), its
  /// largest component real and positive; e.g. the direction of a period doubling at -1.
  Eigen::MatrixXcd eigenvectors;
  Eigen::VectorXcd section_multipliers;  ///< of the map on the section (n - 1), likewise
  /// n x (n - 1): column i, in the section's coordinates, an eigenvector of DP for
  /// section_multipliers[i] (V w for the eigenvector w of V^T DP V), normalised likewise
  /// (from the flow's basis Q: DP Q w / mu, for mu != 0).
  Eigen::MatrixXcd section_eigenvectors;
  Eigen::MatrixXd section_jacobian;      ///< Q^T DP Q
  double max_abs_multiplier = 0.0;       ///< largest modulus
  bool stable = false;                   ///< every multiplier strictly inside the unit circle
};

/// `dP_dx` is the n x n step-map Jacobian at the fixed point, `flow` f(x*) in phase 0, for
/// models whose phase 0 uses the section's coordinates (then DP f = 0).
Stability analyze_stability(const Eigen::MatrixXd& dP_dx, const Eigen::VectorXd& flow);

/// The multipliers of the map on the section from its tangent space: `section_basis` is
/// n x (n - 1) orthonormal (StepResult::section_basis at the fixed point). Works for every
/// model, phases of their own sizes included (there the flow at the section is not a
/// direction of the section's coordinates).
Stability analyze_stability_on_section(const Eigen::MatrixXd& dP_dx,
                                       const Eigen::MatrixXd& section_basis);

/// The same at the fixed point x of `model`: one step simulated with sensitivities gives
/// the section's tangent space.
Stability analyze_stability(const HybridModel& model, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& p, const Eigen::MatrixXd& dP_dx,
                            const IntegratorOptions& integrator = {});

/// Sorts complex values by decreasing modulus (ties: decreasing real, then imaginary part).
Eigen::VectorXcd sort_by_modulus(const Eigen::VectorXcd& values);

/// The eigenvalues of the square matrix A sorted as sort_by_modulus, and its eigenvectors in
/// the same order (columns of `vectors`, unit length, largest component real and positive).
void sorted_eigen_pairs(const Eigen::MatrixXd& A, Eigen::VectorXcd& values,
                        Eigen::MatrixXcd& vectors);

}  // namespace gaitcycle
