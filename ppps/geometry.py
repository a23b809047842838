"""Rotation matrix, platform and base points, leg frames (paper, section 2.1).

The platform's reference point is its vertex C1, whose position is
P = [x, y, z]; the platform triangle is given in the moving frame by V_i and
placed in the world by C_i = R V_i + P (paper, Eq. (11)).
"""
from __future__ import annotations

import math
import numbers

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, require_design

#: Largest accepted entry of |R^T R - I| for a numeric rotation matrix.
ROTATION_TOLERANCE = 1e-6

__all__ = [
    "rotation_matrix", "leg_frame", "base_points", "platform_points",
    "vertices", "vertices_in_leg_frames", "quaternion_from_matrix", "leg_direction", "numeric_value",
    "platform_edge_lengths", "placement_defects", "double_cover", "axis_angle",
]


def numeric_value(design: Design, expr):
    """A design expression (exact, possibly in the field generator gamma_N) as a float.

    Examples
    --------
    >>> from ppps import Design
    >>> round(numeric_value(Design(leg_angles_deg=(0, 100, -130)), leg_direction(
    ...     Design(leg_angles_deg=(0, 100, -130)), 2)[0]), 12)
    -0.173648177667
    """
    return float(design.field.numeric(expr))


def rotation_matrix(q):
    """The rotation matrix of a scalar-first quaternion (paper, Eq. (10)).

    Parameters
    ----------
    q : sequence of four entries (q1, q2, q3, q4)
        q1 is the scalar part.  SymPy entries give a SymPy ``Matrix``;
        numeric entries (scalars or NumPy arrays of one shape) give a NumPy
        array of shape ``(..., 3, 3)``.

    Notes
    -----
    The matrix is orthogonal with determinant one exactly when
    q1**2 + q2**2 + q3**2 + q4**2 = 1; :mod:`ppps.algebra` proves it.

    Examples
    --------
    >>> rotation_matrix((1, 0, 0, 0))
    array([[1., 0., 0.],
           [0., 1., 0.],
           [0., 0., 1.]])
    >>> rotation_matrix(S.quaternion)[0, 1]
    -2*q1*q4 + 2*q2*q3
    """
    if isinstance(q, (str, bytes)) or not hasattr(q, "__len__"):
        raise TypeError(f"a quaternion is a sequence of four components (q1, q2, q3, q4), got {type(q).__name__}")
    if len(q) != 4:
        raise ValueError(f"a quaternion has four components (q1, q2, q3, q4), got {len(q)}")
    if not any(isinstance(c, sp.Basic) for c in q):
        q = _numeric_components(q)
    q1, q2, q3, q4 = q
    rows = [
        [2*q1**2 + 2*q2**2 - 1, -2*q1*q4 + 2*q2*q3, 2*q1*q3 + 2*q2*q4],
        [2*q1*q4 + 2*q2*q3, 2*q1**2 + 2*q3**2 - 1, -2*q1*q2 + 2*q3*q4],
        [-2*q1*q3 + 2*q2*q4, 2*q1*q2 + 2*q3*q4, 2*q1**2 + 2*q4**2 - 1],
    ]
    if any(isinstance(c, sp.Basic) for c in q):
        return sp.Matrix(rows)
    arrays = [[np.asarray(e, dtype=float) for e in row] for row in rows]
    shape = np.broadcast_shapes(*(c.shape for c in q))
    out = np.empty(shape + (3, 3))
    for i in range(3):
        for j in range(3):
            out[..., i, j] = arrays[i][j]
    return out


def _numeric_components(q) -> list:
    """The four components as float arrays of one broadcast shape, or a clear error."""
    out = []
    for name, c in zip(("q1", "q2", "q3", "q4"), q):
        if isinstance(c, (str, bytes)) or c is None:
            raise TypeError(f"quaternion component {name} must be a number or a SymPy expression, got {c!r}")
        try:
            a = np.asarray(c, dtype=float)
        except (TypeError, ValueError):
            raise TypeError(f"quaternion component {name} must be a real number or array, got {c!r}") from None
        if not np.all(np.isfinite(a)):
            raise ValueError(f"quaternion component {name} must be finite, got {c!r}")
        out.append(a)
    try:
        np.broadcast_shapes(*(a.shape for a in out))
    except ValueError:
        raise ValueError("quaternion components must have one shape (or broadcast to one), got shapes "
                         + ", ".join(str(a.shape) for a in out)) from None
    return out


