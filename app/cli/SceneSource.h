#pragma once
// Where a CLI command gets its scene from: --phantom NAME [--color] [--resolution N].

#include "Args.h"
#include "core/Scene.h"

namespace diaphane::cli {

/// The options SceneSource reads, to declare in a command's Args.
inline const std::set<std::string> kSceneValued = {"phantom", "resolution"};
inline const std::set<std::string> kSceneFlags = {"color"};

Scene loadScene(const Args& args);

}  // namespace diaphane::cli
