"""Every public function with a plain-float path for one rotation, pinned equal to its batched numpy path;
every kernel too.

The single-rotation path (Python floats, what a slider callback calls 60 times
a second) and the batched path evaluate the same formula (rotlib._kernels);
this is the one test that holds them to it, on random inputs and on the edges
where a formula changes branch (angle 0 and pi, the small-angle series and its
threshold, w = 0, antipodal and coinciding quaternions, gimbal lock, parallel
axes). Item i of the batch must equal the single call on item i to a few ulps,
scaled by the magnitude (tests/helpers.py ``assert_close_ulps``): what one formula
evaluated twice promises on any CPU. Bit equality is not promised: numpy's SIMD
kernels (AVX-512 on some processors) may round sin, cos or hypot an ulp away from
``math``.

To add a function with a float path, add one entry to PAIRS; a formula of
rotlib._kernels evaluated on floats and on arrays, or a batched kernel and
the formula it evaluates, goes into KERNEL_PAIRS.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import rotlib as rl
from helpers import assert_close_ulps, random_quats

PI = math.pi
RNG = np.random.default_rng(88)
N_RANDOM = 25
SMALL = 1e-4  # the exponential map's series threshold (rotlib._kernels.SMALL_ANGLE)
SEQS = rl.EULER_SEQUENCES


EDGE_QUATS = [
    [1.0, 0, 0, 0],
    [-1.0, 0, 0, 0],
    [0.0, 1, 0, 0],
    [0.0, 0, -1, 0],
    [0.0, 0, 0, 1],
    [0.0, -0.6, 0.8, 0],
    [math.cos(1e-9), math.sin(1e-9), 0, 0],
    [3.0, -1, 2, 0.5],
    [-0.2, 0.1, 0.3, -0.9],
]


def quats():
    return np.concatenate([np.array(EDGE_QUATS, dtype=float), random_quats(N_RANDOM, RNG)])


def angles():
    return np.concatenate(
        [[0.0, PI, -PI, 2 * PI, 1e-300, 1e-9, -0.5, 7.0, 1e3], RNG.uniform(-7, 7, N_RANDOM)]
    )


def axes():
    edge = [[1.0, 0, 0], [0, -1.0, 0], [0, 0, 5.0], [1e-3, 2e-3, -1e-3], [1.0, 1, 1]]
    return np.concatenate([np.array(edge), RNG.standard_normal((N_RANDOM, 3))])


def rotvecs():
    r = np.array([2.0, -3.0, 6.0]) / 7.0
    mags = [0.0, 1e-300, 1e-9, SMALL * (1 - 1e-9), SMALL, SMALL * (1 + 1e-9), 1.0, PI, 3 * PI]
    return np.concatenate(
        [np.outer(mags, r), [[0.0, 0, 0], [PI, 0, 0]], RNG.standard_normal((N_RANDOM, 3)) * 2]
    )


def matrices():
    edge = [
        np.eye(3),
        np.diag([1.0, -1, -1]),
        np.diag([-1.0, 1, -1]),
        np.diag([-1.0, -1, 1]),
        rl.rot_x(PI / 2),
    ]
    return np.concatenate([np.array(edge), rl.quat_to_matrix(random_quats(N_RANDOM, RNG))])


def euler_angles(seq):
    proper = seq[0].lower() == seq[2].lower()
    locks = (0.0, PI) if proper else (PI / 2, -PI / 2)
    edge = [[0.4, m + d, -1.3] for m in locks for d in (0.0, 1e-7, -1e-7, 1e-12)] + [
        [0.0, 0, 0],
        [PI, 0.3, -PI],
    ]
    return np.concatenate([np.array(edge), RNG.uniform(-PI, PI, (N_RANDOM, 3))])


def slerp_inputs(shortest):
    q0 = quats()
    n = len(q0)
    q1 = random_quats(n, RNG)
    q1[0] = q0[0]  # equal
    q1[1] = rl.quat_multiply(q0[1], rl.axis_angle_to_quat([1, 0, 0], 1e-9))  # nearly equal (series)
    q1[2] = -q0[2]  # antipodal
    q1[3] = -q0[3] + [1e-9, 0, 0, 0]  # nearly antipodal
    q1[4] = rl.quat_multiply(q0[4], rl.axis_angle_to_quat([0, 1, 0], 2 * 1e-6))  # at the series threshold
    t = np.concatenate([[0.3, 0.7, 0.5, 0.37, 0.2, 0.0, 1.0, 1.5, -0.5], RNG.uniform(-0.5, 1.5, n - 9)])
    if not shortest:
        q1[2] = q0[2] + [1e-9, 0, 0, 0]  # (q1 = -q0 exactly is the long way's own branch)
    return q0, q1, t


def axis_interp_inputs():
    A1, A2 = axes(), axes()[::-1].copy()
    A2[0], A2[1], A2[2] = A1[0], -2 * A1[1], A1[2] + [1e-13, 0, 0]  # parallel, antiparallel, nearly parallel
    n = len(A1)
    return A1, RNG.uniform(-3, 3, n), A2, RNG.uniform(-3, 3, n), RNG.uniform(-0.5, 1.5, n)


def _seq_pairs(name, fn, inputs):
    return [
        (f"{name}[{seq}]", (lambda s: lambda *a: fn(*a, s))(seq), (lambda s: lambda: inputs(s))(seq))
        for seq in SEQS
    ]


#: (name, function of per-item arguments, () -> tuple of batched arguments, atol: a floor for results
#: that pass through a cancellation, above the ulp tolerance)
PAIRS = [
    ("rot_x", rl.rot_x, lambda: (angles(),), 0.0),
    ("rot_y", rl.rot_y, lambda: (angles(),), 0.0),
    ("rot_z", rl.rot_z, lambda: (angles(),), 0.0),
    ("quat_multiply", rl.quat_multiply, lambda: (quats(), quats()[::-1]), 0.0),
    ("quat_rotate", rl.quat_rotate, lambda: (quats(), RNG.standard_normal((len(quats()), 3))), 1e-14),
    ("quat_to_matrix", rl.quat_to_matrix, lambda: (quats(),), 0.0),
    ("matrix_to_quat", rl.matrix_to_quat, lambda: (matrices(),), 0.0),
    ("axis_angle_to_matrix", rl.axis_angle_to_matrix, lambda: (axes(), angles()[: len(axes())]), 0.0),
    ("axis_angle_to_quat", rl.axis_angle_to_quat, lambda: (axes(), angles()[: len(axes())]), 0.0),
    ("expmap_to_quat", rl.expmap_to_quat, lambda: (rotvecs(),), 0.0),
    ("expmap_to_matrix", rl.expmap_to_matrix, lambda: (rotvecs(),), 0.0),
    ("quat_to_expmap", rl.quat_to_expmap, lambda: (quats(),), 0.0),
    ("slerp", rl.slerp, lambda: slerp_inputs(True), 0.0),
    (
        "slerp(shortest=False)",
        lambda a, b, t: rl.slerp(a, b, t, shortest=False),
        lambda: slerp_inputs(False),
        1e-12,
    ),
    ("axis_angle_interp", rl.axis_angle_interp, axis_interp_inputs, 0.0),
    ("angular_distance", rl.angular_distance, lambda: (quats(), quats()[::-1]), 0.0),
    *[
        (n, f, i, 0.0)
        for n, f, i in _seq_pairs("euler_to_matrix", rl.euler_to_matrix, lambda s: (euler_angles(s),))
    ],
    *[
        (n, f, i, 0.0)
        for n, f, i in _seq_pairs("euler_to_quat", rl.euler_to_quat, lambda s: (euler_angles(s),))
    ],
    *[
        (n, f, i, 0.0)
        for n, f, i in _seq_pairs(
            "matrix_to_euler", rl.matrix_to_euler, lambda s: (rl.euler_to_matrix(euler_angles(s), s),)
        )
    ],
    *[
        (n, f, i, 0.0)
        for n, f, i in _seq_pairs(
            "quat_to_euler", rl.quat_to_euler, lambda s: (rl.euler_to_quat(euler_angles(s), s),)
        )
    ],
]


def _items(out):
    """The result as a tuple of arrays (functions returning (axis, angle) give two)."""
    return tuple(np.asarray(o) for o in out) if isinstance(out, tuple) else (np.asarray(out),)


@pytest.mark.parametrize("name,fn,inputs,atol", PAIRS, ids=[p[0] for p in PAIRS])
def test_single_rotation_float_path_equals_the_batched_path(name, fn, inputs, atol):
    args = inputs()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", rl.GimbalLockWarning)
        batch = _items(fn(*args))
        for i in range(len(args[0])):
            # plain Python floats for scalar arguments, (k,) arrays for vectors: what a slider callback passes
            single = _items(fn(*(float(a[i]) if a.ndim == 1 else a[i] for a in args)))
            for s, b in zip(single, batch):
                assert s.shape == b[i].shape, (name, i, s.shape, b[i].shape)
                assert_close_ulps(s, b[i], atol=atol, msg=f"{name}, item {i}: {[a[i] for a in args]}")


# ------------------------------------------------------------------- the kernels' own pairs (rotlib._kernels)
#
# The same formula evaluated on Python floats (one rotation) and on numpy arrays (a batch), or by the batched
# kernel that evaluates it another way (quat_matrix_rows: one matrix product). Entry: (name, per-item function
# of float components -> tuple, batched function of (n,) component arrays -> tuple of (n,) arrays, () -> tuple
# of (n,) component arrays, atol).

from rotlib import _kernels as K  # noqa: E402


def _matrix_cols():
    return tuple(matrices().reshape(-1, 9).T.copy())


def _shepperd_batch(*r):
    q = np.stack(K.shepperd_columns(*r), axis=-1)
    return tuple(K.canonical(q).T)  # (the w = 0 tie is left to canonical, as matrix_to_quat does)


def _slerp_weight_inputs():
    theta = np.concatenate(
        [
            [0.0, 1e-9, K.SLERP_SMALL_ANGLE * (1 - 1e-9), K.SLERP_SMALL_ANGLE, 0.3, PI / 2],
            RNG.uniform(0, PI / 2, N_RANDOM),
        ]
    )
    return RNG.uniform(-0.5, 1.5, len(theta)), theta


def _rotation_angle_inputs():
    q = quats()
    return q[:, 0], K.vector_norm(q[:, 1], q[:, 2], q[:, 3])


def _quat_matrix_single(w, x, y, z):
    return K.quat_matrix_entries(*K.quat_products(w, x, y, z, 2.0 / (w * w + x * x + y * y + z * z)))


def _quat_matrix_batch(w, x, y, z):
    out = np.empty((len(w), 9))
    u = np.array([x, y, z])
    K.quat_matrix_rows(w, u, u * (2.0 / (w * w + x * x + y * y + z * z)), out)
    return tuple(out.T)


KERNEL_PAIRS = [
    (
        "quat_matrix_entries / quat_matrix_rows",
        _quat_matrix_single,
        _quat_matrix_batch,
        lambda: tuple(quats().T.copy()),
        0.0,
    ),
    (
        "shepperd_floats / shepperd_columns",
        lambda *r: K.shepperd_floats((r[0:3], r[3:6], r[6:9])),
        _shepperd_batch,
        _matrix_cols,
        0.0,
    ),
    (
        "vector_norm",
        K.vector_norm,
        K.vector_norm,
        lambda: tuple(
            np.concatenate([[[1e-200, 0, -3e-200], [0, 0, 0]], RNG.standard_normal((N_RANDOM, 3))]).T
        ),
        0.0,
    ),  # (math.hypot of three vs hypot of hypot: an ulp)
    (
        "rotation_angle",
        lambda w, v: (K.rotation_angle(w, v),),
        lambda w, v: (K.rotation_angle(w, v),),
        _rotation_angle_inputs,
        0.0,
    ),
    ("slerp_weights", K.slerp_weights, K.slerp_weights, _slerp_weight_inputs, 0.0),
]


@pytest.mark.parametrize("name,single,batch,inputs,atol", KERNEL_PAIRS, ids=[p[0] for p in KERNEL_PAIRS])
def test_kernel_float_formula_equals_its_array_twin(name, single, batch, inputs, atol):
    cols = inputs()
    out = batch(*cols)
    out = (out,) if isinstance(out, np.ndarray) else tuple(out)
    for i in range(len(cols[0])):
        items = [float(c[i]) for c in cols]
        s = single(*items)
        s = (s,) if isinstance(s, float) else tuple(s)
        assert all(type(v) is float for v in s), (
            name,
            i,
            [type(v) for v in s],
        )  # the float path stayed on floats
        assert_close_ulps(s, [b[i] for b in out], atol=atol, msg=f"{name}, item {i}: {items}")


def test_the_ulp_comparison_passes_rounding_and_fails_a_real_difference():
    """The control for the two tests above: a few ulps pass, a formula that differs does not."""
    x = np.array([PI, 1.0, 1e-3, 0.0])
    assert_close_ulps(x + 2 * np.spacing(x), x)  # two ulps: rounding
    with pytest.raises(AssertionError, match="ulps"):
        assert_close_ulps(x * (1 + 1e-13), x)  # ~450 ulps: another formula
    with pytest.raises(AssertionError):
        assert_close_ulps([np.nan], [0.0])  # NaN never passes
