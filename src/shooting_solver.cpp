// Ipopt behind the multiple-shooting NLP. Ipopt's headers stay in this file.

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <exception>
#include <limits>
#include <optional>
#include <mutex>

#include <sstream>

#include "echo.hpp"
#include "format.hpp"
#include "gaitcycle/errors.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/guess_check.hpp"
#include "gaitcycle/newton.hpp"
#include "ipopt_clock.hpp"
#include "limits.hpp"
#include "shooting_anchored.hpp"

namespace gaitcycle {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Ipopt's bound for "no bound" (nlp_lower_bound_inf / nlp_upper_bound_inf defaults).
constexpr double kIpoptInfinity = 1e19;

class ShootingTnlp : public Ipopt::TNLP {
 public:
  ShootingTnlp(const MultipleShootingProblem& problem, Eigen::VectorXd start)
      : problem_(&problem), start_(std::move(start)), z_(start_) {}

  /// The next solve's problem (of the same structure: see IpoptCache) and start point;
  /// the buffers of the last one are kept.
  void reset(const MultipleShootingProblem& problem, const Eigen::VectorXd& start) {
    problem_ = &problem;
    start_ = start;
    z_ = start_;
    valid_ = false;
    error_.clear();
    model_error_ = nullptr;
    violation_ = 0.0;
    iterations_ = 0;
    time_limit_reached_ = false;
    iteration_limit_reached_ = false;
  }

  /// When this run must stop: the solve's wall-clock deadline (Ipopt's max_cpu_time,
  /// enforced here: Ipopt 3.11 counts it from the first solve of an application, so a
  /// kept one would stop every solve once that long after its first), and an iteration
  /// cap of gaitcycle's own below the user's max_iter.
  void set_limits(std::chrono::steady_clock::time_point deadline, int max_iterations) {
    deadline_ = deadline;
    max_iterations_ = max_iterations;
  }
  bool time_limit_reached() const { return time_limit_reached_; }
  bool iteration_limit_reached() const { return iteration_limit_reached_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem().variable_count();
    m = problem().constraint_count();
    nnz_jac_g = static_cast<Index>(problem().jacobian_rows().size());
    nnz_h_lag = problem().has_objective() ? hessian_count() : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    problem().bounds(lower_, upper_);
    for (Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(lower_[i]) ? lower_[i] : -kIpoptInfinity;
      x_u[i] = std::isfinite(upper_[i]) ? upper_[i] : kIpoptInfinity;
    }
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 0.0);
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) std::copy(start_.data(), start_.data() + n, x);
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj_value) override {
    obj_value = problem().objective(point(n, x));
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    problem().objective_gradient(point(n, x), gradient_);
    std::copy(gradient_.data(), gradient_.data() + n, grad_f);
    return true;
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    if (!update(n, x, new_x)) return false;
    std::copy(c_.data(), c_.data() + m, g);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override {
    if (!values) {
      for (Index k = 0; k < nele_jac; ++k) {
        iRow[k] = problem().jacobian_rows()[k];
        jCol[k] = problem().jacobian_cols()[k];
      }
      return true;
    }
    if (!update(n, x, new_x)) return false;
    std::copy(jac_.begin(), jac_.end(), values);
    return true;
  }

  // Hessian of the objective only: the constraints' curvature sum(lambda_i H_i) is left
  // out (it vanishes at a feasible point of the square problem without objective).
  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    const int n = problem().state_dim(), K = problem().phases();
    const auto& ref = problem().reference();
    Index k = 0;
    auto entry = [&](int r, int c, double v) {
      if (values)
        values[k] = obj_factor * v;
      else
        iRow[k] = r, jCol[k] = c;
      ++k;
    };
    if (ref.state)
      for (int i = 0; i < n; ++i) entry(i, i, ref.weight);
    if (ref.period)
      for (int a = 0; a < K; ++a)
        for (int b = 0; b <= a; ++b)
          entry(problem().duration_index(a), problem().duration_index(b), ref.weight);
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number* g, const Number*, Number,
                         const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities*) override {
    z_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    violation_ = m > 0 ? Eigen::Map<const Eigen::VectorXd>(g, m).lpNorm<Eigen::Infinity>() : 0.0;
    iterations_ = ip_data ? ip_data->iter_count() : 0;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iteration, Number, Number, Number,
                             Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (model_error_) return false;
    // Called before each iteration's convergence test: the cap stops only a run that has
    // taken max_iterations_ iterations without converging.
    iteration_limit_reached_ = iteration > max_iterations_;
    time_limit_reached_ = std::chrono::steady_clock::now() > deadline_;
    return !(time_limit_reached_ || iteration_limit_reached_);
  }

  /// The exception a model threw during the solve, if any.
  std::exception_ptr model_error() const { return model_error_; }
  const Eigen::VectorXd& solution() const { return z_; }
  double violation() const { return violation_; }
  int iterations() const { return iterations_; }
  const std::string& last_error() const { return error_; }

 private:
  const MultipleShootingProblem& problem() const { return *problem_; }

  Index hessian_count() const {
    const auto& ref = problem().reference();
    const int K = problem().phases();
    return (ref.state ? problem().state_dim() : 0) + (ref.period ? K * (K + 1) / 2 : 0);
  }

  // x as the problem's z, in a buffer kept across calls.
  const Eigen::VectorXd& point(Index n, const Number* x) {
    point_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    return point_;
  }

  // One integration with sensitivities per new point serves both g and its Jacobian.
  bool update(Index n, const Number* x, bool new_x) {
    if (!new_x && valid_) return true;
    jac_.resize(problem().jacobian_rows().size());
    try {
      valid_ = problem().evaluate(point(n, x), c_, jac_.data(), &error_);
    } catch (...) {
      // Ipopt would report a model's exception as its own failure: keep it, stop Ipopt
      // (intermediate_callback) and rethrow it to the caller after the solve.
      if (!model_error_) model_error_ = std::current_exception();
      valid_ = false;
    }
    return valid_;
  }

  const MultipleShootingProblem* problem_;
  Eigen::VectorXd start_, z_, c_, point_, gradient_, lower_, upper_;
  std::vector<double> jac_;
  bool valid_ = false;
  std::string error_;
  std::exception_ptr model_error_;
  double violation_ = 0.0;
  int iterations_ = 0;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  int max_iterations_ = std::numeric_limits<int>::max();
  bool time_limit_reached_ = false;
  bool iteration_limit_reached_ = false;
};

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

