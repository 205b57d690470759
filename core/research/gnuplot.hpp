// Figures as gnuplot scripts: each script holds its data blocks inline, so the script alone
// redraws its PNG (`gnuplot fig5.gp` in the report's directory).
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace vp {

// One figure's gnuplot script: data blocks inline, so the script alone redraws the PNG.
struct Plot {
  Plot() = default;
  Plot(std::string png_file, std::string title_text, std::string x_label, std::string y_label)
      : png(std::move(png_file)),
        title(std::move(title_text)),
        xlabel(std::move(x_label)),
        ylabel(std::move(y_label)) {}
  std::string png, title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::string extra;  // additional gnuplot lines (functions, ranges)
  struct Series {
    std::string label;
    std::vector<std::array<double, 3>> points;  // x, y, y error (error < 0: a line without bars)
    // Wider bars for the series before this one (its total error beside its statistical one):
    // thin bars in that series' colour, without a line or a key entry of their own.
    bool total_bars = false;
  };
  std::vector<Series> series;
  std::vector<std::string> functions;  // "expr title 'label'"
};

// A string quoted for gnuplot ("...", with \ and " escaped).
std::string gp_quote(std::string s);

// One script drawing every plot into its own PNG (series without points are left out; a plot
// with nothing to draw says so on the image).
std::string gnuplot(std::vector<Plot> plots);

}  // namespace vp
