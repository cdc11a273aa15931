// Whole-file reads and writes with errors that name the file.
#pragma once

#include <filesystem>
#include <string>

namespace lucent {

std::string readFile(const std::filesystem::path& path);
void writeFile(const std::filesystem::path& path, const std::string& contents);
void appendFile(const std::filesystem::path& path, const std::string& contents);  // creates it when missing

}  // namespace lucent