// The text of an option's value, for messages.
std::string value_text(const IpoptOptionValue& value) {
  if (const int* i = std::get_if<int>(&value)) return std::to_string(*i);
  if (const double* d = std::get_if<double>(&value)) return format_number(*d);
  return echo_text(std::get<std::string>(value));
}

// Sets one option; false if Ipopt rejects it (it says why on its error journal).
bool set_option(Ipopt::OptionsList& list, const std::string& name, const IpoptOptionValue& value) {
  if (const int* i = std::get_if<int>(&value))
    // Ipopt is strict about types: an integer given for a numeric option is fine too.
    return list.SetIntegerValue(name, *i) || list.SetNumericValue(name, *i);
  if (const double* d = std::get_if<double>(&value)) return list.SetNumericValue(name, *d);
  return list.SetStringValue(name, std::get<std::string>(value));
}

// What bounds one Ipopt run of a solve: the solve's wall-clock deadline (all its runs
// together) and, for a run that is only worth its cost when quick, an iteration cap.
struct RunLimits {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  int max_iterations = std::numeric_limits<int>::max();
};

// What one Ipopt run returns.
struct IpoptRun {
  std::string status;
  bool ok = false;
  Eigen::VectorXd z;
  double violation = 0.0;
  int iterations = 0;
  std::string error;  // last integration failure, if any
  bool succeeded() const { return ok; }
};

// Debian's Ipopt solves with the sequential MUMPS (libdmumps_seq), which is not reentrant:
// its Fortran modules keep global state (two concurrent solves crash: segfaults in MUMPS,
// "double free", "Fortran runtime error ... load_flops"). One process-wide lock is held
// across every use of an application (the kept ones, ipopt_cache, included), so
// concurrent Ipopt solves run one at a time (the callbacks' integrations included);
// Newton and the rest take no lock.
std::mutex& ipopt_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Ipopt's error messages, kept in a string. Not Ipopt's StreamJournal: that formats each
// message with vsprintf into a fixed buffer, which a 5 MB option name or value (echoed in
// "Tried to set Option: ...") overflowed (a segfault found by the hostile-input check).
class ErrorsJournal : public Ipopt::Journal {
 public:
  ErrorsJournal() : Ipopt::Journal("gaitcycle_errors", Ipopt::J_ERROR) {}
  const std::string& text() const { return text_; }
  void clear() { text_.clear(); }

 private:
  // Enough for every message Ipopt has; the rest of a longer one is dropped.
  static constexpr std::size_t kMaxBytes = 1 << 16;
  void PrintImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* str) override {
    append(str, std::strlen(str));
  }
  void PrintfImpl(Ipopt::EJournalCategory, Ipopt::EJournalLevel, const char* format, va_list ap) override {
    char buffer[4096];
    va_list copy;
    va_copy(copy, ap);
    const int needed = std::vsnprintf(buffer, sizeof buffer, format, copy);
    va_end(copy);
    if (needed < 0) return;
    if (static_cast<std::size_t>(needed) < sizeof buffer) return append(buffer, static_cast<std::size_t>(needed));
    std::string big(static_cast<std::size_t>(needed) + 1, '\0');
    std::vsnprintf(big.data(), big.size(), format, ap);
    append(big.data(), static_cast<std::size_t>(needed));
  }
  void FlushBufferImpl() override {}
  void append(const char* text, std::size_t size) {
    if (text_.size() < kMaxBytes) text_.append(text, std::min(size, kMaxBytes - text_.size()));
  }
  std::string text_;
};

