"""Self-motion of the DKM: the conditions on the actuated joints, and the Cardanic family.

Paper, section 2.2: at the "home" actuated values the direct kinematics has
infinitely many solutions; the paper reports, from Siropa's
``InfiniteEquations``, the conditions rho1y + rho2y + rho3y = 0,
rho1z = rho2z, rho2z = rho3z.  Here they are computed from the univariate
DKM polynomial of :func:`ppps.dkm.dkm_polynomial`.

Why the vanishing of that polynomial is the right test: if rho_1x is fixed,
C1 is fixed, and C2 (on a line) lies on the unit sphere about C1 in at most two
points, likewise C3; so an infinite solution set has infinitely many values of
rho_1x, and since the polynomial belongs to the ideal of the distance
equations it must then vanish identically.  Conversely, on the computed
locus the Cardanic family of :func:`cardanic_family` is an explicit infinite
set of real solutions.
"""
from __future__ import annotations

import functools

import sympy as sp

from . import symbols as S
from .design import Design
from .dkm import dkm_polynomial

__all__ = ["self_motion_conditions", "SelfMotionLocus", "self_motion_locus", "real_zero_set_of_form",
           "solution_components", "cardanic_family", "family_residuals", "cardanic_geometry", "locus_values",
           "cardanic_numeric", "cardanic_drawing", "axes_concurrency_condition", "dropped_condition_polynomials"]


def real_zero_set_of_form(form, variables):
    """Linear equations cutting out the real zeros of a semidefinite quadratic form.

    A positive (or negative) semidefinite form v^T H v / 2 vanishes at a real v
    exactly when H v = 0; the rows of the reduced row echelon form of H give
    independent linear equations for that kernel.

    Returns
    -------
    list of sympy.Expr or None
        The linear equations (expressions equal to zero), or ``None`` when
        ``form`` is not a semidefinite quadratic form in ``variables``.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> real_zero_set_of_form(a**2 - 2*a*b + b**2, [a, b])
    [a - b]
    >>> real_zero_set_of_form(a*b, [a, b]) is None
    True
    """
    form = sp.expand(form)
    variables = list(variables)
    poly = sp.Poly(form, *variables)
    if form == 0 or any(sum(m) != 2 for m in poly.monoms()):
        return None
    H = sp.hessian(form, variables)
    if not (H.is_positive_semidefinite or (-H).is_positive_semidefinite):
        return None
    rref, pivots = H.rref()
    v = sp.Matrix(variables)
    return [sp.expand((rref[i, :] * v)[0]) for i in range(len(pivots))]


class SelfMotionLocus:
    """How :func:`self_motion_conditions` found the locus (kept for display).

    Attributes
    ----------
    leading_coefficient : sympy.Expr
        Leading coefficient of the DKM polynomial, factored.
    height_equations : list
        Linear equations of its real zero set.
    restricted_coefficients : list
        The DKM polynomial's coefficients on that set (highest degree first).
    common_factor : sympy.Expr
        Their greatest common divisor.
    cofactor_basis : list
        Groebner basis of the cofactors (``[1]``: no common zero, complex or real).
    conditions : list
        The resulting conditions (expressions equal to zero).
    """

    def __init__(self, **kw):
        self.__dict__.update(kw)

    def __repr__(self):
        return f"SelfMotionLocus(conditions={self.conditions})"


