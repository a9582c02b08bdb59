#include "erythro/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace erythro {
namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      default: out += c;
    }
  }
  return out;
}

// The stroke attribute of a dashed line ("" for a solid one).
const char* dash(bool dashed) { return dashed ? " stroke-dasharray=\"6,4\"" : ""; }

// "Nice" tick positions covering [lo, hi].
std::vector<double> ticks(double lo, double hi) {
  const double span = hi - lo;
  const double raw = span / 6;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (f * mag >= raw) {
      step = f * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) t.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
  return t;
}

// The plot area: left and top margins, width and height, px.
struct PlotBox {
  double ml, mt, pw, ph;
};

// The picture's opening: size, white background, the title above the plot area and its frame.
std::string open_plot(const PlotSpec& spec, const PlotBox& b) {
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      spec.width, spec.height, spec.width, spec.height);
  svg += fmt::format("<text x=\"{}\" y=\"22\" font-size=\"15\" text-anchor=\"middle\">{}</text>\n", b.ml + b.pw / 2, escape(spec.title));
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", b.ml, b.mt, b.pw, b.ph);
  return svg;
}

// Horizontal grid lines with their labels at the ticks of [y0, y1] (axis units: log10 on a log
// axis); pyt maps an axis value to its px row.
template <class ToPx>
std::string y_ticks(const PlotSpec& spec, const PlotBox& b, double y0, double y1, ToPx pyt) {
  std::string svg;
  for (double t : ticks(y0, y1)) {
    const std::string label = spec.log_y ? fmt::format("1e{:g}", t) : fmt::format("{:g}", t);
    svg += fmt::format("<line x1=\"{1}\" y1=\"{0:.2f}\" x2=\"{2}\" y2=\"{0:.2f}\" stroke=\"#ddd\"/>"
                       "<text x=\"{3}\" y=\"{4:.2f}\" text-anchor=\"end\">{5}</text>\n",
                       pyt(t), b.ml, b.ml + b.pw, b.ml - 6, pyt(t) + 4, label);
  }
  return svg;
}

// The axis titles: x centred below the plot at row x_label_y, y rotated at the left.
std::string axis_titles(const PlotSpec& spec, const PlotBox& b, double x_label_y) {
  std::string svg = fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", b.ml + b.pw / 2, x_label_y, escape(spec.x_label));
  svg += fmt::format("<text x=\"18\" y=\"{0}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0})\">{1}</text>\n", b.mt + b.ph / 2,
                     escape(spec.y_label));
  return svg;
}

}  // namespace

std::string render_line_plot_svg(const PlotSpec& spec, const std::vector<PlotSeries>& series) {
  const double ml = 80, mr = 170, mt = 40, mb = 55;
  const double pw = spec.width - ml - mr, ph = spec.height - mt - mb;
  auto ty = [&](double y) { return spec.log_y ? std::log10(y) : y; };
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (spec.log_y && s.y[i] <= 0)) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, ty(s.y[i]));
      y1 = std::max(y1, ty(s.y[i]));
    }
  if (!std::isfinite(x0)) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  const double padx = 0.04 * (x1 - x0), pady = 0.06 * (y1 - y0);
  x0 -= padx; x1 += padx; y0 -= pady; y1 += pady;
  double sx = pw / (x1 - x0), sy = ph / (y1 - y0);
  if (spec.equal_aspect) {
    const double s = std::min(sx, sy);
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    sx = sy = s;
    x0 = cx - 0.5 * pw / s; x1 = cx + 0.5 * pw / s;
    y0 = cy - 0.5 * ph / s; y1 = cy + 0.5 * ph / s;
  }
  auto px = [&](double x) { return ml + (x - x0) * sx; };
  auto py = [&](double y) { return mt + ph - (ty(y) - y0) * sy; };
  auto pyt = [&](double t) { return mt + ph - (t - y0) * sy; };
  const PlotBox box{ml, mt, pw, ph};
  std::string svg = open_plot(spec, box);
  for (double t : ticks(x0, x1)) {
    svg += fmt::format("<line x1=\"{0:.2f}\" y1=\"{1}\" x2=\"{0:.2f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
                       "<text x=\"{0:.2f}\" y=\"{3}\" text-anchor=\"middle\">{4:g}</text>\n",
                       px(t), mt, mt + ph, mt + ph + 16, t);
  }
  svg += y_ticks(spec, box, y0, y1, pyt);
  svg += axis_titles(spec, box, spec.height - 12);
  svg += fmt::format("<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n", ml, mt, pw, ph);
  int legend = 0;
  for (const auto& s : series) {
    std::string pts;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (spec.log_y && s.y[i] <= 0)) continue;
      pts += fmt::format("{:.2f},{:.2f} ", px(s.x[i]), py(s.y[i]));
    }
    if (s.line)
      svg += fmt::format("<polyline clip-path=\"url(#plot)\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.8\"{} points=\"{}\"/>\n",
                         s.color, dash(s.dashed), pts);
    if (s.points)
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (spec.log_y && s.y[i] <= 0)) continue;
        svg += fmt::format("<circle clip-path=\"url(#plot)\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3.5\" fill=\"{}\"/>\n", px(s.x[i]),
                           py(s.y[i]), s.color);
      }
    const double ly = mt + 14 + 18 * legend++;
    svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"{4}/>"
                       "<text x=\"{5}\" y=\"{6}\">{7}</text>\n",
                       ml + pw + 10, ly, ml + pw + 34, s.color, dash(s.dashed), ml + pw + 40, ly + 4,
                       escape(s.label));
  }
  svg += "</svg>\n";
  return svg;
}

