// kst2 session files (kst_session.hpp). The element and attribute names are those kst2 2.0.8 writes when it
// saves a session (File > Save) of `kst2 FILE -x 1 -y 2 ...`; the plots' positions are laid out here.
#include "helix/logger/kst_session.hpp"

#include <algorithm>
#include <cstdio>
#include <string_view>

namespace helix::logger {
namespace {

constexpr int kColumns = 2;             // panels side by side (the paper's `kst -m 2`)
constexpr std::size_t kPanelsPerView = 8;  // four rows of two; more columns go to further views (kst tabs)
constexpr double kViewWidth = 1000.0;
constexpr double kViewHeight = 700.0;
// kst2's own first curve colours (blue, green, magenta), then more.
constexpr const char* kColors[] = {"#0000ff", "#008000", "#ff00ff", "#c00000", "#806000", "#008080"};

// Text as an XML attribute value (without the quotes).
std::string xml_attr(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// "name (unit)" as a kst label.
std::string label(std::string_view name, std::string_view unit) {
  return kst_label_text(std::string(name) + " (" + std::string(unit) + ")");
}

// The data source: kst's ASCII reader with its default column type (whitespace: "0.5, 0.2" reads as two
// numbers, csv.hpp) and no header line, no field names or units from the file.
void write_source(std::string& o, const std::string& csv_path) {
  o += "  <data>\n    <source reader=\"ASCII file\" updateType=\"0\" file=\"" + xml_attr(csv_path) + "\" fileRelative=\"" +
       xml_attr(base_name(csv_path)) + "\">\n";
  o += "      <properties delimiters=\"#\" columntype=\"0\" headerstart=\"0\" fields=\"0\" readfields=\"false\" usedot=\"true\" "
       "columnwidthisconst=\"false\" readunits=\"false\" units=\"0\" limitFileBuffer=\"false\" limitFileBufferSize=\"100\" "
       "useThreads=\"0\" asciiTimeFormat=\"hh:mm:ss.zzz\" dataRate=\"1\" offsetDateTime=\"false\" offsetFileDate=\"false\" "
       "offsetRelavive=\"true\" relativeOffset=\"0\" nanValue=\"0\" updateType=\"0\"/>\n";
  o += "    </source>\n  </data>\n";
}

// One data vector per CSV column (start -1: counted from the end of the file; count: the window).
void write_vectors(std::string& o, const std::string& csv_path, const FileSpec& spec, long frames) {
  o += "  <variables>\n";
  const std::string file = "file=\"" + xml_attr(csv_path) + "\" fileRelative=\"" + xml_attr(base_name(csv_path)) + "\"";
  const std::string range = frames > 0 ? "start=\"-1\" count=\"" + std::to_string(frames) + "\"" : "start=\"0\" count=\"-1\"";
  for (std::size_t i = 0; i <= spec.columns.size(); ++i) {
    const std::string_view name = i == 0 ? time_field(spec.topic).name : spec.columns[i - 1]->name;
    o += "    <datavector " + file + " field=\"Column " + std::to_string(i + 1) + "\" " + range +
         " skip=\"-1\" doAve=\"false\" startUnits=\"\" rangeUnits=\"\" descriptiveNameIsManual=\"true\" descriptiveName=\"" +
         xml_attr(name) + "\" initialVNum=\"" + std::to_string(i + 1) + "\"/>\n";
  }
  o += "  </variables>\n  <objects/>\n";
}

// One curve per column against time; its tag is "<name> (C<n>)".
void write_curves(std::string& o, const FileSpec& spec) {
  o += "  <relations>\n";
  const std::string time(time_field(spec.topic).name);
  for (std::size_t i = 0; i < spec.columns.size(); ++i) {
    const std::string name(spec.columns[i]->name);
    o += "    <curve xvector=\"" + xml_attr(time) + " (V1)\" yvector=\"" + xml_attr(name) + " (V" + std::to_string(i + 2) +
         ")\" color=\"" + kColors[i % std::size(kColors)] +
         "\" alpha=\"255\" haslines=\"true\" linewidth=\"0\" linestyle=\"0\" haspoints=\"false\" hasbars=\"false\" "
         "ignoreautoscale=\"false\" hashead=\"false\" descriptiveNameIsManual=\"true\" descriptiveName=\"" + xml_attr(name) +
         "\" initialCNum=\"" + std::to_string(i + 1) + "\"/>\n";
  }
  o += "  </relations>\n";
}

// Panel i (column i of the file) as the k-th of `count` panels of its view, at row k / kColumns, column
// k % kColumns: titled "name (unit)"; the time label under the bottom row only.
void write_plot(std::string& o, const FileSpec& spec, std::size_t i, std::size_t k, std::size_t count) {
  const std::size_t rows = (count + kColumns - 1) / kColumns;
  const double w = 1.0 / kColumns, h = 1.0 / static_cast<double>(rows);
  const double col = static_cast<double>(k % kColumns), row = static_cast<double>(k / kColumns);
  const bool bottom = k + kColumns >= count;
  const double view_height = kViewHeight;
  const Field& f = *spec.columns[i];
  const std::string title = xml_attr(label(f.name, f.unit));
  const std::string time_label = xml_attr(label(time_field(spec.topic).name, time_field(spec.topic).unit));
  o += std::string("      <plot tiedxzoom=\"true\" tiedyzoom=\"false\" leftlabelvisible=\"false\" bottomlabelvisible=\"") +
       (bottom ? "true" : "false") +
       "\" rightlabelvisible=\"false\" toplabelvisible=\"true\" globalfont=\"Sans Serif,9,-1,5,50,0,0,0,0,0\" "
       "globalfontscale=\"10\" globalfontcolor=\"#000000\" showlegend=\"false\" initialPlotNum=\"" +
       std::to_string(i + 1) + "\" name=\"" + xml_attr(f.name) + "\">\n";
  o += "        <position x=\"" + number(col * w * kViewWidth) + "\" y=\"" + number(row * h * view_height) + "\" z=\"500\"/>\n";
  o += "        <rect x=\"0\" y=\"0\" width=\"" + number(w * kViewWidth) + "\" height=\"" + number(h * view_height) + "\"/>\n";
  o += "        <relativesize width=\"" + number(w) + "\" height=\"" + number(h) + "\" centerx=\"" + number((col + 0.5) * w) +
       "\" centery=\"" + number((row + 0.5) * h) + "\" posx=\"" + number(col * w) + "\" posy=\"" + number(row * h) +
       "\" leftx=\"" + number(col * w) + "\" lefty=\"" + number((row + 1) * h) + "\" rightx=\"" + number((col + 1) * w) +
       "\" righty=\"" + number((row + 1) * h) + "\" fixaspect=\"false\" lockpostodata=\"false\"/>\n";
  o += "        <transform m11=\"1\" m12=\"0\" m13=\"0\" m21=\"0\" m22=\"1\" m23=\"0\" m31=\"0\" m32=\"0\" m33=\"1\"/>\n";
  o += "        <cartesianrender name=\"Cartesian Plot\" type=\"1\">\n          <relation tag=\"" + xml_attr(f.name) + " (C" +
       std::to_string(i + 1) + ")\"/>\n        </cartesianrender>\n";
  o += "        <plotaxis id=\"xaxis\" visible=\"true\" log=\"false\" reversed=\"false\" autobaseoffset=\"true\" "
       "drawmajorgridlines=\"true\" zoommode=\"0\"/>\n";
  o += "        <plotaxis id=\"yaxis\" visible=\"true\" log=\"false\" reversed=\"false\" autobaseoffset=\"true\" "
       "drawmajorgridlines=\"true\" zoommode=\"1\"/>\n";
  o += "        <plotlabel id=\"toplabel\" visible=\"true\" overridetext=\"" + title + "\" autolabel=\"false\" fontuseglobal=\"true\"/>\n";
  o += std::string("        <plotlabel id=\"bottomlabel\" visible=\"") + (bottom ? "true" : "false") + "\" overridetext=\"" +
       time_label + "\" autolabel=\"false\" fontuseglobal=\"true\"/>\n";
  o += "      </plot>\n";
}

}  // namespace

std::string kst_label_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\\' || c == '_' || c == '^' || c == '[' || c == ']') out += '\\';
    out += c;
  }
  return out;
}

