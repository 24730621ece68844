"""Adapter: compile numba's cache for one (scene, correction) before its runs (rule warm_up).

The pairs share most kernels, so their warm-ups take a lock on the study's log folder:
one compiles, the next loads the cache.  Without fcntl (Windows) they run unlocked;
numba writes its cache files atomically, so that only costs a second compilation.
"""
import contextlib
from pathlib import Path

from sphstudy.study import warm_up

try:
    import fcntl
except ImportError:  # pragma: no cover - not POSIX
    fcntl = None

out = Path(snakemake.output[0])
lock_path = out.parent.parent / "compile.lock"
with open(lock_path, "a") as lock, open(snakemake.log[0], "w") as log, \
        contextlib.redirect_stderr(log):
    if fcntl is not None:
        fcntl.flock(lock, fcntl.LOCK_EX)
    done = warm_up(dict(snakemake.config), threads=snakemake.threads,
                   scenes=[snakemake.wildcards.scene],
                   corrections=[snakemake.wildcards.correction])
with open(out, "w") as fh:
    fh.write("\n".join(done) + "\n")
