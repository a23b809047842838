"""Rotation matrix, platform and base points, leg frames (paper, section 2.1).

The platform's reference point is its vertex C1, whose position is
P = [x, y, z]; the platform triangle is given in the moving frame by V_i and
placed in the world by C_i = R V_i + P (paper, Eq. (11)).
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design

__all__ = [
    "rotation_matrix", "leg_frame", "base_points", "platform_points",
    "vertices", "vertices_in_leg_frames", "quaternion_from_matrix",
]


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
    if len(q) != 4:
        raise ValueError(f"a quaternion has four components (q1, q2, q3, q4), got {len(q)}")
    q1, q2, q3, q4 = q
    rows = [
        [2*q1**2 + 2*q2**2 - 1, -2*q1*q4 + 2*q2*q3, 2*q1*q3 + 2*q2*q4],
        [2*q1*q4 + 2*q2*q3, 2*q1**2 + 2*q3**2 - 1, -2*q1*q2 + 2*q3*q4],
        [-2*q1*q3 + 2*q2*q4, 2*q1*q2 + 2*q3*q4, 2*q1**2 + 2*q4**2 - 1],
    ]
    if any(isinstance(c, sp.Basic) for c in q):
        return sp.Matrix(rows)
    arrays = [[np.asarray(e, dtype=float) for e in row] for row in rows]
    shape = np.broadcast_shapes(*(a.shape for row in arrays for a in row))
    out = np.empty(shape + (3, 3))
    for i in range(3):
        for j in range(3):
            out[..., i, j] = arrays[i][j]
    return out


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
    if leg not in (1, 2, 3):
        raise ValueError(f"leg must be 1, 2 or 3, got {leg!r}")
    t = design.leg_angles[leg - 1]
    return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])


def base_points(design: Design) -> list:
    """The leg origins A_i on the base (paper, Eqs. (1)-(3)), for drawings.

    Examples
    --------
    >>> from ppps import paper_design
    >>> base_points(paper_design())[1].T
    Matrix([[-1, sqrt(3), 0]])
    """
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
    e = design.edge
    h = sp.sqrt(3) / 2
    return [sp.Matrix([0, 0, 0]), sp.Matrix([-h * e, e / 2, 0]), sp.Matrix([-h * e, -e / 2, 0])]


def vertices(design: Design, pose=None) -> list:
    """World coordinates C_i = R V_i + P of the platform vertices (paper, Eq. (11)).

    Parameters
    ----------
    pose : dict, optional
        Values for some of ``x, y, z, q1..q4`` (keys are symbols or names);
        omitted ones stay symbolic.
    """
    R = rotation_matrix(S.quaternion)
    P = sp.Matrix(S.position)
    points = [R * V + P for V in platform_points(design)]
    if pose:
        subs = {S.by_name(str(k)): v for k, v in pose.items()}
        points = [p.subs(subs) for p in points]
    return points


def vertices_in_leg_frames(design: Design) -> list:
    """The coordinates of each C_i in its own leg frame, as functions of the pose.

    Entry i is the column [rho_ix, rho_iy, rho_iz] that leg i must reach:
    ``leg_frame(design, i).T * (R V_i + P)``, expanded.
    """
    return [
        (leg_frame(design, i).T * C).applyfunc(sp.expand)
        for i, C in zip((1, 2, 3), vertices(design))
    ]


def quaternion_from_matrix(R) -> np.ndarray:
    """The scalar-first unit quaternion, with q1 >= 0, of a numeric rotation matrix.

    The inverse of :func:`rotation_matrix` (for q and -q alike).

    Examples
    --------
    >>> quaternion_from_matrix(rotation_matrix((0.6, 0.0, 0.8, 0.0)))
    array([0.6, 0. , 0.8, 0. ])
    """
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise ValueError(f"a rotation matrix has shape (3, 3), got {R.shape}")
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
