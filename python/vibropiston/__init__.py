"""Vibropiston from Python: the event-driven simulator of a vibrated granular gas under a piston.

The same engine, scene keys and statistics as the ``vibropiston`` command line::

    import vibropiston as vp
    scene = vp.scene(mass_ratio=150, duration=5000)
    result = vp.run(scene, threads=2)
    print(result["piston"]["L"])            # summary.json's fields
    result.hist_ell["ell"], result.hist_ell["p"]   # numpy arrays

``Simulation`` steps one trajectory from Python (state as numpy copies, a running tally,
checkpoints); ``sweep`` and ``analyze`` reproduce the research's figures as the command line
does. Bad keys or values raise ``ValueError`` with the command line's one-line message.
"""

import io
import json

import numpy as np

from . import _vibropiston as _native

__all__ = ["Scene", "Result", "Simulation", "Live", "scene", "scene_from_file", "scene_keys", "readout_table", "run",
           "sweep", "analyze"]

Scene = _native.Scene
Scene.__doc__ = """A scene: every key of a scene file or ``--set``, resolved and checked (immutable).

``scene[key]`` reads a key, ``to_dict()`` gives all of them, ``replace(**keys)`` a changed copy."""


def scene_keys():
    """The scene keys, in the command line's order (as ``--set KEY=VALUE`` takes them)."""
    return list(_native.scene_keys())


def scene(**keys):
    """The default scene with ``keys`` applied, as ``vibropiston run --set KEY=VALUE ...``.

    Raises ValueError naming the key and its allowed range for an unknown key or a bad value.
    """
    return _native.scene(**keys)


def scene_from_file(path, **keys):
    """The scene of a flat TOML scene file (``assets/scenes/*.toml``), then ``keys`` on top.

    Raises ValueError naming the file and line for malformed TOML, or the key for a bad value.
    """
    return _native.scene_from_file(str(path), **keys)


def _csv_table(text):
    """A CSV text (header line, numbers) as a dict of numpy float arrays by column name."""
    lines = text.splitlines()
    if not lines:
        return {}
    names = lines[0].split(",")
    if len(lines) == 1:
        return {name: np.empty(0) for name in names}
    data = np.loadtxt(io.StringIO("\n".join(lines[1:])), delimiter=",", ndmin=2)
    return {name: data[:, k].copy() for k, name in enumerate(names)}


class Result:
    """A finished run: ``summary`` (summary.json as a dict; also ``result[key]``), ``table``
    (the printed table), and the CSV files as dicts of numpy arrays by column name:
    ``timeseries``, ``hist_ell``, ``profiles``, ``hist_zv`` (formats in docs/OUTPUT.md)."""

    def __init__(self, texts):
        self.summary = json.loads(texts["summary"])
        self.table = texts["table"]
        self.csv = {name: texts[name] for name in ("timeseries", "hist_ell", "profiles", "hist_zv")}
        self.timeseries = _csv_table(texts["timeseries"])
        self.hist_ell = _csv_table(texts["hist_ell"])
        self.profiles = _csv_table(texts["profiles"])
        self.hist_zv = _csv_table(texts["hist_zv"])

    def __getitem__(self, key):
        return self.summary[key]

    def __contains__(self, key):
        return key in self.summary

    def __repr__(self):
        return "<vibropiston.Result of %s>" % self.summary.get("params", {})

    def __str__(self):
        """The results table of ``vibropiston run``: each value to its error's precision."""
        return self.table


def _target_text(target):
    """The scene key ``target`` from a dict {estimate path: error}: an error is a positive number
    (a standard error) or a percentage string ("0.1%", relative to the value)."""
    if not isinstance(target, dict) or not target:
        raise ValueError("run: target = %r: allowed a non-empty dict {estimate: error}, e.g. "
                         "{'piston.ell3': 0.02, 'scaled.L_star': '0.1%%'}" % (target,))
    items = []
    for key, error in target.items():
        if not isinstance(key, str) or not key or any(c in key for c in ",=\n"):
            raise ValueError("run: target key %r: allowed an estimate's path in summary.json, e.g. 'piston.ell3'"
                             % (key,))
        if isinstance(error, str) and error.strip().endswith("%"):
            text = error.strip()
        elif isinstance(error, (int, float, np.integer, np.floating)) and not isinstance(error, bool):
            text = repr(float(error))
        else:
            raise ValueError("run: target[%r] = %r: allowed a positive number or a percentage string like '0.1%%'"
                             % (key, error))
        items.append("%s=%s" % (key, text))
    return ", ".join(items)


def run(scene, threads=None, out=None, progress=True, force=False, resume=False, target=None):
    """The whole statistics run of ``scene``, bit-identical to ``vibropiston run`` with the same keys.

    target: run to a precision instead of the scene's duration, as ``vibropiston run --target``:
    a dict {estimate: error}, the estimate by its path in summary.json and the error a standard
    error or a percentage string of the value, e.g. ``{"piston.ell3": 0.02, "scaled.L_star":
    "0.1%"}`` (the scene key ``target``; the run's ``summary["target"]`` says what was reached).

    threads: worker threads (None: all cores). out: a directory for the files of
    ``vibropiston run --out`` and a checkpoint while running, with the command line's meaning:
    results or an unfinished run there (stopped by Ctrl-C) are refused unless ``resume=True``
    (continue the unfinished run; its scene must be ``scene``) or ``force=True`` (start
    afresh over them). progress: a progress line on stderr. The GIL is released while the
    engine runs; Ctrl-C raises KeyboardInterrupt within a second, after writing the checkpoint
    when ``out`` is given. Returns a Result.
    """
    if not isinstance(scene, Scene):
        raise TypeError("run: scene must be a vibropiston.Scene (vibropiston.scene(...)), not %s"
                        % type(scene).__name__)
    if target is not None:
        scene = scene.replace(target=_target_text(target))
    texts = _native.run(scene, threads=threads, out=None if out is None else str(out),
                        progress=bool(progress), force=bool(force), resume=bool(resume))
    return Result(texts)


