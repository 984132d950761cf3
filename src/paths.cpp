#include "springopt/paths.hpp"

#include <filesystem>

namespace springopt {

std::string folder_of(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string resolve_path(const std::string& base_dir, const std::string& name) {
  const std::filesystem::path f(name);
  return f.is_absolute() || base_dir.empty() ? name : (std::filesystem::path(base_dir) / f).string();
}

}  // namespace springopt
