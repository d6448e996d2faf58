#pragma once
/// @file
/// PhasedAutoDiffModel<Walker>: a HybridModel whose phases have their own state sizes
/// (e.g. a kneed walker: 6 coordinates while the knee is free, 4 once it is locked), made
/// from a walker written once, templated on the scalar type. Every Jacobian (of the entry
/// map, the flows, guards and the rectangular resets) comes from Eigen's forward-mode
/// AutoDiff, as in AutoDiffModel (the one-size case).
///
/// A Walker is a class with
/// @code
///   static constexpr int kSectionDim, kParamDim;   // n (section), m
///   using Phases = std::tuple<Phase0, Phase1, ...>; // in the order of a step
///   static ModelInfo info();                        // phase_names, phase_state_names set
/// @endcode
/// and optionally
/// @code
///   template <class T> static Vector<T, Phase0::kDim> enter(const Vector<T, kSectionDim>&, const Params<T>&);
///   static bool complete_section_state(Vector<double, kSectionDim>&, const Params<double>&);
///   static constexpr int kSearchDimension;  // with
///   static bool search_point(const double* u, const Params<double>&, Vector<double, kSectionDim>&);
///   static std::string parameter_conflict(const Params<double>&);
/// @endcode
/// (enter is required when Phase0::kDim differs from kSectionDim; without it phase 0
/// starts from the section state itself). Each phase is a class with
/// @code
///   static constexpr int kDim, kNextDim;  // its state size; the next phase's (the section's after the last)
///   template <class T> static Vector<T, kDim> flow(const Vector<T, kDim>&, const Params<T>&);
///   template <class T> static T guard(const Vector<T, kDim>&, const Params<T>&);
///   template <class T> static Vector<T, kNextDim> reset(const Vector<T, kDim>&, const Params<T>&);
///   static GuardDirection guard_direction();
///   static bool event_admissible(const Vector<double, kDim>&, const Params<double>&);
///   static FallKind check_fall(const Vector<double, kDim>&, const Params<double>&);
/// @endcode
/// and optionally `center_of_mass<T>` + `body` (BodyState, as in AutoDiffModel) and
/// `frame_shift`, each taking (const Vector<double or T, kDim>&, const Params<...>&).
/// `Vector<T, N>` is `Eigen::Matrix<T, N, 1>` and `Params<T>` is `Vector<T, kParamDim>`.
/// problems/walkers/kneed_walker.hpp is a complete example.

#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>
#include <utility>

#include "gaitcycle/autodiff_jacobian.hpp"
#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"

namespace gaitcycle {

namespace phased_detail {

/// A fixed-size column vector.
template <class T, int N>
using Vec = Eigen::Matrix<T, N, 1>;

template <class W, class = void>
struct HasEnter : std::false_type {};
template <class W>
struct HasEnter<W, std::void_t<decltype(W::template enter<double>(
                       std::declval<const Vec<double, W::kSectionDim>&>(),
                       std::declval<const Vec<double, W::kParamDim>&>()))>> : std::true_type {};

template <class W, class = void>
struct HasCompleteSection : std::false_type {};
template <class W>
struct HasCompleteSection<W, std::void_t<decltype(W::complete_section_state(
                                 std::declval<Vec<double, W::kSectionDim>&>(),
                                 std::declval<const Vec<double, W::kParamDim>&>()))>>
    : std::true_type {};

template <class W, class = void>
struct HasSearchMap : std::false_type {};
template <class W>
struct HasSearchMap<W, std::void_t<decltype(W::kSearchDimension),
                                   decltype(W::search_point(
                                       std::declval<const double*>(),
                                       std::declval<const Vec<double, W::kParamDim>&>(),
                                       std::declval<Vec<double, W::kSectionDim>&>()))>>
    : std::true_type {};

template <class Ph, int M, class = void>
struct HasBody : std::false_type {};
template <class Ph, int M>
struct HasBody<Ph, M,
               std::void_t<decltype(Ph::template center_of_mass<double>(
                               std::declval<const Vec<double, Ph::kDim>&>(),
                               std::declval<const Vec<double, M>&>())),
                           decltype(Ph::body(std::declval<const Vec<double, Ph::kDim>&>(),
                                             std::declval<const Vec<double, M>&>(),
                                             std::declval<BodyState&>()))>> : std::true_type {};

template <class Ph, int M, class = void>
struct HasFrameShift : std::false_type {};
template <class Ph, int M>
struct HasFrameShift<Ph, M,
                     std::void_t<decltype(Ph::frame_shift(std::declval<const Vec<double, Ph::kDim>&>(),
                                                          std::declval<const Vec<double, M>&>()))>>
    : std::true_type {};

/// Whether each phase's reset lands in the next phase's size and the last one's on the
/// section.
template <class Phases, int SectionDim, std::size_t... I>
constexpr bool chained(std::index_sequence<I...>) {
  constexpr std::size_t K = sizeof...(I);
  return ((std::tuple_element_t<I, Phases>::kNextDim ==
           (I + 1 < K ? std::tuple_element_t<(I + 1) % K, Phases>::kDim : SectionDim)) &&
          ...);
}

}  // namespace phased_detail

/// A HybridModel made from a Walker whose phases have their own state sizes (see the
/// file's description). Immutable once made; every Jacobian is forward-mode AutoDiff.
template <class Walker>
class PhasedAutoDiffModel final : public HybridModel {
 public:
  /// The phase classes, in the order of a step.
  using Phases = typename Walker::Phases;
  static constexpr int N = Walker::kSectionDim;  ///< section dimension n
  static constexpr int M = Walker::kParamDim;    ///< parameter count m
  static constexpr int K = static_cast<int>(std::tuple_size_v<Phases>);  ///< phases per step
  /// Parameter vector (size m) of scalar T.
  template <class T>
  using Params = Eigen::Matrix<T, M, 1>;

