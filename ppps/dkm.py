"""Direct kinematics: the distance equations, the univariate polynomial, a closed-form solver.

Paper, section 2.2.  Given the six actuated joints, the platform vertex C_i
can only slide along leg i's passive axis, so the three passive joints
rho_1x, rho_2x, rho_3x are fixed by the three edge lengths of the platform
(paper, Eq. (18)).  Eliminating rho_2x and rho_3x leaves one polynomial in
rho_1x (:func:`dkm_polynomial`), the route of Chen 2012 cited by the paper.

The solver :func:`direct_kinematics` does not root that polynomial: it uses a
closed form that follows from the structure of the constraint equations.  The
three heights rho_iz fix the third row of R (the tilt of the platform, up to
the sign of R33); what is left is a rotation by phi about the world z axis,
and eliminating the position (x, y) from the three horizontal constraints
leaves one equation ``a cos(phi) + b sin(phi) = d`` per tilt sign.  Hence at
most 2 x 2 = 4 assembly modes, and a self-motion exactly when a = b = d = 0.
The same formulas evaluate on NumPy arrays (:func:`count_real_solutions`).
"""
from __future__ import annotations

import functools
import math
import numbers
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import symbols as S
from .numberfield import time_budget
from .design import Design
from .geometry import leg_frame, platform_points, quaternion_from_matrix, rotation_matrix
from .kinematics import validate_real_mapping, inverse_kinematics

__all__ = ["dkm_degree",
    "distance_equations", "distance_equations_from", "leg_points_from_frames", "dkm_polynomial", "monic_quadratic_resultant",
    "DKMSolution", "direct_kinematics", "validate_actuated", "tilt_equation_coefficients",
    "count_real_solutions", "ACTUATED_NAMES", "ILL_CONDITIONED", "SelfMotionFamily", "leg_points_world", "actuated_jacobian",
    "dkm_polynomial_coefficients", "perturbation_study", "condition_growth", "same_pose", "distance_equation_check",
    "quartic_root_check", "real_root_count", "equal_height_branches", "TILT_BRANCHES",
]

#: the names of the six actuated joints, rho1y ... rho3z (the inputs of the direct kinematics)
ACTUATED_NAMES = tuple(str(s) for s in S.actuated)


def _check_design(design):
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")


# ---------------------------------------------------------------------------
# Symbolic part: Eq. (18) and the elimination
# ---------------------------------------------------------------------------
def leg_points_world(design: Design) -> list:
    """World coordinates of C_i as functions of leg i's joints (paper, Eqs. (4)-(6)).

    Examples
    --------
    >>> from ppps import paper_design
    >>> leg_points_world(paper_design())[0].T
    Matrix([[rho1x, rho1y, rho1z]])
    """
    return leg_points_from_frames([leg_frame(design, i) for i in (1, 2, 3)])


def leg_points_from_frames(frames) -> list:
    """C_i = frame_i * [rho_ix, rho_iy, rho_iz] for i = 1, 2, 3 (paper, Eqs. (4)-(6)); the frames may hold symbols."""
    return [F * sp.Matrix([S.rho[i]["x"], S.rho[i]["y"], S.rho[i]["z"]]) for F, i in zip(frames, (1, 2, 3))]


def distance_equations(design: Design) -> list:
    """The three conditions ||C_i - C_j||^2 - edge^2 = 0 (paper, Eq. (18)).

    Returned in the order (1, 2), (1, 3), (2, 3), expanded, as polynomials in
    the passive joints whose coefficients involve the actuated ones.  Each
    is a monic quadratic in each passive joint it contains (leg frames are
    orthonormal).

    Examples
    --------
    >>> from ppps import paper_design
    >>> e12, e13, e23 = distance_equations(paper_design())
    >>> sp.Poly(e12, S.rho1x).LC(), sp.Poly(e12, S.rho2x).LC()
    (1, 1)
    """
    _check_design(design)
    return list(_distance_equations(design))


@functools.lru_cache(maxsize=None)
def _distance_equations(design):
    return tuple(distance_equations_from([leg_frame(design, i) for i in (1, 2, 3)], design.edge))


def distance_equations_from(frames, edge) -> list:
    """Eq. (18) for given leg frames and edge: ||C_i - C_j||^2 - edge^2, pairs (1, 2), (1, 3), (2, 3).

    The frames may hold symbols (a symbolic layout, e.g. ``geometry.frame_matrix(c, s)``).

    Examples
    --------
    >>> from ppps.geometry import frame_matrix
    >>> c, s = sp.symbols("c s")
    >>> frames = [frame_matrix(1, 0), frame_matrix(c, s), frame_matrix(-1, 0)]
    >>> distance_equations_from(frames, 1)[1]
    rho1x**2 + 2*rho1x*rho3x + rho1y**2 + 2*rho1y*rho3y + rho1z**2 - 2*rho1z*rho3z + rho3x**2 + rho3y**2 + rho3z**2 - 1
    """
    C = leg_points_from_frames(frames)
    out = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        d = C[i] - C[j]
        out.append(sp.expand(d.dot(d) - edge**2))
    return out


