"""The free-surface clamp (numerics/surface.py): where its support threshold falls on a
still tank's lattice, the limit itself, and what it is for: the wedge's contact arriving
when the face reaches the water, not through a cushion of air earlier.  The still tank and the
dam break with the clamp on run with the corrections' checks in test_corrections.py.
"""

import numpy as np
import pytest

from sphstudy.evidence import wedge_root_row
from sphstudy.numerics.surface import wall_compression

from .helpers import simulation

DX = 0.05
H = 1.0


def test_the_threshold_separates_the_surface_rows_from_full_supports():
    # the still tank's initial lattice (h = 1.5 Δx): σ = Σ V W over water and walls is
    # 1 to the lattice's kernel-sum accuracy wherever the support is full, against the
    # walls and in the bottom corners included, and drops only within 2h of the surface
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, surface_clamp=0.9)
    f = sim.fluid
    sigma = f.support + f.wall_sum
    below = H - f.pos[:, 1]
    deep = below > 2 * sim.h + 1e-9
    assert np.abs(sigma[deep] - 1.0).max() < 0.02       # measured: 1.005
    # measured by row from the surface: 0.75 (0.82 in the corners), 0.986, then 1.005
    top = below < DX                                      # the first row, Δx/2 below
    assert sigma[top].max() < 0.85
    second = (below > DX) & (below < 2 * DX)
    assert sigma[second].min() > 0.95
    # so the clamp (threshold 0.9) reaches the first row only
    assert np.all(below[sigma < 0.9] < DX)


def test_walls_compress_only_in_full_support():
    sim = simulation("hydrostatic", spacing=DX, depth=H, width=1.0, surface_clamp=0.9)
    # compressing and cut: nothing; in full support: kept; expanding: kept
    assert wall_compression(5.0, 0.75, sim.prm) == 0.0
    assert wall_compression(5.0, 0.95, sim.prm) == 5.0
    assert wall_compression(-5.0, 0.75, sim.prm) == -5.0
    off = simulation("hydrostatic", spacing=DX, depth=H, width=1.0).prm
    assert wall_compression(5.0, 0.5, off) == 5.0


@pytest.mark.slow
def test_the_wedge_contact_no_longer_runs_ahead_through_the_air_gap():
    # Where the wedge's pressure peak runs against Wagner's c(t) (docs/accuracy.md, "Where
    # the peak runs"): at 8 mm it leads by 2.6 h, about a spacing of air between the
    # water and the 10° face magnified by π / (2 tan β) = 8.9 along it.  The clamp takes
    # the cushion away: measured (riemann) 0.20 h against 2.53 h, P1's arrival error from
    # the lead −1.6 % against −21 %.  Asserted: a third of the lead at most.
    base = wedge_root_row(0.008, correction="riemann", threads=2)
    clamp = wedge_root_row(0.008, correction="riemann", threads=2, surface_clamp=0.9)
    assert base["offset_h"] > 1.5                 # the lead it removes is there without it
    assert abs(clamp["offset_h"]) < base["offset_h"] / 3
