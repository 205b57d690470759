# Research: plans (grids of scenes), sweeps over them, fits, and the analysis that turns
# finished sweeps into the research's figures and tables. The only layer that links Eigen.
add_library(vibropiston_research STATIC
  plan.cpp
  sweep.cpp
  fit.cpp
  derivative.cpp
  sweep_data.cpp
  gnuplot.cpp
  derived.cpp
  verdict.cpp
  systematic.cpp
  method_check.cpp
  analysis.cpp
  analysis_teff.cpp
  analysis_plateau.cpp
  analysis_kappa.cpp
  analysis_fdt.cpp
  analysis_own.cpp
  teff_figure_parts.cpp
)
target_link_libraries(vibropiston_research
  PUBLIC vibropiston_measure nlohmann_json::nlohmann_json
  PRIVATE tomlplusplus::tomlplusplus Eigen3::Eigen)
