"""Constraint equations and inverse kinematics (paper, section 2.1, Eqs. (12)-(17)).

Each platform vertex C_i, written in leg i's frame, must equal the leg's joint
vector [rho_ix, rho_iy, rho_iz].  The y and z components involve only the
actuated joints and give the six constraint equations; the x components give
the passive joints.
"""
from __future__ import annotations

import functools
import math
import numbers

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, require_design
from .geometry import leg_frame, platform_points, rotation_matrix, vertices_in_leg_frames

__all__ = [
    "UNIT_TOLERANCE", "constraint_equations", "constraint_equations_from", "passive_joint_expressions",
    "inverse_kinematics", "home_pose", "validate_pose", "validate_real_mapping", "random_poses", "constraint_residuals",
    "base_radius_independent", "home_joints", "inverse_kinematics_errors",
]

#: Largest accepted deviation ``| |q|^2 - 1 |`` for a numeric pose.
UNIT_TOLERANCE = 1e-9

_POSE_KEYS = tuple(str(s) for s in S.pose)


def constraint_equations(design: Design) -> list:
    """The six constraint equations, each an expression equal to zero (Eqs. (12)-(17)).

    Derived from C_i = R V_i + P written in the leg frames: entry ``2(i-1)``
    is ``rho_iy - (y component)``, entry ``2(i-1)+1`` is ``rho_iz - (z component)``,
    for legs i = 1, 2, 3, the paper's order.

    Examples
    --------
    >>> from ppps import paper_design
    >>> constraint_equations(paper_design())[:2]
    [rho1y - y, rho1z - z]
    """
    return list(_constraint_equations(require_design(design)))


@functools.lru_cache(maxsize=None)
def _constraint_equations(design: Design) -> tuple:
    return tuple(constraint_equations_from(vertices_in_leg_frames(design)))


def constraint_equations_from(legs) -> list:
    """rho_iy - (C_i)_y and rho_iz - (C_i)_z for the vertices C_i written in their leg frames (the form of Eqs. (12)-(17))."""
    eqs = []
    for i, c in zip((1, 2, 3), legs):
        eqs.append(sp.expand(S.rho[i]["y"] - c[1]))
        eqs.append(sp.expand(S.rho[i]["z"] - c[2]))
    return eqs


def passive_joint_expressions(design: Design) -> dict:
    """The passive joints rho_ix as functions of the pose (x components in the leg frames).

    Examples
    --------
    >>> from ppps import paper_design
    >>> passive_joint_expressions(paper_design())[S.rho1x]
    x
    """
    return {S.rho[i]["x"]: c[0] for i, c in zip((1, 2, 3), vertices_in_leg_frames(require_design(design)))}


@functools.lru_cache(maxsize=None)
def _joint_function(design: Design):
    legs = vertices_in_leg_frames(design)
    exprs = [design.field.numeric(legs[i][k]) for i in range(3) for k in range(3)]
    return sp.lambdify(S.pose, exprs, "numpy")


def validate_real_mapping(values, names, what: str, label: str) -> dict:
    """Check a mapping of exactly ``names`` to finite real numbers; return ``{name: float}``.

    ``what`` names the mapping in messages ("a pose"), ``label`` prefixes a
    bad entry ("pose['x']").

    Raises
    ------
    TypeError
        If ``values`` is not a mapping or a value is not a real number.
    ValueError
        On missing or unknown keys, or non-finite values.
    """
    if not hasattr(values, "keys"):
        raise TypeError(f"{what} is a dict with keys {', '.join(names)}; got {type(values).__name__}")
    given = {str(k): v for k, v in values.items()}
    missing = [k for k in names if k not in given]
    unknown = [k for k in given if k not in names]
    if missing or unknown:
        raise ValueError(
            f"{what}: exactly the keys " + ", ".join(names) + " are expected"
            + (f"; missing: {', '.join(missing)}" if missing else "")
            + (f"; unknown: {', '.join(unknown)}" if unknown else ""))
    out = {}
    for k in names:
        v = given[k]
        if isinstance(v, bool) or not isinstance(v, (numbers.Real, sp.Basic, np.floating, np.integer)):
            raise TypeError(f"{label}[{k!r}] must be a real number, got {v!r}")
        try:
            f = float(v)
        except TypeError:
            raise TypeError(f"{label}[{k!r}] must be a real number, got {v!r}") from None
        if not math.isfinite(f):
            raise ValueError(f"{label}[{k!r}] must be finite, got {v!r}")
        out[k] = f
    return out


