#pragma once
// GLSL sources from shaders/, embedded at build time: file name (e.g. "lines.vert") -> source.
#include <map>
#include <string>

namespace momask::render {

const std::map<std::string, std::string>& embeddedShaders();

}  // namespace momask::render
