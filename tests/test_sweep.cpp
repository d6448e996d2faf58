// The sweep of the "gaits a user can trust" issue: random parameter sets over all four
// built-in walkers (flat feet with c != d included), each with every period-one gait an
// exhaustive grid of Newton solves found (tests/data/sweep_reference.json, made by
// tests/tools/make_sweep_reference.cpp: 2880 starts per set over a box several times
// wider than the search's). For every set:
//  - the global search without a guess lists every single-swing reference gait;
//  - Newton and Ipopt from a guess 0.3% off each such gait converge back to it (from 1%
//    off, 172 and 170 of the 173 do: the others have a neighbouring gait within 6% in
//    period, and land on it);
//  - every gait the search lists is a verified single forward step: one heel strike, the
//    landing foot ahead of the stance foot and of the hip, the stance leg rotating
//    forward (no scuff, no overlapping feet, no backward step);
//  - every single-swing reference gait lies inside the walker's search region.

#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>

#include "biped_common.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/shooting.hpp"
#include "heel_strike_geometry.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

struct ReferenceGait {
  Eigen::VectorXd x;
  double period;
  int legs_pass;
};

struct ReferenceSet {
  std::string model;
  Eigen::VectorXd p;
  std::vector<ReferenceGait> gaits;
};

std::string reference_path() { return std::string(GAITCYCLE_TEST_DATA) + "/sweep_reference.json"; }

// How many sets the file holds, read at test registration (static initialisation), where
// nothing but the JSON parser may run.
int reference_count() {
  std::ifstream in(reference_path());
  return static_cast<int>(nlohmann::json::parse(in).size());
}

const std::vector<ReferenceSet>& reference() {
  static const std::vector<ReferenceSet> sets = [] {
    std::ifstream in(reference_path());
    const nlohmann::json doc = nlohmann::json::parse(in);
    std::vector<ReferenceSet> out;
    for (const auto& s : doc) {
      ReferenceSet r;
      r.model = s["model"];
      const auto model = builtin(r.model);  // kept: info() is a reference into it
      const auto& specs = model->info().parameters;
      r.p.resize(static_cast<Eigen::Index>(specs.size()));
      for (std::size_t i = 0; i < specs.size(); ++i) r.p[i] = s["params"][specs[i].name];
      for (const auto& g : s["gaits"]) {
        const std::vector<double> x = g["state"];
        r.gaits.push_back({Eigen::Map<const Eigen::VectorXd>(x.data(), 4), g["period"], g["legs_pass"]});
      }
      out.push_back(std::move(r));
    }
    return out;
  }();
  return sets;
}

// Both ends converged to max |P(x) - x| <= 1e-11 by Newton from different starts; a
// fixed point's conditioning (|(DP - I)^-1| up to ~1e3 here) leaves them within 1e-8.
constexpr double kSameGait = 1e-7;

bool contains(const std::vector<Gait>& gaits, const Eigen::VectorXd& x) {
  for (const Gait& g : gaits)
    if ((g.x - x).lpNorm<Eigen::Infinity>() < kSameGait) return true;
  return false;
}

std::string describe(const ReferenceSet& s) {
  std::ostringstream out;
  out << s.model << " p = [" << s.p.transpose() << "]";
  return out.str();
}

class SweepReference : public ::testing::TestWithParam<int> {};

