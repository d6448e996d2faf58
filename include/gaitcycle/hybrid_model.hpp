#pragma once
/// @file
/// The model-agnostic description of a passive walker as a hybrid system.
///
/// A step is an ordered cycle of phases k = 0..K-1. It starts on the section (the states
/// just after the last phase's reset, n = state_dim coordinates), enters phase 0
/// (z = E(x), n_0 = phase_dim(0) coordinates; E is the identity unless the model says
/// otherwise). In phase k the state (n_k coordinates) follows z' = f_k(z, p) until the
/// guard g_k(z, p) crosses zero in the phase's direction at a state the model admits as a
/// real event; then z+ = Delta_k(z-, p) starts phase k + 1 (n_k+1 coordinates); the last
/// phase's reset returns to the section (n coordinates). Phases may have their own state
/// sizes (a kneed walker: 6 while the knee is free, 4 once it is locked); the step map
/// P(x) = Delta_K-1 o ... o Delta_0 o E maps the section to itself. The core only ever talks
/// to this interface: concrete walkers (ours in problems/, or a user's own) implement it,
/// normally through AutoDiffModel<Walker> (one state size) or PhasedAutoDiffModel<Walker>
/// (a size per phase), so that every Jacobian comes from Eigen's AutoDiff.
///
/// All arrays are raw, column-major, of the sizes stated (n = state_dim, n_k =
/// phase_dim(k), m = parameter count); optional outputs are skipped when their pointer is
/// null (ceres' convention).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "gaitcycle/parameters.hpp"

namespace gaitcycle {

/// The sign change of the guard that makes an event.
enum class GuardDirection {
  kDecreasing,  ///< g goes from > 0 to <= 0
  kIncreasing,  ///< g goes from < 0 to >= 0
};

/// What the model says about a state during a phase (checked at every accepted step).
enum class FallKind {
  kNone,      ///< still walking
  kForward,   ///< e.g. the stance leg rotated past horizontal in the walking direction
  kBackward,  ///< e.g. the walker rolled back past horizontal
};

/// Static description of a model: names for output, phases, parameters.
struct ModelInfo {
  std::string name;                      ///< registry key, e.g. "compass"
  std::string description;               ///< one line for `gaitcycle models`
  std::vector<std::string> state_names;  ///< size n: the section's coordinates
  /// Each phase's own state names (size K, one list per phase), for models whose phases
  /// have their own state sizes. Empty: every phase uses state_names.
  std::vector<std::vector<std::string>> phase_state_names;
  std::vector<std::string> phase_names;  ///< size K >= 1
  std::vector<ParameterSpec> parameters; ///< size m, in the order of the parameter vector
  /// Optional bounds on the state (size n each, or empty for none) that keep solvers in
  /// the physical region, e.g. the stance leg above the slope.
  std::vector<double> state_lower;
  std::vector<double> state_upper;  ///< upper state bounds (size n, or empty), as `state_lower`
  /// Default box (size n each, or empty) in which the global search looks for gaits, for
  /// models without a search map of their own (HybridModel::search_point).
  std::vector<double> search_lower;
  std::vector<double> search_upper;  ///< upper corner of that box (size n, or empty)
  /// Coordinates that the others fix on the section (the states just after the step's last
  /// reset, where every step starts), e.g. phi (= 2 theta_st for symmetric feet) for the
  /// bipeds; HybridModel::complete_section_state computes them. Empty: every coordinate is
  /// free (the model does not describe its section).
  std::vector<int> section_dependent;
  /// Start of the paper's IVP warm start (size n, or empty if the model has none).
  std::vector<double> ivp_start;
  /// n, the state dimension.
  int state_dim() const { return static_cast<int>(state_names.size()); }
  /// n_k, the state dimension of phase k.
  int phase_dim(int k) const {
    return phase_state_names.empty() ? state_dim()
                                     : static_cast<int>(phase_state_names[k].size());
  }
  /// The names of phase k's state coordinates.
  const std::vector<std::string>& phase_names_of_state(int k) const {
    return phase_state_names.empty() ? state_names : phase_state_names[k];
  }
  /// K, the phases per step.
  int phase_count() const { return static_cast<int>(phase_names.size()); }
  /// m, the parameter count.
  int parameter_count() const { return static_cast<int>(parameters.size()); }
};

/// The walker's mechanics at one state, for the physical checks (feasibility.hpp) and for
/// pictures. Slope frame: x along the slope in the walking direction, y the outward
/// normal; positions relative to the phase's reference point on the slope (the stance
/// contact at the phase start for pivoting feet). Units: the model's (leg length 1,
/// gravity 1 for the built-in walkers).
struct BodyState {
  double total_mass = 0.0;                           ///< the weight is total_mass * |gravity|
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();  ///< acceleration of gravity
  Eigen::Vector2d com = Eigen::Vector2d::Zero();           ///< centre of mass
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();  ///< its velocity
  Eigen::Vector2d com_acceleration = Eigen::Vector2d::Zero();  ///< along the phase's flow
  Eigen::Vector2d stance_contact = Eigen::Vector2d::Zero();    ///< where the stance foot touches
  /// Height above the slope of the lowest point of the swing foot (negative: below it).
  double swing_foot_height = 0.0;
  /// Velocity of the swing foot's point that carried the walker before the step's last
  /// reset (the trailing foot's contact: for flat feet its toe), meaningful in phase 0.
  Eigen::Vector2d trailing_contact_velocity = Eigen::Vector2d::Zero();
  /// Polylines that draw the walker (legs, feet), in the same frame.
  std::vector<std::vector<Eigen::Vector2d>> outline;
};

/// A walker as a hybrid system (see the file's description). Implementations must be
/// immutable (const methods that keep no state between calls; AutoDiffModel is): one model
/// is then shared by any number of threads and solvers.
class HybridModel {
 public:
  virtual ~HybridModel() = default;

