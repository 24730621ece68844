"""Checkpoints: the complete state of a run in one file, written atomically, verified on load.

A checkpoint holds every array of the simulation (fluid, boundary, bodies,
cell grid, scratch buffers: the state is restored bit for bit, so a resumed
run continues exactly as if it had never stopped), the clock (t, steps, dt),
what the run has recorded so far (samples and snapshots) and the run's config
as JSON.  The file is an uncompressed ``.npz`` written through
:func:`sphstudy.output.atomic_output`; a SHA-256 over all arrays is stored inside and
checked on load, so a truncated or corrupted file is reported instead of silently resumed.
"""

from __future__ import annotations

import hashlib
import json
import os
import zipfile
from pathlib import Path

import numpy as np

from .output import atomic_output

FORMAT = 1
_BUNDLES = ("fluid", "boundary", "bodies", "grid", "scratch")


class CheckpointError(RuntimeError):
    """A checkpoint that cannot be used: unreadable, corrupted, or of another run."""


def _digest(arrays: dict[str, np.ndarray]) -> str:
    h = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        h.update(name.encode())
        h.update(str(a.dtype).encode() + str(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def simulation_arrays(sim) -> dict[str, np.ndarray]:
    """Every array of a :class:`~sphstudy.solver.Simulation`'s numba bundles, by dotted name."""
    out = {}
    for bundle in _BUNDLES:
        nt = getattr(sim, bundle)
        for field, value in zip(nt._fields, nt):
            if isinstance(value, np.ndarray):
                out[f"{bundle}.{field}"] = value
    return out


def save_checkpoint(path: str | os.PathLike, sim, *, config_json: str,
                    recorded: dict[str, np.ndarray], meta: dict) -> Path:
    """Write the state of ``sim`` and the run's ``recorded`` arrays to ``path`` atomically.

    ``meta`` holds the run loop's scalars (e.g. the index of the next sample);
    ``config_json`` identifies the run (a resume with another config is refused).
    """
    path = Path(path)
    arrays = {f"sim/{k}": v for k, v in simulation_arrays(sim).items()}
    arrays.update({f"rec/{k}": np.asarray(v) for k, v in recorded.items()})
    header = {"format": FORMAT, "config": config_json, "t": sim.t, "steps": sim.steps,
              "dt": sim.dt, "meta": meta, "sha256": _digest(arrays)}
    with atomic_output(path) as tmp, open(tmp, "wb") as fh:
        np.savez(fh, __header__=np.array(json.dumps(header)), **arrays)
    return path


def load_checkpoint(path: str | os.PathLike, *, config_json: str) -> tuple[dict, dict, dict]:
    """Read and verify a checkpoint; returns (header, simulation arrays, recorded arrays).

    Raises
    ------
    CheckpointError
        the file is truncated or corrupted (its SHA-256 does not match), has an
        unknown format, or belongs to a run with another config.
    """
    try:
        with np.load(path, allow_pickle=False) as data:
            header = json.loads(str(data["__header__"]))
            arrays = {k: data[k] for k in data.files if k != "__header__"}
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as exc:
        raise CheckpointError(f"checkpoint {path} is unreadable (truncated or corrupted: "
                              f"{exc}); remove it to start the run over") from None
    if header.get("format") != FORMAT:
        raise CheckpointError(f"checkpoint {path} has format {header.get('format')!r}, "
                              f"expected {FORMAT}")
    if _digest(arrays) != header.get("sha256"):
        raise CheckpointError(f"checkpoint {path} is corrupted (SHA-256 mismatch); remove it "
                              f"to start the run over")
    if header["config"] != config_json:
        raise CheckpointError(f"checkpoint {path} belongs to a run with another config; "
                              f"remove it or point the run elsewhere")
    sim = {k[4:]: v for k, v in arrays.items() if k.startswith("sim/")}
    rec = {k[4:]: v for k, v in arrays.items() if k.startswith("rec/")}
    return header, sim, rec


def restore_simulation(sim, header: dict, arrays: dict[str, np.ndarray]) -> None:
    """Copy checkpointed arrays into ``sim`` in place (shapes must match) and set its clock."""
    current = simulation_arrays(sim)
    if set(current) != set(arrays):
        raise CheckpointError("checkpoint arrays do not match this simulation's state")
    for name, target in current.items():
        src = arrays[name]
        if src.shape != target.shape or src.dtype != target.dtype:
            raise CheckpointError(f"checkpoint array {name} has shape {src.shape} "
                                  f"{src.dtype}, the simulation {target.shape} {target.dtype}")
        target[...] = src
    sim.t = float(header["t"])
    sim.steps = int(header["steps"])
    sim.dt = float(header["dt"])
