// The walkers' equations proved by invariants computed here from first-principles
// kinematics (not from the model code): mechanical energy is conserved in swing, angular
// momentum about the new contact point (and of the trailing leg about the hip) is
// conserved through heel strike, and the compass reduces to Garcia's simplest walker.

#include <Eigen/LU>
#include <random>

#include "gaitcycle/simulation.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

using V2 = Eigen::Vector2d;
V2 e(double a) { return V2(-std::sin(a), std::cos(a)); }    // foot -> hip of a leg
V2 e_d(double a) { return V2(-std::cos(a), -std::sin(a)); }  // d e / d a
double cross2(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Point masses of the point-feet walker (hip mass 1, leg masses beta), stance foot at 0.
struct Masses {
  V2 hip, st, sw;     // positions
  V2 v_hip, v_st, v_sw;
};
Masses masses(const Eigen::VectorXd& x, double a) {
  const double b = 1 - a, th = x[0], psi = x[0] - x[1], th_d = x[2], psi_d = x[2] - x[3];
  Masses k;
  k.hip = e(th);
  k.st = a * e(th);
  k.sw = k.hip - b * e(psi);
  k.v_hip = e_d(th) * th_d;
  k.v_st = a * e_d(th) * th_d;
  k.v_sw = k.v_hip - b * e_d(psi) * psi_d;
  return k;
}

// Kinetic energy: the only part comparable across an impact (positions do not change, but
// the frame moves to the new stance foot, which shifts the potential by the step length).
double kinetic_energy(const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  const Masses k = masses(x, p[2]);
  return 0.5 * (k.v_hip.squaredNorm() + p[1] * (k.v_st.squaredNorm() + k.v_sw.squaredNorm()));
}

double energy(const Eigen::VectorXd& x, const Eigen::VectorXd& p) {
  const double gamma = p[0], beta = p[1], a = p[2];
  const Masses k = masses(x, a);
  const V2 g(std::sin(gamma), -std::cos(gamma));
  auto part = [&](const V2& r, const V2& v) { return 0.5 * v.squaredNorm() - g.dot(r); };
  return part(k.hip, k.v_hip) + beta * (part(k.st, k.v_st) + part(k.sw, k.v_sw));
}

// Records the states of one swing (until heel strike or a fall: energy holds either way).
std::vector<Eigen::VectorXd> swing_states(const HybridModel& model, const Eigen::VectorXd& x0,
                                          const Eigen::VectorXd& p) {
  IntegratorOptions tight;
  tight.abs_tol = tight.rel_tol = 1e-13;
  std::vector<Eigen::VectorXd> states;
  const TrajectoryRecorder rec = [&](const TrajectorySample& s) {
    states.push_back(Eigen::Map<const Eigen::VectorXd>(s.x, 4));
  };
  simulate_step(model, x0, p, tight, Sensitivity::kNone, &rec);
  return states;
}

TEST(WalkerPhysics, CompassConservesEnergyInSwing) {
  const auto model = builtin("compass");
  // Goswami's walker near its gait, and a heavy-legged one with an off-centre leg mass.
  for (const auto& [x0, p] : {std::pair{vec({0.271, 0.542, -0.349, -0.228}),
                                        vec({0.0523598775598299, 0.5, 0.5})},
                              std::pair{vec({0.17, 0.34, -0.35, -0.07}), vec({0.03, 2.0, 0.3})}}) {
    const auto states = swing_states(*model, x0, p);
    ASSERT_GT(states.size(), 20u);
    const double E0 = energy(states.front(), p);
    double drift = 0.0;
    for (const auto& x : states) drift = std::max(drift, std::abs(energy(x, p) - E0) / std::abs(E0));
    // Integration at 1e-13 per step over ~100 steps: drift well under the required 1e-9.
    EXPECT_LT(drift, 1e-9) << "relative energy drift over one swing";
  }
}

TEST(WalkerPhysics, SimplestConservesHipEnergyInSwing) {
  // Massless legs: the hip is an inverted pendulum, energy 1/2 theta'^2 + cos(theta - gamma).
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  const auto states = swing_states(*model, vec({0.2, 0.4, -0.2, -0.0158}), p);
  auto E = [&](const Eigen::VectorXd& x) { return 0.5 * x[2] * x[2] + std::cos(x[0] - p[0]); };
  for (const auto& x : states) EXPECT_NEAR(E(x), E(states.front()), 1e-9 * E(states.front()));
}

TEST(WalkerPhysics, CompassImpactConservesAngularMomentum) {
  const auto model = builtin("compass");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-0.35, -0.05), rate(-1.5, 1.5);
  for (const Eigen::VectorXd& p : {vec({0.05, 0.5, 0.5}), vec({0.01, 2.0, 0.2}),
                                   vec({0.02, 0.1, 0.0})}) {
    const double beta = p[1], a = p[2], b = 1 - a;
    for (int trial = 0; trial < 20; ++trial) {
      const double th = angle(rng);
      Eigen::VectorXd xm = vec({th, 2 * th, rate(rng), rate(rng)});  // on the guard
      Eigen::VectorXd xp(4);
      model->reset(0, xm.data(), p.data(), xp.data(), nullptr, nullptr);
      EXPECT_NEAR(xp[0], -th, 1e-15);
      EXPECT_NEAR(xp[1], -2 * th, 1e-15);
      // Before: the swing foot lands at contact = hip - e(psi-); after: it is the stance foot.
      const Masses pre = masses(xm, a), post = masses(xp, a);
      const V2 c_pre = pre.hip - e(xm[0] - xm[1]);
      const V2 c_post = V2::Zero();
      auto L = [&](const Masses& k, const V2& c) {
        return cross2(k.hip - c, k.v_hip) +
               beta * (cross2(k.st - c, k.v_st) + cross2(k.sw - c, k.v_sw));
      };
      EXPECT_NEAR(L(pre, c_pre), L(post, c_post), 1e-13) << "about the new contact point";
      // The trailing leg (old stance) about the hip; per unit leg mass, as beta may be 0.
      EXPECT_NEAR(cross2(pre.st - pre.hip, pre.v_st), cross2(post.sw - post.hip, post.v_sw), 1e-13)
          << "trailing leg about the hip, b = " << b;
    }
  }
}

