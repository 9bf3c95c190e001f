// The files ParaView, VisIt and OVITO open (docs/outputs.md), read back with VTK's own readers and
// checked against run.h5 (StoreReader): one .vtp per /frames group with its state, frames.pvd's times,
// spacetime.vti equal to /spacetime, frames.dump's frames and ids, and summary.json's list of outputs.
// One run of the tiny scene (5 frames) is shared by the tests of the suite.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "analysis/baseline.h"
#include "app/render_output.h"
#include "app/store/store_reader.h"
#include "cli_support.h"

namespace {

namespace fs = std::filesystem;
using namespace silo::test;
using silo::store::StoreReader;

std::string the_run;  // the suite's run folder

class ViewerFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    the_run = fresh_dir("viewer-files");
    // An earlier run's frame in the folder: removed, not listed beside the new ones.
    fs::create_directories(the_run + "/vtk");
    std::ofstream(the_run + "/vtk/frame_000999.vtp") << "old";
    const Result r = run_silo("run " + tiny() + " --quiet --out " + the_run + " --set output.lammps_dump=true");
    ASSERT_EQ(r.code, 0) << r.output;
  }
};

struct PvdDataSet {
  double timestep;
  std::string file;
};

// frames.pvd's DataSet entries, through VTK's XML parser (Debian's VTK 9.1 has no vtkXMLCollectionReader;
// ParaView's vtkPVDReader is not in VTK).
std::vector<PvdDataSet> read_pvd(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  EXPECT_EQ(parser->Parse(), 1) << path;
  vtkXMLDataElement* root = parser->GetRootElement();
  std::vector<PvdDataSet> out;
  if (!root) return out;
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection) return out;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement* e = collection->GetNestedElement(k);
    if (std::string(e->GetName()) != "DataSet") continue;
    out.push_back({std::stod(e->GetAttribute("timestep")), e->GetAttribute("file")});
  }
  return out;
}

// Every /frames group has its .vtp in the collection, at its time, and no other file is listed.
void expect_collection_matches_store(const std::string& dir) {
  StoreReader reader(dir + "/run.h5");
  const auto frames = reader.list_frames();
  const auto pvd = read_pvd(dir + "/frames.pvd");
  int vtp = 0;
  for (const auto& e : fs::directory_iterator(dir + "/vtk")) vtp += e.path().extension() == ".vtp";
  ASSERT_EQ(pvd.size(), frames.size());
  EXPECT_EQ(vtp, static_cast<int>(frames.size()));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    char name[40];
    std::snprintf(name, sizeof name, "vtk/frame_%06lld.vtp", static_cast<long long>(frames[k].index));
    EXPECT_EQ(pvd[k].file, name);
    EXPECT_EQ(pvd[k].timestep, frames[k].time_s) << name;
    EXPECT_TRUE(fs::exists(dir + "/" + pvd[k].file)) << pvd[k].file;
  }
}

// Float32 copies of float64 values: equal within float rounding.
void expect_float_close(double vtk, double stored, const char* what, std::size_t i) {
  EXPECT_NEAR(vtk, stored, 1e-6 * std::max(1.0, std::abs(stored))) << what << " [" << i << "]";
}

TEST_F(ViewerFiles, OneVtpPerStoredFrameAtItsTime) {
  expect_collection_matches_store(the_run);
  EXPECT_FALSE(fs::exists(the_run + "/vtk/frame_000999.vtp")) << "an earlier run's frame";
  EXPECT_EQ(read_pvd(the_run + "/frames.pvd").size(), 5u);  // tiny: frames at 0, 0.2, …, 0.8 s
}

