#include "app/output_dir.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace silo::app {

OutputDir::OutputDir(std::string path) : path_(std::move(path)) {
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec || !std::filesystem::is_directory(path_))
    throw std::runtime_error("--out " + path_ + ": cannot create the output folder (" + ec.message() + ")");
  if (access(path_.c_str(), W_OK) != 0) throw std::runtime_error("--out " + path_ + ": the output folder is not writable");
}

std::string OutputDir::temp_path(const std::string& name) {
  names_.push_back(name);
  const std::string p = path_ + "/" + name + ".partial";
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(p).parent_path(), ec);
  return p;
}

void OutputDir::commit_all() {
  for (const auto& n : names_) {
    const std::string from = path_ + "/" + n + ".partial", to = path_ + "/" + n;
    if (std::filesystem::exists(from)) std::rename(from.c_str(), to.c_str());
  }
}

}  // namespace silo::app
