"""Signed distance from many points to an axis-aligned ellipsoid (numpy, vectorised).

Independent of the C++ implementation: it solves the Lagrange condition
sum_i (a_i y_i / (a_i^2 + t))^2 = 1 by bisection. Outside points are exact; for inside points the
depth is exact except exactly on the smallest axis' plane, where it is an upper bound.
"""
import numpy as np

_ITERATIONS = 60  # the bracket shrinks 2^60-fold: exact to rounding


def signed_distance(points, center, semi_axes):
    """Signed distance [m] of each row of `points` (N x 3) to the ellipsoid: > 0 outside."""
    a = np.asarray(semi_axes, dtype=float)
    y = np.abs(np.atleast_2d(points) - np.asarray(center, dtype=float))
    inside = np.sum((y / a) ** 2, axis=1) <= 1.0
    a2 = a * a
    lo = np.where(inside, -a2.min() * (1.0 - 1e-12), 0.0)
    hi = np.where(inside, 0.0, a.max() * np.linalg.norm(y, axis=1) + a2.max())
    for _ in range(_ITERATIONS):
        t = 0.5 * (lo + hi)
        f = np.sum((a * y / (a2 + t[:, None])) ** 2, axis=1) - 1.0
        lo = np.where(f > 0.0, t, lo)
        hi = np.where(f > 0.0, hi, t)
    t = 0.5 * (lo + hi)
    closest = a2 * y / (a2 + t[:, None])
    d = np.linalg.norm(closest - y, axis=1)
    return np.where(inside, -d, d)


def sphere_clearance(points, radius, obstacles):
    """Smallest sphere-to-ellipsoid clearance over `obstacles` (list of dicts) for each point."""
    points = np.atleast_2d(points)
    best = np.full(len(points), np.inf)
    for o in obstacles:
        best = np.minimum(best, signed_distance(points, o["center"], o["semi_axes"]) - radius)
    return best
