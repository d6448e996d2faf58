#pragma once
/// @file
/// The walkers that ship with gaitcycle, registered by name (CMake target
/// gaitcycle::walkers): "simplest" (Garcia et al.'s simplest walking model), "compass"
/// (point feet, leg masses), "curved" (round feet), "flat" (flat feet, two phases per
/// step), each with the state [theta_st, phi, theta_st_dot, phi_dot] just after heel strike,
/// and "kneed" (McGeer's kneed walker: 6 coordinates with the knee free, 4 once it locks;
/// the section [theta_st, theta_thigh, theta_st_dot, theta_thigh_dot]). `gaitcycle models`
/// lists their parameters and ranges.

#include "gaitcycle/model_registry.hpp"

namespace gaitcycle::walkers {

/// Adds "simplest", "compass", "curved", "flat" and "kneed" to `registry`.
void register_builtin_models(ModelRegistry& registry);

/// A registry holding just the built-in walkers. Each create() makes a new immutable model.
ModelRegistry builtin_registry();

}  // namespace gaitcycle::walkers
