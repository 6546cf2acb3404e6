#pragma once
// The default scene of the README's main job, embedded at build time from
// data/scenes/default.toml (the file and the embedded text are the same bytes).
namespace granrad {
const char* default_scene_text();
inline constexpr const char* default_scene_name = "<embedded default scene: data/scenes/default.toml>";
}  // namespace granrad
