// The GLSL files of shaders/, embedded at build time (cmake/EmbedShaders.cmake generates the definition).
#pragma once

#include <string_view>

namespace mm::render {

// Text of an embedded shader by file name ("mesh.vert"); empty when there is no such file.
std::string_view shaderSource(std::string_view fileName);

}  // namespace mm::render