// An IpoptApplication that never writes to standard output: its console journal (what
// print_level > 0 shows) goes to standard error, so --json output stays parseable, and its
// error messages are also kept in `errors`, for the message when it rejects an option.
// Its clones share the journalist, and so both journals.
class QuietIpopt {
 public:
  explicit QuietIpopt(bool console) : app_(new Ipopt::IpoptApplication(/*create_console_out=*/false)) {
    if (console) app_->Jnlst()->AddFileJournal("console", "stderr", Ipopt::J_ITERSUMMARY);
    errors_ = new ErrorsJournal;
    app_->Jnlst()->AddJournal(Ipopt::GetRawPtr(errors_));
  }
  Ipopt::IpoptApplication& operator*() { return *app_; }
  Ipopt::IpoptApplication* operator->() { return Ipopt::GetRawPtr(app_); }
  Ipopt::SmartPtr<Ipopt::IpoptApplication>& app() { return app_; }
  void clear_errors() { errors_->clear(); }
  /// Ipopt's error messages so far, on one line, bounded.
  std::string errors() const {
    std::string text = errors_->text();
    // "Exception of type: OPTION_INVALID in file ... at line 321: Exception message: WHY"
    const std::string kWhy = "Exception message: ";
    if (text.find(kWhy) != std::string::npos) text = text.substr(text.find(kWhy) + kWhy.size());
    for (char& c : text)
      if (c == '\n' || c == '\r') c = ' ';
    while (!text.empty() && text.back() == ' ') text.pop_back();
    return echo_plain(text, 2 * kEchoLimit);
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<ErrorsJournal> errors_;  // also held by app_'s journalist
};

// A solve's wall-clock limit: the user's ipopt.max_cpu_time, else gaitcycle's default.
double time_limit(const std::vector<std::pair<std::string, IpoptOptionValue>>& overrides) {
  double seconds = limits::kIpoptMaxCpuSeconds;
  for (const auto& [name, value] : overrides) {
    if (name != "max_cpu_time") continue;
    if (const int* i = std::get_if<int>(&value))
      seconds = *i;
    else if (const double* d = std::get_if<double>(&value))
      seconds = *d;
    else
      schema::reject("ipopt.max_cpu_time", value_text(value), "a number of seconds > 0");
    schema::check("ipopt.max_cpu_time", seconds, limits::kIpoptTimeLimit);
  }
  return seconds;
}

// Applies gaitcycle's defaults, then the user's options, to `list`; throws InvalidInput
// naming the first one Ipopt rejects (its reasons from `messages`' error journal).
void configure(Ipopt::OptionsList& list, const QuietIpopt& messages,
               const std::vector<std::pair<std::string, IpoptOptionValue>>& overrides) {
  // One iteration past 1e-10 takes the (Newton-like, square) iteration to rounding level:
  // fixed point error 5e-11 instead of 2e-10 against Garcia et al. at slope 0.009. If the
  // integration's own noise ever stalls it, 1e-9 is accepted after Ipopt's usual 15 tries.
  set_option(list, "tol", 1e-12);
  set_option(list, "constr_viol_tol", 1e-12);
  set_option(list, "acceptable_tol", 1e-9);
  set_option(list, "acceptable_constr_viol_tol", 1e-9);
  set_option(list, "max_iter", 200);
  // Bounded work (max_cpu_time, default limits::kIpoptMaxCpuSeconds) is the TNLP's own
  // wall clock of each solve, all its runs together: see RunLimits and time_limit().
  set_option(list, "print_level", 0);
  set_option(list, "sb", std::string("yes"));
  // Objective-only exact Hessian (see eval_h): same iterations as L-BFGS here, 1.6-1.7x
  // less time (bench/bench_fixed_point, README).
  set_option(list, "hessian_approximation", std::string("exact"));
  // Ipopt gives MUMPS 1000% more workspace than its analysis estimates; for our small KKT
  // systems that makes every factorisation a malloc and free large enough for glibc to hand
  // it back to the kernel each time (brk, page faults): 283 us instead of 58 us per
  // factorisation at N = 4 (bench_fixed_point, perf). 100% is ample (MUMPS's own default is
  // 20%); should a factorisation need more, Ipopt doubles it and factorises again.
  set_option(list, "mumps_mem_percent", 100);
  // Refine a solve only when its residual asks for it (residual_ratio_max), not once
  // always: one MUMPS solve per linear system instead of two (each call costs ~50 us of
  // MUMPS bookkeeping on these sizes, the arithmetic under 1 us).
  set_option(list, "min_refinement_steps", 0);
  (void)time_limit(overrides);  // checked with the others
  for (const auto& [name, value] : overrides)
    if (name != "max_cpu_time" && !set_option(list, name, value))
      schema::reject("ipopt." + echo_plain(name, kEchoLimit), value_text(value),
                     "an option and value Ipopt accepts (Ipopt: " + messages.errors() + ")");
}

int console_level(const std::vector<std::pair<std::string, IpoptOptionValue>>& overrides) {
  int print_level = 0;
  for (const auto& [name, value] : overrides)
    if (name == "print_level" && std::holds_alternative<int>(value)) print_level = std::get<int>(value);
  return print_level;
}

// Statuses that mean the options, not the problem, are at fault.
bool option_failure(Ipopt::ApplicationReturnStatus status) {
  return status == Ipopt::Invalid_Option;
}

// What Ipopt builds its objects for: the NLP's structure (sizes, Jacobian and Hessian
// patterns, which bounds are finite) and every option (options choose the algorithm's
// parts). Two solves with the same key can share one application: ReOptimizeTNLP keeps
// the algorithm, its linear solver's MUMPS instance and the registered options, and
// rebuilds only the NLP's spaces.
std::string ipopt_key(const MultipleShootingProblem& problem, const Eigen::VectorXd& lower,
                      const Eigen::VectorXd& upper,
                      const std::vector<std::pair<std::string, IpoptOptionValue>>& overrides) {
  std::string key;
  auto put = [&key](long v) { key.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(problem.variable_count());
  put(problem.constraint_count());
  put(static_cast<long>(problem.jacobian_rows().size()));
  for (int r : problem.jacobian_rows()) put(r);
  for (int c : problem.jacobian_cols()) put(c);
  put(problem.phases());
  put(problem.reference().state.has_value());
  put(problem.reference().period.has_value());
  for (Eigen::Index i = 0; i < lower.size(); ++i)
    put(std::isfinite(lower[i]) + 2 * std::isfinite(upper[i]));
  for (const auto& [name, value] : overrides) {
    key += '\0' + name + '=';
    if (const int* i = std::get_if<int>(&value))
      key += "i" + std::to_string(*i);
    else if (const double* d = std::get_if<double>(&value))
      key += "d" + format_number(*d);
    else
      key += "s" + std::get<std::string>(value);
  }
  return key;
}

// Ipopt applications kept for reuse, guarded by ipopt_mutex(). Making one registers and
// documents every Ipopt option and builds the algorithm with a new MUMPS instance: most of
// a small solve's time before they were kept. Never destroyed (a deliberate leak of a few
// applications): their MUMPS instances would otherwise be finalised during static
// destruction, in no defined order with the Fortran runtime's own.
struct CachedIpopt {
  std::string key;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<ShootingTnlp> tnlp;
  bool solved = false;  // OptimizeTNLP has run: ReOptimizeTNLP from now on
  unsigned long last_use = 0;
};
constexpr std::size_t kCachedIpoptApplications = 8;  // e.g. both stages of several N, K
std::vector<CachedIpopt>& ipopt_cache() {
  static auto* cache = new std::vector<CachedIpopt>();
  return *cache;
}

// The application every kept one is cloned from, one per console setting (clones share
// its registered options and journalist: registering Ipopt's options is the costly part
// of making an application). Never destroyed, like the cache.
QuietIpopt& ipopt_prototype(bool console) {
  static QuietIpopt* prototypes[2] = {nullptr, nullptr};
  QuietIpopt*& prototype = prototypes[console];
  if (!prototype) prototype = new QuietIpopt(console);
  return *prototype;
}

IpoptRun run_ipopt(const MultipleShootingProblem& problem, const Eigen::VectorXd& z0,
                   const std::vector<std::pair<std::string, IpoptOptionValue>>& overrides,
                   const RunLimits& limits) {
  if (std::chrono::steady_clock::now() >= limits.deadline) {  // an earlier run used it up
    IpoptRun late;
    late.status = "Maximum_CpuTime_Exceeded";
    late.z = z0;
    return late;
  }
  const std::lock_guard<std::mutex> lock(ipopt_mutex());  // the cache's applications too
  (void)detail::ipopt_clock_replaced();  // keeps ipopt_clock.cpp's clocks in a static link
  QuietIpopt& prototype = ipopt_prototype(console_level(overrides) > 0);
  prototype.clear_errors();
  Eigen::VectorXd lower, upper;
  problem.bounds(lower, upper);
  const std::string key = ipopt_key(problem, lower, upper, overrides);
  std::vector<CachedIpopt>& cache = ipopt_cache();
  auto entry = std::find_if(cache.begin(), cache.end(),
                            [&](const CachedIpopt& c) { return c.key == key; });
  if (entry == cache.end()) {
    CachedIpopt made;
    made.key = key;
    made.app = prototype->clone();
    // Options first: an application Ipopt refuses them for is never kept.
    made.app->Options()->clear();
    configure(*made.app->Options(), prototype, overrides);
    if (made.app->Initialize() != Ipopt::Solve_Succeeded)
      throw InvalidInput("ipopt options: rejected by Ipopt (" + prototype.errors() + ")");
    made.tnlp = new ShootingTnlp(problem, z0);
    if (cache.size() >= kCachedIpoptApplications)
      cache.erase(std::min_element(cache.begin(), cache.end(), [](const auto& a, const auto& b) {
        return a.last_use < b.last_use;
      }));
    cache.push_back(std::move(made));
    entry = cache.end() - 1;
  } else if (const int level = console_level(overrides); level > 0) {
    // A kept application holds its own options (they are part of its key) and needs no
    // Initialize again, but the console journal is the prototype's, shared with the other
    // applications cloned from it: its print level is this solve's again (Initialize's job).
    const Ipopt::SmartPtr<Ipopt::Journal> console = prototype->Jnlst()->GetJournal("console");
    if (Ipopt::IsValid(console)) {
      console->SetAllPrintLevels(static_cast<Ipopt::EJournalLevel>(level));
      console->SetPrintLevel(Ipopt::J_DBG, Ipopt::J_NONE);
    }
  }
  static unsigned long uses = 0;
  entry->last_use = ++uses;
  ShootingTnlp& tnlp = *entry->tnlp;
  tnlp.reset(problem, z0);
  tnlp.set_limits(limits.deadline, limits.max_iterations);
  const Ipopt::ApplicationReturnStatus status = entry->solved
                                                    ? entry->app->ReOptimizeTNLP(entry->tnlp)
                                                    : entry->app->OptimizeTNLP(entry->tnlp);
  entry->solved = true;
  IpoptRun run;
  // The TNLP's own time limit stops Ipopt as a user request: named as Ipopt's would be.
  run.status = tnlp.time_limit_reached()        ? "Maximum_CpuTime_Exceeded"
               : tnlp.iteration_limit_reached() ? "Maximum_Iterations_Exceeded"
                                                : ipopt_status_name(status);
  run.ok = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  run.z = tnlp.solution();
  run.violation = tnlp.violation();
  run.iterations = tnlp.iterations();
  run.error = tnlp.last_error();
  const std::exception_ptr model_error = tnlp.model_error();
  // After a model's exception or Ipopt's own failures its objects are not trusted again.
  if (model_error || status == Ipopt::Internal_Error || status == Ipopt::Unrecoverable_Exception ||
      status == Ipopt::NonIpopt_Exception_Thrown || status == Ipopt::Insufficient_Memory ||
      option_failure(status))
    cache.erase(entry);
  if (model_error) std::rethrow_exception(model_error);
  if (option_failure(status))  // e.g. linear_solver ma27 where no HSL library is installed
    throw InvalidInput("ipopt options: rejected by Ipopt (" + prototype.errors() + ")");
  return run;
}

// One variable, one constraint x = 1, no objective: the smallest problem an option check
// can run Ipopt on (options such as linear_solver are only tried when a solve starts).
class OneVariableTnlp : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = m = nnz_jac_g = 1;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    *x_l = -kIpoptInfinity;
    *x_u = kIpoptInfinity;
    *g_l = *g_u = 1.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    *x = 0.0;
    return true;
  }
  bool eval_f(Index, const Number*, bool, Number& f) override { return f = 0.0, true; }
  bool eval_grad_f(Index, const Number*, bool, Number* g) override { return *g = 0.0, true; }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override { return *g = *x, true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* row, Index* col,
                  Number* values) override {
    if (values)
      *values = 1.0;
    else
      *row = *col = 0;
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*,
              Index*, Number*) override {
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}
};

