// Whole-file reads and writes with errors that name the file.
#pragma once

#include <filesystem>
#include <string>

namespace lucent {

std::string readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::string& contents);
void appendFile(const std::filesystem::path& path, const std::string& contents);  // creates it when missing
// Creates `folder` and its parents; an error names `forPath` (the file to be written there) and why it cannot.
void createFolder(const std::filesystem::path& folder, const std::filesystem::path& forPath);
void createParentFolder(const std::filesystem::path& path);  // the folder `path` is written into

}  // namespace lucent
