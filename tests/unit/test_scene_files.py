"""Scene files: the YAML a user brings (a tank, a polygon or mesh body, gauges, panels) is
checked key by key, builds what it says, and runs through sphstudy.run, the CLI and a study.

Bad files must exit 2 with one line naming the key and write nothing; the geometry
invariants are checked on the particles the builders make."""

import copy
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import sphstudy
from sphstudy import cli
from sphstudy.config import make_run_config
from sphstudy.fields import ConfigError
from sphstudy.geometry import (mesh_body_particles, mesh_problem, polygon_body_layers,
                               polygon_contains, polygon_distance, polygon_is_simple)
from sphstudy.scenes import SCENES, build_scene, get_scene, load_scene_file
from sphstudy.solver import Simulation

EXAMPLES = Path(__file__).parents[2] / "examples"

#: a small valid 2D scene: an L-shaped (non-convex) body held fixed in still water.  Its
#: faces lie on cell boundaries of the water lattice (multiples of Δx from water.lo), where
#: the water starts 1 Δx from the body's first layer as at a wall (docs/scene_files.md)
GOOD = {
    "name": "l_tank",
    "dimension": 2,
    "spacing": 0.02,
    "water": {"lo": [0.0, -0.6], "hi": [1.0, 0.0]},
    "tank": {"walls": ["bottom", "left", "right"]},
    "body": {"shape": {"polygon": [[0.0, 0.0], [0.3, 0.0], [0.3, 0.1], [0.1, 0.1],
                                   [0.1, 0.3], [0.0, 0.3]]},
             "position": [0.34, -0.46]},
    "gauges": [{"name": "ABOVE", "position": [0.5, -0.08]},
               {"name": "ON", "position": [0.54, -0.46], "on_body": True}],
    "panels": [{"name": "ON", "center": [0.54, -0.46], "length": 0.1}],
    "u_max": 3.43,             # √(2 g H): c0 as the still-tank scenes set it
    "end_time": 2.5,           # 10 √(H/g), as the still-tank scenes run
    "sample_rate": 20.0,
}


def write(tmp_path, data, name="scene.yaml") -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def vhull_quarter():
    sys.path.insert(0, str(EXAMPLES))
    try:
        from make_vhull_stl import vhull_quarter as make
    finally:
        sys.path.pop(0)
    return make()


# ---------------------------------------------------------------- bad files: exit 2, one line

def _mesh_scene(tmp_path, mesh_name):
    return {"dimension": 3, "spacing": 0.02, "water": {"lo": [0, 0, -0.3], "hi": [0.5, 0.5, 0]},
            "tank": {"walls": ["bottom", "right", "back"], "symmetry": ["x", "y"]},
            "body": {"shape": {"mesh": mesh_name}}, "u_max": 5.0, "end_time": 0.01}


def _open_mesh(tmp_path):
    m = vhull_quarter()
    m.update_faces(np.arange(len(m.faces)) != 3)           # a hole in one end
    m.export(tmp_path / "open.stl")
    return _mesh_scene(tmp_path, "open.stl")


def _crossing_mesh(tmp_path):
    import trimesh
    a = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    b = a.copy()
    b.apply_translation([0.05, 0.03, 0.02])
    trimesh.util.concatenate([a, b]).export(tmp_path / "crossing.stl")
    scene = _mesh_scene(tmp_path, "crossing.stl")
    scene["body"]["position"] = [0.2, 0.2, 0.0]
    return scene


def _edit(path, value):
    def change(tmp_path):
        d = copy.deepcopy(GOOD)
        *head, last = path
        node = d
        for k in head:
            node = node[k]
        if value is KeyError:
            del node[last]
        else:
            node[last] = value
        return d
    return change