def _leg_number(leg) -> int:
    if isinstance(leg, bool) or not isinstance(leg, numbers.Integral) or leg not in (1, 2, 3):
        raise ValueError(f"leg must be 1, 2 or 3, got {leg!r}")
    return int(leg)


def leg_frame(design: Design, leg: int) -> sp.Matrix:
    """Rotation about z from leg ``leg``'s frame (1, 2 or 3) to the world frame.

    A point with leg-frame coordinates rho_i = [rho_ix, rho_iy, rho_iz] is at
    ``leg_frame(design, i) * rho_i`` in the world (paper, Eqs. (4)-(6)).

    Examples
    --------
    >>> from ppps import paper_design
    >>> leg_frame(paper_design(), 2)
    Matrix([
    [     -1/2, -sqrt(3)/2, 0],
    [sqrt(3)/2,       -1/2, 0],
    [        0,          0, 1]])
    """
    require_design(design)
    leg = _leg_number(leg)
    return frame_matrix(*leg_direction(design, leg))


def frame_matrix(c, s) -> sp.Matrix:
    """The rotation about z with cosine ``c`` and sine ``s`` (a leg frame, paper Eqs. (4)-(6))."""
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def leg_direction(design: Design, leg: int) -> tuple:
    """(cos theta_i, sin theta_i) of leg ``leg``'s frame angle, exact in the design's number field.

    Radicals when every angle is a multiple of 15 degrees, otherwise polynomials in
    the design constant gamma_N (:mod:`ppps.numberfield`).

    Examples
    --------
    >>> from ppps import Design
    >>> leg_direction(Design(leg_angles_deg=(0, 135, -135)), 2)
    (-sqrt(2)/2, sqrt(2)/2)
    """
    require_design(design)
    angle = design.leg_angles_deg[_leg_number(leg) - 1]
    K = design.field
    return K.cos(angle), K.sin(angle)


def base_points(design: Design) -> list:
    """The leg origins A_i on the base (paper, Eqs. (1)-(3)), for drawings.

    Examples
    --------
    >>> from ppps import paper_design
    >>> base_points(paper_design())[1].T
    Matrix([[-1, sqrt(3), 0]])
    """
    require_design(design)
    return [leg_frame(design, i) * sp.Matrix([design.base_radius, 0, 0]) for i in (1, 2, 3)]


def platform_points(design: Design) -> list:
    """The platform vertices V_i in the moving frame (paper, Eqs. (7)-(9)).

    The triangle is equilateral with edge ``design.edge``; V1 is the origin
    of the moving frame.

    Examples
    --------
    >>> from ppps import paper_design
    >>> platform_points(paper_design())[1].T
    Matrix([[-sqrt(3)/2, 1/2, 0]])
    """
    e = require_design(design).edge
    h = design.field.sqrt3 / 2
    return [sp.Matrix([0, 0, 0]), sp.Matrix([-h * e, e / 2, 0]), sp.Matrix([-h * e, -e / 2, 0])]


def vertices(design: Design, pose=None) -> list:
    """World coordinates C_i = R V_i + P of the platform vertices (paper, Eq. (11)).

    Parameters
    ----------
    pose : dict, optional
        Values for some of ``x, y, z, q1..q4`` (keys are symbols or names);
        omitted ones stay symbolic.

    Raises
    ------
    TypeError
        If ``design`` is not a :class:`~ppps.Design`, ``pose`` not a mapping or a value not a
        number or SymPy expression.
    ValueError
        On a key that is not a pose variable, or a value that is not finite.
    """
    R = rotation_matrix(S.quaternion)
    P = sp.Matrix(S.position)
    points = [R * V + P for V in platform_points(design)]
    if pose:
        points = [p.subs(_pose_substitution(pose)) for p in points]
    return points


