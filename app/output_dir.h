// OutputDir: the --out folder of a run. Files are written under a temporary name
// (NAME.partial) and renamed when the run ends, so a folder never holds a half-written file
// under its final name; a killed run leaves its .partial files, which stay readable.
#pragma once
#include <string>
#include <vector>

namespace silo::app {

class OutputDir {
 public:
  explicit OutputDir(std::string path);          // creates it; throws naming the folder if not writable
  const std::string& path() const { return path_; }
  std::string temp_path(const std::string& name);  // registers name, returns DIR/name.partial
  std::string final_path(const std::string& name) const { return path_ + "/" + name; }
  void commit_all();                                 // renames every registered file
  std::vector<std::string> committed_names() const { return names_; }
  // Removes frames/frame_*.png left by an earlier run in this folder (a new run writes its own from
  // frame_000000; fewer frames would leave the old ones beside them); returns how many.
  int remove_earlier_frames();

 private:
  std::string path_;
  std::vector<std::string> names_;
};

// Writes text to path through path.partial and a rename: readers see the old file or the new one, never
// half of one (replicas.json, sweep.json, sweep.csv). Throws naming the file if it cannot be written.
void write_text_atomically(const std::string& path, const std::string& text);

}  // namespace silo::app