def monic_quadratic_resultant(p, q, r):
    """Res_T(p, q) for p monic quadratic in T (the argument ``r``) and q any polynomial in T (SymPy Polys).

    With p = T^2 + m T + l, q is first reduced modulo p to U T + W; then
    Res_T(p, q) = W^2 - m U W + l U^2.  This avoids SymPy's general resultant,
    which is slow on these coefficients.

    Parameters
    ----------
    p, q : sympy.Poly
        Polynomials over the same generators, which include ``r``.
    r : sympy.Symbol

    Returns
    -------
    sympy.Poly
        Over the same generators, free of ``r``.

    Examples
    --------
    >>> t, u = sp.symbols("t u")
    >>> p = sp.Poly(t**2 - u, t, u); q = sp.Poly(t - 2, t, u)
    >>> monic_quadratic_resultant(p, q, t).as_expr()
    4 - u
    >>> sp.expand(sp.resultant(t**2 - u, t - 2, t))
    4 - u
    """
    if not isinstance(p, sp.Poly) or not isinstance(q, sp.Poly):
        raise TypeError("p and q must be sympy.Poly objects")
    if p.gens != q.gens or r not in p.gens:
        raise ValueError(f"p and q must share their generators, which must include {r}")
    gens = p.gens
    k = gens.index(r)
    order = (r,) + gens[:k] + gens[k + 1:]
    pr, qr = p.reorder(*order), q.reorder(*order)
    if pr.degree(r) != 2 or sp.Poly(p.as_expr(), r).LC() != 1:
        raise ValueError(f"p must be a monic quadratic in {r}")
    m, l = _split_linear(pr - sp.Poly(r**2, *order), order)
    U, W = _split_linear(qr.rem(pr), order)
    res = W**2 - m * U * W + l * U**2
    return res.reorder(*gens)


def _split_linear(poly, gens):
    """(coefficient of gens[0], constant part) of a Poly of degree <= 1 in gens[0]."""
    one, zero = {}, {}
    for monom, c in poly.terms():
        if monom[0] > 1:
            raise ValueError("reduction modulo p did not lower the degree")
        (one if monom[0] == 1 else zero)[(0,) + monom[1:]] = c
    return (sp.Poly.from_dict(one or {(0,) * len(gens): 0}, *gens, domain=poly.domain),
            sp.Poly.from_dict(zero or {(0,) * len(gens): 0}, *gens, domain=poly.domain))


@functools.lru_cache(maxsize=None)
def _dkm_resultant(design):
    """The DKM resultant in generator form: (Poly in gens, gens), before the reader's form of the coefficients."""
    K = design.field
    g = K.generator
    gens = (S.rho2x, S.rho3x, S.rho1x) + S.actuated + (g,)
    e12, e13, e23 = (sp.Poly(K.to_generator(e), *gens, domain=sp.QQ) for e in _distance_equations(design))
    modulus = sp.Poly(K.minimal_polynomial, *gens, domain=sp.QQ)

    def reduce_field(poly):
        order = (g,) + gens[:-1]
        return poly.reorder(*order).rem(modulus.reorder(*order)).reorder(*gens)
    with time_budget(design, "DKM elimination (two resultants)"):
        # eliminate rho2x from e12 and e23 (both monic quadratics in rho2x), then rho3x with e13
        r1 = reduce_field(monic_quadratic_resultant(e12, e23, S.rho2x))
        r2 = reduce_field(monic_quadratic_resultant(e13, r1, S.rho3x))
    return r2, gens


def dkm_degree(design: Design) -> int:
    """The degree in rho_1x of the univariate DKM polynomial (:func:`dkm_polynomial`), without writing
    its coefficients in the reader's form (the resultant's coefficients are reduced in the field, so a
    non-zero one is a non-zero number of the field).

    Examples
    --------
    >>> from ppps import paper_design
    >>> dkm_degree(paper_design())
    4
    """
    _check_design(design)
    r2, _ = _dkm_resultant(design)
    return r2.degree(S.rho1x)


@functools.lru_cache(maxsize=None)
def _dkm_coefficients_in_generator(design) -> tuple:
    """The DKM polynomial's coefficients in rho_1x, highest first, in the generator's form (reduced)."""
    r2, gens = _dkm_resultant(design)
    k1 = gens.index(S.rho1x)
    parts = {}
    for monom, c in r2.terms():
        parts.setdefault(monom[k1], []).append(c * sp.Mul(*(v**m for v, m in zip(gens, monom) if v != S.rho1x)))
    return tuple(sp.Add(*parts.get(k, [])) for k in range(max(parts), -1, -1))


