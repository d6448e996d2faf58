// Gaits a user can trust (library level): heel strike vs scuff for feet with size, the
// section of every walker, a search region that holds heavy-leg and tiny gaits, the
// far-from-guess check, and each gait's physical validity from closed forms and finite
// differences of the simulated centre of mass.

#include <cmath>
#include <random>

#include "biped_common.hpp"
#include "gaitcycle/feasibility.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/guess_check.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/shooting.hpp"
#include "heel_strike_geometry.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Height of the flat walker's swing heel while the stance foot pivots on its toe.
double heel_height(const Eigen::VectorXd& x, double c, double d) {
  const double th = x[0], psi = x[0] - x[1];
  return std::cos(th) - d * std::sin(th) - std::cos(psi) - c * std::sin(psi);
}

// Every time the flat walker's swing heel goes down through the slope during the toe
// phase of the step from x, with where it is against the hip then.
struct TouchDown {
  double time;
  StrikeGeometry where;
};
std::vector<TouchDown> heel_touch_downs(const HybridModel& model, const Eigen::VectorXd& x,
                                        const Eigen::VectorXd& p) {
  std::vector<TouchDown> out;
  double t0 = -1, h0 = 0;
  Eigen::VectorXd previous;
  const TrajectoryRecorder recorder = [&](const TrajectorySample& s) {
    if (s.phase != 1) return;
    const Eigen::VectorXd xs = Eigen::Map<const Eigen::VectorXd>(s.x, 4);
    const double h = heel_height(xs, p[3], p[4]);
    if (t0 >= 0 && h0 > 0 && h <= 0) out.push_back({s.time, strike_geometry("flat", xs, p)});
    t0 = s.time;
    h0 = h;
  };
  IntegratorOptions options;
  options.output_dt = 1e-3;
  simulate_step(model, x, p, options, Sensitivity::kNone, &recorder);
  return out;
}

TEST(HeelStrike, FlatShortGaitWithEqualSolesIsNotCutShortByTheScuff) {
  // The case: c = d = 0.05 at slope 0.009; the heel touches the slope at the
  // stance toe near t = 2.12 (phi = -2 atan d) and the real heel strike is at T = 3.134.
  const auto model = builtin("flat");
  const Eigen::VectorXd p = vec({0.009, 0, 0, 0.05, 0.05});
  const auto fp = find_fixed_point_newton(*model, vec({0.24599, 0.49198, -0.22614, -0.02119}), p, {}, {});
  ASSERT_TRUE(fp.converged()) << fp.message;
  EXPECT_NEAR(fp.period, 3.134, 1e-3);  // the figure, to its digits
  const auto touches = heel_touch_downs(*model, fp.x, p);
  ASSERT_GE(touches.size(), 2u);
  EXPECT_NEAR(touches.front().time, 2.12, 0.01) << "the scuff";
  EXPECT_LT(touches.front().where.landing, touches.front().where.hip) << "behind the hip";
  const StepResult step = simulate_step(*model, fp.x, p, {});
  EXPECT_EQ(not_a_heel_strike("flat", step.events.back().x_minus, p), "");
}

TEST(HeelStrike, EveryEarlierTouchDownIsAScuffForAnySoles) {
  // Unequal soles (heel longer, toe longer) and equal ones: of the swing heel's
  // touch-downs in a step, only the last ends it, ahead of the hip and the stance toe;
  // those before are behind the hip. (Parameters where single-swing gaits exist: with a
  // heel much longer than the toe they fold away.)
  for (const Eigen::VectorXd& p : {vec({0.009, 0, 0, 0.05, 0.05}), vec({0.02, 0, 0, 0.03, 0.01}),
                                   vec({0.005, 0, 0, 0.02, 0.01}), vec({0.009, 0, 0, 0.02, 0.08}),
                                   vec({0.009, 0, 0, 0.0, 0.1}), vec({0.01, 0.3, 0.4, 0.04, 0.07})}) {
    const auto model = builtin("flat");
    const double c = p[3], d = p[4];
    const SearchResult r = find_all_gaits(*model, p, {}, {}, {});
    ASSERT_FALSE(r.gaits.empty()) << "c " << c << " d " << d << ": " << r.message;
    for (const Gait& g : r.gaits) {
      const auto touches = heel_touch_downs(*model, g.x, p);
      ASSERT_FALSE(touches.empty());
      EXPECT_NEAR(touches.back().time, g.period, 2e-3) << "the last touch-down ends the step";
      for (std::size_t i = 0; i + 1 < touches.size(); ++i)
        EXPECT_LT(touches[i].where.landing, touches[i].where.hip)
            << "c " << c << " d " << d << ": an earlier touch-down ahead of the hip at t = "
            << touches[i].time;
      const StepResult step = simulate_step(*model, g.x, p, {});
      EXPECT_EQ(not_a_heel_strike("flat", step.events.back().x_minus, p), "")
          << "c " << c << " d " << d << " T " << g.period;
    }
  }
}

