// NLopt stays in this file.

#include "gaitcycle/gait_search.hpp"

#include <algorithm>
#include <boost/random/sobol.hpp>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <thread>

#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/newton.hpp"
#include "limits.hpp"
#include "shooting_anchored.hpp"
#include "work_pool.hpp"

namespace gaitcycle {
namespace {

// Candidates this close (max norm) to one whose polish failed are not polished again.
constexpr double kNearFailedPolish = 1e-4;
// Ipopt iterations for a polish: from a candidate next to a gait it converges in under 10.
constexpr int kPolishIterations = 25;

// The region searched: the unit cube [0, 1]^d mapped onto section states, either by the
// model's own map (HybridModel::search_point) or linearly onto a box of the coordinates the
// section leaves free, the others completed by the model.
class SearchSpace {
 public:
  SearchSpace(const HybridModel& model, const Eigen::VectorXd& p, std::vector<double> lower,
              std::vector<double> upper)
      : model_(model), p_(p), lower_(std::move(lower)), upper_(std::move(upper)) {
    const ModelInfo& info = model.info();
    for (int i = 0; i < info.state_dim(); ++i)
      if (std::find(info.section_dependent.begin(), info.section_dependent.end(), i) ==
          info.section_dependent.end())
        free_.push_back(i);
  }
  /// The model's own region.
  SearchSpace(const HybridModel& model, const Eigen::VectorXd& p) : model_(model), p_(p), own_(true) {}

  int dimension() const { return own_ ? model_.search_dimension() : static_cast<int>(free_.size()); }

  bool state(const double* u, Eigen::VectorXd& x) const {
    x.resize(model_.info().state_dim());
    if (own_) return model_.search_point(u, p_.data(), x.data());
    for (int i = 0; i < x.size(); ++i) x[i] = 0.5 * (lower_[i] + upper_[i]);
    for (std::size_t k = 0; k < free_.size(); ++k) {
      const int i = free_[k];
      x[i] = lower_[i] + (upper_[i] - lower_[i]) * u[k];
    }
    return model_.complete_section_state(x.data(), p_.data());
  }

 private:
  const HybridModel& model_;
  const Eigen::VectorXd& p_;
  std::vector<double> lower_, upper_;
  std::vector<int> free_;
  bool own_ = false;
};

// Squared periodicity defect of the step map at the state u maps to, with a penalty for
// steps that fail: more than any real defect (states live in the region), less the longer
// the step lasted, so that a local search is led toward walking; points with no state
// score more than any fall.
class Defect {
 public:
  Defect(const HybridModel& model, const SearchSpace& space, const Eigen::VectorXd& p,
         const IntegratorOptions& integrator)
      : model_(model), space_(space), p_(p), integrator_(integrator) {}

  double operator()(const double* u) {
    ++evaluations;
    if (!space_.state(u, x_)) {
      ++falls;
      return 3 * kFallPenalty;
    }
    const StepResult step = simulate_step(model_, x_, p_, integrator_);
    if (!step.completed()) {
      ++falls;
      return kFallPenalty * (1.0 + 1.0 / (1.0 + step.failure_time));
    }
    return (step.x_end - x_).squaredNorm();
  }

  /// operator() for NLopt, whose C++ wrapper would turn any exception into its own
  /// failure: a model's exception is kept here (and NLopt stopped) for rethrow_model_error.
  double from_nlopt(const double* u) {
    try {
      return (*this)(u);
    } catch (...) {
      if (!model_error_) model_error_ = std::current_exception();
      throw nlopt::forced_stop();
    }
  }
  /// After an NLopt run: the model's exception, if it threw one, reaches the caller.
  void rethrow_model_error() const {
    if (model_error_) std::rethrow_exception(model_error_);
  }

  int evaluations = 0;
  int falls = 0;
  static constexpr double kFallPenalty = 1e2;

