// The DOP853 dense-output stepper (src/dop853_stepper.hpp): its coefficients are consistent,
// it has order 8 and its interpolant order 7, it controls the error on Hairer's Arenstorf
// orbit with far fewer steps than odeint's Dormand-Prince 5 and agrees with it, its
// dense-output stages are lazy, it allocates nothing after initialize, and it throws on a
// finite-time blow-up instead of looping. Right-hand-side evaluations are counted and
// recorded as test properties.

#include <gtest/gtest.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "../src/dop853_stepper.hpp"

namespace gaitcycle::detail {
namespace {

using Vec = std::vector<double>;
namespace odeint = boost::numeric::odeint;

// ---- problems with closed forms ------------------------------------------------------

// Wraps a right-hand side and counts its evaluations.
template <class F>
struct Counted {
  F f;
  long calls = 0;
  template <class S>
  void operator()(const S& x, S& dxdt, double t) {
    ++calls;
    f(x, dxdt, t);
  }
};
template <class F>
Counted<F> counted(F f) {
  return Counted<F>{f};
}

// x' = [x2, -x1], x(0) = [1, 0]: x = [cos t, -sin t].
struct Oscillator {
  template <class S>
  void operator()(const S& x, S& dxdt, double) const {
    dxdt[0] = x[1];
    dxdt[1] = -x[0];
  }
  static Vec exact(double t) { return {std::cos(t), -std::sin(t)}; }
};

// y' = -2 t y, y(0) = 1: y = exp(-t^2) (non-autonomous: exercises the nodes c_i).
struct Gaussian {
  template <class S>
  void operator()(const S& x, S& dxdt, double t) const {
    dxdt[0] = -2.0 * t * x[0];
  }
  static Vec exact(double t) { return {std::exp(-t * t)}; }
};

// y' = y (1 - y), y(0) = 1/2: y = 1 / (1 + exp(-t)) (nonlinear in y: exercises the order
// conditions that linear problems do not see; its nearest singularities are pi away from
// the real axis, so steps of 0.5 to 1 are already in the asymptotic range).
struct Logistic {
  template <class S>
  void operator()(const S& x, S& dxdt, double) const {
    dxdt[0] = x[0] * (1.0 - x[0]);
  }
  static Vec exact(double t) { return {1.0 / (1.0 + std::exp(-t))}; }
};

// y' = -y^2, y(0) = 1: y = 1 / (1 + t).
struct Riccati {
  template <class S>
  void operator()(const S& x, S& dxdt, double) const {
    dxdt[0] = -x[0] * x[0];
  }
  static Vec exact(double t) { return {1.0 / (1.0 + t)}; }
};

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

double max_abs_diff(const Vec& a, const Vec& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// A stepper that takes fixed steps h: tolerances so loose that every step is accepted
// (the error estimate is many orders below 1) and max_dt = h caps the 6x growth at h.
Dop853DenseOutput<Vec> fixed_stepper(double h) { return Dop853DenseOutput<Vec>(1e6, 1e6, h); }

// Global error at t_end after `steps` fixed steps from the exact initial value.
template <class P>
double fixed_step_global_error(double t0, double t_end, int steps) {
  const double h = (t_end - t0) / steps;
  auto stepper = fixed_stepper(h);
  P problem;
  stepper.initialize(P::exact(t0), t0, h);
  for (int i = 0; i < steps; ++i) stepper.do_step(std::ref(problem));
  EXPECT_EQ(stepper.rejected_steps(), 0);
  EXPECT_NEAR(stepper.current_time(), t_end, 1e-12);  // rounding of steps * h only
  return max_abs_diff(stepper.current_state(), P::exact(stepper.current_time()));
}

// Error of the interpolant at t0 + theta h after one step of size h from the exact x(t0).
template <class P>
double one_step_dense_error(double t0, double h, double theta) {
  auto stepper = fixed_stepper(h);
  P problem;
  stepper.initialize(P::exact(t0), t0, h);
  stepper.do_step(std::ref(problem));
  Vec x(P::exact(t0).size());
  const double t = t0 + theta * h;
  stepper.calc_state(t, x);
  return max_abs_diff(x, P::exact(t));
}

// ---- coefficients ----------------------------------------------------------------------

TEST(Dop853, CoefficientsAreConsistent) {
  using namespace dop853_coefficients;
  // Each row of A sums to its node (c12 = c13 = 1: stages 12 and 13 sit at t + h).
  // Tolerance: up to 12 terms of magnitude <= 44 rounded to double, ~1e-14.
  const double tol = 1e-13;
  EXPECT_NEAR(a21, c2, tol);
  EXPECT_NEAR(a31 + a32, c3, tol);
  EXPECT_NEAR(a41 + a43, c4, tol);
  EXPECT_NEAR(a51 + a53 + a54, c5, tol);
  EXPECT_NEAR(a61 + a64 + a65, c6, tol);
  EXPECT_NEAR(a71 + a74 + a75 + a76, c7, tol);
  EXPECT_NEAR(a81 + a84 + a85 + a86 + a87, c8, tol);
  EXPECT_NEAR(a91 + a94 + a95 + a96 + a97 + a98, c9, tol);
  EXPECT_NEAR(a101 + a104 + a105 + a106 + a107 + a108 + a109, c10, tol);
  EXPECT_NEAR(a111 + a114 + a115 + a116 + a117 + a118 + a119 + a1110, c11, tol);
  EXPECT_NEAR(a121 + a124 + a125 + a126 + a127 + a128 + a129 + a1210 + a1211, 1.0, tol);
  EXPECT_NEAR(a141 + a147 + a148 + a149 + a1410 + a1411 + a1412 + a1413, c14, tol);
  EXPECT_NEAR(a151 + a156 + a157 + a158 + a1511 + a1512 + a1513 + a1514, c15, tol);
  EXPECT_NEAR(a161 + a166 + a167 + a168 + a169 + a1613 + a1614 + a1615, c16, tol);
  // The weights of the 8th-order solution and of the 3rd-order estimate sum to 1, and the
  // 5th-order error weights (a difference of two consistent methods) to 0.
  EXPECT_NEAR(b1 + b6 + b7 + b8 + b9 + b10 + b11 + b12, 1.0, tol);
  EXPECT_NEAR(bhh1 + bhh2 + bhh3, 1.0, tol);
  EXPECT_NEAR(er1 + er6 + er7 + er8 + er9 + er10 + er11 + er12, 0.0, tol);
  // b is row 13 of A in the extended tableau (FSAL): the 8th-order quadrature is exact
  // for t^k, k <= 7: sum b_j c_j^k = 1 / (k + 1). Tolerance: as above, times c^k <= 1.
  const double c[12] = {0, c2, c3, c4, c5, c6, c7, c8, c9, c10, c11, 1.0};
  const double b[12] = {b1, 0, 0, 0, 0, b6, b7, b8, b9, b10, b11, b12};
  for (int k = 0; k <= 7; ++k) {
    double s = 0.0;
    for (int j = 0; j < 12; ++j) s += b[j] * std::pow(c[j], k);
    EXPECT_NEAR(s, 1.0 / (k + 1), tol) << "k = " << k;
  }
}

// ---- order -----------------------------------------------------------------------------

template <class P>
double observed_order(double t0, double t_end, int steps) {
  const double e1 = fixed_step_global_error<P>(t0, t_end, steps);
  const double e2 = fixed_step_global_error<P>(t0, t_end, 2 * steps);
  // Both errors must sit well above rounding (~1e-15 per step) for the ratio to mean
  // anything; the step counts below were chosen so that they do.
  EXPECT_GT(e2, 1e-13) << "error too close to rounding: e(h) = " << e1;
  return std::log2(e1 / e2);
}

TEST(Dop853, GlobalErrorIsEighthOrder) {
  // Order in [7.5, 8.5]: an 8th-order method's error ratio for halved steps is 2^8 up to
  // the next term of the error expansion, a few percent at these step sizes.
  // (Steps of h and h/2: 1 and 0.5 over [0, 10]; 0.25 and 0.125 over [0, 2]; 1 and 0.5
  // over [-4, 4].)
  const double p_osc = observed_order<Oscillator>(0.0, 10.0, 10);
  const double p_gauss = observed_order<Gaussian>(0.0, 2.0, 8);
  const double p_log = observed_order<Logistic>(-4.0, 4.0, 8);
  RecordProperty("order_oscillator", std::to_string(p_osc));
  RecordProperty("order_gaussian", std::to_string(p_gauss));
  RecordProperty("order_logistic", std::to_string(p_log));
  for (double p : {p_osc, p_gauss, p_log}) {
    EXPECT_GE(p, 7.5);
    EXPECT_LE(p, 8.5);
  }
}

// ---- dense output ----------------------------------------------------------------------

template <class P>
double dense_order(double t0, double h, double theta) {
  const double e1 = one_step_dense_error<P>(t0, h, theta);
  const double e2 = one_step_dense_error<P>(t0, h / 2, theta);
  EXPECT_GT(e2, 1e-14) << "interpolation error too close to rounding";
  // A p*-th order interpolant has local error O(h^(p*+1)).
  return std::log2(e1 / e2) - 1.0;
}

TEST(Dop853, DenseOutputIsSeventhOrderAtMidStep) {
  // Order >= 6.5: 7 up to higher-order terms of the interpolation error.
  // One step of h and of h/2 from the exact state: h = 1.6, 0.4 and 0.8 (the logistic's
  // t0 = 1 avoids t = 0, where its odd symmetry cancels the leading error term).
  const double p_osc = dense_order<Oscillator>(0.3, 1.6, 0.5);
  const double p_gauss = dense_order<Gaussian>(0.2, 0.4, 0.5);
  const double p_log = dense_order<Logistic>(1.0, 0.8, 0.5);
  RecordProperty("dense_order_oscillator", std::to_string(p_osc));
  RecordProperty("dense_order_gaussian", std::to_string(p_gauss));
  RecordProperty("dense_order_logistic", std::to_string(p_log));
  for (double p : {p_osc, p_gauss, p_log}) EXPECT_GE(p, 6.5);
  // Not only at mid-step: the interpolant is 7th order across the step.
  for (double theta : {0.1, 0.3, 0.7, 0.9})
    EXPECT_GE(dense_order<Oscillator>(0.3, 1.6, theta), 6.5) << "theta = " << theta;
}

TEST(Dop853, DenseOutputReproducesBothEndsExactlyAndIsLazy) {
  auto sys = counted(Riccati{});
  Dop853DenseOutput<Vec> stepper(1e-10, 1e-10);
  stepper.initialize(Riccati::exact(0.0), 0.0, 1e-2);
  Vec x(1);
  stepper.calc_state(0.0, x);  // before any step: the initial state
  EXPECT_EQ(x, Riccati::exact(0.0));
  for (int i = 0; i < 3; ++i) stepper.do_step(std::ref(sys));
  const long after_steps = sys.calls;
  EXPECT_EQ(after_steps, 1 + 12 * 3 + stepper.rejected_steps() * 11)
      << "1 initial f, 11 stages + 1 FSAL per accepted step, 11 per rejected one";

  stepper.calc_state(stepper.previous_time(), x);
  EXPECT_EQ(x, stepper.previous_state());  // exact: no rounding allowed
  stepper.calc_state(stepper.current_time(), x);
  EXPECT_EQ(x, stepper.current_state());
  EXPECT_EQ(sys.calls, after_steps) << "the ends need no extra stages";

  const double t_mid = 0.5 * (stepper.previous_time() + stepper.current_time());
  stepper.calc_state(t_mid, x);
  EXPECT_EQ(sys.calls, after_steps + 3) << "the first interior point costs 3 stages";
  // At 1e-10 the step's interpolant is accurate to about the tolerance; 1e-9 allows the
  // global error of three steps plus the interpolation error.
  EXPECT_NEAR(x[0], Riccati::exact(t_mid)[0], 1e-9);
  const Vec first = x;
  stepper.calc_state(t_mid, x);
  stepper.calc_state(stepper.previous_time() + 0.1 * stepper.current_time_step(), x);
  EXPECT_EQ(sys.calls, after_steps + 3) << "later points of the same step are free";
  stepper.calc_state(t_mid, x);
  EXPECT_EQ(x, first);  // the cache is reused, bit for bit

  stepper.do_step(std::ref(sys));  // the next step: the cache is invalidated
  const long after_next = sys.calls;
  stepper.calc_state(0.5 * (stepper.previous_time() + stepper.current_time()), x);
  EXPECT_EQ(sys.calls, after_next + 3);
  RecordProperty("rhs_evaluations_4_steps_2_dense", std::to_string(sys.calls));
}

// ---- error control: Arenstorf orbit ------------------------------------------------------

// Hairer, Norsett and Wanner, Section II.0: the restricted three-body problem with a
// periodic orbit; mu, y0 and the period as in the book (and its many copies).
struct Arenstorf {
  static constexpr double mu = 0.012277471;
  static constexpr double period = 17.0652165601579625588917206249;
  template <class S>
  void operator()(const S& y, S& dy, double) const {
    const double mu1 = 1.0 - mu;
    const double d1 = std::pow((y[0] + mu) * (y[0] + mu) + y[1] * y[1], 1.5);
    const double d2 = std::pow((y[0] - mu1) * (y[0] - mu1) + y[1] * y[1], 1.5);
    dy[0] = y[2];
    dy[1] = y[3];
    dy[2] = y[0] + 2.0 * y[3] - mu1 * (y[0] + mu) / d1 - mu * (y[0] - mu1) / d2;
    dy[3] = y[1] - 2.0 * y[2] - mu1 * y[1] / d1 - mu * y[1] / d2;
  }
  static std::array<double, 4> y0() { return {0.994, 0.0, 0.0, -2.00158510637908252240537862224}; }
};
using A4 = std::array<double, 4>;

double max_abs_diff4(const A4& a, const A4& b) {
  double m = 0.0;
  for (int i = 0; i < 4; ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// Integrates one period with a dense-output stepper (ours or odeint's), returns the state
// at T from the dense output and fills samples at the given times.
struct OrbitRun {
  A4 end{};
  long steps = 0;
  long evaluations = 0;
  std::vector<A4> samples;
};

template <class Dense>
OrbitRun run_orbit(Dense& dense, const std::vector<double>& sample_times) {
  auto sys = counted(Arenstorf{});
  OrbitRun run;
  dense.initialize(Arenstorf::y0(), 0.0, 1e-3);
  std::size_t next = 0;
  while (dense.current_time() < Arenstorf::period) {
    dense.do_step(std::ref(sys));
    ++run.steps;
    while (next < sample_times.size() && sample_times[next] <= dense.current_time()) {
      A4 x;
      dense.calc_state(sample_times[next++], x);
      run.samples.push_back(x);
    }
  }
  dense.calc_state(Arenstorf::period, run.end);
  run.evaluations = sys.calls;
  return run;
}

TEST(Dop853, ArenstorfOrbitClosesWithFewStepsAndAgreesWithOdeintDopri5) {
  std::vector<double> times;
  for (int i = 1; i < 200; ++i) times.push_back(Arenstorf::period * i / 200.0);

  Dop853DenseOutput<A4> ours(1e-10, 1e-10);
  const OrbitRun r8 = run_orbit(ours, times);
  auto theirs = odeint::make_dense_output(1e-10, 1e-10, odeint::runge_kutta_dopri5<A4>());
  const OrbitRun r5 = run_orbit(theirs, times);

  const double err8 = max_abs_diff4(r8.end, Arenstorf::y0());
  const double err5 = max_abs_diff4(r5.end, Arenstorf::y0());
  double max_diff = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i)
    max_diff = std::max(max_diff, max_abs_diff4(r8.samples[i], r5.samples[i]));
  RecordProperty("dop853_steps", std::to_string(r8.steps));
  RecordProperty("dop853_rejected", std::to_string(ours.rejected_steps()));
  RecordProperty("dop853_evaluations", std::to_string(r8.evaluations));
  RecordProperty("dop853_end_error", sci(err8));
  RecordProperty("dopri5_steps", std::to_string(r5.steps));
  RecordProperty("dopri5_evaluations", std::to_string(r5.evaluations));
  RecordProperty("dopri5_end_error", sci(err5));
  RecordProperty("max_dense_difference", sci(max_diff));

  // End-point error: measured 8.6e-7 at 1e-10 (dopri5: 2e-6). The orbit starts 0.006 from
  // the moon and passes it again, and a local error of 1e-10 grows by ~1e4 over a period,
  // so "below 1e-7" holds only from rtol = atol = 1e-11 on (checked below); at 1e-10 the
  // bound is 1e-6, and DOP853 must be the more accurate of the two.
  EXPECT_LT(err8, 1e-6);
  EXPECT_LT(err8, err5);
  // Hairer's published step count for this run could not be found, so the comparison is
  // with odeint's Dormand-Prince 5 at the same tolerances: an 8th-order pair needs far
  // fewer steps (less than a third) and fewer evaluations (less than 60 %, counting the
  // 3 lazy dense-output stages of every step that held a sample).
  EXPECT_LT(3 * r8.steps, r5.steps);
  EXPECT_LT(r8.evaluations, 0.6 * r5.evaluations);
  // The two dense outputs agree at 199 times inside the period to the accuracy of each:
  // 1e-6, the size of their end-point errors (measured: 5e-8; the samples stop before the
  // final pass by the moon, where most of the end-point error is made).
  EXPECT_LT(max_diff, 1e-6);

  Dop853DenseOutput<A4> tighter(1e-11, 1e-11);
  const OrbitRun r8_11 = run_orbit(tighter, {});
  const double err8_11 = max_abs_diff4(r8_11.end, Arenstorf::y0());
  RecordProperty("dop853_1e-11_steps", std::to_string(r8_11.steps));
  RecordProperty("dop853_1e-11_end_error", sci(err8_11));
  EXPECT_LT(err8_11, 1e-7);
}

// ---- storage -----------------------------------------------------------------------------

// A std::allocator that counts allocations, to show do_step and calc_state allocate nothing.
long g_allocations = 0;
template <class T>
struct CountingAllocator {
  using value_type = T;
  CountingAllocator() = default;
  template <class U>
  CountingAllocator(const CountingAllocator<U>&) {}
  T* allocate(std::size_t n) {
    ++g_allocations;
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) { std::allocator<T>().deallocate(p, n); }
  template <class U>
  bool operator==(const CountingAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const CountingAllocator<U>&) const { return false; }
};

TEST(Dop853, DynamicStateMatchesFixedSizeStateAndAllocatesNothingAfterInitialize) {
  using CVec = std::vector<double, CountingAllocator<double>>;
  Dop853DenseOutput<CVec> dynamic(1e-10, 1e-10);
  Dop853DenseOutput<A4> fixed(1e-10, 1e-10);
  Arenstorf sys;
  const A4 y0 = Arenstorf::y0();
  const CVec y0v(y0.begin(), y0.end());
  dynamic.initialize(y0v, 0.0, 1e-3);
  fixed.initialize(y0, 0.0, 1e-3);
  CVec xv(4);
  A4 xa;
  const long before = g_allocations;
  for (int i = 0; i < 100; ++i) {
    dynamic.do_step(std::ref(sys));
    fixed.do_step(std::ref(sys));
    const double t = 0.5 * (fixed.previous_time() + fixed.current_time());
    dynamic.calc_state(t, xv);
    fixed.calc_state(t, xa);
    // Same arithmetic in the same order: bit-identical.
    ASSERT_EQ(dynamic.current_time(), fixed.current_time());
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(dynamic.current_state()[j], fixed.current_state()[j]);
      ASSERT_EQ(xv[j], xa[j]);
    }
  }
  EXPECT_EQ(g_allocations, before);
}

// ---- gaitcycle's additions ---------------------------------------------------------------

// The Arenstorf orbit with four more components carried along, e' = 30 e + x (fast growth,
// which would dominate any norm that saw them).
struct ArenstorfCarrying {
  template <class S>
  void operator()(const S& y, S& dy, double t) const {
    Arenstorf{}(y, dy, t);
    for (int i = 4; i < 8; ++i) dy[i] = 30.0 * y[i] + y[i - 4];
  }
};
using A8 = std::array<double, 8>;

TEST(Dop853, ErrorOnTheLeadingComponentsIgnoresTheOthers) {
  // With set_error_components(4) the steps are those of the orbit alone, bit for bit,
  // whatever rides along (as the variational equations in phase_integrator.cpp do).
  for (const bool max_norm : {false, true}) {
    Dop853DenseOutput<A4> alone(1e-9, 1e-9);
    Dop853DenseOutput<A8> carrying(1e-9, 1e-9);
    alone.set_max_norm(max_norm);
    carrying.set_max_norm(max_norm);
    carrying.set_error_components(4);
    const A4 y0 = Arenstorf::y0();
    A8 z0{};
    for (int i = 0; i < 4; ++i) z0[i] = y0[i], z0[4 + i] = 1.0;
    alone.initialize(y0, 0.0, 1e-3);
    carrying.initialize(z0, 0.0, 1e-3);
    Arenstorf sys;
    ArenstorfCarrying sys8;
    while (alone.current_time() < Arenstorf::period) {
      alone.do_step(std::ref(sys));
      carrying.do_step(std::ref(sys8));
      ASSERT_EQ(alone.current_time(), carrying.current_time());
      for (int i = 0; i < 4; ++i) ASSERT_EQ(alone.current_state()[i], carrying.current_state()[i]);
      A4 a;
      A8 c;
      const double t = 0.3 * alone.previous_time() + 0.7 * alone.current_time();
      alone.calc_state(t, a);
      carrying.calc_state(t, c, 4);  // the leading components only
      for (int i = 0; i < 4; ++i) ASSERT_EQ(a[i], c[i]);
    }
    EXPECT_EQ(alone.rejected_steps(), carrying.rejected_steps());
  }
}

TEST(Dop853, MaxNormIsStricterThanTheRootMeanSquare) {
  // max_i |e_i| >= the RMS: more steps at the same tolerance, a smaller error after a period.
  OrbitRun rms, max;
  for (OrbitRun* run : {&rms, &max}) {
    Dop853DenseOutput<A4> dense(1e-9, 1e-9);
    dense.set_max_norm(run == &max);
    dense.initialize(Arenstorf::y0(), 0.0, 1e-3);
    Arenstorf sys;
    while (dense.current_time() < Arenstorf::period) {
      dense.do_step(std::ref(sys));
      ++run->steps;
    }
    dense.calc_state(Arenstorf::period, run->end);
  }
  EXPECT_GT(max.steps, rms.steps);
  EXPECT_LT(max_abs_diff4(max.end, Arenstorf::y0()), max_abs_diff4(rms.end, Arenstorf::y0()));
  RecordProperty("steps_rms", static_cast<int>(rms.steps));
  RecordProperty("steps_max", static_cast<int>(max.steps));
}

TEST(Dop853, EndTimeIsLandedOnExactly) {
  // set_end_time: the step that would pass it ends on it, bit for bit, and matches the
  // dense output of a run without an end there (to the tolerance).
  Dop853DenseOutput<A4> ended(1e-10, 1e-10), free_run(1e-10, 1e-10);
  const double t_end = 0.37 * Arenstorf::period;
  ended.set_end_time(t_end);
  ended.initialize(Arenstorf::y0(), 0.0, 1e-3);
  free_run.initialize(Arenstorf::y0(), 0.0, 1e-3);
  Arenstorf sys;
  while (ended.current_time() < t_end) ended.do_step(std::ref(sys));
  EXPECT_EQ(ended.current_time(), t_end);
  while (free_run.current_time() < t_end) free_run.do_step(std::ref(sys));
  A4 interpolated;
  free_run.calc_state(t_end, interpolated);
  EXPECT_LT(max_abs_diff4(ended.current_state(), interpolated), 1e-7);
}

TEST(Dop853, DerivativesAtTheStepEndsAreTheSystemsThere) {
  // current_derivative / previous_derivative: f at the step's ends (FSAL), bit for bit.
  Dop853DenseOutput<A4> dense(1e-10, 1e-10);
  Arenstorf sys;
  dense.initialize(Arenstorf::y0(), 0.0, 1e-3);
  EXPECT_THROW(dense.current_derivative(), std::logic_error);
  for (int i = 0; i < 20; ++i) {
    dense.do_step(std::ref(sys));
    A4 f_new, f_old;
    sys(dense.current_state(), f_new, dense.current_time());
    sys(dense.previous_state(), f_old, dense.previous_time());
    for (int j = 0; j < 4; ++j) {
      ASSERT_EQ(dense.current_derivative()[j], f_new[j]);
      ASSERT_EQ(dense.previous_derivative()[j], f_old[j]);
    }
  }
}

// ---- failure -----------------------------------------------------------------------------

TEST(Dop853, FiniteTimeBlowUpThrowsInsteadOfLooping) {
  // y' = y^2, y(0) = 1: y = 1 / (1 - t) blows up at t = 1, before the requested t = 2.
  auto sys = counted([](const Vec& y, Vec& dy, double) { dy[0] = y[0] * y[0]; });
  Dop853DenseOutput<Vec> stepper(1e-10, 1e-10);
  stepper.initialize(Vec{1.0}, 0.0, 1e-3);
  std::string message;
  try {
    while (stepper.current_time() < 2.0) stepper.do_step(std::ref(sys));
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  RecordProperty("blowup_message", message);
  RecordProperty("blowup_evaluations", std::to_string(sys.calls));
  ASSERT_FALSE(message.empty()) << "reached t = " << stepper.current_time();
  EXPECT_NE(message.find("t = "), std::string::npos) << message;
  EXPECT_NE(message.find("step "), std::string::npos) << message;
  // It stopped at the singularity, not before: the numerical solution's blow-up time
  // differs from the exact t = 1 by the accumulated error, ~tolerance, far below 1e-6.
  EXPECT_NEAR(stepper.current_time(), 1.0, 1e-6);
}

TEST(Dop853, NonFiniteRightHandSideThrowsAfterRejections) {
  auto sys = counted([](const Vec&, Vec& dy, double) {
    dy[0] = std::numeric_limits<double>::quiet_NaN();
  });
  Dop853DenseOutput<Vec> stepper(1e-10, 1e-10);
  stepper.initialize(Vec{1.0}, 1.0, 1e-3);
  EXPECT_THROW(stepper.do_step(std::ref(sys)), std::runtime_error);
  // Each rejection shrinks h by 1 / 0.333: from 1e-3 to 16 eps takes ~24, the cap is 60.
  EXPECT_LE(sys.calls, 1 + 11 * (Dop853DenseOutput<Vec>::kMaxConsecutiveRejections + 1));
}

TEST(Dop853, AfterAFailedStepTheLastAcceptedStepStaysUsable) {
  // y' = -y for t < 0.5, NaN from there on: steps up to t = 0.5 succeed, then do_step throws.
  auto sys = [](const Vec& y, Vec& dy, double t) {
    dy[0] = t < 0.5 ? -y[0] : std::numeric_limits<double>::quiet_NaN();
  };
  Dop853DenseOutput<Vec> stepper(1e-10, 1e-10);
  Vec x(1);
  stepper.initialize(Vec{1.0}, 0.0, 1e-2);
  EXPECT_THROW(stepper.calc_state(0.001, x), std::logic_error);  // no step yet
  Vec before;
  double t_before = 0.0, t_old_before = 0.0;
  try {
    while (true) {
      before = stepper.current_state();
      t_before = stepper.current_time();
      t_old_before = stepper.previous_time();
      stepper.do_step(std::ref(sys));
    }
  } catch (const std::runtime_error&) {
  }
  EXPECT_LT(t_before, 0.5);
  EXPECT_EQ(stepper.current_time(), t_before);  // the failed step changed nothing visible
  EXPECT_EQ(stepper.previous_time(), t_old_before);
  EXPECT_EQ(stepper.current_state(), before);
  stepper.calc_state(t_before, x);
  EXPECT_EQ(x, before);
  // The interior of the last accepted step needs its stages, which the failed attempt
  // overwrote: an error, not a silently wrong state.
  EXPECT_THROW(stepper.calc_state(0.5 * (t_old_before + t_before), x), std::logic_error);
}

}  // namespace
}  // namespace gaitcycle::detail
