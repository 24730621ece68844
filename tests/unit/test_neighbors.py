"""The engine's cell lists and traversal find exactly the pairs of a brute-force search."""

import numpy as np
import pytest

from sphstudy.numerics.neighbors import build_cell_list, gather_rows
from sphstudy.state import make_grid

from ..twins import neighbour_pairs_brute_force, neighbour_pairs_engine


def _sorted_pairs(p):
    return p[np.lexsort((p[:, 1], p[:, 0]))]


def _cell_pairs(pos, radius, reach, lo, hi):
    g = make_grid(lo, hi, radius, reach, pos.shape[0], 0)
    build_cell_list(pos, g.lo, g.inv_cell, g.dims, g.f_cell, g.f_start, g.f_fill, g.f_order, 2)
    pairs = neighbour_pairs_engine(pos, radius, g.lo, g.inv_cell, g.dims, g.reach,
                                      g.f_start, g.f_order)
    return pairs, g


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("reach", [1, 2, 3])
def test_cell_list_equals_brute_force(dim, reach):
    rng = np.random.default_rng(dim * 10 + reach)
    n = 600 if dim == 2 else 900
    pos = rng.uniform(0.0, 1.0, (n, dim))
    radius = 0.11 if dim == 2 else 0.16
    lo, hi = np.full(dim, -0.05), np.full(dim, 1.05)
    brute = _sorted_pairs(neighbour_pairs_brute_force(pos, radius))
    cell, g = _cell_pairs(pos, radius, reach, lo, hi)
    assert brute.shape[0] > 5 * n
    np.testing.assert_array_equal(_sorted_pairs(cell), brute)

    # after reordering the particles by cell the same pairs come out, relabelled
    order = g.f_order.copy()
    moved = pos.copy()
    gather_rows(moved, order, np.empty_like(moved))
    cell2, _ = _cell_pairs(moved, radius, reach, lo, hi)
    relabelled = order[cell2]
    np.testing.assert_array_equal(_sorted_pairs(relabelled), brute)


@pytest.mark.parametrize("blocks", [1, 3, 7])
def test_counting_sort_is_stable_and_independent_of_blocks(blocks):
    rng = np.random.default_rng(5)
    pos = rng.uniform(0.0, 1.0, (500, 2))
    g = make_grid(np.zeros(2), np.ones(2), 0.1, 1, 500, 0)
    build_cell_list(pos, g.lo, g.inv_cell, g.dims, g.f_cell, g.f_start, g.f_fill, g.f_order,
                    blocks)
    expected = np.argsort(g.f_cell, kind="stable")
    np.testing.assert_array_equal(g.f_order, expected)
    np.testing.assert_array_equal(g.f_start, np.searchsorted(g.f_cell[expected],
                                                             np.arange(g.f_fill.size + 1)))


def test_particles_outside_grid_are_clamped_not_lost():
    pos = np.array([[-5.0, 0.5], [0.5, 0.5], [9.0, 9.0]])
    g = make_grid(np.zeros(2), np.ones(2), 0.2, 1, 3, 0)
    build_cell_list(pos, g.lo, g.inv_cell, g.dims, g.f_cell, g.f_start, g.f_fill, g.f_order, 2)
    assert sorted(g.f_order.tolist()) == [0, 1, 2]
    assert g.f_start[-1] == 3
