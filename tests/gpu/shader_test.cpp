// Every shader program in glsl/ compiles and links on this driver, and compile errors name the right file and line.
#include <cstdlib>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/error.h"
#include "embedded/embedded.h"
#include "gpu_test.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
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

// Every stage file in glsl/passes belongs to a program some pass builds (the next test compiles those); the test
// shaders of glsl/tests compile on their own.
TEST_F(ShaderTest, EveryShaderFileIsBuiltByAPassOrCompilesAsATest) {
  Scene scene = loadDefaultScene();
  Renderer renderer(scene, Settings{});
  std::set<std::string> built;
  for (Pass* pass : renderer.passes())
    for (const gl::ProgramDesc& desc : pass->programs()) built.insert(desc.stages.begin(), desc.stages.end());
  auto programs = programsInGlsl();
  EXPECT_GE(programs.size(), 5u);
  for (const auto& [name, stages] : programs) {
    SCOPED_TRACE(name);
    if (name.rfind("passes/", 0) == 0) {
      for (const std::string& stage : stages) EXPECT_TRUE(built.count(stage)) << stage << " is built by no pass";
    } else {
      EXPECT_NO_THROW({ gl::Program program({name, stages, {}}); });
    }
  }
}

// Every program a pass can build, in every variant combination it builds (Pass::programs lists them from the same
// functions the pass builds with), compiles and links; a variant none of a program's stages reads is an error.
TEST_F(ShaderTest, EveryPassProgramCompilesInEveryVariant) {
  Scene scene = loadDefaultScene();
  Renderer renderer(scene, Settings{});
  size_t built = 0;
  for (Pass* pass : renderer.passes())
    for (const gl::ProgramDesc& desc : pass->programs()) {
      SCOPED_TRACE(std::string(pass->name()) + ": " + desc.label);
      EXPECT_NO_THROW({ gl::Program program(desc); });
      ++built;
    }
  EXPECT_GE(built, 80u);
}

TEST_F(ShaderTest, AVariantNoStageReadsIsRefused) {
  try {
    gl::Program program({"tone map with thin walls", {"passes/tonemap.comp"}, {variant::thinWalls}});
    ADD_FAILURE() << "built";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("variant LUCENT_THIN_WALLS is read by none of its stages"),
              std::string::npos)
        << error.what();
  }
}

// A shader's #if, #ifdef or defined() may test only a variant of glsl/shared/variants.h or a symbol some glsl file
// defines: a misspelt variant would silently be false. And every variant is tested somewhere.
TEST_F(ShaderTest, EverySymbolAShaderTestsIsAVariantOrDefined) {
  std::set<std::string> variants, valued, defined, tested, used;
  const std::regex variantName(R"re(\{"(LUCENT_[A-Z0-9_]+)"\})re"),
      valuedName(R"re(Valued [a-zA-Z0-9]+\{"(LUCENT_[A-Z0-9_]+)"\})re"), define(R"(#\s*define\s+(LUCENT_[A-Z0-9_]+))"),
      condition(R"(#\s*(if|ifdef|ifndef|elif)\b([^\n]*))"), symbol(R"(LUCENT_[A-Z0-9_]+)");
  auto each = [&](const std::regex& re, int group, std::set<std::string>& out, const std::string& in) {
    for (auto it = std::sregex_iterator(in.begin(), in.end(), re); it != std::sregex_iterator(); ++it)
      out.insert((*it)[group].str());
  };
  for (const auto& [path, contents] : embedded::files()) {
    if (path.rfind("glsl/", 0) != 0) continue;
    std::string text(contents);
    if (path == "glsl/shared/variants.h") each(variantName, 1, variants, text), each(valuedName, 1, valued, text);
    each(define, 1, defined, text);
  }
  for (const auto& [path, contents] : embedded::files()) {
    if (path.rfind("glsl/", 0) != 0 || path == "glsl/shared/variants.h") continue;
    std::string text(contents);
    each(symbol, 0, used, text);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), condition); it != std::sregex_iterator(); ++it) {
      std::set<std::string> names;
      each(symbol, 0, names, (*it)[2].str());
      for (const std::string& name : names) {
        tested.insert(name);
        EXPECT_TRUE(variants.count(name) || defined.count(name))
            << path << " tests " << name << ", which is no variant and no glsl file defines";
      }
    }
  }
  EXPECT_GE(variants.size(), 25u);
  // A flag must change what compiles; a valued variant is read as a number (LUCENT_TILE_CAPACITY sizes an array).
  for (const std::string& name : variants)
    EXPECT_TRUE(valued.count(name) ? used.count(name) : tested.count(name)) << name << " is tested by no shader";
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
