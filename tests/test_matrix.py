"""Elementary rotation matrices and the orthonormality tools: what the contract does not already check.

The public promises (the lecture's matrices and scipy's, batches = single calls, the quarter turns, fixed =
reversed moving, the nearest rotation, the half-way matrix's defect) and the rotations' bad angles are in
test_public_api.py.
"""

import numpy as np
import pytest

import rotlib


def test_bad_input():
    for f in (rotlib.orthonormality_error, rotlib.orthonormalize):
        with pytest.raises(ValueError, match=r"matrix M with shape \(\.\.\., 3, 3\), got \(2, 2\)"):
            f(np.eye(2))
        with pytest.raises(ValueError, match="finite matrix for M"):
            f(np.full((3, 3), np.nan))
