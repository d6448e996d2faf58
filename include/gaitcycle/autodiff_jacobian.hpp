#pragma once
/// @file
/// Forward-mode AutoDiff Jacobians of a function written once, templated on the scalar:
/// the building block of AutoDiffModel and PhasedAutoDiffModel. A function of the state
/// x (Nin values) and parameters p (M values) is evaluated on Eigen AutoDiff scalars seeded
/// with Nin derivative directions (or Nin + M when d/dp is asked for), so that one
/// evaluation gives the value and every column of the Jacobian. Outputs are raw,
/// column-major arrays; a null pointer skips that output (ceres' convention).

#include <Eigen/Core>
#include <type_traits>
#include <unsupported/Eigen/AutoDiff>

namespace gaitcycle::autodiff {

/// A fixed-size column vector of scalar T.
template <class T, int N>
using Vector = Eigen::Matrix<T, N, 1>;

/// x and p as AutoDiff variables: x in directions 0..Nin-1 and, if D = Nin + M, p in the
/// next M (else p constant).
template <int Nin, int M, class AD>
void seed(const double* x, const double* p, Vector<AD, Nin>& xs, Vector<AD, M>& ps) {
  constexpr int D = AD::DerType::RowsAtCompileTime;
  using Der = Eigen::Matrix<double, D, 1>;
  for (int i = 0; i < Nin; ++i) xs[i] = AD(x[i], D, i);
  for (int j = 0; j < M; ++j) ps[j] = (D == Nin + M) ? AD(p[j], D, Nin + j) : AD(p[j], Der::Zero());
}

/// value[Nout] = fn(x, p), dx[Nout * Nin] = d fn / d x, dp[Nout * M] = d fn / d p (each
/// optional; the parameter directions are seeded only when dp is asked for).
template <int Nin, int M, class F>
void vector_jacobian(const double* x, const double* p, double* value, double* dx, double* dp,
                     const F& fn) {
  const auto evaluate = [&](auto directions) {
    constexpr int D = decltype(directions)::value;
    using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>;
    Vector<AD, Nin> xs;
    Vector<AD, M> ps;
    seed<Nin, M>(x, p, xs, ps);
    const auto out = fn(xs, ps);
    constexpr int Nout = decltype(out)::RowsAtCompileTime;
    for (int i = 0; i < Nout; ++i) {
      value[i] = out[i].value();
      if (dx)
        for (int l = 0; l < Nin; ++l) dx[i + Nout * l] = out[i].derivatives()[l];
      if constexpr (D == Nin + M) {
        if (dp)
          for (int j = 0; j < M; ++j) dp[i + Nout * j] = out[i].derivatives()[Nin + j];
      }
    }
  };
  if (dp)
    evaluate(std::integral_constant<int, Nin + M>{});
  else if (dx)
    evaluate(std::integral_constant<int, Nin>{});
  else {
    const auto out = fn(Eigen::Map<const Vector<double, Nin>>(x).eval(),
                        Eigen::Map<const Vector<double, M>>(p).eval());
    constexpr int Nout = decltype(out)::RowsAtCompileTime;
    Eigen::Map<Vector<double, Nout>> result(value);
    result = out;
  }
}

/// Returns fn(x, p) (a scalar); dx[Nin], dp[M] optional.
template <int Nin, int M, class F>
double scalar_jacobian(const double* x, const double* p, double* dx, double* dp, const F& fn) {
  if (!dx && !dp)
    return fn(Eigen::Map<const Vector<double, Nin>>(x).eval(),
              Eigen::Map<const Vector<double, M>>(p).eval());
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, Nin + M, 1>>;
  Vector<AD, Nin> xs;
  Vector<AD, M> ps;
  seed<Nin, M>(x, p, xs, ps);
  const AD g = fn(xs, ps);
  for (int i = 0; i < Nin && dx; ++i) dx[i] = g.derivatives()[i];
  for (int j = 0; j < M && dp; ++j) dp[j] = g.derivatives()[Nin + j];
  return g.value();
}

/// x and p as AutoDiff variables with one derivative direction: x along `direction`, p
/// constant. Evaluating g(x, p) on them gives g and its rate along the direction (e.g. the
/// centre of mass's velocity and, along the flow, its acceleration).
template <int Nin, int M>
void seed_direction(const double* x, const double* p, const double* direction,
                    Vector<Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>, Nin>& xs,
                    Vector<Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>, M>& ps) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  for (int i = 0; i < Nin; ++i) xs[i] = AD(x[i], Eigen::Matrix<double, 1, 1>(direction[i]));
  for (int j = 0; j < M; ++j) ps[j] = AD(p[j], Eigen::Matrix<double, 1, 1>::Zero());
}

}  // namespace gaitcycle::autodiff