TEST_F(ViewerFiles, EachVtpHoldsTheStoredFrame) {
  StoreReader reader(the_run + "/run.h5");
  const auto frames = reader.list_frames();
  ASSERT_FALSE(frames.empty());
  for (const auto& info : frames) {
    const silo::sim::Snapshot s = reader.read_frame(info.index);
    char name[64];
    std::snprintf(name, sizeof name, "/vtk/frame_%06lld.vtp", static_cast<long long>(info.index));
    vtkNew<vtkXMLPolyDataReader> r;
    r->SetFileName((the_run + name).c_str());
    r->Update();
    vtkPolyData* p = r->GetOutput();
    ASSERT_EQ(p->GetNumberOfPoints(), static_cast<vtkIdType>(s.tag.size())) << name;
    EXPECT_EQ(p->GetNumberOfVerts(), p->GetNumberOfPoints());
    vtkPointData* pd = p->GetPointData();
    for (const char* a : {"velocity", "speed", "vy", "tag", "radius"}) ASSERT_NE(pd->GetArray(a), nullptr) << a << " in " << name;
    EXPECT_EQ(pd->GetArray("velocity")->GetNumberOfComponents(), 3);
    for (std::size_t i = 0; i < s.tag.size(); ++i) {
      const vtkIdType id = static_cast<vtkIdType>(i);
      double x[3];
      p->GetPoint(id, x);
      expect_float_close(x[0], s.x[i], "x", i);
      expect_float_close(x[1], s.y[i], "y", i);
      expect_float_close(x[2], s.z[i], "z", i);
      expect_float_close(pd->GetArray("vy")->GetTuple1(id), s.vy[i], "vy", i);
      expect_float_close(pd->GetArray("velocity")->GetComponent(id, 0), s.vx[i], "vx", i);
      expect_float_close(pd->GetArray("speed")->GetTuple1(id), std::hypot(s.vx[i], s.vy[i], s.vz[i]), "speed", i);
      expect_float_close(pd->GetArray("radius")->GetTuple1(id), s.radius[i], "radius", i);
      EXPECT_EQ(pd->GetArray("tag")->GetTuple1(id), s.tag[i]);
    }
    vtkFieldData* fd = p->GetFieldData();
    ASSERT_NE(fd->GetArray("time_s"), nullptr);
    EXPECT_EQ(fd->GetArray("time_s")->GetTuple1(0), info.time_s);
    ASSERT_NE(fd->GetArray("step"), nullptr);
    EXPECT_EQ(static_cast<std::int64_t>(fd->GetArray("step")->GetTuple1(0)), s.step);
  }
}

