#pragma once
// The environment a command line or scene file names: a built-in made in code (studio, sky, uniform, none;
// scene/environment_source.hpp) or an equirectangular Radiance .hdr file (docs/environment.md).
#include <string>

#include "core/diagnostics.hpp"
#include "scene/scene.hpp"

namespace lucerna {

// Maps wider than this are halved (box filter) until they fit: a 2k x 1k map already gives more detail than the
// cube maps keep, and 4096 x 2048 floats are 100 MB on the GPU.
constexpr int kMaxEnvironmentWidth = 4096;

// "studio", "sky", "uniform", "none" (or "") or a path to a .hdr file. A file that cannot be read, or a map with
// nothing in it, falls back to the built-in studio with a warning naming the file and why; built-ins are made once
// per process and shared. Intensity and rotation are left at their defaults.
SceneEnvironment make_environment(const std::string& name_or_path, Diagnostics& diagnostics);

// True when `text` names a built-in ("" counts as none).
bool is_builtin_environment(const std::string& text);

// Makes `environment` the scene's, keeping the scene's intensity and rotation.
void set_environment(Scene& scene, SceneEnvironment environment);

}  // namespace lucerna
