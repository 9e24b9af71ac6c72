#include "tools/svg_legend.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "tools/svg_text.h"

namespace mslsim::tools {
namespace {

constexpr double kPad = 8.0;         // px: the band's margin and the gap between entries
constexpr double kSwatch = 12.0;     // px: a team's colour square
constexpr double kSwatchGap = 5.0;   // px between the square and its text
constexpr double kAdvance = 0.64;    // of the font size per code point: at least DejaVu Sans' mean
constexpr double kLineHeight = 1.3;  // of the font size
constexpr double kMinFont = 4.0;     // px: the smallest a word is shrunk to
constexpr double kBold = 1.12;       // a bold face's advance against the regular one

std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;  // not a continuation byte
  }));
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// The entry wrapped into lines no wider than `room`, its font shrunk until its widest word fits.
PlacedEntry wrap(const LegendEntry& e, double room) {
  PlacedEntry p{e, e.font_px, {}, {}};
  const double face = e.bold ? kBold : 1.0;
  const auto width_of = [face](const std::string& t, double font_px) {
    return face * tools::legend_text_width(t, font_px);
  };
  const double indent = e.swatch.empty() ? 0.0 : kSwatch + kSwatchGap;
  const std::vector<std::string> words = words_of(e.text);
  double widest = 0;
  for (const auto& w : words) widest = std::max(widest, width_of(w, 1.0));
  if (widest > 0)
    p.font_px = std::clamp(std::min(e.font_px, (room - indent) / widest), kMinFont, e.font_px);
  // A word wider than the room even at the smallest font (a long variant name at a small
  // --scale) is cut into pieces that fit.
  std::vector<std::string> pieces;
  for (const auto& w : words) {
    std::string rest = w;
    while (indent + width_of(rest, p.font_px) > room && code_points(rest) > 1) {
      std::size_t cut = rest.size();
      while (cut > 1 && indent + width_of(rest.substr(0, cut), p.font_px) > room) --cut;
      while (cut > 1 && (static_cast<unsigned char>(rest[cut]) & 0xC0) == 0x80)
        --cut;  // not inside a code point
      pieces.push_back(rest.substr(0, cut));
      rest = rest.substr(cut);
    }
    pieces.push_back(rest);
  }
  std::string line;
  for (const auto& w : pieces) {
    const std::string longer = line.empty() ? w : line + " " + w;
    if (!line.empty() && indent + width_of(longer, p.font_px) > room) {
      p.lines.push_back(line);
      line = w;
    } else {
      line = longer;
    }
  }
  if (!line.empty()) p.lines.push_back(line);
  double w = 0;
  for (const auto& l : p.lines) w = std::max(w, width_of(l, p.font_px));
  p.box.w = indent + w;
  p.box.h = std::max(e.swatch.empty() ? 0.0 : kSwatch,
                     kLineHeight * p.font_px * static_cast<double>(p.lines.size()));
  return p;
}

}  // namespace

double legend_text_width(const std::string& text, double font_px) {
  return kAdvance * font_px * static_cast<double>(code_points(text));
}

LegendLayout layout_legend(const std::vector<LegendEntry>& entries, double width_px) {
  LegendLayout out;
  const double room = std::max(1.0, width_px - 2 * kPad);
  double u = kPad, v = kPad, row_h = 0;
  for (const LegendEntry& e : entries) {
    PlacedEntry p = wrap(e, room);
    if (u > kPad && u + p.box.w > width_px - kPad) {  // no room left in this row: the next
      u = kPad;
      v += row_h + kPad / 2;
      row_h = 0;
    }
    p.box.u = u;
    p.box.v = v;
    u += p.box.w + 2 * kPad;
    row_h = std::max(row_h, p.box.h);
    out.entries.push_back(std::move(p));
  }
  out.height = v + row_h + kPad;
  return out;
}

std::string legend_svg(const LegendLayout& layout, double top, double width_px) {
  std::ostringstream o;
  o << "<rect x=\"0\" y=\"" << fmt(top) << "\" width=\"" << fmt(width_px) << "\" height=\""
    << fmt(layout.height) << "\" fill=\"#1d232b\"/>\n";
  for (const PlacedEntry& p : layout.entries) {
    const double u = p.box.u, v = top + p.box.v;
    o << "<g class=\"legend-item\" data-box=\"" << fmt(u) << " " << fmt(v) << " " << fmt(p.box.w)
      << " " << fmt(p.box.h) << "\">";
    double text_u = u;
    if (!p.entry.swatch.empty()) {
      o << "<rect x=\"" << fmt(u) << "\" y=\"" << fmt(v) << "\" width=\"" << fmt(kSwatch)
        << "\" height=\"" << fmt(kSwatch) << "\" fill=\"" << p.entry.swatch << "\"/>";
      text_u += kSwatch + kSwatchGap;
    }
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      // Baseline at 1.0 of the font from the line's top: the descenders stay inside the line's box.
      const double baseline = v + kLineHeight * p.font_px * static_cast<double>(i) + p.font_px;
      o << "<text x=\"" << fmt(text_u) << "\" y=\"" << fmt(baseline) << "\" font-size=\""
        << fmt(p.font_px) << "\"" << (p.entry.bold ? " font-weight=\"bold\"" : "") << " fill=\""
        << p.entry.fill << "\">" << escape(p.lines[i]) << "</text>";
    }
    o << "</g>\n";
  }
  return o.str();
}

}  // namespace mslsim::tools
