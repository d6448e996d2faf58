#pragma once
/// @file
/// AutoDiffModel<Walker>: turns a walker written once, templated on the scalar type, into
/// a HybridModel whose Jacobians (df/dx, df/dp, dg/dx, dg/dp, dDelta/dx, dDelta/dp) come
/// from Eigen's forward-mode AutoDiff. This is how every walker in problems/ is built, and
/// how a user's own walker plugs in.
///
/// A Walker is a class with
/// @code
///   static constexpr int kStateDim, kParamDim;
///   static ModelInfo info();
///   template <class T> static State<T> flow(int phase, const State<T>&, const Params<T>&);
///   template <class T> static T guard(int phase, const State<T>&, const Params<T>&);
///   template <class T> static State<T> reset(int phase, const State<T>&, const Params<T>&);
///   static GuardDirection guard_direction(int phase);
///   static bool event_admissible(int phase, const State<double>&, const Params<double>&);
///   static FallKind check_fall(int phase, const State<double>&, const Params<double>&);
/// @endcode
/// and optionally
/// @code
///   template <class T> static T warm_start_guard(int phase, const State<T>&, const Params<T>&);
///   static State<double> warm_start_reset(int phase, const State<double>&, const Params<double>&);
///   static bool complete_section_state(State<double>&, const Params<double>&);
///   static std::string parameter_conflict(const Params<double>&);  // "" when valid
///   static constexpr int kSearchDimension;  // with
///   static bool search_point(const double* u, const Params<double>&, State<double>& x);
///   template <class T> static CenterOfMass<T> center_of_mass(int phase, const State<T>&, const Params<T>&);
///   static void body(int phase, const State<double>&, const Params<double>&, BodyState&);
///   static Eigen::Vector2d frame_shift(int phase, const State<double>&, const Params<double>&);
/// @endcode
/// (center_of_mass and body together give body_state: body fills everything but the
/// centre of mass, whose acceleration comes from AutoDiff of its velocity along the flow).
/// where `State<T>` = `Eigen::Matrix<T, kStateDim, 1>` and `Params<T>` =
/// `Eigen::Matrix<T, kParamDim, 1>`. See examples/rimless_wheel.hpp for a complete
/// user-defined walker.

#include <Eigen/Core>
#include <string>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

#include "gaitcycle/autodiff_jacobian.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle {

/// Whether walker W defines the optional `warm_start_guard<T>(phase, x, p)`.
template <class W, class = void>
struct HasWarmStartGuard : std::false_type {};
template <class W>
struct HasWarmStartGuard<W, std::void_t<decltype(W::template warm_start_guard<double>(
                                0, std::declval<const Eigen::Matrix<double, W::kStateDim, 1>&>(),
                                std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>()))>>
    : std::true_type {};

/// Whether walker W defines the optional `warm_start_reset(phase, x, p)`.
template <class W, class = void>
struct HasWarmStartReset : std::false_type {};
template <class W>
struct HasWarmStartReset<W, std::void_t<decltype(W::warm_start_reset(
                                0, std::declval<const Eigen::Matrix<double, W::kStateDim, 1>&>(),
                                std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>()))>>
    : std::true_type {};

/// Whether walker W defines the optional `complete_section_state(x, p)`.
template <class W, class = void>
struct HasCompleteSection : std::false_type {};
template <class W>
struct HasCompleteSection<W, std::void_t<decltype(W::complete_section_state(
                                 std::declval<Eigen::Matrix<double, W::kStateDim, 1>&>(),
                                 std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>()))>>
    : std::true_type {};

/// Whether walker W defines the optional search map (`kSearchDimension`, `search_point`).
template <class W, class = void>
struct HasSearchMap : std::false_type {};
template <class W>
struct HasSearchMap<W, std::void_t<decltype(W::kSearchDimension),
                                   decltype(W::search_point(
                                       std::declval<const double*>(),
                                       std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>(),
                                       std::declval<Eigen::Matrix<double, W::kStateDim, 1>&>()))>>
    : std::true_type {};

/// Whether walker W defines the optional `parameter_conflict(p)`.
template <class W, class = void>
struct HasParameterConflict : std::false_type {};
template <class W>
struct HasParameterConflict<W, std::void_t<decltype(W::parameter_conflict(
                                   std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>()))>>
    : std::true_type {};

/// Throws InvalidInput naming the model if a ModelInfo list `what` has `size` entries where
/// the walker's compile-time sizes say `expected`: a mismatch would index out of bounds later.
inline void check_info_size(const ModelInfo& info, const std::string& what, std::size_t size,
                            std::size_t expected) {
  if (size != expected)
    throw InvalidInput("model '" + info.name + "': ModelInfo::" + what + " has " +
                       std::to_string(size) + " entries, the walker declares " +
                       std::to_string(expected));
}