def _pose_substitution(pose) -> dict:
    """``{symbol: value}`` for a partial pose, checked."""
    if not hasattr(pose, "items"):
        raise TypeError(f"pose must be a dict of pose values (keys x, y, z, q1..q4), got {type(pose).__name__}")
    names = [str(s) for s in S.pose]
    subs = {}
    for k, v in pose.items():
        if str(k) not in names:
            raise ValueError(f"pose keys are {', '.join(names)}; got {k!r}")
        if isinstance(v, bool) or not isinstance(v, (numbers.Real, sp.Basic)):
            raise TypeError(f"pose[{str(k)!r}] must be a real number or SymPy expression, got {v!r}")
        if isinstance(v, numbers.Real) and not math.isfinite(v) or isinstance(v, sp.Basic) and v.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
            raise ValueError(f"pose[{str(k)!r}] must be finite, got {v!r}")
        subs[S.by_name(str(k))] = v
    return subs


def vertices_in_leg_frames(design: Design) -> list:
    """The coordinates of each C_i in its own leg frame, as functions of the pose (the paper's Eqs. (4)-(6)).

    Entry i is the column [rho_ix, rho_iy, rho_iz] that leg i must reach:
    ``leg_frame(design, i).T * (R V_i + P)``, expanded.
    """
    require_design(design)
    frames = [leg_frame(design, i) for i in (1, 2, 3)]
    return vertices_in_frames(frames, platform_points(design), design.field.reduce)


def vertices_in_frames(frames, points, reduce=sp.expand) -> list:
    """[frame_i^T (R V_i + P)] for given leg frames and platform points (symbolic layouts too)."""
    R = rotation_matrix(S.quaternion)
    P = sp.Matrix(S.position)
    return [(F.T * (R * V + P)).applyfunc(reduce) for F, V in zip(frames, points)]


def quaternion_from_matrix(R) -> np.ndarray:
    """The scalar-first unit quaternion, with q1 >= 0, of a numeric rotation matrix.

    The inverse of :func:`rotation_matrix` (for q and -q alike).

    Examples
    --------
    >>> quaternion_from_matrix(rotation_matrix((0.6, 0.0, 0.8, 0.0)))
    array([0.6, 0. , 0.8, 0. ])
    """
    try:
        R = np.asarray(R, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"R must be a numeric 3 x 3 rotation matrix, got {type(R).__name__}") from None
    if R.shape != (3, 3):
        raise ValueError(f"a rotation matrix has shape (3, 3), got {R.shape}")
    if not np.all(np.isfinite(R)):
        raise ValueError("a rotation matrix must have finite entries")
    defect = float(np.abs(R.T @ R - np.eye(3)).max())
    if defect > ROTATION_TOLERANCE or np.linalg.det(R) < 0:
        raise ValueError(f"R is not a rotation matrix: max |R^T R - I| = {defect:.3g} "
                         f"(allowed {ROTATION_TOLERANCE}), det R = {np.linalg.det(R):.6g}")
    # Shepperd's method: take the largest of the four squared components first.
    t = np.array([1 + R[0, 0] + R[1, 1] + R[2, 2], 1 + R[0, 0] - R[1, 1] - R[2, 2],
                  1 - R[0, 0] + R[1, 1] - R[2, 2], 1 - R[0, 0] - R[1, 1] + R[2, 2]])
    k = int(np.argmax(t))
    r = np.sqrt(t[k]) / 2
    if k == 0:
        q = [r, (R[2, 1] - R[1, 2]) / (4 * r), (R[0, 2] - R[2, 0]) / (4 * r), (R[1, 0] - R[0, 1]) / (4 * r)]
    elif k == 1:
        q = [(R[2, 1] - R[1, 2]) / (4 * r), r, (R[0, 1] + R[1, 0]) / (4 * r), (R[0, 2] + R[2, 0]) / (4 * r)]
    elif k == 2:
        q = [(R[0, 2] - R[2, 0]) / (4 * r), (R[0, 1] + R[1, 0]) / (4 * r), r, (R[1, 2] + R[2, 1]) / (4 * r)]
    else:
        q = [(R[1, 0] - R[0, 1]) / (4 * r), (R[0, 2] + R[2, 0]) / (4 * r), (R[1, 2] + R[2, 1]) / (4 * r), r]
    q = np.array(q)
    if q[0] < 0 or (q[0] == 0 and q[np.nonzero(q)[0][0]] < 0):
        q = -q
    return q + 0.0


