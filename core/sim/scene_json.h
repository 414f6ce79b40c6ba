// Scene files: JSON parsed and validated like the config (every problem reported with its
// path, unknown keys with a suggestion), and the built-in scenes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/sim/scene.h"

namespace lintel::sim {

inline constexpr int kSceneVersion = 1;

struct SceneLoad {
  std::optional<Scene> scene;
  std::vector<std::string> errors;  // "origin: doors[2].width: 3.5 is outside [0.5, 2.5] m"
};

SceneLoad ParseScene(const std::string& text, const std::string& origin);
SceneLoad LoadSceneFile(const std::string& path);
std::string SceneToJson(const Scene& scene);

// Built-in scenes by name ("corridor", "cabinet", ...), in display order.
std::vector<std::string> BuiltinSceneNames();
std::optional<Scene> BuiltinScene(const std::string& name);
// docs/sim-scenes.md: the built-in scenes and a reference of every key with its range.
std::string SceneDocs();
// A built-in name or a path to a scene file.
SceneLoad ResolveScene(const std::string& name_or_path);

}  // namespace lintel::sim
