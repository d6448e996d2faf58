#pragma once
/// @file
/// A problem file (JSON) names a model, its parameters, an optional guess and the solver
/// options. Every field is checked; an unknown key, a key given twice, a wrong type or an
/// out-of-range value throws InvalidInput with one line "FILE: FIELD = VALUE: must be
/// ACCEPTED (WHY)" (the value echoed, at most ~80 characters).
///
/// @code{.json}
///   {
///     "description": "free text",
///     "model": "simplest",
///     "params": {"gamma": 0.009},
///     "guess": {"state": [0.2, 0.4, -0.2, -0.016], "period": 3.9},
///     "integrator": {"abs_tol": 1e-10, "rel_tol": 1e-10, "max_phase_time": 30,
///                    "initial_dt": 1e-3, "max_dt": 0, "output_dt": 0},
///     "newton": {"max_iterations": 30, "tolerance": 1e-11, "max_halvings": 10},
///     "shooting": {"segments": 4, "min_phase_duration": 1e-3, "max_phase_duration": 0,
///                  "verify_tolerance": 1e-8,
///                  "reference": {"state": [...], "period": 3.9, "weight": 1}},
///     "ipopt": {"tol": 1e-12, "max_iter": 200, "print_level": 0, "linear_solver": "mumps"},
///     "search": {"lower": [...], "upper": [...], "algorithm": "multistart-bobyqa",
///                "starts": 48, "local_evaluations": 200, "global_evaluations": 4000,
///                "seed": 1, "candidate_defect": 0.02, "duplicate_tolerance": 1e-6},
///     "ivp": {"start": [0.01, 0.02, -0.01, 0], "events": 50, "period": 3.14159},
///     "continuation": {"param": "gamma", "from": 0.009, "to": 0.015, "step": 1e-3,
///                      "min_step": 1e-7, "max_step": 2e-2, "method": "arclength",
///                      "cycle_steps": 1, "cascade": 1, "max_points": 5000,
///                      "max_seconds": 3600}
///   }
/// @endcode
/// "integrator" also takes "max_steps" (per phase) and "search" "max_seconds". "ipopt"
/// passes any Ipopt option through by name (integer, number or string values), each
/// checked by Ipopt itself when the file is read (check_ipopt_options).

#include <Eigen/Core>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "gaitcycle/errors.hpp"
#include "gaitcycle/hybrid_model.hpp"
#include "gaitcycle/model_registry.hpp"
#include "gaitcycle/continuation.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/newton.hpp"
#include "gaitcycle/warm_start.hpp"
#include "gaitcycle/shooting.hpp"
#include "gaitcycle/simulation.hpp"

namespace gaitcycle {

/// A parsed, checked problem file: the model, its parameters, the guess, every option.
struct Problem {
  std::string source;  ///< file name, for messages
  std::string description;  ///< the file's free text
  std::shared_ptr<const HybridModel> model;  ///< made by the registry (immutable, shared)
  Eigen::VectorXd params;  ///< ordered like model->info().parameters
  /// The file's own parameters (defaults and "params", before overrides): the parameters
  /// guess.state belongs to.
  Eigen::VectorXd file_params;
  std::optional<Eigen::VectorXd> guess_state;  ///< "guess.state" (size n), if given
  std::optional<double> guess_period;          ///< "guess.period", if given
  IntegratorOptions integrator;  ///< "integrator"
  NewtonOptions newton;          ///< "newton"
  ShootingOptions shooting;  ///< includes the "ipopt" pass-through options
  SearchOptions search;      ///< the global search (--warm-start search, --all)
  IvpOptions ivp;            ///< the paper's IVP warm start (--warm-start ivp)
  /// `gaitcycle continue` defaults ("continuation": {"param", "from", "to", "step",
  /// "min_step", "max_step", "method", "cycle_steps", "cascade", "max_points",
  /// "max_seconds"}); flags override them.
  std::optional<ContinuationOptions> continuation;
  /// The "continuation" fields whose defaults depend on others, as the file gave them
  /// (unset: absent), so that flags combine with the file's own values, not with defaults.
  struct ContinuationGiven {
    std::optional<double> step;      ///< "continuation.step"
    std::optional<double> min_step;  ///< "continuation.min_step"
    std::optional<double> max_step;  ///< "continuation.max_step"
    std::optional<int> cycle_steps;  ///< "continuation.cycle_steps"
    std::optional<int> cascade;      ///< "continuation.cascade": doublings up to period K
  };
  ContinuationGiven continuation_given;  ///< see ContinuationGiven
};

/// Parameter overrides (e.g. from `--set NAME=VALUE`), applied after the file's values.
using ParameterOverrides = std::map<std::string, double>;

/// Parses the JSON text of a problem file; `source` names it in messages, `registry`
/// makes its model. Throws InvalidInput naming the field on any error; an override that is
/// not a parameter of the model or out of its range is named "--set NAME".
Problem parse_problem(const std::string& json_text, const std::string& source,
                      const ModelRegistry& registry, const ParameterOverrides& overrides = {});

/// Reads and parses a problem file. A missing or unreadable file, a directory, a named
/// pipe or device (never opened for blocking reads: a FIFO would wait forever) and a file
/// over 16 MiB (problem files are a few kB) are InvalidInput too.
Problem load_problem_file(const std::string& path, const ModelRegistry& registry,
                          const ParameterOverrides& overrides = {});

}  // namespace gaitcycle
