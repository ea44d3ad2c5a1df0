#pragma once
// What this machine can hold: the memory a new run may use (MemAvailable, capped by the cgroup's
// limit when the process runs in a container), and the check that refuses a scene before its
// particles are allocated.
#include <optional>

#include "sim/scene/scene_spec.hpp"

namespace isph {

/// Bytes of memory available to this process now; nullopt if the system does not say.
std::optional<double> available_memory_bytes();

/// Throws InputError (file, /d0) if the scene's particle count exceeds what the solver indexes
/// (2^31 - 1) or its estimated memory (sim/scene/scene_size.hpp) exceeds `available` bytes,
/// saying how much it needs and how much there is.
void check_scene_fits(const SceneSpec& spec, std::optional<double> available);

}  // namespace isph
