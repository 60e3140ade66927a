"""The tolerances the evaluation judges every solver by, and its summary of an error array;
shared by evaluate and calibrated (see evaluate's docstring for the rules themselves)."""

import numpy as np

SUCCESS_TOL = 1e-6
VALID_TOL = 1e-6
EXACT_TOL = 1e-12


def summary(x):
    """min, median, p95 and max of the finite entries of x (None when there are none)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if x.size == 0:
        return {"min": None, "median": None, "p95": None, "max": None}
    return {"min": float(x.min()), "median": float(np.median(x)),
            "p95": float(np.percentile(x, 95)), "max": float(x.max())}
