// Curved and flat feet proved by invariants, with kinematics written here independently of
// the model code: energy in every phase, angular momentum through every impact, the
// heel-strike geometry, and the limits r -> 0 and c, d -> 0 back to point feet.

#include <random>

#include "gaitcycle/newton.hpp"
#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

using V2 = Eigen::Vector2d;
V2 e(double a) { return V2(-std::sin(a), std::cos(a)); }
V2 e_d(double a) { return V2(-std::cos(a), -std::sin(a)); }
V2 s(double a) { return V2(std::cos(a), std::sin(a)); }  // along the sole, forward
double cross2(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

enum class Support { kArc, kHeel, kToe };

// Hip position (stance contact frame) and d/dtheta for each kind of support.
struct Hip {
  V2 H, dH;
};
Hip hip(Support k, double th, const Eigen::VectorXd& p) {
  switch (k) {
    case Support::kArc: {
      const double r = p[3];
      return {V2(-r * th, r) + (1 - r) * e(th), V2(-r, 0) + (1 - r) * e_d(th)};
    }
    case Support::kHeel: {  // heel at the origin, ankle c ahead of it along the sole
      const double c = p[3];
      return {c * s(th) + e(th), c * e(th) + e_d(th)};
    }
    case Support::kToe: {
      const double d = p[4];
      return {-d * s(th) + e(th), -d * e(th) + e_d(th)};
    }
  }
  return {};
}

struct Masses {
  V2 hip, st, sw, v_hip, v_st, v_sw;
};
Masses masses(Support k, const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  const double b = 1 - p[2], th = x[0], psi = x[0] - x[1], psi_d = x[2] - x[3];
  const Hip h = hip(k, th, p);
  Masses m;
  m.hip = h.H;
  m.st = h.H - b * e(th);
  m.sw = h.H - b * e(psi);
  m.v_hip = h.dH * x[2];
  m.v_st = m.v_hip - b * e_d(th) * x[2];
  m.v_sw = m.v_hip - b * e_d(psi) * psi_d;
  return m;
}

double energy(Support k, const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  const Masses m = masses(k, x, p);
  const V2 g(std::sin(p[0]), -std::cos(p[0]));
  auto part = [&](const V2& r, const V2& v) { return 0.5 * v.squaredNorm() - g.dot(r); };
  return part(m.hip, m.v_hip) + p[1] * (part(m.st, m.v_st) + part(m.sw, m.v_sw));
}

double momentum_about(const Masses& m, const V2& c, double beta) {
  return cross2(m.hip - c, m.v_hip) + beta * (cross2(m.st - c, m.v_st) + cross2(m.sw - c, m.v_sw));
}

Eigen::VectorXd curved_p() { return vec({0.02, 0.6, 0.35, 0.2}); }
Eigen::VectorXd flat_p() { return vec({0.02, 0.6, 0.35, 0.12, 0.2}); }

TEST(FeetPhysics, EnergyIsConservedInEveryPhase) {
  IntegratorOptions tight;
  tight.abs_tol = tight.rel_tol = 1e-13;
  struct Case {
    const char* model;
    Eigen::VectorXd p, x0;
    std::vector<Support> supports;  // per phase
  };
  for (const Case& c : {Case{"curved", curved_p(), vec({0.25, 0.5, -0.6, -0.2}), {Support::kArc}},
                        Case{"flat", flat_p(), vec({0.25, 0.5, -0.6, -0.2}),
                             {Support::kHeel, Support::kToe}}}) {
    const auto model = builtin(c.model);
    std::vector<std::vector<Eigen::VectorXd>> by_phase(c.supports.size());
    const TrajectoryRecorder rec = [&](const TrajectorySample& t) {
      by_phase[t.phase].push_back(Eigen::Map<const Eigen::VectorXd>(t.x, 4));
    };
    simulate_step(*model, c.x0, c.p, tight, Sensitivity::kNone, &rec);
    for (std::size_t k = 0; k < c.supports.size(); ++k) {
      ASSERT_GT(by_phase[k].size(), 5u) << c.model << " phase " << k;
      const double E0 = energy(c.supports[k], by_phase[k].front(), c.p);
      for (const auto& x : by_phase[k])
        EXPECT_NEAR(energy(c.supports[k], x, c.p), E0, 1e-9 * std::abs(E0)) << c.model << " phase " << k;
    }
  }
}

TEST(FeetPhysics, CurvedHeelStrikeConservesAngularMomentum) {
  const auto model = builtin("curved");
  const Eigen::VectorXd p = curved_p();
  const double r = p[3], beta = p[1];
  for (double th : {-0.1, -0.2, -0.3}) {
    const Eigen::VectorXd xm = vec({th, 2 * th, -0.4, 0.3});
    Eigen::VectorXd xp(4);
    model->reset(0, xm.data(), p.data(), xp.data(), nullptr, nullptr);
    const Masses pre = masses(Support::kArc, xm, p), post = masses(Support::kArc, xp, p);
    // Landing point: the lowest point of the swing arc; afterwards the stance contact.
    const V2 c_pre = pre.hip - (1 - r) * e(xm[0] - xm[1]) - V2(0, r);
    EXPECT_NEAR(c_pre.y(), 0.0, 1e-15) << "phi = 2 theta puts the swing arc on the slope";
    const V2 c_post(-r * xp[0], 0);
    EXPECT_NEAR(momentum_about(pre, c_pre, beta), momentum_about(post, c_post, beta), 1e-13);
    EXPECT_NEAR(cross2(pre.st - pre.hip, pre.v_st), cross2(post.sw - post.hip, post.v_sw), 1e-13);
  }
}

TEST(FeetPhysics, FlatToeAndHeelStrikesConserveAngularMomentum) {
  const auto model = builtin("flat");
  const Eigen::VectorXd p = flat_p();
  const double beta = p[1], c = p[3], d = p[4];
  // Toe strike at theta = 0: the toe is c + d ahead of the heel; the swing leg is free.
  for (double ph : {0.1, 0.3}) {
    const Eigen::VectorXd xm = vec({0.0, ph, -0.4, 0.3});
    Eigen::VectorXd xp(4);
    model->reset(0, xm.data(), p.data(), xp.data(), nullptr, nullptr);
    EXPECT_EQ(xp[0], xm[0]);
    EXPECT_EQ(xp[1], xm[1]);
    const Masses pre = masses(Support::kHeel, xm, p), post = masses(Support::kToe, xp, p);
    EXPECT_NEAR(momentum_about(pre, V2(c + d, 0), beta), momentum_about(post, V2::Zero(), beta), 1e-13);
    EXPECT_NEAR(cross2(pre.sw - pre.hip, pre.v_sw), cross2(post.sw - post.hip, post.v_sw), 1e-13);
  }
  // Heel strike: the swing heel lands; the trailing leg (on its toe) is free afterwards.
  for (double th : {-0.1, -0.3}) {
    Eigen::VectorXd xm = vec({th, 2 * th, -0.4, 0.3});
    const Masses pre = masses(Support::kToe, xm, p);
    const double psi = xm[0] - xm[1];
    const V2 heel = pre.hip - e(psi) - c * s(psi);
    Eigen::VectorXd xp(4);
    model->reset(1, xm.data(), p.data(), xp.data(), nullptr, nullptr);
    const Masses post = masses(Support::kHeel, xp, p);
    EXPECT_NEAR(momentum_about(pre, heel, beta), momentum_about(post, V2::Zero(), beta), 1e-13);
    EXPECT_NEAR(cross2(pre.st - pre.hip, pre.v_st), cross2(post.sw - post.hip, post.v_sw), 1e-13);
    // The model's heel-strike guard is the swing heel's height.
    EXPECT_NEAR(model->guard(1, xm.data(), p.data(), nullptr, nullptr), heel.y(), 1e-15);
  }
}

TEST(FeetPhysics, EqualHeelAndToeMakeHeelStrikeSymmetric) {
  // The paper: with c = d the heel strike is phi = 2 theta, as for point feet.
  const auto model = builtin("flat");
  const Eigen::VectorXd p = vec({0.01, 0.5, 0.5, 0.1, 0.1});
  for (double th : {-0.05, -0.2, -0.35}) {
    const Eigen::VectorXd x = vec({th, 2 * th, 0.0, 0.0});
    EXPECT_NEAR(model->guard(1, x.data(), p.data(), nullptr, nullptr), 0.0, 1e-15);
  }
}

TEST(FeetPhysics, ZeroSizedFeetAreThePointFoot) {
  const auto compass = builtin("compass"), curved = builtin("curved"), flat = builtin("flat");
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const Eigen::VectorXd pc = vec({0.03, 0.7, 0.3});
  const Eigen::VectorXd pr = vec({0.03, 0.7, 0.3, 0.0}), pf = vec({0.03, 0.7, 0.3, 0.0, 0.0});
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd x = vec({u(rng), u(rng), u(rng), u(rng)});
    Eigen::VectorXd a(4), b(4);
    compass->flow(0, x.data(), pc.data(), a.data(), nullptr, nullptr);
    curved->flow(0, x.data(), pr.data(), b.data(), nullptr, nullptr);
    EXPECT_TRUE(matrices_near(a, b, 1e-15));
    for (int phase : {0, 1}) {
      flat->flow(phase, x.data(), pf.data(), b.data(), nullptr, nullptr);
      EXPECT_TRUE(matrices_near(a, b, 1e-15));
    }
    compass->reset(0, x.data(), pc.data(), a.data(), nullptr, nullptr);
    curved->reset(0, x.data(), pr.data(), b.data(), nullptr, nullptr);
    EXPECT_TRUE(matrices_near(a, b, 1e-14));
    flat->reset(1, x.data(), pf.data(), b.data(), nullptr, nullptr);
    EXPECT_TRUE(matrices_near(a, b, 1e-14));
    flat->reset(0, x.data(), pf.data(), b.data(), nullptr, nullptr);  // toe strike: identity
    EXPECT_TRUE(matrices_near(x, b, 1e-14));
  }
}

