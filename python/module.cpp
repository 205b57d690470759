// The Python module's native half (_vibropiston): scenes with the command line's keys and
// checks, whole statistics runs (the GIL released, Ctrl-C honoured between slices), and a
// steppable Simulation around one engine. vibropiston/__init__.py wraps it with numpy
// arrays and docstrings; the behaviour lives in core/, never here.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/engine/engine.hpp"
#include "core/engine/format.hpp"
#include "core/engine/periodic.hpp"
#include "core/engine/scene.hpp"
#include "core/measure/atomic_file.hpp"
#include "core/measure/checkpoint.hpp"
#include "core/measure/frame.hpp"
#include "core/measure/live.hpp"
#include "core/measure/live_controls.hpp"
#include "core/measure/live_manifest.hpp"
#include "core/measure/live_readouts.hpp"
#include "core/measure/observables.hpp"
#include "core/measure/output_dir.hpp"
#include "core/measure/run.hpp"
#include "core/measure/scene_file.hpp"
#include "core/measure/xyz_dump.hpp"
#include "core/research/analysis.hpp"
#include "core/research/plan.hpp"
#include "core/research/sweep.hpp"
#include "core/research/sweep_data.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace vp::python {

namespace {

// A Python value as the text a scene file or --set would give for it.
std::string key_text(const std::string& key, const py::handle& handle) {
  const auto value = py::reinterpret_borrow<py::object>(handle);
  if (py::isinstance<py::bool_>(value))
    throw InputError("key '" + key + "': expected a number or a string, not a bool");
  if (py::isinstance<py::str>(value)) {
    check_key_value_type(key, true, value.cast<std::string>());  // typed as a scene file is
    return value.cast<std::string>();
  }
  std::string text;
  if (py::isinstance<py::int_>(value) || py::hasattr(value, "__index__"))
    text = py::str(py::int_(value));
  else if (py::isinstance<py::float_>(value) || py::hasattr(value, "__float__"))
    text = format_number(py::float_(value).cast<double>());
  if (!text.empty()) {
    check_key_value_type(key, false, text);
    return text;
  }
  throw InputError("key '" + key + "': expected a number or a string, got " +
                   py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

SceneParams with_keys(SceneParams scene, const py::kwargs& keys) {
  for (const auto& [name, value] : keys) {
    const std::string key = name.cast<std::string>();
    set_scene_key(scene, key, key_text(key, value));
  }
  validate_scene(scene);
  for (const auto& line : scene_warnings(scene)) py::module_::import("warnings").attr("warn")("vibropiston: " + line);
  return scene;
}

// A scene value as Python would hold it (int, float or str: the key's type in the table).
py::object key_value(const SceneParams& scene, const SceneKey& key) {
  const std::string text = scene_value_text(scene, key);
  switch (key_type(key)) {
    case KeyType::integer:
      return py::int_(std::stoull(text));
    case KeyType::real:
      return py::float_(std::stod(text));
    case KeyType::wall:
    case KeyType::text:
      return py::str(text);
  }
  return py::none();
}

py::dict scene_dict(const SceneParams& scene) {
  py::dict d;
  for (const SceneKey& key : scene_key_table()) d[py::str(key.name)] = key_value(scene, key);
  return d;
}

// Ctrl-C while a run goes: the run's poll (on this thread, about twice a second) takes the GIL
// and runs Python's signal handlers; a raised exception stops the run at its next slice.
struct SignalWatch {
  std::atomic<int> stop{0};
  std::optional<py::error_already_set> error;
  void poll() {
    py::gil_scoped_acquire gil;
    if (error || PyErr_CheckSignals() == 0) return;
    error.emplace();  // fetches KeyboardInterrupt (or whatever the handler raised)
    stop = SIGINT;
  }
};

// run(): the whole statistics run, and with `out` the files of `vibropiston run --out`.
py::dict run(const SceneParams& scene, std::optional<int> threads, std::optional<std::string> out, bool progress,
             bool force, bool resume) {
  validate_scene(scene);
  RunOptions options;
  options.threads = threads.value_or(0);
  if (options.threads < 0 || options.threads > 4096)
    throw InputError("threads = " + std::to_string(options.threads) +
                     " is out of range: allowed 0 (all cores) to 4096");
  const std::string dir = out.value_or("");
  if (resume && dir.empty()) throw InputError("run: resume=True continues the run in out: give out");
  if (!dir.empty()) {  // (the command line's meaning of --out, core/measure/output_dir.hpp)
    const RunDir claimed = claim_run_dir(dir, scene, resume, force, python_output_words());
    make_output_dir(dir);
    options.checkpoint_path = claimed.checkpoint;
    if (claimed.resuming) options.resume_path = claimed.checkpoint;
  } else {
    check_dump_target(scene, "", force);
  }
  const std::string size_warning = dump_size_warning(scene);
  if (!size_warning.empty()) py::module_::import("warnings").attr("warn")("vibropiston: " + size_warning);

  SignalWatch watch;
  options.stop = &watch.stop;
  py::object stderr_file = py::module_::import("sys").attr("stderr");
  bool shown = false;
  options.progress = [&](double fraction, double rate, double elapsed) {
    watch.poll();
    if (!progress) return;
    py::gil_scoped_acquire gil;
    stderr_file.attr("write")(progress_line(fraction, rate, elapsed));
    shown = true;
  };
  RunOutput result;
  try {
    py::gil_scoped_release release;
    result = run_scene(scene, options);
  } catch (const Interrupted& e) {
    if (!dir.empty())
      write_file_atomic(
          (fs::path(dir) / "summary.json").string(),
          interrupted_summary_json(scene, "SIGINT", e.fraction, python_output_words().resume_call(dir)).dump(2) + "\n");
    if (shown) stderr_file.attr("write")("\n");
    if (watch.error) throw *watch.error;
    throw;
  }
  if (shown) stderr_file.attr("write")("\r" + std::string(60, ' ') + "\r");
  if (!dir.empty()) write_run_output(result, dir);  // and removes the checkpoint
  py::dict d;
  d["summary"] = result.summary.dump();
  d["table"] = result.table;
  d["timeseries"] = result.timeseries_csv;
  d["hist_ell"] = result.hist_ell_csv;
  d["profiles"] = result.profiles_csv;
  d["hist_zv"] = result.hist_zv_csv;
  return d;
}

py::dict sweep(const std::string& plan_path, const std::string& profile, const std::string& out, int threads) {
  const Plan plan = load_plan(plan_path);
  SweepOptions options;
  options.profile = profile;
  options.out_dir = out;
  options.threads = threads;
  SignalWatch watch;
  options.stop = &watch.stop;
  options.progress = [&](double, double, double, const std::string&, int, int) { watch.poll(); };
  SweepResult result;
  try {
    py::gil_scoped_release release;
    result = run_sweep(plan, options);
  } catch (const Interrupted&) {
    if (watch.error) throw *watch.error;
    throw;
  }
  py::dict d;
  d["points"] = result.points;
  d["ran"] = result.ran;
  d["skipped"] = result.skipped;
  return d;
}

// analysis.json's contents for finished sweeps: each figure's numbers by its id.
std::string analyze(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("analyze: give at least one sweep directory");
  nlohmann::json numbers;
  for (const SweepData& s : load_sweeps(dirs)) {
    const FigureOutput f = analyze_sweep(s);
    numbers[f.id] = f.numbers;
    numbers[f.id]["plan"] = s.plan.value("plan", "");
    numbers[f.id]["profile"] = s.plan.value("profile", "");
    numbers[f.id]["warnings"] = f.warnings;
  }
  return numbers.dump();
}

// One engine stepped from Python: trajectory `stream` of the scene's seed, as `run` starts it.
class Simulation {
 public:
  Simulation(const SceneParams& scene, const py::object& seed, std::uint64_t stream) {
    SceneParams s = scene;
    if (!seed.is_none()) set_scene_key(s, "seed", key_text("seed", seed));
    validate_scene(s);
    engine_ = std::make_unique<Engine>(s, stream);
    start_tally();
  }
  explicit Simulation(std::unique_ptr<Engine> engine) : engine_(std::move(engine)) {}

  // One of: tau more collisions per particle, `events` more valid events, or every event up
  // to the simulated time `until` (the bodies are then read at exactly that time).
  void advance(std::optional<double> tau, std::optional<std::uint64_t> events, std::optional<double> until) {
    if (int(tau.has_value()) + int(events.has_value()) + int(until.has_value()) != 1)
      throw InputError("advance: give exactly one of tau=, events= or until=");
    if (tau && !(*tau >= 0 && *tau <= 1e12))
      throw InputError("advance: tau = " + format_number(*tau) + " is out of range: allowed [0, 1e12]");
    if (until && !(*until >= time() && *until <= 1e300))
      throw InputError("advance: until = " + format_number(*until) +
                       " is out of range: allowed [time = " + format_number(time()) + ", 1e300]");
    py::gil_scoped_release release;
    Engine& e = *engine_;
    if (tau) e.advance_collisions_per_particle(e.tau() + *tau);
    if (events) e.advance_events(*events);
    if (until) {
      while (e.time_offset() + e.next_event_time() <= *until)
        if (!e.step()) break;
    }
    view_time_ = until ? *until - e.time_offset() : e.now();
  }

  // The time the state is read at: the last event's, or `until` of the last advance.
  double time() const { return engine_->time_offset() + view_time(); }

  // Every body at time(), as copies the caller owns.
  py::dict state() const {
    const Engine& e = *engine_;
    const int n = e.disks();
    const double t = view_time();
    py::array_t<double> x(n), z(n), vx(n), vz(n);
    auto px = x.mutable_unchecked<1>(), pz = z.mutable_unchecked<1>();
    auto pvx = vx.mutable_unchecked<1>(), pvz = vz.mutable_unchecked<1>();
    const double width = e.scene().width;
    for (int i = 0; i < n; ++i) {
      e.disk_at(i, t, px(i), pz(i), pvx(i), pvz(i));
      px(i) = wrap_periodic(px(i), width);  // the engine lets x run past W until a crossing
    }
    py::dict d;
    d["x"] = x;
    d["z"] = z;
    d["vx"] = vx;
    d["vz"] = vz;
    const bool piston = e.scene().has_piston();
    d["piston_z"] = piston ? e.piston_height_at(t) : 0.0;
    d["piston_v"] = piston ? e.piston_velocity_at(t) : 0.0;
    d["time"] = time();
    return d;
  }

  // The piston's statistics since the tally last restarted (exact time integrals).
  py::dict tally() {
    Engine& e = *engine_;
    e.flush();
    const Tally& t = e.tally();
    py::dict d;
    d["time"] = t.time;
    d["pair_collisions"] = t.pair;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    PistonReadouts r{nan, nan, nan, nan, nan, nan};
    if (e.scene().has_piston()) r = piston_readouts(t, e.z_ref(), e.scene().piston_mass());
    d["L"] = r.L;
    d["sigma"] = r.sigma;
    d["ell3"] = r.ell3;
    d["ell4"] = r.ell4;
    d["T_P"] = r.T_P;
    return d;
  }

  void reset_tally() {
    engine_->stop_measuring();
    engine_->tally() = Tally{};
    start_tally();
  }

  py::dict snapshot() const {
    const Snapshot s = still_snapshot(*engine_);
    py::dict d;
    d["tau"] = s.tau;
    d["piston_z"] = s.piston_z;
    d["piston_v"] = s.piston_v;
    d["packing_fraction"] = s.packing_fraction;
    d["speed_unit"] = s.speed_unit;
    d["speed_unit_name"] = s.speed_unit_name;
    d["x"] = py::array_t<float>(s.x.size(), s.x.data());
    d["z"] = py::array_t<float>(s.z.size(), s.z.data());
    d["speed"] = py::array_t<float>(s.speed.size(), s.speed.data());
    return d;
  }

  Engine& engine() { return *engine_; }
  const Engine& engine() const { return *engine_; }

 private:
  // Heights are integrated from the piston's height when the tally starts (no cancellation).
  void start_tally() {
    const double z_ref = engine_->scene().has_piston() ? engine_->piston_height_at(engine_->now()) : 0.0;
    engine_->start_measuring(z_ref, nullptr);
  }
  // Only advance() moves the engine, and it sets view_time_ (in the engine's current epoch).
  double view_time() const { return view_time_ >= 0 ? view_time_ : engine_->now(); }
  std::unique_ptr<Engine> engine_;
  double view_time_ = -1;
};

}  // namespace

PYBIND11_MODULE(_vibropiston, m) {
  m.doc() = "Native half of vibropiston (use the vibropiston package).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const CheckpointError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const EngineError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  py::class_<SceneParams>(m, "Scene")
      .def(py::init<>())
      .def("__getitem__",
           [](const SceneParams& s, const std::string& key) {
             const SceneKey* found = find_scene_key(key);
             if (!found) throw py::key_error("unknown scene key '" + key + "'");
             return key_value(s, *found);
           })
      .def("to_dict", &scene_dict, "Every key with its value (int, float or str), as a dict.")
      .def(
          "replace", [](const SceneParams& s, const py::kwargs& keys) { return with_keys(s, keys); },
          "A copy with `keys` changed (checked as vibropiston.scene checks them).")
      .def("__eq__", [](const SceneParams& a, const SceneParams& b) { return scene_as_text(a) == scene_as_text(b); })
      .def("__repr__", [](const SceneParams& s) {
        std::string text = "vibropiston.Scene(";
        for (const auto& [key, value] : scene_dict(s))
          text += (text.back() == '(' ? "" : ", ") + py::str(key).cast<std::string>() + "=" +
                  py::repr(value).cast<std::string>();
        return text + ")";
      });
  m.def("scene_keys", &scene_keys, "The scene keys in the command line's order.");
  m.def("scene", [](const py::kwargs& keys) { return with_keys(SceneParams{}, keys); });
  m.def("scene_from_file", [](const std::string& path, const py::kwargs& keys) {
    SceneParams s;
    load_scene_file(s, path);
    return with_keys(s, keys);
  });
  m.def("sweep", &sweep, py::arg("plan"), py::arg("profile"), py::arg("out"), py::arg("threads"));
  m.def("analyze", &analyze, py::arg("dirs"));
  m.def("run", &run, py::arg("scene"), py::arg("threads") = py::none(), py::arg("out") = py::none(),
        py::arg("progress") = true, py::arg("force") = false, py::arg("resume") = false);

  // The live simulation of the viewer and the page (core/measure/live.hpp), for notebooks: its
  // readouts are the live front ends' (the readouts table, core/measure/readouts.hpp).
  py::class_<LiveSimulation>(m, "Live")
      .def(py::init<const SceneParams&>(), py::arg("scene"))
      .def(
          "advance",
          [](LiveSimulation& live, double tau) {
            py::gil_scoped_release unlocked;
            live.advance(tau);
          },
          py::arg("tau"))
      .def("set", &LiveSimulation::set, py::arg("key"), py::arg("value"))
      .def(
          "preset", [](LiveSimulation& live, const std::string& name) { live.apply(live_preset(name, live.scene())); },
          py::arg("name"))
      .def("readouts", [](const LiveSimulation& live) { return live_readouts(live).dump(); })
      .def_property_readonly("scene", &LiveSimulation::scene);
  m.def("readout_table", [] { return live_manifest({})["readouts"].dump(); });
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const SceneParams&, const py::object&, std::uint64_t>(), py::arg("scene"),
           py::arg("seed") = py::none(), py::arg("stream") = 0)
      .def(py::init([](const std::string& path) { return Simulation(read_engine_checkpoint(path)); }),
           py::arg("checkpoint"))
      .def("advance", &Simulation::advance, py::arg("tau") = py::none(), py::arg("events") = py::none(),
           py::arg("until") = py::none())
      .def("state", &Simulation::state,
           "Every body at `time` as numpy copies: x (in [0, W)), z, vx, vz; piston_z, piston_v; time.")
      .def("tally", &Simulation::tally,
           "The piston's statistics since the tally started: L, sigma, ell3, ell4, T_P (exact time "
           "integrals; NaN before any time has passed), time, pair_collisions.")
      .def("reset_tally", &Simulation::reset_tally, "Restarts the tally (e.g. after a transient).")
      .def("snapshot", &Simulation::snapshot,
           "What the renderer draws: disk centres and speeds (float32), piston, packing fraction, speed unit.")
      .def(
          "validate", [](const Simulation& s) { s.engine().validate(); },
          "Checks every engine invariant (overlaps, calendar, cells); RuntimeError naming the bodies on a violation.")
      .def(
          "state_hash", [](const Simulation& s) { return state_hash_text(s.engine().state_hash()); },
          "The engine's state hash, 16 hex digits (summary.json's final.state_hash).")
      .def_property_readonly("scene", [](const Simulation& s) { return s.engine().scene(); })
      .def_property_readonly("events", [](const Simulation& s) { return s.engine().counters().events; })
      .def_property_readonly("pair_collisions", [](const Simulation& s) { return s.engine().counters().pair; })
      .def_property_readonly("tau", [](const Simulation& s) { return s.engine().tau(); })
      .def_property_readonly("time", &Simulation::time)
      .def(
          "checkpoint", [](Simulation& s, const std::string& path) { write_engine_checkpoint(path, s.engine()); },
          "Writes the whole state atomically; Simulation.load continues bit for bit.");
}

}  // namespace vp::python