class Simulation(_native.Simulation):
    """One trajectory stepped from Python: stream ``stream`` (trajectory k of ``run``) of
    ``seed`` (default: the scene's), started as ``vibropiston run`` starts it.

    advance(tau=X) runs X more collisions per particle, advance(events=K) K more valid events,
    advance(until=T) to the simulated time T (the GIL released). state() gives every body at
    ``time`` as numpy copies (x, z, vx, vz, piston_z, piston_v, time); tally() the piston's statistics since the tally
    started (L, sigma, ell3, ell4, T_P, time); snapshot() what the renderer draws;
    validate() checks every engine invariant (RuntimeError on a violation); state_hash() the
    engine's hash as 16 hex digits (``summary["final"]["state_hash"]``); checkpoint(path) and
    Simulation.load(path) save and restore it bit for bit.
    """

    def __init__(self, scene, seed=None, stream=0):
        if not isinstance(scene, Scene):
            raise TypeError("Simulation: scene must be a vibropiston.Scene, not %s" % type(scene).__name__)
        if not isinstance(stream, (int, np.integer)) or isinstance(stream, bool) or not 0 <= int(stream) < 2**32:
            raise ValueError("Simulation: stream = %r is out of range: allowed an integer in [0, 2^32)" % (stream,))
        super().__init__(scene, seed, int(stream))

    def advance(self, tau=None, events=None, until=None):
        """Runs on by ``tau`` collisions per particle, ``events`` valid events, or to the
        simulated time ``until`` (then state() reads every body at exactly that time): one of them."""
        if events is not None and (isinstance(events, bool) or not isinstance(events, (int, np.integer))
                                   or not 0 <= int(events) <= 2**62):
            raise ValueError("advance: events = %r is out of range: allowed an integer in [0, 2^62]" % (events,))
        super().advance(tau=None if tau is None else float(tau), events=None if events is None else int(events),
                        until=None if until is None else float(until))
        return self

    @staticmethod
    def load(path):
        """A Simulation from ``checkpoint(path)``; ValueError naming the file if it is damaged."""
        sim = Simulation.__new__(Simulation)
        _native.Simulation.__init__(sim, str(path))
        return sim

    def checkpoint(self, path):
        """Writes the whole state (atomically) for Simulation.load."""
        super().checkpoint(str(path))


def readout_table():
    """The live readouts' table, as every live front end shows it: a dict per readout with its
    ``key`` (in ``Live.readouts()``), ``label``, ``unit``, ``error_key`` ("" where it has no
    error), ``shown`` ("always", or "measuring": none from the transient after a change),
    ``live_only`` and ``watchable`` (a lesson may watch it)."""
    return json.loads(_native.readout_table())


class Live:
    """The live simulation behind ``vibropiston view`` and the page, for a notebook: advanced in
    collisions per particle, its sliders' keys changed while it runs (the statistics restart
    after the scene's transient), its readouts those of the live front ends (``readout_table``).

    ``Live(scene).advance(200).readouts()["L_star"]``; ``set("mass_ratio", 150)``; ``preset("heavy")``.
    """

    def __init__(self, scene):
        if not isinstance(scene, Scene):
            raise TypeError("Live: scene must be a vibropiston.Scene, not %s" % type(scene).__name__)
        self._live = _native.Live(scene)

    def advance(self, tau):
        """Runs on by ``tau`` collisions per particle (the GIL released)."""
        if isinstance(tau, bool) or not isinstance(tau, (int, float, np.integer, np.floating)) or not 0 < tau <= 1e9:
            raise ValueError("advance: tau = %r is out of range: allowed a number in (0, 1e9]" % (tau,))
        self._live.advance(float(tau))
        return self

    def set(self, key, value):
        """A slider's key (alpha, alpha_p, mass_ratio, v_wall, gravity) to ``value``; ValueError otherwise."""
        self._live.set(str(key), float(value))
        return self

    def preset(self, name):
        """A fresh start of a preset (default, light, heavy, dense, equilibrium)."""
        self._live.preset(str(name))
        return self

    def readouts(self):
        """Every readout with its error (None where none can be estimated yet), the texts as
        screens write them (``["text"]``), the histogram of ell and the scene: the page's and
        ``--readouts-log``'s JSON as a dict."""
        return json.loads(self._live.readouts())

    @property
    def scene(self):
        return self._live.scene


def sweep(plan, profile="quick", out=None, threads=None):
    """Runs a sweep plan (``assets/plans/*.toml``) as ``vibropiston sweep PLAN --profile P --out DIR``.

    Points already finished in ``out`` are skipped, an interrupted one resumes. Returns a dict
    with ``points``, ``ran`` and ``skipped``.
    """
    if out is None:
        raise ValueError("sweep: out (the sweep's directory) is required")
    return dict(_native.sweep(str(plan), str(profile), str(out), 0 if threads is None else int(threads)))


def analyze(dirs):
    """The analysis of finished sweeps (``vibropiston analyze DIR...``) as a dict: analysis.json's
    contents (each figure's numbers by its id, with its plan, profile and warnings). The report,
    CSV files and plots are the command line's: ``vibropiston analyze DIR... --out OUT``."""
    if isinstance(dirs, (str, bytes)) or hasattr(dirs, "__fspath__"):
        dirs = [dirs]
    return json.loads(_native.analyze([str(d) for d in dirs]))
