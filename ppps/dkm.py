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
from .design import Design
from .geometry import leg_frame, platform_points, quaternion_from_matrix, rotation_matrix
from .kinematics import inverse_kinematics

__all__ = [
    "distance_equations", "dkm_polynomial", "monic_quadratic_resultant",
    "DKMSolution", "direct_kinematics", "validate_actuated", "tilt_equation_coefficients",
    "count_real_solutions", "ACTUATED_NAMES",
]

ACTUATED_NAMES = tuple(str(s) for s in S.actuated)
#: Symbol standing for sqrt(3) while eliminating, so that arithmetic stays in ZZ[...].
_SQRT3 = sp.Symbol("s_sqrt3", positive=True)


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
    return [leg_frame(design, i) * sp.Matrix([S.rho[i]["x"], S.rho[i]["y"], S.rho[i]["z"]]) for i in (1, 2, 3)]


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
    C = leg_points_world(design)
    out = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        d = C[i] - C[j]
        out.append(sp.expand(d.dot(d) - design.edge**2))
    return tuple(out)


def monic_quadratic_resultant(p, q, r):
    """Res_r(p, q) for p monic quadratic in r and q any polynomial in r (SymPy Polys).

    With p = r^2 + B r + C, q is first reduced modulo p to P r + Q; then
    Res_r(p, q) = Q^2 - B P Q + C P^2.  This avoids SymPy's general resultant,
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
    B, C = _split_linear(pr - sp.Poly(r**2, *order), order)
    P, Q = _split_linear(qr.rem(pr), order)
    res = Q**2 - B * P * Q + C * P**2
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


def _to_integer_ring(expr):
    """Write sqrt(3) as the symbol s_sqrt3 (reduced later modulo s^2 - 3)."""
    return sp.expand(sp.expand(expr).subs(sp.sqrt(3), _SQRT3))


@functools.lru_cache(maxsize=None)
def _dkm_poly(design):
    eqs = [_to_integer_ring(e) for e in _distance_equations(design)]
    gens = (S.rho2x, S.rho3x, S.rho1x) + S.actuated + (_SQRT3,)
    for e in eqs:
        bad = [c for c in sp.Poly(e, *gens).coeffs() if not c.is_Rational]
        if bad:
            raise NotImplementedError(
                "dkm_polynomial handles designs whose leg-frame entries lie in Q(sqrt(3)) "
                f"(angles multiples of 30 degrees); got coefficient {bad[0]}")
    e12, e13, e23 = (sp.Poly(e, *gens) for e in eqs)

    def reduce_sqrt3(poly):
        order = (_SQRT3,) + gens[:-1]
        return poly.reorder(*order).rem(sp.Poly(_SQRT3**2 - 3, *order)).reorder(*gens)
    # eliminate rho2x from e12 and e23 (both monic quadratics in rho2x)
    r1 = monic_quadratic_resultant(e12, e23, S.rho2x)
    r1 = reduce_sqrt3(r1)
    # eliminate rho3x with e13 (monic quadratic in rho3x)
    r2 = monic_quadratic_resultant(e13, r1, S.rho3x)
    r2 = reduce_sqrt3(r2)
    # split by powers of rho1x and of s; rebuild each coefficient as A + sqrt(3) B
    k1, ks = gens.index(S.rho1x), gens.index(_SQRT3)
    act = [gens.index(a) for a in S.actuated]
    parts = {}
    for monom, c in r2.terms():
        key = (monom[k1], monom[ks])
        assert key[1] <= 1, "sqrt(3) was not reduced"
        parts.setdefault(key, {})[tuple(monom[i] for i in act)] = c
    degree = max(k for k, _ in parts)
    coeffs = []
    for k in range(degree, -1, -1):
        terms = []
        for j in (0, 1):
            if (k, j) in parts:
                poly = sp.Poly.from_dict(parts[(k, j)], *S.actuated, domain=sp.QQ).as_expr()
                terms.append(poly if j == 0 else sp.sqrt(3) * poly)
        coeffs.append(sp.Add(*terms))
    return sp.Poly.from_list(coeffs, S.rho1x, domain=sp.EX)


def dkm_polynomial(design: Design) -> sp.Poly:
    """The univariate DKM polynomial in rho_1x (paper, section 2.2, after Eq. (18)).

    rho_2x is eliminated from the (1,2) and (2,3) distance equations, then
    rho_3x with the (1,3) one, by resultants of monic quadratics
    (:func:`monic_quadratic_resultant`).  The coefficients are polynomials in
    the six actuated joints (with sqrt(3) for the paper's design).  Every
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


def direct_kinematics(design, actuated):  # placeholder replaced below
    raise NotImplementedError
