// Builds small glTF documents for the import tests: a valid one-triangle file that each bad-input test breaks in
// exactly one way.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace lucent::test {

std::filesystem::path scratchDir(const std::string& name);  // empty directory under the test output dir
std::string base64(const std::string& bytes);

struct TriangleFile {
  std::vector<float> positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::vector<uint16_t> indices = {0, 1, 2};
  std::string binary() const;   // positions then indices, 4-byte aligned
  nlohmann::json json() const;  // buffer embedded as a data URI
};

// A .glb container around `json` and `bin`.
std::string makeGlb(const nlohmann::json& json, const std::string& bin);
std::string makeGlb(std::string jsonText, const std::string& bin);
void write(const std::filesystem::path& path, const std::string& bytes);

}  // namespace lucent::test
