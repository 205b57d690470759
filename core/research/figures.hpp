// The figures of `analyze` (analysis.cpp's table names them), for the files that draw them:
// analysis.cpp (traces, distributions, moments, v_W, the joint histogram, scalar curves) and
// analysis_teff.cpp (the effective temperature's figures), analysis_fdt.cpp (the equilibrium check)
// and analysis_own.cpp (a plan of one's own).
#pragma once

#include <string>
#include <vector>

#include "core/research/analysis.hpp"
#include "core/research/gnuplot.hpp"
#include "core/research/sweep_data.hpp"

namespace vp {

// A figure's files: its CSV and the gnuplot script drawing `plots`, named after the figure,
// and the PNGs that script writes.
void add_plot_files(FigureOutput& out, const std::string& csv, const std::vector<Plot>& plots);
// A CSV line of numbers, 10 significant digits.
std::string csv_line(const std::vector<double>& v);

void figure_teff(const SweepData& d, FigureOutput& out);     // fig8: T_eff/T_L, T_eff/T_P
void figure_plateau(const SweepData& d, FigureOutput& out);  // fig9: b against 1 - alpha^2
void figure_kappa(const SweepData& d, FigureOutput& out);    // fig10: kappa and its slope
void figure_fdt(const SweepData& d, FigureOutput& out);      // the equilibrium check T_eff = T_w
void figure_own(const SweepData& d, FigureOutput& out);      // a plan of one's own: every estimate

}  // namespace vp