@functools.lru_cache(maxsize=None)
def _locus(design: Design) -> SelfMotionLocus:
    poly = dkm_polynomial(design)
    coeffs = [sp.expand(c) for c in poly.all_coeffs()]
    heights = [S.rho[i]["z"] for i in (1, 2, 3)]
    lead = sp.factor(coeffs[0])
    _, factors = sp.factor_list(coeffs[0])
    equations = None
    for f, _mult in factors:
        if not f.free_symbols:
            continue
        eqs = real_zero_set_of_form(f, sorted(f.free_symbols, key=str))
        if eqs is None:
            raise NotImplementedError(
                f"the leading coefficient has a factor {f} that is not a semidefinite quadratic form; "
                "its real zero set is not handled")
        if equations is not None:
            raise NotImplementedError("the leading coefficient has several factors with real zeros")
        equations = eqs
    if equations is None:
        # the leading coefficient never vanishes: the DKM is always finite
        return SelfMotionLocus(leading_coefficient=lead, height_equations=[], restricted_coefficients=coeffs,
                               common_factor=sp.Integer(1), cofactor_basis=[sp.Integer(1)],
                               conditions=[sp.Integer(1)])
    solved = sp.solve(equations, sorted({s for e in equations for s in e.free_symbols}, key=str), dict=True)
    if len(solved) != 1:
        raise NotImplementedError("could not parameterize the zero set of the leading coefficient")
    on_set = solved[0]
    restricted = [sp.expand(c.subs(on_set)) for c in coeffs]
    nonzero = [c for c in restricted if c != 0]
    g = nonzero[0]
    for c in nonzero[1:]:
        g = sp.gcd(g, c, extension=True) if g != 1 else g
    cofactors = [sp.cancel(c / g) for c in nonzero]
    gens = sorted(set().union(*(c.free_symbols for c in cofactors)) or {S.rho1y}, key=str)
    basis = list(sp.groebner(cofactors, *gens, order="grevlex", extension=True).exprs)
    if basis != [1]:
        raise NotImplementedError(f"the cofactors have common zeros ({basis}); not handled")
    parts = [f for f, _ in sp.factor_list(g, extension=True)[1] if f.free_symbols]
    # present the height equations as equalities of consecutive heights when they say "all equal"
    if len(equations) == 2 and set().union(*(e.free_symbols for e in equations)) == set(heights):
        kernel = sp.Matrix([[sp.Poly(e, *heights).coeff_monomial(h) for h in heights] for e in equations]).nullspace()
        if len(kernel) == 1 and kernel[0] == sp.Matrix([1, 1, 1]) * kernel[0][0]:
            equations = [heights[0] - heights[1], heights[1] - heights[2]]
    conditions = [sp.expand(p) for p in parts] + equations
    return SelfMotionLocus(leading_coefficient=lead, height_equations=equations, restricted_coefficients=restricted,
                           common_factor=sp.factor(g), cofactor_basis=basis, conditions=conditions)


def self_motion_locus(design: Design) -> SelfMotionLocus:
    """The steps behind :func:`self_motion_conditions` (for the chapter's display)."""
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")
    return _locus(design)


def self_motion_conditions(design: Design) -> list:
    """Conditions on the actuated joints for infinitely many DKM solutions (paper, §2.2, Siropa's InfiniteEquations).

    Computed, not transcribed: the leading coefficient of the DKM polynomial
    in rho_1x (:func:`ppps.dkm.dkm_polynomial`) is a power of a semidefinite
    form in the heights, whose real zeros are linear equations
    (:func:`real_zero_set_of_form`); on them the remaining coefficients share
    a factor, and their cofactors have no common zero (Groebner basis [1]).
    Over the reals the polynomial vanishes identically exactly when every
    returned expression is zero.

    Returns
    -------
    list of sympy.Expr
        Expressions in the actuated symbols, each to be set to zero.
        ``[1]`` means the DKM is never positive-dimensional.

    Examples
    --------
    >>> from ppps import paper_design
    >>> self_motion_conditions(paper_design())
    [rho1y + rho2y + rho3y, rho1z - rho2z, rho2z - rho3z]
    """
    return list(self_motion_locus(design).conditions)


# ---------------------------------------------------------------------------
# The complete solution set at exact actuated values (Groebner splitting)
# ---------------------------------------------------------------------------
from .algebra import SQRT3 as _S3  # noqa: E402  (sqrt(3) as a variable, shared with the elimination)


def _to_s(expr):
    return sp.expand(sp.expand(expr).subs(sp.sqrt(3), _S3))


def _from_s(expr):
    return sp.expand(expr.subs(_S3, sp.sqrt(3)))