// The impact solved a second, independent way: the walker as a free-floating system
// u = [hip velocity (2), rate of leg 1, rate of leg 2], mass matrix M = sum m J^T J, an
// impulse Lambda at the landing foot only, which comes to rest:
//   M (u+ - u-) = Jc^T Lambda,  Jc u+ = 0.
// Then also dE = 1/2 Lambda . v_contact- (the impulse's work on a point brought to rest).
TEST(WalkerPhysics, CompassImpactEqualsFreeFloatingImpulseSolution) {
  const auto model = builtin("compass");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-0.35, -0.05), rate(-1.5, 1.5);
  for (const Eigen::VectorXd& p : {vec({0.05, 0.5, 0.3}), vec({0.0, 3.0, 0.6})}) {
    const double beta = p[1], b = 1 - p[2];
    for (int trial = 0; trial < 10; ++trial) {
      const double th = angle(rng), psi = -th, th_d = rate(rng), psi_d = rate(rng);
      // Jacobians of the hip and the two leg masses (leg 1: old stance, leg 2: landing).
      Eigen::Matrix<double, 2, 4> JH = Eigen::Matrix<double, 2, 4>::Zero(), J1, J2, Jc;
      JH.leftCols<2>().setIdentity();
      J1 = JH;
      J1.col(2) = -b * e_d(th);
      J2 = JH;
      J2.col(3) = -b * e_d(psi);
      Jc = JH;
      Jc.col(3) = -e_d(psi);
      const Eigen::Matrix4d M = JH.transpose() * JH + beta * (J1.transpose() * J1 + J2.transpose() * J2);
      Eigen::Vector4d u_minus;
      u_minus << e_d(th) * th_d, th_d, psi_d;  // old stance foot at rest
      Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
      K.topLeftCorner<4, 4>() = M;
      K.topRightCorner<4, 2>() = -Jc.transpose();
      K.bottomLeftCorner<2, 4>() = Jc;
      Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
      rhs.head<4>() = M * u_minus;
      const Eigen::Matrix<double, 6, 1> sol = K.fullPivLu().solve(rhs);
      const Eigen::Vector4d u_plus = sol.head<4>();
      // Legs swap: the new stance rate is leg 2's, the new swing leg is leg 1.
      const Eigen::VectorXd xm = vec({th, th - psi, th_d, th_d - psi_d});
      Eigen::VectorXd xp(4);
      model->reset(0, xm.data(), p.data(), xp.data(), nullptr, nullptr);
      EXPECT_NEAR(xp[2], u_plus[3], 1e-12);
      EXPECT_NEAR(xp[3], u_plus[3] - u_plus[2], 1e-12);
      const double dE = 0.5 * u_plus.dot(M * u_plus) - 0.5 * u_minus.dot(M * u_minus);
      EXPECT_NEAR(dE, 0.5 * sol.tail<2>().dot(Jc * u_minus), 1e-12);
      EXPECT_NEAR(kinetic_energy(xp, p) - kinetic_energy(xm, p), dE, 1e-12);
    }
  }
}

