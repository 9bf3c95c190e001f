#include "app/data_dir.h"

#include <filesystem>
#include <system_error>

namespace silo::app {
namespace fs = std::filesystem;

std::string installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.parent_path().filename() != "bin") return "";
  const fs::path data = exe.parent_path().parent_path() / "share" / "silo";
  return fs::is_directory(data, ec) ? data.string() : "";
}

std::string find_data_file(const std::string& arg, const std::string& kind) {
  std::error_code ec;
  if (arg.empty() || fs::exists(arg, ec) || arg.find('/') != std::string::npos) return arg;
  const std::string data = installed_data_dir();
  if (data.empty()) return arg;
  for (const std::string& name : {arg, arg + ".toml"}) {
    const fs::path p = fs::path(data) / kind / name;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return arg;
}

}  // namespace silo::app