TEST_F(ViewerFiles, SpacetimeImageIsTheStoredField) {
  StoreReader reader(the_run + "/run.h5");
  const silo::store::SpacetimeData st = reader.read_spacetime();
  const std::size_t nt = st.time_s.size(), nh = st.height_m.size();
  ASSERT_GT(nt, 40u);
  vtkNew<vtkXMLImageDataReader> r;
  r->SetFileName((the_run + "/spacetime.vti").c_str());
  r->Update();
  vtkImageData* im = r->GetOutput();
  int dims[3];
  im->GetDimensions(dims);
  EXPECT_EQ(dims[0], static_cast<int>(nt));  // x = time
  EXPECT_EQ(dims[1], static_cast<int>(nh));  // y = height
  EXPECT_EQ(dims[2], 1);
  double origin[3], spacing[3];
  im->GetOrigin(origin);
  im->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(origin[0], st.time_s.front());
  EXPECT_DOUBLE_EQ(origin[1], st.height_m.front());
  EXPECT_NEAR(origin[0] + spacing[0] * static_cast<double>(nt - 1), st.time_s.back(), 1e-9);
  EXPECT_NEAR(origin[1] + spacing[1] * static_cast<double>(nh - 1), st.height_m.back(), 1e-9);
  vtkDataArray* vy = im->GetPointData()->GetArray("vy_m_per_s");
  vtkDataArray* anomaly = im->GetPointData()->GetArray("anomaly_m_per_s");
  ASSERT_NE(vy, nullptr);
  ASSERT_NE(anomaly, nullptr);
  vtkDataArray* phi = im->GetPointData()->GetArray("phi");
  EXPECT_EQ(phi != nullptr, !st.phi.empty());
  // The anomaly is the panel's: vy minus the centred running median, recomputed here from the stored vy.
  silo::analysis::CentredBaseline baseline(nh, silo::app::kAnomalyHalfWindowSamples);
  std::vector<double> expected(nt * nh, std::nan("")), delayed, base, residual;
  std::size_t ready = 0;
  for (std::size_t k = 0; k < nt; ++k) {
    const std::vector<double> col(st.vy_m_per_s.begin() + k * nh, st.vy_m_per_s.begin() + (k + 1) * nh);
    if (baseline.push(col, delayed, base, residual)) std::copy(residual.begin(), residual.end(), expected.begin() + ready++ * nh);
  }
  auto same = [](double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
  int finite_anomaly = 0;
  for (std::size_t k = 0; k < nt; ++k)
    for (std::size_t j = 0; j < nh; ++j) {
      const vtkIdType id = static_cast<vtkIdType>(k + j * nt);  // VTK: x (time) fastest
      ASSERT_TRUE(same(vy->GetTuple1(id), st.vy_m_per_s[k * nh + j])) << "vy at sample " << k << ", bin " << j;
      if (phi) {
        ASSERT_TRUE(same(phi->GetTuple1(id), st.phi[k * nh + j])) << "phi at sample " << k << ", bin " << j;
      }
      ASSERT_TRUE(same(anomaly->GetTuple1(id), expected[k * nh + j])) << "anomaly at sample " << k << ", bin " << j;
      finite_anomaly += std::isfinite(anomaly->GetTuple1(id));
    }
  EXPECT_GT(finite_anomaly, 0);
}

TEST_F(ViewerFiles, LammpsDumpHoldsEveryFrameWithItsIds) {
  StoreReader reader(the_run + "/run.h5");
  const auto frames = reader.list_frames();
  std::ifstream in(the_run + "/frames.dump");
  ASSERT_TRUE(in) << "frames.dump";
  std::string line;
  std::size_t frame = 0;
  while (std::getline(in, line)) {
    if (line != "ITEM: TIME") continue;
    ASSERT_LT(frame, frames.size());
    const silo::sim::Snapshot s = reader.read_frame(frames[frame].index);
    double time_s = 0;
    long long step = 0;
    std::size_t atoms = 0;
    in >> time_s >> std::ws;
    std::getline(in, line);
    EXPECT_EQ(line, "ITEM: TIMESTEP");
    in >> step >> std::ws;
    std::getline(in, line);
    EXPECT_EQ(line, "ITEM: NUMBER OF ATOMS");
    in >> atoms >> std::ws;
    std::getline(in, line);
    EXPECT_EQ(line, "ITEM: BOX BOUNDS ff ff ff");
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) in >> lo[d] >> hi[d];
    in >> std::ws;
    std::getline(in, line);
    EXPECT_EQ(line, "ITEM: ATOMS id type x y z vx vy vz radius");
    EXPECT_NEAR(time_s, frames[frame].time_s, 1e-12);
    EXPECT_EQ(step, s.step);
    ASSERT_EQ(atoms, s.tag.size());
    EXPECT_EQ(lo[0], 0.0);
    EXPECT_GT(hi[0], lo[0]);
    for (std::size_t i = 0; i < atoms; ++i) {
      long long id = 0;
      int type = 0;
      double x, y, z, vx, vy, vz, radius;
      in >> id >> type >> x >> y >> z >> vx >> vy >> vz >> radius;
      ASSERT_EQ(id, s.tag[i] + 1LL) << "frame " << frame << " atom " << i;
      EXPECT_EQ(type, 1);
      EXPECT_NEAR(y, s.y[i], 1e-7 * std::max(1.0, std::abs(s.y[i])));
      EXPECT_NEAR(vy, s.vy[i], 1e-7 * std::max(1.0, std::abs(s.vy[i])));
      EXPECT_GE(y, lo[1]);
      EXPECT_LE(y, hi[1]);
    }
    ++frame;
  }
  EXPECT_EQ(frame, frames.size());
}

// summary.json lists every file the run wrote, each of which is there (and nothing is left .partial).
TEST_F(ViewerFiles, SummaryListsEveryOutput) {
  const nlohmann::json outputs = read_json(the_run + "/summary.json")["outputs"];
  for (const char* name : {"run.h5", "frames.pvd", "spacetime.vti", "frames.dump", "movie.mp4", "spacetime.png",
                           "spacetime_anomaly.png", "frames/ (5 PNG)", "vtk/ (5 VTP)", "summary.json"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), name), outputs.end()) << name << " in " << outputs.dump();
  for (const auto& o : outputs) {
    const std::string n = o.get<std::string>();
    EXPECT_TRUE(fs::exists(the_run + "/" + n.substr(0, n.find(' ')))) << n;
  }
  for (const char* sub : {"", "/vtk"})
    for (const auto& e : fs::directory_iterator(the_run + sub)) EXPECT_NE(e.path().extension(), ".partial") << e.path();
  const nlohmann::json s = read_json(the_run + "/summary.json");
  EXPECT_GT(s["vtk"]["frame_write_median_s"].get<double>(), 0.0);
}

