// The paper's Appendix A (curved and flat feet) against our models. Every matrix is
// written here as printed, with the corrections our derivation (biped_dynamics.hpp,
// arc_foot.hpp, flat_foot.hpp) requires; each correction is shown to matter by the
// printed version disagreeing. The paper's second rows are ours times a constant.
//
// Corrections (see README, "Where the paper's Appendix A differs"):
//  curved swing C11 + g11: "beta r theta' (theta' - phi')^2 sin(theta - phi)" is cubic in
//    the rates; it is beta b r (theta' - phi')^2 sin(theta - phi);
//  curved swing: the term [(1 + beta) r (1 - r) + beta r (a - r)] theta'^2 sin(theta) has
//    the wrong sign (it is 1/2 dM11/dtheta theta'^2 of the printed M11, negative);
//  flat second swing g11: -{[..] - beta [..]} should be -{[..] + beta [..]};
//  curved Q-11: the cos(theta) coefficient is r (1 + a - b - 2r), like cos(phi - theta)'s;
//  flat first collision Q-11: (1 + a^2 - cd) should be (1 + a^2 - 2cd);
//  flat first collision Q+ row 2: [cos phi - d sin phi - b, b] has the opposite sign of
//    Q- row 2 [b - cos phi - c sin phi, -b]: both sides of one momentum balance must carry
//    the same scale, so it is [b - cos phi + d sin phi, -b];
//  flat second collision Q+11: after heel strike the stance foot pivots on its heel, so c,
//    not d: (1 + c^2) + beta [(1 + a^2 + b^2 + 2c^2) - 2b (c sin phi+ + cos phi+)].

#include <Eigen/LU>
#include <random>

#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

using std::cos;
using std::sin;

struct Swing {
  Eigen::Matrix2d M;
  Eigen::Vector2d N;  // C q' + g
  Eigen::Vector2d accel() const { return M.lu().solve(-N); }
};

Swing curved_swing(double th, double ph, double thd, double phd, double gm, double be, double a,
                   double r, bool printed) {
  const double b = 1 - a;
  Swing s;
  s.M << (1 + be) * (r * r + (1 - r) * (1 - r) + 2 * r * (1 - r) * cos(th)) +
             be * (r * r + (a - r) * (a - r) + 2 * r * (a - r) * cos(th)) + be * b * b -
             2 * be * b * (r * cos(th - ph) + (1 - r) * cos(ph)),
      be * b * (-b + r * cos(th - ph) + (1 - r) * cos(ph)), -b + r * cos(th - ph) + (1 - r) * cos(ph), b;
  const double cubic = printed ? be * r * thd * (thd - phd) * (thd - phd) * sin(th - ph)
                               : be * b * r * (thd - phd) * (thd - phd) * sin(th - ph);
  const double sign = printed ? 1.0 : -1.0;
  s.N << cubic + be * b * (1 - r) * (2 * thd - phd) * phd * sin(ph) +
             sign * ((1 + be) * r * (1 - r) + be * r * (a - r)) * thd * thd * sin(th) + r * sin(gm) -
             (1 - r) * sin(th - gm) +
             be * (2 * r * sin(gm) - (a + 1 - 2 * r) * sin(th - gm) + b * sin(th - ph - gm)),
      -((1 - r) * thd * thd * sin(ph) + sin(th - ph - gm));
  return s;
}

Swing flat_heel_swing(double th, double ph, double thd, double phd, double gm, double be, double a,
                      double c) {
  const double b = 1 - a;
  Swing s;
  s.M << (1 + 2 * be) * c * c + (1 + be) + be * (a * a + b * b) - 2 * be * b * (c * sin(ph) + cos(ph)),
      be * b * (c * sin(ph) + cos(ph) - b), -(c * sin(ph) + cos(ph) - b), -b;
  s.N << be * b * phd * (phd - 2 * thd) * (c * cos(ph) - sin(ph)) + c * cos(th - gm) - sin(th - gm) +
             be * (2 * c * cos(th - gm) - (a + 1) * sin(th - gm) + b * sin(th - ph - gm)),
      -(c * cos(ph) - sin(ph)) * thd * thd + sin(th - ph - gm);
  return s;
}