@functools.lru_cache(maxsize=None)
def _dkm_poly(design):
    K = design.field
    coeffs = [K.from_generator(c) for c in _dkm_coefficients_in_generator(design)]
    return sp.Poly.from_list(coeffs, S.rho1x, domain=sp.EX)


def dkm_polynomial(design: Design) -> sp.Poly:
    """The univariate DKM polynomial in rho_1x (paper, section 2.2, after Eq. (18)).

    rho_2x is eliminated from the (1,2) and (2,3) distance equations, then
    rho_3x with the (1,3) one, by resultants of monic quadratics
    (:func:`monic_quadratic_resultant`).  The coefficients are polynomials in
    the six actuated joints, with coefficients in the design's number field
    (:mod:`ppps.numberfield`: radicals, or the design constant gamma_N).  Every
    assembly mode's rho_1x is a root, since the polynomial lies in the ideal
    of the distance equations.

    Returns
    -------
    sympy.Poly
        A polynomial in ``rho1x`` over the expression domain.

    Examples
    --------
    >>> from ppps import paper_design
    >>> dkm_polynomial(paper_design()).degree()
    4
    """
    _check_design(design)
    return _dkm_poly(design)



# ---------------------------------------------------------------------------
# Numeric part: the closed-form solver
# ---------------------------------------------------------------------------
#: Below this value (relative to the design's size) a, b and d count as zero.
SELF_MOTION_TOLERANCE = 1e-10
#: |R33| below this counts as a vertical platform (see tilt_equation_coefficients).
VERTICAL_SNAP = 1e-6
#: Largest accepted inverse-kinematics residual of a returned pose.
ROUND_TRIP_TOLERANCE = 1e-9
#: Condition number of the actuated Jacobian above which a DKM pose counts as ill-conditioned.
ILL_CONDITIONED = 1e8


def validate_actuated(actuated) -> dict:
    """Check six numeric actuated values and return them as ``{name: float}``.

    Raises
    ------
    TypeError
        If ``actuated`` is not a mapping or a value is not a real number.
    ValueError
        On missing or unknown keys, or non-finite values.

    Examples
    --------
    >>> validate_actuated(dict(rho1y=0, rho1z=0, rho2y=0, rho2z=0, rho3y=0, rho3z=1))["rho3z"]
    1.0
    >>> validate_actuated(dict(rho1y=0))
    Traceback (most recent call last):
    ...
    ValueError: the actuated values: exactly the keys rho1y, rho1z, rho2y, rho2z, rho3y, rho3z are expected; missing: rho1z, rho2y, rho2z, rho3y, rho3z
    """
    return validate_real_mapping(actuated, ACTUATED_NAMES, "the actuated values", "actuated")


@functools.lru_cache(maxsize=None)
def _numeric_design(design):
    """Float data of a design: V_i (3 x 3), leg angles, normals n_i, lambda, pseudo-inverses."""
    V = np.array([[float(design.field.numeric(c)) for c in v] for v in platform_points(design)])
    theta = np.array([float(t) for t in design.leg_angles])
    n = np.stack([-np.sin(theta), np.cos(theta)], axis=1)           # leg y axes in the plane
    def cross(u, v):
        return u[0] * v[1] - u[1] * v[0]
    lam = np.array([cross(n[1], n[2]), cross(n[2], n[0]), cross(n[0], n[1])])
    M = np.column_stack([V[:, 0], V[:, 1], np.ones(3)])               # heights: R31 Vx + R32 Vy + z
    return {"V": V, "theta": theta, "n": n, "lam": lam, "Minv": np.linalg.inv(M), "Npinv": np.linalg.pinv(n),
            "scale": float(design.edge)}


def _minimal_rotation(a, b):
    """Rotation taking unit vectors a to b (Rodrigues), batched on the last axis; needs a.b > -1."""
    v = np.cross(a, b)
    c = np.sum(a * b, axis=-1)[..., None, None]
    K = np.zeros(v.shape[:-1] + (3, 3))
    K[..., 0, 1], K[..., 0, 2], K[..., 1, 2] = -v[..., 2], v[..., 1], -v[..., 0]
    K[..., 1, 0], K[..., 2, 0], K[..., 2, 1] = v[..., 2], -v[..., 1], v[..., 0]
    return np.eye(3) + K + K @ K / (1 + c)


