// Running the silo binary from the CLI tests: stdout and stderr merged, the settled-packing cache in
// the test's temp dir.
#pragma once
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace silo::test {

struct Result {
  int code;
  std::string output;
};

inline std::string cache_env() { return "SILO_CACHE_DIR=" + ::testing::TempDir() + "/silo-cli-cache "; }

// Any shell command (stdout and stderr together), e.g. ffprobe on a run's movie.
inline Result run_silo_raw(const std::string& command) {
  Result r{-1, ""};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline Result run_silo(const std::string& args) { return run_silo_raw(cache_env() + std::string(SILO_BINARY) + " " + args); }

// Starts the silo binary with these arguments in a child process (the tests' settle cache, output to
// /dev/null) and returns its pid, for tests that signal a running silo.
inline pid_t spawn_silo(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const std::string cache = ::testing::TempDir() + "/silo-cli-cache";
  setenv("SILO_CACHE_DIR", cache.c_str(), 1);
  freopen("/dev/null", "w", stdout);
  freopen("/dev/null", "w", stderr);
  std::vector<char*> argv{const_cast<char*>(SILO_BINARY)};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execv(SILO_BINARY, argv.data());
  _exit(127);
}

inline std::string tiny() { return std::string(SILO_SOURCE_DIR) + "/tests/app/scenes/tiny.toml"; }

inline std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "/" + name;
  std::filesystem::remove_all(d);
  return d;
}

// A JSON file written by a run (summary.json, accuracy.json).
inline nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

}  // namespace silo::test