  /// Names, sizes (n, K, m), parameter specs and optional bounds of the model.
  virtual const ModelInfo& info() const = 0;

  /// dx[n_k] = f_phase(x, p) for x[n_k]; dfdx[n_k*n_k], dfdp[n_k*m] optional.
  virtual void flow(int phase, const double* x, const double* p, double* dx, double* dfdx,
                    double* dfdp) const = 0;

  /// Optional: the right-hand side of the variational equations, without forming the
  /// Jacobians: dx[n_k] = f_phase(x, p) for x[n_k] and
  /// @verbatim
  ///   dPhi[n_k*n_k]  = df/dx Phi            for Phi[n_k*n_k],
  ///   dPhip[n_k*m]   = df/dx Phip + df/dp   for Phip[n_k*m] (optional: Phip and dPhip
  ///                                         both given or both null),
  /// @endverbatim
  /// column-major, the outputs not overlapping the inputs. simulate_step calls it at every
  /// stage of an integration with sensitivities. The default forms df/dx and df/dp with
  /// flow() and multiplies; AutoDiffModel seeds its AutoDiff with the columns of Phi and
  /// Phip instead (autodiff::tangent_linear: one evaluation, no product).
  virtual void flow_tangent(int phase, const double* x, const double* p, const double* Phi,
                            const double* Phip, double* dx, double* dPhi, double* dPhip) const {
    const int n = info().phase_dim(phase), m = info().parameter_count();
    std::vector<double> A(static_cast<std::size_t>(n) * n),
        B(Phip ? static_cast<std::size_t>(n) * m : 0);
    flow(phase, x, p, dx, A.data(), Phip ? B.data() : nullptr);
    using Map = Eigen::Map<Eigen::MatrixXd>;
    using ConstMap = Eigen::Map<const Eigen::MatrixXd>;
    const ConstMap a(A.data(), n, n);
    Map(dPhi, n, n).noalias() = a * ConstMap(Phi, n, n);
    if (Phip) {
      Map out(dPhip, n, m);
      out.noalias() = a * ConstMap(Phip, n, m);
      out += ConstMap(B.data(), n, m);
    }
  }

  /// Returns g_phase(x, p) for x[n_k]; dgdx[n_k], dgdp[m] optional.
  virtual double guard(int phase, const double* x, const double* p, double* dgdx,
                       double* dgdp) const = 0;

  /// The direction in which the guard of `phase` must cross zero for an event.
  virtual GuardDirection guard_direction(int phase) const = 0;