TEST(HeelStrike, SearchListsNoBackwardOrOverlappingGait) {
  // The case: c = d = 0.09 at slope 0.005 once listed a "gait" with the stance leg
  // rotating backward and the feet overlapping at heel strike (T = 2.24).
  const Eigen::VectorXd p = vec({0.005, 0, 0, 0.09, 0.09});
  const auto model = builtin("flat");
  const SearchResult r = find_all_gaits(*model, p, {}, {}, {});
  ASSERT_GE(r.gaits.size(), 2u) << r.message;
  for (const Gait& g : r.gaits) {
    EXPECT_LT(g.x[2], 0.0) << "T " << g.period;
    EXPECT_GT(g.period, 3.0) << "the short (3.136) and long (3.978) gaits, not the T = 2.24 one";
    const StepResult step = simulate_step(*model, g.x, p, {});
    EXPECT_EQ(not_a_heel_strike("flat", step.events.back().x_minus, p), "") << "T " << g.period;
  }
}

TEST(Section, FlatCompletionPutsTheLandingHeelOnTheSlopeAheadOfTheHip) {
  // On the section the new stance leg's angle is the landing leg's: the state before the
  // impact (theta- = theta+ - phi+, psi- = theta+) must have the swing heel on the slope,
  // on the strike branch (ahead of the hip).
  const auto model = builtin("flat");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 200; ++i) {
    const double c = 0.2 * U(rng), d = 0.2 * U(rng), th = 0.05 + 0.5 * U(rng);
    const Eigen::VectorXd p = vec({0.01, 0, 0, c, d});
    Eigen::VectorXd x = vec({th, 0, -0.2, 0});
    if (!model->complete_section_state(x.data(), p.data())) continue;
    const Eigen::VectorXd pre = vec({th - x[1], -x[1], -0.2, 0});  // psi- = theta+
    EXPECT_NEAR(heel_height(pre, c, d), 0.0, 1e-14) << "c " << c << " d " << d << " th " << th;
    const StrikeGeometry g = strike_geometry("flat", pre, p);
    EXPECT_GT(g.landing, g.hip);
    if (c == d) {
      EXPECT_NEAR(x[1], 2 * th, 1e-14);
    }
  }
  // Point and round feet: phi = 2 theta.
  for (const char* name : {"simplest", "compass", "curved"}) {
    const auto m = builtin(name);
    Eigen::VectorXd p = Eigen::VectorXd::Zero(m->info().parameter_count());
    p[0] = 0.01;
    Eigen::VectorXd x = vec({0.2, 0, -0.2, 0});
    ASSERT_TRUE(m->complete_section_state(x.data(), p.data()));
    EXPECT_EQ(x[1], 0.4) << name;
  }
}