  static_assert(K >= 1, "a walker has at least one phase");
  static_assert(phased_detail::chained<Phases, N>(std::make_index_sequence<K>{}),
                "each phase's kNextDim must be the next phase's kDim (the last: kSectionDim)");
  static_assert(std::tuple_element_t<0, Phases>::kDim == N ||
                    phased_detail::HasEnter<Walker>::value,
                "phase 0 has its own size: the walker needs enter<T>(section state, p)");

  /// Checks Walker::info() against the compile-time sizes (state names of the section
  /// and of each phase, parameters, phase names). Throws InvalidInput naming the model and
  /// the sizes: a mismatch would index out of bounds later.
  PhasedAutoDiffModel() : info_(Walker::info()) {
    check_walker_info(info_, N, M);
    check_info_size(info_, "phase_names", info_.phase_names.size(), K);
    check_info_size(info_, "phase_state_names", info_.phase_state_names.size(), K);
    for (int k = 0; k < K; ++k)
      check_info_size(info_, "phase_state_names[" + std::to_string(k) + "]",
                      info_.phase_state_names[k].size(),
                      on_phase(k, [](auto ph) { return std::size_t(decltype(ph)::type::kDim); }));
  }

  /// Walker::info(), made once at construction.
  const ModelInfo& info() const override { return info_; }

