// The sweep's figures (PNG through VTK's charts, render/chart_png.h) and its report, sweep.md, from a
// sweep table: what `silo sweep` and `silo sweep --merge` write beside sweep.json once the table is
// written. The figures are the paper's: the Γ phase space with iso-Γ lines; c and f against Γ with
// their power-law fits; c against G per E; c/c0 against v_G/c0 with the fit and the 1/5 and 1/6 laws;
// the discharge against D (2D Beverloo fit) and against G (√G).
#pragma once
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "app/sweep/sweep_fits.h"

namespace silo::app {

// What was written.
struct SweepFigureFiles {
  std::vector<std::string> figures;  // paths of the PNGs written
  std::vector<std::string> skipped;  // "name: why" for figures with nothing to draw
  std::string report;                // path of sweep.md
};

// Writes DIR/figures/*.png and DIR/sweep.md for the table (sweep.json's content).
SweepFigureFiles write_sweep_figures(const nlohmann::json& table, const std::filesystem::path& dir);

// The report's Markdown (the fits' numbers, the per-point table, each claim with its verdict).
std::string sweep_report_markdown(const nlohmann::json& table, const SweepFits& fits, const std::vector<std::string>& figures);

}  // namespace silo::app