def solution_components(design: Design, actuated: dict) -> list:
    """Split the DKM solution set at exact actuated values into irreducible pieces.

    The six constraint equations (paper, Eqs. (12)-(17)) with the given
    actuated values, plus the unit-norm relation, are brought to a lex
    Groebner basis (sqrt(3) as a variable s with s^2 = 3); whenever a basis
    element factors, the set splits along the factors and each piece is
    treated again.  Pieces contained in another piece are dropped.

    Parameters
    ----------
    actuated : dict
        Exact values (SymPy numbers or integers) for rho1y..rho3z.

    Returns
    -------
    list of dict
        One per piece: ``basis`` (Groebner basis, sqrt(3) restored),
        ``dimension`` (0 for isolated points, else the number of free
        parameters), ``points`` (the real points of a 0-dimensional piece as
        pose dicts, with q1 >= 0 after identifying q and -q).

    Examples
    --------
    >>> from ppps import paper_design
    >>> home = dict.fromkeys(("rho1y", "rho1z", "rho2y", "rho2z", "rho3y", "rho3z"), 0)
    >>> sorted(c["dimension"] for c in solution_components(paper_design(), home))
    [0, 0, 1]
    """
    from .algebra import unit_norm
    from .kinematics import constraint_equations
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")
    subs = {S.by_name(str(k)) if not isinstance(k, sp.Symbol) else k: sp.nsimplify(v) for k, v in actuated.items()}
    if set(subs) != set(S.actuated):
        raise ValueError("actuated must give exactly rho1y, rho1z, rho2y, rho2z, rho3y, rho3z")
    polys = [_to_s(e.subs(subs)) for e in constraint_equations(design)] + [unit_norm(), _S3**2 - 3]
    gens = (S.x, S.y, S.z, S.q4, S.q1, S.q2, S.q3, _S3)
    from .groebner import dimension, split_by_factors  # lazy: ppps.groebner imports this module
    pieces = [sp.groebner(list(p), *gens, order="lex") for p in split_by_factors(polys, gens, "lex")]
    # drop pieces contained in others (every generator of the bigger ideal reduces to 0 in the smaller one)
    kept = []
    for i, g in enumerate(pieces):
        contained = any(j != i and (h.exprs != g.exprs) and all(g.contains(p) for p in h.exprs)
                        for j, h in enumerate(pieces))
        if not contained and all(g.exprs != k.exprs for k in kept):
            kept.append(g)
    out = []
    for g in kept:
        basis = [_from_s(p) for p in g.exprs if p != _S3**2 - 3]
        dim = dimension(g.exprs, gens)
        points = []
        if dim == 0:
            for sol in sp.solve(basis, list(S.pose), dict=True):
                if all(sp.im(v) == 0 for v in sol.values()):
                    pt = {str(k): sp.nsimplify(sol[k]) for k in S.pose}
                    if pt["q1"] < 0 or (pt["q1"] == 0 and [pt[k] for k in ("q2", "q3", "q4") if pt[k] != 0][0] < 0):
                        pt = dict(pt, **{k: -pt[k] for k in ("q1", "q2", "q3", "q4")})
                    if pt not in points:
                        points.append(pt)
        if dim == 0 and points and all(any(pt in c["points"] for c in out) for pt in points):
            continue  # the same orientations as a piece already listed (q and -q)
        out.append({"basis": basis, "dimension": dim, "points": points})
    return out


# ---------------------------------------------------------------------------
# The Cardanic family, symbolically
# ---------------------------------------------------------------------------
#: cos and sin of the half angle t of the family (the platform turns by 2 t about z).
c_t, s_t = sp.symbols("c_t s_t", real=True)
#: The common height of the three legs on the self-motion locus.
h = sp.Symbol("h", real=True)


def _circle_reduce(expr):
    """Remainder modulo c_t^2 + s_t^2 - 1 (zero iff the expression vanishes for every angle t)."""
    expr = sp.expand(expr)
    if expr == 0:
        return sp.Integer(0)
    gens = [s_t, c_t] + sorted(expr.free_symbols - {c_t, s_t}, key=str)
    return sp.expand(sp.reduced(expr, [c_t**2 + s_t**2 - 1], *gens, order="lex")[1])


def locus_values() -> dict:
    """A generic point of the self-motion locus: rho3y = -rho1y - rho2y, all heights h."""
    return {S.rho3y: -S.rho1y - S.rho2y, S.rho1z: h, S.rho2z: h, S.rho3z: h}


