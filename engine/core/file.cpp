#include "core/file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace lucent {

std::string readFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("{}: file not found", path.string());
  if (std::filesystem::is_directory(path, ec)) fail("{}: is a directory, not a file", path.string());
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("{}: cannot open: {}", path.string(), std::strerror(errno));
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) fail("{}: read error", path.string());
  return contents.str();
}

void createFolder(const std::filesystem::path& folder, const std::filesystem::path& forPath) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    fail("{}: cannot create the folder {}: {}", forPath.string(), folder.string(),
         ec ? ec.message() : "a file of that name is in the way");
}

void createParentFolder(const std::filesystem::path& path) {
  if (path.has_parent_path()) createFolder(path.parent_path(), path);
}

namespace {
void write(const std::filesystem::path& path, const std::string& contents, std::ios::openmode mode) {
  createParentFolder(path);
  std::ofstream out(path, mode);
  if (!out) fail("{}: cannot open for writing: {}", path.string(), std::strerror(errno));
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) fail("{}: write error", path.string());
}
}  // namespace

void writeFile(const std::filesystem::path& path, const std::string& contents) {
  write(path, contents, std::ios::binary);
}

void appendFile(const std::filesystem::path& path, const std::string& contents) {
  write(path, contents, std::ios::binary | std::ios::app);
}

}  // namespace lucent
