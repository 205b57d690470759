#include "core/measure/run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <ctime>
#include <exception>
#include <iomanip>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/measure/atomic_file.hpp"
#include "core/measure/checkpoint.hpp"
#include "core/engine/engine.hpp"
#include "core/measure/statistics.hpp"
#include "core/measure/trajectory.hpp"
#include "core/engine/constants.hpp"
#include "core/engine/format.hpp"

namespace vp {

namespace {

constexpr int kBinsPerTrajectory = 2000;
constexpr int kSeriesPerTrajectory = 2000;
// Blocks span this many integrated correlation times: the blocking estimate of a variance is
// biased low by about tau_int / block length, so 10 keeps it within ~10%.
constexpr double kBlockOverTau = 10.0;

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

nlohmann::json value_error(const Estimate& e) {
  nlohmann::json j = {{"value", e.value}, {"error", e.error}};
  j["error_trajectories"] = e.error_trajectories;
  return j;
}

}  // namespace

nlohmann::json params_json(const SceneParams& scene) {
  nlohmann::json p;
  for (const auto& [key, text] : scene_as_text(scene)) {
    if (key == "wall") p[key] = text;
    else if (key == "n" || key == "trajectories") p[key] = std::stoll(text);
    else if (key == "seed") p[key] = scene.seed;
    else p[key] = std::stod(text);
  }
  return p;
}

void parallel_for(int count, int threads, const std::function<void(int)>& fn, const std::function<void()>& poll) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(count, 1));
  std::atomic<int> next{0};
  int finished = 0;
  std::exception_ptr error;
  std::mutex mutex;
  std::condition_variable all_done;
  auto worker = [&] {
    for (int k; (k = next.fetch_add(1)) < count;) {
      try {
        fn(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
    std::lock_guard<std::mutex> lock(mutex);
    if (++finished == threads) all_done.notify_all();
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  // Poll about ten times a second, but return as soon as the work is done (runs go in short
  // slices: a fixed sleep here would idle the cores between them).
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (finished < threads) {
      if (poll) {
        lock.unlock();
        poll();
        lock.lock();
      }
      all_done.wait_for(lock, std::chrono::milliseconds(100), [&] { return finished == threads; });
    }
  }
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

RunOutput run_scene(const SceneParams& scene, const RunOptions& options) {
  validate_scene(scene);
  const auto wall_start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  const int n_traj = scene.trajectories;
  const double total_pairs = std::ceil((scene.transient + scene.duration + 4.0) * scene.n / 2) * n_traj;
  std::atomic<std::uint64_t> pairs_done{0};
  auto last_poll = std::chrono::steady_clock::now();
  auto poll = [&] {
    if (!options.progress) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_poll < std::chrono::milliseconds(500)) return;
    last_poll = now;
    const double secs = std::chrono::duration<double>(now - wall_start).count();
    const double done = static_cast<double>(pairs_done.load());
    options.progress(std::min(1.0, done / total_pairs), secs > 0 ? done / secs : 0, secs);
  };

  // Trajectories advance in slices of events; between slices the run may write a checkpoint
  // or stop. Slicing changes nothing in a trajectory: it keeps all its state.
  RunState state;
  state.scene = scene;
  if (!options.resume_path.empty()) {
    state = read_checkpoint(options.resume_path);
    require_same_scene(state.scene, scene, options.resume_path);
    pairs_done = state.pairs_done;
  } else {
    state.trajectories.resize(n_traj);
    parallel_for(
        n_traj, options.threads,
        [&](int k) { state.trajectories[k] = std::make_unique<Trajectory>(scene, static_cast<std::uint64_t>(k)); },
        poll);
  }
  auto& trajectories = state.trajectories;
  const double wall_before = state.wall_seconds, cpu_before = state.cpu_seconds;
  auto last_checkpoint = std::chrono::steady_clock::now();
  std::uint64_t slice = 0;
  auto between_slices = [&] {
    if (options.on_slice) options.on_slice(slice++);
    const bool stopping = options.stop && options.stop->load() != 0;
    const auto now = std::chrono::steady_clock::now();
    const bool due = !options.checkpoint_path.empty() &&
                     std::chrono::duration<double>(now - last_checkpoint).count() >= options.checkpoint_every;
    if ((stopping || due) && !options.checkpoint_path.empty()) {
      state.pairs_done = pairs_done.load();
      state.wall_seconds = wall_before + std::chrono::duration<double>(now - wall_start).count();
      state.cpu_seconds = cpu_before + cpu_seconds() - cpu_start;
      write_checkpoint(options.checkpoint_path, state);
      last_checkpoint = std::chrono::steady_clock::now();
    }
    if (stopping) throw Interrupted(options.stop->load(), std::min(1.0, pairs_done.load() / total_pairs));
  };
  const std::uint64_t kSliceEvents = std::max<std::uint64_t>(1, options.slice_events);

  // Phase 1: transients, each with its pilot estimate.
  if (state.stage == 0) {
    for (;;) {
      between_slices();
      bool all = true;
      for (const auto& t : trajectories) all = all && t->phase() == Trajectory::Phase::pilot_done;
      if (all) break;
      parallel_for(
          n_traj, options.threads,
          [&](int k) {
            if (trajectories[k]->phase() != Trajectory::Phase::pilot_done)
              trajectories[k]->run_transient(kSliceEvents, &pairs_done);
          },
          poll);
    }
  }
  std::vector<Pilot> pilots(n_traj);
  for (int k = 0; k < n_traj; ++k) pilots[k] = trajectories[k]->pilot();

  // Common measurement settings from all pilots, in trajectory order (deterministic).
  MeasureConfig cfg;
  double L = 0, sigma_min = std::numeric_limits<double>::infinity(), time_per_tau = 0;
  for (const auto& p : pilots) {
    L += p.L / n_traj;
    sigma_min = std::min(sigma_min, p.sigma);
    time_per_tau += p.time_per_tau / n_traj;
  }
  if (!(sigma_min > 0)) sigma_min = scene.diameter;
  cfg.z_ref = L;
  cfg.dwell_width = sigma_min / 10;
  cfg.sample_dt = time_per_tau;  // one uniform-in-time sample per collision per particle
  cfg.series_dt = std::max(time_per_tau * scene.duration / kSeriesPerTrajectory, 1e-300);
  // Profiles in bins of d, coarser in tall columns so they stay a few thousand bins long.
  cfg.profile_bin = std::max(scene.diameter, (scene.has_piston() ? L : scene.height) / 1000);
  cfg.bin_pairs = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(scene.duration * scene.n / 2 / kBinsPerTrajectory)));

  // Phase 2: measurements.
  if (state.stage == 0) {
    for (int k = 0; k < n_traj; ++k) {
      MeasureConfig c = cfg;
      if (k == 0 && options.on_frame) {
        c.on_frame = options.on_frame;
        c.frames = options.frames;
        c.frame_dt = options.frame_tau * time_per_tau;
      }
      trajectories[k]->start_measurement(c);
    }
    state.stage = 1;
    state.config = cfg;
  }
  for (;;) {
    between_slices();
    bool all = true;
    for (const auto& t : trajectories) all = all && t->phase() == Trajectory::Phase::done;
    if (all) break;
    parallel_for(
        n_traj, options.threads,
        [&](int k) {
          if (trajectories[k]->phase() != Trajectory::Phase::done)
            trajectories[k]->run_measurement(kSliceEvents, &pairs_done);
        },
        poll);
  }
  std::vector<TrajectoryResult> results(n_traj);
  for (int k = 0; k < n_traj; ++k) results[k] = trajectories[k]->take_result();
  trajectories.clear();

  // Blocks sized from the slowest of the measured correlation times (piston height and V^2,
  // wall momentum, the layer's population and energy).
  std::vector<std::vector<Tally>> bins(n_traj);
  std::vector<Tally> per_traj(n_traj);
  std::vector<std::vector<double>> s_z(n_traj), s_v2(n_traj), s_wall(n_traj), s_vir(n_traj), s_lc(n_traj), s_lk(n_traj);
  for (int k = 0; k < n_traj; ++k) {
    bins[k] = results[k].bins;
    for (const auto& b : bins[k]) {
      per_traj[k] += b;
      if (b.time > 0) {
        s_z[k].push_back(b.z1 / b.time);
        s_v2[k].push_back(b.v2 / b.time);
        s_wall[k].push_back(b.wall_momentum / b.time);
        s_vir[k].push_back(b.virial / b.time);
      }
      if (b.samples > 0) {
        s_lc[k].push_back(b.layer_count / b.samples);
        s_lk[k].push_back((b.layer_kx + b.layer_kz) / b.samples);
      }
    }
  }
  double tau_bins = 0.5;
  if (scene.has_piston()) {
    tau_bins = std::max({integrated_autocorrelation_time(s_z), integrated_autocorrelation_time(s_v2),
                         integrated_autocorrelation_time(s_wall), integrated_autocorrelation_time(s_lc),
                         integrated_autocorrelation_time(s_lk)});
  } else {
    tau_bins = integrated_autocorrelation_time(s_vir);
  }
  const int block_length = std::max(1, static_cast<int>(std::ceil(kBlockOverTau * tau_bins)));
  const std::vector<Tally> blocks = make_blocks(bins, block_length);
  auto est = [&](const Estimator& f) { return estimate(blocks, per_traj, f); };

  const double m = scene.mass, M = scene.piston_mass(), g = scene.gravity, vw = scene.v_wall;
  const double z_ref = cfg.z_ref;
  auto mean = [](double a, const Tally& t) { return a / t.time; };
  auto Lf = [=](const Tally& t) { return z_ref + mean(t.z1, t); };
  auto var = [=](const Tally& t) {
    const double m1 = mean(t.z1, t);
    return mean(t.z2, t) - m1 * m1;
  };
  auto sigf = [=](const Tally& t) { return std::sqrt(std::max(0.0, var(t))); };
  auto ell3 = [=](const Tally& t) {
    const double m1 = mean(t.z1, t), m2 = mean(t.z2, t), m3 = mean(t.z3, t);
    const double v = var(t);
    return (m3 - 3 * m1 * m2 + 2 * m1 * m1 * m1) / std::pow(v, 1.5);
  };
  auto ell4 = [=](const Tally& t) {
    const double m1 = mean(t.z1, t), m2 = mean(t.z2, t), m3 = mean(t.z3, t), m4 = mean(t.z4, t);
    const double v = var(t);
    return (m4 - 4 * m1 * m3 + 6 * m1 * m1 * m2 - 3 * m1 * m1 * m1 * m1) / (v * v);
  };
  auto TPf = [=](const Tally& t) { return M * mean(t.v2, t); };
  auto TLf = [](const Tally& t) { return 0.5 * (t.layer_kx + t.layer_kz) / t.layer_count; };

  nlohmann::json j;
  j["params"] = params_json(scene);

  std::ostringstream table;
  table << "vibropiston run: " << wall_name(scene.wall) << " wall, N = " << scene.n << ", W = " << scene.width
        << ", " << n_traj << " trajectories x " << scene.duration << " collisions per particle\n";
  auto row = [&table](const std::string& name, const Estimate& e) {
    table << "  " << std::left << std::setw(28) << name << std::right << std::setw(14) << format_number(e.value, 7)
          << " +- " << std::left << std::setw(11) << format_number(e.error, 2) << "\n";
  };

  if (scene.has_piston()) {
    const Estimate eL = est(Lf), es = est(sigf), e3 = est(ell3), e4 = est(ell4), eTP = est(TPf);
    j["piston"]["L"] = value_error(eL);
    j["piston"]["sigma"] = value_error(es);
    j["piston"]["ell3"] = value_error(e3);
    j["piston"]["ell4"] = value_error(e4);
    j["piston"]["T_P"] = value_error(eTP);
    j["piston"]["sigma_over_L"] = value_error(est([=](const Tally& t) { return sigf(t) / Lf(t); }));
    row("piston L", eL);
    row("piston sigma_Z", es);
    row("piston <ell^3>", e3);
    row("piston <ell^4>", e4);
    row("piston T_P = M<V^2>", eTP);
    // Z and V: <Z V> = <d(Z^2/2)/dt> vanishes in a steady state, so corr(Z, V) is a check;
    // corr(Z, V^2) says whether the piston is hotter high or low.
    auto var_v = [=](const Tally& t) { return mean(t.v2, t) - mean(t.v1, t) * mean(t.v1, t); };
    const Estimate ecv = est([=](const Tally& t) {
      return (mean(t.zv, t) - mean(t.z1, t) * mean(t.v1, t)) / std::sqrt(var(t) * var_v(t));
    });
    const Estimate ecv2 = est([=](const Tally& t) {
      const double var_v2 = mean(t.v4, t) - mean(t.v2, t) * mean(t.v2, t);
      return (mean(t.zv2, t) - mean(t.z1, t) * mean(t.v2, t)) / std::sqrt(var(t) * var_v2);
    });
    j["zv"]["corr_z_v"] = value_error(ecv);
    j["zv"]["corr_z_v2"] = value_error(ecv2);
    row("corr(Z, V)", ecv);
    row("corr(Z, V^2)", ecv2);
    Tally all;
    for (const auto& b : blocks) all += b;
    if (all.layer_count > 0) {
      const Estimate eTL = est(TLf);
      const Estimate eTLx = est([](const Tally& t) { return t.layer_kx / t.layer_count; });
      const Estimate eTLz = est([](const Tally& t) { return t.layer_kz / t.layer_count; });
      const Estimate eRatio = est([=](const Tally& t) { return TPf(t) / TLf(t); });
      j["gas"]["T_L"] = value_error(eTL);
      j["gas"]["T_L_x"] = value_error(eTLx);
      j["gas"]["T_L_z"] = value_error(eTLz);
      j["gas"]["T_P_over_T_L"] = value_error(eRatio);
      row("gas T_L (layer " + format_number(scene.layer, 3) + ")", eTL);
      row("gas T_L_x", eTLx);
      row("gas T_L_z", eTLz);
      row("T_P / T_L", eRatio);
    } else {
      table << "  gas T_L: no disk was ever within the layer of " << scene.layer << " below the piston\n";
    }
    j["gas"]["layer"] = scene.layer;
    j["gas"]["layer_mean_count"] = all.samples > 0 ? all.layer_count / all.samples : 0.0;
    // Balance ratios: over a trajectory the wall's momentum minus weight x time is exactly the
    // change of the total vertical momentum P (energy: input minus dissipation = change of E),
    // so each ratio's deviation from 1 is a boundary term sum_k (X_end - X_start) / total, with
    // variance 2 Var(X) per trajectory (ends far apart in time). Blocks would treat the
    // telescoping pieces as independent and overstate the error about 5-fold.
    auto boundary_error = [&](double sum, double sum2, double total) {
      if (!(all.samples > 0) || total == 0) return 0.0;
      const double mean_x = sum / all.samples, var_x = std::max(0.0, sum2 / all.samples - mean_x * mean_x);
      return std::sqrt(2.0 * n_traj * var_x) / std::fabs(total);
    };
    Estimate ewf = est([=](const Tally& t) { return mean(t.wall_momentum, t) / ((scene.n * m + M) * g); });
    ewf.error = boundary_error(all.momentum_samples, all.momentum2_samples, (scene.n * m + M) * g * all.time);
    j["balance"]["wall_force_over_weight"] = value_error(ewf);
    row("wall force / weight", ewf);
    if (scene.wall == WallKind::sawtooth) {
      const double unit = vw * vw / g;
      const Estimate els = est([=](const Tally& t) { return Lf(t) / unit; });
      const Estimate ess = est([=](const Tally& t) { return sigf(t) / unit; });
      const Estimate esl = est([=](const Tally& t) { return sigf(t) / Lf(t); });
      j["scaled"]["L_star"] = value_error(els);
      j["scaled"]["sigma_star"] = value_error(ess);
      j["scaled"]["sigma_over_L"] = value_error(esl);
      j["scaled"]["unit_length"] = unit;
      row("L* = L g0/v_W^2", els);
      row("sigma*_Z", ess);
      row("sigma_Z / L", esl);
      if (all.loss_pair + all.loss_piston > 0) {
        Estimate epw = est([](const Tally& t) { return t.wall_energy / (t.loss_pair + t.loss_piston); });
        epw.error = boundary_error(all.energy_samples, all.energy2_samples, all.loss_pair + all.loss_piston);
        j["balance"]["power_in_over_dissipated"] = value_error(epw);
        row("power in / dissipated", epw);
      }
    }
  } else {
    // P A = K + (1/2t) sum d |delta p| (2D virial, K the kinetic energy), and with the total
    // momentum fixed at zero the kinetic temperature has 2(N - 1) degrees of freedom:
    // T = K / (N - 1), so Z = P A / (N T) = (N - 1)/N (1 + sum d|dp| / (2 t K)).
    const double dof_factor = scene.n > 1 ? (scene.n - 1.0) / scene.n : 1.0;
    const Estimate ez = est([dof_factor](const Tally& t) {
      const double kinetic = t.kinetic_samples / t.samples;
      return dof_factor * (1 + t.virial / (2 * t.time * kinetic));
    });
    j["bulk"]["compressibility_factor"] = value_error(ez);
    const double phi = scene.n * kPi * scene.diameter * scene.diameter / 4 / (scene.width * scene.height);
    j["bulk"]["packing_fraction"] = phi;
    j["bulk"]["henderson"] = (1 + phi * phi / 8) / ((1 - phi) * (1 - phi));
    row("compressibility factor PA/NT", ez);
    table << "  (Henderson EOS at packing fraction " << format_number(phi, 4) << ": "
          << format_number((1 + phi * phi / 8) / ((1 - phi) * (1 - phi)), 6) << ")\n";
  }

  // Profiles and the packing fraction they show.
  Profiles prof;
  for (const auto& r : results) prof.add(r.profiles);
  std::ostringstream pcsv;
  pcsv << "z,number_density,packing_fraction,temperature,temperature_x,temperature_z\n";
  pcsv << std::setprecision(10);
  double max_phi = 0, max_phi_z = 0;
  const double bin_area = scene.width * cfg.profile_bin;
  for (std::size_t k = 0; k < prof.count.size(); ++k) {
    const double zc = (k + 0.5) * cfg.profile_bin;
    const double density = prof.samples > 0 ? prof.count[k] / prof.samples / bin_area : 0;
    const double phi = density * kPi * scene.diameter * scene.diameter / 4;
    const double tx = prof.count[k] > 0 ? prof.kx[k] / prof.count[k] : 0;
    const double tz = prof.count[k] > 0 ? prof.kz[k] / prof.count[k] : 0;
    pcsv << zc << ',' << density << ',' << phi << ',' << 0.5 * (tx + tz) << ',' << tx << ',' << tz << '\n';
    if (phi > max_phi) {
      max_phi = phi;
      max_phi_z = zc;
    }
  }
  j["gas"]["max_packing_fraction"] = max_phi;
  j["gas"]["max_packing_height"] = max_phi_z;
  j["gas"]["profile_bin"] = cfg.profile_bin;
  table << "  max packing fraction " << format_number(max_phi, 4) << " at z = " << format_number(max_phi_z, 5) << "\n";

  // Histogram of ell from the pooled dwell times of Z.
  std::ostringstream hcsv;
  hcsv << "ell_lo,ell_hi,ell,p,p_error,gaussian\n" << std::setprecision(10);
  if (scene.has_piston()) {
    DwellHistogram pooled;
    pooled.width = cfg.dwell_width;
    for (const auto& r : results) pooled += r.dwell;
    const double Lh = j["piston"]["L"]["value"].get<double>();
    const double sh = j["piston"]["sigma"]["value"].get<double>();
    const double total = pooled.total();
    std::vector<double> traj_total(n_traj);
    for (int k = 0; k < n_traj; ++k) traj_total[k] = results[k].dwell.total();
    for (std::size_t b = 0; b < pooled.time.size(); ++b) {
      const long long bin = pooled.first + static_cast<long long>(b);
      const double lo = (bin * cfg.dwell_width - Lh) / sh, hi = ((bin + 1) * cfg.dwell_width - Lh) / sh;
      const double width = hi - lo;
      const double p = pooled.time[b] / total / width;
      double perr = 0;
      if (n_traj >= 2) {
        double s = 0, s2 = 0;
        for (int k = 0; k < n_traj; ++k) {
          const auto& h = results[k].dwell;
          const long long idx = bin - h.first;
          const double t = (idx >= 0 && idx < static_cast<long long>(h.time.size())) ? h.time[idx] : 0;
          const double pk = traj_total[k] > 0 ? t / traj_total[k] / width : 0;
          s += pk;
          s2 += pk * pk;
        }
        const double mk = s / n_traj;
        perr = std::sqrt(std::max(0.0, (s2 / n_traj - mk * mk) * n_traj / (n_traj - 1)) / n_traj);
      }
      const double c = 0.5 * (lo + hi);
      hcsv << lo << ',' << hi << ',' << c << ',' << p << ',' << perr << ',' << std::exp(-0.5 * c * c) / std::sqrt(2 * kPi)
           << '\n';
    }
  }

  // Joint distribution of (ell, u = V/sigma_V) from the uniform-in-time samples, against the
  // product of its marginals.
  std::ostringstream zcsv;
  zcsv << "ell_lo,ell_hi,u_lo,u_hi,p_joint,p_product\n" << std::setprecision(10);
  if (scene.has_piston()) {
    constexpr int kZvBins = 24;
    constexpr double kZvRange = 4.0;
    const double Lh = j["piston"]["L"]["value"].get<double>();
    const double sh = j["piston"]["sigma"]["value"].get<double>();
    double v_mean = 0, v_sq = 0, count = 0;
    for (const auto& r : results)
      for (const auto& zv : r.zv_samples) {
        v_mean += zv[1];
        v_sq += zv[1] * zv[1];
        count += 1;
      }
    std::vector<double> joint(kZvBins * kZvBins, 0.0), marg_ell(kZvBins, 0.0), marg_u(kZvBins, 0.0);
    if (count > 0 && sh > 0) {
      v_mean /= count;
      const double sv = std::sqrt(std::max(0.0, v_sq / count - v_mean * v_mean));
      const double bw = 2 * kZvRange / kZvBins;
      auto bin_of = [&](double x) {
        const double b = std::floor((x + kZvRange) / bw);
        return b >= 0 && b < kZvBins ? static_cast<int>(b) : -1;
      };
      for (const auto& r : results)
        for (const auto& zv : r.zv_samples) {
          const int a = bin_of((zv[0] - Lh) / sh), b = sv > 0 ? bin_of((zv[1] - v_mean) / sv) : -1;
          if (a >= 0) marg_ell[a] += 1;
          if (b >= 0) marg_u[b] += 1;
          if (a >= 0 && b >= 0) joint[a * kZvBins + b] += 1;
        }
      double distance = 0;
      for (int a = 0; a < kZvBins; ++a)
        for (int b = 0; b < kZvBins; ++b) {
          const double pj = joint[a * kZvBins + b] / count / (bw * bw);
          const double pp = marg_ell[a] / count * marg_u[b] / count / (bw * bw);
          distance += 0.5 * std::abs(pj - pp) * bw * bw;
          zcsv << -kZvRange + a * bw << ',' << -kZvRange + (a + 1) * bw << ',' << -kZvRange + b * bw << ','
               << -kZvRange + (b + 1) * bw << ',' << pj << ',' << pp << '\n';
        }
      j["zv"]["samples"] = count;
      j["zv"]["joint_product_distance"] = distance;
    }
  }

  // Time series.
  std::ostringstream tcsv;
  tcsv << "trajectory,tau,t,Z,V\n" << std::setprecision(12);
  for (int k = 0; k < n_traj; ++k)
    for (const auto& s : results[k].series) tcsv << k << ',' << s[0] << ',' << s[1] << ',' << s[2] << ',' << s[3] << '\n';

  // Counts over the whole run, transients included.
  Counters c;
  for (const auto& r : results) {
    c.events += r.counters.events;
    c.pair += r.counters.pair;
    c.wall += r.counters.wall;
    c.piston += r.counters.piston;
    c.tc_elastic += r.counters.tc_elastic;
    c.crossings += r.counters.crossings;
  }
  j["counts"]["pair_collisions"] = c.pair;
  j["counts"]["wall_collisions"] = c.wall;
  j["counts"]["piston_collisions"] = c.piston;
  j["counts"]["tc_elastic"] = c.tc_elastic;
  j["counts"]["cell_crossings"] = c.crossings;
  j["counts"]["events"] = c.events;
  j["counts"]["collisions_per_particle"] = 2.0 * static_cast<double>(c.pair) / (scene.n * n_traj);
  j["errors"]["method"] = "jackknife over blocks of all trajectories";
  j["errors"]["bins"] = static_cast<std::uint64_t>(bins.empty() ? 0 : bins[0].size()) * n_traj;
  j["errors"]["block_length_bins"] = block_length;
  j["errors"]["blocks"] = blocks.size();
  j["errors"]["correlation_time_bins"] = tau_bins;
  j["errors"]["bin_collisions_per_particle"] = 2.0 * static_cast<double>(cfg.bin_pairs) / scene.n;
  if (blocks.size() < 20)
    table << "  warning: only " << blocks.size()
          << " blocks long against the correlation time: error bars are rough; run longer\n";

  // (a resumed run counts the time spent before its checkpoint too)
  const double wall_seconds =
      wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double cpu = cpu_before + cpu_seconds() - cpu_start;
  j["complete"] = true;
  j["perf"]["wall_seconds"] = wall_seconds;
  j["perf"]["cpu_seconds"] = cpu;
  j["perf"]["resumed"] = !options.resume_path.empty();
  j["perf"]["collisions_per_second"] = static_cast<double>(c.pair) / wall_seconds;
  j["perf"]["events_per_second"] = static_cast<double>(c.events) / wall_seconds;
  table << "  " << c.pair << " collisions, " << c.events << " events in " << format_number(wall_seconds, 3) << " s ("
        << format_number(c.pair / wall_seconds / 1e6, 3) << " M collisions/s)\n";

  RunOutput out;
  out.summary = std::move(j);
  out.table = table.str();
  out.timeseries_csv = tcsv.str();
  out.hist_ell_csv = hcsv.str();
  out.profiles_csv = pcsv.str();
  out.hist_zv_csv = zcsv.str();
  return out;
}

void write_run_output(const RunOutput& output, const std::string& dir) {
  make_output_dir(dir);
  write_file_atomic(dir + "/timeseries.csv", output.timeseries_csv);
  write_file_atomic(dir + "/hist_ell.csv", output.hist_ell_csv);
  write_file_atomic(dir + "/profiles.csv", output.profiles_csv);
  write_file_atomic(dir + "/hist_zv.csv", output.hist_zv_csv);
  write_file_atomic(dir + "/summary.json", output.summary.dump(2) + "\n");  // last: marks the run complete
}

}  // namespace vp