TEST(FeetPhysics, GaitsApproachThePointFeetGaitAsFeetShrink) {
  // Goswami's walker; the gait moves O(size) as the feet shrink.
  const Eigen::VectorXd guess = vec({0.271, 0.542, -0.349, -0.228});
  const auto point = find_fixed_point_newton(*builtin("compass"), guess,
                                             vec({0.0523598775598299, 0.5, 0.5}), {}, {});
  ASSERT_TRUE(point.converged());
  for (const char* model : {"curved", "flat"}) {
    double previous = 1.0;
    for (double size : {1e-2, 1e-3, 1e-4}) {
      const Eigen::VectorXd p = std::string(model) == "curved"
                                    ? vec({0.0523598775598299, 0.5, 0.5, size})
                                    : vec({0.0523598775598299, 0.5, 0.5, size, size});
      const auto fp = find_fixed_point_newton(*builtin(model), point.x, p, {}, {});
      ASSERT_TRUE(fp.converged()) << model << " size " << size << ": " << fp.message;
      const double gap = (fp.x - point.x).lpNorm<Eigen::Infinity>();
      EXPECT_LT(gap, 0.3 * previous) << model << " size " << size;
      previous = gap;
    }
    EXPECT_LT(previous, 1e-3) << model;
  }
}

}  // namespace
}  // namespace gaitcycle::testing