def _tilt_rotations(r3, sign):
    """A rotation R0 whose third row is r3 (batched), built without a singularity on its branch.

    ``sign`` +1 for R33 >= 0, -1 for R33 <= 0 (then R0 = diag(1, -1, -1) times the
    minimal rotation taking r3 to -e3).
    """
    e3 = np.zeros_like(r3)
    e3[..., 2] = 1.0
    if sign > 0:
        return _minimal_rotation(r3, e3)
    return np.diag([1.0, -1.0, -1.0]) @ _minimal_rotation(r3, -e3)


def tilt_equation_coefficients(design: Design, actuated: dict):
    """The DKM reduced to ``a cos(phi) + b sin(phi) = d`` on each tilt branch (vectorized).

    Parameters
    ----------
    design : Design
    actuated : dict
        ``rho1y..rho3z``: floats or NumPy arrays of one broadcastable shape.

    Returns
    -------
    dict
        ``z``, ``r3`` (third row of R, shape (..., 2, 3): branch R33 >= 0 then R33 <= 0),
        ``R0`` (..., 2, 3, 3), ``a_i``, ``b_i`` (..., 2, 3: a_i = n_i . w_i, b_i = n_i . J w_i), ``a``, ``b`` (..., 2),
        ``d`` (...), ``tilt_ok`` (...: the heights admit a real tilt).  R = Rz(phi) R0.

    Notes
    -----
    The z components of C_i = R V_i + P are linear in (R31, R32, z); with the
    horizontal components, leg i gives ``a_i cos(phi) + b_i sin(phi) + n_i . (x, y) = rho_iy``.
    The three normals n_i satisfy sum lambda_i n_i = 0, so (x, y) drops out of
    sum lambda_i (equation i), which leaves a cos(phi) + b sin(phi) = d.

    Examples
    --------
    >>> from ppps import paper_design
    >>> zero = dict.fromkeys(ACTUATED_NAMES, 0.0)
    >>> t = tilt_equation_coefficients(paper_design(), zero)
    >>> np.round(t["a"], 12) + 0.0, np.round(t["b"], 12) + 0.0, float(t["d"])
    (array([0., 0.]), array([1.5, 0. ]), 0.0)
    """
    _check_design(design)
    nd = _numeric_design(design)
    arrs = np.broadcast_arrays(*(np.asarray(actuated[k], dtype=float) for k in ACTUATED_NAMES))
    ry = np.stack([arrs[0], arrs[2], arrs[4]], axis=-1)
    rz = np.stack([arrs[1], arrs[3], arrs[5]], axis=-1)
    sol = rz @ nd["Minv"].T                       # (..., 3): R31, R32, z
    r31, r32, z = sol[..., 0], sol[..., 1], sol[..., 2]
    horiz2 = r31**2 + r32**2
    tilt_ok = horiz2 <= 1 + 1e-12
    # a platform within VERTICAL_SNAP of vertical is taken as vertical: the square root would
    # otherwise turn rounding errors of 1e-16 in the heights into errors of 1e-8 in the tilt
    r33 = np.sqrt(np.clip(1 - horiz2, 0, None))
    r33 = np.where(r33 < VERTICAL_SNAP, 0.0, r33)
    r3 = np.stack([np.stack([r31, r32, r33], -1), np.stack([r31, r32, -r33], -1)], axis=-2)
    r3 = r3 / np.linalg.norm(r3, axis=-1, keepdims=True)
    R0 = np.stack([_tilt_rotations(r3[..., 0, :], +1), _tilt_rotations(r3[..., 1, :], -1)], axis=-3)
    w = np.einsum("...bij,kj->...bki", R0, nd["V"])[..., :2]     # (..., 2, 3, 2): (R0 V_k)_xy
    Jw = np.stack([-w[..., 1], w[..., 0]], axis=-1)
    a_i = np.einsum("...bki,ki->...bk", w, nd["n"])
    b_i = np.einsum("...bki,ki->...bk", Jw, nd["n"])
    a = a_i @ nd["lam"]
    b = b_i @ nd["lam"]
    d = ry @ nd["lam"]
    return {"z": z, "r3": r3, "R0": R0, "a_i": a_i, "b_i": b_i, "a": a, "b": b, "d": d,
            "tilt_ok": tilt_ok, "rho_y": ry}


