// The writers of a run's outputs, one per file (formats in docs/OUTPUT.md): summary.json, the
// table printed to stdout, timeseries.csv, hist_ell.csv, hist_zv.csv and profiles.csv, each
// from the pooled estimates alone.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/engine/scene.hpp"
#include "core/measure/pooling.hpp"

namespace vp {

struct RunTiming {
  double wall_seconds = 0, cpu_seconds = 0;  // including the time before a checkpoint resumed
  bool resumed = false;
};

nlohmann::json summary_json(const SceneParams& scene, const RunEstimates& estimates, const RunTiming& timing);
std::string results_table(const SceneParams& scene, const RunEstimates& estimates, const RunTiming& timing);
std::string timeseries_csv(const std::vector<TrajectoryResult>& results);
std::string hist_ell_csv(const std::vector<EllBin>& bins);
std::string hist_zv_csv(const JointZV& joint);
std::string profiles_csv(const ProfileTable& profiles);
// summary.json of a run a signal stopped (complete: false; `resume_call`: how to continue it,
// in the words of the front end that ran it, OutputWords::resume_call).
nlohmann::json interrupted_summary_json(const SceneParams& scene, const std::string& signal_name, double fraction,
                                        const std::string& resume_call);
// Whether dir holds the summary.json of a complete run.
bool holds_complete_summary(const std::string& dir);

// A number as JSON, null where it is not finite (an error that cannot be estimated is null,
// never 0: summary.json and analysis.json alike).
nlohmann::json finite_or_null(double x);

// Every scene key with its value, as summary.json's "params".
nlohmann::json params_json(const SceneParams& scene);

}  // namespace vp
