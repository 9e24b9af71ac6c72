#include "tools/svg_render.h"

#include "engine/engine.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace mslsim::tools {
namespace {

using nlohmann::json;

// The ball is drawn with the radius of the log's configuration (ball.radius); a log written
// by another tool without it gets a FIFA size 5 ball.
constexpr double kDefaultBallRadius = 0.11;  // m

double num(const json& j, const char* key, double fallback = 0.0) {
  auto it = j.find(key);
  return (it != j.end() && it->is_number()) ? it->get<double>() : fallback;
}

class Canvas {
 public:
  Canvas(const json& field, double ppm) : ppm_(ppm) {
    length_ = num(field, "length", 22);
    width_ = num(field, "width", 14);
    border_ = num(field, "border", 1);
    margin_ = border_ + num(field, "goal_depth", 0.6) * 0 + 0.3;
  }
  // The field is drawn lying down: global +y (towards the away goal) to the right, +x up.
  double sx(double y) const { return (y + 0.5 * length_ + margin_) * ppm_; }
  double sy(double x) const { return (0.5 * width_ + margin_ - x) * ppm_; }
  double s(double metres) const { return metres * ppm_; }
  double pixel_width() const { return (length_ + 2 * margin_) * ppm_; }
  double pixel_height() const { return (width_ + 2 * margin_) * ppm_; }

  double length_, width_, border_, margin_;

 private:
  double ppm_;
};

std::string fmt(double v) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(2);
  o << v;
  return o.str();
}

}  // namespace