  void flow(int phase, const double* x, const double* p, double* dx, double* dfdx,
            double* dfdp) const override {
    on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      autodiff::vector_jacobian<Ph::kDim, M>(
          x, p, dx, dfdx, dfdp, [](const auto& xs, const auto& ps) { return Ph::flow(xs, ps); });
      return 0;
    });
  }

  double guard(int phase, const double* x, const double* p, double* dgdx,
               double* dgdp) const override {
    return on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      return autodiff::scalar_jacobian<Ph::kDim, M>(
          x, p, dgdx, dgdp, [](const auto& xs, const auto& ps) { return Ph::guard(xs, ps); });
    });
  }

  /// The phase's guard_direction().
  GuardDirection guard_direction(int phase) const override {
    return on_phase(phase, [](auto ph) { return decltype(ph)::type::guard_direction(); });
  }

  bool event_admissible(int phase, const double* x, const double* p) const override {
    return on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      return Ph::event_admissible(as_vector<Ph::kDim>(x), as_vector<M>(p));
    });
  }

  void reset(int phase, const double* x, const double* p, double* xplus, double* dRdx,
             double* dRdp) const override {
    on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      autodiff::vector_jacobian<Ph::kDim, M>(
          x, p, xplus, dRdx, dRdp, [](const auto& xs, const auto& ps) { return Ph::reset(xs, ps); });
      return 0;
    });
  }

  void enter(const double* x, const double* p, double* z, double* dzdx,
             double* dzdp) const override {
    if constexpr (phased_detail::HasEnter<Walker>::value) {
      autodiff::vector_jacobian<N, M>(x, p, z, dzdx, dzdp, [](const auto& xs, const auto& ps) {
        return Walker::enter(xs, ps);
      });
    } else {
      HybridModel::enter(x, p, z, dzdx, dzdp);
    }
  }

  FallKind check_fall(int phase, const double* x, const double* p) const override {
    return on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      return Ph::check_fall(as_vector<Ph::kDim>(x), as_vector<M>(p));
    });
  }

  bool complete_section_state(double* x, const double* p) const override {
    if constexpr (phased_detail::HasCompleteSection<Walker>::value) {
      Eigen::Matrix<double, N, 1> xs = as_vector<N>(x);
      if (!Walker::complete_section_state(xs, as_vector<M>(p))) return false;
      Eigen::Map<Eigen::Matrix<double, N, 1>> out(x);
      out = xs;
    } else {
      (void)x, (void)p;
    }
    return true;
  }

  /// Walker::parameter_conflict(p) if the walker defines one, else empty.
  std::string parameter_conflict(const double* p) const override {
    if constexpr (HasParameterConflict<Walker>::value)
      return Walker::parameter_conflict(as_vector<M>(p));
    (void)p;
    return {};
  }

  bool body_state(int phase, const double* x, const double* p, BodyState& out) const override {
    return on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      if constexpr (phased_detail::HasBody<Ph, M>::value) {
        constexpr int D = Ph::kDim;
        const auto xs = as_vector<D>(x);
        const auto ps = as_vector<M>(p);
        Ph::body(xs, ps, out);
        // The centre of mass's acceleration: its velocity differentiated along the flow.
        const Eigen::Matrix<double, D, 1> f = Ph::flow(xs, ps);
        using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
        Eigen::Matrix<AD, D, 1> xa;
        Eigen::Matrix<AD, M, 1> pa;
        autodiff::seed_direction<D, M>(x, p, f.data(), xa, pa);
        const CenterOfMass<AD> com = Ph::center_of_mass(xa, pa);
        for (int i = 0; i < 2; ++i) {
          out.com[i] = com.position[i].value();
          out.com_velocity[i] = com.velocity[i].value();
          out.com_acceleration[i] = com.velocity[i].derivatives()[0];
        }
        return true;
      } else {
        return false;
      }
    });
  }

  bool frame_shift(int phase, const double* x, const double* p, double* shift) const override {
    return on_phase(phase, [&](auto ph) {
      using Ph = typename decltype(ph)::type;
      if constexpr (phased_detail::HasFrameShift<Ph, M>::value) {
        const Eigen::Vector2d s = Ph::frame_shift(as_vector<Ph::kDim>(x), as_vector<M>(p));
        shift[0] = s[0];
        shift[1] = s[1];
        return true;
      } else {
        return false;
      }
    });
  }

  int search_dimension() const override {
    if constexpr (phased_detail::HasSearchMap<Walker>::value) return Walker::kSearchDimension;
    return 0;
  }

  bool search_point(const double* u, const double* p, double* x) const override {
    if constexpr (phased_detail::HasSearchMap<Walker>::value) {
      Eigen::Matrix<double, N, 1> xs;
      if (!Walker::search_point(u, as_vector<M>(p), xs)) return false;
      Eigen::Map<Eigen::Matrix<double, N, 1>> out(x);
      out = xs;
      return true;
    } else {
      (void)u, (void)p, (void)x;
      return false;
    }
  }

 private:
  // A tag carrying phase I's class.
  template <std::size_t I>
  struct PhaseTag {
    using type = std::tuple_element_t<I, Phases>;
  };

  // f(PhaseTag<phase>{}): the run-time phase index dispatched to its compile-time class.
  template <std::size_t I = 0, class F>
  static auto on_phase(int phase, F&& f) {
    if constexpr (I + 1 < std::size_t(K)) {
      if (phase != int(I)) return on_phase<I + 1>(phase, std::forward<F>(f));
    } else {
      if (phase != int(I)) throw std::out_of_range("phase " + std::to_string(phase) + " of " +
                                                   std::to_string(K));
    }
    return f(PhaseTag<I>{});
  }

  template <int D>
  static Eigen::Matrix<double, D, 1> as_vector(const double* v) {
    return Eigen::Map<const Eigen::Matrix<double, D, 1>>(v);
  }

  ModelInfo info_;
};

}  // namespace gaitcycle
