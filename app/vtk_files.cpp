#include "app/vtk_files.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace silo::app {
namespace {

// Binary appended data (raw bytes after the XML header, not base64), LZ4-compressed: the noisy float
// arrays compress little at any level, the vertex cells' ids compress well. Measured on the paper
// scene's frames (30,000 spheres): 7.2 ms and 1.36 MB per VTP with LZ4, 28.8 ms and 1.0 MB with zlib
// level 1, 8.3 ms and 1.6 MB uncompressed; the frame files are written while the simulation runs.
// ParaView (VTK >= 8) reads LZ4 blocks.
template <class Writer>
void configure(Writer* w) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToLZ4();
}

template <class Array>
vtkNew<Array> named(const char* name, int components, vtkIdType tuples) {
  vtkNew<Array> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

}  // namespace

void write_frame_vtp(const std::string& path, const sim::Snapshot& s, double time_s) {
  const vtkIdType n = static_cast<vtkIdType>(s.x.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  auto velocity = named<vtkFloatArray>("velocity", 3, n);
  auto speed = named<vtkFloatArray>("speed", 1, n);
  auto vy = named<vtkFloatArray>("vy", 1, n);
  auto radius = named<vtkFloatArray>("radius", 1, n);
  auto tag = named<vtkIntArray>("tag", 1, n);
  vtkNew<vtkIdTypeArray> offsets, connectivity;  // one vertex cell per sphere
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, s.x[i], s.y[i], s.z[i]);
    const float v[3] = {static_cast<float>(s.vx[i]), static_cast<float>(s.vy[i]), static_cast<float>(s.vz[i])};
    velocity->SetTypedTuple(i, v);
    speed->SetValue(i, static_cast<float>(std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i] + s.vz[i] * s.vz[i])));
    vy->SetValue(i, v[1]);
    radius->SetValue(i, static_cast<float>(s.radius[i]));
    tag->SetValue(i, s.tag[i]);
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (vtkDataArray* a : {static_cast<vtkDataArray*>(velocity), static_cast<vtkDataArray*>(speed),
                          static_cast<vtkDataArray*>(vy), static_cast<vtkDataArray*>(tag), static_cast<vtkDataArray*>(radius)})
    poly->GetPointData()->AddArray(a);
  poly->GetPointData()->SetActiveVectors("velocity");
  poly->GetPointData()->SetActiveScalars("vy");
  auto t = named<vtkDoubleArray>("time_s", 1, 1);
  t->SetValue(0, time_s);
  auto step = named<vtkTypeInt64Array>("step", 1, 1);
  step->SetValue(0, s.step);
  poly->GetFieldData()->AddArray(t);
  poly->GetFieldData()->AddArray(step);

  const std::string tmp = path + ".partial";
  vtkNew<vtkXMLPolyDataWriter> w;
  configure(w.Get());
  w->SetFileName(tmp.c_str());
  w->SetInputData(poly);
  if (w->Write() != 1) throw std::runtime_error(path + ": VTK could not write the frame (vtkXMLPolyDataWriter)");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

void write_spacetime_vti(const std::string& path, const analysis::SpacetimeField& field,
                         const std::vector<double>& anomaly_m_per_s) {
  const std::size_t nt = field.n_times(), nh = field.n_heights();
  vtkNew<vtkImageData> image;
  image->SetDimensions(static_cast<int>(nt), static_cast<int>(nh), 1);
  const double dt = nt > 1 ? (field.time_s.back() - field.time_s.front()) / static_cast<double>(nt - 1) : 1.0;
  const double dh = nh > 1 ? (field.height_m.back() - field.height_m.front()) / static_cast<double>(nh - 1) : 1.0;
  image->SetOrigin(nt ? field.time_s.front() : 0.0, nh ? field.height_m.front() : 0.0, 0.0);
  image->SetSpacing(dt, dh, 1.0);
  // VTK's point order runs x (time) fastest; the stored field is [time × height] row-major.
  auto add = [&](const char* name, const std::vector<double>& rows) {
    auto a = named<vtkDoubleArray>(name, 1, static_cast<vtkIdType>(nt * nh));
    for (std::size_t k = 0; k < nt; ++k)
      for (std::size_t j = 0; j < nh; ++j) a->SetValue(static_cast<vtkIdType>(k + j * nt), rows[k * nh + j]);
    image->GetPointData()->AddArray(a);
  };
  add("vy_m_per_s", field.vy_m_per_s);
  if (field.phi.size() == nt * nh && nt * nh > 0) add("phi", field.phi);
  if (anomaly_m_per_s.size() == nt * nh && nt * nh > 0) add("anomaly_m_per_s", anomaly_m_per_s);
  image->GetPointData()->SetActiveScalars("vy_m_per_s");
  auto axis = [&](const char* name, const std::vector<double>& v) {
    auto a = named<vtkDoubleArray>(name, 1, static_cast<vtkIdType>(v.size()));
    for (std::size_t k = 0; k < v.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), v[k]);
    image->GetFieldData()->AddArray(a);
  };
  axis("time_s", field.time_s);
  axis("height_m", field.height_m);

  vtkNew<vtkXMLImageDataWriter> w;
  configure(w.Get());
  w->SetFileName(path.c_str());
  w->SetInputData(image);
  if (w->Write() != 1) throw std::runtime_error(path + ": VTK could not write the spacetime image (vtkXMLImageDataWriter)");
}

std::string pvd_text(const std::vector<PvdEntry>& entries) {
  std::string s = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  char line[512];
  for (const PvdEntry& e : entries) {
    std::snprintf(line, sizeof line, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" file=\"%s\"/>\n", e.time_s, e.file.c_str());
    s += line;
  }
  s += "  </Collection>\n</VTKFile>\n";
  return s;
}

}  // namespace silo::app