def count_real_solutions(design: Design, actuated: dict, tol: float = SELF_MOTION_TOLERANCE):
    """Number of real assembly modes, vectorized over arrays of actuated values.

    No loop over the points: the closed form of :func:`tilt_equation_coefficients`
    is evaluated on whole arrays.  A self-motion counts as -1.

    Examples
    --------
    >>> from ppps import paper_design
    >>> zero = dict.fromkeys(ACTUATED_NAMES, 0.0)
    >>> int(count_real_solutions(paper_design(), zero))
    -1
    >>> grid = dict(zero, rho1y=np.array([-2.0, 0.0, 0.5]))
    >>> count_real_solutions(paper_design(), grid)
    array([ 0, -1,  2])
    """
    t = tilt_equation_coefficients(design, actuated)
    scale = _numeric_design(design)["scale"]
    a, b, d = t["a"], t["b"], t["d"][..., None]
    r = np.hypot(a, b)
    tiny = tol * scale
    degenerate = r < tiny
    per_branch = np.where(degenerate, np.where(np.abs(d) < tiny, -1, 0),
                          np.where(np.abs(d) > r + tiny, 0, np.where(np.abs(np.abs(d) - r) <= tiny, 1, 2)))
    # vertical platform: both branches are the same rotation
    same = np.abs(t["r3"][..., 0, 2]) < 1e-12
    total = np.where(same, per_branch[..., 0], per_branch[..., 0] + per_branch[..., 1])
    total = np.where((per_branch == -1).any(axis=-1), -1, total)
    return np.where(t["tilt_ok"], total, 0).astype(int)


def _rz(phi):
    c, s = np.cos(phi), np.sin(phi)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _pose_from(R, position):
    q = quaternion_from_matrix(R)
    return {"x": float(position[0]), "y": float(position[1]), "z": float(position[2]),
            "q1": float(q[0]), "q2": float(q[1]), "q3": float(q[2]), "q4": float(q[3])}


@dataclass
class SelfMotionFamily:
    """A one-parameter family of assembly modes: R = Rz(phi) R0, phi in [0, 2 pi) (the self-motion of section 2.2, Figure 2).

    Attributes
    ----------
    R0 : ndarray (3, 3)
        The orientation at phi = 0.
    branch : str
        ``"R33 >= 0"`` or ``"R33 <= 0"`` (the latter contains the flipped platform).
    """

    design: Design
    R0: np.ndarray
    branch: str
    _a_i: np.ndarray = field(repr=False)
    _b_i: np.ndarray = field(repr=False)
    _rho_y: np.ndarray = field(repr=False)
    _z: float = field(repr=False)

    def pose(self, phi: float) -> dict:
        """The family's pose at angle phi (a rotation by phi about the world z axis)."""
        nd = _numeric_design(self.design)
        c, s = math.cos(phi), math.sin(phi)
        xy = nd["Npinv"] @ (self._rho_y - c * self._a_i - s * self._b_i)
        return _pose_from(_rz(phi) @ self.R0, (xy[0], xy[1], self._z))

    def poses(self, n: int = 12) -> list:
        """n poses evenly spaced in phi."""
        return [self.pose(2 * math.pi * k / n) for k in range(n)]


@dataclass
class DKMSolution:
    """Result of :func:`direct_kinematics` (the paper's section 2.2).

    Attributes
    ----------
    poses : list of dict
        Isolated real assembly modes (q1 >= 0), each with keys x, y, z, q1..q4.
    positive_dimensional : bool
        True when the inputs lie on a self-motion.
    families : list of SelfMotionFamily
        The one-parameter families (empty unless ``positive_dimensional``).
    joints : list of dict
        For each pose, the nine joint values from inverse kinematics.
    """

    poses: list
    positive_dimensional: bool
    families: list
    joints: list
    design: Design | None = field(default=None, repr=False, compare=False)

    def __len__(self):
        return len(self.poses)

    @functools.cached_property
    def conditions(self) -> list:
        """The condition number of :func:`actuated_jacobian` at each pose (measured, not assumed).

        It bounds how far a returned pose can be from the exact one: the inputs are known to
        about 10⁻¹⁵ of their size, so a pose whose condition number is at most
        :data:`ILL_CONDITIONED` is determined to better than 10⁻⁷.  Near a self-motion or
        another parallel singularity it grows without bound.
        """
        if self.design is None:
            raise ValueError("this DKMSolution does not know its design")
        return [float(np.linalg.cond(actuated_jacobian(self.design, p))) for p in self.poses]

    @property
    def ill_conditioned(self) -> bool:
        """Whether some pose has a condition number above :data:`ILL_CONDITIONED`.

        Then the actuated values, in double precision, do not fix that pose to 10⁻⁶: it is
        returned as found (its joints still reproduce the inputs), and the
        flag says it may differ from the exact pose by more.
        """
        return any(c > ILL_CONDITIONED for c in self.conditions)


def _same_pose(p, q, tol=1e-9):
    return all(abs(p[k] - q[k]) < tol for k in p)


