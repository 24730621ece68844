"""Particle builders: lattices, wall shells and body layers."""

import numpy as np

import pytest

from sphstudy.geometry import (box_particles, lattice_block, polygon_body_layers, wall_layers,
                               wall_shell, whole_spacings)
from sphstudy.scenes.panels import face_panel


def test_lattice_and_shell_counts():
    assert lattice_block((0, 0), (1.0, 0.5), 0.1).shape == (50, 2)
    shell = wall_shell((0, 0), (1.0, 0.5), 0.1, 3)
    assert shell.shape == (16 * 3 + 2 * 3 * 5, 2)        # bottom strip + two side strips
    assert wall_layers(1.5 * 0.1, 0.1) == 3 and wall_layers(1.3 * 0.1, 0.1) == 3


def test_box_particles_fill_the_box_with_half_spacing_margin():
    p = box_particles((0.2, 0.1, 0.05), 0.025)
    assert p.shape == (8 * 4 * 2, 3)
    np.testing.assert_allclose(p.max(0), [0.0875, 0.0375, 0.0125])


def test_polygon_layers_cover_a_wedge_without_gaps():
    # 10° wedge, 0.6 m keel-to-chine, 3 layers at Δx = 0.01 m
    beta = np.radians(10.0)
    c = 0.6 * np.cos(beta)
    verts = np.array([[0.0, 0.0], [c, c * np.tan(beta)], [c, 0.2], [-c, 0.2],
                      [-c, c * np.tan(beta)]])
    dx = 0.01
    pts = polygon_body_layers(verts, dx, 3)
    # each layer sits (k + ½)Δx from the lower faces: distance of particles to the
    # right face line z = x tan β, measured along its normal
    d = (pts[:, 1] - pts[:, 0] * np.tan(beta)) * np.cos(beta)
    near = (pts[:, 0] > 0.05) & (pts[:, 0] < 0.5) & (d < 3 * dx)
    np.testing.assert_allclose(np.sort(np.unique(np.round(d[near] / dx, 6))), [0.5, 1.5, 2.5])
    # no gap: any point of the 3Δx shell under that face has a particle within Δx
    rng = np.random.default_rng(0)
    s = rng.uniform(0.05, 0.5, 500)
    off = rng.uniform(0.0, 3 * dx, 500)
    probe = np.column_stack([s * np.cos(beta), s * np.sin(beta)]) + off[:, None] * [
        -np.sin(beta), np.cos(beta)]
    dist = np.min(np.linalg.norm(probe[:, None, :] - pts[None, :, :], axis=2), axis=1)
    assert dist.max() < dx


def test_whole_spacings_keep_the_surface_and_the_symmetry_plane():
    # 1.1818 m of water at 4 mm is 295.45 spacings: the lattice used to stop 1.8 mm below
    # the calm level z = 0, so a body placed at z = 0 met the water 0.6 ms late at 3 m/s
    lo, hi = whole_spacings((0.0, -1.1818), (1.7727, 0.0), 0.004)
    assert lo[0] == 0.0 and hi[1] == 0.0                      # symmetry plane and surface kept
    assert np.allclose((hi - lo) / 0.004, np.round((hi - lo) / 0.004), rtol=0, atol=1e-9)
    fluid = lattice_block(lo, hi, 0.004)
    assert np.isclose(fluid[:, 1].max(), -0.002, rtol=0, atol=1e-12)
    assert np.isclose(fluid[:, 0].min(), 0.002, rtol=0, atol=1e-12)


@pytest.mark.parametrize("shift", [0.0, 0.13, 0.5, 0.77])
def test_a_face_panel_covers_its_own_length_whatever_the_lattice_phase(shift):
    # three layers of particles along a straight face, each with its own phase (as the
    # layers of a wedge face are) and the pitch 7.998 mm of a resampled face at Δx = 8 mm;
    # a 20 mm panel shifted by fractions of Δx.  Each layer's tiles are its pitch, so a
    # uniform load p × pitch per particle and layer sums, weighted, to p × 20 mm in
    # every layer: Σ w × pitch = the length to round-off (1e-12), where whole members
    # held 2 or 3 particles (16 or 24 mm) depending on the phase
    dx, pitch, length = 0.008, 0.007998, 0.02
    t = np.array([np.cos(0.3), np.sin(0.3)])
    inward = np.array([-t[1], t[0]])
    layers = []
    for k, phase in enumerate([0.0, 0.41, 0.83]):
        u = (np.arange(-20, 21) + phase) * pitch
        layers.append(u[:, None] * t + (k + 0.5) * dx * inward)
    local = np.vstack(layers)
    foot = shift * dx * t
    members, w, area = face_panel(local, foot, t, inward, length, dx, 3)
    assert area == pytest.approx(length, rel=1e-12)
    assert np.all((w > 0.0) & (w <= 1.0 + 1e-12))
    depth = (local[members] - foot) @ inward
    for k in range(3):
        in_k = np.floor(depth / dx) == k
        assert np.sum(w[in_k]) * pitch == pytest.approx(length, rel=1e-12)
    # a panel reaching past the face's end covers only what the face has
    end = local[:41, :] @ t
    members, w, area = face_panel(local, (end.max() + 0.5 * pitch) * t, t, inward, length,
                                  dx, 3)
    assert area == pytest.approx(0.5 * length, rel=1e-12)