/// Checks a walker's ModelInfo against n section coordinates and m parameters: state
/// names, parameters, bounds, search box, ivp_start, section_dependent (AutoDiffModel and
/// PhasedAutoDiffModel, when made).
inline void check_walker_info(const ModelInfo& info, std::size_t n, std::size_t m) {
  check_info_size(info, "state_names", info.state_names.size(), n);
  check_info_size(info, "parameters", info.parameters.size(), m);
  for (const auto* bounds : {&info.state_lower, &info.state_upper, &info.search_lower,
                             &info.search_upper, &info.ivp_start})
    if (!bounds->empty()) check_info_size(info, "state bounds / search box / ivp_start", bounds->size(), n);
  for (int i : info.section_dependent)
    if (i < 0 || std::size_t(i) >= n)
      throw InvalidInput("model '" + info.name + "': ModelInfo::section_dependent index " +
                         std::to_string(i) + " is not a state coordinate");
}

/// Position and velocity of a walker's centre of mass, in the frame of BodyState.
template <class T>
struct CenterOfMass {
  Eigen::Matrix<T, 2, 1> position;  ///< slope frame, from the phase's reference point
  Eigen::Matrix<T, 2, 1> velocity;  ///< its time derivative
};

/// Whether walker W defines the optional `frame_shift(phase, x, p)`.
template <class W, class = void>
struct HasFrameShift : std::false_type {};
template <class W>
struct HasFrameShift<W, std::void_t<decltype(W::frame_shift(
                            0, std::declval<const Eigen::Matrix<double, W::kStateDim, 1>&>(),
                            std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>()))>>
    : std::true_type {};

/// Whether walker W defines the optional `center_of_mass<T>` and `body`.
template <class W, class = void>
struct HasBody : std::false_type {};
template <class W>
struct HasBody<W, std::void_t<decltype(W::template center_of_mass<double>(
                                 0, std::declval<const Eigen::Matrix<double, W::kStateDim, 1>&>(),
                                 std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>())),
                             decltype(W::body(
                                 0, std::declval<const Eigen::Matrix<double, W::kStateDim, 1>&>(),
                                 std::declval<const Eigen::Matrix<double, W::kParamDim, 1>&>(),
                                 std::declval<BodyState&>()))>> : std::true_type {};

/// A HybridModel made from a scalar-templated Walker (see the file's description); every
/// Jacobian is forward-mode AutoDiff of the walker's own functions. Immutable once made.
template <class Walker>
class AutoDiffModel final : public HybridModel {
 public:
  static constexpr int N = Walker::kStateDim;  ///< state dimension n
  static constexpr int M = Walker::kParamDim;  ///< parameter count m
  /// State vector (size n) of scalar T.
  template <class T>
  using State = Eigen::Matrix<T, N, 1>;
  /// Parameter vector (size m) of scalar T.
  template <class T>
  using Params = Eigen::Matrix<T, M, 1>;

  /// Checks Walker::info() against the compile-time sizes: a mismatch would index out of
  /// bounds later. Throws InvalidInput naming the model and the sizes.
  AutoDiffModel() : info_(Walker::info()) {
    check_walker_info(info_, N, M);
    if (info_.phase_names.empty())
      throw InvalidInput("model '" + info_.name + "': ModelInfo::phase_names is empty");
  }

  /// Walker::info(), made once at construction.
  const ModelInfo& info() const override { return info_; }

  void flow(int phase, const double* x, const double* p, double* dx, double* dfdx,
            double* dfdp) const override {
    autodiff::vector_jacobian<N, M>(x, p, dx, dfdx, dfdp, [phase](const auto& xs, const auto& ps) {
      return Walker::flow(phase, xs, ps);
    });
  }

  /// The variational right-hand side in AutoDiff's tangent-linear mode, seeded with the
  /// columns of Phi (and Phip): see HybridModel::flow_tangent.
  void flow_tangent(int phase, const double* x, const double* p, const double* Phi,
                    const double* Phip, double* dx, double* dPhi, double* dPhip) const override {
    autodiff::tangent_linear<N, M>(x, p, Phi, Phip, dx, dPhi, dPhip,
                                   [phase](const auto& xs, const auto& ps) {
                                     return Walker::flow(phase, xs, ps);
                                   });
  }

  double guard(int phase, const double* x, const double* p, double* dgdx,
               double* dgdp) const override {
    return autodiff::scalar_jacobian<N, M>(x, p, dgdx, dgdp, [phase](const auto& xs, const auto& ps) {
      return Walker::guard(phase, xs, ps);
    });
  }