std::string kst_session(const std::string& csv_path, const FileSpec& spec, long frames) {
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kst version=\"2.0\">\n";
  write_source(o, csv_path);
  write_vectors(o, csv_path, spec, frames);
  write_curves(o, spec);
  // Views (kst's tabs) of at most kPanelsPerView panels, named after the file ("states-2"; kst2 --png
  // writes one picture per view, <png>_<view>.png, or just <png> for a single view).
  const std::size_t n = spec.columns.size();
  const std::size_t views = (n + kPanelsPerView - 1) / kPanelsPerView;
  const std::string stem = spec.name.substr(0, spec.name.rfind(".csv"));
  o += "  <graphics>\n";
  for (std::size_t v = 0; v < views; ++v) {
    const std::size_t first = v * kPanelsPerView, count = std::min(kPanelsPerView, n - first);
    const std::string name = views == 1 ? stem : stem + "-" + std::to_string(v + 1);
    o += "    <view name=\"" + xml_attr(name) + "\" width=\"" + number(kViewWidth) + "\" height=\"" + number(kViewHeight) +
         "\" color=\"#ffffff\" style=\"1\">\n";
    for (std::size_t k = 0; k < count; ++k) write_plot(o, spec, first + k, k, count);
    o += "    </view>\n";
  }
  o += "  </graphics>\n</kst>\n";
  return o;
}

std::string kst_session_path(const std::string& dir, const FileSpec& spec) {
  std::string stem = spec.name;
  if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".csv") == 0) stem.resize(stem.size() - 4);
  return dir + "/" + stem + ".kst";
}

}  // namespace helix::logger