// Whether Ipopt accepts `options` through a whole (tiny) solve; `why` gets its errors.
bool ipopt_accepts(const std::vector<std::pair<std::string, IpoptOptionValue>>& options,
                   std::string* why) {
  const std::lock_guard<std::mutex> lock(ipopt_mutex());
  QuietIpopt app(/*console=*/false);
  configure(*app->Options(), app, options);
  if (app->Initialize() == Ipopt::Solve_Succeeded) {
    Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new OneVariableTnlp();
    if (!option_failure(app->OptimizeTNLP(tnlp))) return true;
  }
  *why = app.errors();
  return false;
}

}  // namespace

void ShootingOptions::validate() const {
  using schema::check;
  check("shooting.segments", std::int64_t{segments}, limits::kSegments);
  check("shooting.min_phase_duration", min_phase_duration, limits::kMinPhaseDuration);
  check("shooting.max_phase_duration", max_phase_duration, limits::kMaxPhaseDuration);
  if (max_phase_duration > 0.0 && min_phase_duration > max_phase_duration)
    schema::reject("shooting.min_phase_duration", format_number(min_phase_duration),
                   "<= shooting.max_phase_duration (" + format_number(max_phase_duration) + ")");
  check("shooting.verify_tolerance", verify_tolerance, limits::kVerifyTolerance);
  if (reference.period) check("shooting.reference.period", *reference.period, limits::kReferencePeriod);
  if (reference.state)
    for (Eigen::Index i = 0; i < reference.state->size(); ++i)
      check("shooting.reference.state[" + std::to_string(i) + "]", (*reference.state)[i],
            schema::RealRule{});
  check("shooting.reference.weight", reference.weight, limits::kReferenceWeight);
  for (const auto& [name, value] : ipopt)
    if (const double* d = std::get_if<double>(&value))
      check("ipopt." + name, *d, schema::RealRule{});
}

