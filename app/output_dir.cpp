#include "app/output_dir.h"
#include <fstream>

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

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write " + tmp);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

int OutputDir::remove_earlier_frames() {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(path_ + "/frames", ec)) {
    const std::string name = entry.path().filename().string();
    const bool ours = name.rfind("frame_", 0) == 0 && name.size() > 10 && name.compare(name.size() - 4, 4, ".png") == 0;
    std::error_code rm;
    if (ours && std::filesystem::remove(entry.path(), rm)) ++removed;
  }
  return removed;
}

}  // namespace silo::app
