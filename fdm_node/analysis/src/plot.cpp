// PLplot PNG output (plot.hpp).
#include "helix/analysis/plot.hpp"

#include "helix/common/output_file.hpp"

#include <plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace helix::analysis {
namespace {

// Colour map 0 entries 1..8 (set in plot_png): series colours; 15 black for frames and text.
constexpr int kColours = 8;
constexpr int kBlack = 15;

struct Bounds {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
};

Bounds bounds_of(const Panel& p) {
  Bounds b;
  for (const Series& s : p.series)
    for (size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      b.x0 = std::min(b.x0, s.x[i]), b.x1 = std::max(b.x1, s.x[i]);
      b.y0 = std::min(b.y0, s.y[i]), b.y1 = std::max(b.y1, s.y[i]);
    }
  if (!std::isfinite(b.x0)) b = {0, 1, 0, 1};
  // Margins so that curves do not sit on the frame (points, whose symbols have a size, get as much room in
  // x as in y); a flat curve gets a unit-sized band.
  const double dy = b.y1 - b.y0 > 1e-12 ? 0.08 * (b.y1 - b.y0) : 0.5 * std::max(1.0, std::abs(b.y0));
  const double dx = b.x1 - b.x0 > 1e-12 ? (p.lines ? 0.02 : 0.08) * (b.x1 - b.x0) : 1.0;
  return {b.x0 - dx, b.x1 + dx, b.y0 - dy, b.y1 + dy};
}

void draw_series(const Series& s, int colour, bool lines) {
  plcol0(1 + colour % kColours);
  std::vector<PLFLT> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end());
  const PLINT n = static_cast<PLINT>(std::min(x.size(), y.size()));
  if (lines && n > 1) plline(n, x.data(), y.data());
  std::vector<PLFLT> mx, my, ox, oy;
  for (PLINT i = 0; i < n; ++i) {
    const bool marked = static_cast<size_t>(i) < s.marked.size() && s.marked[static_cast<size_t>(i)];
    (marked ? mx : ox).push_back(x[static_cast<size_t>(i)]);
    (marked ? my : oy).push_back(y[static_cast<size_t>(i)]);
  }
  plssym(0.0, lines ? 0.6 : 0.8);
  if (!ox.empty()) plpoin(static_cast<PLINT>(ox.size()), ox.data(), oy.data(), lines ? 17 : 4);
  plssym(0.0, 1.6);
  if (!mx.empty()) plpoin(static_cast<PLINT>(mx.size()), mx.data(), my.data(), 5);  // "x": not converged
}

void draw_panel(const Panel& p) {
  pladv(0);
  // Plot area on the left 78 % of the subpage; the legend stands in the right margin, one label a line.
  plvpor(0.17, 0.78, 0.14, 0.88);
  const Bounds b = bounds_of(p);
  plwind(b.x0, b.x1, b.y0, b.y1);
  plcol0(kBlack);
  plbox("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
  pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
  bool any_marked = false;
  for (size_t k = 0; k < p.series.size(); ++k) {
    draw_series(p.series[k], static_cast<int>(k), p.lines);
    for (bool m : p.series[k].marked) any_marked = any_marked || m;
    plcol0(1 + static_cast<int>(k) % kColours);
    plmtex("rv", 1.0, 1.0 - 0.08 * static_cast<double>(k), 0.0, p.series[k].label.c_str());
  }
  if (any_marked) {
    plcol0(kBlack);
    plmtex("rv", 1.0, 0.0, 0.0, "x: not conv.");
  }
}

// A PNG file from its signature to its IEND chunk (PNG specification, ISO/IEC 15948, 5.2 and 11.2.5).
bool whole_png(const std::string& path) {
  static constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  static constexpr unsigned char kIend[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xae, 0x42, 0x60, 0x82};
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) return false;
  unsigned char head[8] = {}, tail[12] = {};
  const bool ok = std::fread(head, 1, 8, f) == 8 && std::fseek(f, -12, SEEK_END) == 0 && std::fread(tail, 1, 12, f) == 12;
  std::fclose(f);
  return ok && std::equal(head, head + 8, kSignature) && std::equal(tail, tail + 12, kIend);
}

}  // namespace

bool plot_png(const std::string& file, const std::string& title, const std::vector<Panel>& panels, int columns,
              std::string* error) {
  // PLplot reports no write error: it draws into a staging file, which must then hold a whole PNG before
  // it replaces `file` (io::OutputFile).
  io::OutputFile out("--plot", file);
  std::string problem;
  if (!out.open_for_writer(problem)) {
    if (error) *error = problem;
    return false;
  }
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  plsdev("pngcairo");
  plsfnam(out.staging_path().c_str());
  plsetopt("geometry", columns >= 3 ? "1800x640" : "1300x900");
  // White background, black frame, eight distinguishable series colours.
  plscol0(0, 255, 255, 255);
  const int rgb[kColours][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
                                {255, 127, 14}, {23, 190, 207}, {140, 86, 75}, {188, 189, 34}};
  for (int i = 0; i < kColours; ++i) plscol0(1 + i, rgb[i][0], rgb[i][1], rgb[i][2]);
  plscol0(kBlack, 0, 0, 0);
  plinit();
  plssub(columns, rows);
  plschr(0.0, 0.9);
  for (const Panel& p : panels) draw_panel(p);
  // Figure title on the last page's top margin would overlap; it goes in the first panel's title instead.
  (void)title;
  plend1();
  if (!whole_png(out.staging_path())) problem = out.option() + ": " + file + ": PLplot did not write a whole PNG (disk full?)";
  if (problem.empty()) out.commit(problem);
  if (!problem.empty() && error) *error = problem;
  return problem.empty();
}

}  // namespace helix::analysis
