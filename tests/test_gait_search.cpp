// Gaits without a hand-made guess: the global search finds both period-one gaits wherever
// they exist (checked against solutions from known guesses), reports "no gait" where none
// can exist, is reproducible for a seed; and the paper's IVP route, as printed and as fixed.

#include "gaitcycle/autodiff_model.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/warm_start.hpp"
#include "simplest_walker.hpp"
#include "test_support.hpp"

namespace gaitcycle::testing {
namespace {

// Both routes end in a verified solve at integration tolerance 1e-10.
constexpr double kSameGait = 1e-8;

SearchResult search(const std::string& model, const Eigen::VectorXd& p, SearchOptions options = {}) {
  return find_all_gaits(*builtin(model), p, options, ShootingOptions{}, IntegratorOptions{});
}

// The gait Newton finds from a guess near it.
Eigen::VectorXd known(const std::string& model, const Eigen::VectorXd& guess, const Eigen::VectorXd& p) {
  const auto fp = find_fixed_point_newton(*builtin(model), guess, p, {}, {});
  EXPECT_TRUE(fp.converged()) << fp.message;
  return fp.x;
}

// Expects the search's single-swing gaits to be exactly the given two (by period: short,
// then long) and, of them, only the long one stable unless `long_stable` is false. Any
// further gaits must be multi-swing ones (the swing leg swinging back and forth).
void expect_two_gaits(const SearchResult& r, const std::string& model, const Eigen::VectorXd& p,
                      const Eigen::VectorXd& shorter, const Eigen::VectorXd& longer,
                      bool long_stable, const std::string& label) {
  std::vector<const Gait*> single;
  for (const Gait& g : r.gaits) {
    const int passes = legs_pass(*builtin(model), g.x, p);
    if (passes == 1)
      single.push_back(&g);
    else
      EXPECT_GE(passes, 3) << label << ": a gait whose legs pass " << passes << " times";
  }
  ASSERT_EQ(single.size(), 2u) << label << ": " << r.message;
  EXPECT_TRUE(matrices_near(single[0]->x, shorter, kSameGait)) << label;
  EXPECT_TRUE(matrices_near(single[1]->x, longer, kSameGait)) << label;
  EXPECT_FALSE(single[0]->stability.stable) << label;
  EXPECT_EQ(single[1]->stability.stable, long_stable) << label;
  EXPECT_LT(single[0]->period, single[1]->period) << label;
}

Eigen::VectorXd section(double th, double thd, double phd) { return vec({th, 2 * th, thd, phd}); }

TEST(GaitSearch, SimplestWalkerAtThreeSlopes) {
  // Guesses near the short and long gaits (found by hand, 1e-3 away).
  struct Slope {
    double gamma;
    Eigen::VectorXd shorter, longer;
  };
  for (const Slope& s : {Slope{0.004, section(0.1488, -0.1588, -0.007), section(0.1534, -0.1561, -0.0073)},
                         Slope{0.009, section(0.1939, -0.2039, -0.0151), section(0.2003, -0.1998, -0.0158)},
                         Slope{0.015, section(0.2288, -0.2369, -0.0244), section(0.2367, -0.2315, -0.0255)}}) {
    const Eigen::VectorXd p = vec({s.gamma});
    expect_two_gaits(search("simplest", p), "simplest", p, known("simplest", s.shorter, p),
                     known("simplest", s.longer, p), true, "slope " + std::to_string(s.gamma));
  }
}

TEST(GaitSearch, CompassGaitOfGoswami) {
  const Eigen::VectorXd p = vec({0.0523598775598299, 0.5, 0.5});
  expect_two_gaits(search("compass", p), "compass", p, known("compass", vec({0.257, 0.514, -0.3865, -0.159}), p),
                   known("compass", vec({0.271, 0.542, -0.349, -0.228}), p), true, "goswami");
}

TEST(GaitSearch, TableOneCurvedAndFlatFeet) {
  const ModelRegistry registry = walkers::builtin_registry();
  for (const char* feet : {"curved", "flat", "curved_heavy", "flat_heavy"}) {
    auto load = [&](const char* tag) {
      return load_problem_file(std::string(GAITCYCLE_PROBLEMS) + "/table1_" + feet + "_" + tag + ".json",
                               registry);
    };
    const Problem shorter = load("short"), longer = load("long");
    const auto s = find_fixed_point_newton(*shorter.model, *shorter.guess_state, shorter.params, {}, {});
    const auto l = find_fixed_point_newton(*longer.model, *longer.guess_state, longer.params, {}, {});
    ASSERT_TRUE(s.converged() && l.converged()) << feet;
    expect_two_gaits(find_all_gaits(*longer.model, longer.params, {}, {}, {}), longer.model->info().name,
                     longer.params, s.x, l.x, true, feet);
  }
}

TEST(GaitSearch, NoGaitUphill) {
  // Gravity cannot supply the energy the impacts take: nothing may come back as a gait, and
  // the walkers' search region is empty there (it scales with the energy supplied).
  const SearchResult r = search("simplest", vec({-0.01}));
  EXPECT_TRUE(r.gaits.empty());
  EXPECT_EQ(r.message.rfind("no passive gait exists at these parameters (for the walkers: a level "
                            "or uphill slope",
                            0),
            0u)
      << r.message;
  // In a box the user gives, the search does look (and still finds nothing).
  SearchOptions box;
  box.lower = {0.02, 0.04, -1.0, -0.6};
  box.upper = {0.5, 1.0, -0.02, 0.6};
  const SearchResult in_box = search("simplest", vec({-0.01}), box);
  EXPECT_TRUE(in_box.gaits.empty());
  EXPECT_GT(in_box.map_evaluations, 1000);
}

TEST(GaitSearch, LongGaitPastPeriodDoublingIsFoundUnstable) {
  // literature.md: the long gait loses stability by period doubling near slope 0.015.
  const Eigen::VectorXd p = vec({0.017});
  const SearchResult r = search("simplest", p);
  expect_two_gaits(r, "simplest", p, known("simplest", section(0.2381, -0.2455, -0.0273), p),
                   known("simplest", section(0.2466, -0.2397, -0.0286), p), false, "0.017");
  EXPECT_LT(r.gaits[1].stability.section_multipliers[0].real(), -1.0) << "a multiplier past -1";
}

TEST(GaitSearch, StronglyUnstableFlatGaitWithEverySeed) {
  // Flat feet with both gaits unstable: the short one (T = 2.7595, |mu| = 11.2) lies next
  // to the long one in the region. With 200 evaluations per local search, seeds 1 and 6
  // stopped BOBYQA short of it and Newton ran on to the long gait; now every seed finds
  // both. The reference is Newton's from a state near each (no search involved).
  const Eigen::VectorXd p = vec({0.0179, 0, 0, 0.0077, 0.0779});
  const Eigen::VectorXd short_gait = known("flat", vec({0.23734, 0.55719, -0.27437, -0.04038}), p);
  const Eigen::VectorXd long_gait = known("flat", vec({0.26025, 0.60189, -0.25694, -0.04403}), p);
  for (unsigned seed = 1; seed <= 10; ++seed) {
    SearchOptions options;
    options.seed = seed;
    const SearchResult r = search("flat", p, options);
    bool found_short = false, found_long = false;
    for (const Gait& g : r.gaits) {
      found_short = found_short || (g.x - short_gait).lpNorm<Eigen::Infinity>() < kSameGait;
      found_long = found_long || (g.x - long_gait).lpNorm<Eigen::Infinity>() < kSameGait;
    }
    EXPECT_TRUE(found_short) << "seed " << seed << ": " << r.message;
    EXPECT_TRUE(found_long) << "seed " << seed << ": " << r.message;
  }
}

TEST(GaitSearch, SeedMakesItReproducible) {
  SearchOptions a;
  a.seed = 7;
  const SearchResult first = search("simplest", vec({0.009}), a), again = search("simplest", vec({0.009}), a);
  EXPECT_EQ(first.map_evaluations, again.map_evaluations);
  ASSERT_EQ(first.gaits.size(), again.gaits.size());
  for (std::size_t i = 0; i < first.gaits.size(); ++i)
    EXPECT_TRUE(matrices_near(first.gaits[i].x, again.gaits[i].x, 0.0));
  SearchOptions b;
  b.seed = 8;  // other start points, the same two gaits
  const SearchResult other = search("simplest", vec({0.009}), b);
  EXPECT_NE(other.map_evaluations, first.map_evaluations);
  ASSERT_EQ(other.gaits.size(), 2u);
  EXPECT_TRUE(matrices_near(other.gaits[1].x, first.gaits[1].x, kSameGait));
}

TEST(GaitSearch, ThreadCountDoesNotChangeTheResult) {
  // The starts run on the search's threads and are merged in start order: one thread and
  // three (more than this machine's cores, so that starts finish out of order) give the
  // same gaits bit for bit and the same statistics.
  SearchOptions one, three;
  one.threads = 1;
  three.threads = 3;
  for (const char* model : {"simplest", "flat"}) {
    const Eigen::VectorXd p = std::string(model) == "flat" ? vec({0.001, 0.0, 0.0, 1e-4, 1e-4})
                                                           : vec({0.009});
    const SearchResult a = search(model, p, one), b = search(model, p, three);
    EXPECT_EQ(a.map_evaluations, b.map_evaluations) << model;
    EXPECT_EQ(a.falls, b.falls) << model;
    EXPECT_EQ(a.newton_starts, b.newton_starts) << model;
    EXPECT_EQ(a.local_searches, b.local_searches) << model;
    EXPECT_EQ(a.candidates, b.candidates) << model;
    EXPECT_EQ(a.polished, b.polished) << model;
    ASSERT_EQ(a.gaits.size(), b.gaits.size()) << model;
    for (std::size_t i = 0; i < a.gaits.size(); ++i) {
      EXPECT_TRUE(matrices_near(a.gaits[i].x, b.gaits[i].x, 0.0)) << model << " gait " << i;
      EXPECT_EQ(a.gaits[i].period, b.gaits[i].period) << model << " gait " << i;
    }
  }
}

TEST(GaitSearch, OptionsAreChecked) {
  SearchOptions bad;
  bad.lower = {0.0, 0.0, 0.0};
  bad.upper = {1.0, 1.0, 1.0};
  EXPECT_THROW(search("simplest", vec({0.009}), bad), InvalidInput);
  EXPECT_THROW(parse_search_algorithm("annealing"), InvalidInput);
  SearchOptions negative_threads;
  negative_threads.threads = -1;
  EXPECT_THROW(search("simplest", vec({0.009}), negative_threads), InvalidInput);
  const rimless::RimlessWheelModel wheel;  // no default box
  EXPECT_THROW(find_all_gaits(wheel, vec({0.08, 0.4}), {}, {}, {}), InvalidInput);
}

// Appendix B's event as printed: cos(theta) - cos(phi) - theta, direction -1.
struct PrintedCollision1 : walkers::SimplestWalker {
  template <class T>
  static T warm_start_guard(int, const State<T>& x, const Params<T>&) {
    using std::cos;
    return cos(x[0]) - cos(x[1]) - x[0];
  }
};

TEST(IvpWarmStart, AsPrintedTheWalkerFallsBeforeAnyEvent) {
  const AutoDiffModel<PrintedCollision1> printed;
  for (double gamma : {0.004, 0.009, 0.015}) {
    const IvpWarmStart w = ivp_warm_start(printed, vec({gamma}), {}, {});
    EXPECT_FALSE(w.ok);
    EXPECT_EQ(w.events, 0) << w.message;
    EXPECT_NE(w.message.find("fell forward"), std::string::npos) << w.message;
  }
}

TEST(IvpWarmStart, WithTheSwingFootHeightItSettlesAndLeadsToAGait) {
  // The paper's eq. (10) as the event: the walk settles to a scuff cycle; from its last
  // state and the paper's period guess pi, the shooting NLP reaches a true gait. Which one
  // depends on the slope (see README).
  const auto model = builtin("simplest");
  struct Case {
    double gamma;
    double expected_theta;
  };
  for (const Case& c : {Case{0.004, 0.14877839}, Case{0.009, 0.20031090}, Case{0.015, 0.22875695}}) {
    const IvpWarmStart w = ivp_warm_start(*model, vec({c.gamma}), {}, {});
    ASSERT_TRUE(w.ok) << w.message;
    EXPECT_EQ(w.events, 50);
    EXPECT_LT(w.settling, 1e-4) << "settled";
    EXPECT_NEAR(w.last_cycle, 1.7, 0.05) << "a scuff cycle, not a step";
    // As the paper's bvp4c: the square problem from the settled state, not anchored to it
    // (pi is bvp4c's starting value, not a period asked for).
    ShootingOptions square;
    square.anchor_to_guess = false;
    const auto r = solve_gait_multiple_shooting(*model, w.state, w.period, vec({c.gamma}), square, {});
    ASSERT_TRUE(r.converged()) << r.message;
    EXPECT_NEAR(r.x[0], c.expected_theta, 1e-7) << "slope " << c.gamma;
  }
  const rimless::RimlessWheelModel wheel;  // no warm-start event
  EXPECT_THROW(ivp_warm_start(wheel, vec({0.08, 0.4}), {}, {}), InvalidInput);
}

TEST(IvpWarmStart, WhereTheWalkDoesNotSettleItSaysSo) {
  // Heavier legs (beta = 0.5, a = 0.5): from the paper's start the walker falls during the
  // IVP walk; that is a failed warm start, not a guess.
  const IvpWarmStart w = ivp_warm_start(*builtin("compass"), vec({0.009, 0.5, 0.5}), {}, {});
  EXPECT_FALSE(w.ok);
  EXPECT_NE(w.message.find("did not settle"), std::string::npos) << w.message;
  // The compass with beta = 0 uses the impact on the section as its jump, like Garcia's.
  const IvpWarmStart limit = ivp_warm_start(*builtin("compass"), vec({0.009, 0.0, 0.0}), {}, {});
  const IvpWarmStart garcia = ivp_warm_start(*builtin("simplest"), vec({0.009}), {}, {});
  ASSERT_TRUE(limit.ok && garcia.ok);
  EXPECT_TRUE(matrices_near(limit.state, garcia.state, 1e-9));
}

}  // namespace
}  // namespace gaitcycle::testing
