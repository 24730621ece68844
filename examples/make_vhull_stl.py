"""Write ``examples/vhull.stl``: a quarter of a 20° V-hull segment, the 3D body of
``examples/vhull3d.yaml``.

The hull is a prism: a V section (keel at the origin, half beam 0.15 m, chine 0.0546 m up,
deck 0.1 m up) 0.3 m long.  Only the quarter x ≥ 0, y ≥ 0 is meshed; its faces on x = 0 and
y = 0 lie on the scene's symmetry planes.  Run ``python examples/make_vhull_stl.py`` to
rebuild it (trimesh writes binary STL).
"""

from pathlib import Path

import numpy as np
import trimesh

HALF_BEAM, DEADRISE_DEG, DECK, HALF_LENGTH = 0.15, 20.0, 0.1, 0.15


def vhull_quarter() -> trimesh.Trimesh:
    chine = HALF_BEAM * np.tan(np.radians(DEADRISE_DEG))
    section = [(0.0, 0.0), (HALF_BEAM, chine), (HALF_BEAM, DECK), (0.0, DECK)]   # (x, z)
    vertices = [(x, y, z) for y in (0.0, HALF_LENGTH) for x, z in section]
    faces = [(0, 1, 2), (0, 2, 3),                 # section at y = 0
             (4, 6, 5), (4, 7, 6),                 # section at y = L/2
             (0, 4, 5), (0, 5, 1),                 # bottom face, keel to chine
             (1, 5, 6), (1, 6, 2),                 # side above the chine
             (2, 6, 7), (2, 7, 3),                 # deck
             (3, 7, 4), (3, 4, 0)]                 # on the symmetry plane x = 0
    mesh = trimesh.Trimesh(vertices=vertices, faces=faces, process=True)
    trimesh.repair.fix_normals(mesh)
    assert mesh.is_volume
    return mesh


if __name__ == "__main__":
    out = Path(__file__).with_name("vhull.stl")
    vhull_quarter().export(out)
    print(f"wrote {out}")
