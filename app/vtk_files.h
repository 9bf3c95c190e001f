// VTK XML files of a run, written through VTK's own writers, for ParaView and VisIt (docs/outputs.md).
//
// VTK XML rather than XDMF: ParaView and VisIt open it with no reader plugin and no HDF5 layout to
// describe, VTK (already linked for drawing) writes it, and ParaView's .pvd collection reader turns the
// per-frame files into a time series. The files are binary appended (raw, not base64) with zlib
// compression. Frame arrays are float32 (a visualisation copy; run.h5 keeps the exact float64 state);
// the spacetime image is float64, value for value the stored field.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "analysis/spacetime.h"
#include "sim/snapshot.h"

namespace silo::app {

// One particle frame as vtkPolyData (vtkXMLPolyDataWriter): points = sphere centres (m), one vertex
// cell per sphere, point arrays velocity (3-vector, m/s), speed (m/s), vy (m/s), tag (int32),
// radius (m); field data time_s (simulated time since the opening, s) and step. Written to path through
// path.partial and a rename. Throws naming the file if VTK cannot write it.
void write_frame_vtp(const std::string& path, const sim::Snapshot& s, double time_s);

// The spacetime field as a 2-D vtkImageData (vtkXMLImageDataWriter): x = time (s), y = height (m),
// one point per (sample, bin); origin (t0, h0), spacing (mean sample interval, bin height). Point arrays
// vy_m_per_s, phi (if the field has it) and anomaly_m_per_s (if given, [time × height] like vy); field
// data time_s and height_m give the exact axes. Written to `path` as given (the caller renames).
void write_spacetime_vti(const std::string& path, const analysis::SpacetimeField& field,
                         const std::vector<double>& anomaly_m_per_s);

// A ParaView collection (.pvd): one DataSet per frame, timestep = simulated time (s), file relative to
// the .pvd's folder.
struct PvdEntry {
  double time_s;
  std::string file;
};
std::string pvd_text(const std::vector<PvdEntry>& entries);

}  // namespace silo::app
