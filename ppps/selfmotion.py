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

__all__ = ["self_motion_conditions", "SelfMotionLocus", "self_motion_locus", "real_zero_set_of_form"]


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