std::string render_bar_chart_svg(const PlotSpec& spec, const std::vector<std::string>& categories,
                                 const std::vector<PlotSeries>& series) {
  const double ml = 80, mr = 170, mt = 40, mb = 160;
  const double pw = spec.width - ml - mr, ph = spec.height - mt - mb;
  auto ty = [&](double y) { return spec.log_y ? std::log10(y) : y; };
  auto usable = [&](double y) { return std::isfinite(y) && (!spec.log_y || y > 0); };
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (const auto& s : series)
    for (std::size_t i = 0; i < s.y.size() && i < categories.size(); ++i)
      if (usable(s.y[i])) {
        y0 = std::min(y0, ty(s.y[i]));
        y1 = std::max(y1, ty(s.y[i]));
      }
  if (!std::isfinite(y0)) { y0 = 0; y1 = 1; }
  if (!spec.log_y) { y0 = std::min(y0, 0.0); y1 = std::max(y1, 0.0); }
  if (y1 <= y0) y1 = y0 + 1;
  const double pad = 0.06 * (y1 - y0);
  if (spec.log_y || y0 < 0) y0 -= pad;
  y1 += pad;
  const double sy = ph / (y1 - y0);
  auto pyt = [&](double t) { return mt + ph - (t - y0) * sy; };
  const PlotBox box{ml, mt, pw, ph};
  std::string svg = open_plot(spec, box);
  svg += y_ticks(spec, box, y0, y1, pyt);
  const double base = spec.log_y ? y0 : 0.0;
  std::size_t bars = 0;
  for (const auto& s : series) bars += s.level ? 0 : 1;
  const std::size_t nc = std::max<std::size_t>(1, categories.size()), ns = std::max<std::size_t>(1, bars);
  const double group = pw / static_cast<double>(nc), bar = 0.8 * group / static_cast<double>(ns);
  for (std::size_t i = 0; i < categories.size(); ++i) {
    const double gx = ml + group * static_cast<double>(i) + 0.1 * group;
    std::size_t slot = 0;
    for (std::size_t k = 0; k < series.size(); ++k) {
      const bool drawn = i < series[k].y.size() && usable(series[k].y[i]);
      if (series[k].level) {
        if (drawn)
          svg += fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"{}\" stroke-width=\"2\"{}/>\n", gx - 0.05 * group,
                             pyt(ty(series[k].y[i])), gx + 0.85 * group, pyt(ty(series[k].y[i])), series[k].color,
                             dash(series[k].dashed));
        continue;
      }
      if (drawn) {
        const double t = ty(series[k].y[i]);
        const double top = pyt(std::max(t, base)), bottom = pyt(std::min(t, base));
        svg += fmt::format("<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n",
                           gx + bar * static_cast<double>(slot), top, bar, std::max(0.5, bottom - top), series[k].color);
      }
      ++slot;
    }
    const double cx = ml + group * (static_cast<double>(i) + 0.5);
    svg += fmt::format("<text x=\"{0:.2f}\" y=\"{1}\" text-anchor=\"end\" transform=\"rotate(-35 {0:.2f} {1})\">{2}</text>\n", cx,
                       mt + ph + 14, escape(categories[i]));
  }
  if (!spec.log_y) svg += fmt::format("<line x1=\"{0}\" y1=\"{1:.2f}\" x2=\"{2}\" y2=\"{1:.2f}\" stroke=\"#444\"/>\n", ml, pyt(0), ml + pw);
  svg += axis_titles(spec, box, spec.height - 8);
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double ly = mt + 14 + 18 * static_cast<double>(k);
    if (series[k].level)
      svg += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"{4}/>", ml + pw + 10, ly,
                         ml + pw + 30, series[k].color, dash(series[k].dashed));
    else
      svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"20\" height=\"10\" fill=\"{}\"/>", ml + pw + 10, ly - 5, series[k].color);
    svg += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", ml + pw + 36, ly + 4, escape(series[k].label));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace erythro