def validate_pose(pose) -> dict:
    """Check a numeric pose and return it as ``{name: float}``.

    Raises
    ------
    TypeError
        If ``pose`` is not a mapping.
    ValueError
        On a missing or unknown key, a non-real or non-finite value, or a
        quaternion whose squared norm differs from one by more than
        :data:`UNIT_TOLERANCE`.
    """
    out = validate_real_mapping(pose, _POSE_KEYS, "a pose", "pose")
    norm2 = sum(out[k] ** 2 for k in ("q1", "q2", "q3", "q4"))
    if abs(norm2 - 1) > UNIT_TOLERANCE:
        raise ValueError(
            f"the quaternion (q1, q2, q3, q4) must be a unit quaternion: q1^2+q2^2+q3^2+q4^2 = {norm2!r}, "
            f"allowed deviation from 1 is {UNIT_TOLERANCE}")
    return out


def inverse_kinematics(design: Design, pose) -> dict:
    """The nine joint values reaching a numeric pose.

    Parameters
    ----------
    design : Design
    pose : dict
        ``{x, y, z, q1, q2, q3, q4}`` (names or symbols as keys); the
        quaternion must be unit to within :data:`UNIT_TOLERANCE`.

    Returns
    -------
    dict
        ``{"rho1x": ..., ..., "rho3z": ...}`` as floats.

    Examples
    --------
    >>> from ppps import paper_design
    >>> ik = inverse_kinematics(paper_design(),
    ...     dict(x=3**-0.5, y=0, z=0, q1=1, q2=0, q3=0, q4=0))
    >>> [round(ik[k], 12) + 0.0 for k in ("rho1y", "rho2y", "rho3z")]
    [0.0, 0.0, 0.0]
    """
    require_design(design)
    p = validate_pose(pose)
    values = _joint_function(design)(*(p[k] for k in _POSE_KEYS))
    return {str(s): float(v) for s, v in zip(S.joints, values)}


def home_pose(design: Design) -> dict:
    """The "home" pose of the paper's Figure 1, as exact SymPy numbers.

    The platform lies in the base plane (z = 0), unrotated (q = 1), with its
    centroid on the z axis.  Its vertex C1 is then at x = edge / sqrt(3);
    for the paper's design (edge 1) this is the caption's x = 1/sqrt(3), y = z = 0.

    Examples
    --------
    >>> from ppps import paper_design
    >>> home_pose(paper_design())["x"]
    sqrt(3)/3
    """
    require_design(design)
    return {"x": sp.expand(sp.radsimp(design.edge * design.field.sqrt3 / 3)), "y": sp.Integer(0), "z": sp.Integer(0),
            "q1": sp.Integer(1), "q2": sp.Integer(0), "q3": sp.Integer(0), "q4": sp.Integer(0)}


def random_poses(rng, n: int, position_scale: float = 1.0) -> list:
    """``n`` random poses: positions uniform in a cube, orientations uniform on SO(3), q1 >= 0.

    Parameters
    ----------
    rng : numpy.random.Generator
    n : int
    position_scale : float
        Half-width of the cube for x, y, z.

    Examples
    --------
    >>> import numpy as np
    >>> p = random_poses(np.random.default_rng(0), 2)
    >>> len(p), sorted(p[0])
    (2, ['q1', 'q2', 'q3', 'q4', 'x', 'y', 'z'])
    """
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator (numpy.random.default_rng(seed)), "
                        f"got {type(rng).__name__}")
    if isinstance(n, bool) or not isinstance(n, numbers.Integral) or n < 0:
        raise ValueError(f"n must be a non-negative integer, got {n!r}")
    if (isinstance(position_scale, bool) or not isinstance(position_scale, numbers.Real)
            or not math.isfinite(position_scale) or position_scale < 0):
        raise ValueError(f"position_scale must be a finite non-negative number, got {position_scale!r}")
    poses = []
    for _ in range(n):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        if q[0] < 0:
            q = -q
        xyz = rng.uniform(-position_scale, position_scale, size=3)
        poses.append(dict(zip(_POSE_KEYS, [float(v) for v in np.concatenate([xyz, q])])))
    return poses


@functools.lru_cache(maxsize=None)
def _residual_function(design: Design):
    return sp.lambdify(S.pose + S.joints, [design.field.numeric(e) for e in _constraint_equations(design)], "numpy")


