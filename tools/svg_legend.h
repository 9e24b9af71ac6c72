// The legend under a rendered frame (tools/svg_render.h): entries (a team with its colour, the
// score, the time, the key to the labels) laid out in rows inside the picture's width, words
// wrapped and, where one word is wider than the picture, its font shrunk, so that no entry is
// clipped and none overlaps another at any --scale.
#pragma once

#include <string>
#include <vector>

namespace mslsim::tools {

struct LegendEntry {
  std::string text;  // UTF-8
  double font_px = 13.0;
  std::string fill = "white";
  bool bold = false;
  std::string swatch;  // a colour drawn as a square before the text; "" for none
};

struct LegendBox {
  double u = 0, v = 0, w = 0, h = 0;  // px, v down from the legend's top
};

struct PlacedEntry {
  LegendEntry entry;
  double font_px = 13.0;           // as drawn (smaller than asked when a word would not fit)
  std::vector<std::string> lines;  // the wrapped text
  LegendBox box;                   // everything the entry draws
};

struct LegendLayout {
  std::vector<PlacedEntry> entries;
  double height = 0;  // px
};

// A conservative width of `text` at `font_px` (DejaVu Sans' widest common advance per code point).
double legend_text_width(const std::string& text, double font_px);

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, double width_px);

// The layout as SVG below `top`: a dark band, then each entry as <g class="legend-item"
// data-box="u v w h"> (picture coordinates) with its swatch and lines.
std::string legend_svg(const LegendLayout& layout, double top, double width_px);

}  // namespace mslsim::tools
