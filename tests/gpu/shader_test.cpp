// Every shader program in glsl/ compiles and links on this driver, and compile errors name the right file and line.
#include <cstdlib>
#include <fstream>
#include <map>

#include "core/error.h"
#include "embedded/embedded.h"
#include "gpu_test.h"
#include "shader/program.h"

namespace lucent {
namespace {

class ShaderTest : public test::GpuTest {};

// Programs are the stage files that share a path without extension: passes/gbuffer.{vert,frag}, ...
std::map<std::string, std::vector<std::string>> programsInGlsl() {
  std::map<std::string, std::vector<std::string>> programs;
  for (const auto& [path, contents] : embedded::files()) {
    if (path.rfind("glsl/", 0) != 0) continue;
    std::filesystem::path relative = path.substr(5);
    std::string extension = relative.extension().string();
    if (extension == ".vert" || extension == ".geom" || extension == ".frag" || extension == ".comp")
      programs[(relative.parent_path() / relative.stem()).string()].push_back(relative.string());
  }
  return programs;
}

TEST_F(ShaderTest, EveryProgramCompilesAndLinks) {
  auto programs = programsInGlsl();
  EXPECT_GE(programs.size(), 5u);
  for (const auto& [name, stages] : programs) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW({ gl::Program program({name, stages, {}}); });
  }
}

TEST_F(ShaderTest, CompileErrorNamesTheIncludedFileAndLine) {
  auto dir = test::outputDir("shader_error");
  std::filesystem::create_directories(dir / "passes");
  std::filesystem::create_directories(dir / "lib");
  std::ofstream(dir / "passes/broken.comp")
      << "#version 450 core\nlayout(local_size_x = 1) in;\n#include \"lib/broken.glsl\"\nvoid main() {}\n";
  std::ofstream(dir / "lib/broken.glsl") << "// line 1\n// line 2\nfloat f() { return undeclaredThing; }\n";
  setenv("LUCENT_GLSL_DIR", dir.c_str(), 1);
  try {
    gl::Program program({"broken", {"passes/broken.comp"}, {}});
    ADD_FAILURE() << "compiled";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("glsl/lib/broken.glsl:3:"), std::string::npos) << error.what();
  }
  acceptGlErrorsSoFar();  // the driver reports the failed compile through KHR_debug too
  unsetenv("LUCENT_GLSL_DIR");
}

}  // namespace
}  // namespace lucent
