"""Throughput benchmark: fluid particle-steps per second of the 2D dam break.

Scene: 1 m × 2 m water column in a 4 m × 4 m tank, Δx = 0.007 m (40 898 fluid
particles), h = 1.3 Δx (≈ 20 neighbours, as PySPH's stock dam break).  After a
warm-up and 0.02 s of flow the time loop runs batches of a fixed number of steps at 1
and 2 threads; the best batch is reported (the machine is shared, so the best is
the least disturbed) together with the median.  A size ladder (≈15k, 60k,
240k) checks that the cost per particle-step does not grow with N.  Cold
compile time and the start-up of a second CLI process (cache hit) are timed in
fresh processes.

The feature costs (a moving body, gauges, each correction, particle shifting, 3D
against 2D) are measured against the same bare scene, each after 0.02 s of flow (a column
at rest hides what a dissipation term costs), so that "skip what a scene does not need" is
a number.

A whole run as a user starts it (``sphstudy run`` in a fresh process) is timed for the 2D
scene and for a 3D dam break the size of PySPH's dam_break_3d example, set-up and sampling
included, beside the time loop alone; with ``--pysph PATH`` PySPH's dam_break_3d
example runs too, at the same size (its dam_break_2d does not run at this size).

Usage: python benchmarks/throughput.py [--quick] [--pysph PATH]
                                                  → benchmarks/results/throughput.json
       python benchmarks/throughput.py --features → benchmarks/results/features.json
       python benchmarks/throughput.py --whole-run [--pysph PATH]
                                 → the "whole_run" entry of benchmarks/results/throughput.json
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# the engine's throughput on a machine to itself: spinning OpenMP threads, as in the earlier
# records (the package waits passively unless told; docs/accuracy.md, "Two runs at once")
os.environ.setdefault("OMP_WAIT_POLICY", "ACTIVE")

import numba  # noqa: E402
import numpy as np  # noqa: E402
from scipy.spatial import cKDTree  # noqa: E402

from sphstudy.config import make_run_config  # noqa: E402
from sphstudy.scenes import build_scene  # noqa: E402
from sphstudy.solver import Simulation  # noqa: E402
from sphstudy.state import CORRECTION_NAMES  # noqa: E402

RESULTS = Path(__file__).parent / "results" / "throughput.json"
FEATURES = Path(__file__).parent / "results" / "features.json"
BASE = {"column_width": 1.0, "column_height": 2.0, "tank_length": 4.0, "tank_height": 4.0,
        "h_factor": 1.3, "progress": False}


def build(spacing: float) -> Simulation:
    cfg = make_run_config("dam_break", {**BASE, "spacing": spacing})
    return Simulation(build_scene(cfg.scene, cfg.params, cfg.solver),
                      cfg.solver)


def mean_neighbours(sim: Simulation) -> float:
    """Mean number of fluid and wall neighbours within 2h of a fluid particle (self excluded)."""
    tree = cKDTree(np.vstack([sim.fluid.pos, sim.boundary.pos]))
    counts = tree.query_ball_point(sim.fluid.pos, 2 * sim.h, return_length=True)
    return float(np.mean(counts - 1))


def time_batch(sim: Simulation, steps: int) -> float:
    """Seconds per step of one batch of ``steps`` steps."""
    t0 = time.perf_counter()
    sim.advance_to(1e9, max_steps=steps)
    return (time.perf_counter() - t0) / steps


def interleaved(runs: dict, steps: int, rounds: int) -> dict:
    """(best, median) s/step of each (sim, threads) in ``runs``, measured in alternation.

    The machine is shared: alternating the configurations round by round keeps a
    slow spell from falling on one of them only.
    """
    per = {key: [] for key in runs}
    for _ in range(rounds):
        for key, (sim, threads) in runs.items():
            numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
            per[key].append(time_batch(sim, steps))
    return {key: (min(v), float(np.median(v))) for key, v in per.items()}


def with_body_and_gauges(sim: Simulation, *, gauges: bool = True) -> Simulation:
    """The benchmark scene plus a 0.3 m box moving at 2 m/s into the column and (if
    ``gauges``) 10 gauges on its faces, each evaluated for 7 ratios Π."""
    import dataclasses

    from sphstudy.geometry import box_particles
    from sphstudy.scenes.base import BodySpec, GaugeSpec, Motion, frozen_array

    sc = sim.scene
    x0 = np.array([0.5, 1.6])
    local = box_particles((0.3, 0.3), sc.spacing)
    body = BodySpec(name="box", local=frozen_array(local), position=frozen_array(x0),
                    motion=Motion.constant_velocity(x0, (0.0, -2.0)))
    keep = ~np.all(np.abs(sc.fluid_pos - x0) < 0.15 + sc.spacing, axis=1)
    specs = tuple(GaugeSpec(name=f"G{i}", body=0, position=frozen_array(p)) for i, p in
                  enumerate(np.column_stack([np.linspace(-0.15, 0.15, 10), np.full(10, -0.15)])))
    scene = dataclasses.replace(sc, fluid_pos=frozen_array(sc.fluid_pos[keep]),
                                fluid_vel=frozen_array(sc.fluid_vel[keep]),
                                fluid_depth=frozen_array(sc.fluid_depth[keep]), bodies=(body,),
                                gauges=specs if gauges else (),
                                ratios=(1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 10.0))
    return Simulation(scene, sim.cfg)


def time_sampled(sim: Simulation, steps: int, rate: float) -> float:
    """Seconds per step over ``steps`` steps while sampling gauges and loads at ``rate`` Hz."""
    t0 = time.perf_counter()
    start = sim.steps
    while sim.steps - start < steps:
        sim.advance_to(sim.t + 1.0 / rate)
        sim.gauge_pressures(dry_sum=0.1)
        sim.contact_pressures()
    return (time.perf_counter() - t0) / (sim.steps - start)


def hydrostatic(dimension: int, spacing: float) -> Simulation:
    """A still 1 m tank (h = 1.3 Δx) for the 3D-against-2D cost per particle."""
    cfg = make_run_config("hydrostatic", {"dimension": dimension, "spacing": spacing,
                                          "h_factor": 1.3, "progress": False})
    return Simulation(build_scene(cfg.scene, cfg.params, cfg.solver),
                      cfg.solver)


#: simulated time (s) each dam-break variant flows before it is timed: the column at rest
#: is a lattice with v_ij·r_ij = 0 in every pair, where the branches of the pair loop are
#: all predicted and a dissipation term that acts on approaching pairs only costs nothing;
#: after 0.02 s (about 1 000 steps) the collapsing column's pairs approach and recede at
#: random (docs/accuracy.md, "The sign of v_ij·r_ij")
FLOW_TIME = 0.02


def feature_cost(base: Simulation, steps: int, rounds: int) -> dict:
    """Cost per fluid particle-step of each optional feature against the bare dam break
    (2 threads, interleaved rounds; the median over rounds of each round's ratio to the
    reference, with its quartiles, and the best batch's ns per particle-step): a moving
    body; the body plus 10 gauges × 7 Π sampled at 20 kHz with contact pressures; each
    correction; and a 3D against a 2D still tank of about the same particle count (also
    per pair interaction).  The dam
    break's variants are timed after :data:`FLOW_TIME` of flow."""
    import dataclasses
    spacing = base.scene.spacing
    # every variant starts fresh from the same initial state and is advanced alike, so
    # that particle order and flow state do not differ between them
    bare = Simulation(base.scene, base.cfg)
    sims = {"bare": bare, "body": with_body_and_gauges(bare, gauges=False),
            "body_gauges": with_body_and_gauges(bare)}
    corrections = [c for c in CORRECTION_NAMES if c != "none"]
    for corr in corrections:
        sims[corr] = Simulation(base.scene, dataclasses.replace(base.cfg, correction=corr))
    # particle shifting with the two schemes it combines with, against those schemes: at
    # its default period (shifting_every) and shifting after every step
    shifted = ("delta", "riemann")
    for corr in shifted:
        sims[f"{corr}+shifting"] = Simulation(base.scene, dataclasses.replace(
            base.cfg, correction=corr, shifting=2.0))
        sims[f"{corr}+shifting_every_step"] = Simulation(base.scene, dataclasses.replace(
            base.cfg, correction=corr, shifting=2.0, shifting_every=1))
    # the walls through the Riemann interface, against riemann
    sims["riemann+walls"] = Simulation(base.scene, dataclasses.replace(
        base.cfg, correction="riemann", riemann_walls=True))
    sims["hydrostatic_2d"] = hydrostatic(2, 0.005)
    sims["hydrostatic_3d"] = hydrostatic(3, 1.0 / 34)     # 34³ = 39 304 particles
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    for key, sim in sims.items():
        sim.advance_to(sim.t + (1e-4 if key.startswith("hydrostatic") else FLOW_TIME))
    per = {key: [] for key in sims}
    for _ in range(rounds):
        for key, sim in sims.items():
            per[key].append(time_sampled(sim, steps, 20000.0) if key == "body_gauges"
                            else time_batch(sim, steps))
    ns = {key: min(v) / sims[key].scene.n_fluid * 1e9 for key, v in per.items()}

    def paired(key: str, ref: str) -> tuple[float, list[float]]:
        # each round's batch against the reference's batch of the same round, seconds
        # apart: a slow spell of the shared host falls on both, where the best batches of
        # the two may come from different spells (docs/accuracy.md, "No division per pair")
        ratio = (np.array(per[key]) / np.array(per[ref])
                 * sims[ref].scene.n_fluid / sims[key].scene.n_fluid) - 1.0
        return float(np.median(ratio)), [float(q) for q in np.percentile(ratio, [25, 75])]

    extra = {key: paired(key, "bare") for key in ("body", "body_gauges", *corrections)}
    every = {corr: paired(f"{corr}+shifting", corr) for corr in shifted}
    every_step = {corr: paired(f"{corr}+shifting_every_step", corr) for corr in shifted}
    walls = paired("riemann+walls", "riemann")
    out = {"spacing": spacing, "gauges": 10, "ratios": 7, "sample_rate_hz": 20000.0,
           "rounds": rounds, "steps_per_batch": steps,
           "ns_per_particle_step": ns,
           "extra_cost_method": "median over rounds of the batch's time per fluid "
                                "particle-step over its reference's in the same round, minus "
                                "1; quartiles beside it",
           "extra_cost": {key: v[0] for key, v in extra.items()},
           "extra_cost_quartiles": {key: v[1] for key, v in extra.items()},
           "shifting_every": sims["delta+shifting"].cfg.shifting_every,
           "shifting_extra_cost": {corr: v[0] for corr, v in every.items()},
           "shifting_extra_cost_quartiles": {corr: v[1] for corr, v in every.items()},
           "shifting_every_step_extra_cost": {corr: v[0] for corr, v in every_step.items()},
           "shifting_every_step_extra_cost_quartiles": {corr: v[1]
                                                        for corr, v in every_step.items()},
           "riemann_walls_extra_cost": walls[0],
           "riemann_walls_extra_cost_quartiles": walls[1]}
    nb2, nb3 = mean_neighbours(sims["hydrostatic_2d"]), mean_neighbours(sims["hydrostatic_3d"])
    out["dimension"] = {"n_fluid_2d": sims["hydrostatic_2d"].scene.n_fluid,
                        "n_fluid_3d": sims["hydrostatic_3d"].scene.n_fluid,
                        "mean_neighbours_2d": nb2, "mean_neighbours_3d": nb3,
                        "cost_ratio_3d_2d_per_particle": ns["hydrostatic_3d"]
                        / ns["hydrostatic_2d"],
                        "ns_per_pair_2d": ns["hydrostatic_2d"] / nb2,
                        "ns_per_pair_3d": ns["hydrostatic_3d"] / nb3}
    # the same ratio per pair as the median of the rounds' paired ratios (the best batches
    # of the two tanks may fall in different spells of the shared host)
    pair, pair_q = paired("hydrostatic_3d", "hydrostatic_2d")
    out["dimension"]["pair_cost_ratio_3d_2d"] = (1.0 + pair) * nb2 / nb3
    out["dimension"]["pair_cost_ratio_3d_2d_quartiles"] = [(1.0 + q) * nb2 / nb3
                                                           for q in pair_q]
    return out


def state_bytes(sim: Simulation) -> int:
    arrays = [*sim.fluid, *sim.boundary, *sim.grid, *sim.scratch]
    return int(sum(a.nbytes for a in arrays if isinstance(a, np.ndarray)))


def fresh_process_times() -> dict[str, float]:
    """Cold compile (empty numba cache) and warm start of the CLI in new processes."""
    with tempfile.TemporaryDirectory() as tmp:
        env = {**os.environ, "NUMBA_CACHE_DIR": tmp}
        cmd = [sys.executable, "-m", "sphstudy.cli", "run", "dam_break", "--set",
               "spacing=0.025", "--set", "end_time=0.001", "--quiet", "--out",
               str(Path(tmp) / "x.nc")]
        out = {}
        for key in ("cold_start_s", "warm_start_s"):
            t0 = time.perf_counter()
            subprocess.run(cmd, env=env, check=True, capture_output=True)
            out[key] = time.perf_counter() - t0
    return out


#: the whole runs: the throughput scene in 2D, and the 3D dam break at the size of PySPH
#: 1.0b2's dam_break_3d example (dx = 0.02 m, h = 1.3 dx: a 1.228 × 0.98 × 0.54 m column,
#: 61 × 49 × 27 = 80 703 particles as there, in its 3.22 × 1 m tank; its obstacle left out)
WHOLE_RUNS = {
    "dam_break_2d": (["spacing=0.007"] + [f"{k}={v}" for k, v in BASE.items()
                                          if k != "progress"], 0.05),
    "dam_break_3d": (["dimension=3", "spacing=0.02", "h_factor=1.3", "column_width=1.228",
                      "tank_width=0.98", "column_height=0.54", "tank_length=3.22",
                      "tank_height=1.0", "alpha=0.25"], 0.02),
}


#: whole runs of each case, alternated: on this shared host one run's wall time scatters
#: by ±20 % from minute to minute, so the median is reported, with every run's time
WHOLE_RUN_REPEATS = 3


def whole_runs(pysph: str | None) -> dict:
    """``sphstudy run`` as a user starts it (fresh process, numba cache warm), to a short
    end time, :data:`WHOLE_RUN_REPEATS` times each, alternating the cases: fluid
    particle-steps per second of the median whole run (set-up, sampling and writing
    included) and of its time loop alone, and every run's wall time.  With ``pysph`` (the
    path of PySPH's ``pysph`` command) the cases of :data:`PYSPH_EXAMPLES` also run as
    PySPH's example of that name, OpenMP, same end time, output off: its particle-steps/s
    from its own "Run took" time."""
    import xarray as xr
    out = {}
    runs: dict[str, list] = {name: [] for name in WHOLE_RUNS}
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(WHOLE_RUN_REPEATS):
            for name, (sets, end) in WHOLE_RUNS.items():
                nc = Path(tmp) / f"{name}.nc"
                cmd = [sys.executable, "-m", "sphstudy.cli", "run", "dam_break", "--quiet",
                       "--out", str(nc), "--set", f"end_time={end}", "--set", "threads=2"]
                for kv in sets:
                    cmd += ["--set", kv]
                t0 = time.perf_counter()
                subprocess.run(cmd, check=True, capture_output=True)
                process_s = time.perf_counter() - t0
                with xr.open_dataset(nc) as ds:
                    runs[name].append({**dict(ds.attrs), "process_s": process_s})
        for name, (_, end) in WHOLE_RUNS.items():
            rs = sorted(runs[name], key=lambda a: float(a["wall_time_s"]))
            a = rs[len(rs) // 2]
            n, steps = int(a["n_fluid"]), int(a["steps"])
            out[name] = {"n_fluid": n, "n_wall": int(a["n_wall"]), "steps": steps,
                         "end_time_s": end, "runs": len(rs), "process_s": a["process_s"],
                         "wall_time_s": float(a["wall_time_s"]),
                         "loop_time_s": float(a["loop_time_s"]),
                         "wall_times_s": [float(r["wall_time_s"]) for r in rs],
                         "particle_steps_per_s": n * steps / float(a["wall_time_s"]),
                         "loop_particle_steps_per_s": n * steps / float(a["loop_time_s"])}
            print(f"whole run {name}: {n} fluid, {steps} steps, median of {len(rs)} "
                  f"{a['wall_time_s']:.1f} s ({a['loop_time_s']:.1f} s in the loop; all: "
                  + ", ".join(f"{float(r['wall_time_s']):.1f}" for r in rs) + " s): "
                  f"{out[name]['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s")
        if pysph:
            for name in PYSPH_EXAMPLES:
                ours, ref = out[name], pysph_dam_break(pysph, name, WHOLE_RUNS[name][1],
                                                      Path(tmp))
                out[f"pysph_{name}"] = ref
                dim = name[-2:]
                out[f"ratio_{dim}_particle_steps"] = (ours["particle_steps_per_s"]
                                                      / ref["particle_steps_per_s"])
                out[f"ratio_{dim}_time_to_end"] = ref["run_s"] / ours["wall_time_s"]
                print(f"PySPH {name} ({ref['command']}): {ref['n_fluid']} fluid, "
                      f"{ref['steps']} steps, {ref['run_s']:.1f} s; ours/PySPH: "
                      f"{out[f'ratio_{dim}_particle_steps']:.2f}x per particle-step, "
                      f"{out[f'ratio_{dim}_time_to_end']:.2f}x in time to the end")
    return out


#: PySPH 1.0b2's examples beside our whole runs, with their extra arguments.  Its
#: dam_break_2d is left out: at our Δx = 0.007 m (and at 0.01 m) that example's state is NaN
#: within 500 steps, with its adaptive or a fixed step of 0.125 h/c0 and the cell-indexing
#: search; with its default linked list the NaN positions end in a segmentation fault.  It
#: runs at its default 0.03 m (docs/accuracy.md, "Whole runs, and PySPH's 3D dam break").
PYSPH_EXAMPLES = {"dam_break_3d": []}


def pysph_dam_break(pysph: str, name: str, end: float, tmp: Path) -> dict:
    """PySPH's example ``name`` (:data:`PYSPH_EXAMPLES`) to ``end`` (s) on 2 OpenMP threads:
    its run time ("Run took", set-up and compilation excluded), steps (EPEC stage-1 calls)
    and particle counts."""
    import csv
    import re
    env = {**os.environ, "OMP_NUM_THREADS": "2"}
    cmd = [pysph, "run", name, "--openmp", *PYSPH_EXAMPLES[name], "--tf", str(end),
           "--disable-output", "-d", str(tmp / "pysph")]
    subprocess.run(cmd, env=env, check=True, capture_output=True)       # compiles
    run = subprocess.run(cmd, env=env, check=True, capture_output=True, text=True)
    run_s = float(re.search(r"Run took: ([0-9.]+)", run.stdout).group(1))
    n_fluid = int(re.search(r"fluid: (\d+)", run.stdout).group(1))
    with open(tmp / "pysph" / "profile_info.csv") as fh:
        steps = next(int(r["calls"]) for r in csv.DictReader(fh)
                     if r["function"] == "Integrator.stage1")
    return {"n_fluid": n_fluid, "steps": steps, "end_time_s": end, "run_s": run_s,
            "particle_steps_per_s": n_fluid * steps / run_s,
            "command": " ".join(cmd[1:-2])}


def print_features(fc: dict) -> None:
    """The feature costs, one line each."""
    q = fc["extra_cost_quartiles"]
    print("extra cost per fluid particle-step against the bare dam break (median of the "
          "rounds' ratios, quartiles): " + ", ".join(
              f"{k} {v * 100:+.1f} % ({q[k][0] * 100:+.1f} … {q[k][1] * 100:+.1f})"
              for k, v in fc["extra_cost"].items()))
    print(f"particle shifting (every {fc['shifting_every']} steps) on top of its scheme: "
          + ", ".join(f"{k} {v * 100:+.1f} %" for k, v in fc["shifting_extra_cost"].items())
          + "; after every step: " + ", ".join(
              f"{k} {v * 100:+.1f} %" for k, v in fc["shifting_every_step_extra_cost"].items()))
    print(f"riemann_walls on top of riemann: {fc['riemann_walls_extra_cost'] * 100:+.1f} %")
    dm = fc["dimension"]
    print(f"3D vs 2D still tank ({dm['n_fluid_3d']} / {dm['n_fluid_2d']} particles, "
          f"{dm['mean_neighbours_3d']:.0f} / {dm['mean_neighbours_2d']:.0f} neighbours): "
          f"{dm['cost_ratio_3d_2d_per_particle']:.2f}x per particle-step, "
          f"{dm['ns_per_pair_3d']:.2f} / {dm['ns_per_pair_2d']:.2f} ns per pair (best batches); "
          f"per pair {dm['pair_cost_ratio_3d_2d']:.2f}x (median of the rounds' ratios, quartiles "
          + " … ".join(f"{q:.2f}" for q in dm["pair_cost_ratio_3d_2d_quartiles"]) + ")")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer steps, no 240k rung")
    ap.add_argument("--features", action="store_true",
                    help="the feature costs alone, into benchmarks/results/features.json "
                         "(the full record stays as it was)")
    ap.add_argument("--whole-run", action="store_true",
                    help="the whole runs alone, into the 'whole_run' entry of "
                         "benchmarks/results/throughput.json")
    ap.add_argument("--pysph", metavar="PATH",
                    help="PySPH's pysph command: also run its dam_break_3d beside ours")
    args = ap.parse_args()
    # batches of a multiple of 2, 3 and 4 steps, so that each holds the same number of
    # shifting steps at any period shifting_every ≤ 4
    steps, batches = (12, 3) if args.quick else (36, 15)
    result: dict = {"machine": {"cpu": platform.processor() or platform.machine(),
                                "cores": os.cpu_count(), "numba": numba.__version__,
                                "python": platform.python_version(),
                                "omp_wait_policy": os.environ["OMP_WAIT_POLICY"]},
                    "scene": "dam_break 1 m x 2 m column, 4 m x 4 m tank, h = 1.3 dx"}
    if args.features:
        sim = build(0.007)
        sim.advance_to(1e9, max_steps=20)                   # warm-up
        result["features"] = feature_cost(sim, steps, batches)
        print_features(result["features"])
        result["date"] = time.strftime("%Y-%m-%d")
        FEATURES.write_text(json.dumps(result, indent=2) + "\n")
        print(f"wrote {FEATURES}")
        return
    if args.whole_run:
        record = json.loads(RESULTS.read_text()) if RESULTS.exists() else result
        record["whole_run"] = whole_runs(args.pysph)
        record["whole_run"]["date"] = time.strftime("%Y-%m-%d")
        RESULTS.write_text(json.dumps(record, indent=2) + "\n")
        print(f"wrote {RESULTS}")
        return
    result.update(fresh_process_times())
    print(f"cold start (compile) {result['cold_start_s']:.1f} s, "
          f"warm start (cache hit) {result['warm_start_s']:.1f} s")
    # the whole runs (fresh processes) before this process runs any parallel loop: its
    # OpenMP threads spin while idle (OMP_WAIT_POLICY=active) and would take the cores from
    # the runs it starts (docs/accuracy.md, "No division per pair")
    whole = whole_runs(args.pysph)

    sim = build(0.007)
    sim.advance_to(FLOW_TIME)               # warm-up, and the column flowing (FLOW_TIME)
    nb = mean_neighbours(sim)
    n = sim.scene.n_fluid
    threads = {}
    timing = interleaved({1: (sim, 1), 2: (sim, 2)}, steps, batches)
    for t in (1, 2):
        best, med = timing[t]
        threads[str(t)] = {"particle_steps_per_s": n / best, "median_particle_steps_per_s": n / med,
                           "pair_interactions_per_s": n * nb / best, "ms_per_step": best * 1e3}
        print(f"{t} thread(s): {n / best / 1e6:.2f} M fluid particle-steps/s (median "
              f"{n / med / 1e6:.2f}), {n * nb / best / 1e6:.0f} M pair interactions/s")
    result.update({"n_fluid": n, "n_wall": sim.scene.n_wall, "mean_neighbours": nb,
                   "state_bytes_per_fluid_particle": state_bytes(sim) / n, "threads": threads,
                   "scaling_1_to_2": threads["2"]["particle_steps_per_s"]
                   / threads["1"]["particle_steps_per_s"]})
    print(f"N = {n} fluid + {sim.scene.n_wall} wall, {nb:.1f} neighbours, "
          f"{result['state_bytes_per_fluid_particle']:.0f} B state per fluid particle, "
          f"scaling 1→2 threads {result['scaling_1_to_2']:.2f}x")

    result["features"] = feature_cost(sim, steps, batches)
    print_features(result["features"])

    rungs = {dx: build(dx) for dx in ([0.0116, 0.0058] if args.quick
                                      else [0.0116, 0.0058, 0.0029])}
    for s in rungs.values():
        s.advance_to(FLOW_TIME)
    timing = interleaved({dx: (s, 2) for dx, s in rungs.items()}, max(5, steps // 2), batches)
    ladder = []
    for dx, s in rungs.items():
        best = timing[dx][0]
        ladder.append({"spacing": dx, "n_fluid": s.scene.n_fluid,
                       "ns_per_particle_step": best / s.scene.n_fluid * 1e9})
        print(f"ladder dx={dx}: N={s.scene.n_fluid}, "
              f"{best / s.scene.n_fluid * 1e9:.0f} ns per particle-step (2 threads)")
    per = np.array([r["ns_per_particle_step"] for r in ladder])
    result["ladder"] = ladder
    result["ladder_spread"] = float(per.max() / per.min() - 1)
    print(f"ladder spread (max/min - 1): {result['ladder_spread'] * 100:.0f} %")
    result["whole_run"] = whole
    result["date"] = time.strftime("%Y-%m-%d")
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
