#pragma once
// The walker's poses along a walk, in one world frame: each sample's BodyState outline,
// moved by the frame shifts of all events before it (so the walker goes down the slope and
// positions are continuous through impacts), then turned by the slope angle so that
// gravity points down.

#include <Eigen/Core>
#include <vector>

#include "drawn_gait.hpp"

namespace gaitcycle::cli {

struct Pose {
  double time = 0.0;
  int step = 0;
  /// Polylines in world coordinates, and which physical leg each belongs to: 0 or 1 for
  /// the two legs (the stance and swing outlines swap legs every step), 2 for any further
  /// outline the model draws.
  std::vector<std::vector<Eigen::Vector2d>> lines;
  std::vector<int> leg;
};

struct WalkerPoses {
  std::vector<Pose> poses;
  double slope_angle = 0.0;  ///< of the slope below the horizontal, from BodyState::gravity [rad]
};

/// A pose per sample of `trace` (the post-reset sample at an event's time is the same pose
/// as the pre-reset one and is left out), keeping only poses at least `min_spacing` apart in
/// time (plus the last). InvalidInput naming the model if it describes no body or no frame
/// shift (HybridModel::body_state, frame_shift).
WalkerPoses walker_poses(const DrawnGait& gait, const WalkTrace& trace, double min_spacing);

}  // namespace gaitcycle::cli
