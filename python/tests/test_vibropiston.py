"""The Python module against the command line: same summaries, files and hashes; clear errors;
Ctrl-C that loses nothing; trajectory files that ASE reads back at the engine's positions."""
import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import vibropiston as vp
from conftest import SHORT, SOURCE, cli, sets


def without_perf(summary):
    s = json.loads(json.dumps(summary))
    s.pop("perf", None)
    s["params"].pop("dump", None)  # each run's own trajectory file
    return s


# --- run() is `vibropiston run` ---------------------------------------------------------

def test_run_gives_the_command_lines_summary_and_files(cli_short_run):
    result = vp.run(vp.scene(**SHORT), threads=2, progress=False)
    with open(cli_short_run / "summary.json") as f:
        reference = json.load(f)
    assert without_perf(result.summary) == without_perf(reference)
    assert result["piston"]["L"]["value"] > 0
    # printed: the command line's table, each value to its error's precision
    assert str(result) == result.table
    assert "piston L" in str(result) and " +- " in str(result)
    for name in ("timeseries", "hist_ell", "profiles", "hist_zv"):
        text = (cli_short_run / (name + ".csv")).read_text()
        assert result.csv[name] == text
        header = text.splitlines()[0].split(",")
        table = np.loadtxt(cli_short_run / (name + ".csv"), delimiter=",", skiprows=1, ndmin=2)
        arrays = getattr(result, name)
        assert list(arrays) == header
        for k, column in enumerate(header):
            assert isinstance(arrays[column], np.ndarray)
            np.testing.assert_array_equal(arrays[column], table[:, k])


def test_run_with_one_thread_is_the_same_run(cli_short_run):
    result = vp.run(vp.scene(**SHORT), threads=1, progress=False)
    with open(cli_short_run / "summary.json") as f:
        assert without_perf(result.summary) == without_perf(json.load(f))


def test_out_writes_the_command_lines_files_and_keeps_results(tmp_path, cli_short_run):
    scene = vp.scene(**SHORT)
    vp.run(scene, threads=2, out=tmp_path, progress=False)
    for name in ("timeseries.csv", "hist_ell.csv", "profiles.csv", "hist_zv.csv"):
        assert (tmp_path / name).read_text() == (cli_short_run / name).read_text()
    assert not (tmp_path / "checkpoint.bin").exists()
    with pytest.raises(OSError, match="already holds results"):
        vp.run(scene, out=tmp_path, progress=False)


# --- bad input: ValueError with the command line's message, never a crash --------------

@pytest.mark.parametrize("keys, named", [
    ({"nope": 1}, "unknown key 'nope'"),
    ({"alpha": 1.5}, "key 'alpha' = 1.5 is out of range: allowed (0, 1]"),
    ({"alpha": float("nan")}, "key 'alpha'"),
    ({"n": 1}, "key 'n'"),
    ({"n": 2.5}, "key 'n'"),
    ({"wall": "bouncy"}, "key 'wall'"),
    ({"mass_ratio": -3}, "key 'mass_ratio'"),
    ({"trajectories": True}, "key 'trajectories'"),
    ({"alpha": [1]}, "key 'alpha': expected a number or a string"),
    ({"dump_every": 5}, "key 'dump_every'"),
    ({"n": "420"}, "key 'n' takes a number, not the string"),
    ({"wall": 2}, "key 'wall' takes a wall's name"),
])
def test_bad_keys_raise_value_error_naming_the_key(keys, named):
    with pytest.raises(ValueError) as e:
        vp.scene(**keys)
    assert named in str(e.value)
    assert "\n" not in str(e.value)