def direct_kinematics(design: Design, actuated: dict, tol: float = SELF_MOTION_TOLERANCE) -> DKMSolution:
    """All real assembly modes for six numeric actuated values (paper, section 2.2).

    Closed form (see :func:`tilt_equation_coefficients`): the heights give the
    platform's tilt up to the sign of R33, and on each branch the rotation
    about z solves a cos(phi) + b sin(phi) = d.  Inputs whose leading DKM
    coefficient vanishes (equal heights) are ordinary here.  When a = b = d = 0
    on a branch, that branch is a self-motion family.

    Parameters
    ----------
    design : Design
    actuated : dict
        ``{rho1y, rho1z, rho2y, rho2z, rho3y, rho3z}`` as numbers.
    tol : float
        Threshold under which a, b and d count as zero.

    Returns
    -------
    DKMSolution
        Every pose reproduces the inputs through inverse kinematics to 1e-9;
        ``poses`` is empty (no exception) when no real assembly exists.  Near a parallel
        singularity the inputs may not fix a pose to that precision: ``conditions`` measures each
        pose's conditioning and ``ill_conditioned`` reports it.

    Examples
    --------
    >>> from ppps import paper_design
    >>> zero = dict.fromkeys(ACTUATED_NAMES, 0.0)
    >>> sol = direct_kinematics(paper_design(), zero)
    >>> sol.positive_dimensional, len(sol.poses), len(sol.families)
    (True, 2, 1)
    >>> len(direct_kinematics(paper_design(), dict(zero, rho3z=5.0)).poses)
    0
    """
    _check_design(design)
    act = validate_actuated(actuated)
    if not isinstance(tol, numbers.Real) or not tol > 0:
        raise ValueError(f"tol must be a positive number, got {tol!r}")
    t = tilt_equation_coefficients(design, act)
    nd = _numeric_design(design)
    if not bool(t["tilt_ok"]):
        return DKMSolution([], False, [], [], design)
    tiny = tol * nd["scale"]
    poses, families = [], []
    for k, name in enumerate(("R33 >= 0", "R33 <= 0")):
        a, b, d = float(t["a"][k]), float(t["b"][k]), float(t["d"])
        a_i, b_i, R0 = t["a_i"][k], t["b_i"][k], t["R0"][k]
        r = math.hypot(a, b)
        if r < tiny:
            if abs(d) < tiny:
                families.append(SelfMotionFamily(design, R0, name, a_i, b_i, t["rho_y"], float(t["z"])))
            continue
        if abs(d) > r + tiny:
            continue
        base = math.atan2(b, a)
        half = math.acos(max(-1.0, min(1.0, d / r)))
        for phi in {base + half, base - half} if half > 0 else {base}:
            c, s = math.cos(phi), math.sin(phi)
            xy = nd["Npinv"] @ (t["rho_y"] - c * a_i - s * b_i)
            pose = _pose_from(_rz(phi) @ R0, (xy[0], xy[1], float(t["z"])))
            if not any(_same_pose(pose, p) for p in poses):
                poses.append(pose)
    joints = []
    for p in poses:
        ik = inverse_kinematics(design, p)
        err = max(abs(ik[k] - act[k]) for k in ACTUATED_NAMES)
        if err > ROUND_TRIP_TOLERANCE * max(1.0, max(abs(v) for v in act.values())):
            raise ArithmeticError(f"a DKM solution misses the inputs by {err:.3g}")
        joints.append(ik)
    return DKMSolution(poses, bool(families), families, joints, design)


# ---------------------------------------------------------------------------
# What a numerical solver sees near the self-motion
# ---------------------------------------------------------------------------
def _rotvec_matrix(w):
    th = float(np.linalg.norm(w))
    if th == 0:
        return np.eye(3)
    k = np.asarray(w, dtype=float) / th
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K


