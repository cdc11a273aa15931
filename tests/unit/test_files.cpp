#include "test_files.h"

#include <cstring>
#include <fstream>

namespace lucent::test {

std::filesystem::path scratchDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(LUCENT_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += table[(v >> s) & 63];
  }
  if (i + 1 == bytes.size()) {
    uint32_t v = uint8_t(bytes[i]) << 16;
    out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += "==";
  } else if (i + 2 == bytes.size()) {
    uint32_t v = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
    out += table[(v >> 18) & 63], out += table[(v >> 12) & 63], out += table[(v >> 6) & 63], out += "=";
  }
  return out;
}

std::string TriangleFile::binary() const {
  std::string bin(positions.size() * 4, '\0');
  std::memcpy(bin.data(), positions.data(), bin.size());
  std::string idx(indices.size() * 2, '\0');
  std::memcpy(idx.data(), indices.data(), idx.size());
  bin += idx;
  while (bin.size() % 4) bin += '\0';
  return bin;
}

nlohmann::json TriangleFile::json() const {
  using nlohmann::json;
  std::string bin = binary();
  size_t positionBytes = positions.size() * 4;
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", json::array({0})}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}})}}})},
      {"buffers",
       json::array({{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}})},
      {"bufferViews",
       json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positionBytes}},
                    {{"buffer", 0}, {"byteOffset", positionBytes}, {"byteLength", indices.size() * 2}}})},
      {"accessors",
       json::array({{{"bufferView", 0},
                     {"componentType", 5126},
                     {"count", positions.size() / 3},
                     {"type", "VEC3"},
                     {"min", {0, 0, 0}},
                     {"max", {1, 1, 0}}},
                    {{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}}})},
  };
  return doc;
}

std::string makeGlb(const nlohmann::json& json, const std::string& bin) { return makeGlb(json.dump(), bin); }

std::string makeGlb(std::string text, const std::string& bin) {
  while (text.size() % 4) text += ' ';
  std::string padded = bin;
  while (padded.size() % 4) padded += '\0';
  auto u32 = [](uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  uint32_t total = 12 + 8 + static_cast<uint32_t>(text.size()) + 8 + static_cast<uint32_t>(padded.size());
  return "glTF" + u32(2) + u32(total) + u32(static_cast<uint32_t>(text.size())) + "JSON" + text +
         u32(static_cast<uint32_t>(padded.size())) + std::string("BIN\0", 4) + padded;
}

void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace lucent::test
