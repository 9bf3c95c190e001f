// The renderer as a sink of a run: each drawn Frame becomes a PNG and a movie frame with the live
// spacetime panel and the tracked fronts; the end of the run writes the whole-run spacetime image.
#pragma once
#include <deque>
#include <memory>

#include "analysis/baseline.h"
#include "app/output_dir.h"
#include "app/run_consumer.h"
#include "app/spacetime_history.h"
#include "render/run_sink.h"

namespace silo::app {

// Half window D, in samples, of the anomaly the panel and spacetime_anomaly.png show (vy minus the centred
// running median of 2D + 1 samples; the real-run tracker's detrend, analysis/run_wave_config.h, at silo's
// own sample interval). spacetime.vti's anomaly_m_per_s is the same field.
inline constexpr int kAnomalyHalfWindowSamples = 16;

// The renderer's settings, colour range and labels for a scene (shared by `silo run` and `silo render`).
render::RenderOptions render_options(const Scene& scene);
double vy_range_m_per_s(const Scene& scene);
// The movie's playback speed: simulated seconds per second of movie (output.frame_interval_s x
// output.movie_fps; 20 fps at 0.1 s is 2 s a second, twice real time). NaN without periodic frames.
double movie_simulated_s_per_movie_s(const Scene& scene);
// The movie's comment metadata: that speed in words, and the scene's name.
std::string movie_comment(const Scene& scene);
render::FrameLabels scene_labels(const Scene& scene);

// The fronts of both reports as drawn: the flow waves' fronts tagged "F" (a finished one only if its
// speed is the measured waves'; *not_drawn counts the others), the static front's "S" (the ids of
// summary.json's "waves" and "waves_static").
std::vector<render::FrontMark> front_marks(const analysis::RunWaves& w, int* not_drawn = nullptr);
// The trackers' state at a frame as every frame shows it (silo run's PNGs and movie, silo gui's window):
// the running estimates with their errors in the header, the live and the finished fronts of both kinds.
// `now` is WaveTrackers::report() at that frame.
void mark_waves(const analysis::RunWaves& now, render::FrameInput* in);

class RenderOutput : public FrameSink {
 public:
  // first_frame_index: the PNG numbering starts there (a resumed run continues after its frames).
  RenderOutput(const Scene& scene, OutputDir& out, std::vector<double> heights_m, int first_frame_index = 0);
  void consume(const Frame& f, const WaveTrackers& trackers) override;
  void finish(const analysis::RunWaves& report) override;
  void replay(const Frame& f) override { add_columns(f); }
  render::RenderTimings timings() const { return sink_->timings(); }
  const std::string& error() const { return sink_->error(); }

 private:
  void add_columns(const Frame& f);
  // The panel's field (raw vy or its anomaly) with its height axis and robust colour range.
  render::SpacetimeField panel_field(bool anomaly) const;
  const Scene& scene_;
  std::unique_ptr<render::RunRenderSink> sink_;
  SpacetimeHistory history_;          // raw mean vy
  SpacetimeHistory anomaly_history_;  // vy − centred running median (the tracker's detrend), delayed by its half window
  analysis::CentredBaseline baseline_;
  std::deque<double> pending_times_;  // times of the columns the baseline still holds back
  double vy_range_ = 1.0;             // the discs' colour range
  double column_top_m_ = 0;           // highest particle top seen (the column only shrinks)
};

}  // namespace silo::app
