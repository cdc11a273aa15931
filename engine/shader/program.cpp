#include "shader/program.h"

#include <filesystem>

#include "core/error.h"
#include "gl/debug.h"
#include "shader/preprocessor.h"

namespace lucent::gl {
namespace {

GLenum stageOf(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  if (extension == ".vert") return GL_VERTEX_SHADER;
  if (extension == ".geom") return GL_GEOMETRY_SHADER;
  if (extension == ".frag") return GL_FRAGMENT_SHADER;
  if (extension == ".comp") return GL_COMPUTE_SHADER;
  fail("glsl/{}: unknown shader stage extension '{}'", path, extension);
}

std::string infoLog(GLuint object, bool isProgram) {
  GLint length = 0;
  isProgram ? glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length) : glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  isProgram ? glGetProgramInfoLog(object, length, nullptr, log.data())
            : glGetShaderInfoLog(object, length, nullptr, log.data());
  log.resize(std::char_traits<char>::length(log.c_str()));
  return log;
}

}  // namespace

Program::Program(const std::string& label, const std::vector<std::string>& stageFiles,
                 const std::vector<std::string>& defines) {
  GLuint program = glCreateProgram();
  handle_ = Handle<detail::deleteProgram>(program);
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint shader : shaders) glDeleteShader(shader);
  };
  for (const std::string& path : stageFiles) {
    GLenum stage = stageOf(path);
    ExpandedShader expanded;
    try {
      expanded = expandShader(path, readShaderFile, defines);
    } catch (...) {
      cleanup();
      throw;
    }
    GLuint shader = glCreateShader(stage);
    shaders.push_back(shader);
    const char* text = expanded.source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      std::string log = mapCompilerLog(infoLog(shader, false), expanded.files);
      cleanup();
      while (!log.empty() && log.back() == '\n') log.pop_back();
      fail("{}", log.empty() ? "glsl/" + path + ": compile failed" : log);
    }
    glAttachShader(program, shader);
  }
  glLinkProgram(program);
  cleanup();
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) fail("program {}: link failed: {}", label, infoLog(program, true));
  labelObject(GL_PROGRAM, program, label);
}

}  // namespace lucent::gl