void check_ipopt_options(const std::vector<std::pair<std::string, IpoptOptionValue>>& options) {
  if (options.empty()) return;
  std::string why;
  if (ipopt_accepts(options, &why)) return;  // configure() names an option Ipopt rejects at once
  // Rejected only when the solve started (e.g. linear_solver ma27 without HSL): find which.
  for (const auto& option : options) {
    std::string alone;
    if (!ipopt_accepts({option}, &alone))
      schema::reject("ipopt." + echo_plain(option.first, kEchoLimit), value_text(option.second),
                     "an option and value Ipopt can use (Ipopt: " + alone + ")");
  }
  throw InvalidInput("ipopt: these options together are rejected by Ipopt (" + why + ")");
}

const char* to_string(ShootingStatus status) {
  switch (status) {
    case ShootingStatus::kConverged: return "converged";
    case ShootingStatus::kNotConverged: return "not_converged";
    case ShootingStatus::kSpurious: return "spurious";
    case ShootingStatus::kGuessFailed: return "guess_failed";
  }
  return "unknown";
}

namespace {

// The solve from given initial phase durations (each clamped to the duration bounds).
ShootingResult solve_square_or_referenced(const HybridModel& model, const Eigen::VectorXd& guess,
                                          std::vector<double> durations, const Eigen::VectorXd& p,
                                          const ShootingOptions& options,
                                          const IntegratorOptions& integrator,
                                          std::chrono::steady_clock::time_point start,
                                          const RunLimits& limits) {
  const int K = model.info().phase_count();
  const double max_duration =
      options.max_phase_duration > 0 ? options.max_phase_duration : integrator.max_phase_time;

  ShootingResult result;
  auto done = [&](ShootingStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };
  for (double& d : durations) d = std::min(std::max(d, options.min_phase_duration), max_duration);

  const MultipleShootingProblem problem(model, p, options.segments, integrator,
                                        options.min_phase_duration, max_duration,
                                        options.reference);
  const Eigen::VectorXd z0 = problem.initial_point(guess, durations);
  if (!z0.allFinite())
    return done(ShootingStatus::kGuessFailed, "the rollout of the guess is not finite");

  // With a reference, first let the objective choose among the closed orbits of the NLP
  // without its guard rows (K free durations), then solve the square problem from there:
  // in the square problem alone the objective cannot steer the step.
  Eigen::VectorXd start_point = z0;
  std::string selection;
  if (problem.has_objective()) {
    const MultipleShootingProblem free_durations(model, p, options.segments, integrator,
                                                 options.min_phase_duration, max_duration,
                                                 options.reference, /*guards=*/false);
    const IpoptRun stage = run_ipopt(free_durations, z0, options.ipopt, limits);
    if (stage.succeeded()) {
      start_point = stage.z;
      selection = "; reference stage: " + stage.status + " in " + std::to_string(stage.iterations) +
                  " iterations";
    } else {
      selection = "; reference stage failed (" + stage.status + "), started from the guess";
    }
  }
  const IpoptRun run = run_ipopt(problem, start_point, options.ipopt, limits);
  result.ipopt_status = run.status;
  result.iterations = run.iterations;
  result.constraint_violation = run.violation;
  const Eigen::VectorXd& z = run.z;
  const int n = problem.state_dim();
  result.x = z.head(n);
  for (int k = 0; k < K; ++k) result.phase_durations.push_back(z[problem.duration_index(k)]);
  result.period = z.tail(K).sum();
  for (int k = 0; k < K; ++k)
    for (int j = 0; j < options.segments; ++j)
      result.segment_states.push_back(z.segment(problem.state_index(k, j), problem.segment_dim(k, j)));
  if (!run.succeeded())
    return done(ShootingStatus::kNotConverged,
                std::string("Ipopt stopped: ") + result.ipopt_status + " after " +
                    std::to_string(result.iterations) + " iterations, max |c| = " +
                    format_number(result.constraint_violation) +
                    (run.error.empty() ? "" : " (last integration: " + run.error + ")") + selection);

  // The event simulator must agree: same period, same state after the step.
  const StepResult check = simulate_step(model, result.x, p, integrator, Sensitivity::kState);
  if (!check.completed())
    return done(ShootingStatus::kSpurious,
                "Ipopt's point does not walk: " + check.message);
  result.residual = (check.x_end - result.x).lpNorm<Eigen::Infinity>();
  result.dP_dx = check.dP_dx;
  result.section_basis = check.section_basis;
  const double period_gap = std::abs(check.period - result.period);
  if (result.residual > options.verify_tolerance || period_gap > options.verify_tolerance)
    return done(ShootingStatus::kSpurious,
                "Ipopt's point is not a gait of the event simulation: its step ends at T = " +
                    format_number(check.period) + " (NLP: " + format_number(result.period) +
                    "), max |P(x) - x| = " + format_number(result.residual) +
                    " (a guard zero inside a segment, e.g. the mid-stance scuff, or an "
                    "inadmissible one)");
  return done(ShootingStatus::kConverged,
              "converged: " + result.ipopt_status + ", max |c| = " +
                  format_number(result.constraint_violation) + selection);
}

// Two answers closer than this (max norm) are one gait: each solve converges to about
// 1e-10, and a fixed point's conditioning (|(DP - I)^-1| up to ~1e3 over the sweep) leaves
// two solves of one gait within 1e-7.
constexpr double kSameGait = 1e-6;

// The square solve tried first is worth its cost only when quick: every one the sweep
// accepted from 1% off took at most 6 iterations (a cap of 6 still accepts all 151). Past
// this cap the anchored solve takes over (one kneed guess had it wander for 200
// iterations and 60 s, where the anchored solve then converged).
constexpr int kSquareFirstIterations = 10;

// How well an answer fits the question: its period within kPeriodTolerance of the period
// asked for (when one was) comes first, then its distance from the guess (max norm).
// Of two answers whose periods both miss the one asked for, the nearer period fits better.
struct Fit {
  bool period_differs = false;
  double period_gap = 0.0;  // |T - T_asked| / T_asked (0 when no period was asked for)
  double distance = 0.0;
  bool operator<(const Fit& o) const {
    if (period_differs != o.period_differs) return !period_differs;
    if (period_differs) return period_gap < o.period_gap;
    return distance < o.distance - kSameGait;
  }
};

Fit fit_of(const Eigen::VectorXd& x, double period, const Eigen::VectorXd& guess,
           std::optional<double> period_asked) {
  Fit f;
  if (period_asked) f.period_gap = std::abs(period - *period_asked) / *period_asked;
  f.period_differs = f.period_gap > kPeriodTolerance;
  f.distance = (x - guess).lpNorm<Eigen::Infinity>();
  return f;
}

std::string fit_text(const Fit& f) {
  return format_number(f.distance) + " from the guess" +
         (f.period_differs ? ", period off the one asked for" : "");
}

// The two-stage solve with the reference at the guess's own state and period.
ShootingResult solve_anchored(const HybridModel& model, const Eigen::VectorXd& guess,
                              const std::vector<double>& durations, const Eigen::VectorXd& p,
                              const ShootingOptions& options, const IntegratorOptions& integrator,
                              std::chrono::steady_clock::time_point start, const RunLimits& limits) {
  ShootingOptions anchored = options;
  anchored.reference.state = guess;
  anchored.reference.period = 0.0;
  for (double d : durations) *anchored.reference.period += d;
  return solve_square_or_referenced(model, guess, durations, p, anchored, integrator, start, limits);
}

RunLimits limits_of(const ShootingOptions& options, std::chrono::steady_clock::time_point start) {
  RunLimits limits;
  limits.deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(time_limit(options.ipopt)));
  return limits;
}

