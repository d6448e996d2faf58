#pragma once
// The pictures `gaitcycle plot KIND` draws: for each, its data and its gnuplot script.

#include "basin_file.hpp"
#include "branch_file.hpp"
#include "drawn_gait.hpp"
#include "gnuplot_runner.hpp"
#include "plot_files.hpp"

namespace gaitcycle::cli {

/// Leg angles and their rates against time over `steps` steps from the fixed point, the
/// impacts drawn as dashed jumps (paper Figs. 5-8, 10, 19).
Picture angles_picture(const DrawnGait& gait, int steps, const PictureFiles& files);

/// Each coordinate's limit cycle in its (angle, rate) plane over `steps` steps, impacts as
/// dashed jumps (paper Figs. 8b, 10b, 21b, 25b).
Picture phase_picture(const DrawnGait& gait, int steps, const PictureFiles& files);

/// The gait's multipliers in the complex plane with the unit circle (paper Fig. 9).
Picture gait_multipliers_picture(const DrawnGait& gait, const PictureFiles& files);

/// Every branch point's multipliers, coloured by the continued parameter (Figs. 13b, 23, 27).
Picture branch_multipliers_picture(const BranchFile& branches, const PictureFiles& files);

/// Fixed-point components, step periods and max |multiplier| against the continued
/// parameter; stable solid, unstable dashed, bifurcations marked (Figs. 22, 26).
Picture branch_picture(const BranchFile& branches, const PictureFiles& files);

/// The walker going down the slope over `steps` steps: an animation for a .gif, else one
/// frame with a strip of poses coloured by time. InvalidInput if the model has no body.
Picture walk_picture(const DrawnGait& gait, int steps, const PictureFiles& files);

/// The basin map: a colour per outcome over the grid, the fixed point marked if known.
Picture basin_picture(const BasinFile& basin, const PictureFiles& files);

}  // namespace gaitcycle::cli
