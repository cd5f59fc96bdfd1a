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
constexpr double kCharHeight_mm = 4.9;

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

// Plot area on the left 78 % of the subpage (normalised subpage coordinates); the legend stands in the
// right margin, one label a line.
constexpr double kViewport[4] = {0.17, 0.78, 0.14, 0.88};

// World units per millimetre of the current panel in x and y (the viewport of kViewport on the subpage).
struct Scale {
  double x, y;
};
Scale world_per_mm(const Bounds& b) {
  PLFLT sx0 = 0, sx1 = 0, sy0 = 0, sy1 = 0;
  plgspa(&sx0, &sx1, &sy0, &sy1);  // current subpage, mm
  return {(b.x1 - b.x0) / ((kViewport[1] - kViewport[0]) * (sx1 - sx0)),
          (b.y1 - b.y0) / ((kViewport[3] - kViewport[2]) * (sy1 - sy0))};
}

// Markers drawn as geometry centred on the data point. PLplot's Hershey symbols (plpoin) are placed a
// pixel or two below their point with the pngcairo driver, which on an eigenvalue map makes a real root
// look complex.
void draw_circles(const std::vector<PLFLT>& x, const std::vector<PLFLT>& y, const Scale& k, double radius_mm,
                  bool filled) {
  for (size_t i = 0; i < x.size(); ++i)
    plarc(x[i], y[i], radius_mm * k.x, radius_mm * k.y, 0.0, 360.0, 0.0, filled ? 1 : 0);
}
void draw_crosses(const std::vector<PLFLT>& x, const std::vector<PLFLT>& y, const Scale& k, double half_mm) {
  for (size_t i = 0; i < x.size(); ++i) {
    const double dx = half_mm * k.x, dy = half_mm * k.y;
    pljoin(x[i] - dx, y[i] - dy, x[i] + dx, y[i] + dy);
    pljoin(x[i] - dx, y[i] + dy, x[i] + dx, y[i] - dy);
  }
}

void draw_series(const Series& s, int colour, bool lines, const Scale& k) {
  plcol0(1 + colour % kColours);
  std::vector<PLFLT> x(s.x.begin(), s.x.end()), y(s.y.begin(), s.y.end());
  const PLINT n = static_cast<PLINT>(std::min(x.size(), y.size()));
  if (lines && n > 1) plline(n, x.data(), y.data());
  std::vector<PLFLT> mx, my, ox, oy;
  for (PLINT i = 0; i < n; ++i) {
    if (!std::isfinite(x[static_cast<size_t>(i)]) || !std::isfinite(y[static_cast<size_t>(i)])) continue;
    const bool marked = static_cast<size_t>(i) < s.marked.size() && s.marked[static_cast<size_t>(i)];
    (marked ? mx : ox).push_back(x[static_cast<size_t>(i)]);
    (marked ? my : oy).push_back(y[static_cast<size_t>(i)]);
  }
  // Lines: a small dot at each sample; points: an open circle. "x": not converged.
  draw_circles(ox, oy, k, lines ? 0.7 : 1.8, lines);
  draw_crosses(mx, my, k, 2.0);
}

void draw_panel(const Panel& p) {
  pladv(0);
  plvpor(kViewport[0], kViewport[1], kViewport[2], kViewport[3]);
  const Bounds b = bounds_of(p);
  plwind(b.x0, b.x1, b.y0, b.y1);
  const Scale k = world_per_mm(b);
  plcol0(kBlack);
  plbox("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
  pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());
  bool any_marked = false;
  for (size_t i = 0; i < p.series.size(); ++i) {
    draw_series(p.series[i], static_cast<int>(i), p.lines, k);
    for (bool m : p.series[i].marked) any_marked = any_marked || m;
    plcol0(1 + static_cast<int>(i) % kColours);
    plmtex("rv", 1.0, 1.0 - 0.08 * static_cast<double>(i), 0.0, p.series[i].label.c_str());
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
  // Characters of one height in every layout (PLplot scales its default with the subpage).
  plschr(kCharHeight_mm, 1.0);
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
