// Small helpers shared by the estimators: parabolic peak refinement and robust statistics.
#pragma once
#include <vector>

namespace silo::analysis {

// Offset in (−½, ½) of the vertex of the parabola through (−1, ym), (0, y0), (1, yp); 0 if not a maximum.
double parabola_offset(double ym, double y0, double yp);
// Median of the values (copy; NaN for an empty list).
double median_of(std::vector<double> v);
// Median absolute deviation from the median, scaled by 1.4826 (σ for Gaussian data).
double mad_sigma(const std::vector<double>& v);
// Mean and sample standard deviation.
void mean_std(const std::vector<double>& v, double& mean, double& std);

}  // namespace silo::analysis
