// A linked GL program built from glsl/ files (one file per stage, stage taken from the extension), described by a
// ProgramDesc: its label, stage files and the variants (glsl/shared/variants.h) it is built with.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <vector>

#include "gl/handle.h"
#include "gl/resources.h"
#include "glsl/shared/variants.h"

namespace lucent::gl {

// One variant symbol as the shader sees it: `#define NAME` or `#define NAME VALUE`.
class Define {
 public:
  Define(variant::Flag flag) : name_(flag.name) {}  // NOLINT(google-explicit-constructor): lists read as sets
  Define(variant::Valued valued, long long value) : name_(valued.name), value_(std::to_string(value)) {}
  const std::string& name() const { return name_; }
  std::string text() const { return value_.empty() ? name_ : name_ + " " + value_; }

 private:
  std::string name_, value_;
};

struct ProgramDesc {
  std::string label;
  std::vector<std::string> stages;  // paths relative to glsl/ ending in .vert .geom .frag .comp
  std::vector<Define> defines;
};

class Program {
 public:
  Program() = default;
  // Compile errors name file and line; a define that none of the stages mentions is an error (a variant that
  // cannot change the program is a mistake in the caller).
  explicit Program(const ProgramDesc& desc);
  GLuint get() const { return handle_.get(); }
  void use() const { glUseProgram(handle_.get()); }
  explicit operator bool() const { return bool(handle_); }

 private:
  Handle<detail::deleteProgram> handle_;
};

}  // namespace lucent::gl