BAD = {
    "missing key": (_edit(["u_max"], KeyError), "'u_max'"),
    "unknown key": (_edit(["spacng"], 0.02), "'spacng'"),
    "unknown nested key": (_edit(["body", "motion"], {"velocty": [0, -1]}),
                           "'body.motion.velocty'"),
    "wrong vector length": (_edit(["water", "lo"], [0.0, -0.6, 0.0]), "'water.lo'"),
    "bad dimension": (_edit(["dimension"], 4), "'dimension'"),
    "spacing out of range": (_edit(["spacing"], -0.01), "'spacing'"),
    "self-crossing polygon": (_edit(["body", "shape", "polygon"],
                                    [[0, 0], [0.2, 0.2], [0.2, 0], [0, 0.2]]),
                              "'body.shape.polygon'"),
    "body through a wall": (_edit(["body", "position"], [0.8, -0.45]), "'body.position'"),
    "body sinking into the bottom": (_edit(["body", "motion"], {"velocity": [0, -1.0]}),
                                     "'body.position'"),
    "gauge outside the domain": (_edit(["gauges", 0, "position"], [2.0, -0.1]),
                                 "'gauges[0].position'"),
    "on-body gauge off the body": (_edit(["gauges", 1, "position"], [0.55, -0.3]),
                                   "'gauges[1].position'"),
    "open tank face": (_edit(["tank", "walls"], ["bottom", "left"]), "'tank.walls'"),
    "unknown solver setting": (_edit(["solver"], {"corection": "delta"}), "'solver.corection'"),
    "polygon in 3D": (_edit(["dimension"], 3), "'water.lo'"),
    "panel off the body": (_edit(["panels", 0, "center"], [0.9, -0.1]), "'panels[0].center'"),
    "open mesh": (_open_mesh, "'body.shape.mesh'"),
    "self-intersecting mesh": (_crossing_mesh, "'body.shape.mesh'"),
    "missing mesh file": (lambda tmp_path: _mesh_scene(tmp_path, "nowhere.stl"),
                          "'body.shape.mesh'"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_scene_file_exits_2_with_one_line_naming_the_key(case, tmp_path, capsys):
    make, key = BAD[case]
    path = write(tmp_path, make(tmp_path))
    out = tmp_path / "out.nc"
    code = cli.main(["run", str(path), "--quiet", "--out", str(out)])
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and key in err, err
    assert not out.exists()


def test_a_file_that_is_not_yaml_names_its_line(tmp_path, capsys):
    path = tmp_path / "broken.yaml"
    path.write_text("dimension: 2\nwater: {lo: [0, 0\n")
    assert cli.main(["run", str(path), "--out", str(tmp_path / "o.nc")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "line" in err and "YAML" in err


def test_a_motion_table_is_checked(tmp_path):
    d = copy.deepcopy(GOOD)
    (tmp_path / "m.csv").write_text("t,x\n0,0.35\n1,0.35\n")
    d["body"]["motion"] = {"table": "m.csv"}
    with pytest.raises(ConfigError, match=r"'body\.motion\.table'.*missing z"):
        load_scene_file(write(tmp_path, d))


def test_a_file_cannot_shadow_a_built_in_scene(tmp_path):
    d = copy.deepcopy(GOOD)
    d["name"] = "wedge2d"
    with pytest.raises(ConfigError, match="'name'"):
        load_scene_file(write(tmp_path, d))
    assert get_scene("wedge2d").name == "wedge2d" and type(get_scene("wedge2d")).__name__ == "Wedge"


# ---------------------------------------------------------------- geometry invariants

def test_polygon_layers_keep_their_depth_where_the_body_thins():
    # the built-in wedge's half section at 6 mm: the top is 4 Δx above the chine, so near the
    # chine the third layer (2.5 Δx deep) fits under neither face; no particle may lie
    # closer to a face than its layer's depth (a miter offset of the whole polygon puts 8
    # particles of that layer within 2 Δx of the top)
    beta = math.radians(10.0)
    c = 0.6 * math.cos(beta)
    dx = 0.006
    top = c * math.tan(beta) + 4 * dx
    verts = np.array([[0, 0], [c, c * math.tan(beta)], [c, top], [0, top]])
    pts = polygon_body_layers(verts, dx, 3)
    depth = polygon_distance(pts, verts) / dx
    np.testing.assert_allclose(depth, np.round(depth - 0.5) + 0.5, atol=1e-6)
    # the third layer ends where the moved bottom face z = x tan β + 2.5 Δx / cos β meets
    # the moved top z = top − 2.5 Δx
    third = pts[np.isclose(depth, 2.5)]
    x_end = (top - 2.5 * dx - 2.5 * dx / math.cos(beta)) / math.tan(beta)
    assert third[:, 0].max() < x_end + 1e-9 and third[:, 0].max() > x_end - dx


@pytest.mark.parametrize("layers", [1, 3])
def test_polygon_layers_of_a_non_convex_body_sit_at_their_depths_without_gaps(layers):
    L = np.array(GOOD["body"]["shape"]["polygon"], float)
    dx = 0.01
    pts = polygon_body_layers(L, dx, layers)
    assert polygon_contains(pts, L).all()
    depth = polygon_distance(pts, L) / dx
    # every particle lies on its layer, (k + ½) Δx deep (reflex-corner arcs included)
    np.testing.assert_allclose(depth, np.round(depth - 0.5) + 0.5, atol=1e-6)
    assert depth.max() < layers
    # particles never crowd (≥ 0.5 Δx apart: the shortest chord at a corner) and leave no gap:
    # every point of the shell within the layers lies within Δx of one of them
    from scipy.spatial import cKDTree
    tree = cKDTree(pts)
    assert tree.query(pts, k=2)[0][:, 1].min() > 0.5 * dx
    rng = np.random.default_rng(1)
    probe = rng.uniform(L.min(0), L.max(0), (20000, 2))
    d = polygon_distance(probe, L)
    shell = probe[polygon_contains(probe, L) & (d > 0.4 * dx) & (d < (layers - 0.4) * dx)]
    assert len(shell) > 100 and tree.query(shell)[0].max() < dx


def test_polygon_simplicity():
    assert polygon_is_simple(GOOD["body"]["shape"]["polygon"])
    assert not polygon_is_simple([[0, 0], [1, 1], [1, 0], [0, 1]])        # bow tie
    assert not polygon_is_simple([[0, 0], [1, 0], [1, 1], [1, 0], [0, 1]])  # spike back
    assert not polygon_is_simple([[0, 0], [1, 0]])


def test_a_box_mesh_fills_as_the_box_builder_and_a_sphere_to_its_shell_volume():
    import trimesh
    from sphstudy.geometry import box_particles
    box = trimesh.creation.box(extents=(0.2, 0.1, 0.06))
    dx = 0.01
    p = mesh_body_particles(box.vertices, box.faces, dx, 2)
    full = box_particles((0.2, 0.1, 0.06), dx)
    inner = np.all(np.abs(full) < np.array([0.1, 0.05, 0.03]) - 2 * dx, axis=1)
    np.testing.assert_allclose(np.sort(p, axis=0), np.sort(full[~inner], axis=0), atol=1e-12)
    # a sphere: every lattice point less than `layers` Δx deep is a particle (the kernel
    # support is covered), none lies outside, and the distance transform's depth, measured to
    # the nearest outside lattice point, adds at most half a spacing of depth (≤ 20 % more
    # particles than the exact 3 Δx shell; measured 7 %)
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.1)
    dx = 0.005
    p = mesh_body_particles(sphere.vertices, sphere.faces, dx, 3)
    r = np.linalg.norm(p, axis=1)
    r_in = np.linalg.norm(sphere.vertices[sphere.faces].mean(axis=1), axis=1).min()
    assert r.max() < 0.1
    lat = box_particles((0.2, 0.2, 0.2), dx)
    rl = np.linalg.norm(lat, axis=1)
    exact = lat[(rl < r_in) & (rl > 0.1 - 3 * dx)]
    from scipy.spatial import cKDTree
    assert cKDTree(p).query(exact)[0].max() < 1e-9
    assert len(exact) <= len(p) < 1.2 * len(exact)
    assert r.min() > 0.1 - 3.5 * dx


def test_mesh_checks():
    m = vhull_quarter()
    assert mesh_problem(m.vertices, m.faces) is None
    assert "open" in mesh_problem(m.vertices, m.faces[1:])


# ---------------------------------------------------------------- what a file builds

def test_the_wedge_file_builds_the_built_in_wedge():
    # same lattice of water, same face particles, gauges and panels; only the dry top differs
    file_cfg = make_run_config(str(EXAMPLES / "wedge10.yaml"), {"spacing": 0.006})
    ref_cfg = make_run_config("wedge2d", {"spacing": 0.006})
    f = build_scene(file_cfg.scene, file_cfg.params, file_cfg.solver)
    b = build_scene(ref_cfg.scene, ref_cfg.params, ref_cfg.solver)
    np.testing.assert_allclose(f.fluid_pos, b.fluid_pos, atol=1e-6)
    assert f.u_max == pytest.approx(b.u_max, rel=1e-4)
    assert f.end_time == pytest.approx(b.end_time, rel=1e-4)
    assert file_cfg.solver == ref_cfg.solver
    face = lambda p: p[p[:, 1] < p[:, 0] * math.tan(math.radians(10)) + 0.02]   # noqa: E731
    fb, bb = face(f.bodies[0].local), face(b.bodies[0].local)
    # off the keel's vertical edge (its layers follow the body's height) and the chine
    fb, bb = (q[(q[:, 0] > 0.025) & (q[:, 0] < 0.5)] for q in (fb, bb))
    assert fb.shape == bb.shape
    np.testing.assert_allclose(np.sort(fb, axis=0), np.sort(bb, axis=0), atol=1e-5)
    for gf, gb in zip(f.gauges, b.gauges):
        np.testing.assert_allclose(gf.position, gb.position, atol=1e-6)
    for sf, sb in zip(f.segments, b.segments):
        np.testing.assert_allclose(f.bodies[0].local[sf.members][:, 0].mean(),
                                   b.bodies[0].local[sb.members][:, 0].mean(), atol=1e-5)
        assert len(sf.members) == len(sb.members) and sf.area == pytest.approx(sb.area,
                                                                                 rel=1e-9)
        # the weights are the covered shares of the particles' tiles: face particles
        # 1e-5 m apart move them by about 1e-5 / Δx (measured 1.2e-4 at most)
        np.testing.assert_allclose(sf.weights, sb.weights, atol=1e-3)
        np.testing.assert_allclose(sf.normal, sb.normal, atol=1e-6)


@pytest.mark.parametrize("spacing", ["0.01", "0.009", "0.007", "0.006", "0.004"])
def test_a_mesh_panel_keeps_its_area_and_reads_a_uniform_pressure(spacing):
    # the V-hull's 30 mm panel on its 20° bottom face, on the y = 0 symmetry plane (half
    # of it lies on the quarter model).  Its particles count with the share of their
    # lattice column's tile of the face (Δx²/|n_z|) under the footprint; those shares
    # add up to half the nominal 900 mm² within 1 %: the shares are counted on a 48 × 48
    # grid of the column, which moves each edge by at most Δx/96, 0.35 % of the 30 mm
    # edge at 10 mm, on three edges (the plane's edge is exact).  A pressure p that puts
    # p × tile on each column, shared by its particles, reads p; whole particles under
    # the footprint over the nominal area read 0.93–1.26 p from 10 to 4 mm
    cfg = make_run_config(str(EXAMPLES / "vhull3d.yaml"), {"spacing": spacing})
    sc = build_scene(cfg.scene, cfg.params, cfg.solver)
    (seg,) = sc.segments
    assert seg.area == pytest.approx(0.5 * 0.03 ** 2, rel=0.01)
    w = np.asarray(seg.weights)
    assert w.shape == seg.members.shape and np.all((w > 0.0) & (w <= 1.0))
    sim = Simulation(sc, cfg.solver)
    local = np.asarray(sc.bodies[0].local)
    dx = sc.spacing
    n = np.asarray(seg.normal)
    assert np.argmax(np.abs(n)) == 2                 # the columns run along z
    tile = dx ** 2 / abs(n[2])
    cols = np.round(local[seg.members, :2] / dx, 6)
    _, inverse, counts = np.unique(cols, axis=0, return_inverse=True, return_counts=True)
    p = 2.0e5
    normal = sim.to_world(0, n, vector=True)[0]
    force = -(p * tile / counts[inverse.ravel()])[:, None] * normal
    sim.boundary.force[:] = 0.0
    sim.boundary.force[sim.segment_members[0]] = force
    assert sim.contact_pressures()[0] == pytest.approx(p, rel=1e-12)


def test_fluid_gives_way_to_a_submerged_body(tmp_path):
    scene = load_scene_file(write(tmp_path, GOOD))
    cfg = make_run_config(scene.name, {})
    d = build_scene(cfg.scene, cfg.params, cfg.solver)
    L = np.array(GOOD["body"]["shape"]["polygon"])
    local = d.fluid_pos - GOOD["body"]["position"]
    assert not polygon_contains(local, L).any()
    assert polygon_distance(local, L).min() >= 0.5 * 0.02 * (1 - 1e-6)
    # water volume: the box less the body exactly, for a body whose faces lie on the cell
    # boundaries (the water then starts Δx/2 off each face, as off a wall) ...
    area = 1.0 * 0.6 - (0.3 * 0.1 + 0.1 * 0.2)
    assert d.n_fluid * 0.02 ** 2 == pytest.approx(area, rel=1e-12)
    # ... and less at most a spacing along the perimeter (1.2 m) elsewhere: the nearest water
    # lies 0.5–1.5 Δx off the surface
    moved = copy.deepcopy(GOOD)
    moved["body"]["position"] = [0.347, -0.453]
    moved["name"] = "l_tank_moved"
    s2 = load_scene_file(write(tmp_path, moved, "moved.yaml"))
    d2 = build_scene(s2.name, s2.Params(), cfg.solver)
    deficit = area - d2.n_fluid * 0.02 ** 2
    assert 0.0 < deficit <= 1.2 * 0.02
    assert d.segments[0].area == 0.1 and len(d.segments[0].members) > 0
    # the panel on the lower face: its members lie under the face, its normal points down
    np.testing.assert_allclose(d.segments[0].normal, [0.0, -1.0])


@pytest.mark.slow
def test_a_fixed_non_convex_body_in_still_water_reads_hydrostatics(tmp_path):
    # the L-shaped body fixed in still water, released in hydrostatic balance, 10 √(H/g)
    # (H = 0.6 m, Δx = 0.02 m, h = 0.03 m); means of the last 20 samples (1 s).
    # - ABOVE, in open water 0.08 m deep (shallower than 3h): within 0.2 % of ρ0 g H, the
    #   project's tolerance there (measured 1.3 Pa, 0.02 %);
    # - the contact panel under the body's foot, 0.46 m deep: force over area within 1 % of
    #   ρ0 g depth, the tolerance below 3h (measured +0.17 %);
    # - ON, a gauge on that face: a kernel average of the water below it, so in hydrostatics
    #   it reads ρ0 g times the kernel-weighted depth of its half support (computed on the
    #   start lattice, 0.4738 m); within 1 % (measured +0.56 %)
    path = write(tmp_path, GOOD)
    ds = sphstudy.run(str(path), progress=False)
    last = dict(time=slice(-20, None))
    p = ds.p_gauge.sel(ratio=1.0).isel(**last).mean("time")
    rho_g = 1000.0 * 9.81
    assert abs(float(p.sel(gauge="ABOVE")) - rho_g * 0.08) < 0.002 * rho_g * 0.6
    contact = float(ds.p_contact.sel(segment="ON").isel(**last).mean("time"))
    assert abs(contact / (rho_g * 0.46) - 1) < 0.01
    cfg = make_run_config(str(path), {})
    start = build_scene(cfg.scene, cfg.params, cfg.solver).fluid_pos
    h = float(ds.attrs["h"])
    q = np.linalg.norm(start - [0.54, -0.46], axis=1) / h
    w = np.where(q < 2, (1 - q / 2) ** 4 * (2 * q + 1), 0.0)        # Wendland C2 shape
    expected = rho_g * np.sum(w * -start[:, 1]) / np.sum(w)
    assert abs(float(p.sel(gauge="ON")) / expected - 1) < 0.01


@pytest.mark.slow
def test_the_stl_example_runs_through_the_cli_in_a_fresh_process(tmp_path):
    out = tmp_path / "vhull.nc"
    cmd = [sys.executable, "-m", "sphstudy.cli", "run", str(EXAMPLES / "vhull3d.yaml"),
           "--set", "spacing=0.025", "--set", "end_time=0.002", "--quiet", "--out", str(out),
           "--vtk", str(tmp_path / "vtk"), "--vtk-frames", "2"]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    import xarray as xr
    with xr.open_dataset(out) as ds:
        assert ds.attrs["scene"] == "vhull3d" and ds.attrs["dimension"] == 3
        assert float(ds.time[-1]) == pytest.approx(0.002)
        # the body moved down at 2 m/s
        z = ds.body_position.isel(body=0).sel(axis="z")
        assert float(z[-1] - z[0]) == pytest.approx(-2.0 * 0.002, rel=1e-6)
        n_body = int((ds.boundary_body == 1).sum())
    # ParaView frames hold the hull's particles (type 2), moved with it
    import meshio
    frames = sorted((tmp_path / "vtk").glob("*.vtu"))
    first, last = (meshio.read(f) for f in (frames[0], frames[-1]))
    hull = last.point_data["type"] == 2
    assert hull.sum() == n_body > 0
    shift = last.points[hull] - first.points[hull]
    np.testing.assert_allclose(shift[:, 2], -2.0 * 0.001, rtol=1e-3)


def test_a_scene_file_runs_in_a_study_config(tmp_path):
    from sphstudy import study
    path = write(tmp_path, GOOD)
    cfg = {"corrections": ["none"], "ratios": [1, 2], "filters": ["raw"],
           "scenes": {"l_tank": {"file": str(path), "resolutions": [0.03],
                                 "params": {"end_time": 0.05}}}}
    runs = study.check_study(cfg)
    assert [r.scene for r in runs] == ["l_tank"] and "l_tank" in SCENES
    config = study.run_config(cfg, runs[0])
    assert config.params.spacing == 0.03 and config.solver.end_time == 0.05
    path = study.simulate(cfg, runs[0], out=tmp_path / "run.nc", threads=1)
    import xarray as xr
    with xr.open_dataset(path) as ds:
        assert ds.attrs["scene"] == "l_tank" and list(ds.gauge.values) == ["ABOVE", "ON"]
    # a bad scene file stops the study's check, naming the study scene and the key
    bad = copy.deepcopy(GOOD)
    bad["spacng"] = 1
    cfg["scenes"]["l_tank"]["file"] = str(write(tmp_path, bad, "bad.yaml"))
    with pytest.raises(ConfigError, match=r"study scene 'l_tank'.*'spacng'"):
        study.check_study(cfg)


def _floating_box(mass: float) -> dict:
    # a 0.2 m × 0.12 m box, its bottom 0.06 m under the calm surface of a 1 m × 0.6 m tank,
    # faces on cell boundaries (Δx = 0.02 m), free to heave
    return {"name": "floating_box", "dimension": 2, "spacing": 0.02,
            "water": {"lo": [0.0, -0.6], "hi": [1.0, 0.0]},
            "tank": {"walls": ["bottom", "left", "right"]},
            "body": {"shape": {"polygon": [[-0.1, -0.06], [0.1, -0.06], [0.1, 0.06],
                                           [-0.1, 0.06]]},
                     "position": [0.5, 0.0],
                     "motion": {"free": ["z"], "mass": mass}},
            "u_max": 3.43, "end_time": 1.0, "sample_rate": 20.0}


@pytest.mark.slow
def test_a_free_body_at_its_archimedes_draft_floats_in_place(tmp_path):
    # Archimedes: a box of mass ρ0 × (0.2 m × 0.06 m) per unit depth = 12 kg/m, its bottom
    # 0.06 m under the surface, is in equilibrium.  Free in heave for 1 s (4 √(0.06/g)
    # heave periods and more), it stays within a tenth of a spacing of its start, and the
    # water's mean vertical force over the last half second carries its weight within 2 %
    # (the force oscillates with the tank's acoustic and heave modes).  Heavier by a third,
    # the same box sinks: the test tells a floating body from a stuck one
    ds = sphstudy.run(str(write(tmp_path, _floating_box(12.0))), progress=False)
    z = ds.body_position.isel(body=0).sel(axis="z").values
    assert np.abs(z - z[0]).max() < 0.1 * 0.02
    fz = ds.body_force.isel(body=0).sel(axis="z").isel(time=slice(-10, None)).mean("time")
    assert abs(float(fz) / (12.0 * 9.81) - 1) < 0.02
    heavy = sphstudy.run(str(write(tmp_path, _floating_box(16.0), "heavy.yaml")),
                         progress=False, end_time=0.3)
    zh = heavy.body_position.isel(body=0).sel(axis="z").values
    assert zh[-1] - zh[0] < -0.005


@pytest.mark.slow
def test_a_body_follows_its_motion_table(tmp_path):
    # t, x, z of the shape's origin and its pitch: the body sits on the table's straight
    # lines at every sample (linear interpolation, exact up to round-off)
    (tmp_path / "motion.csv").write_text("t,x,z,pitch\n0,0.5,0.1,0\n0.05,0.5,0.05,5\n"
                                         "0.1,0.52,0.0,5\n")
    d = _floating_box(12.0)
    d["body"]["motion"] = {"table": "motion.csv"}
    del d["body"]["position"]
    d["end_time"] = 0.1
    d["sample_rate"] = 200.0
    ds = sphstudy.run(str(write(tmp_path, d)), progress=False)
    t = ds.time.values
    pos = ds.body_position.isel(body=0)
    np.testing.assert_allclose(pos.sel(axis="x"), np.interp(t, [0, 0.05, 0.1], [0.5, 0.5, 0.52]),
                               atol=1e-12)
    np.testing.assert_allclose(pos.sel(axis="z"), np.interp(t, [0, 0.05, 0.1], [0.1, 0.05, 0.0]),
                               atol=1e-12)
    np.testing.assert_allclose(ds.body_angle.isel(body=0),
                               np.radians(np.interp(t, [0, 0.05, 0.1], [0, 5, 5])), atol=1e-12)


def test_water_near_a_mesh_is_found_as_by_exact_queries():
    # the fast test (ray parity, a subdivided-mesh prefilter) against trimesh's exact
    # contains and closest-point queries on lattices round two meshes: the same points
    import trimesh
    from sphstudy.geometry import mesh_near
    for mesh in (vhull_quarter(), trimesh.creation.icosphere(subdivisions=3, radius=0.1)):
        lo, hi = mesh.bounds
        grid = np.mgrid[lo[0] - 0.02:hi[0] + 0.02:0.01, lo[1] - 0.02:hi[1] + 0.02:0.01,
                        lo[2] - 0.02:hi[2] + 0.02:0.01].reshape(3, -1).T + 0.003
        _, dist, _ = trimesh.proximity.closest_point(mesh, grid)
        exact = mesh.contains(grid) | (dist < 0.005)
        np.testing.assert_array_equal(mesh_near(mesh.vertices, mesh.faces, grid, 0.005), exact)