// Which routes a solve from the guess may take: all of them (the public solve), or, for
// the search's polish after Newton has failed from its candidate, the anchored solve alone
// (the first route would only repeat that failure and spend a square solve).
enum class Routes { kAll, kAnchoredOnly };

// The solve from the guess, anchored to it unless the user pulls elsewhere.
//  1. Newton on the step map from the guess, and the square problem alone (one Ipopt run,
//     at most kSquareFirstIterations): when both reach the same gait, that is the answer.
//  2. Otherwise the two-stage solve: the objective picks the closed orbit nearest the
//     guess's state and period, and the square problem converges to that gait.
//  3. Of the gaits found (the square solve's, the two-stage's, Newton's), the one that fits
//     the guess best answers it; Newton's is then solved again by the square problem from
//     it, so that the answer is Ipopt's own NLP solution. Newton's gait only ever replaces
//     a worse-fitting gait of Ipopt's, never an Ipopt failure.
ShootingResult solve_from_durations(const HybridModel& model, const Eigen::VectorXd& guess,
                                    const std::vector<double>& durations, const Eigen::VectorXd& p,
                                    const ShootingOptions& options,
                                    const IntegratorOptions& integrator,
                                    std::chrono::steady_clock::time_point start,
                                    std::optional<double> period_asked, Routes routes) {
  const RunLimits limits = limits_of(options, start);
  const bool own_reference = options.reference.state || options.reference.period;
  if (!options.anchor_to_guess || own_reference)
    return solve_square_or_referenced(model, guess, durations, p, options, integrator, start, limits);
  if (routes == Routes::kAnchoredOnly)
    return solve_anchored(model, guess, durations, p, options, integrator, start, limits);

  const FixedPointResult newton = find_fixed_point_newton(model, guess, p, {}, integrator);
  RunLimits capped = limits;
  capped.max_iterations = kSquareFirstIterations;
  ShootingResult square =
      solve_square_or_referenced(model, guess, durations, p, options, integrator, start, capped);
  // Agreement is enough unless the gait is one `find` would call far from the guess (more
  // than kFarFactor Newton steps of the guess's own defect) or off the period asked for:
  // then the anchored solve may still find a nearer one.
  std::string agreed;
  if (newton.converged() && square.converged() &&
      (square.x - newton.x).lpNorm<Eigen::Infinity>() <= kSameGait) {
    const GuessComparison c =
        compare_with_guess(model, guess, square.x, square.period, p, period_asked, integrator);
    if (!c.far && !c.period_differs) {
      square.message += "; route: the square solve (Newton from the guess reaches the same gait)";
      return square;
    }
    agreed = " (the square solve and Newton agree on a gait the guess does not predict)";
  }

  ShootingResult anchored = solve_anchored(model, guess, durations, p, options, integrator, start, limits);
  // Each gait found, once: how well it fits the guess.
  auto fit_if = [&](bool converged, const Eigen::VectorXd& x, double period) {
    return converged ? std::optional<Fit>(fit_of(x, period, guess, period_asked)) : std::nullopt;
  };
  const std::optional<Fit> square_fit = fit_if(square.converged(), square.x, square.period);
  const std::optional<Fit> anchored_fit = fit_if(anchored.converged(), anchored.x, anchored.period);
  const std::optional<Fit> newton_fit = fit_if(newton.converged(), newton.x, newton.period);
  auto outcome = [](const char* name, const ShootingResult& r, const std::optional<Fit>& fit) {
    return std::string(name) + " " +
           (fit ? fit_text(*fit)
                : to_string(r.status) + (r.ipopt_status.empty() ? "" : " (" + r.ipopt_status + ")"));
  };
  std::string route = "; route: " + outcome("square solve", square, square_fit) + ", Newton " +
                      (newton_fit ? fit_text(*newton_fit) : std::string(to_string(newton.status))) +
                      ", " + outcome("anchored solve", anchored, anchored_fit) + agreed + "; answer: ";
  // The best fit among the Ipopt answers; the two-stage one on a tie (it was built for this).
  ShootingResult* best = anchored_fit ? &anchored : nullptr;
  std::optional<Fit> best_fit = anchored_fit;
  if (square_fit && (!best_fit || *square_fit < *best_fit)) {
    best = &square;
    best_fit = square_fit;
  }
  // Newton's gait replaces a gait Ipopt found that fits worse; it never stands in for an
  // Ipopt that found none (that stays a failure: the user asked Ipopt).
  if (newton_fit && best_fit && *newton_fit < *best_fit) {
    std::vector<double> newton_durations{newton.period};
    if (model.info().phase_count() > 1) {
      const StepResult step = simulate_step(model, newton.x, p, integrator);
      if (step.completed()) newton_durations = step.phase_durations;
    }
    ShootingResult polished = solve_square_or_referenced(model, newton.x, newton_durations, p,
                                                         options, integrator, start, limits);
    if (polished.converged() && (polished.x - newton.x).lpNorm<Eigen::Infinity>() <= kSameGait) {
      polished.message += route + "Newton's gait (the best fit), solved again by the square problem from it";
      return polished;
    }
  }
  route += best == &square ? "the square solve's (the best fit)"
           : best          ? "the anchored solve's"
           : newton.converged()
               ? "none (Ipopt reached no gait; Newton's, above, is not Ipopt's answer: solve "
                 "with Newton for it)"
               : "none";
  ShootingResult& answer = best ? *best : anchored;
  answer.message += route;
  return answer;
}

