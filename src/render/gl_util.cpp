#include "render/gl_util.h"

#include <vector>

#include "render/shader_sources.h"

namespace mm::render {
namespace {

Result<GLuint> compile(GLenum type, std::initializer_list<std::string_view> files) {
  std::vector<const GLchar*> sources;
  std::vector<GLint> lengths;
  std::string file;
  for (std::string_view name : files) {
    const std::string_view text = shaderSource(name);
    if (text.empty()) return makeError(std::string(name), 0, 0, "shader is not embedded in the binary");
    sources.push_back(text.data());
    lengths.push_back(static_cast<GLint>(text.size()));
    file += (file.empty() ? "" : " + ") + std::string(name);
  }
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), lengths.data());
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint logLen = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &logLen);
    std::vector<char> log(static_cast<size_t>(logLen > 1 ? logLen : 1));
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteShader(shader);
    return makeError(file, 0, 0, std::string("shader does not compile: ") + log.data());
  }
  return shader;
}

}  // namespace

Result<GLuint> buildProgram(std::string_view vertexFile, std::initializer_list<std::string_view> fragmentFiles) {
  auto vs = compile(GL_VERTEX_SHADER, {vertexFile});
  if (!vs) return vs.error();
  auto fs = compile(GL_FRAGMENT_SHADER, fragmentFiles);
  if (!fs) {
    glDeleteShader(*vs);
    return fs.error();
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, *vs);
  glAttachShader(program, *fs);
  glLinkProgram(program);
  glDeleteShader(*vs);
  glDeleteShader(*fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint logLen = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &logLen);
    std::vector<char> log(static_cast<size_t>(logLen > 1 ? logLen : 1));
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    glDeleteProgram(program);
    return makeError(std::string(vertexFile) + ": program does not link: " + log.data());
  }
  return program;
}

std::string drainGlErrors() {
  std::string out;
  for (int guard = 0; guard < 16; ++guard) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) break;
    if (!out.empty()) out += ", ";
    switch (e) {
      case GL_INVALID_ENUM:
        out += "GL_INVALID_ENUM";
        break;
      case GL_INVALID_VALUE:
        out += "GL_INVALID_VALUE";
        break;
      case GL_INVALID_OPERATION:
        out += "GL_INVALID_OPERATION";
        break;
      case GL_INVALID_FRAMEBUFFER_OPERATION:
        out += "GL_INVALID_FRAMEBUFFER_OPERATION";
        break;
      case GL_OUT_OF_MEMORY:
        out += "GL_OUT_OF_MEMORY";
        break;
      default:
        out += "GL error " + std::to_string(e);
        break;
    }
  }
  return out;
}

Status checkGl(std::string_view what) {
  const std::string errors = drainGlErrors();
  if (errors.empty()) return okStatus();
  return makeError(std::string(what) + ": " + errors);
}

}  // namespace mm::render
