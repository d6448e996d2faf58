#pragma once
// Output of the CLI: the human summary and the --json object of a gait and of a walk.

#include <nlohmann/json.hpp>
#include <ostream>

#include "found_gait.hpp"
#include "gaitcycle/feasibility.hpp"
#include "gaitcycle/gait_measures.hpp"
#include "gaitcycle/gait_search.hpp"
#include "gaitcycle/problem.hpp"
#include "gaitcycle/simulation.hpp"
#include "gaitcycle/stability.hpp"

namespace gaitcycle::cli {

nlohmann::ordered_json params_json(const Problem& problem);

/// The gait's `feasibility` object (null if the model has no body description), for the
/// gait of `model` with fixed point x and period T at parameters p.
nlohmann::ordered_json feasibility_json(const HybridModel& model, const Eigen::VectorXd& x,
                                        double period, const Eigen::VectorXd& p,
                                        const IntegratorOptions& integrator);
/// The same object for figures already assessed.
nlohmann::ordered_json feasibility_json(const Feasibility& feasibility);
nlohmann::ordered_json complex_pairs_json(const Eigen::VectorXcd& values);
/// Each column of `vectors` as a list of [re, im] pairs.
nlohmann::ordered_json complex_columns_json(const Eigen::MatrixXcd& vectors);
/// The gait's step_length, speed, froude_number, cost_of_transport and
/// gravity_cost_of_transport (gait_measures.hpp; null where the model has no body).
nlohmann::ordered_json measures_json(const GaitMeasures& measures);
nlohmann::ordered_json measures_json(const HybridModel& model, const Eigen::VectorXd& x,
                                     double period, const Eigen::VectorXd& p,
                                     const IntegratorOptions& integrator);

nlohmann::ordered_json gait_json(const Problem& problem, const FoundGait& gait,
                                 const Stability& stability);
void print_gait(std::ostream& out, const Problem& problem, const FoundGait& gait,
                const Stability& stability);

/// The search's statistics, and the list of its gaits.
nlohmann::ordered_json search_json(const Problem& problem, const SearchResult& search);
nlohmann::ordered_json gaits_json(const Problem& problem, const SearchResult& search,
                                  const nlohmann::ordered_json& warm_start);
void print_gaits(std::ostream& out, const Problem& problem, const SearchResult& search);

nlohmann::ordered_json walk_json(const Problem& problem, const Eigen::VectorXd& x0, const WalkResult& walk);
void print_walk(std::ostream& out, const Problem& problem, const Eigen::VectorXd& x0,
                const WalkResult& walk);

}  // namespace gaitcycle::cli