// The paper's Appendix A (point feet) as printed, rows 2 scaled differently from ours:
//   M = [1 + beta (a^2 + b^2 + 1 - 2 b cos phi),  -beta b (b - cos phi);  b - cos phi,  -b]
//   C q' + g = [beta b phi' (2 theta' - phi') sin phi + beta b sin(theta - phi - gamma)
//               - (1 + beta (a + 1)) sin(theta - gamma);
//               theta'^2 sin phi + sin(theta - phi - gamma)]
//   Q- = [(1 + 2 beta a) cos phi - 2 beta a b,  beta a b;  -a,  0]
//   Q+ = [Q+11,  -beta b (b - cos phi+);  b - cos phi+,  -b]
// with Q+11 printed as 1 + beta (a^2 + b^2) + 1 - 2 b cos phi+: a misplaced parenthesis;
// the angular momentum about the contact gives 1 + beta (a^2 + b^2 + 1 - 2 b cos phi+).
TEST(WalkerPhysics, CompassAgreesWithThePapersPointFeetEquations) {
  const auto model = builtin("compass");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  for (const Eigen::VectorXd& p : {vec({0.05, 0.5, 0.5}), vec({0.01, 2.0, 0.2})}) {
    const double gamma = p[0], beta = p[1], a = p[2], b = 1 - a;
    for (int trial = 0; trial < 20; ++trial) {
      const double th = d(rng), phi = d(rng), thd = d(rng), phid = d(rng);
      Eigen::Matrix2d M;
      M << 1 + beta * (a * a + b * b + 1 - 2 * b * std::cos(phi)), -beta * b * (b - std::cos(phi)),
          b - std::cos(phi), -b;
      const Eigen::Vector2d Cg(beta * b * phid * (2 * thd - phid) * std::sin(phi) +
                                   beta * b * std::sin(th - phi - gamma) -
                                   (1 + beta * (a + 1)) * std::sin(th - gamma),
                               thd * thd * std::sin(phi) + std::sin(th - phi - gamma));
      const Eigen::Vector2d qdd = M.lu().solve(-Cg);
      const Eigen::VectorXd x = vec({th, phi, thd, phid});
      Eigen::VectorXd f(4);
      model->flow(0, x.data(), p.data(), f.data(), nullptr, nullptr);
      EXPECT_NEAR(f[2], qdd[0], 1e-13);
      EXPECT_NEAR(f[3], qdd[1], 1e-13);

      // Impact from a state on the guard (phi- = 2 theta-, phi+ = -phi-).
      const double tm = -std::abs(th), pm = 2 * tm, pp = -pm;
      Eigen::Matrix2d Qm, Qp, Qp_printed;
      Qm << (1 + 2 * beta * a) * std::cos(pm) - 2 * beta * a * b, beta * a * b, -a, 0;
      Qp << 1 + beta * (a * a + b * b + 1 - 2 * b * std::cos(pp)), -beta * b * (b - std::cos(pp)),
          b - std::cos(pp), -b;
      Qp_printed = Qp;
      Qp_printed(0, 0) = 1 + beta * (a * a + b * b) + 1 - 2 * b * std::cos(pp);
      const Eigen::Vector2d rates_minus(thd, phid);
      const Eigen::Vector2d rates_plus = Qp.lu().solve(Qm * rates_minus);
      const Eigen::VectorXd xm = vec({tm, pm, thd, phid});
      Eigen::VectorXd xp(4);
      model->reset(0, xm.data(), p.data(), xp.data(), nullptr, nullptr);
      EXPECT_NEAR(xp[2], rates_plus[0], 1e-13);
      EXPECT_NEAR(xp[3], rates_plus[1], 1e-13);
      const Eigen::Vector2d printed = Qp_printed.lu().solve(Qm * rates_minus);
      EXPECT_GT((printed - rates_plus).norm(), 1e-6) << "the printed Q+11 differs";
    }
  }
}

TEST(WalkerPhysics, CompassWithMasslessLegsAtTheFeetIsTheSimplestWalker) {
  const auto compass = builtin("compass");
  const auto simplest = builtin("simplest");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  const Eigen::VectorXd pc = vec({0.009, 0.0, 0.0}), ps = vec({0.009});
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd x = vec({d(rng), d(rng), d(rng), d(rng)});
    Eigen::VectorXd fc(4), fs(4);
    compass->flow(0, x.data(), pc.data(), fc.data(), nullptr, nullptr);
    simplest->flow(0, x.data(), ps.data(), fs.data(), nullptr, nullptr);
    EXPECT_TRUE(matrices_near(fc, fs, 1e-14)) << "flow at x = " << x.transpose();
    // On the guard the two impact maps agree (off it they are different extensions).
    Eigen::VectorXd xg = x;
    xg[1] = 2 * xg[0];
    compass->reset(0, xg.data(), pc.data(), fc.data(), nullptr, nullptr);
    simplest->reset(0, xg.data(), ps.data(), fs.data(), nullptr, nullptr);
    EXPECT_TRUE(matrices_near(fc, fs, 1e-14)) << "reset at x = " << xg.transpose();
  }
}

}  // namespace
}  // namespace gaitcycle::testing