def constraint_residuals(design: Design, pose, joints) -> np.ndarray:
    """The six constraint equations (Eqs. (12)-(17)) evaluated at a numeric pose and joint values.

    All six vanish (to rounding) exactly when the joints reach the pose.

    Examples
    --------
    >>> from ppps import paper_design
    >>> d = paper_design(); pose = dict(x=0.1, y=0.2, z=0.3, q1=1, q2=0, q3=0, q4=0)
    >>> float(abs(constraint_residuals(d, pose, inverse_kinematics(d, pose))).max()) < 1e-12
    True
    """
    require_design(design)
    p = validate_pose(pose)
    j = validate_real_mapping(joints, [str(s) for s in S.joints], "joints", "joints")
    f = _residual_function(design)
    return np.array(f(*(p[k] for k in _POSE_KEYS), *(j[str(s)] for s in S.joints)), dtype=float)


def base_radius_independent(design: Design, other_radius) -> bool:
    """Whether the constraint equations (12)-(17), the passive-joint expressions and the distance
    equations are the same, term by term, for the design with its base radius replaced by ``other_radius``.

    The leg origins A_i (paper, Eqs. (1)-(3)) sit at the base radius; the passive joint rho_ix is
    measured from the base centre, so the answer is ``True`` for every design.

    Examples
    --------
    >>> from ppps import paper_design
    >>> base_radius_independent(paper_design(), 4)
    True
    """
    import dataclasses

    from .dkm import distance_equations
    moved = dataclasses.replace(require_design(design), base_radius=other_radius)
    same = lambda a, b: all(sp.expand(u - v) == 0 for u, v in zip(a, b))  # noqa: E731
    passive, passive_moved = passive_joint_expressions(design), passive_joint_expressions(moved)
    return (same(constraint_equations(design), constraint_equations(moved))
            and same([passive[k] for k in passive], [passive_moved[k] for k in passive])
            and same(distance_equations(design), distance_equations(moved)))


def home_joints(design: Design) -> dict:
    """The nine joint values at the home pose (:func:`home_pose`, the caption of the paper's Figure 1), exact.

    Keys ``"rho1x"`` ... ``"rho3z"``; values simplified radicals, or reduced polynomials in the design's
    generator gamma_N when its field has no radical form.

    Examples
    --------
    >>> from ppps import paper_design
    >>> j = home_joints(paper_design())
    >>> j["rho1x"], [j[k] for k in ("rho1y", "rho1z", "rho2y", "rho3z")]
    (sqrt(3)/3, [0, 0, 0, 0])
    """
    K = require_design(design).field
    subs = {S.by_name(k): v for k, v in home_pose(design).items()}
    values = [e.subs(subs) for leg in vertices_in_leg_frames(design) for e in leg]
    return {str(k): sp.nsimplify(sp.simplify(v)) if K.radicals else K.reduce(K.to_generator(v))
            for k, v in zip(S.joints, values)}


def inverse_kinematics_errors(design: Design, poses) -> tuple:
    """(residuals, placement_errors) of :func:`inverse_kinematics` at numeric poses.

    ``residuals[k]`` is the largest absolute value of the constraint equations (Eqs. (12)-(17)) at pose k and its joints;
    ``placement_errors`` the largest difference, per pose and leg, between the point built from the
    joints through the leg frame and R V_i + P (Eq. (11)).

    Examples
    --------
    >>> from ppps import paper_design
    >>> res, err = inverse_kinematics_errors(paper_design(), random_poses(np.random.default_rng(0), 3))
    >>> len(res), len(err), max(res + err) < 1e-12
    (3, 9, True)
    """
    K = require_design(design).field
    frames = [np.array(leg_frame(design, i).applyfunc(K.numeric).evalf(), dtype=float) for i in (1, 2, 3)]
    points = [np.array(v.applyfunc(K.numeric).evalf(), dtype=float).ravel() for v in platform_points(design)]
    residuals, placement_errors = [], []
    for pose in poses:
        joints = inverse_kinematics(design, pose)
        residuals.append(float(np.abs(constraint_residuals(design, pose, joints)).max()))
        R = rotation_matrix([pose[k] for k in ("q1", "q2", "q3", "q4")])
        P = np.array([pose["x"], pose["y"], pose["z"]])
        for i in range(3):
            from_joints = frames[i] @ np.array([joints[f"rho{i + 1}{a}"] for a in "xyz"])
            placement_errors.append(float(np.abs(from_joints - (R @ points[i] + P)).max()))
    return residuals, placement_errors
