// The results of `silo accuracy` and their three views: the table on stdout, accuracy.json (SI
// units in the key names) and the recommendation (the fastest rung within the allowed errors).
#pragma once
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>
#include <vector>

#include "app/accuracy/accuracy_drain.h"
#include "app/accuracy/accuracy_metrics.h"
#include "app/accuracy/accuracy_rungs.h"

namespace silo::app {

struct RungResult {
  Rung rung;
  std::vector<std::string> overrides;     // the full overrides that select it (reference's + its own)
  bool available = false;                 // false: refused by validation, or failed while draining
  std::string unavailable_reason;         // the validation message or the engine's error
  DrainRun run;                           // when available
  RungErrors errors;                      // against the reference, when available
  // speed-up = reference stepping wall time / this rung's, as the median over the interleaving windows of
  // the per-window ratio (robust to the stalls of a shared machine); speedup_total is the ratio of the totals.
  double speedup = analysis::kNaN;
  double speedup_total = analysis::kNaN;
  double particle_steps_per_s = analysis::kNaN;
};

struct AccuracyResult {
  std::string scene_name, scene_source;
  std::vector<std::string> user_sets;     // --set options
  std::size_t particles = 0;
  double drain_s = 0;                     // simulated drain per rung
  double sample_interval_s = 0;           // the reference's spacetime sample interval
  std::string out_dir;
  std::vector<RungResult> rungs;          // rungs[0] is the reference
};

// The fastest available rung that keeps within the allowed errors (the reference at worst), never the replica.
const RungResult& recommended(const AccuracyResult& r);
// The fastest available rung consistent with the reference (within the bounds or not significantly off).
const RungResult& recommended_consistent(const AccuracyResult& r);
// Median over windows of reference window wall time / rung window wall time (NaN without windows).
double window_median_speedup(const DrainRun& ref, const DrainRun& rung);
// accuracy.json.
nlohmann::json to_json(const AccuracyResult& r);
// The readable table, the reference's values, notes and the recommendation.
void print_report(const AccuracyResult& r, std::FILE* out);

}  // namespace silo::app
