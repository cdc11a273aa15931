// Expands `#include "path"` in GLSL (paths relative to glsl/), once per file, and keeps the mapping from the
// expanded text back to files: each file gets a source-string number in `#line LINE FILE` directives, and
// mapCompilerLog() rewrites the driver's "0:12(5): error" / "0(12) : error" lines as "glsl/file:12: error".
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace lucent {

struct ExpandedShader {
  std::string source;
  std::vector<std::string> files;  // index = source-string number used in #line
};

using ShaderFileReader = std::function<std::string(const std::string& path)>;  // throws Error when missing

// `defines` are inserted right after the #version line as `#define NAME` / `#define NAME VALUE` text lines.
ExpandedShader expandShader(const std::string& path, const ShaderFileReader& read,
                            const std::vector<std::string>& defines = {});

std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files);

// Reads glsl/PATH: from the directory in $LUCENT_GLSL_DIR when set (live editing), else from the copy embedded
// in the executable at build time.
std::string readShaderFile(const std::string& path);

}  // namespace lucent