 private:
  const HybridModel& model_;
  const SearchSpace& space_;
  const Eigen::VectorXd& p_;
  const IntegratorOptions& integrator_;
  Eigen::VectorXd x_;
  std::exception_ptr model_error_;
};

// Whether there is a region to search: the box the user gave, else the model's own, else
// its static box (region_of makes it).
bool has_region(const HybridModel& model, const SearchOptions& options) {
  const ModelInfo& info = model.info();
  const auto n = static_cast<std::size_t>(info.state_dim());
  if (!options.lower.empty() || model.search_dimension() == 0)
    return (options.lower.empty() ? info.search_lower : options.lower).size() == n &&
           (options.upper.empty() ? info.search_upper : options.upper).size() == n;
  return true;
}

SearchSpace region_of(const HybridModel& model, const Eigen::VectorXd& p, const SearchOptions& options) {
  if (options.lower.empty() && model.search_dimension() > 0) return SearchSpace(model, p);
  const ModelInfo& info = model.info();
  return SearchSpace(model, p, options.lower.empty() ? info.search_lower : options.lower,
                     options.upper.empty() ? info.search_upper : options.upper);
}

// Whether any point of the region maps to a state: its centre, else the first 64 Sobol
// points (a region with states fills a good part of the cube).
bool holds_states(const SearchSpace& space) {
  const int d = space.dimension();
  Eigen::VectorXd x;
  const std::vector<double> centre(d, 0.5);
  if (d == 0 || space.state(centre.data(), x)) return true;
  boost::random::sobol probe(static_cast<std::size_t>(d));
  const double scale = std::ldexp(1.0, -64);
  for (int s = 0; s < 64; ++s) {
    std::vector<double> u(d);
    for (int i = 0; i < d; ++i) u[i] = static_cast<double>(probe()) * scale;
    if (space.state(u.data(), x)) return true;
  }
  return false;
}

double nlopt_objective(unsigned, const double* z, double*, void* data) {
  return static_cast<Defect*>(data)->from_nlopt(z);
}

// One local minimisation from z (in place); returns the defect at the end.
double local_search(nlopt::algorithm algorithm, Defect& defect, const std::vector<double>& lower,
                    const std::vector<double>& upper, int evaluations, std::vector<double>& z) {
  nlopt::opt opt(algorithm, static_cast<unsigned>(z.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(nlopt_objective, &defect);
  opt.set_maxeval(evaluations);
  opt.set_xtol_abs(1e-10);
  opt.set_ftol_abs(1e-16);
  // Initial trust region / simplex: a tenth of the box.
  std::vector<double> step(z.size());
  for (std::size_t i = 0; i < z.size(); ++i) step[i] = 0.1 * (upper[i] - lower[i]);
  opt.set_initial_step(step);
  double value = std::numeric_limits<double>::infinity();
  try {
    opt.optimize(z, value);
  } catch (const std::exception&) {
    defect.rethrow_model_error();
    // NLopt's roundoff-limited and forced stops still leave its best point in z.
    value = defect(z.data());
  }
  return value;
}

// SearchOptions::threads, 0 resolved to the hardware's.
int search_threads(const SearchOptions& options) {
  if (options.threads > 0) return options.threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

const char* to_string(SearchAlgorithm algorithm) {
  switch (algorithm) {
    case SearchAlgorithm::kMultistartBobyqa: return "multistart-bobyqa";
    case SearchAlgorithm::kMultistartNelderMead: return "multistart-neldermead";
    case SearchAlgorithm::kMlsl: return "mlsl";
    case SearchAlgorithm::kCrs2: return "crs2";
  }
  return "unknown";
}

SearchAlgorithm parse_search_algorithm(const std::string& name) {
  for (SearchAlgorithm a : {SearchAlgorithm::kMultistartBobyqa, SearchAlgorithm::kMultistartNelderMead,
                            SearchAlgorithm::kMlsl, SearchAlgorithm::kCrs2})
    if (name == to_string(a)) return a;
  throw InvalidInput("search algorithm '" + name +
                     "': accepted: multistart-bobyqa, multistart-neldermead, mlsl, crs2");
}

void SearchOptions::validate(int state_dim) const {
  if (lower.size() != upper.size() ||
      (!lower.empty() && static_cast<int>(lower.size()) != state_dim))
    schema::reject("search.lower", std::to_string(lower.size()) + " numbers",
                   std::to_string(state_dim) + " numbers, as many as search.upper (" +
                       std::to_string(upper.size()) + "), or both empty");
  for (std::size_t i = 0; i < lower.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    schema::check("search.lower" + at, lower[i], schema::RealRule{});
    schema::check("search.upper" + at, upper[i], schema::RealRule{});
    if (!(lower[i] < upper[i]))
      schema::reject("search.lower" + at, format_number(lower[i]),
                     "< search.upper" + at + " (" + format_number(upper[i]) + ")");
  }
  using schema::check;
  check("search.starts", std::int64_t{starts}, limits::kSearchStarts);
  check("search.threads", std::int64_t{threads}, limits::kSearchThreads);
  check("search.local_evaluations", std::int64_t{local_evaluations}, limits::kLocalEvaluations);
  check("search.global_evaluations", std::int64_t{global_evaluations}, limits::kGlobalEvaluations);
  check("search.candidate_defect", candidate_defect, limits::kCandidateDefect);
  check("search.duplicate_tolerance", duplicate_tolerance, limits::kDuplicateTolerance);
  check("search.max_seconds", max_seconds, limits::kMaxSeconds);
}

bool search_region_holds_states(const HybridModel& model, const Eigen::VectorXd& p,
                                const SearchOptions& options) {
  check_dimensions(model, Eigen::VectorXd::Zero(model.info().state_dim()), p, "search");
  if (!has_region(model, options)) return true;
  return holds_states(region_of(model, p, options));
}

SearchResult find_all_gaits(const HybridModel& model, const Eigen::VectorXd& p,
                            const SearchOptions& options, const ShootingOptions& polish,
                            const IntegratorOptions& integrator) {
  const ModelInfo& info = model.info();
  const int n = info.state_dim();
  options.validate(n);
  integrator.validate();
  check_dimensions(model, Eigen::VectorXd::Zero(n), p, "search");
  if (!has_region(model, options))
    throw InvalidInput("model '" + info.name +
                       "' has no default search region: give search.lower and search.upper");
  const SearchSpace space = region_of(model, p, options);
  const int d = space.dimension();
  const std::vector<double> unit_lower(d, 0.0), unit_upper(d, 1.0);
  const auto start = std::chrono::steady_clock::now();
  SearchResult result;
  Defect defect(model, space, p, integrator);
  // Whether to stop before the next unit of work (a start, a global evaluation, a polish).
  auto must_stop = [&] {
    if (!result.interrupted && options.should_stop && options.should_stop()) result.interrupted = true;
    if (!result.interrupted && !result.time_limit_reached &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
            options.max_seconds)
      result.time_limit_reached = true;
    return result.interrupted || result.time_limit_reached;
  };
  // A region without states holds no gait: say so instead of searching nothing.
  if (!holds_states(space)) {
    result.message = kEmptySearchRegion;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }

  // Local minima (or, for CRS2, its best point) to polish, with their defects and whether
  // they lie on the region's boundary (a face of the unit cube the searches run in).
  struct Candidate {
    double value;
    Eigen::VectorXd x;
    bool on_boundary;
  };
  std::vector<Candidate> minima;
  auto on_boundary = [](const std::vector<double>& u) {
    return std::any_of(u.begin(), u.end(), [](double c) { return c <= 0.0 || c >= 1.0; });
  };
  auto keep_if_small = [&](const std::vector<double>& u, double value) {
    const double max_defect = std::sqrt(value);  // >= max |P(x) - x|
    Eigen::VectorXd x;
    if (value < Defect::kFallPenalty && max_defect < options.candidate_defect &&
        space.state(u.data(), x))
      minima.push_back({value, x, on_boundary(u)});
  };

  const nlopt::algorithm local = options.algorithm == SearchAlgorithm::kMultistartNelderMead
                                     ? nlopt::LN_NELDERMEAD
                                     : nlopt::LN_BOBYQA;
  switch (options.algorithm) {
    case SearchAlgorithm::kMultistartBobyqa:
    case SearchAlgorithm::kMultistartNelderMead: {
      // Sobol points; the seed picks which block of the sequence.
      boost::random::sobol sobol(static_cast<std::size_t>(d));
      sobol.discard(static_cast<boost::uintmax_t>(options.seed) * options.starts * d);
      const double scale = std::ldexp(1.0, -64);
      NewtonOptions quick;  // from inside a gait's Newton basin, a few steps converge
      quick.max_iterations = 12;
      quick.max_halvings = 6;
      std::vector<std::vector<double>> starts(options.starts, std::vector<double>(d));
      for (std::vector<double>& u : starts)
        for (int i = 0; i < d; ++i) u[i] = static_cast<double>(sobol()) * scale;
      // Each start on its own, on the search's threads (the model is shared, everything
      // else is the start's); the outcomes are merged in start order, so the result is the
      // same for any thread count.
      struct StartOutcome {
        bool newton = false;    // Newton converged from the start itself
        bool searched = false;  // else a local search ran
        bool candidate = false;
        bool on_boundary = false;
        double value = 0.0;
        Eigen::VectorXd x;
        int evaluations = 0, falls = 0;
      };
      std::vector<StartOutcome> outcomes(starts.size());
      // must_stop updates `result`: the workers ask it under a lock.
      std::mutex stop_mutex;
      auto stop_starts = [&] {
        const std::lock_guard<std::mutex> lock(stop_mutex);
        return must_stop();
      };
      detail::run_work_items(options.starts, search_threads(options), stop_starts, [&](long s) {
        StartOutcome& o = outcomes[static_cast<std::size_t>(s)];
        std::vector<double> u = starts[static_cast<std::size_t>(s)];
        // Newton straight from the start first: unstable gaits have small, steep basins
        // in the defect, which a derivative-free descent misses, but Newton does not.
        Eigen::VectorXd x;
        if (space.state(u.data(), x)) {
          const FixedPointResult fp = find_fixed_point_newton(model, x, p, quick, integrator);
          o.evaluations += fp.iterations + 1;
          if (fp.converged()) {
            o.newton = o.candidate = true;
            o.x = fp.x;
            return;
          }
        }
        Defect start_defect(model, space, p, integrator);
        o.value = local_search(local, start_defect, unit_lower, unit_upper,
                               options.local_evaluations, u);
        o.searched = true;
        o.evaluations += start_defect.evaluations;
        o.falls = start_defect.falls;
        o.candidate = o.value < Defect::kFallPenalty &&
                      std::sqrt(o.value) < options.candidate_defect && space.state(u.data(), o.x);
        o.on_boundary = on_boundary(u);
      });
      for (StartOutcome& o : outcomes) {
        result.map_evaluations += o.evaluations;
        result.falls += o.falls;
        result.newton_starts += o.newton;
        result.local_searches += o.searched;
        if (o.candidate) minima.push_back({o.value, std::move(o.x), o.on_boundary});
      }
      break;
    }
    case SearchAlgorithm::kMlsl:
    case SearchAlgorithm::kCrs2: {
      // MLSL and CRS2 draw from NLopt's random generator, seeded here. It is process-global
      // unless NLopt was built with thread-local storage, so another search's srand could
      // land between this one's srand and optimize: one lock across both keeps concurrent
      // searches deterministic (these two algorithms then run one search at a time).
      static std::mutex nlopt_random_mutex;
      const std::lock_guard<std::mutex> lock(nlopt_random_mutex);
      nlopt::srand(options.seed);
      const bool mlsl = options.algorithm == SearchAlgorithm::kMlsl;
      nlopt::opt opt(mlsl ? nlopt::GN_MLSL_LDS : nlopt::GN_CRS2_LM, static_cast<unsigned>(d));
      opt.set_lower_bounds(unit_lower);
      opt.set_upper_bounds(unit_upper);
      opt.set_maxeval(options.global_evaluations);
      // MLSL reports only its best point: record every local minimum it reaches through
      // the objective instead (the local optimiser's converged points).
      struct Recorder {
        Defect* defect;
        std::vector<std::pair<std::vector<double>, double>> points;
        std::function<bool()> must_stop;
      } recorder{&defect, {}, must_stop};
      auto recording = [](unsigned m, const double* z, double*, void* data) {
        auto* r = static_cast<Recorder*>(data);
        if (r->must_stop()) throw nlopt::forced_stop();  // NLopt's C++ wrapper stops cleanly
        const double v = r->defect->from_nlopt(z);
        if (v < 1e-6) {  // keep one point per cluster: nearby points polish to the same gait
          bool near = false;
          for (const auto& [q, qv] : r->points) {
            double dist = 0.0;
            for (unsigned i = 0; i < m; ++i) dist = std::max(dist, std::abs(q[i] - z[i]));
            near = near || dist < 1e-3;
          }
          if (!near) r->points.emplace_back(std::vector<double>(z, z + m), v);
        }
        return v;
      };
      opt.set_min_objective(recording, &recorder);
      if (mlsl) {
        nlopt::opt lo(nlopt::LN_BOBYQA, static_cast<unsigned>(d));
        lo.set_maxeval(options.local_evaluations);
        lo.set_xtol_abs(1e-10);
        opt.set_local_optimizer(lo);
        opt.set_population(static_cast<unsigned>(options.starts));
      }
      std::vector<double> u(d, 0.5);
      double value = std::numeric_limits<double>::infinity();
      try {
        opt.optimize(u, value);
      } catch (const std::exception&) {
        defect.rethrow_model_error();  // else NLopt's own stops: its points are kept
      }
      result.local_searches = 1;
      keep_if_small(u, value);
      for (const auto& [point, v] : recorder.points) keep_if_small(point, v);
      break;
    }
  }
  result.map_evaluations += defect.evaluations;
  result.falls += defect.falls;

  // Polish the best candidates first; candidates next to an accepted gait are skipped.
  // Newton on the step map polishes (its steps are the event simulation's, admissibility
  // included); where it fails, multiple shooting from the candidate's own step.
  std::stable_sort(minima.begin(), minima.end(),
                   [](const Candidate& a, const Candidate& b) { return a.value < b.value; });
  result.candidates = static_cast<int>(minima.size());
  auto known = [&](const Eigen::VectorXd& x, double tolerance) {
    for (const Gait& g : result.gaits)
      if ((g.x - x).lpNorm<Eigen::Infinity>() < tolerance) return true;
    return false;
  };
  // A polish that fails is not repeated next to where it failed: minima of the defect that
  // are not gaits (near a jump of the step map, where the step ends at another event)
  // attract many local searches, and each failed polish costs a full solver run.
  std::vector<Eigen::VectorXd> failed;
  auto hopeless = [&](const Eigen::VectorXd& x) {
    for (const Eigen::VectorXd& f : failed)
      if ((f - x).lpNorm<Eigen::Infinity>() < kNearFailedPolish) return true;
    return false;
  };
  NewtonOptions newton;  // a gait next to a candidate converges in a few iterations
  newton.max_iterations = 20;
  newton.max_halvings = 8;
  ShootingOptions shooting = polish;
  if (std::none_of(shooting.ipopt.begin(), shooting.ipopt.end(),
                   [](const auto& o) { return o.first == "max_iter"; }))
    shooting.ipopt.emplace_back("max_iter", kPolishIterations);
  for (const Candidate& candidate : minima) {
    const Eigen::VectorXd& x0 = candidate.x;
    // Once stopped, only the starts Newton already converged from are kept (sorted first,
    // defect 0): confirming one is a single Newton iteration, any other polish a solve.
    if (candidate.value > 0.0 && must_stop()) break;
    if (known(x0, 1e-5)) {
      ++result.duplicates;
      continue;
    }
    if (hopeless(x0)) {
      ++result.polish_failures;
      continue;
    }
    ++result.polished;
    Eigen::VectorXd x;
    Eigen::MatrixXd dP_dx, basis;
    const FixedPointResult fp = find_fixed_point_newton(model, x0, p, newton, integrator);
    if (fp.converged()) {
      x = fp.x;
      dP_dx = fp.dP_dx;
      basis = fp.section_basis;
    } else if (candidate.on_boundary) {
      // A minimum on the region's boundary that Newton does not turn into a gait is the
      // boundary cutting through a slope of the defect, not a gait inside the region: at
      // the smallest step angle, the defect of the collapse toward a zero-length step
      // (which attracts local searches there, and on which multiple shooting spends its
      // whole iteration budget and fails).
      ++result.polish_failures;
      failed.push_back(x0);
      continue;
    } else {
      const ShootingResult r = detail::solve_gait_anchored(model, x0, p, shooting, integrator);
      if (!r.converged()) {
        ++result.polish_failures;
        failed.push_back(x0);
        continue;
      }
      x = r.x;
      dP_dx = r.dP_dx;
      basis = r.section_basis;
    }
    if (known(x, options.duplicate_tolerance)) {
      ++result.duplicates;
      continue;
    }
    const StepResult step = simulate_step(model, x, p, integrator);
    Gait gait;
    gait.x = x;
    gait.period = step.period;
    gait.phase_durations = step.phase_durations;
    gait.residual = (step.x_end - x).lpNorm<Eigen::Infinity>();
    gait.dP_dx = dP_dx;
    gait.stability = analyze_stability_on_section(dP_dx, basis);
    result.gaits.push_back(std::move(gait));
  }
  std::sort(result.gaits.begin(), result.gaits.end(),
            [](const Gait& a, const Gait& b) { return a.period < b.period; });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string stats = std::to_string(result.local_searches) + " local searches, " +
                            std::to_string(result.map_evaluations) + " step evaluations (" +
                            std::to_string(result.falls) + " fell), " +
                            std::to_string(result.candidates) + " candidates, " +
                            std::to_string(result.polished) + " polished (" +
                            std::to_string(result.polish_failures) + " failed), " +
                            std::to_string(result.duplicates) + " duplicates";
  const std::string stopped =
      result.interrupted ? "interrupted: "
      : result.time_limit_reached
          ? "stopped at the time limit (search.max_seconds = " + format_number(options.max_seconds) + "): "
          : "";
  result.message = stopped +
                   (result.gaits.empty() ? std::string("no period-one gait found: ")
                                         : std::to_string(result.gaits.size()) +
                                               " period-one gait(s) found: ") +
                   stats;
  return result;
}

}  // namespace gaitcycle
