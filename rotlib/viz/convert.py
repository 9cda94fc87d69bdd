"""The one place where rotlib's conventions meet three.js's.

rotlib: quaternions scalar-first ``[w, x, y, z]``; matrices are numpy arrays
indexed ``M[row, col]`` acting on column vectors (``p' = R @ p``).

three.js (and the traits of pythreejs): quaternions scalar-last
``[x, y, z, w]``; a ``Matrix4`` is stored column-major, ``elements[4*col + row]``
(``Matrix4.fromArray``, which pythreejs uses for the ``matrix`` trait), and
also acts on column vectors. So a rotation converts by reordering only; no
transpose of the *meaning*, only of the storage order.

Numpy only: importing this module does not import pythreejs.

>>> import numpy as np
>>> to_threejs_quaternion([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)])  # 90 deg about z
(0.0, 0.0, 0.7071067811865476, 0.7071067811865476)
>>> matrix_to_threejs(np.diag([1.0, 2.0, 3.0]))[:5]
(1.0, 0.0, 0.0, 0.0, 0.0)
"""

from __future__ import annotations

import numpy as np

from .._validation import check_quat, check_array

__all__ = ["to_threejs_quaternion", "from_threejs_quaternion", "matrix_to_threejs", "threejs_to_matrix"]


def to_threejs_quaternion(q):
    """rotlib ``[w, x, y, z]`` -> three.js ``(x, y, z, w)``, normalized.

    A single quaternion gives a tuple of 4 floats (what a pythreejs
    ``quaternion`` trait takes); a batch ``(..., 4)`` gives an array ``(..., 4)``.
    """
    a = check_quat(q, "q")
    out = a[..., [1, 2, 3, 0]]
    if out.ndim == 1:
        return tuple(float(c) for c in out)
    return out


def from_threejs_quaternion(xyzw):
    """three.js ``(x, y, z, w)`` -> rotlib ``[w, x, y, z]`` (as an array)."""
    a = check_array(xyzw, (4,), "xyzw", "three.js quaternion (x, y, z, w)")
    return a[..., [3, 0, 1, 2]]


def matrix_to_threejs(M):
    """A (3, 3) or (4, 4) matrix -> the 16-tuple of a three.js ``Matrix4`` (column-major).

    Any finite matrix is accepted, not only rotations: the entry-wise
    interpolation demo needs sheared and flattened ones. A (3, 3) matrix is
    embedded in a homogeneous transform with zero translation. Use it on an
    ``Object3D`` with ``matrixAutoUpdate=False`` (three.js would otherwise
    overwrite ``matrix`` from position/quaternion/scale).
    """
    a = np.asarray(M, dtype=float)
    if a.shape == (3, 3):
        T = np.eye(4)
        T[:3, :3] = a
    elif a.shape == (4, 4):
        T = a
    else:
        raise ValueError(f"Expected M as a (3, 3) or (4, 4) matrix, got shape {a.shape}")
    check_array(T, (4, 4), "M", "matrix")
    return tuple(float(v) for v in T.T.ravel())


def threejs_to_matrix(elements):
    """The 16 column-major ``elements`` of a three.js ``Matrix4`` -> a (4, 4) numpy matrix."""
    a = check_array(elements, (16,), "elements", "three.js Matrix4 elements (16 numbers)")
    return a.reshape(4, 4).T.copy()