TEST(SearchRegion, HoldsTheStableHeavyLegGaitAndTinySteps) {
  // The compass (heavy legs): the stable gait has phi_dot* = -0.89 and T = 1.558,
  // outside the old box; the search must list it, with the unstable one.
  const auto model = builtin("compass");
  const Eigen::VectorXd p = vec({0.0779, 1.9073, 0.7129});
  const SearchResult r = find_all_gaits(*model, p, {}, {}, {});
  bool stable_found = false;
  for (const Gait& g : r.gaits)
    stable_found = stable_found || (g.stability.stable && std::abs(g.period - 1.558) < 1e-3);
  EXPECT_TRUE(stable_found) << r.message;
  // A tiny short gait (theta* = 0.0074) of heavy legs with their mass near the feet.
  const Eigen::VectorXd tiny = vec({0.0041313, 1.2581, 0.015115});
  const SearchResult t = find_all_gaits(*model, tiny, {}, {}, {});
  bool small_found = false;
  for (const Gait& g : t.gaits) small_found = small_found || g.x[0] < 0.01;
  EXPECT_TRUE(small_found) << t.message;
}

TEST(SearchRegion, ScalesWithTheSlopeAndTheSwingLeg) {
  // The region's bounds (see biped_common.hpp): theta_st in [0.02, 2.5] gamma^(1/3) (capped
  // at 1.45), rates in proportion; none on a level or uphill slope.
  walkers::BipedSearchRegion r;
  ASSERT_TRUE(walkers::biped_search_region(0.008, 1.0, r));
  EXPECT_NEAR(r.theta_lo, 0.004, 1e-15);
  EXPECT_NEAR(r.theta_hi, 0.5, 1e-15);
  ASSERT_TRUE(walkers::biped_search_region(0.5, 0.04, r));
  EXPECT_EQ(r.theta_hi, 1.45);
  EXPECT_NEAR(r.rate_hi, 4.0 + 2.0 * 5.0, 1e-12);  // swing leg at b = 0.04: w = 5
  EXPECT_FALSE(walkers::biped_search_region(0.0, 1.0, r));
  EXPECT_FALSE(walkers::biped_search_region(-0.01, 1.0, r));
}

TEST(GuessCheck, AGaitFarFromTheGuessIsFlagged) {
  // The case: a state 1e-3 from the simplest walker's short gait at slope 0.0145
  // with the long gait's period (3.9) lands Ipopt on the long gait; with the state's own
  // step it finds the short gait.
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.0145});
  const Eigen::VectorXd guess = vec({0.22694, 0.45161, -0.23430, -0.02293});
  const ShootingResult own = solve_gait_multiple_shooting(*model, guess, p, {}, {});
  ASSERT_TRUE(own.converged()) << own.message;
  EXPECT_NEAR(own.period, 3.0764, 1e-4);
  const GuessComparison near = compare_with_guess(*model, guess, own.x, own.period, p, {}, {});
  EXPECT_FALSE(near.far) << near.note;
  EXPECT_EQ(near.note, "");
  const ShootingResult other = solve_gait_multiple_shooting(*model, guess, 3.9, p, {}, {});
  ASSERT_TRUE(other.converged()) << other.message;
  EXPECT_NEAR(other.period, 3.9097, 1e-4);
  const GuessComparison far = compare_with_guess(*model, guess, other.x, other.period, p, 3.9, {});
  EXPECT_TRUE(far.far);
  EXPECT_NE(far.note.find("may not be the gait you meant"), std::string::npos) << far.note;
  // Against the short gait's own period the long one is off by 27%.
  const GuessComparison period = compare_with_guess(*model, guess, other.x, other.period, p, 3.08, {});
  EXPECT_TRUE(period.period_differs);
}

