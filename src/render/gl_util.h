// Small OpenGL helpers shared by the render layer: shader compilation and error checks. GL comes from GLAD2
// (<glad/gl.h>), loaded by the Context that is current (context.h).
#pragma once

#include <glad/gl.h>

#include <initializer_list>
#include <string>
#include <string_view>

#include "core/base/error.h"

namespace mm::render {

// Compiles and links a program from embedded shader files (render/shader_sources.h names). The fragment stage
// is the concatenation of `fragmentFiles` (a shared chunk with the #version line first, then the shader).
Result<GLuint> buildProgram(std::string_view vertexFile, std::initializer_list<std::string_view> fragmentFiles);

// "" when glGetError() reports nothing, else the list of pending error names; clears them.
std::string drainGlErrors();

// An Error naming `what` when GL reports an error, else ok.
Status checkGl(std::string_view what);

}  // namespace mm::render