def actuated_jacobian(design: Design, pose: dict, step: float = 1e-6) -> np.ndarray:
    """d(actuated joints) / d(x, y, z, w) at a pose, w a small rotation vector (central differences).

    A 6 x 6 matrix; it is singular exactly at the parallel singularities, where
    a self-motion can start.  Its condition number measures how sensitive the
    DKM solution is to the inputs.

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> J = actuated_jacobian(paper_design(), {k: float(v) for k, v in home_pose(paper_design()).items()})
    >>> J.shape, bool(np.linalg.cond(J) < 1e3)
    ((6, 6), True)
    """
    _check_design(design)
    R = rotation_matrix([pose[k] for k in ("q1", "q2", "q3", "q4")])
    P = np.array([pose["x"], pose["y"], pose["z"]], dtype=float)

    def act(delta):
        Rn = _rotvec_matrix(delta[3:]) @ R
        ik = inverse_kinematics(design, _pose_from(Rn, P + delta[:3]))
        return np.array([ik[k] for k in ACTUATED_NAMES])

    J = np.empty((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = step
        J[:, j] = (act(e) - act(-e)) / (2 * step)
    return J


@functools.lru_cache(maxsize=None)
def _coefficient_functions(design):
    return sp.lambdify(S.actuated, [design.field.numeric(c) for c in dkm_polynomial(design).all_coeffs()], "numpy")


def dkm_polynomial_coefficients(design: Design, actuated: dict) -> np.ndarray:
    """Numeric coefficients (highest degree first) of the DKM polynomial at actuated values (vectorized).

    Complex actuated values (points of a self-motion component without real points) give complex
    coefficients.
    """
    _check_design(design)
    kind = complex if any(np.iscomplexobj(actuated[k]) for k in ACTUATED_NAMES) else float
    arrs = np.broadcast_arrays(*(np.asarray(actuated[k], dtype=kind) for k in ACTUATED_NAMES))
    return np.stack([np.broadcast_to(np.asarray(c, dtype=kind), arrs[0].shape)
                     for c in _coefficient_functions(design)(*arrs)], axis=-1)


def perturbation_study(design: Design, base: dict, direction: dict, eps_values) -> list:
    """Solve the DKM at base + eps * direction for each eps (paper, §3, last paragraph).

    For each eps: the number of real assembly modes (closed form), the
    condition number of :func:`actuated_jacobian` at each of them, the
    numeric coefficients of the DKM polynomial and its roots as
    ``numpy.roots`` finds them.

    Returns
    -------
    list of dict
        Keys ``eps``, ``count``, ``positive_dimensional``, ``poses``, ``conditions`` (condition numbers),
        ``coefficients``, ``roots`` (all complex roots of the polynomial after dropping
        leading zeros), ``rho1x`` (passive joint rho_1x of each real mode).
    """
    _check_design(design)
    base = validate_actuated(base)
    if not hasattr(direction, "keys") or any(str(k) not in ACTUATED_NAMES for k in direction):
        raise ValueError(f"direction must be a dict with keys among {', '.join(ACTUATED_NAMES)}")
    out = []
    for eps in eps_values:
        eps = float(eps)
        act = {k: base[k] + eps * float(direction.get(k, 0.0)) for k in ACTUATED_NAMES}
        sol = direct_kinematics(design, act)
        coeffs = dkm_polynomial_coefficients(design, act)
        nz = np.flatnonzero(coeffs != 0)
        roots = np.roots(coeffs[nz[0]:]) if nz.size else np.array([])
        out.append({"eps": eps, "count": len(sol.poses), "positive_dimensional": sol.positive_dimensional,
                    "poses": sol.poses, "rho1x": [j["rho1x"] for j in sol.joints],
                    "conditions": [float(np.linalg.cond(actuated_jacobian(design, p))) for p in sol.poses],
                    "coefficients": coeffs, "roots": roots})
    return out


def condition_growth(records: list) -> float | None:
    """How fast the largest condition number grows as a perturbation study approaches the self-motion.

    The exponent p of a condition number growing like 1 / eps to the power p, fitted by least squares to
    log cond against log eps over the
    records of :func:`perturbation_study` with isolated modes (at least three); ``None`` with fewer.

    Examples
    --------
    >>> recs = [{"eps": e, "positive_dimensional": False, "conditions": [3.0 / e**2]} for e in (1e-1, 1e-2, 1e-3)]
    >>> round(condition_growth(recs), 6)
    2.0
    """
    pts = [(r["eps"], max(r["conditions"])) for r in records if not r["positive_dimensional"] and r["conditions"]]
    if len(pts) < 3:
        return None
    return float(-np.polyfit(np.log10([e for e, _ in pts]), np.log10([c for _, c in pts]), 1)[0])


def same_pose(p: dict, q: dict, tol: float = 1e-7) -> bool:
    """Whether two poses agree to ``tol``, identifying the quaternions q and -q.

    Examples
    --------
    >>> p = dict(x=0.1, y=0.0, z=0.0, q1=0.0, q2=0.6, q3=0.8, q4=0.0)
    >>> same_pose(p, dict(p, q2=-0.6, q3=-0.8)), same_pose(p, dict(p, x=0.2))
    (True, False)
    """
    s = 1.0 if abs(p["q1"] - q["q1"]) + abs(p["q2"] - q["q2"]) < 1e-6 else -1.0
    return (all(abs(p[k] - q[k]) < tol for k in "xyz")
            and all(abs(p[k] - s * q[k]) < tol for k in ("q1", "q2", "q3", "q4")))


def distance_equation_check(design: Design, rng, n: int) -> dict:
    """Eq. (18) checked: the distance equations as identities of the pose, and numerically.

    Returns
    -------
    dict
        ``remainders`` (each equation, the joints written as functions of the pose, reduced
        modulo the unit norm and in the design's field: all zero when Eq. (18) holds), ``residual``
        (largest residual after inverse kinematics at ``n`` random poses of
        :func:`ppps.kinematics.random_poses`), ``monic`` (each equation is monic in each passive
        joint it contains).

    Examples
    --------
    >>> from ppps import paper_design
    >>> c = distance_equation_check(paper_design(), np.random.default_rng(0), 3)
    >>> c["remainders"], c["residual"] < 1e-12, c["monic"]
    ([0, 0, 0], True, True)
    """
    from .algebra import reduce_unit_norm
    from .geometry import vertices_in_leg_frames
    from .kinematics import random_poses
    K = design.field
    dist = distance_equations(design)
    legs = vertices_in_leg_frames(design)
    pose_subs = {S.rho[i][a]: legs[i - 1][k] for i in (1, 2, 3) for k, a in enumerate("xyz")}
    remainders = [K.reduce(reduce_unit_norm(K.to_generator(e.subs(pose_subs)))) for e in dist]
    monic = all(K.reduce(K.to_generator(sp.Poly(e, v).LC())) == 1
                for e in dist for v in S.passive if v in e.free_symbols)
    f = sp.lambdify(S.joints, [K.numeric(e) for e in dist])
    residual = max((float(np.max(np.abs(f(*(inverse_kinematics(design, p)[str(s)] for s in S.joints)))))
                    for p in random_poses(rng, n)), default=0.0)
    return {"remainders": remainders, "residual": residual, "monic": monic}


def quartic_root_check(design: Design, rng, n: int) -> dict:
    """The DKM polynomial against the solver at ``n`` random poses: no extraneous factor (§2.2).

    At each pose (:func:`ppps.kinematics.random_poses`): whether :func:`direct_kinematics` of its
    actuated values recovers it, the polynomial at the pose's rho_1x (relative to its largest
    coefficient) and its leading coefficient; where the solver finds four real modes, whether the
    monic polynomial equals the product of (rho_1x - rho_1x of mode k) over the modes (compared by
    coefficients, well conditioned even when two modes share their rho_1x).

    Returns
    -------
    dict
        ``recovered`` (poses recovered), ``vanish`` (largest relative value at a pose's rho_1x),
        ``four_mode_cases``, ``matched`` (four-mode cases whose roots are the modes'),
        ``lc_min`` (smallest absolute leading coefficient), ``n``.
    """
    from .kinematics import random_poses
    out = {"recovered": 0, "four_mode_cases": 0, "matched": 0, "vanish": 0.0, "lc_min": math.inf, "n": n}
    for pose in random_poses(rng, n):
        ik = inverse_kinematics(design, pose)
        act = {k: ik[k] for k in ACTUATED_NAMES}
        sol = direct_kinematics(design, act)
        out["recovered"] += any(same_pose(pose, p) for p in sol.poses)
        c = dkm_polynomial_coefficients(design, act)
        out["lc_min"] = min(out["lc_min"], abs(float(c[0])))
        out["vanish"] = max(out["vanish"], abs(float(np.polyval(c, ik["rho1x"]))) / float(np.abs(c).max()))
        if len(sol.poses) == 4:
            out["four_mode_cases"] += 1
            monic_p = c / c[0]
            from_modes = np.poly([j["rho1x"] for j in sol.joints])
            out["matched"] += bool(np.allclose(from_modes, monic_p, rtol=1e-6, atol=1e-9 * np.abs(monic_p).max()))
    return out


def real_root_count(record: dict) -> int:
    """How many of a :func:`perturbation_study` record's polynomial roots are real (to 10⁻⁸, relative)."""
    r = np.asarray(record["roots"])
    return int(np.sum(np.abs(np.imag(r)) < 1e-8 * (1 + np.abs(r))))


#: the two tilt branches of :func:`tilt_equation_coefficients`, in its order
TILT_BRANCHES = ("upright", "flipped")


def equal_height_branches(design: Design, height: float = 0.37, tol: float = SELF_MOTION_TOLERANCE) -> dict:
    """Why equal heights degenerate (§2.2, after Eq. (19)): the size of (a, b) on each horizontal branch.

    At equal heights both tilt branches are horizontal and a, b are constants of the layout; a branch
    with a = b = 0 (below ``tol`` times the edge) gives no mode when d ≠ 0 and a self-motion when d = 0.

    Returns
    -------
    dict
        ``r`` (√(a² + b²) on the upright and flipped branches) and ``degenerate`` (the names of the
        branches where it vanishes).

    Examples
    --------
    >>> from ppps import paper_design
    >>> equal_height_branches(paper_design())["degenerate"]
    ['flipped']
    """
    act = {**dict.fromkeys(ACTUATED_NAMES, 0.0), "rho1z": height, "rho2z": height, "rho3z": height}
    t = tilt_equation_coefficients(design, act)
    r = np.hypot(t["a"], t["b"])
    return {"r": [float(v) for v in r],
            "degenerate": [TILT_BRANCHES[m] for m in range(2) if r[m] < tol * float(design.edge)]}