void check_solve_inputs(const HybridModel& model, const Eigen::VectorXd& guess,
                        const Eigen::VectorXd& p, const ShootingOptions& options,
                        const IntegratorOptions& integrator) {
  options.validate();
  integrator.validate();
  if (options.max_phase_duration == 0.0 && options.min_phase_duration >= integrator.max_phase_time)
    schema::reject("shooting.min_phase_duration", format_number(options.min_phase_duration),
                   "< integrator.max_phase_time (" + format_number(integrator.max_phase_time) +
                       "), the upper bound when shooting.max_phase_duration is 0");
  check_dimensions(model, guess, p, "guess state");
}

}  // namespace

ShootingResult solve_gait_multiple_shooting(const HybridModel& model, const Eigen::VectorXd& guess,
                                            double period_guess, const Eigen::VectorXd& p,
                                            const ShootingOptions& options,
                                            const IntegratorOptions& integrator) {
  check_solve_inputs(model, guess, p, options, integrator);
  if (!(std::isfinite(period_guess) && period_guess > 0))
    throw InvalidInput("period guess = " + format_number(period_guess) + ": must be > 0");
  const auto start = std::chrono::steady_clock::now();
  const int K = model.info().phase_count();
  // Phase durations: from an event simulation of the guess if it completes (rescaled to
  // the period guess), else an even split.
  std::vector<double> durations(K, period_guess / K);
  if (K > 1) {
    const StepResult probe = simulate_step(model, guess, p, integrator);
    if (probe.completed())
      for (int k = 0; k < K; ++k)
        durations[k] = probe.phase_durations[k] * period_guess / probe.period;
  }
  return solve_from_durations(model, guess, std::move(durations), p, options, integrator, start,
                              period_guess, Routes::kAll);
}