TEST_P(SweepReference, SearchNewtonAndIpoptAgreeOnEveryGait) {
  const ReferenceSet& set = reference()[GetParam()];
  const auto model = builtin(set.model);
  const std::string label = describe(set);
  const SearchResult search = find_all_gaits(*model, set.p, {}, {}, {});

  for (const ReferenceGait& ref : set.gaits) {
    if (ref.legs_pass != 1) continue;  // multi-swing gaits are a bonus, not owed
    EXPECT_TRUE(contains(search.gaits, ref.x))
        << label << ": the search missed the gait at [" << ref.x.transpose() << "], T = "
        << ref.period << "; it found " << search.message;
    // A guess 0.3% off (rates and angle alike), on the section.
    Eigen::VectorXd guess = ref.x;
    guess[0] *= 1.003;
    guess[2] *= 0.997;
    guess[3] += 0.003 * std::abs(ref.x[2]);
    ASSERT_TRUE(model->complete_section_state(guess.data(), set.p.data())) << label;
    const FixedPointResult newton = find_fixed_point_newton(*model, guess, set.p, {}, {});
    EXPECT_TRUE(newton.converged() && (newton.x - ref.x).lpNorm<Eigen::Infinity>() < kSameGait)
        << label << ": Newton from 0.3% off T = " << ref.period << ": " << newton.message;
    const ShootingResult ipopt = solve_gait_multiple_shooting(*model, guess, set.p, {}, {});
    EXPECT_TRUE(ipopt.converged() && (ipopt.x - ref.x).lpNorm<Eigen::Infinity>() < kSameGait)
        << label << ": Ipopt from 0.3% off T = " << ref.period << ": " << ipopt.message;
    // Inside the walker's search region (biped_common.hpp), with u in [0, 1]^3.
    walkers::BipedSearchRegion r;
    const double b = set.model == "simplest" ? 1.0 : 1.0 - set.p[2];
    ASSERT_TRUE(walkers::biped_search_region(set.p[0], b, r)) << label;
    const double th = ref.x[0], rate = -ref.x[2] / th, swing = ref.x[3] / th;
    EXPECT_TRUE(r.theta_lo <= th && th <= r.theta_hi) << label << ": theta_st " << th;
    EXPECT_TRUE(r.rate_lo <= rate && rate <= r.rate_hi) << label << ": rate ratio " << rate;
    EXPECT_TRUE(r.swing_lo <= swing && swing <= r.swing_hi) << label << ": swing ratio " << swing;
  }

  for (const Gait& g : search.gaits) {
    EXPECT_LT(g.residual, ShootingOptions{}.verify_tolerance) << label << ": verified";
    const StepResult step = simulate_step(*model, g.x, set.p, {});
    ASSERT_TRUE(step.completed()) << label;
    EXPECT_EQ(static_cast<int>(step.events.size()), model->info().phase_count())
        << label << ": one heel strike per step";
    EXPECT_EQ(not_a_heel_strike(set.model, step.events.back().x_minus, set.p), "")
        << label << " T = " << g.period;
    EXPECT_LT(g.x[2], 0.0) << label << ": walking forward after the impact";
  }
}

// The guess is the question, from further off: guesses 1% off every single-swing reference
// gait (angle and rates alike, on the section). Ipopt's anchoring (the square solve where
// the guess's Newton step predicts the gait, else the two-stage solve) must keep the reach
// measured when anchoring came in (170 of 173; the square solve alone reached 152), and
// Newton its 172. The misses have a neighbouring gait within 6% in period.
TEST(SweepReach, NewtonAndIpoptFromOnePercentOff) {
  int gaits = 0, newton_reached = 0, ipopt_reached = 0, square_taken = 0;
  for (const ReferenceSet& set : reference()) {
    const auto model = builtin(set.model);
    for (const ReferenceGait& ref : set.gaits) {
      if (ref.legs_pass != 1) continue;
      ++gaits;
      Eigen::VectorXd guess = ref.x;
      guess[0] *= 1.01;
      guess[2] *= 0.99;
      guess[3] += 0.01 * std::abs(ref.x[2]);
      ASSERT_TRUE(model->complete_section_state(guess.data(), set.p.data())) << describe(set);
      const FixedPointResult newton = find_fixed_point_newton(*model, guess, set.p, {}, {});
      newton_reached += newton.converged() && (newton.x - ref.x).lpNorm<Eigen::Infinity>() < kSameGait;
      const ShootingResult ipopt = solve_gait_multiple_shooting(*model, guess, set.p, {}, {});
      ipopt_reached += ipopt.converged() && (ipopt.x - ref.x).lpNorm<Eigen::Infinity>() < kSameGait;
      square_taken += ipopt.message.find("square solve (Newton") != std::string::npos;
    }
  }
  EXPECT_EQ(gaits, 173);
  EXPECT_GE(newton_reached, 172);
  EXPECT_GE(ipopt_reached, 170);
  std::cout << "from 1% off " << gaits << " gaits: Newton reached " << newton_reached
            << ", Ipopt " << ipopt_reached << " (square solve accepted for " << square_taken
            << ")\n";
}

INSTANTIATE_TEST_SUITE_P(Sets, SweepReference,
                         ::testing::Range(0, reference_count()));

TEST(SweepReferenceFile, CoversEveryWalkerWithUnequalSoles) {
  int flat_unequal = 0, sets = 0;
  std::map<std::string, int> per_model;
  for (const ReferenceSet& s : reference()) {
    ++sets;
    ++per_model[s.model];
    flat_unequal += s.model == "flat" && s.p[3] != s.p[4];
  }
  EXPECT_GE(sets, 100);
  for (const char* m : {"simplest", "compass", "curved", "flat"}) EXPECT_GE(per_model[m], 10) << m;
  EXPECT_GE(flat_unequal, 10);
}

}  // namespace
}  // namespace gaitcycle::testing
