#include "render/chart_png.h"

#include <vtkAxis.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <exception>
#include <limits>

#include "render/offscreen_context.h"
#include "render/png_io.h"

namespace silo::render {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

vtkSmartPointer<vtkTable> make_table(const std::vector<double>& x, const std::vector<double>& y) {
  auto t = vtkSmartPointer<vtkTable>::New();
  auto cx = vtkSmartPointer<vtkDoubleArray>::New();
  auto cy = vtkSmartPointer<vtkDoubleArray>::New();
  cx->SetName("x");
  cy->SetName("y");
  t->AddColumn(cx);
  t->AddColumn(cy);
  t->SetNumberOfRows(static_cast<vtkIdType>(x.size()));
  for (std::size_t i = 0; i < x.size(); ++i) {
    t->SetValue(static_cast<vtkIdType>(i), 0, x[i]);
    t->SetValue(static_cast<vtkIdType>(i), 1, y[i]);
  }
  return t;
}

void style_axis(vtkAxis* a, const std::string& title, bool log) {
  a->SetTitle(title);
  a->SetLogScale(log);
  a->GetTitleProperties()->SetFontSize(15);
  a->GetLabelProperties()->SetFontSize(13);
}

}  // namespace

bool write_chart_png(const std::string& path, const ChartSpec& spec, std::string* error) {
  try {
    auto usable = [&](double x, double y) {
      return std::isfinite(x) && std::isfinite(y) && (!spec.log_x || x > 0) && (!spec.log_y || y > 0);
    };
    auto chart = vtkSmartPointer<vtkChartXY>::New();
    chart->SetTitle(spec.title);
    chart->GetTitleProperties()->SetFontSize(17);
    style_axis(chart->GetAxis(vtkAxis::BOTTOM), spec.x_label, spec.log_x);
    style_axis(chart->GetAxis(vtkAxis::LEFT), spec.y_label, spec.log_y);
    std::vector<vtkSmartPointer<vtkTable>> tables;  // the plots hold pointers to their tables
    int drawn = 0, labelled = 0;
    for (const ChartSeries& s : spec.series) {
      std::vector<double> x, y;
      // Error bars: (x, y − e), (x, y + e), then a NaN point that breaks the line before the next bar.
      std::vector<double> ex, ey;
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!usable(s.x[i], s.y[i])) continue;
        x.push_back(s.x[i]);
        y.push_back(s.y[i]);
        const double e = i < s.y_err.size() ? s.y_err[i] : kNaN;
        if (!(e > 0)) continue;
        double lo = s.y[i] - e;
        if (spec.log_y && !(lo > 0)) lo = s.y[i] * 1e-3;  // a bar reaching zero ends at the axis
        ex.insert(ex.end(), {s.x[i], s.x[i], kNaN});
        ey.insert(ey.end(), {lo, s.y[i] + e, kNaN});
      }
      if (x.empty()) continue;
      ++drawn;
      tables.push_back(make_table(x, y));
      // A line needs two points (VTK logs an error for one): a lone point is drawn as a marker.
      vtkPlot* p = chart->AddPlot(s.line && x.size() >= 2 ? vtkChart::LINE : vtkChart::POINTS);
      p->SetInputData(tables.back(), 0, 1);
      p->SetColor(s.color.r, s.color.g, s.color.b, 255);
      p->SetWidth(s.line_width);
      p->SetLabel(s.label);
      p->SetLegendVisibility(!s.label.empty());
      labelled += !s.label.empty();
      if (s.dashed) p->GetPen()->SetLineType(vtkPen::DASH_LINE);
      if (auto* pts = vtkPlotPoints::SafeDownCast(p)) {
        pts->SetMarkerStyle(s.markers ? vtkPlotPoints::CIRCLE : vtkPlotPoints::NONE);
        pts->SetMarkerSize(s.marker_size);
      }
      if (!ex.empty()) {
        tables.push_back(make_table(ex, ey));
        vtkPlot* bars = chart->AddPlot(vtkChart::LINE);
        bars->SetInputData(tables.back(), 0, 1);
        bars->SetColor(s.color.r, s.color.g, s.color.b, 255);
        bars->SetWidth(1.5f);
        bars->SetLegendVisibility(false);
        if (auto* b = vtkPlotPoints::SafeDownCast(bars)) b->SetMarkerStyle(vtkPlotPoints::NONE);
      }
    }
    if (drawn == 0) {
      if (error) *error = "chart '" + spec.title + "': no drawable point";
      return false;
    }
    chart->SetShowLegend(labelled > 0);
    chart->GetLegend()->GetLabelProperties()->SetFontSize(13);
    // The legend goes in the corner that hides the fewest data points (top right unless that one hides
    // more: a rising law, such as c/c0 against v_G/c0, has its largest points there).
    {
      std::vector<std::pair<double, double>> pts;
      for (const ChartSeries& sr : spec.series)
        for (std::size_t i = 0; i < sr.x.size() && i < sr.y.size(); ++i)
          if (usable(sr.x[i], sr.y[i])) pts.emplace_back(spec.log_x ? std::log10(sr.x[i]) : sr.x[i], spec.log_y ? std::log10(sr.y[i]) : sr.y[i]);
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& [x, y] : pts) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      const int rows = std::max(1, labelled);
      const double box_w = 0.4, box_h = std::min(0.6, 0.06 * rows + 0.04);  // the legend's share of the plot
      int best = 0, best_count = -1;
      for (int corner = 0; corner < 4; ++corner) {  // top right, top left, bottom right, bottom left
        const bool right = corner % 2 == 0, top = corner < 2;
        int count = 0;
        for (const auto& [x, y] : pts) {
          const double u = x1 > x0 ? (x - x0) / (x1 - x0) : 0.5, v = y1 > y0 ? (y - y0) / (y1 - y0) : 0.5;
          if ((right ? u >= 1 - box_w : u <= box_w) && (top ? v >= 1 - box_h : v <= box_h)) ++count;
        }
        if (best_count < 0 || count < best_count) best = corner, best_count = count;
      }
      chart->GetLegend()->SetHorizontalAlignment(best % 2 == 0 ? vtkChartLegend::RIGHT : vtkChartLegend::LEFT);
      chart->GetLegend()->SetVerticalAlignment(best < 2 ? vtkChartLegend::TOP : vtkChartLegend::BOTTOM);
    }
    OffscreenContext ctx(spec.width_px, spec.height_px);
    auto actor = vtkSmartPointer<vtkContextActor>::New();
    actor->GetScene()->AddItem(chart);
    ctx.renderer()->SetBackground(1, 1, 1);
    ctx.renderer()->AddActor(actor);
    // With log axes VTK 9.1 draws no plot on the first render (it lays out the axes): render twice.
    ctx.render();
    ctx.render();
    RgbImage img;
    ctx.read(&img);
    return write_png(path, img, error);
  } catch (const std::exception& e) {
    if (error) *error = std::string("chart '") + spec.title + "': " + e.what();
    return false;
  }
}

}  // namespace silo::render
