"""Command line: ``sphstudy run SCENE --set key=value … --out FILE.nc`` and ``sphstudy scenes``;
SCENE is a registered name or a YAML scene file (``path/to/scene.yaml``)."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from ._version import __version__
from .config import SolverConfig
from .fields import ConfigError, describe
from .scenes import SCENES, get_scene, import_scene_module, resolve_scene


def _parse_sets(items: list[str]) -> dict[str, str]:
    out: dict[str, str] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ConfigError(f"--set {item!r}: expected key=value")
        out[key.strip()] = value
    return out


def _import(args) -> None:
    for name in args.imports:
        import_scene_module(name)


def _cmd_run(args) -> int:
    from .config import make_run_config
    from .output import partial_path, write_netcdf, write_vtk
    from .run import run

    _import(args)
    if not args.out.endswith(".nc"):
        raise ConfigError(f"field 'out' = {args.out!r}: must be a path ending in .nc")
    if args.vtk_frames < 1:
        raise ConfigError(f"field 'vtk_frames' = {args.vtk_frames}: must be >= 1")
    overrides = _parse_sets(args.set)
    if args.quiet:
        overrides["progress"] = "false"
    config = make_run_config(args.scene, overrides)
    if args.resume and not args.checkpoint:
        raise ConfigError("field 'resume': needs --checkpoint FILE to resume from")
    from tqdm.contrib.logging import logging_redirect_tqdm

    with logging_redirect_tqdm():      # log lines above the progress bar, not through it
        ds = run(config, checkpoint=args.checkpoint, resume=args.resume,
                 checkpoint_wall=args.checkpoint_every,
                 checkpoint_sim=args.checkpoint_sim,
                 frames=args.vtk_frames if args.vtk else None,
                 partial=partial_path(args.out))
    write_netcdf(ds, args.out)
    partial_path(args.out).unlink(missing_ok=True)
    if args.vtk:
        write_vtk(ds, args.vtk)
    if args.checkpoint:
        Path(args.checkpoint).unlink(missing_ok=True)     # the run is complete
    print(f"wrote {args.out}: {ds.attrs['n_fluid']} fluid particles, {ds.attrs['steps']} steps, "
          f"{ds.attrs['wall_time_s']:.1f} s wall, {ds.attrs['loop_time_s']:.1f} s of it in the "
          f"time loop")
    return 0


def _cmd_scenes(args) -> int:
    _import(args)
    if args.describe is None:
        for name, scene in sorted(SCENES.items()):
            print(f"{name:14s} {scene.summary}")
        return 0
    scene = get_scene(resolve_scene(args.describe))
    print(f"scene {scene.name}: {scene.summary}")
    print(f"parameters (set with --set key=value; resolution: {scene.RESOLUTION})")
    for name, default, unit, allowed, doc in describe(scene.Params):
        print(f"  {name:18s} default {default!s:10s} {allowed:24s} {doc}")
    if scene.SOLVER_DEFAULTS:
        print("recommended solver settings of this scene (used unless set): "
              + ", ".join(f"{k}={v}" for k, v in scene.SOLVER_DEFAULTS.items()))
        if scene.DEFAULTS_WHY:
            print(f"  why: {scene.DEFAULTS_WHY}")
    print("solver settings (all scenes)")
    for name, default, unit, allowed, doc in describe(SolverConfig):
        print(f"  {name:18s} default {default!s:10s} {allowed:24s} {doc}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="sphstudy", description=__doc__)
    parser.add_argument("--version", action="version", version=f"sphstudy {__version__}")
    parser.add_argument("--log-level", default="info", type=str.lower,
                        choices=("debug", "info", "warning", "error"),
                        help="messages shown on stderr (default info: a run's start, "
                        "progress lines and end)")
    parser.add_argument("-v", "--verbose", action="store_true", help="same as --log-level debug")
    sub = parser.add_subparsers(dest="command", required=True)
    p_run = sub.add_parser("run", help="run one scene and write a netCDF file")
    p_run.add_argument("scene", help="a scene name (sphstudy scenes) or a YAML scene file")
    p_run.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                       help="scene parameter or solver setting (repeatable)")
    p_run.add_argument("--out", required=True, help="output netCDF file (.nc)")
    p_run.add_argument("--vtk", help="folder for VTK (.vtu) particle snapshots and their "
                       "ParaView series (.pvd)")
    p_run.add_argument("--vtk-frames", type=int, default=20, metavar="N",
                       help="snapshots evenly spaced over the run for --vtk unless "
                       "snapshot_interval is set (default 20)")
    p_run.add_argument("--quiet", action="store_true", help="no progress bar")
    p_run.add_argument("--checkpoint", metavar="FILE.npz",
                       help="write checkpoints of the complete run state to this file")
    p_run.add_argument("--checkpoint-every", type=float, default=600.0, metavar="SECONDS",
                       help="wall-clock seconds between checkpoints (default 600)")
    p_run.add_argument("--checkpoint-sim", type=float, default=None, metavar="SECONDS",
                       help="also checkpoint after this much simulated time")
    p_run.add_argument("--resume", action="store_true",
                       help="continue from --checkpoint if it exists (bitwise, same threads)")
    p_run.set_defaults(func=_cmd_run)
    p_run.add_argument("--import", dest="imports", action="append", default=[],
                       metavar="MODULE", help="import a module or .py file that registers "
                       "scenes (sphstudy.scenes.register) first (repeatable)")
    p_sc = sub.add_parser("scenes", help="list scenes or describe one")
    p_sc.add_argument("--describe", metavar="NAME", help="a scene name or a YAML scene file")
    p_sc.add_argument("--import", dest="imports", action="append", default=[], metavar="MODULE",
                      help="import a module or .py file that registers scenes first")
    p_sc.set_defaults(func=_cmd_scenes)
    return parser


def configure_logging(level: str, stream=None) -> None:
    """Send sphstudy's log records at ``level`` and above to ``stream`` (default stderr)."""
    logger = logging.getLogger("sphstudy")
    logger.setLevel(level.upper())
    handler = logging.StreamHandler(stream if stream is not None else sys.stderr)
    handler.setFormatter(logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s",
                                           "%Y-%m-%d %H:%M:%S"))
    logger.handlers[:] = [handler]
    logger.propagate = False


def main(argv: list[str] | None = None) -> int:
    """Entry point; exit status 0 ok, 2 bad input, 3 diverged run (no output written),
    4 unusable checkpoint (truncated, corrupted or of another run; nothing written)."""
    from .checkpoint import CheckpointError
    from .diagnostics import SimulationDiverged

    args = build_parser().parse_args(argv)
    configure_logging("debug" if args.verbose else args.log_level)
    try:
        return args.func(args)
    except ConfigError as exc:
        print(f"sphstudy: error: {exc}", file=sys.stderr)
        return 2
    except SimulationDiverged as exc:
        print(f"sphstudy: {exc}", file=sys.stderr)
        return 3
    except CheckpointError as exc:
        print(f"sphstudy: error: {exc}", file=sys.stderr)
        return 4


if __name__ == "__main__":
    sys.exit(main())
