"""Synthetic per-view evidence of a known scene for the dataset tests: each view sees a random
share of the columns, and a seen column's highest occupied voxel is hit, the voxels above it
are free and its top-down class gets one vote (the ``msdm-maps/1`` evidence of one view)."""

import numpy as np

from msdm_drake.mapping.belief import NUM_CLASSES
from msdm_drake.mapping.ground_truth import top_occupied


def column_views(rng: np.random.Generator, occupancy: np.ndarray, semantic: np.ndarray,
                 num_views: int, seen_share: float):
    """(hits, free, votes): float32 (V, X, Y, Z), (V, X, Y, Z), (V, X, Y, K) for the [x, y, z]
    ``occupancy`` and the (X, Y) class map ``semantic``; one ``rng.random((X, Y))`` per view."""
    nx, ny, nz = occupancy.shape
    top = top_occupied(occupancy)
    z = np.arange(nz)
    hits = np.zeros((num_views, nx, ny, nz), np.float32)
    free = np.zeros_like(hits)
    votes = np.zeros((num_views, nx, ny, NUM_CLASSES), np.float32)
    for v in range(num_views):
        seen = rng.random((nx, ny)) < seen_share
        hits[v] = seen[..., None] & (z[None, None] == top[..., None])
        free[v] = seen[..., None] & (z[None, None] > top[..., None])
        votes[v][seen, semantic[seen]] = 1.0
    return hits, free, votes
