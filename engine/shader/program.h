// A linked GL program built from glsl/ files (one file per stage, stage taken from the extension).
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "gl/handle.h"
#include "gl/resources.h"

namespace lucent::gl {

class Program {
 public:
  Program() = default;
  // stageFiles: paths relative to glsl/ ending in .vert .geom .frag .comp; errors name file and line.
  Program(const std::string& label, const std::vector<std::string>& stageFiles,
          const std::vector<std::string>& defines = {});
  GLuint get() const { return handle_.get(); }
  void use() const { glUseProgram(handle_.get()); }
  explicit operator bool() const { return bool(handle_); }

 private:
  Handle<detail::deleteProgram> handle_;
};

}  // namespace lucent::gl
