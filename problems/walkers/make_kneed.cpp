#include <cmath>
#include <limits>
#include <sstream>

#include "gaitcycle/phased_autodiff_model.hpp"
#include "kneed_walker.hpp"
#include "walker_factories.hpp"

namespace gaitcycle::walkers {

namespace {

// The body shared by both phases: hip, the stance leg, the swing thigh and shank.
void kneed_body(double theta_st, double theta_thigh, double theta_shank, const Vec2<double>& v_hip,
                double thigh_rate, double shank_rate, const KneedParamVector<double>& p,
                BodyState& out) {
  using P = KneedParams;
  const double l2 = p[P::kA2] + p[P::kB2], l1 = p[P::kA1] + p[P::kB1];
  const Eigen::Vector2d hip = leg_direction(theta_st);
  const Eigen::Vector2d knee = hip - l2 * leg_direction(theta_thigh);
  const Eigen::Vector2d foot = knee - l1 * leg_direction(theta_shank);
  const Eigen::Vector2d stance_knee = (1.0 - l2) * leg_direction(theta_st);
  out.total_mass = p[P::kMH] + 2.0 * (p[P::kMt] + p[P::kMs]);
  out.gravity = gravity(p[P::kGamma]);
  out.stance_contact = Eigen::Vector2d::Zero();
  out.swing_foot_height = foot.y();
  out.trailing_contact_velocity = v_hip - l2 * thigh_rate * leg_direction_d(theta_thigh) -
                                  l1 * shank_rate * leg_direction_d(theta_shank);
  out.outline = {{Eigen::Vector2d::Zero(), stance_knee, hip}, {hip, knee, foot}};
}

}  // namespace

void KneeUnlocked::body(const State<double>& x, const KneedParamVector<double>& p, BodyState& out) {
  kneed_body(x[0], x[1], x[2], leg_direction_d(x[0]) * x[3], x[4], x[5], p, out);
}

void KneeLocked::body(const State<double>& x, const KneedParamVector<double>& p, BodyState& out) {
  kneed_body(x[0], x[1], x[1], leg_direction_d(x[0]) * x[2], x[3], x[3], p, out);
}

ModelInfo KneedWalker::info() {
  const double inf = std::numeric_limits<double>::infinity();
  ModelInfo info;
  info.name = "kneed";
  info.description =
      "McGeer's kneed walker, point feet (Hsu Chen's notation): knee free, then locked";
  info.state_names = {"theta_st", "theta_thigh", "theta_st_dot", "theta_thigh_dot"};
  info.phase_names = {"unlocked", "locked"};
  info.phase_state_names = {{"theta_st", "theta_thigh", "theta_shank", "theta_st_dot",
                             "theta_thigh_dot", "theta_shank_dot"},
                            info.state_names};
  info.parameters = {
      {"mH", "hip mass", 0.5, 0.0, inf, false, false},
      {"mt", "thigh mass (each leg)", 0.5, 0.0, inf, true, false},
      {"ms", "shank mass (each leg)", 0.05, 0.0, inf, false, false},
      {"a1", "foot to shank mass / leg length", 0.375, 0.0, 1.0, true, false},
      {"b1", "shank mass to knee / leg length", 0.125, 0.0, 1.0, false, false},
      {"a2", "knee to thigh mass / leg length", 0.175, 0.0, 1.0, true, false},
      {"b2", "thigh mass to hip / leg length", 0.325, 0.0, 1.0, true, false},
      slope_parameter(0.0504),
  };
  info.state_lower = {-M_PI / 2, -M_PI, -inf, -inf};
  info.state_upper = {M_PI / 2, M_PI, inf, inf};
  info.section_dependent = {1};
  return info;
}

std::string KneedWalker::parameter_conflict(const KneedParamVector<double>& p) {
  using P = KneedParams;
  // Lengths are in leg lengths; 1e-9 accepts values written with ten digits.
  constexpr double kLengthTolerance = 1e-9;
  const double leg = p[P::kA1] + p[P::kB1] + p[P::kA2] + p[P::kB2];
  if (std::abs(leg - 1.0) > kLengthTolerance) {
    std::ostringstream out;
    out.precision(17);
    out << "a1 + b1 + a2 + b2 = " << leg
        << ": the leg's segments must add up to its length, 1 (to within 1e-9)";
    return out.str();
  }
  const double l2 = p[P::kA2] + p[P::kB2];
  if (!(p[P::kMt] * p[P::kB2] * p[P::kB2] + p[P::kMs] * l2 * l2 > 0.0))
    return "mt b2^2 + ms (a2 + b2)^2 = 0: the swing thigh needs inertia about the hip "
           "(a thigh mass below the hip, or a thigh)";
  return {};
}

bool KneedWalker::search_point(const double* u, const KneedParamVector<double>& p,
                               Section<double>& x) {
  using P = KneedParams;
  // The swing leg's centre of mass below the hip: the pendulum length of the swing.
  const double b = (p[P::kMt] * p[P::kB2] + p[P::kMs] * (1.0 - p[P::kA1])) / (p[P::kMt] + p[P::kMs]);
  BipedSearchRegion r;
  if (!biped_search_region(p[P::kGamma], b, r)) return false;
  // The thigh is the compass's swing leg: theta_thigh = theta - phi.
  const Eigen::Vector3d c = biped_search_coordinates(u, r);
  x << c[0], -c[0], c[1], c[1] - c[2];
  return complete_section_state(x, p);
}

std::shared_ptr<const HybridModel> make_kneed() {
  return std::make_shared<PhasedAutoDiffModel<KneedWalker>>();
}

}  // namespace gaitcycle::walkers
