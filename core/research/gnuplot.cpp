#include "core/research/gnuplot.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "core/engine/format.hpp"

namespace vp {

namespace {

// Ticks of a log axis that label it well over the data's range (axis 0: x, 1: y): every
// decade's 1, 2 and 5, and 1.5, 3, 4, 6 and 8 too where that would leave fewer than four labels
// (a mass grid of 36-150 had only 50 and 100).
std::string log_ticks(const Plot& p, int axis) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const auto& s : p.series)
    for (const auto& pt : s.points)
      if (pt[axis] > 0) lo = std::min(lo, pt[axis]), hi = std::max(hi, pt[axis]);
  if (!(lo <= hi)) return "(1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000)";
  const auto ticks = [&](std::initializer_list<double> mantissas) {
    std::vector<double> out;
    for (int e = static_cast<int>(std::floor(std::log10(lo))) - 1; e <= static_cast<int>(std::ceil(std::log10(hi)));
         ++e)
      for (double m : mantissas) {
        const double t = m * std::pow(10.0, e);
        if (t >= lo / 1.05 && t <= hi * 1.05) out.push_back(t);
      }
    return out;
  };
  std::vector<double> chosen = ticks({1, 2, 5});
  if (chosen.size() < 4) chosen = ticks({1, 1.5, 2, 3, 4, 5, 6, 8});
  std::string text = "(";
  for (std::size_t k = 0; k < chosen.size(); ++k) text += (k ? ", " : "") + format_number(chosen[k], 6);
  return text + ")";
}

}  // namespace

std::string gp_quote(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return "\"" + out + "\"";
}

std::string gnuplot(std::vector<Plot> plots) {
  for (auto& p : plots)
    p.series.erase(
        std::remove_if(p.series.begin(), p.series.end(), [](const Plot::Series& s) { return s.points.empty(); }),
        p.series.end());
  std::ostringstream gp;
  gp << "# gnuplot script written by vibropiston analyze; run it in this directory\n";
  gp << "set terminal pngcairo size 960,640 enhanced font 'DejaVu Sans,12'\nset grid\nset key outside right\n";
  int block = 0;
  for (const auto& p : plots) {
    std::vector<int> ids;
    for (const auto& s : p.series) {
      gp << "$d" << block << " << EOD\n";
      for (const auto& pt : s.points) gp << std::setprecision(12) << pt[0] << ' ' << pt[1] << ' ' << pt[2] << '\n';
      gp << "EOD\n";
      ids.push_back(block++);
    }
    // the key under the plot (legends of two methods per group are long), the x range padded so
    // that the end points' error bars show
    gp << "reset\nset terminal pngcairo size 960,680 enhanced font 'DejaVu Sans,12'\nset grid\nset key below\n";
    gp << "set output " << gp_quote(p.png) << "\nset title " << gp_quote(p.title) << "\nset xlabel "
       << gp_quote(p.xlabel) << "\nset ylabel " << gp_quote(p.ylabel) << "\n";
    if (p.logx) gp << "set logscale x\nset xtics " << log_ticks(p, 0) << "\nset mxtics 10\n";
    if (p.logy) gp << "set logscale y\nset ytics " << log_ticks(p, 1) << "\nset mytics 10\n";
    gp << "set autoscale xfix\nset offsets graph 0.03, graph 0.03, 0, 0\n" << p.extra;
    if (p.series.empty() && p.functions.empty()) {
      gp << "set label 'no data (fit failed or no finished points)' at graph 0.5,0.5 center\nplot NaN notitle\nunset "
            "output\n";
      continue;
    }
    gp << "plot ";
    bool first = true;
    int line_type = 0;  // each series' own colour; total bars take their series'
    for (std::size_t k = 0; k < p.series.size(); ++k) {
      const Plot::Series& s = p.series[k];
      gp << (first ? "" : ", \\\n     ") << "$d" << ids[k];
      if (s.total_bars) {
        gp << " using 1:2:3 with yerrorbars lt " << std::max(1, line_type) << " pt 0 lw 0.8 notitle";
      } else {
        const bool bars = s.points[0][2] >= 0;
        gp << (bars ? " using 1:2:3 with yerrorlines" : " using 1:2 with lines") << " lt " << ++line_type
           << " lw 1.5 title " << gp_quote(s.label);
      }
      first = false;
    }
    for (const auto& f : p.functions) {
      gp << (first ? "" : ", \\\n     ") << f;
      first = false;
    }
    gp << "\nunset output\n";
  }
  return gp.str();
}

}  // namespace vp