TEST(Feasibility, MasslessLegsPushAlongTheStanceLeg) {
  // With all the mass at the hip the legs are two-force members: the ground force points
  // along the stance leg, so |F_t / F_n| = |tan theta| at every instant (largest at the
  // step's ends, |theta| = theta*), and the heel-strike impulse along the new stance leg.
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.009});
  const auto fp = find_fixed_point_newton(*model, vec({0.2, 0.4, -0.2, -0.016}), p, {}, {});
  ASSERT_TRUE(fp.converged());
  const Feasibility f = assess_feasibility(*model, fp.x, p, fp.period, {});
  ASSERT_TRUE(f.available);
  // Rounding only: the acceleration is AutoDiff's, the ends are sampled exactly.
  EXPECT_NEAR(f.max_friction_ratio, std::tan(fp.x[0]), 1e-9);
  EXPECT_NEAR(f.heel_strike_impulse_ratio, std::tan(fp.x[0]), 1e-9);
  EXPECT_TRUE(f.valid) << f.message;
  EXPECT_GT(f.trailing_foot_normal_velocity, 0.0);
  EXPECT_LT(f.min_swing_foot_height, 0.0) << "the mid-stance scuff";
  EXPECT_GT(f.scuff_duration, 0.0);
  // The hip's normal acceleration at the start: the impulse-free stance pendulum,
  // F_n / M g = cos(theta) cos(theta - gamma) - theta_dot^2 cos(theta) (hip on a circle).
  BodyState b;
  ASSERT_TRUE(model->body_state(0, fp.x.data(), p.data(), b));
  const double th = fp.x[0], thd = fp.x[2];
  const Eigen::Vector2d R = b.total_mass * (b.com_acceleration - b.gravity);
  const double along_leg = std::cos(th - p[0]) - thd * thd;  // centripetal balance
  EXPECT_NEAR(R.y(), along_leg * std::cos(th), 1e-12);
}

TEST(Feasibility, CentreOfMassMatchesFiniteDifferencesOfTheSimulatedWalk) {
  // Velocity and acceleration of the centre of mass against central differences of the
  // simulated position and velocity (h = 1e-4: truncation ~ h^2 |x'''| ~ 1e-8, integration
  // noise ~ 1e-10 / h = 1e-6, so 1e-5), away from the events.
  struct Case {
    const char* name;
    Eigen::VectorXd p, guess;
  };
  for (const Case& c : {Case{"compass", vec({0.0523598775598299, 0.5, 0.5}), vec({0.27, 0.54, -0.35, -0.23})},
                        Case{"curved", vec({0.0523598775598299, 0.5, 0.5, 0.1}), vec({0.27, 0.54, -0.35, -0.23})},
                        Case{"flat", vec({0.03, 0.5, 0.5, 0.05, 0.08}), vec({0.2, 0.4, -0.3, -0.05})}}) {
    const auto model = builtin(c.name);
    struct Sample {
      double t;
      int phase;
      BodyState b;
    };
    std::vector<Sample> s;
    const TrajectoryRecorder recorder = [&](const TrajectorySample& ts) {
      BodyState b;
      model->body_state(ts.phase, ts.x, c.p.data(), b);
      s.push_back({ts.time, ts.phase, b});
    };
    IntegratorOptions options;
    options.output_dt = 1e-4;
    const StepResult step = simulate_step(*model, c.guess, c.p, options, Sensitivity::kNone, &recorder);
    ASSERT_TRUE(step.completed()) << c.name << ": " << step.message;
    int checked = 0;
    for (std::size_t i = 1; i + 1 < s.size(); ++i) {
      const double h = s[i + 1].t - s[i].t, h0 = s[i].t - s[i - 1].t;
      if (s[i - 1].phase != s[i + 1].phase || std::abs(h - 1e-4) > 1e-9 || std::abs(h0 - 1e-4) > 1e-9)
        continue;  // across an event, or next to one
      const Eigen::Vector2d v = (s[i + 1].b.com - s[i - 1].b.com) / (2e-4);
      const Eigen::Vector2d a = (s[i + 1].b.com_velocity - s[i - 1].b.com_velocity) / (2e-4);
      EXPECT_LT((v - s[i].b.com_velocity).lpNorm<Eigen::Infinity>(), 1e-5) << c.name << " t " << s[i].t;
      EXPECT_LT((a - s[i].b.com_acceleration).lpNorm<Eigen::Infinity>(), 1e-5) << c.name << " t " << s[i].t;
      ++checked;
    }
    EXPECT_GT(checked, 1000) << c.name;
  }
}

