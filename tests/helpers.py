"""Shared assertions for the rotlib tests.

Quaternions are compared up to sign (``q`` and ``-q`` are the same rotation);
rotation matrices entry-wise. Import as ``from helpers import assert_quat_close``
(``tests/`` is on ``sys.path`` through ``tests/conftest.py`` or pytest's rootdir
insertion).
"""

from __future__ import annotations

import numpy as np


def _as_array(x):
    return np.asarray(x, dtype=float)


def assert_quat_close(q1, q2, atol: float = 1e-9, normalize: bool = False, msg: str = "") -> None:
    """Assert that quaternions (..., 4) are equal up to sign, per quaternion, within ``atol`` (max-abs).

    With ``normalize=True`` both are scaled to unit norm first (compare rotations,
    not quaternions).
    """
    a, b = np.broadcast_arrays(_as_array(q1), _as_array(q2))
    assert a.shape[-1:] == (4,), f"expected quaternions (..., 4), got {a.shape}"
    if normalize:
        a = a / np.linalg.norm(a, axis=-1, keepdims=True)
        b = b / np.linalg.norm(b, axis=-1, keepdims=True)
    err = np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))
    worst = int(np.argmax(err)) if err.ndim else 0
    if not np.all(err <= atol):
        fa, fb = a.reshape(-1, 4)[worst], b.reshape(-1, 4)[worst]
        raise AssertionError(
            f"quaternions differ (up to sign) by {float(np.max(err)):.3g} > atol={atol:g} "
            f"at flat index {worst}: {fa.tolist()} vs {fb.tolist()} {msg}"
        )


def assert_rot_close(R1, R2, atol: float = 1e-9, msg: str = "") -> None:
    """Assert that (..., 3, 3) (or (..., 4, 4)) matrices agree entry-wise within ``atol``."""
    a, b = np.broadcast_arrays(_as_array(R1), _as_array(R2))
    assert a.shape[-2:] in ((3, 3), (4, 4)), f"expected matrices (..., 3, 3), got {a.shape}"
    err = np.abs(a - b).max(axis=(-2, -1))
    if not np.all(err <= atol):
        worst = int(np.argmax(err)) if err.ndim else 0
        n = a.shape[-1]
        raise AssertionError(
            f"matrices differ by {float(np.max(err)):.3g} > atol={atol:g} at flat index {worst}:\n"
            f"{a.reshape(-1, n, n)[worst]}\nvs\n{b.reshape(-1, n, n)[worst]} {msg}"
        )


#: Machine epsilon of float64: one ulp at 1.0.
EPS = float(np.finfo(float).eps)


def assert_close_ulps(actual, expected, ulps: float = 8, atol: float = 0.0, msg: str = "") -> None:
    """Assert ``|actual - expected| <= max(atol, ulps * eps * max(1, |expected|))`` entry-wise.

    What two evaluations of one formula can promise on any CPU: equal to a few units in the last
    place, scaled by the magnitude (numpy's SIMD kernels for sin, cos, hypot and sqrt may differ
    from ``math``'s by an ulp or two, and which kernels run depends on the processor). ``atol`` is
    a floor for results that pass through a cancellation (a difference of nearly equal terms).
    """
    a, b = np.broadcast_arrays(_as_array(actual), _as_array(expected))
    tol = np.maximum(atol, ulps * EPS * np.maximum(1.0, np.abs(b)))
    err = np.abs(a - b)
    bad = ~(err <= tol)
    if np.any(bad):
        worst = np.unravel_index(int(np.argmax(np.where(bad, err / tol, 0))), err.shape) if err.ndim else ()
        raise AssertionError(
            f"differ by {float(err[worst]):.3g} > {float(tol[worst]):.3g} "
            f"({ulps:g} ulps scaled by the magnitude"
            f"{f', atol {atol:g}' if atol else ''}) at index {tuple(int(i) for i in worst)}: "
            f"{float(a[worst])!r} vs {float(b[worst])!r} {msg}"
        )


def assert_is_rotation(R, atol: float = 1e-9) -> None:
    """Assert that (..., 3, 3) matrices are orthonormal with det = +1."""
    a = _as_array(R)
    err = np.abs(np.swapaxes(a, -1, -2) @ a - np.eye(3)).max()
    assert err <= atol, f"not orthonormal: max |R^T R - I| = {err:.3g}"
    det = np.linalg.det(a)
    assert np.all(np.abs(det - 1) <= atol), f"det != 1: {det}"


def _renderings(x):
    """The ways a number could be written in a message: 0.7071, 0.707, 0.71, 45, 45.0, 45.00 ..."""
    x = float(x)
    out = {repr(x), f"{x:g}"}
    for d in (2, 3, 4, 6):
        out.add(f"{x:.{d}f}")
    if x == int(x):
        out |= {str(int(x)), f"{int(x)}.0"}
    return out