Swing flat_toe_swing(double th, double ph, double thd, double phd, double gm, double be, double a,
                     double d, bool printed) {
  const double b = 1 - a;
  Swing s;
  s.M << (1 + 2 * be) * d * d + (1 + be) + be * (a * a + b * b) + 2 * be * b * (d * sin(ph) - cos(ph)),
      -be * b * (d * sin(ph) - cos(ph) + b), d * sin(ph) - cos(ph) + b, -b;
  const double beta_sign = printed ? -1.0 : 1.0;
  s.N << -be * b * phd * (phd - 2 * thd) * (d * cos(ph) + sin(ph)) -
             ((d * cos(th - gm) + sin(th - gm)) +
              beta_sign * be * (2 * d * cos(th - gm) + (a + 1) * sin(th - gm) - b * sin(th - ph - gm))),
      (d * cos(ph) + sin(ph)) * thd * thd + sin(th - ph - gm);
  return s;
}

Eigen::Vector2d our_accel(const HybridModel& model, int phase, const Eigen::VectorXd& x,
                          const Eigen::VectorXd& p) {
  Eigen::VectorXd f(4);
  model.flow(phase, x.data(), p.data(), f.data(), nullptr, nullptr);
  return f.tail<2>();
}

Eigen::Vector2d our_rates_after(const HybridModel& model, int phase, const Eigen::VectorXd& x,
                                const Eigen::VectorXd& p) {
  Eigen::VectorXd xp(4);
  model.reset(phase, x.data(), p.data(), xp.data(), nullptr, nullptr);
  return xp.tail<2>();
}

// The closed forms and our generic code differ only by rounding.
constexpr double kSame = 1e-12;

TEST(PaperAppendix, CurvedFeetSwing) {
  const auto model = builtin("curved");
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    const double th = d(rng), ph = d(rng), thd = d(rng), phd = d(rng);
    const double gm = 0.05, be = 0.7, a = 0.3, r = 0.2;
    const Eigen::VectorXd x = vec({th, ph, thd, phd}), p = vec({gm, be, a, r});
    EXPECT_TRUE(matrices_near(our_accel(*model, 0, x, p),
                              curved_swing(th, ph, thd, phd, gm, be, a, r, false).accel(), kSame));
    EXPECT_GT((our_accel(*model, 0, x, p) - curved_swing(th, ph, thd, phd, gm, be, a, r, true).accel()).norm(), 1e-6);
  }
}

TEST(PaperAppendix, FlatFeetSwingPhases) {
  const auto model = builtin("flat");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  for (int trial = 0; trial < 20; ++trial) {
    const double th = u(rng), ph = u(rng), thd = u(rng), phd = u(rng);
    const double gm = 0.05, be = 0.7, a = 0.3, c = 0.15, d = 0.25;
    const Eigen::VectorXd x = vec({th, ph, thd, phd}), p = vec({gm, be, a, c, d});
    EXPECT_TRUE(matrices_near(our_accel(*model, 0, x, p),
                              flat_heel_swing(th, ph, thd, phd, gm, be, a, c).accel(), kSame));
    EXPECT_TRUE(matrices_near(our_accel(*model, 1, x, p),
                              flat_toe_swing(th, ph, thd, phd, gm, be, a, d, false).accel(), kSame));
    EXPECT_GT((our_accel(*model, 1, x, p) - flat_toe_swing(th, ph, thd, phd, gm, be, a, d, true).accel()).norm(), 1e-6);
  }
}

