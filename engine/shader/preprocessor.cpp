#include "shader/preprocessor.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/file.h"
#include "embedded/embedded.h"

namespace lucent {
namespace {

struct Expander {
  const ShaderFileReader& read;
  ExpandedShader out;
  std::set<std::string> included;

  int fileIndex(const std::string& path) {
    auto it = std::find(out.files.begin(), out.files.end(), path);
    if (it != out.files.end()) return static_cast<int>(it - out.files.begin());
    out.files.push_back(path);
    return static_cast<int>(out.files.size() - 1);
  }

  // Appends `path` to out.source. `isRoot`: its #version line was already consumed.
  void expand(const std::string& path, const std::string& text, int firstLine, const std::string& includer) {
    (void)includer;
    static const std::regex includeLine(R"(^\s*#\s*include\s*"([^"]+)\"\s*$)");
    static const std::regex pragmaOnce(R"(^\s*#\s*pragma\s+once\s*$)");
    int index = fileIndex(path);
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    bool needLine = true;
    while (std::getline(lines, line)) {
      ++number;
      if (number < firstLine) continue;
      if (needLine) {
        out.source += fmt::format("#line {} {}\n", number, index);
        needLine = false;
      }
      std::smatch match;
      if (std::regex_match(line, match, includeLine)) {
        std::string child = match[1].str();
        if (!included.insert(child).second) {
          out.source += "\n";
          continue;
        }
        std::string childText;
        try {
          childText = read(child);
        } catch (const Error&) {
          fail("glsl/{}:{}: cannot find include \"{}\"", path, number, child);
        }
        expand(child, childText, 1, path);
        needLine = true;
        out.source += fmt::format("#line {} {}\n", number + 1, index);
        needLine = false;
        continue;
      }
      if (std::regex_match(line, pragmaOnce)) {
        out.source += "\n";
        continue;
      }
      out.source += line;
      out.source += '\n';
    }
  }
};

}  // namespace

ExpandedShader expandShader(const std::string& path, const ShaderFileReader& read,
                            const std::vector<std::string>& defines) {
  std::string text = read(path);
  Expander expander{read, {}, {path}};
  // The #version line must come first; defines follow it.
  std::istringstream lines(text);
  std::string first;
  std::getline(lines, first);
  if (first.rfind("#version", 0) != 0) fail("glsl/{}:1: the first line must be #version", path);
  expander.out.source = first + "\n";
  for (const std::string& define : defines) expander.out.source += "#define " + define + "\n";
  expander.expand(path, text, 2, "");
  return std::move(expander.out);
}

std::string mapCompilerLog(const std::string& log, const std::vector<std::string>& files) {
  // Mesa: "0:12(5): error: ...". NVIDIA: "0(12) : error C0000: ...".
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\):\s*(.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream lines(log);
  std::string line, mapped;
  auto fileName = [&](const std::string& index) {
    size_t i = std::stoul(index);
    return i < files.size() ? "glsl/" + files[i] : "<source " + index + ">";
  };
  while (std::getline(lines, line)) {
    std::smatch match;
    if (std::regex_match(line, match, mesa))
      mapped += fmt::format("{}:{}:{}: {}\n", fileName(match[1]), match[2].str(), match[3].str(), match[4].str());
    else if (std::regex_match(line, match, nvidia))
      mapped += fmt::format("{}:{}: {}\n", fileName(match[1]), match[2].str(), match[3].str());
    else if (!line.empty())
      mapped += line + "\n";
  }
  return mapped;
}

std::string readShaderFile(const std::string& path) {
  if (const char* directory = std::getenv("LUCENT_GLSL_DIR"); directory && *directory)
    return readFile(std::filesystem::path(directory) / path);
  const auto& files = embedded::files();
  auto it = files.find("glsl/" + path);
  if (it == files.end()) fail("glsl/{}: no such shader file", path);
  return std::string(it->second);
}

}  // namespace lucent