namespace {

// The solve without a period guess: the guess's own step gives the phase durations (a
// guess that falls has none, and that is the result).

ShootingResult solve_from_guess_step(const HybridModel& model, const Eigen::VectorXd& guess,
                                     const Eigen::VectorXd& p, const ShootingOptions& options,
                                     const IntegratorOptions& integrator, Routes routes) {
  check_solve_inputs(model, guess, p, options, integrator);
  const auto start = std::chrono::steady_clock::now();
  const StepResult probe = simulate_step(model, guess, p, integrator);
  if (!probe.completed()) {
    ShootingResult result;
    result.status = ShootingStatus::kGuessFailed;
    result.message = "the guess falls (its step does not complete), so it has no period to "
                     "start from (give a period guess): " + probe.message;
    result.x = guess;
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  }
  return solve_from_durations(model, guess, probe.phase_durations, p, options, integrator, start,
                              std::nullopt, routes);
}

}  // namespace

ShootingResult solve_gait_multiple_shooting(const HybridModel& model, const Eigen::VectorXd& guess,
                                            const Eigen::VectorXd& p, const ShootingOptions& options,
                                            const IntegratorOptions& integrator) {
  return solve_from_guess_step(model, guess, p, options, integrator, Routes::kAll);
}

namespace detail {

ShootingResult solve_gait_anchored(const HybridModel& model, const Eigen::VectorXd& guess,
                                   const Eigen::VectorXd& p, const ShootingOptions& options,
                                   const IntegratorOptions& integrator) {
  return solve_from_guess_step(model, guess, p, options, integrator, Routes::kAnchoredOnly);
}

}  // namespace detail
}  // namespace gaitcycle