@functools.lru_cache(maxsize=None)
def _cardanic(design: Design):
    from .kinematics import constraint_equations
    eqs = [sp.expand(e.subs(locus_values())) for e in constraint_equations(design)]
    candidates = [
        ("flipped", {S.q1: 0, S.q4: 0, S.q2: c_t, S.q3: s_t}),
        ("upright", {S.q2: 0, S.q3: 0, S.q1: c_t, S.q4: s_t}),
    ]
    for name, orient in candidates:
        e = [sp.expand(x.subs(orient)) for x in eqs]
        sol = sp.solve(e[:3], [S.x, S.y, S.z], dict=True)
        if len(sol) != 1:
            continue
        sol = {k: sp.expand(v) for k, v in sol[0].items()}
        if all(_circle_reduce(x.subs(sol)) == 0 for x in e):
            pose = {str(k): v for k, v in orient.items()}
            pose.update({str(k): v for k, v in sol.items()})
            return name, {k: pose[k] for k in (str(s) for s in S.pose)}
    raise ValueError("no one-parameter family of horizontal platforms was found on the self-motion locus")


def cardanic_family(design: Design) -> tuple:
    """The self-motion as an explicit family of poses (paper, §2.2, the Cardanic motion; Figure 2).

    On the locus rho1y + rho2y + rho3y = 0, rho1z = rho2z = rho3z = h, the
    constraint equations are solved for the position with a horizontal
    orientation of the form q = (0, c_t, s_t, 0) (flipped platform; tried first) or
    (c_t, 0, 0, s_t) (upright), where c_t = cos t, s_t = sin t.  The family is kept
    only if all six equations then hold identically modulo c_t^2 + s_t^2 = 1.

    Returns
    -------
    (str, dict)
        ``"flipped"`` or ``"upright"``, and the pose {x, y, z, q1..q4} as
        expressions in c_t, s_t, rho1y, rho2y and h.

    Examples
    --------
    >>> from ppps import paper_design
    >>> kind, pose = cardanic_family(paper_design())
    >>> kind, pose["q1"], pose["q2"], pose["z"]
    ('flipped', 0, c_t, h)
    """
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")
    kind, pose = _cardanic(design)
    return kind, dict(pose)


def family_residuals(design: Design) -> list:
    """The six constraint equations on the family, reduced modulo c_t^2 + s_t^2 - 1 (all zero)."""
    from .kinematics import constraint_equations
    _, pose = cardanic_family(design)
    subs = {S.by_name(k): v for k, v in pose.items()}
    return [_circle_reduce(e.subs(locus_values()).subs(subs)) for e in constraint_equations(design)]


def cardanic_geometry(design: Design) -> dict:
    """The Cardanic motion's geometry, derived from :func:`cardanic_family`.

    Returns
    -------
    dict of SymPy objects (plan view, world frame; c_t, s_t as in the family)
        ``common_point`` O: where the three passive axes meet;
        ``centre``: the platform's centroid G;
        ``centre_radius2``: |G - O|^2 reduced (a constant: G moves on a circle about O);
        ``vertices``: C_1, C_2, C_3 along the motion;
        ``axis_offsets``: n_i . (C_i - O), reduced (zero: each C_i stays on the line through O
        along leg i's passive axis);
        ``passive``: rho_1x, rho_2x, rho_3x along the motion;
        ``instant_centre`` I: the instantaneous centre of rotation (normals to the three axes at C_i meet there);
        ``fixed_centrode_radius2``: |I - O|^2 reduced (constant: fixed centrode);
        ``moving_centrode_radius2``: |R^T (I - P) - Vbar|^2 reduced (constant: the moving centrode is
        the platform's circumcircle, which rolls inside the fixed one);
        ``circumradius2``: the squared circumradius of the platform, edge^2 / 3.
    """
    from .geometry import leg_frame, platform_points, rotation_matrix, vertices
    kind, pose = cardanic_family(design)
    subs = {S.by_name(k): v for k, v in pose.items()}
    loc = locus_values()
    C = [sp.Matrix([sp.expand(c.subs(subs)) for c in p]) for p in vertices(design)]
    u = [leg_frame(design, i)[:, 0] for i in (1, 2, 3)]
    n = [leg_frame(design, i)[:, 1] for i in (1, 2, 3)]
    rho_y = [S.rho1y, S.rho2y, loc[S.rho3y]]
    O = sp.Matrix(sp.symbols("O_x O_y"))
    sol = sp.solve([n[0][0] * O[0] + n[0][1] * O[1] - rho_y[0], n[1][0] * O[0] + n[1][1] * O[1] - rho_y[1]],
                   list(O), dict=True)[0]
    O = sp.Matrix([sp.expand(sol[O[0]]), sp.expand(sol[O[1]]), h])
    Vbar = sum(platform_points(design), sp.zeros(3, 1)) / 3
    R = rotation_matrix([subs[q] for q in S.quaternion])
    P = sp.Matrix([subs[S.x], subs[S.y], subs[S.z]])
    G = (R * Vbar + P).applyfunc(sp.expand)
    # instantaneous centre: (I - C_i) . u_i = 0 for legs 1 and 2 (in the plane z = h)
    Ix, Iy = sp.symbols("I_x I_y")
    eqI = [(sp.Matrix([Ix, Iy, h]) - C[i]).dot(u[i]) for i in (0, 1)]
    solI = sp.solve(eqI, [Ix, Iy], dict=True)[0]
    I = sp.Matrix([_circle_reduce(solI[Ix]), _circle_reduce(solI[Iy]), h])
    Im = (R.T * (I - P)).applyfunc(_circle_reduce)
    def d2(a, b):
        return _circle_reduce(sum(((a[k] - b[k]) ** 2 for k in range(3)), sp.Integer(0)))
    return {
        "kind": kind, "common_point": O, "centre": G, "centre_radius2": d2(G, O),
        "vertices": C, "axis_offsets": [_circle_reduce(n[i].dot(C[i] - O)) for i in range(3)],
        "third_normal_check": _circle_reduce((I - C[2]).dot(u[2])),
        "passive": [_circle_reduce(u[i].dot(C[i])) for i in range(3)],
        "instant_centre": I, "fixed_centrode_radius2": d2(I, O),
        "instant_centre_moving": Im, "moving_centrode_radius2": d2(Im, Vbar),
        "circumradius2": sp.nsimplify(design.edge**2 / 3),
    }