// silo render writes the same VTK files from the stored frames, byte for byte.
TEST_F(ViewerFiles, RenderWritesTheSameVtkFromTheStore) {
  const std::string again = fresh_dir("viewer-files-render");
  const Result r = run_silo("render " + the_run + "/run.h5 --out " + again + " --set output.movie=false --set output.png=false");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("frames.pvd"), std::string::npos) << r.output;
  auto bytes = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  for (const std::string f : {"frames.pvd", "spacetime.vti", "vtk/frame_000000.vtp", "vtk/frame_000004.vtp"})
    EXPECT_TRUE(bytes(the_run + "/" + f) == bytes(again + "/" + f)) << f << " differs";
}

// --no-render writes run.h5 and summary.json only, as before (silo render writes the VTK files later);
// output.vtk = false turns them off in a rendered run.
TEST(ViewerFilesOff, NoRenderAndVtkFalseWriteNoVtk) {
  const std::string a = fresh_dir("viewer-files-no-render");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --no-render --out " + a).code, 0);
  const std::string b = fresh_dir("viewer-files-vtk-off");
  ASSERT_EQ(run_silo("run " + tiny() + " --quiet --set output.vtk=false --set output.movie=false --out " + b).code, 0);
  for (const std::string& d : {a, b}) {
    EXPECT_FALSE(fs::exists(d + "/frames.pvd")) << d;
    EXPECT_FALSE(fs::exists(d + "/spacetime.vti")) << d;
    EXPECT_FALSE(fs::exists(d + "/vtk")) << d;
    EXPECT_FALSE(fs::exists(d + "/frames.dump")) << d;  // output.lammps_dump is off by default
  }
  EXPECT_TRUE(fs::exists(b + "/frames/frame_000000.png"));
}

// A run killed (SIGKILL: its files left .partial) and resumed keeps one .vtp per stored frame, a collection
// of them all and a dump of the same frames: those written after the checkpoint are dropped, as the
// store drops its own, and written again.
TEST(ViewerFilesResume, KilledAndResumedRunKeepsTheFilesWhole) {
  const std::string out = fresh_dir("viewer-files-resume");
  const pid_t pid = spawn_silo({"run", tiny(), "--quiet", "--out", out, "--set", "drain=60", "--set", "output.movie=false",
                                "--set", "output.png=false", "--set", "output.checkpoint_interval_s=0.5", "--set",
                                "output.lammps_dump=true"});
  ASSERT_GE(pid, 0);
  // Frame 6 is t = 1.2 s, after the checkpoint at 1.0 s.
  for (int k = 0; k < 600 && !fs::exists(out + "/vtk/frame_000006.vtp"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(fs::exists(out + "/run.h5.partial"));
  ASSERT_TRUE(fs::exists(out + "/frames.dump.partial"));
  const Result r = run_silo("run --resume " + out + "/run.h5.partial --quiet --set output.movie=false --set output.png=false "
                            "--set output.lammps_dump=true --set drain=1.5");
  ASSERT_EQ(r.code, 0) << r.output;
  expect_collection_matches_store(out);
  StoreReader reader(out + "/run.h5");
  const auto frames = reader.list_frames();
  EXPECT_GE(frames.size(), 8u);
  std::ifstream dump(out + "/frames.dump");
  std::vector<double> dump_times;
  for (std::string line; std::getline(dump, line);)
    if (line == "ITEM: TIME" && std::getline(dump, line)) dump_times.push_back(std::stod(line));
  ASSERT_EQ(dump_times.size(), frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) EXPECT_NEAR(dump_times[k], frames[k].time_s, 1e-12) << "dump frame " << k;
}

}  // namespace
