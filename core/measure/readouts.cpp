#include "core/measure/readouts.hpp"

#include <cmath>
#include <cstdio>

#include "core/engine/format.hpp"

namespace vp {

namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// Each readout's computation from a snapshot, in the scene's scaled units.
ReadoutValue tau_of(const Snapshot& s) {
  return {s.tau, kNone};
}
ReadoutValue z_star_of(const Snapshot& s) {
  return {s.piston_z / s.unit_length, kNone};
}
ReadoutValue L_star_of(const Snapshot& s) {
  return {s.L / s.unit_length, s.L_error / s.unit_length};
}
ReadoutValue sigma_star_of(const Snapshot& s) {
  return {s.sigma / s.unit_length, s.sigma_error / s.unit_length};
}
ReadoutValue ell3_of(const Snapshot& s) {
  return {s.ell3, kNone};
}
ReadoutValue ell4_of(const Snapshot& s) {
  return {s.ell4, kNone};
}
ReadoutValue tp_over_tl_of(const Snapshot& s) {
  return {s.T_P / s.T_L, s.T_ratio_error};
}
ReadoutValue force_balance_of(const Snapshot& s) {
  return {s.force_balance, s.force_balance_error};
}
ReadoutValue teff_over_tp_of(const Snapshot& s) {
  return {s.teff_over_tp, s.teff_over_tp_error};
}

constexpr const char* kScaledLength = "v_W^2/g0 (thermal wall: T_w/(m g0))";

}  // namespace

const std::vector<ReadoutRow>& readout_table() {
  using S = ReadoutShown;
  using T = ReadoutText;
  // key, label, ASCII label, unit, error key, how, shown, text, overlay line, live only, watchable, computation
  static const std::vector<ReadoutRow> rows = {
      {"tau", "τ (collisions per particle)", "tau", "collisions per particle", "",
       "2 x disk-disk collisions / N over the whole session", S::always, T::count, 1, false, false, tau_of},
      {"z_star", "Z*", "Z*", kScaledLength, "", "the piston's height at the frame time", S::always, T::estimate, 1,
       false, true, z_star_of},
      {"L_star", "L*", "L*", kScaledLength, "L_star_error",
       "the time average of Z since the statistics restarted (exact integrals over the piston's parabolas); error: "
       "jackknife over blocks of 10 correlation times",
       S::measuring, T::estimate, 2, false, true, L_star_of},
      {"sigma_star", "σ*_Z", "sigma*_Z", kScaledLength, "sigma_star_error",
       "sqrt(<Z^2> - L^2) over the same time; error as L*'s", S::measuring, T::estimate, 2, false, true, sigma_star_of},
      {"ell3", "⟨ℓ³⟩", "<ell^3>", "", "", "the time average of ((Z - L)/sigma_Z)^3 (Gaussian: 0)", S::measuring,
       T::estimate, 3, false, true, ell3_of},
      {"ell4", "⟨ℓ⁴⟩", "<ell^4>", "", "", "the time average of ((Z - L)/sigma_Z)^4 (Gaussian: 3)", S::measuring,
       T::estimate, 3, false, true, ell4_of},
      {"tp_over_tl", "T_P/T_L", "T_P/T_L", "", "tp_over_tl_error",
       "the piston's temperature M<V^2> over the gas's next to it (the layer's); error: jackknife over blocks",
       S::measuring, T::estimate, 4, false, true, tp_over_tl_of},
      {"force_balance", "wall force / weight", "wall force/weight", "", "force_balance_error",
       "the floor's mean force over the total weight (N m + M) g0 (1 in a steady state); error: the balance's "
       "boundary term",
       S::measuring, T::estimate, 5, true, true, force_balance_of},
      {"teff_over_tp", "T_eff/T_P (last two M/m)", "T_eff/T_P", "", "teff_over_tp_error",
       "-g0 <sigma_Z^2> / (dL/dM) over T_P, dL/dM the secant between this M/m and the last other one", S::measuring,
       T::estimate, 5, true, true, teff_over_tp_of},
  };
  return rows;
}

const ReadoutRow* find_readout(const std::string& key) {
  for (const ReadoutRow& r : readout_table())
    if (key == r.key) return &r;
  return nullptr;
}

std::string readout_keys(bool watchable_only) {
  std::string keys;
  for (const ReadoutRow& r : readout_table())
    if (r.watchable || !watchable_only) keys += (keys.empty() ? "" : ", ") + std::string(r.key);
  return keys;
}

std::vector<ReadoutValue> readouts_of(const Snapshot& s) {
  std::vector<ReadoutValue> out;
  out.reserve(readout_table().size());
  for (const ReadoutRow& r : readout_table())
    out.push_back(s.settling && r.shown == ReadoutShown::measuring ? ReadoutValue{} : r.compute(s));
  return out;
}

std::string number_text(double value, const char* format) {
  if (!std::isfinite(value)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

std::string readout_text(const ReadoutRow& row, const ReadoutValue& v, const char* separator) {
  if (row.text == ReadoutText::count) return number_text(v.value, "%.1f");  // a count of collisions, not an estimate
  if (std::isfinite(v.value) && std::isfinite(v.error)) return format_value_error(v.value, v.error, separator);
  return value_error_text(v.value, kNone).value;
}

std::string readouts_csv_header() {
  std::string line;
  for (const ReadoutRow& r : readout_table()) {
    line += (line.empty() ? "" : ",") + std::string(r.key);
    if (*r.error_key) line += std::string(",") + r.error_key;
  }
  return line + "\n";
}

std::string readouts_csv_row(const Snapshot& snapshot) {
  const auto cell = [](double v) { return std::isfinite(v) ? format_number(v) : std::string(); };
  const std::vector<ReadoutValue> values = readouts_of(snapshot);
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    line += (k ? "," : "") + cell(values[k].value);
    if (*readout_table()[k].error_key) line += "," + cell(values[k].error);
  }
  return line + "\n";
}

std::string readouts_markdown() {
  std::string md = "| key | label | overlay | unit | error | shown | how |\n|---|---|---|---|---|---|---|\n";
  for (const ReadoutRow& r : readout_table()) {
    const std::string shown = r.shown == ReadoutShown::always ? "always" : "after the transient";
    md += "| `" + std::string(r.key) + "` | " + r.label + " | " + (r.overlay_line ? r.ascii_label : "") + " | " +
          r.unit + " | " + (*r.error_key ? "`" + std::string(r.error_key) + "`" : "") + " | " + shown +
          (r.live_only ? ", live only" : "") + " | " + r.how + " |\n";
  }
  return md;
}

}  // namespace vp