# ---------------------------------------------------------------------------
# The Cardanic family, numerically (drawings and numeric checks)
# ---------------------------------------------------------------------------
def _family_of(design, actuated):
    from .dkm import direct_kinematics
    sol = direct_kinematics(design, actuated)
    if not sol.families:
        raise ValueError("these actuated values are not on a self-motion")
    return sol.families[0]


def _common_point(design, actuated):
    import numpy as np
    from .dkm import _numeric_design, validate_actuated
    act = validate_actuated(actuated)
    nd = _numeric_design(design)
    ry = np.array([act["rho1y"], act["rho2y"], act["rho3y"]])
    return nd["Npinv"] @ ry, nd


def cardanic_numeric(design: Design, actuated: dict, phis) -> dict:
    """Numeric Cardanic quantities along the self-motion at actuated values on the locus.

    For each angle phi of the family (:class:`ppps.dkm.SelfMotionFamily`): the
    vertices, the centroid G, the instantaneous centre I (from finite
    differences of the family: the point of the moving plane with zero
    velocity) and I in the moving frame.  Used to confirm numerically what
    :func:`cardanic_geometry` proves symbolically.

    Returns
    -------
    dict of NumPy arrays
        ``O`` (2,), ``G`` (n, 2), ``C`` (n, 3, 3), ``I`` (n, 2), ``I_moving`` (n, 3), ``axis_offsets`` (n, 3),
        ``poses`` (list), ``circumradius`` (float).
    """
    import numpy as np
    from .geometry import rotation_matrix
    fam = _family_of(design, actuated)
    O, nd = _common_point(design, actuated)
    V = nd["V"]
    Vbar = V.mean(axis=0)
    out = {"O": O, "G": [], "C": [], "I": [], "I_moving": [], "axis_offsets": [], "poses": []}
    step = 1e-6
    for phi in phis:
        pose = fam.pose(phi)
        R = rotation_matrix([pose[k] for k in ("q1", "q2", "q3", "q4")])
        P = np.array([pose["x"], pose["y"], pose["z"]])
        C = (R @ V.T).T + P
        # velocity field of the planar motion: v(X) = omega J (X - G) + vG
        pa, pb = fam.pose(phi + step), fam.pose(phi - step)
        Ra = rotation_matrix([pa[k] for k in ("q1", "q2", "q3", "q4")])
        Rb = rotation_matrix([pb[k] for k in ("q1", "q2", "q3", "q4")])
        Ga = Ra @ Vbar + np.array([pa["x"], pa["y"], pa["z"]])
        Gb = Rb @ Vbar + np.array([pb["x"], pb["y"], pb["z"]])
        vG = (Ga - Gb)[:2] / (2 * step)
        W = (Ra - Rb) @ R.T / (2 * step)
        omega = W[1, 0]
        G = R @ Vbar + P
        I = G[:2] + np.array([-vG[1], vG[0]]) / omega
        out["G"].append(G[:2])
        out["C"].append(C)
        out["I"].append(I)
        out["I_moving"].append(R.T @ (np.array([I[0], I[1], P[2]]) - P))
        out["axis_offsets"].append([nd["n"][i] @ (C[i, :2] - O) for i in range(3)])
        out["poses"].append(pose)
    out = {k: (np.array(v) if k != "poses" and k != "O" else v) for k, v in out.items()}
    out["circumradius"] = float(design.edge) / 3**0.5
    out["Vbar"] = Vbar
    return out


