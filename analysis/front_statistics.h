// Numbers computed from a list of confirmed fronts: their mean speed, the rate at which they pass a
// reference height, and the height spacing of consecutive coexisting fronts.
#pragma once
#include <vector>

#include "analysis/wave_report.h"

namespace silo::analysis {

// Mean of the fronts' speeds: ± std/sqrt(n) for n ≥ 2, the front's own fit error for n = 1.
Measured mean_front_speed(const std::vector<const Front*>& fronts);

// The height crossed by the most fronts (each front spans birth_height..death_height), searched over
// the given candidate heights; ties go to the lowest. NaN if there are no fronts.
double reference_height(const std::vector<const Front*>& fronts, const std::vector<double>& candidates_m);

// Fronts per second passing height y_ref. Passage times t_i = t_birth + (y_ref − h_birth)/c of the
// fronts spanning y_ref, sorted; intervals Δ_i; an interval longer than 1.6 × the median counts as
// m_i = round(Δ_i / median) periods (a front missed there). f = Σ m_i / (t_last − t_first);
// σ_f = f · sqrt[(σ_T/T)² + (dt/(t_last − t_first))²] with σ_T the std of Δ_i/m_i over sqrt(count).
Measured passage_frequency(const std::vector<const Front*>& fronts, double y_ref_m, double sample_interval_s,
                           int min_fronts);

// Spacing of consecutive fronts (by passage order at y_ref): for each pair alive at the same time, the
// difference of their fitted heights at the middle of their common time; mean ± std/sqrt(n), n ≥ 2.
Measured front_spacing(const std::vector<const Front*>& fronts, double y_ref_m);

}  // namespace silo::analysis