  /// Whether a zero of the guard at x is a real event (e.g. heel strike only once the
  /// swing foot is ahead of the stance foot; the mid-stance scuff is not one).
  virtual bool event_admissible(int phase, const double* x, const double* p) const = 0;

  /// xplus[n'] = Delta_phase(x, p) for x[n_k], n' = n_k+1 (the section's n after the last
  /// phase); dRdx[n'*n_k], dRdp[n'*m] optional.
  virtual void reset(int phase, const double* x, const double* p, double* xplus, double* dRdx,
                     double* dRdp) const = 0;

  /// Optional: the state z[n_0] phase 0 starts from, for the section state x[n] (e.g. the
  /// new swing knee unlocking with the shank along the thigh); dzdx[n_0*n], dzdp[n_0*m]
  /// optional. The default, for models whose phase 0 uses the section's coordinates, is
  /// the identity.
  virtual void enter(const double* x, const double* p, double* z, double* dzdx,
                     double* dzdp) const {
    (void)p;
    const int n = info().state_dim(), m = info().parameter_count();
    for (int i = 0; i < n; ++i) z[i] = x[i];
    if (dzdx)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) dzdx[i + n * j] = i == j ? 1.0 : 0.0;
    if (dzdp)
      for (int k = 0; k < n * m; ++k) dzdp[k] = 0.0;
  }

  /// Optional: why the parameters p, each inside its declared range, do not make a valid
  /// model together (e.g. leg segments that do not add up to the leg length), in one line
  /// naming them; empty when they do. Every solver checks it with the ranges.
  virtual std::string parameter_conflict(const double* p) const {
    (void)p;
    return {};
  }

  /// Whether the walker has fallen at state x[n_k] during the phase.
  virtual FallKind check_fall(int phase, const double* x, const double* p) const = 0;

  /// Optional: puts x[n] on the section by computing its ModelInfo::section_dependent
  /// coordinates from the others. Returns false when no state of the section has those
  /// free coordinates. Models without a section description leave x as it is.
  virtual bool complete_section_state(double* x, const double* p) const {
    (void)x, (void)p;
    return true;
  }

  /// Optional: the walker's mechanics at x[n_k] in the phase (see BodyState). Returns false if
  /// the model does not describe its body; then no physical checks or pictures are made.
  virtual bool body_state(int phase, const double* x, const double* p, BodyState& out) const {
    (void)phase, (void)x, (void)p, (void)out;
    return false;
  }

  /// Optional: where the next phase's reference point (the origin of BodyState's frame)
  /// lies in this phase's frame, after the event at the pre-reset state x: shift[2]. For
  /// pictures that follow the walker down the slope. Returns false if the model has none.
  virtual bool frame_shift(int phase, const double* x, const double* p, double* shift) const {
    (void)phase, (void)x, (void)p, (void)shift;
    return false;
  }

  /// Optional: the dimension d of the global search's default region (0: the model has
  /// none, and ModelInfo::search_lower/upper apply).
  virtual int search_dimension() const { return 0; }

  /// Optional: the global search's default region at parameters p, as a map from the unit
  /// cube [0, 1]^d onto section states, x[n] = X(u[d]), that holds the model's gaits: the
  /// model picks coordinates and scales (e.g. a log scale for step angles, rates in
  /// proportion to them) from its parameters. Returns false where u maps to no state.
  virtual bool search_point(const double* u, const double* p, double* x) const {
    (void)u, (void)p, (void)x;
    return false;
  }

  /// Optional: the event of the paper's IVP warm start for the phase, a function whose
  /// every zero (decreasing) is an event, e.g. the swing foot's height, scuffs included;
  /// dgdx[n_k] optional. Returns false if the model has none.
  virtual bool warm_start_guard(int phase, const double* x, const double* p, double* value,
                                double* dgdx) const {
    (void)phase, (void)x, (void)p, (void)value, (void)dgdx;
    return false;
  }

  /// Optional: the jump applied at a warm-start event, e.g. the impact map evaluated on the
  /// heel-strike section (the paper's Appendix B jump); xplus as reset's. Returns false to
  /// use reset.
  virtual bool warm_start_reset(int phase, const double* x, const double* p, double* xplus) const {
    (void)phase, (void)x, (void)p, (void)xplus;
    return false;
  }
};

}  // namespace gaitcycle