def test_the_same_message_as_the_command_line():
    done = cli("run", "--quiet", "--set", "alpha=1.5", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as e:
        vp.scene(alpha=1.5)
    assert done.stderr.strip() == "vibropiston: error: " + str(e.value)


def test_scene_files(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text("mass_ratio = 150\nwall = \"sawtooth\"\n")
    s = vp.scene_from_file(good, duration=100)
    assert s["mass_ratio"] == 150.0 and s["duration"] == 100.0 and s["n"] == 420
    assert vp.scene_from_file(SOURCE / "assets" / "scenes" / "default.toml") == vp.scene()
    bad = tmp_path / "bad.toml"
    bad.write_text("alpha = = 1\n")
    with pytest.raises(ValueError, match="bad.toml' line 1"):
        vp.scene_from_file(bad)
    out_of_range = tmp_path / "range.toml"
    out_of_range.write_text("alpha = 3\n")
    with pytest.raises(ValueError, match="key 'alpha'"):
        vp.scene_from_file(out_of_range)
    with pytest.raises(ValueError, match="no/such.toml"):
        vp.scene_from_file("/no/such.toml")


def test_bad_arguments():
    with pytest.raises(TypeError):
        vp.run({"alpha": 1})
    with pytest.raises(ValueError, match="threads"):
        vp.run(vp.scene(**SHORT), threads=-1)
    sim = vp.Simulation(vp.scene(n=20, width=10))
    with pytest.raises(ValueError, match="exactly one"):
        sim.advance()
    with pytest.raises(ValueError, match="exactly one"):
        sim.advance(tau=1, events=5)
    with pytest.raises(ValueError, match="tau"):
        sim.advance(tau=-1)
    with pytest.raises(ValueError, match="events"):
        sim.advance(events=-1)
    with pytest.raises(ValueError, match="until"):
        sim.advance(until=-1)
    with pytest.raises(ValueError, match="seed"):
        vp.Simulation(vp.scene(), seed=-1)
    with pytest.raises(ValueError, match="stream"):
        vp.Simulation(vp.scene(), stream="a")


def test_run_to_a_target_is_the_command_lines(tmp_path):
    keys = {"n": 60, "width": 20, "v_wall": 10, "transient": 300, "trajectories": 3, "pilot": 300}
    result = vp.run(vp.scene(**keys), threads=2, progress=False, target={"piston.L": "0.5%", "piston.ell3": 0.5})
    target = result["target"]
    assert [t["requested"] for t in target["targets"]] == ["piston.L=0.5%", "piston.ell3=0.5"]
    assert target["all_met"]
    assert result["params"]["duration"] == target["actual_duration"]
    cli("run", "--quiet", "--threads", "2", "--out", tmp_path / "cli", *sets(keys),
        "--target", "piston.L=0.5%", "--target", "piston.ell3=0.5")
    with open(tmp_path / "cli" / "summary.json") as f:
        assert without_perf(json.load(f)) == without_perf(result.summary)


@pytest.mark.parametrize("target, named", [
    ({}, "run: target = {}"),
    ({"piston.L": -1}, "key 'target'"),
    ({"piston.L": True}, "target['piston.L'] = True"),
    ({"piston.L": "1"}, "target['piston.L'] = '1'"),
    ({"no.such": 1}, "'no.such' is not an estimate"),
    ({"piston.L=1": 1}, "target key 'piston.L=1'"),
])
def test_bad_targets_name_the_target(target, named):
    with pytest.raises(ValueError) as e:
        vp.run(vp.scene(n=20, width=10), progress=False, target=target)
    assert named in str(e.value)
    assert "\n" not in str(e.value)


def test_damaged_checkpoints_name_the_file(tmp_path):
    sim = vp.Simulation(vp.scene(n=40, width=10))
    sim.advance(events=1000)
    path = tmp_path / "sim.ckpt"
    sim.checkpoint(path)
    data = path.read_bytes()
    cases = {
        "truncated.ckpt": data[: len(data) // 2],
        "flipped.ckpt": data[:100] + bytes([data[100] ^ 0x10]) + data[101:],
        "empty.ckpt": b"",
        "foreign.ckpt": b"not a checkpoint at all" * 10,
    }
    for name, contents in cases.items():
        (tmp_path / name).write_bytes(contents)
        with pytest.raises(ValueError, match=name):
            vp.Simulation.load(tmp_path / name)
    with pytest.raises(ValueError, match="missing.ckpt"):
        vp.Simulation.load(tmp_path / "missing.ckpt")
    # a run's damaged checkpoint in out: named, the directory left as it was
    out = tmp_path / "out"
    out.mkdir()
    (out / "checkpoint.bin").write_bytes(b"VIBROCKP" + bytes(12))
    with pytest.raises(OSError, match=r"already holds an unfinished run: use resume=True to continue it, force=True"):
        vp.run(vp.scene(**SHORT), out=out, progress=False)
    with pytest.raises(ValueError, match="checkpoint.bin"):
        vp.run(vp.scene(**SHORT), out=out, progress=False, resume=True)
    assert sorted(p.name for p in out.iterdir()) == ["checkpoint.bin"]
    run_checkpoint = tmp_path / "run.bin"
    run_checkpoint.write_bytes(b"VIBROCKP" + bytes(40))
    with pytest.raises(ValueError, match="run.bin"):
        vp.Simulation.load(run_checkpoint)


# --- Simulation -------------------------------------------------------------------------

def test_simulation_reaches_the_runs_state_hashes(cli_short_run):
    with open(cli_short_run / "summary.json") as f:
        final = json.load(f)["final"]
    scene = vp.scene(**SHORT)
    for stream in range(SHORT["trajectories"]):
        sim = vp.Simulation(scene, stream=stream)
        sim.advance(events=final["events"][stream])
        assert sim.events == final["events"][stream]
        assert sim.state_hash() == final["state_hash"][stream]


def test_seed_and_checkpoints_continue_bit_for_bit(tmp_path):
    scene = vp.scene(seed=1)
    a = vp.Simulation(scene, seed=7)
    b = vp.Simulation(scene.replace(seed=7))
    a.advance(events=20000)
    b.advance(events=20000)
    assert a.state_hash() == b.state_hash()
    a.checkpoint(tmp_path / "a.ckpt")
    c = vp.Simulation.load(tmp_path / "a.ckpt")
    assert c.state_hash() == a.state_hash()
    assert c.tally()["L"] == a.tally()["L"]
    a.advance(events=30000)
    c.advance(events=30000)
    assert c.state_hash() == a.state_hash()
    a.validate()
    c.validate()


def test_state_arrays_are_copies_the_engine_never_touches():
    sim = vp.Simulation(vp.scene(n=60, width=20, v_wall=10))
    sim.advance(tau=5)
    state = sim.state()
    assert state["x"].shape == (60,) and state["z"].dtype == np.float64
    kept = {k: np.array(state[k]) for k in ("x", "z", "vx", "vz")}
    state["x"][:] = -1.0  # the caller's own copy
    again = sim.state()
    np.testing.assert_array_equal(again["x"], kept["x"])
    sim.advance(tau=5)
    np.testing.assert_array_equal(again["z"], kept["z"])  # old arrays stay as they were
    assert not np.array_equal(sim.state()["z"], kept["z"])


def test_advance_until_reads_every_body_at_that_time():
    sim = vp.Simulation(vp.scene(n=60, width=20, v_wall=10))
    sim.advance(tau=10)
    t = sim.time + 0.123
    sim.advance(until=t)
    s = sim.state()
    assert s["time"] == t and sim.time == t
    assert np.all(s["x"] >= -1e-9) and np.all(s["z"] > 0) and np.all(s["z"] < s["piston_z"])


def _digamma(x):
    """psi(x) for x > 0: shifted up by the recurrence, then the asymptotic series."""
    shift = 0.0
    while x < 20:
        shift -= 1 / x
        x += 1
    return shift + math.log(x) - 1 / (2 * x) - 1 / (12 * x**2) + 1 / (120 * x**4) - 1 / (252 * x**6)


def test_tally_reads_the_exact_equilibrium_in_standard_errors():
    # A dilute elastic gas on a thermal wall: T_P = T_w exactly, and L is the point-particle
    # Beta law's plus the disks' first-order size correction d + N (pi d^2/2) / W.
    n, width, tw, mu = 60, 20, 100.0, 10
    scene = vp.scene(wall="thermal", alpha=1, alpha_p=1, n=n, width=width, wall_temperature=tw, mass_ratio=mu)
    exact_L = tw * (_digamma(n + 1 + mu) - _digamma(mu)) + 1 + n * math.pi / 2 / width
    L, TP = [], []
    for stream in range(6):
        sim = vp.Simulation(scene, stream=stream)
        sim.advance(tau=200)
        sim.reset_tally()
        sim.advance(tau=3000)
        t = sim.tally()
        assert t["time"] > 0 and t["pair_collisions"] > 0 and t["sigma"] > 0
        L.append(t["L"])
        TP.append(t["T_P"])
    for values, exact in ((L, exact_L), (TP, tw)):
        mean, se = np.mean(values), np.std(values, ddof=1) / math.sqrt(len(values))
        print("tally %.4g +- %.2g, exact %.4g" % (mean, se, exact))
        assert abs(mean - exact) < 3 * se
    snap = sim.snapshot()
    assert snap["x"].shape == (n,) and snap["speed_unit_name"] == "sqrt(T_w/m)"


# --- Ctrl-C -----------------------------------------------------------------------------

CHILD = textwrap.dedent("""
    import sys, time, vibropiston as vp
    keys = dict(duration=10000, transient=500, trajectories=2, dump=sys.argv[2], dump_every=500)
    try:
        print("started", flush=True)
        vp.run(vp.scene(**keys), threads=2, out=sys.argv[1], progress=False)
        print("finished", flush=True)
    except KeyboardInterrupt:
        print("interrupted %.3f" % time.monotonic(), flush=True)
        sys.exit(42)
""")


def test_ctrl_c_raises_keyboard_interrupt_within_a_second_and_the_run_resumes(tmp_path):
    keys = dict(duration=10000, transient=500, trajectories=2, dump_every=500)
    out = tmp_path / "run"
    env = dict(os.environ)
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(out), str(tmp_path / "cut.xyz")],
                             stdout=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "started"
    part = tmp_path / "cut.xyz.part"
    deadline = time.monotonic() + 60
    while not (part.exists() and part.stat().st_size > 0) and time.monotonic() < deadline:
        time.sleep(0.02)  # frames are being written: the measurement is under way
    time.sleep(0.3)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    line = child.stdout.readline().strip()
    assert child.wait(timeout=30) == 42, line
    assert line.startswith("interrupted")
    latency = float(line.split()[1]) - sent
    print("KeyboardInterrupt %.3f s after SIGINT" % latency)
    assert latency < 1.0
    with open(out / "summary.json") as f:
        interrupted = json.load(f)
    assert interrupted["complete"] is False
    assert interrupted["resume"] == "vibropiston.run(scene, out='%s', resume=True)" % out
    assert (tmp_path / "cut.xyz.part").exists() and not (tmp_path / "cut.xyz").exists()

    scene = vp.scene(dump=str(tmp_path / "cut.xyz"), **keys)
    with pytest.raises(OSError, match="unfinished run: use resume=True"):  # as the command line refuses
        vp.run(scene, threads=2, out=out, progress=False)
    resumed = vp.run(scene, threads=2, out=out, progress=False, resume=True)
    assert resumed["perf"]["resumed"] is True
    whole = vp.run(vp.scene(dump=str(tmp_path / "whole.xyz"), **keys), threads=2, progress=False)
    assert without_perf(resumed.summary) == without_perf(whole.summary)
    assert (tmp_path / "cut.xyz").read_bytes() == (tmp_path / "whole.xyz").read_bytes()


# --- trajectory files read by ASE --------------------------------------------------------

def test_ase_reads_every_frame_at_the_engines_positions(tmp_path):
    ase_io = pytest.importorskip("ase.io")
    keys = dict(n=100, width=20, v_wall=10, duration=1000, transient=200, trajectories=1, dump_every=50)
    path = tmp_path / "run.xyz"
    cli("run", "--quiet", *sets(keys), "--dump", path)
    frames = ase_io.read(str(path), index=":")
    assert len(frames) == 1000 // 50 + 1
    sim = vp.Simulation(vp.scene(**{k: v for k, v in keys.items() if k != "dump_every"}))
    for atoms in frames:
        assert len(atoms) == 101
        assert list(atoms.pbc) == [True, False, False]
        sim.advance(until=atoms.info["Time"])
        s = sim.state()
        cell = atoms.cell.lengths()
        assert cell[0] == 20 and cell[1] == atoms.info["piston_Z"]
        assert abs(atoms.info["piston_Z"] - s["piston_z"]) < 1e-9
        pos = atoms.positions
        dx = (pos[:100, 0] - s["x"] + 10) % 20 - 10  # periodic in x
        assert np.max(np.abs(dx)) < 1e-9
        assert np.max(np.abs(pos[:100, 1] - s["z"])) < 1e-9
        assert atoms.get_chemical_symbols()[100] == "X" and abs(pos[100, 1] - s["piston_z"]) < 1e-9
        np.testing.assert_allclose(atoms.arrays["vel"][:100, 1], s["vz"], atol=1e-9)


# --- the examples -------------------------------------------------------------------------

@pytest.mark.parametrize("script", ["piston_distribution.py", "temperature_ratio.py"])
def test_examples_write_their_figures(tmp_path, script):
    png = tmp_path / (script[:-3] + ".png")
    done = subprocess.run([sys.executable, str(SOURCE / "examples" / script), "--quick", "--out", str(png)],
                          capture_output=True, text=True, env=dict(os.environ, MPLBACKEND="Agg"), timeout=300)
    assert done.returncode == 0, done.stderr
    assert png.stat().st_size > 10000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


# --- sweep and analyze ----------------------------------------------------------------------

SMALL_PLAN = """
figure = "5"
title = "small test plan"
[base]
n = 30
width = 10
v_wall = 20
dump = "t.xyz"
dump_every = 5
[grid]
alpha = [0.9, 0.95]
mass_ratio = [10, 20, 40]
[profiles.smoke]
transient = 200
duration = 10
trajectories = 2
[profiles.quick]
duration = 100
[profiles.paper]
duration = 1000
"""


def test_sweep_and_analyze(tmp_path):
    plan = tmp_path / "small.toml"
    plan.write_text(SMALL_PLAN)
    out = tmp_path / "sweep"
    first = vp.sweep(plan, profile="smoke", out=out, threads=2)
    assert first == {"points": 6, "ran": 6, "skipped": 0}
    points = sorted((out / "points").iterdir())
    assert len(points) == 6
    for point in points:  # a plan's trajectory file goes into each point's directory
        assert (point / "summary.json").exists()
        assert (point / "t.xyz").read_text().count("Lattice=") == 3
    assert vp.sweep(plan, profile="smoke", out=out, threads=2)["skipped"] == 6
    analysis = vp.analyze(out)
    assert analysis["fig5"]["plan"] == "small" and analysis["fig5"]["profile"] == "smoke"
    with pytest.raises(ValueError, match="profile"):
        vp.sweep(plan, profile="huge", out=tmp_path / "other")
    with pytest.raises(ValueError, match="no/such"):
        vp.analyze("/no/such/sweep")


def test_live_readouts_are_the_tables():
    """The live simulation's readouts carry every row of the readouts table (issue 38): none
    while settling, every estimate once the transient has run, the texts as screens write them."""
    table = vp.readout_table()
    assert [r["key"] for r in table][:2] == ["tau", "z_star"]
    live = vp.Live(vp.scene(n=60, width=12, transient=20))
    r = live.readouts()
    assert r["settling"] is True
    for row in table:
        assert row["key"] in r and row["key"] in r["text"]
        if row["shown"] == "measuring":
            assert r[row["key"]] is None
    while live.readouts()["settling"]:
        live.advance(5)
    live.advance(40)
    r = live.readouts()
    assert r["L_star"] > 0 and r["text"]["L_star"] != "n/a"
    live.set("mass_ratio", 120)
    assert live.scene["mass_ratio"] == 120 and live.readouts()["settling"] is True
    with pytest.raises(ValueError, match="n"):
        live.set("n", 3)
    with pytest.raises(ValueError, match="tau"):
        live.advance(-1)
