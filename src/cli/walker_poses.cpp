#include "walker_poses.hpp"

#include <cmath>

#include "gaitcycle/errors.hpp"

namespace gaitcycle::cli {

WalkerPoses walker_poses(const DrawnGait& gait, const WalkTrace& trace, double min_spacing) {
  const HybridModel& model = *gait.model;
  const std::string& name = model.info().name;
  WalkerPoses out;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();  // this phase's origin in the first frame
  Eigen::Matrix2d to_world = Eigen::Matrix2d::Identity();
  double last_time = -INFINITY;
  for (std::size_t k = 0; k < trace.samples.size(); ++k) {
    const WalkSample& s = trace.samples[k];
    if (k > 0) {
      const WalkSample& prev = trace.samples[k - 1];
      if (s.step != prev.step || s.phase != prev.phase) {
        // prev is the event state of the phase that ended.
        double shift[2];
        if (!model.frame_shift(prev.phase, prev.x.data(), gait.params.data(), shift))
          throw InvalidInput("plot walk: model '" + name +
                             "' gives no frame shift at its events (HybridModel::frame_shift), "
                             "so its walker cannot follow the slope");
        offset += Eigen::Vector2d(shift[0], shift[1]);
      }
    }
    BodyState body;
    if (!model.body_state(s.phase, s.x.data(), gait.params.data(), body))
      throw InvalidInput("plot walk: model '" + name +
                         "' describes no body (HybridModel::body_state); walk draws its outline");
    if (k == 0) {
      // The slope frame's x axis points down the slope: turn it so that gravity points down.
      out.slope_angle = body.gravity.squaredNorm() > 0 ? std::atan2(body.gravity.x(), -body.gravity.y()) : 0.0;
      const double c = std::cos(out.slope_angle), sn = std::sin(out.slope_angle);
      to_world << c, sn, -sn, c;
    }
    const bool last = k + 1 == trace.samples.size();
    if (s.time <= last_time || (s.time - last_time < min_spacing && !last)) continue;
    // The last pose (the final event) replaces one closer than the spacing: two nearly
    // equal frames make an empty difference, which gnuplot's optimised GIF cannot encode.
    if (last && s.time - last_time < min_spacing && !out.poses.empty()) out.poses.pop_back();
    last_time = s.time;
    Pose pose;
    pose.time = s.time;
    pose.step = s.step;
    for (std::size_t i = 0; i < body.outline.size(); ++i) {
      std::vector<Eigen::Vector2d> line;
      for (const Eigen::Vector2d& p : body.outline[i]) line.push_back(to_world * (offset + p));
      pose.lines.push_back(std::move(line));
      pose.leg.push_back(i < 2 ? int((i + std::size_t(s.step)) % 2) : 2);
    }
    out.poses.push_back(std::move(pose));
  }
  return out;
}

}  // namespace gaitcycle::cli