def cardanic_drawing(design: Design, actuated: dict, n: int = 8, phase: float = 0.0) -> dict:
    """Data for Figure 2 and its animation: n postures, the passive axes and the circles.

    The postures are at phi = phase + 2 pi k / n along the family (phi: rotation about z).

    Returns
    -------
    dict
        ``poses``, ``axes_lines`` [(point, direction)], ``circles`` (centre path, fixed centrode,
        rolling circle at the first posture), ``circles_per_frame`` (the rolling circle follows the platform).
    """
    import numpy as np
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    phis = phase + 2 * np.pi * np.arange(n) / n
    num = cardanic_numeric(design, actuated, phis)
    O, nd = _common_point(design, actuated)
    u = np.stack([np.cos(nd["theta"]), np.sin(nd["theta"])], axis=1)
    rc = num["circumradius"]
    fixed = {"centre path": (O, rc), "fixed centrode": (O, 2 * rc)}
    per_frame = [dict(fixed, **{"rolling circle": (num["G"][j], rc)}) for j in range(n)]
    return {"poses": num["poses"], "axes_lines": [(O, u[i]) for i in range(3)],
            "circles": per_frame[0], "circles_per_frame": per_frame, "numeric": num}


def axes_concurrency_condition(design: Design):
    """When the three passive axes meet in one point (paper, §2.2, the concurrent-axes remark).

    In the plane, the passive axis of leg i is the line n_i . p = rho_iy (n_i the
    leg frame's y axis).  With lambda = (n2 x n3, n3 x n1, n1 x n2), sum lambda_i n_i = 0,
    so the three lines have a common point exactly when sum lambda_i rho_iy = 0.

    Returns
    -------
    (list, sympy.Expr, list)
        lambda, the concurrency condition (an expression equal to zero), and the
        angles between the axes in degrees (modulo 180).

    Examples
    --------
    >>> from ppps import paper_design
    >>> axes_concurrency_condition(paper_design())[1]
    sqrt(3)*rho1y/2 + sqrt(3)*rho2y/2 + sqrt(3)*rho3y/2
    """
    from .geometry import leg_frame
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")
    n = [leg_frame(design, i)[:2, 1] for i in (1, 2, 3)]
    lam = [sp.nsimplify(sp.Matrix.hstack(n[j], n[k]).det()) for j, k in ((1, 2), (2, 0), (0, 1))]
    condition = sp.expand(sum(l * S.rho[i + 1]["y"] for i, l in enumerate(lam)))
    a = design.leg_angles_deg
    angles = sorted({sp.nsimplify((a[i] - a[j]) % 180) for i, j in ((0, 1), (1, 2), (0, 2))})
    return lam, condition, angles


def dropped_condition_polynomials(design: Design) -> list:
    """For each self-motion condition: the DKM polynomial on the set where only the other two hold.

    Each entry is (dropped condition, substitution used, coefficients of the restricted polynomial).
    A condition is needed when its restricted polynomial is not identically zero.
    """
    conds = self_motion_conditions(design)
    coeffs = dkm_polynomial(design).all_coeffs()
    out = []
    for k, cond in enumerate(conds):
        kept = [c for j, c in enumerate(conds) if j != k]
        unknowns = [next(s for s in sorted(c.free_symbols, key=str, reverse=True)) for c in kept]
        sol = sp.solve(kept, unknowns, dict=True)[0]
        out.append((cond, sol, [sp.expand(c.subs(sol)) for c in coeffs]))
    return out