TEST(PaperAppendix, CurvedFeetHeelStrike) {
  const auto model = builtin("curved");
  const double gm = 0.05, be = 0.7, a = 0.3, b = 1 - a, r = 0.2;
  for (const double th : {-0.1, -0.2, -0.3}) {
    const double ph = 2 * th, tp = th - ph, pp = -ph;
    Eigen::Matrix2d Qm, Qp;
    auto q_minus = [&](double cos_theta_coefficient) {
      Eigen::Matrix2d m;
      m << r * r + (1 - r) * (1 - r) * cos(ph) + r * (1 - r) * (cos(th) + cos(ph - th)) +
               be * (2 * (r * r + b * (r - a)) + cos_theta_coefficient * cos(th) +
                     2 * (1 - r) * (a - r) * cos(ph) + r * (1 + a - b - 2 * r) * cos(ph - th)),
          be * b * (a - r * (1 - cos(ph - th))), r * (1 - cos(th)) - a, 0;
      return m;
    };
    Qp << (1 - 2 * r * (1 - r) * (1 - cos(tp))) +
              be * (1 + b * b + a * a - 2 * r * (1 + a - 2 * r) * (1 - cos(tp)) -
                    2 * b * (r * cos(pp - tp) + (1 - r) * cos(pp))),
        -be * b * (b - r * cos(pp - tp) - (1 - r) * cos(pp)), b - (1 - r) * cos(pp) - r * cos(tp - pp), -b;
    Qm = q_minus(r * (1 + a - b - 2 * r));
    const Eigen::Vector2d rates(-0.3, 0.2);
    const Eigen::VectorXd x = vec({th, ph, rates[0], rates[1]}), p = vec({gm, be, a, r});
    EXPECT_TRUE(matrices_near(our_rates_after(*model, 0, x, p), Qp.lu().solve(Qm * rates), kSame));
    const Eigen::Matrix2d printed = q_minus(r * (1 + a - 2 * r));
    EXPECT_GT((our_rates_after(*model, 0, x, p) - Qp.lu().solve(printed * rates)).norm(), 1e-6);
  }
}

TEST(PaperAppendix, FlatFeetToeAndHeelStrikes) {
  const auto model = builtin("flat");
  const double gm = 0.05, be = 0.7, a = 0.3, b = 1 - a, c = 0.15, d = 0.25;
  const Eigen::VectorXd p = vec({gm, be, a, c, d});
  const Eigen::Vector2d rates(-0.3, 0.2);
  // Toe strike (theta = 0), angles unchanged.
  for (const double ph : {0.1, 0.3}) {
    auto q_minus = [&](double cd_factor) {
      Eigen::Matrix2d m;
      m << (1 - c * d) + be * ((1 + a * a - cd_factor * c * d) + b * (-2 * cos(ph) + (d - c) * sin(ph) + b)),
          be * b * (cos(ph) - d * sin(ph) - b), b - cos(ph) - c * sin(ph), -b;
      return m;
    };
    auto q_plus = [&](double row2_sign) {
      Eigen::Matrix2d m;
      m << (1 + d * d) + be * ((a * a + 1 + 2 * d * d) + b * (2 * d * sin(ph) - 2 * cos(ph) + b)),
          be * b * (cos(ph) - d * sin(ph) - b), row2_sign * (cos(ph) - d * sin(ph) - b), row2_sign * b;
      return m;
    };
    const Eigen::VectorXd x = vec({0.0, ph, rates[0], rates[1]});
    const Eigen::Vector2d ours = our_rates_after(*model, 0, x, p);
    EXPECT_TRUE(matrices_near(ours, q_plus(-1).lu().solve(q_minus(2) * rates), kSame));
    EXPECT_GT((ours - q_plus(-1).lu().solve(q_minus(1) * rates)).norm(), 1e-6);  // printed Q-11
    EXPECT_GT((ours - q_plus(1).lu().solve(q_minus(2) * rates)).norm(), 1e-6);   // printed Q+ row 2
  }
  // Heel strike (phi = 2 theta), legs swap; the new stance foot pivots on its heel.
  for (const double th : {-0.1, -0.3}) {
    const double ph = 2 * th, pp = -ph;
    Eigen::Matrix2d Qm, Qp, printed;
    Qm << ((1 - c * d) + 2 * be * (a - c * d)) * cos(ph) - 2 * be * a * b -
              (d + c) * (1 + be * (a + 1)) * sin(ph),
        be * a * b, -a, 0;
    auto q_plus = [&](double e) {
      Eigen::Matrix2d m;
      m << (1 + e * e) + be * ((1 + a * a + b * b + 2 * e * e) - 2 * b * (e * sin(pp) + cos(pp))),
          be * b * (-b + c * sin(pp) + cos(pp)), b - c * sin(pp) - cos(pp), -b;
      return m;
    };
    const Eigen::VectorXd x = vec({th, ph, rates[0], rates[1]});
    EXPECT_TRUE(matrices_near(our_rates_after(*model, 1, x, p), q_plus(c).lu().solve(Qm * rates), kSame));
    EXPECT_GT((our_rates_after(*model, 1, x, p) - q_plus(d).lu().solve(Qm * rates)).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace gaitcycle::testing
