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

Program::Program(const ProgramDesc& desc) {
  const std::string& label = desc.label;
  std::vector<std::string> defines;
  for (const Define& define : desc.defines) defines.push_back(define.text());
  std::vector<bool> mentioned(desc.defines.size(), false);
  GLuint program = glCreateProgram();
  handle_ = Handle<detail::deleteProgram>(program);
  std::vector<GLuint> shaders;
  auto cleanup = [&] {
    for (GLuint shader : shaders) glDeleteShader(shader);
  };
  for (const std::string& path : desc.stages) {
    GLenum stage = stageOf(path);
    ExpandedShader expanded;
    try {
      expanded = expandShader(path, readShaderFile, defines);
    } catch (...) {
      cleanup();
      throw;
    }
    // The expanded text starts with the defines themselves: look for the name after them.
    size_t body = expanded.source.find("#line");
    for (size_t i = 0; i < desc.defines.size(); ++i)
      if (body != std::string::npos && expanded.source.find(desc.defines[i].name(), body) != std::string::npos)
        mentioned[i] = true;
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
  for (size_t i = 0; i < desc.defines.size(); ++i)
    if (!mentioned[i]) {
      cleanup();
      fail("program {}: variant {} is read by none of its stages", label, desc.defines[i].name());
    }
  glLinkProgram(program);
  cleanup();
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) fail("program {}: link failed: {}", label, infoLog(program, true));
  labelObject(GL_PROGRAM, program, label);
}

}  // namespace lucent::gl
