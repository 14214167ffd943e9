#pragma once

#include <filesystem>
#include <string>

namespace gw::model {

/// The whole content of a file; throws LoadError "FILE: cannot open the file: reason".
std::string readTextFile(const std::filesystem::path &file);

} // namespace gw::model
