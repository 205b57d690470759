#include "core/measure/live_readouts.hpp"

#include "core/measure/run_output.hpp"

namespace vp {

nlohmann::json live_readouts(const LiveSimulation& live) {
  const Snapshot s = live.snapshot();
  const bool shown = !s.settling;  // no number from before the transient has passed
  const auto value = [&](double v) { return shown ? finite_or_null(v) : nlohmann::json(nullptr); };
  nlohmann::json j;
  j["tau"] = s.tau;
  j["z_star"] = finite_or_null(s.piston_z / s.unit_length);
  j["settling"] = s.settling;
  j["settling_left"] = s.settling_left;
  j["L_star"] = value(s.L / s.unit_length);
  j["sigma_star"] = value(s.sigma / s.unit_length);
  j["ell3"] = value(s.ell3);
  j["ell4"] = value(s.ell4);
  j["tp_over_tl"] = value(s.T_P / s.T_L);
  j["tp_over_tl_error"] = value(s.T_ratio_error);
  j["restart_tau"] = live.restart_tau();
  j["hist_range"] = s.hist_range;
  j["hist_ell"] = shown ? s.hist_ell : std::vector<double>{};
  j["speed_unit_name"] = s.speed_unit_name;
  const SceneParams& p = live.scene();
  j["scene"] = {{"n", p.n},
                {"width", p.width},
                {"alpha", p.alpha},
                {"alpha_p", p.alpha_p},
                {"mass_ratio", p.mass_ratio},
                {"v_wall", p.v_wall},
                {"gravity", p.gravity},
                {"seed", static_cast<double>(p.seed)},
                {"wall", wall_name(p.wall)}};
  return j;
}

}  // namespace vp
