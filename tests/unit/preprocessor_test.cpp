#include "shader/preprocessor.h"

#include <gtest/gtest.h>

#include <map>

#include "core/error.h"

namespace lucent {
namespace {

ShaderFileReader readerFor(const std::map<std::string, std::string>& files) {
  return [files](const std::string& path) {
    auto it = files.find(path);
    if (it == files.end()) fail("{}: not found", path);
    return it->second;
  };
}

TEST(Preprocessor, ExpandsIncludesOnceWithLineDirectives) {
  auto read =
      readerFor({{"main.comp", "#version 450\nint a;\n#include \"lib/x.glsl\"\n#include \"lib/x.glsl\"\nint b;\n"},
                 {"lib/x.glsl", "#pragma once\nint x;\n"}});
  ExpandedShader out = expandShader("main.comp", read, {"FOO 1"});
  EXPECT_EQ(out.files, (std::vector<std::string>{"main.comp", "lib/x.glsl"}));
  EXPECT_EQ(out.source, "#version 450\n#define FOO 1\n#line 2 0\nint a;\n#line 1 1\n\nint x;\n#line 4 0\n\nint b;\n");
}

TEST(Preprocessor, MissingIncludeNamesTheIncludingFileAndLine) {
  auto read = readerFor({{"a.frag", "#version 450\n\n#include \"missing.glsl\"\n"}});
  try {
    expandShader("a.frag", read);
    FAIL();
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "glsl/a.frag:3: cannot find include \"missing.glsl\"");
  }
}

TEST(Preprocessor, VersionMustComeFirst) {
  auto read = readerFor({{"a.frag", "// comment\n#version 450\n"}});
  EXPECT_THROW(expandShader("a.frag", read), Error);
}

TEST(Preprocessor, MapsMesaAndNvidiaLogLines) {
  std::vector<std::string> files = {"passes/a.comp", "lib/b.glsl"};
  EXPECT_EQ(mapCompilerLog("1:12(5): error: `x' undeclared\n", files), "glsl/lib/b.glsl:12:5: error: `x' undeclared\n");
  EXPECT_EQ(mapCompilerLog("0(7) : error C1008: undefined variable \"x\"\n", files),
            "glsl/passes/a.comp:7: error C1008: undefined variable \"x\"\n");
  EXPECT_EQ(mapCompilerLog("something else\n", files), "something else\n");
}

TEST(Preprocessor, EmbeddedShadersAreReadable) {
  EXPECT_NE(readShaderFile("passes/lighting.comp").find("#version 450"), std::string::npos);
  EXPECT_THROW(readShaderFile("passes/nope.comp"), Error);
}

}  // namespace
}  // namespace lucent