TEST(Feasibility, EveryShippedGaitIsPhysicallyValid) {
  // The Table I gaits and Goswami's compass gait keep the stance foot down, lift the
  // trailing foot and push the landing foot out of the slope.
  for (const char* file : {"simplest", "compass_goswami", "table1_curved_long", "table1_flat_long",
                           "table1_flat_heavy_long", "table1_point_heavy_short"}) {
    const Problem pr = load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/" + file + ".json",
                                         walkers::builtin_registry());
    const auto fp = find_fixed_point_newton(*pr.model, *pr.guess_state, pr.params, {}, {});
    ASSERT_TRUE(fp.converged()) << file;
    const Feasibility f = assess_feasibility(*pr.model, fp.x, pr.params, fp.period, {});
    EXPECT_TRUE(f.valid) << file << ": " << f.message;
    EXPECT_GT(f.min_normal_force, 0.5) << file;
    EXPECT_LT(f.max_friction_ratio, 0.5) << file;
  }
}

TEST(Feasibility, AFastSteepGaitLiftsTheStanceFoot) {
  // The simplest walker's gaits at slope 0.3: the hip swings over fast enough that the
  // centripetal acceleration exceeds gravity's normal part (theta_dot^2 > cos(theta - gamma)).
  const auto model = builtin("simplest");
  const Eigen::VectorXd p = vec({0.3});
  const SearchResult r = find_all_gaits(*model, p, {}, {}, {});
  ASSERT_FALSE(r.gaits.empty()) << r.message;
  const Gait& g = r.gaits.back();
  const Feasibility f = assess_feasibility(*model, g.x, p, g.period, {});
  EXPECT_LT(f.min_normal_force, 0.0);
  EXPECT_FALSE(f.valid);
  EXPECT_NE(f.message.find("lift off"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace gaitcycle::testing

namespace gaitcycle::testing {
namespace {

TEST(Body, PositionsAreContinuousThroughEveryEventInTheShiftedFrame) {
  // An impact changes velocities, not positions: the centre of mass and every outline
  // point just before an event, in the old frame, equal those just after in the new frame
  // moved by the frame shift (the new stance reference seen from the old one).
  struct Case {
    std::string label;
    std::shared_ptr<const HybridModel> model;
    Eigen::VectorXd p, x;
  };
  std::vector<Case> cases;
  for (const char* file : {"simplest", "compass_goswami", "table1_curved_heavy_long", "table1_flat_heavy_long"}) {
    const Problem pr = load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/" + file + ".json",
                                         walkers::builtin_registry());
    cases.push_back({file, pr.model, pr.params, *pr.guess_state});
  }
  cases.push_back({"flat, unequal soles", builtin("flat"), vec({0.009, 0, 0, 0.02, 0.08}),
                   vec({0.2206, 0.5152, -0.2166, -0.026})});  // 4 decimals of its long gait
  for (const Case& c : cases) {
    const auto fp = find_fixed_point_newton(*c.model, c.x, c.p, {}, {});
    ASSERT_TRUE(fp.converged()) << c.label << ": " << fp.message;
    const Eigen::VectorXd& x = fp.x;
    const StepResult step = simulate_step(*c.model, x, c.p, {});
    ASSERT_TRUE(step.completed()) << c.label;
    for (const Event& e : step.events) {
      const int next = (e.phase + 1) % c.model->info().phase_count();
      BodyState before, after;
      double shift[2];
      ASSERT_TRUE(c.model->body_state(e.phase, e.x_minus.data(), c.p.data(), before));
      ASSERT_TRUE(c.model->body_state(next, e.x_plus.data(), c.p.data(), after));
      ASSERT_TRUE(c.model->frame_shift(e.phase, e.x_minus.data(), c.p.data(), shift));
      const Eigen::Vector2d s(shift[0], shift[1]);
      EXPECT_LT((before.com - (after.com + s)).lpNorm<Eigen::Infinity>(), 1e-12) << c.label;
      EXPECT_LT(std::abs(after.stance_contact.y()), 1e-12) << c.label << ": on the slope";
      // The hip is the first point of each leg's outline.
      EXPECT_LT((before.outline[0][0] - (after.outline[0][0] + s)).lpNorm<Eigen::Infinity>(), 1e-12)
          << c.label;
    }
  }
}

}  // namespace
}  // namespace gaitcycle::testing
