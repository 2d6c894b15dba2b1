"""Interval statistics of a campaign: percentile-bootstrap 95 % intervals of means and of ratios of means,
Wilson score intervals of rates, and the paired informative - non-informative differences per seed.

The bootstrap draws from numpy's PCG64 with a fixed seed, so a campaign's intervals are reproducible."""
import math

import numpy as np

LEVEL = 0.95
RESAMPLES = 4000
_SEED = 0x0B007


def _finite(values):
    return np.array([v for v in values if v is not None and math.isfinite(v)], dtype=float)


def _percentiles(draws):
    a = (1.0 - LEVEL) / 2.0
    return [float(np.quantile(draws, a)), float(np.quantile(draws, 1.0 - a))]


def mean_interval(values):
    """{"n", "mean", "ci95": [lo, hi]} of the finite values (ci95 None below 2 values), or None if none."""
    x = _finite(values)
    if x.size == 0:
        return None
    out = {"n": int(x.size), "mean": float(np.mean(x)), "ci95": None}
    if x.size >= 2:
        rng = np.random.Generator(np.random.PCG64(_SEED))
        idx = rng.integers(0, x.size, size=(RESAMPLES, x.size))
        out["ci95"] = _percentiles(x[idx].mean(axis=1))
    return out


def ratio_interval(pairs):
    """Ratio of means mean(a) / mean(b) over (a, b) pairs (seeds), with the bootstrap interval from resampling
    the pairs together; None without a finite pair or when mean(b) is 0."""
    p = np.array(
        [(a, b) for a, b in pairs if a is not None and b is not None and math.isfinite(a) and math.isfinite(b)],
        dtype=float,
    ).reshape(-1, 2)
    if p.shape[0] == 0 or np.mean(p[:, 1]) == 0.0:
        return None
    out = {"n": int(p.shape[0]), "ratio": float(np.mean(p[:, 0]) / np.mean(p[:, 1])), "ci95": None}
    if p.shape[0] >= 2:
        rng = np.random.Generator(np.random.PCG64(_SEED))
        idx = rng.integers(0, p.shape[0], size=(RESAMPLES, p.shape[0]))
        den = p[idx, 1].mean(axis=1)
        ok = den != 0.0
        out["ci95"] = _percentiles(p[idx, 0].mean(axis=1)[ok] / den[ok])
    return out


def wilson(successes, n, z=1.959963984540054):
    """{"k", "n", "rate", "ci95"} with the Wilson score interval; None when n is 0."""
    if n <= 0:
        return None
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return {"k": int(successes), "n": int(n), "rate": p, "ci95": [max(0.0, centre - half), min(1.0, centre + half)]}


def paired(seeds, informative, plain):
    """Paired differences informative - non-informative: `informative` and `plain` map seed -> value.
    {"per_seed": {seed: diff}, "mean": ..., "ci95": ..., "n"} over the seeds both have, or None."""
    diffs = {
        s: informative[s] - plain[s]
        for s in seeds
        if informative.get(s) is not None
        and plain.get(s) is not None
        and math.isfinite(informative[s])
        and math.isfinite(plain[s])
    }
    summary = mean_interval(list(diffs.values()))
    if summary is None:
        return None
    summary["per_seed"] = {str(s): d for s, d in diffs.items()}
    return summary


def fmt(stat, spec="%.3g"):
    """'mean [lo, hi]' (or 'rate [lo, hi]'), '-' when missing."""
    if stat is None:
        return "-"
    value = stat.get("mean", stat.get("ratio", stat.get("rate")))
    if stat.get("ci95") is None:
        return spec % value
    return "%s [%s, %s]" % (spec % value, spec % stat["ci95"][0], spec % stat["ci95"][1])
