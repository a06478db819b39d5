// A minimal valid scene and a parser with --set overrides, for the scene
// reader's tests.
#pragma once

#include "scene/Scene.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ptvk::test {

// A 2x3x4 generated grid with a two-point TF: every other key defaults.
inline const char* const kMinimalScene = R"({
  "version": 1,
  "mesh": { "generator": { "type": "grid", "cells": [2, 3, 4] } },
  "transfer_function": { "points": [ { "s": 0, "color": [1, 0, 0], "tau": 1 }, { "s": 1, "color": [0, 0, 1], "tau": 3 } ] }
})";

// Parses `text` as the file "t.json" in the temp folder, with `sets` as --set overrides.
inline Result<Scene> parse_scene_text(const std::string& text, std::vector<std::string> sets = {}) {
    SceneLoadOptions o;
    o.overrides = std::move(sets);
    return parse_scene(text, "t.json", std::filesystem::temp_directory_path(), o);
}

}  // namespace ptvk::test