_PAIRS = ((0, 1), (0, 2), (1, 2))


def platform_edge_lengths(design: Design) -> list:
    """The exact lengths ``|V1V2|``, ``|V1V3|``, ``|V2V3|`` of the platform triangle (paper, Eqs. (7)-(9)).

    Examples
    --------
    >>> from ppps import Design
    >>> platform_edge_lengths(Design(leg_angles_deg=(0, 100, -130), edge=sp.Rational(3, 2)))
    [3/2, 3/2, 3/2]
    """
    K = require_design(design).field
    V = platform_points(design)
    return [sp.sqrt(K.from_generator(K.to_generator(((V[i] - V[j]).T * (V[i] - V[j]))[0]))) for i, j in _PAIRS]


def placement_defects(design: Design) -> tuple:
    """What keeps the placement C_i = R V_i + P (paper, Eq. (11)) from being rigid, exactly.

    Returns ``(edges, round_trip)``: the three squared edges ``|C_i - C_j|^2`` minus e^2 reduced modulo
    the unit norm and the design's field, and for each leg the column
    leg_frame_i [coordinates of C_i in leg frame i] - C_i reduced in the field.  All zero for every
    design: the placed triangle keeps its edges and its vertices round-trip through the leg frames.

    Examples
    --------
    >>> from ppps import paper_design
    >>> edges, round_trip = placement_defects(paper_design())
    >>> edges, [list(m) for m in round_trip]
    ([0, 0, 0], [[0, 0, 0], [0, 0, 0], [0, 0, 0]])
    """
    from .algebra import reduce_unit_norm
    K = require_design(design).field
    C = vertices(design)
    edges = [K.reduce(K.to_generator(reduce_unit_norm(((C[i] - C[j]).T * (C[i] - C[j]))[0] - design.edge**2)))
             for i, j in _PAIRS]
    legs = vertices_in_leg_frames(design)
    round_trip = [(leg_frame(design, i) * legs[i - 1] - C[i - 1]).applyfunc(lambda v: K.reduce(K.to_generator(v)))
                  for i in (1, 2, 3)]
    return edges, round_trip


def double_cover(half_turn=(0.0, 0.6, 0.8, 0.0)) -> tuple:
    """(R(q) - R(-q) expands to zero, R(q) = R(-q) numerically at the half-turn ``half_turn``).

    The quaternions q and -q give one rotation: the sign rule q1 >= 0 of the paper picks one of
    them wherever q1 > 0, but not on q1 = 0 (the half-turns), where both satisfy it.

    Examples
    --------
    >>> double_cover()
    (True, True)
    """
    R = rotation_matrix(S.quaternion)
    R_minus = rotation_matrix(tuple(-s for s in S.quaternion))
    symbolic = all(sp.expand(e) == 0 for e in R - R_minus)
    numeric = bool(np.allclose(rotation_matrix(half_turn), rotation_matrix(tuple(-v for v in half_turn))))
    return symbolic, numeric


def axis_angle(q) -> tuple:
    """The rotation of a unit quaternion ``(q1, q2, q3, q4)`` as its angle in degrees, in ``[0, 180]``, and its unit
    axis, exactly (SymPy).  ``q`` and ``-q`` give the same answer: the sign is taken with ``q1 >= 0``, and for a
    half-turn (``q1 = 0``) with the axis's first nonzero coordinate positive.  The identity has angle 0 and no axis.

    Examples
    --------
    >>> axis_angle((0, 0, 0, -1)), axis_angle((-1, 0, 0, 0))
    ((180, (0, 0, 1)), (0, None))
    >>> axis_angle((sp.Rational(1, 2), 0, 0, -sp.sqrt(3) / 2))
    (120, (0, 0, -1))
    """
    q1, v = sp.nsimplify(q[0]), [sp.nsimplify(c) for c in q[1:]]
    if all(c == 0 for c in v):
        return 0, None
    first = next(c for c in v if c != 0)
    if q1 < 0 or (q1 == 0 and first < 0):
        q1, v = -q1, [-c for c in v]
    norm = sp.sqrt(sum(c**2 for c in v))
    return sp.simplify(sp.deg(2 * sp.acos(q1))), tuple(sp.simplify(c / norm) for c in v)