  /// Walker::guard_direction(phase).
  GuardDirection guard_direction(int phase) const override {
    return Walker::guard_direction(phase);
  }

  bool event_admissible(int phase, const double* x, const double* p) const override {
    return Walker::event_admissible(phase, AsState(x), AsParams(p));
  }

  void reset(int phase, const double* x, const double* p, double* xplus, double* dRdx,
             double* dRdp) const override {
    autodiff::vector_jacobian<N, M>(x, p, xplus, dRdx, dRdp, [phase](const auto& xs, const auto& ps) {
      return Walker::reset(phase, xs, ps);
    });
  }

  FallKind check_fall(int phase, const double* x, const double* p) const override {
    return Walker::check_fall(phase, AsState(x), AsParams(p));
  }

  bool complete_section_state(double* x, const double* p) const override {
    if constexpr (HasCompleteSection<Walker>::value) {
      State<double> xs = AsState(x);
      if (!Walker::complete_section_state(xs, AsParams(p))) return false;
      Eigen::Map<State<double>> out(x);
      out = xs;
      return true;
    } else {
      (void)x, (void)p;
      return true;
    }
  }

  /// Walker::parameter_conflict(p) if the walker defines one, else empty.
  std::string parameter_conflict(const double* p) const override {
    if constexpr (HasParameterConflict<Walker>::value)
      return Walker::parameter_conflict(AsParams(p));
    (void)p;
    return {};
  }

  bool body_state(int phase, const double* x, const double* p, BodyState& out) const override {
    if constexpr (HasBody<Walker>::value) {
      const State<double> xs = AsState(x);
      const Params<double> ps = AsParams(p);
      Walker::body(phase, xs, ps, out);
      // d/dt of the centre of mass velocity along the flow: one AutoDiff direction, f.
      const State<double> f = Walker::flow(phase, xs, ps);
      using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
      State<AD> xa;
      Params<AD> pa;
      autodiff::seed_direction<N, M>(x, p, f.data(), xa, pa);
      const CenterOfMass<AD> com = Walker::center_of_mass(phase, xa, pa);
      for (int i = 0; i < 2; ++i) {
        out.com[i] = com.position[i].value();
        out.com_velocity[i] = com.velocity[i].value();
        out.com_acceleration[i] = com.velocity[i].derivatives()[0];
      }
      return true;
    } else {
      (void)phase, (void)x, (void)p, (void)out;
      return false;
    }
  }

  bool frame_shift(int phase, const double* x, const double* p, double* shift) const override {
    if constexpr (HasFrameShift<Walker>::value) {
      const Eigen::Vector2d s = Walker::frame_shift(phase, AsState(x), AsParams(p));
      shift[0] = s[0];
      shift[1] = s[1];
      return true;
    } else {
      (void)phase, (void)x, (void)p, (void)shift;
      return false;
    }
  }

  int search_dimension() const override {
    if constexpr (HasSearchMap<Walker>::value) return Walker::kSearchDimension;
    return 0;
  }

  bool search_point(const double* u, const double* p, double* x) const override {
    if constexpr (HasSearchMap<Walker>::value) {
      State<double> xs;
      if (!Walker::search_point(u, AsParams(p), xs)) return false;
      Eigen::Map<State<double>> out(x);
      out = xs;
      return true;
    } else {
      (void)u, (void)p, (void)x;
      return false;
    }
  }

  /// Forwards Walker::warm_start_guard(phase, x, p) if the walker defines one.
  bool warm_start_guard(int phase, const double* x, const double* p, double* value,
                        double* dgdx) const override {
    if constexpr (HasWarmStartGuard<Walker>::value) {
      *value = autodiff::scalar_jacobian<N, M>(x, p, dgdx, nullptr,
                                               [phase](const auto& xs, const auto& ps) {
                                                 return Walker::warm_start_guard(phase, xs, ps);
                                               });
      return true;
    } else {
      (void)phase, (void)x, (void)p, (void)value, (void)dgdx;
      return false;
    }
  }

  /// Forwards Walker::warm_start_reset(phase, x, p) if the walker defines one.
  bool warm_start_reset(int phase, const double* x, const double* p, double* xplus) const override {
    if constexpr (HasWarmStartReset<Walker>::value) {
      Eigen::Map<State<double>> out(xplus);
      out = Walker::warm_start_reset(phase, AsState(x), AsParams(p));
      return true;
    } else {
      (void)phase, (void)x, (void)p, (void)xplus;
      return false;
    }
  }

 private:
  static State<double> AsState(const double* x) { return Eigen::Map<const State<double>>(x); }
  static Params<double> AsParams(const double* p) { return Eigen::Map<const Params<double>>(p); }

  ModelInfo info_;
};

}  // namespace gaitcycle
