"""What each pressure correction does: noise, conservation and cost.

Noise: the 2D dam break (a = 0.25 m, 40 particles over a) run to T = t √(2g/a) = 2.55;
metric = spatial RMS of p_i − ⟨p⟩_i in the bulk (p > 2 % of ρ g H, ⟨p⟩_i the Shepard
kernel average around i) over ρ g H.  Conservation: total mass, total volume Σ m/ρ.
Cost: fluid particle-steps per second on the 41k throughput scene (2 threads, best of
interleaved batches) against "none".

Usage: python benchmarks/corrections.py  → benchmarks/results/corrections.json
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numba
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from tests.physics.helpers import kernel_average, simulation  # noqa: E402

from sphstudy.state import CORRECTION_NAMES as CORRECTIONS  # noqa: E402
from sphstudy.theory import MARTIN_MOYCE_FRONT, dam_break_time  # noqa: E402
RESULTS = Path(__file__).parent / "results" / "corrections.json"
A, G = 0.25, 9.81


def noise_run(corr: str) -> dict:
    sim = simulation("dam_break", column_width=A, column_height=2 * A, tank_length=5 * A,
                     tank_height=3 * A, spacing=A / 40, correction=corr)
    f = sim.fluid
    m0, v0 = f.mass.sum(), (f.mass / f.rho).sum()
    sim.advance_to(dam_break_time(2.547, a=A))
    scale = 1000.0 * G * 2 * A
    bulk = f.p > 0.02 * scale
    noise = np.sqrt(np.mean((f.p - kernel_average(sim, f.pos, f.p))[bulk] ** 2)) / scale
    front = f.pos[:, 0].max() / A
    return {"noise_over_rho_g_H": float(noise), "mass_drift": float(f.mass.sum() / m0 - 1),
            "volume_drift": float((f.mass / f.rho).sum() / v0 - 1),
            "front_error_T2.55": float(front / np.interp(2.547, *MARTIN_MOYCE_FRONT.T) - 1)}


def cost(rounds: int = 7, steps: int = 30) -> dict:
    base = {"column_width": 1.0, "column_height": 2.0, "tank_length": 4.0,
            "tank_height": 4.0, "spacing": 0.007, "h_factor": 1.3}
    sims = {c: simulation("dam_break", **base, correction=c) for c in CORRECTIONS}
    numba.set_num_threads(min(2, numba.config.NUMBA_NUM_THREADS))
    per = {c: [] for c in CORRECTIONS}
    for s in sims.values():
        s.advance_to(1e9, max_steps=20)
    for _ in range(rounds):
        for c, s in sims.items():
            t0 = time.perf_counter()
            s.advance_to(1e9, max_steps=steps)
            per[c].append((time.perf_counter() - t0) / steps)
    n = sims["none"].scene.n_fluid
    return {c: {"particle_steps_per_s": n / min(v),
                "extra_cost": min(v) / min(per["none"]) - 1} for c, v in per.items()}


def main() -> None:
    result = {c: noise_run(c) for c in CORRECTIONS}
    for c, r in cost().items():
        result[c].update(r)
    print(f"{'correction':10s} {'noise':>8s} {'reduction':>9s} {'volume':>9s} {'front':>7s} "
          f"{'M p-steps/s':>11s} {'cost':>7s}")
    for c in CORRECTIONS:
        r = result[c]
        print(f"{c:10s} {r['noise_over_rho_g_H']:8.4f} "
              f"{result['none']['noise_over_rho_g_H'] / r['noise_over_rho_g_H']:8.1f}x "
              f"{r['volume_drift'] * 100:8.3f}% {r['front_error_T2.55'] * 100:6.1f}% "
              f"{r['particle_steps_per_s'] / 1e6:11.2f} {r['extra_cost'] * 100:6.1f}%")
    result["date"] = time.strftime("%Y-%m-%d")
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