def assert_no_leak(feedback, expected, msg: str = "") -> None:
    """Assert that a wrong answer's feedback does not give the expected answer away.

    Numbers: no entry of ``expected`` with |x| not in {0, 1} (those show up in any
    text) may appear as a number in the message, in any of the usual roundings.
    Strings: the expected option may not appear as a word.
    """
    import re

    assert not feedback, f"expected a wrong-answer feedback, got a pass: {feedback!r} {msg}"
    text = feedback.message
    if isinstance(expected, str):
        assert not re.search(rf"(?<![\w-]){re.escape(expected)}(?![\w-])", text, re.IGNORECASE), (
            f"the feedback names the right option {expected!r}: {text!r} {msg}"
        )
        return
    values = np.ravel(np.asarray(expected, dtype=float))
    numbers = set(re.findall(r"-?\d+(?:\.\d+)?", text))
    for v in values:
        if abs(abs(v) - 1) < 1e-12 or abs(v) < 1e-12:
            continue
        hit = _renderings(v) & numbers
        assert not hit, f"the feedback shows the expected value {v} as {sorted(hit)}: {text!r} {msg}"


# ---------------------------------------------------------------------- inputs and independent references


def unit(v) -> np.ndarray:
    """``v`` (..., k) scaled to unit length along its last axis."""
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def random_quats(n: int, rng=None) -> np.ndarray:
    """``n`` random unit quaternions (n, 4), normalized Gaussians (uniform on S^3); ``rng`` a Generator
    or a seed."""
    return unit(np.random.default_rng(rng).standard_normal((n, 4)))


def scipy_quats(n: int, seed) -> np.ndarray:
    """``n`` uniformly random unit quaternions from scipy (an independent sampler), scalar first."""
    from scipy.spatial.transform import Rotation

    return Rotation.random(n, random_state=seed).as_quat(scalar_first=True)


def scipy_matrix(q) -> np.ndarray:
    """scipy's rotation matrix of the scalar-first quaternions ``q`` (..., 4): the independent oracle."""
    from scipy.spatial.transform import Rotation

    q = np.asarray(q, dtype=float)
    return Rotation.from_quat(q.reshape(-1, 4), scalar_first=True).as_matrix().reshape(q.shape[:-1] + (3, 3))


def hat(v) -> np.ndarray:
    """The cross-product matrix ``[v]_x`` of one 3-vector: ``hat(v) @ p == np.cross(v, p)``."""
    x, y, z = v
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def aa_quat(axis, angle) -> np.ndarray:
    """The quaternion [cos(θ/2), sin(θ/2) r] of a turn by ``angle`` about ``axis``, built by hand
    (not by rotlib)."""
    axis = unit(axis)
    angle = np.asarray(angle, dtype=float)[..., None]
    vec = np.sin(angle / 2) * axis
    w = np.broadcast_to(np.cos(angle / 2), vec.shape[:-1] + (1,))
    return np.concatenate([w, vec], axis=-1)


def perpendicular(axis, beta) -> np.ndarray:
    """A unit vector perpendicular to ``axis`` at angle ``beta`` around it."""
    axis = unit(axis)
    helper = np.where(np.abs(axis[..., :1]) < 0.9, [1.0, 0, 0], [0, 1.0, 0])
    e1 = unit(np.cross(axis, helper))
    e2 = np.cross(axis, e1)
    beta = np.asarray(beta, dtype=float)[..., None]
    return np.cos(beta) * e1 + np.sin(beta) * e2


def swing_twist_quat(axis, swing_angle, beta, twist):
    """(swing ⊗ twist, swing, twist): a swing by ``swing_angle`` about the perpendicular axis at ``beta``
    after a twist by ``twist`` about ``axis``, built by hand (the Hamilton product written out, not
    rotlib's)."""
    s = aa_quat(perpendicular(axis, beta), swing_angle)
    t = aa_quat(axis, twist)
    s, t = np.broadcast_arrays(s, t)
    w1, v1, w2, v2 = s[..., :1], s[..., 1:], t[..., :1], t[..., 1:]
    q = np.concatenate(
        [w1 * w2 - np.sum(v1 * v2, -1, keepdims=True), w1 * v2 + w2 * v1 + np.cross(v1, v2)], -1
    )
    return q, s, t


def rot_dist(q, r) -> np.ndarray:
    """The rotation angle between quaternions q and r (sign-blind), stable near 0 (unlike 2 acos|q·r|)."""
    q, r = unit(q), unit(r)
    s = np.where(np.sum(q * r, axis=-1) < 0, -1.0, 1.0)[..., None]
    # |q - r| / |q + r| = tan(angle / 4) for unit quaternions
    return 4 * np.arctan2(np.linalg.norm(q - s * r, axis=-1), np.linalg.norm(q + s * r, axis=-1))


def keyframes(k: int = 6, seed=4) -> np.ndarray:
    """``k`` animation keyframes (k, 4) a moderate step apart: each one a random turn (|v| ~ 0.8) after
    the last, composed by scipy."""
    from scipy.spatial.transform import Rotation

    steps = Rotation.from_rotvec(np.random.default_rng(seed).normal(scale=0.8, size=(k, 3)))
    keys = [steps[0]]
    for s in steps[1:]:
        keys.append(s * keys[-1])
    return np.array([r.as_quat(scalar_first=True) for r in keys])
