// PNG figures (plot.hpp): a marker is drawn centred on its data point. The figure is decoded with libpng
// and the centroid of the series colour inside the plot area is compared with the point's pixel, which
// follows from the figure's layout: 1300 x 900 pixels for one column, the plot area at subpage fractions
// x 0.17..0.78, y 0.14..0.88 (plot.cpp), a single point at the window's centre (bounds_of: a flat series
// gets x +-1 and y +-0.5 about its point).
#include "helix/analysis/plot.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace helix::analysis {
namespace {

struct Centroid {
  double x = 0.0, y = 0.0, weight = 0.0;
};

// Centroid of the pixels of the first series colour (31, 119, 180), weighted by how far each pixel is from
// the white background towards it (anti-aliased edges count in part), inside the pixel box [x0, x1) x [y0, y1).
Centroid series_colour_centroid(const std::string& file, int x0, int x1, int y0, int y1, int* width, int* height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Centroid c;
  if (!png_image_begin_read_from_file(&image, file.c_str())) return c;
  image.format = PNG_FORMAT_RGB;
  std::vector<png_byte> rgb(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, rgb.data(), 0, nullptr)) return c;
  *width = static_cast<int>(image.width), *height = static_cast<int>(image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const png_byte* p = &rgb[3 * (static_cast<size_t>(y) * image.width + static_cast<size_t>(x))];
      // Blue channel stays high and red falls for the series colour; black grid lines have both low.
      const double towards = (255.0 - p[0]) / (255.0 - 31.0);
      const bool bluish = p[2] > 150 && p[0] < 235;
      if (!bluish) continue;
      c.x += towards * x, c.y += towards * y, c.weight += towards;
    }
  if (c.weight > 0.0) c.x /= c.weight, c.y /= c.weight;
  return c;
}

void expect_marker_centred(bool lines) {
  const std::string file =
      (std::filesystem::temp_directory_path() / (lines ? "helix_plot_line_marker.png" : "helix_plot_marker.png"))
          .string();
  Panel panel;
  panel.title = "marker";
  panel.lines = lines;
  panel.series.push_back({"point", {0.0}, {0.0}, {}});
  std::string error;
  ASSERT_TRUE(plot_png(file, "marker", {panel}, 1, &error)) << error;
  constexpr int kWidth = 1300, kHeight = 900;
  // The point's pixel centre (pixel (i, j) covers [i, i + 1) x [j, j + 1); image rows run downwards).
  const double px = kWidth * 0.5 * (0.17 + 0.78), py = kHeight * (1.0 - 0.5 * (0.14 + 0.88));
  int width = 0, height = 0;
  const Centroid c = series_colour_centroid(file, static_cast<int>(px) - 40, static_cast<int>(px) + 40,
                                            static_cast<int>(py) - 40, static_cast<int>(py) + 40, &width, &height);
  std::filesystem::remove(file);
  ASSERT_EQ(width, kWidth);
  ASSERT_EQ(height, kHeight);
  ASSERT_GT(c.weight, 5.0) << "no marker drawn";
  // Within half a pixel of the point in both directions (the pixel centres lie at i + 0.5).
  EXPECT_NEAR(c.x + 0.5, px, 0.5);
  EXPECT_NEAR(c.y + 0.5, py, 0.5);
}

TEST(Plot, PointMarkerIsCentredOnItsPoint) { expect_marker_centred(false); }
TEST(Plot, LineSampleMarkerIsCentredOnItsPoint) { expect_marker_centred(true); }

}  // namespace
}  // namespace helix::analysis