std::string render_frame_svg(const MatchLog& log, const json& frame, const SvgOptions& options) {
  const json& field = log.header.at("field");
  const Canvas c(field, options.pixels_per_metre);
  const double L = c.length_, W = c.width_;
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << fmt(c.pixel_width()) << "\" height=\""
    << fmt(c.pixel_height() + 30) << "\" font-family=\"sans-serif\">\n";
  // Safety border and the field.
  o << "<rect x=\"0\" y=\"0\" width=\"" << fmt(c.pixel_width()) << "\" height=\"" << fmt(c.pixel_height() + 30)
    << "\" fill=\"#2d6a31\"/>\n";
  o << "<rect x=\"" << fmt(c.sx(-0.5 * L - c.border_)) << "\" y=\"" << fmt(c.sy(0.5 * W + c.border_))
    << "\" width=\"" << fmt(c.s(L + 2 * c.border_)) << "\" height=\"" << fmt(c.s(W + 2 * c.border_))
    << "\" fill=\"#3a8a40\" stroke=\"#1d4a20\" stroke-width=\"2\"/>\n";
  const std::string line = "fill=\"none\" stroke=\"white\" stroke-width=\"" +
                           fmt(c.s(num(field, "line_width", 0.125))) + "\"";
  auto rect = [&](double x0, double x1, double y0, double y1) {  // global x and y ranges
    o << "<rect x=\"" << fmt(c.sx(y0)) << "\" y=\"" << fmt(c.sy(x1)) << "\" width=\"" << fmt(c.s(y1 - y0))
      << "\" height=\"" << fmt(c.s(x1 - x0)) << "\" " << line << "/>\n";
  };
  rect(-0.5 * W, 0.5 * W, -0.5 * L, 0.5 * L);
  o << "<line x1=\"" << fmt(c.sx(0)) << "\" y1=\"" << fmt(c.sy(0.5 * W)) << "\" x2=\"" << fmt(c.sx(0))
    << "\" y2=\"" << fmt(c.sy(-0.5 * W)) << "\" " << line << "/>\n";
  o << "<circle cx=\"" << fmt(c.sx(0)) << "\" cy=\"" << fmt(c.sy(0)) << "\" r=\""
    << fmt(c.s(num(field, "centre_circle_radius", 2))) << "\" " << line << "/>\n";
  for (int side : {-1, 1}) {
    const double gl = side * 0.5 * L;
    const double pad = num(field, "penalty_area_depth"), paw = num(field, "penalty_area_width");
    const double gad = num(field, "goal_area_depth"), gaw = num(field, "goal_area_width");
    rect(-0.5 * paw, 0.5 * paw, std::min(gl, gl - side * pad), std::max(gl, gl - side * pad));
    rect(-0.5 * gaw, 0.5 * gaw, std::min(gl, gl - side * gad), std::max(gl, gl - side * gad));
    const double mark = gl - side * num(field, "penalty_mark");
    o << "<circle cx=\"" << fmt(c.sx(mark)) << "\" cy=\"" << fmt(c.sy(0)) << "\" r=\"3\" fill=\"white\"/>\n";
    // Goal: the net behind the line.
    const double gw = num(field, "goal_width"), gd = num(field, "goal_depth");
    o << "<rect x=\"" << fmt(c.sx(side < 0 ? gl - gd : gl)) << "\" y=\"" << fmt(c.sy(0.5 * gw))
      << "\" width=\"" << fmt(c.s(gd)) << "\" height=\"" << fmt(c.s(gw))
      << "\" fill=\"#dddddd\" fill-opacity=\"0.5\" stroke=\"#eeeeee\" stroke-width=\"3\"/>\n";
    // Corner arcs.
    const double r = num(field, "corner_arc_radius", 0.75);
    for (int xs : {-1, 1}) {
      const double cx = xs * 0.5 * W;
      o << "<path d=\"M " << fmt(c.sx(gl - side * r)) << " " << fmt(c.sy(cx)) << " A " << fmt(c.s(r)) << " "
        << fmt(c.s(r)) << " 0 0 " << ((xs * side) > 0 ? 0 : 1) << " " << fmt(c.sx(gl)) << " "
        << fmt(c.sy(cx - xs * r)) << "\" " << line << "/>\n";
    }
  }
  // Robots.
  if (frame.contains("robots")) {
    for (const auto& r : frame["robots"]) {
      const bool home = r.value("team", "home") == "home";
      const double x = num(r, "x"), y = num(r, "y"), th = num(r, "theta");
      const double ct = std::cos(th), st = std::sin(th);
      o << "<polygon points=\"";
      for (const auto& v : engine::kHousingOutline) {
        const double gx = x + ct * v.x - st * v.y, gy = y + st * v.x + ct * v.y;
        o << fmt(c.sx(gy)) << "," << fmt(c.sy(gx)) << " ";
      }
      o << "\" fill=\"" << (home ? "#1f5fd6" : "#d62f8c") << "\" stroke=\"black\" stroke-width=\"1.5\"/>\n";
      // Heading: a line from the centre to the mouth.
      o << "<line x1=\"" << fmt(c.sx(y)) << "\" y1=\"" << fmt(c.sy(x)) << "\" x2=\"" << fmt(c.sx(y + 0.3 * st))
        << "\" y2=\"" << fmt(c.sy(x + 0.3 * ct)) << "\" stroke=\"yellow\" stroke-width=\"3\"/>\n";
      if (options.labels) {
        o << "<text x=\"" << fmt(c.sx(y)) << "\" y=\"" << fmt(c.sy(x) + 5) << "\" font-size=\"14\" fill=\"white\""
          << " text-anchor=\"middle\" font-weight=\"bold\">" << r.value("id", 0) << "</text>\n";
        std::string label = r.value("role", "");
        if (!r.value("action", "").empty()) label += (label.empty() ? "" : ": ") + r.value("action", "");
        if (!label.empty())
          o << "<text x=\"" << fmt(c.sx(y)) << "\" y=\"" << fmt(c.sy(x) + c.s(0.45)) << "\" font-size=\"10\""
            << " fill=\"white\" text-anchor=\"middle\">" << label << "</text>\n";
      }
    }
  }
  // Ball: its shadow on the floor and the ball raised by its height.
  if (frame.contains("ball")) {
    const json& b = frame["ball"];
    const json& config = log.header.contains("config") ? log.header["config"] : json::object();
    const double ball_radius =
        config.contains("ball") ? num(config["ball"], "radius", kDefaultBallRadius) : kDefaultBallRadius;
    const double x = num(b, "x"), y = num(b, "y"), z = num(b, "z");
    o << "<circle cx=\"" << fmt(c.sx(y)) << "\" cy=\"" << fmt(c.sy(x)) << "\" r=\"" << fmt(c.s(ball_radius))
      << "\" fill=\"black\" fill-opacity=\"0.35\"/>\n";
    o << "<circle cx=\"" << fmt(c.sx(y)) << "\" cy=\"" << fmt(c.sy(x) - c.s(z)) << "\" r=\""
      << fmt(c.s(ball_radius)) << "\" fill=\"#ff8c00\" stroke=\"black\" stroke-width=\"1\"/>\n";
    if (z > 0.01)
      o << "<text x=\"" << fmt(c.sx(y) + c.s(0.2)) << "\" y=\"" << fmt(c.sy(x) - c.s(z)) << "\" font-size=\"12\""
        << " fill=\"white\">z=" << fmt(z) << " m</text>\n";
  }
  o << "<text x=\"8\" y=\"" << fmt(c.pixel_height() + 20) << "\" font-size=\"16\" fill=\"white\">t = "
    << fmt(num(frame, "t")) << " s   " << frame.value("play_mode", "") << "</text>\n";
  o << "</svg>\n";
  return o.str();
}

}  // namespace mslsim::tools
