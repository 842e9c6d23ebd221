// Small OpenGL helpers shared by the render layer: shader compilation and error checks. GL comes from GLAD2
// (<glad/gl.h>), loaded by the Context that is current (context.h).
#pragma once

#include <glad/gl.h>

#include <string>
#include <string_view>

#include "core/error.h"

namespace mm::render {

// Compiles and links a program from two embedded shader files (render/shader_sources.h names).
Result<GLuint> buildProgram(std::string_view vertexFile, std::string_view fragmentFile);

// "" when glGetError() reports nothing, else the list of pending error names; clears them.
std::string drainGlErrors();

// An Error naming `what` when GL reports an error, else ok.
Status checkGl(std::string_view what);

}  // namespace mm::render
