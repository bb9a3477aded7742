#include "seastrip/io/svg.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace seastrip::io {

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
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

SvgCanvas::SvgCanvas(double width_px, double height_px, double x_min, double x_max, double y_min, double y_max,
                     bool equal_scale, double margin_px)
    : w_(width_px), h_(height_px), x0_(x_min), y0_(y_min), margin_(margin_px) {
  const double dx = std::max(x_max - x_min, 1e-12), dy = std::max(y_max - y_min, 1e-12);
  sx_ = (w_ - 2 * margin_) / dx;
  sy_ = (h_ - 2 * margin_) / dy;
  if (equal_scale) {
    sx_ = sy_ = std::min(sx_, sy_);
    // Centre the drawing in the spare direction.
    x0_ = 0.5 * (x_min + x_max) - 0.5 * (w_ - 2 * margin_) / sx_;
    y0_ = 0.5 * (y_min + y_max) - 0.5 * (h_ - 2 * margin_) / sy_;
  }
}

double SvgCanvas::px(double x) const { return margin_ + (x - x0_) * sx_; }
double SvgCanvas::py(double y) const { return h_ - margin_ - (y - y0_) * sy_; }

static std::string style_attributes(const SvgStyle& s) {
  std::string a = fmt::format("stroke=\"{}\" stroke-width=\"{}\" fill=\"{}\" stroke-linejoin=\"round\"", s.stroke,
                              s.width, s.fill);
  if (!s.dash.empty()) a += fmt::format(" stroke-dasharray=\"{}\"", s.dash);
  return a;
}

void SvgCanvas::polyline(const std::vector<Point2>& points, const SvgStyle& style) {
  if (points.size() < 2) return;
  std::string pts;
  for (const Point2& p : points) pts += fmt::format("{:.2f},{:.2f} ", px(p.x()), py(p.y()));
  body_ += fmt::format("<polyline points=\"{}\" {}/>\n", pts, style_attributes(style));
}

void SvgCanvas::line(Point2 a, Point2 b, const SvgStyle& style) {
  body_ += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}/>\n", px(a.x()), py(a.y()),
                       px(b.x()), py(b.y()), style_attributes(style));
}

void SvgCanvas::text(Point2 at, const std::string& label, double size_px, const std::string& anchor) {
  text_px(px(at.x()), py(at.y()), label, size_px, anchor);
}

void SvgCanvas::text_px(double x_px, double y_px, const std::string& label, double size_px, const std::string& anchor) {
  body_ += fmt::format(
      "<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"sans-serif\" font-size=\"{}\" text-anchor=\"{}\" "
      "fill=\"#222\">{}</text>\n",
      x_px, y_px, size_px, anchor, xml_escape(label));
}

std::string SvgCanvas::str() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{2}</svg>\n",
      w_, h_, body_);
}

std::string body_plan_svg(const std::vector<BodyPlanStation>& stations, const std::string& title) {
  double half = 0.0, z_min = 0.0, z_max = 0.0;
  for (const auto& s : stations)
    for (const auto& l : s.loops)
      for (const Point2& p : l.points) {
        half = std::max(half, std::abs(p.x()));
        z_min = std::min(z_min, p.y());
        z_max = std::max(z_max, p.y());
      }
  if (half == 0.0) half = 1.0;
  const double pad = 0.05 * std::max(2 * half, z_max - z_min);
  SvgCanvas c(900, 600, -half - pad, half + pad, z_min - pad, z_max + pad, true, 50);
  const SvgStyle aft{"#8a2d2d", 1.2, "none", ""}, fore{"#1f3b73", 1.2, "none", ""};
  for (const auto& s : stations) {
    const bool is_aft = s.x < 0.0;
    for (const auto& l : s.loops) {
      // Keep the half of the loop on the drawing's side; split it where it
      // crosses the centreplane so no stroke jumps across.
      std::vector<Point2> run;
      const std::size_t n = l.points.size() + (l.closed ? 1 : 0);
      for (std::size_t i = 0; i < n; ++i) {
        const Point2& p = l.points[i % l.points.size()];
        const bool keep = is_aft ? p.x() <= 1e-12 : p.x() >= -1e-12;
        if (keep) {
          run.push_back(p);
        } else {
          c.polyline(run, is_aft ? aft : fore);
          run.clear();
        }
      }
      c.polyline(run, is_aft ? aft : fore);
    }
  }
  c.line(Point2(-half - pad, 0.0), Point2(half + pad, 0.0), SvgStyle{"#2a7ab8", 1.0, "none", "6 4"});
  c.line(Point2(0.0, z_min - pad), Point2(0.0, z_max + pad), SvgStyle{"#999", 0.6, "none", ""});
  c.text_px(450, 25, title, 15);
  c.text(Point2(-0.5 * half, z_min - 0.6 * pad), "aft body", 12);
  c.text(Point2(0.5 * half, z_min - 0.6 * pad), "fore body", 12);
  c.text(Point2(half + 0.5 * pad, 0.0), "WL", 11, "start");
  return c.str();
}

}  // namespace seastrip::io
