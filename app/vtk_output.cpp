#include "app/vtk_output.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "app/render_output.h"

namespace silo::app {
namespace {

std::string frame_file(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "vtk/frame_%06d.vtp", index);
  return name;
}

}  // namespace

VtkOutput::VtkOutput(OutputDir& out, std::vector<double> heights_m, int first_frame_index, std::vector<PvdEntry> earlier)
    : dir_(out.path()),
      pvd_partial_(out.temp_path("frames.pvd")),
      vti_partial_(out.temp_path("spacetime.vti")),
      next_index_(first_frame_index),
      entries_(std::move(earlier)),
      heights_m_(std::move(heights_m)),
      record_(heights_m_.size(), 3),
      baseline_(heights_m_.size(), kAnomalyHalfWindowSamples) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(dir_) / "vtk", ec);
  if (ec) throw std::runtime_error(dir_ + "/vtk: cannot create the folder (" + ec.message() + ")");
}

void VtkOutput::add_columns(const Frame& f) {
  const std::size_t nh = heights_m_.size();
  std::vector<double> delayed, base, residual;
  for (const analysis::Column& c : f.columns) {
    if (c.vy_m_per_s.size() != nh) throw std::invalid_argument("VtkOutput: a spacetime column of the wrong size");
    record_.add_time(samples_, c.time_s);
    record_.add_row(samples_, 0, c.vy_m_per_s);
    if (c.phi.size() == nh)
      record_.add_row(samples_, 1, c.phi);
    else
      every_sample_has_phi_ = false;
    ++samples_;
    if (baseline_.push(c.vy_m_per_s, delayed, base, residual)) record_.add_row(next_anomaly_row_++, 2, residual);
  }
}

void VtkOutput::consume(const Frame& f, const WaveTrackers&) {
  add_columns(f);
  if (!f.draw || !f.snapshot) return;
  const auto t0 = std::chrono::steady_clock::now();
  const std::string file = frame_file(next_index_++);
  write_frame_vtp(dir_ + "/" + file, *f.snapshot, f.time_s);
  entries_.push_back({f.time_s, file});
  write_text_atomically(pvd_partial_, pvd_text(entries_));
  write_s_.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  ++frames_written_;
}

void VtkOutput::finish(const analysis::RunWaves&) {
  write_text_atomically(pvd_partial_, pvd_text(entries_));
  if (record_.columns() == 0) return;
  analysis::SpacetimeField field;
  field.height_m = heights_m_;
  field.time_s = record_.times_s();
  field.vy_m_per_s = record_.field(0);
  if (every_sample_has_phi_) field.phi = record_.field(1);
  write_spacetime_vti(vti_partial_, field, record_.field(2));
}

double VtkOutput::frame_write_median_s() const {
  if (write_s_.empty()) return 0;
  std::vector<double> v = write_s_;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

std::vector<PvdEntry> keep_vtk_frames(const std::string& dir, const std::vector<double>& frame_times_s) {
  namespace fs = std::filesystem;
  std::vector<PvdEntry> entries;
  for (std::size_t k = 0; k < frame_times_s.size(); ++k) {
    const std::string file = frame_file(static_cast<int>(k));
    if (fs::exists(fs::path(dir) / file)) entries.push_back({frame_times_s[k], file});
  }
  std::error_code ec;
  if (fs::is_directory(fs::path(dir) / "vtk"))
    for (const auto& e : fs::directory_iterator(fs::path(dir) / "vtk")) {
      const std::string n = e.path().filename().string();
      if (n.rfind("frame_", 0) == 0 && e.path().extension() == ".vtp" &&
          std::atoi(n.c_str() + 6) >= static_cast<int>(frame_times_s.size()))
        fs::remove(e.path(), ec);
    }
  return entries;
}

}  // namespace silo::app
