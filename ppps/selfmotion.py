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
from dataclasses import dataclass

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, require_design
from .dkm import ACTUATED_NAMES, _dkm_coefficients_in_generator, direct_kinematics, dkm_polynomial, dkm_polynomial_coefficients, same_pose
from .numberfield import time_budget

__all__ = ["self_motion_conditions", "self_motion_union", "SelfMotionComponent", "planar_invariants", "PlanarInvariants",
           "component_point", "real_zero_set_of_form",
           "solution_components", "cardanic_family", "family_residuals", "cardanic_geometry", "locus_values",
           "horizontal_component", "cardanic_numeric", "cardanic_drawing", "fit_circle", "axes_concurrency_condition",
           "restricted_polynomial", "dropped_condition_polynomials", "equal_height_polynomial", "generator_matrix",
           "check_component", "concurrency_remainders", "axes_angles", "home_solution_set", "measured_motions",
           "exact_cardanic_motion", "cardanic_deviation", "figure_base", "slice_locus", "solution_map_slices",
           "solution_map_agreement", "sigma_cofactors"]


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


@dataclass(frozen=True)
class PlanarInvariants:
    """The design numbers that decide the self-motions (see :func:`planar_invariants`).

    Attributes
    ----------
    lam : tuple
        lambda_i = n_j x n_k (cyclic), with sum lambda_i n_i = 0 for the legs' actuated y axes n_i.
    concurrency : sympy.Expr
        sum lambda_i rho_iy, scaled so that its first non-zero coefficient is one: zero exactly
        when the three passive axes meet in one point of the plan view.
    K_upright, K_flipped : tuple
        (real part, imaginary part) of K_1 = sum lambda_i nu_i conj(V_i) and
        K_2 = sum lambda_i nu_i V_i, with nu_i = i e^{i theta_i} and V_i the platform points as
        complex numbers (generator form of :mod:`ppps.numberfield`).
    """

    lam: tuple
    concurrency: sp.Expr
    K_upright: tuple
    K_flipped: tuple


def _complex_parts(expr, K):
    expr = sp.expand(expr)
    return K.reduce(expr.coeff(sp.I, 0)), K.reduce(expr.coeff(sp.I, 1))


@functools.lru_cache(maxsize=None)
def _planar_invariants(design: Design) -> PlanarInvariants:
    from .geometry import leg_direction, platform_points
    K = design.field
    cs = [tuple(K.to_generator(v) for v in leg_direction(design, i)) for i in (1, 2, 3)]
    n = [(-s_, c_) for c_, s_ in cs]
    lam = [K.reduce(n[j][0] * n[k][1] - n[j][1] * n[k][0]) for j, k in ((1, 2), (2, 0), (0, 1))]
    V = [K.to_generator(v[0]) + sp.I * K.to_generator(v[1]) for v in platform_points(design)]
    nu = [n_[0] + sp.I * n_[1] for n_ in n]
    K1 = _complex_parts(sum(l * m * sp.conjugate(v) for l, m, v in zip(lam, nu, V)), K)
    K2 = _complex_parts(sum(l * m * v for l, m, v in zip(lam, nu, V)), K)
    d = sum(l * S.rho[i + 1]["y"] for i, l in enumerate(lam))
    lead = next(l for l in lam if l != 0)
    d = K.from_generator(K.reduce(sp.expand(d * _inverse(lead, K))))
    return PlanarInvariants(tuple(K.from_generator(l) for l in lam), d,
                            tuple(K.from_generator(c) for c in K1), tuple(K.from_generator(c) for c in K2))


def _inverse(a, K):
    """1/a in the field (generator form), by the extended Euclidean algorithm."""
    a = K.reduce(a)
    if not a.has(K.generator):
        return 1 / a
    g = K.generator
    s_, t_, h = sp.gcdex(sp.Poly(a, g, domain=sp.QQ), sp.Poly(K.minimal_polynomial, g, domain=sp.QQ))
    return K.reduce((s_ * (1 / h.LC())).as_expr())


def planar_invariants(design: Design) -> PlanarInvariants:
    r"""The two complex numbers of a layout that decide where its self-motions are.

    For fixed heights rho_iz the direct kinematics reduces, on each tilt branch, to
    a cos(phi) + b sin(phi) = d (:func:`ppps.dkm.tilt_equation_coefficients`), and the fibre
    is positive-dimensional exactly when a = b = d = 0.  Writing the planar part of the
    rotation (its upper 2 x 2 block) as v -> mu v + eta conj(v) for complex v, with
    mu = (q1 + i q4)^2 and eta = (q2 + i q3)^2 on unit quaternions, gives

        a + i b = K_1 conj(mu) + K_2 conj(eta),

    with K_1 = sum lambda_i nu_i conj(V_i) and K_2 = sum lambda_i nu_i V_i (nu_i = i e^{i theta_i},
    V_i the platform points as complex numbers), and d = sum lambda_i rho_iy.  These numbers are
    computed exactly in the design's number field.

    Examples
    --------
    >>> from ppps import paper_design
    >>> inv = planar_invariants(paper_design())
    >>> inv.concurrency, inv.K_upright, inv.K_flipped
    (rho1y + rho2y + rho3y, (0, 3/2), (0, 0))
    """
    require_design(design)
    return _planar_invariants(design)


@dataclass(frozen=True)
class SelfMotionComponent:
    """One component of the actuated values whose DKM fibre is positive-dimensional (the self-motion conditions of section 2.2).

    Attributes
    ----------
    generators : tuple of sympy.Expr
        Exact polynomials in the actuated joints (each equal to zero) cutting out the component.
    real : bool
        Whether the component has real points (real actuated values carrying a real self-motion).
    branch : str
        ``"flipped"`` (platform upside down, R33 = -1), ``"upright"`` (R33 = 1), ``"tilted"``
        (``0 < |R33| < 1``), ``"vertical"`` (R33 = 0) or ``"any tilt"``.
    tilt : tuple
        (R31, R32, R33): the third row of R along the self-motion (fixed on the component).
    dimension : int
        Dimension of the component in the six-dimensional space of actuated values.
    constants : tuple of (Symbol, expression)
        Named square roots used in ``generators`` when the field has no radical form
        (``delta`` = sqrt(Delta), and ``xi_+`` or ``xi_-`` = sqrt(w) for the two roots w = (-b ± delta)/(2a)
        of a quadratic in Y², with Delta and w in the design's field: the book's δ and ξ₊, ξ₋);
        empty otherwise.
    """

    generators: tuple
    real: bool
    branch: str
    tilt: tuple
    dimension: int
    constants: tuple = ()

    def exact_generators(self) -> list:
        """The generators with the named constants (``constants``) replaced by their radicals."""
        return [_substitute(g, dict(self.constants)) for g in self.generators]

    def __repr__(self):
        return (f"SelfMotionComponent({list(self.generators)}, real={self.real}, branch={self.branch!r})")


def _tidy(e, K):
    """The reader's form of an exact constant: radicals denested in a radical field."""
    e = K.from_generator(e) if not any(
        isinstance(a, sp.Pow) and not a.exp.is_integer for a in sp.preorder_traversal(e)) else e
    if K.radicals:
        e = e.xreplace({K.generator: sp.expand(K.value)})
        e = sp.sqrtdenest(sp.radsimp(sp.expand(e)))
    return e


def _tilt_points(design: Design, symbols_only: bool = False) -> list:
    """The tilts (R31, R32) on which the DKM fibre can be positive-dimensional (K_1, K_2 both non-zero).

    Solves a + i b = 0 on the unit quaternions in the variables u = R31 + i R32,
    v = R31 - i R32, p = |q2 + i q3|^2: K_1 u^2 = 4 K_2 p^2, conj(K_1) v^2 = 4 conj(K_2) p^2,
    u v = 4 p (1 - p) and |K_1|^2 (1 - p)^2 = |K_2|^2 p^2, by a lex Groebner basis over the
    design's field (i and gamma_N as extra variables), then p and i are eliminated.
    """
    K = design.field
    g = K.generator
    inv = _planar_invariants(design)
    k1 = [K.to_generator(c) for c in inv.K_upright]
    k2 = [K.to_generator(c) for c in inv.K_flipped]
    p, X, Y, iu = sp.symbols("p X Y iu")
    K1, K2 = k1[0] + iu * k1[1], k2[0] + iu * k2[1]
    K1c, K2c = k1[0] - iu * k1[1], k2[0] - iu * k2[1]
    u, v = X + iu * Y, X - iu * Y
    N1, N2 = k1[0]**2 + k1[1]**2, k2[0]**2 + k2[1]**2
    system = [K1 * u**2 - 4 * K2 * p**2, K1c * v**2 - 4 * K2c * p**2, u * v - 4 * p * (1 - p),
              N1 * (1 - p)**2 - N2 * p**2, iu**2 + 1]
    system = [sp.expand(e) for e in system] + ([K.minimal_polynomial] if K.degree > 1 else [])
    gens = (p, iu, X, Y) + ((g,) if K.degree > 1 else ())
    G = sp.groebner(system, *gens, order="lex")
    kept = [e for e in G.exprs if not e.has(p) and not e.has(iu) and e.has(X, Y)]
    if symbols_only:
        return kept, X, Y
    shaped = _shape_solution(kept, X, Y, K)
    if shaped is not None:
        return shaped
    return [(sp.expand(sol[X]), sp.expand(sol[Y]), {}) for sol in sp.solve(kept, [X, Y], dict=True)]


def _shape_solution(kept, X, Y, K):
    """Solve {X = Y A(Y^2), Q(Y^2) = 0} (Q quadratic over K) with one nested square root.

    Returns the four points (X0, Y0) with W = Y0^2 = w0 + w1 sqrt(Delta), X0 = Y0 (x0 + x1 sqrt(Delta)),
    all coefficients reduced in K; ``None`` when the basis is not of this shape.
    """
    lin = [e for e in kept if sp.degree(e, X) == 1]
    quart = [e for e in kept if not e.has(X)]
    if len(kept) != 2 or len(lin) != 1 or len(quart) != 1:
        return None
    W, delta = sp.symbols("W delta")
    Qp = sp.Poly(quart[0], Y)
    if Qp.degree() != 4 or any(m[0] % 2 for m in Qp.monoms()):
        return None
    a, b, c = (Qp.coeff_monomial(Y**k) for k in (4, 2, 0))
    Delta = K.reduce(b**2 - 4 * a * c)
    inv2a = _inverse(2 * a, K)
    lx = sp.Poly(lin[0], X)
    A = sp.expand(-lx.coeff_monomial(1) * _inverse(lx.coeff_monomial(X), K))     # X = A (odd in Y)
    points = []
    for sd in (1, -1):
        w = K.reduce(sp.expand((-b + sd * delta) * inv2a))
        # A / Y is a polynomial in Y^2 = w: reduce modulo delta^2 = Delta and the minimal polynomial
        a_over_y = sp.expand(sp.cancel(A / Y)).subs(Y**2, W)
        a_over_y = sp.expand(sp.Poly(a_over_y, W).as_expr().subs(W, w))
        a_over_y = _reduce_delta(a_over_y, delta, Delta, K)
        w = _reduce_delta(w, delta, Delta, K)
        xi = sp.Symbol("xi_+" if sd == 1 else "xi_-")   # the book's ξ₊, ξ₋
        definitions = {delta: sp.sqrt(K.from_generator(Delta)), xi: sp.sqrt(K.from_generator(w))}
        for sy in (1, -1):
            Y0 = sy * xi
            X0 = sp.expand(Y0 * a_over_y)
            points.append((X0, Y0, definitions))
    return points


def _substitute(expr, definitions):
    """``expr`` with named constants replaced by their definitions (innermost last)."""
    expr = sp.sympify(expr)
    for _ in range(3):
        expr = expr.xreplace(definitions)
    return expr


def _reduce_named(expr, definitions, K):
    """Reduce a polynomial in named square roots (xi^2 = w(delta), delta^2 = Delta) and gamma_N."""
    expr = sp.expand(expr)
    names = list(definitions)
    squares = {n: sp.expand(definitions[n] ** 2) for n in names}
    for _ in range(4):
        changed = False
        for n in names:
            p = sp.Poly(expr, n)
            if p.degree() >= 2:
                sq = squares[n]
                sq = sp.expand(sq.xreplace({sp.sqrt(squares[m]): m for m in names if m != n}))
                expr = sp.expand(sum(c * sq ** (k // 2) * n ** (k % 2) for (k,), c in p.terms()))
                changed = True
        if not changed:
            break
    expr = K.to_generator(expr) if not K.radicals else expr
    others = sorted(expr.free_symbols - {K.generator}, key=str)
    if others:
        p = sp.Poly(expr, *others)
        expr = sum(K.from_generator(c) * sp.Mul(*(v**k for v, k in zip(others, m))) for m, c in p.terms())
    else:
        expr = K.from_generator(expr)
    return sp.expand(expr)


def _reduce_delta(expr, delta, Delta, K):
    """``expr`` reduced modulo delta^2 - Delta and the field's minimal polynomial."""
    expr = sp.expand(expr)
    p = sp.Poly(expr, delta)
    out = sp.Integer(0)
    for (k,), coeff in p.terms():
        out += K.reduce(coeff * Delta**(k // 2)) * delta**(k % 2)
    return sp.expand(sp.collect(sp.expand(out), delta))


@functools.lru_cache(maxsize=None)
def _components(design: Design) -> tuple:
    from .geometry import platform_points
    K = design.field
    inv = _planar_invariants(design)
    N1 = K.reduce(sum(K.to_generator(c)**2 for c in inv.K_upright))
    N2 = K.reduce(sum(K.to_generator(c)**2 for c in inv.K_flipped))
    V = [tuple(K.to_generator(c) for c in v[:2]) for v in platform_points(design)]
    d = inv.concurrency

    def heights(X0, Y0, definitions=None):
        """rho_1z - rho_2z and rho_2z - rho_3z for the tilt (R31, R32) = (X0, Y0)."""
        h12 = sp.expand(X0 * (V[0][0] - V[1][0]) + Y0 * (V[0][1] - V[1][1]))
        h23 = sp.expand(X0 * (V[1][0] - V[2][0]) + Y0 * (V[1][1] - V[2][1]))
        if definitions:
            h12, h23 = (_reduce_named(h, definitions, K) for h in (h12, h23))
        else:
            h12, h23 = _tidy(h12, K), _tidy(h23, K)
        return (sp.expand(S.rho1z - S.rho2z - h12), sp.expand(S.rho2z - S.rho3z - h23))

    if N1 == 0 and N2 == 0:
        return (SelfMotionComponent((d,), True, "any tilt", (None, None, None), 5),)
    if N1 == 0 or N2 == 0:
        branch, r33 = ("flipped", -1) if N2 == 0 else ("upright", 1)
        return (SelfMotionComponent((d,) + heights(0, 0), True, branch, (0, 0, r33), 3),)
    out = []
    for X0, Y0, definitions in _tilt_points(design):
        named = {k: v for k, v in definitions.items()}
        xv, yv = (complex(K.numeric(_substitute(c, named)).evalf(30)) for c in (X0, Y0))
        real = abs(xv.imag) < 1e-12 and abs(yv.imag) < 1e-12
        r33 = 1 - xv * xv - yv * yv
        if real:
            r33v = r33.real
            branch = "vertical" if abs(r33v) < 1e-12 else "tilted"
        else:
            branch = "no real tilt"
        # the sign of R33: |z|^2 - |w|^2 = 1 - 2p, from a + ib = 0 (see planar_invariants)
        sign = 1 if K.numeric(N2 - N1) >= 0 else -1
        if definitions:
            tilt = tuple(_reduce_named(c, definitions, K) for c in (X0, Y0))
            R33 = sign * sp.sqrt(_reduce_named(1 - X0**2 - Y0**2, definitions, K))
        else:
            tilt = (_tidy(X0, K), _tidy(Y0, K))
            R33 = sign * _tidy(sp.sqrt(sp.expand(1 - X0**2 - Y0**2)), K)
        out.append(SelfMotionComponent((d,) + heights(X0, Y0, definitions), real, branch,
                                       tilt + (R33,), 3, tuple(definitions.items())))
    out.sort(key=lambda c: (not c.real, str(c.generators)))
    return tuple(out)


@functools.lru_cache(maxsize=None)
def _union(design: Design) -> tuple:
    from .geometry import platform_points
    K = design.field
    comps = _components(design)
    if all(not c.constants for c in comps) or len(comps) == 1:
        return None
    kept, X, Y = _tilt_points(design, symbols_only=True)
    e = K.to_generator(design.edge)
    sqrt3 = K.to_generator(sp.sqrt(3))
    Ye = (S.rho2z - S.rho3z) / e
    Xe = (2 * S.rho1z - S.rho2z - S.rho3z) * sqrt3 / (3 * e)
    gens = [K.to_generator(comps[0].generators[0])]
    for f in kept:
        gens.append(K.reduce(sp.expand(f.subs({X: Xe, Y: Ye}, simultaneous=True))))
    return tuple(K.from_generator(g) for g in gens)


def self_motion_union(design: Design) -> list:
    """Exact generators over the design's field of the union of all self-motion components.

    For a layout whose components need square roots outside its number field (named in
    :attr:`SelfMotionComponent.constants`), the components are conjugate and their union is
    defined over the field itself: the concurrency condition d and the polynomials in the
    tilt (R31, R32) of ``_tilt_points``, written in the heights.  For the other layouts
    this is ``None``'s counterpart: the union is given by the components themselves, and
    ``None`` is returned.

    Examples
    --------
    >>> from ppps import paper_design
    >>> self_motion_union(paper_design()) is None
    True
    """
    require_design(design)
    u = _union(design)
    return None if u is None else list(u)


def component_point(design: Design, component: SelfMotionComponent, rng, scale: float = 0.5) -> dict:
    """Random real actuated values on a real self-motion component (numbers, for numeric checks).

    rho1y, rho2y and rho3z are drawn uniformly in [-scale, scale]; the generators (linear in
    rho3y, rho1z, rho2z) give the rest.

    Raises
    ------
    ValueError
        If the component has no real point.
    """
    require_design(design)
    if not component.real:
        raise ValueError("this self-motion component has no real point")
    gens = [design.field.numeric(g) for g in component.exact_generators()]
    d = gens[0]
    solved_y = next(r for r in (S.rho3y, S.rho2y, S.rho1y) if d.coeff(r) != 0)
    free = {r: rng.uniform(-scale, scale) for r in (S.rho1y, S.rho2y, S.rho3y) if r != solved_y}
    free[S.rho3z] = rng.uniform(-scale, scale)
    gens = [g.subs(free) for g in gens]
    unknowns = [solved_y, S.rho1z, S.rho2z]
    sol = sp.solve(gens, unknowns, dict=True)
    if len(sol) != 1:
        raise ArithmeticError("the generators do not fix the dependent joints")
    values = {**free, **sol[0]}
    return {str(k): float(sp.re(sp.N(values[k], 20))) for k in S.actuated}


def self_motion_conditions(design: Design) -> list:
    """The actuated values with a positive-dimensional DKM fibre, as a union of components.

    Paper, §2.2 (Siropa's ``InfiniteEquations``): for the paper's design one component,
    rho1y + rho2y + rho3y = 0, rho1z = rho2z = rho3z.  Computed here for any layout from the
    closed form of the direct kinematics (:func:`planar_invariants`): the fibre is
    positive-dimensional exactly when the passive axes are concurrent in the plan view
    (d = 0) and the tilt of the platform (R31, R32) takes one of finitely many values, each
    fixed by two linear conditions on the heights.  With K_1, K_2 as in
    :func:`planar_invariants`:

    * K_2 = 0: one real component, flipped horizontal platforms (the paper's case);
    * K_1 = 0: one real component, upright horizontal platforms;
    * otherwise: two real components of tilted platforms with
      ``R33 = (|K_2| - |K_1|) / (|K_1| + |K_2|)``, opposite tilt directions, and, when
      ``|K_1| != |K_2|``, two components without any real point.

    Returns
    -------
    list of SelfMotionComponent
        Each with exact generators (polynomials in the actuated joints equal to zero),
        whether it has real points, the platform's branch and tilt, and its dimension.

    Examples
    --------
    >>> from ppps import paper_design
    >>> [c.generators for c in self_motion_conditions(paper_design())]
    [(rho1y + rho2y + rho3y, rho1z - rho2z, rho2z - rho3z)]
    """
    require_design(design)
    with time_budget(design, "self-motion components"):
        return list(_components(design))


# ---------------------------------------------------------------------------
# The complete solution set at exact actuated values (Groebner splitting)
# ---------------------------------------------------------------------------
def solution_components(design: Design, actuated: dict) -> list:
    """Split the DKM solution set at exact actuated values into irreducible pieces.

    The six constraint equations (paper, Eqs. (12)-(17)) with the given
    actuated values, plus the unit-norm relation, are brought to a lex
    Groebner basis over the design's number field (its generator gamma_N as
    the smallest variable, with its minimal polynomial); whenever a basis
    element factors, the set splits along the factors and each piece is
    treated again.  Pieces contained in another piece are dropped.

    Parameters
    ----------
    actuated : dict
        Exact values (SymPy numbers or integers) for rho1y..rho3z.

    Returns
    -------
    list of dict
        One per piece: ``basis`` (Groebner basis in the field's reader form, the minimal
        polynomial left out), ``dimension`` (0 for isolated points, else the number of free
        parameters), ``points`` (the real points of a 0-dimensional piece as pose dicts,
        exact, with q1 >= 0 after identifying q and -q), ``r33`` (for each point, or for a
        positive-dimensional piece the value on it when it is constant, as a float).

    Examples
    --------
    >>> from ppps import paper_design
    >>> home = dict.fromkeys(("rho1y", "rho1z", "rho2y", "rho2z", "rho3y", "rho3z"), 0)
    >>> sorted(c["dimension"] for c in solution_components(paper_design(), home))
    [0, 0, 1]
    """
    from .algebra import unit_norm
    from .kinematics import constraint_equations
    from .groebner import dimension, split_by_factors  # lazy: ppps.groebner is heavy
    require_design(design)
    subs = {S.by_name(str(k)) if not isinstance(k, sp.Symbol) else k: sp.nsimplify(v) for k, v in actuated.items()}
    if set(subs) != set(S.actuated):
        raise ValueError("actuated must give exactly rho1y, rho1z, rho2y, rho2z, rho3y, rho3z")
    K = design.field
    g = K.generator
    polys = K.lift([e.subs(subs) for e in constraint_equations(design)]) + [unit_norm()]
    gens = (S.x, S.y, S.z, S.q4, S.q1, S.q2, S.q3)
    if K.degree > 1:
        polys.append(K.minimal_polynomial)
        gens = gens + (g,)
    with time_budget(design, "solution set at exact actuated values (Groebner splitting)"):
        pieces = [sp.groebner(list(p), *gens, order="lex") for p in split_by_factors(polys, gens, "lex")]
        kept = []
        for i, G in enumerate(pieces):
            contained = any(j != i and (H.exprs != G.exprs) and all(G.contains(p) for p in H.exprs)
                            for j, H in enumerate(pieces))
            if not contained and all(G.exprs != k.exprs for k in kept):
                kept.append(G)
    out = []

    def num(v):
        return complex(sp.N(K.numeric(v), 20))

    for G in kept:
        basis = []
        for p in G.exprs:
            if sp.expand(p - K.minimal_polynomial) == 0:
                continue
            lc = sp.Poly(p, *gens[:7]).LC()      # a constant of the field: make the element monic
            basis.append(K.from_generator(K.reduce(sp.expand(p * _inverse(lc, K)))))
        dim = dimension(G.exprs, gens)
        points, r33 = [], []
        if dim == 0:
            for sol in sp.solve(basis, list(S.pose), dict=True):
                if not all(str(k) in map(str, sol) or k in sol for k in S.pose):
                    continue
                values = {str(k): num(sol[k]) for k in S.pose}
                if any(abs(v.imag) > 1e-12 for v in values.values()):
                    continue
                pt = {str(k): _reader_form(sol[k], K) for k in S.pose}
                fl = {k: v.real for k, v in values.items()}
                lead = next(fl[k] for k in ("q1", "q2", "q3", "q4") if abs(fl[k]) > 1e-12)
                if lead < 0:
                    pt = dict(pt, **{k: -pt[k] for k in ("q1", "q2", "q3", "q4")})
                    fl = dict(fl, **{k: -fl[k] for k in ("q1", "q2", "q3", "q4")})
                if not any(all(abs(fl[k] - q["float"][k]) < 1e-12 for k in fl) for q in points):
                    points.append({"exact": pt, "float": fl})
        if dim == 0 and not points:
            continue   # no real point
        if dim == 0 and all(any(all(abs(p["float"][k] - q["float"][k]) < 1e-12 for k in p["float"])
                                for c in out for q in c["_points"]) for p in points):
            continue  # the same orientations as a piece already listed (q and -q)
        if dim == 0:
            r33 = [2 * p["float"]["q1"]**2 + 2 * p["float"]["q4"]**2 - 1 for p in points]
        else:
            # R33 = 2 q1^2 + 2 q4^2 - 1 on the piece: constant when it reduces to a number
            _, rem = sp.reduced(2 * S.q1**2 + 2 * S.q4**2 - 1, list(G.exprs), *gens, order="lex")
            rem = K.from_generator(rem)
            r33 = [float(K.numeric(rem))] if not (rem.free_symbols - {g}) else []
        out.append({"basis": basis, "dimension": dim, "points": [p["exact"] for p in points],
                    "float_points": [p["float"] for p in points], "r33": r33, "_points": points})
    for c in out:
        del c["_points"]
    return out


def _reader_form(v, K):
    """An exact value in the field's reader form when it is a polynomial in the generator, else as is."""
    try:
        return K.from_generator(K.to_generator(v))
    except (sp.PolynomialError, ValueError):
        return sp.radsimp(v)


# ---------------------------------------------------------------------------
# The Cardanic family, symbolically (components of horizontal platforms)
# ---------------------------------------------------------------------------
#: cos and sin of the half angle ϑ of the family (the platform turns by 2ϑ about z).
c_t, s_t = sp.symbols("c_t s_t", real=True)
#: The common height of the three legs on a self-motion component of horizontal platforms.
h = sp.Symbol("h", real=True)


def _circle_reduce(expr, K=None):
    """Remainder modulo c_t^2 + s_t^2 - 1 (and the field's minimal polynomial): zero iff the
    expression vanishes for every angle ϑ (c_t = cos ϑ, s_t = sin ϑ)."""
    expr = sp.expand(expr if K is None else K.to_generator(expr))
    if expr == 0:
        return sp.Integer(0)
    rel = [c_t**2 + s_t**2 - 1]
    extra = []
    if K is not None and K.degree > 1 and expr.has(K.generator):
        rel.append(K.minimal_polynomial)
        extra = [K.generator]
    gens = [s_t, c_t] + sorted(expr.free_symbols - {c_t, s_t} - set(extra), key=str) + extra
    r = sp.expand(sp.reduced(expr, rel, *gens, order="lex")[1])
    return K.from_generator(r) if K is not None else r


def _field_normal(v, K):
    """A rational expression whose denominator lies in the field, as a reduced polynomial."""
    num, den = sp.fraction(sp.together(sp.expand(v)))
    den = sp.expand(den)
    if den.free_symbols - {K.generator} or den.has(sp.I):
        raise ArithmeticError(f"the denominator {den} is not a constant of the field")
    return K.reduce(sp.expand(num) * _inverse(den, K))


def horizontal_component(design: Design):
    """The first real self-motion component of horizontal platforms (flipped or upright), or None."""
    for c in self_motion_conditions(design):
        if c.real and c.branch in ("flipped", "upright"):
            return c
    return None


def _horizontal(design, component):
    component = horizontal_component(design) if component is None else component
    if component is None or component.branch not in ("flipped", "upright"):
        raise ValueError(f"design {design.name!r}: no self-motion component of horizontal platforms "
                         "(flipped or upright); the symbolic Cardanic family needs one")
    return component


def locus_values(design: Design | None = None, component: SelfMotionComponent | None = None) -> dict:
    """A generic point of a horizontal self-motion component: one rho_iy from d = 0, all heights h.

    Without arguments: the paper's locus rho3y = -rho1y - rho2y, rho1z = rho2z = rho3z = h.
    """
    if design is None:
        return {S.rho3y: -S.rho1y - S.rho2y, S.rho1z: h, S.rho2z: h, S.rho3z: h}
    component = _horizontal(design, component)
    d = sp.expand(component.generators[0])
    ys = [S.rho3y, S.rho2y, S.rho1y]
    y = next(v for v in ys if d.has(v))
    out = {y: sp.expand(sp.solve(d, y)[0])}
    out.update({S.rho1z: h, S.rho2z: h, S.rho3z: h})
    # the component's height equations must hold at equal heights
    for e in component.generators[1:]:
        if sp.expand(e.subs(out)) != 0:
            raise ValueError(f"the component {component} is not one of equal heights")
    return out


@functools.lru_cache(maxsize=None)
def _cardanic(design: Design, component: SelfMotionComponent):
    from .kinematics import constraint_equations
    K = design.field
    loc = locus_values(design, component)
    eqs = [K.to_generator(sp.expand(e.subs(loc))) for e in constraint_equations(design)]
    orient = ({S.q1: 0, S.q4: 0, S.q2: c_t, S.q3: s_t} if component.branch == "flipped"
              else {S.q2: 0, S.q3: 0, S.q1: c_t, S.q4: s_t})
    e = [sp.expand(x.subs(orient)) for x in eqs]
    sol = sp.solve(e[:3], [S.x, S.y, S.z], dict=True)
    if len(sol) != 1:
        raise ArithmeticError(f"design {design.name!r}: the position along the family is not unique")
    sol = {k: _field_normal(v, K) for k, v in sol[0].items()}
    if not all(_circle_reduce(x.subs(sol), K) == 0 for x in e):
        raise ArithmeticError(f"design {design.name!r}: the {component.branch} family does not satisfy the "
                              "constraint equations")
    pose = {str(k): v for k, v in orient.items()}
    pose.update({str(k): K.from_generator(v) for k, v in sol.items()})
    return component.branch, {k: pose[k] for k in (str(s) for s in S.pose)}


def cardanic_family(design: Design, component: SelfMotionComponent | None = None) -> tuple:
    """The self-motion of horizontal platforms as an explicit family of poses (paper, §2.2; Figure 2).

    On a real self-motion component of flipped (or upright) platforms (by default the first
    one of :func:`ppps.self_motion_conditions`), written with :func:`locus_values` (one
    rho_iy eliminated by the concurrency condition, all heights h), the constraint
    equations are solved for the position with the orientation q = (0, c_t, s_t, 0)
    (flipped) or (c_t, 0, 0, s_t) (upright), c_t = cos ϑ, s_t = sin ϑ.  The family is kept
    only if all six equations then hold identically modulo c_t^2 + s_t^2 = 1.

    Returns
    -------
    (str, dict)
        ``"flipped"`` or ``"upright"``, and the pose {x, y, z, q1..q4} as expressions in
        c_t, s_t, the remaining rho_iy and h.

    Raises
    ------
    ValueError
        If the design has no self-motion component of horizontal platforms.

    Examples
    --------
    >>> from ppps import paper_design
    >>> kind, pose = cardanic_family(paper_design())
    >>> kind, pose["q1"], pose["q2"], pose["z"]
    ('flipped', 0, c_t, h)
    """
    require_design(design)
    kind, pose = _cardanic(design, _horizontal(design, component))
    return kind, dict(pose)


def family_residuals(design: Design, component: SelfMotionComponent | None = None) -> list:
    """The six constraint equations on the family, reduced modulo c_t^2 + s_t^2 - 1 (all zero)."""
    from .kinematics import constraint_equations
    component = _horizontal(design, component)
    _, pose = cardanic_family(design, component)
    subs = {S.by_name(k): v for k, v in pose.items()}
    loc = locus_values(design, component)
    return [_circle_reduce(e.subs(loc).subs(subs), design.field) for e in constraint_equations(design)]


def cardanic_geometry(design: Design, component: SelfMotionComponent | None = None) -> dict:
    """The Cardanic motion's geometry, derived from :func:`cardanic_family` (section 2.2, Figure 2).

    Returns
    -------
    dict of SymPy objects (plan view, world frame; c_t, s_t as in the family)
        ``common_point`` O: where the three passive axes meet;
        ``centre``: the platform's centroid G;
        ``centre_radius2``: ``|G - O|^2`` reduced (a constant: G moves on a circle about O);
        ``vertices``: C_1, C_2, C_3 along the motion;
        ``axis_offsets``: n_i . (C_i - O), reduced (zero: each C_i stays on the line through O
        along leg i's passive axis);
        ``passive``: rho_1x, rho_2x, rho_3x along the motion;
        ``instant_centre`` I: the instantaneous centre of rotation (normals to the three axes at C_i meet there);
        ``fixed_centrode_radius2``: ``|I - O|^2`` reduced (constant: fixed centrode);
        ``moving_centrode_radius2``: ``|R^T (I - P) - Vbar|^2`` reduced (constant: the moving centrode is
        the platform's circumcircle, which rolls inside the fixed one);
        ``circumradius2``: the squared circumradius of the platform, edge^2 / 3.
    """
    from .geometry import leg_frame, platform_points, rotation_matrix, vertices
    K = design.field
    component = _horizontal(design, component)
    kind, pose = cardanic_family(design, component)
    subs = {S.by_name(k): v for k, v in pose.items()}
    loc = locus_values(design, component)

    def red(e):
        return _circle_reduce(e, K)
    C = [sp.Matrix([K.from_generator(K.to_generator(c.subs(subs))) for c in p]) for p in vertices(design)]
    u = [leg_frame(design, i)[:, 0] for i in (1, 2, 3)]
    n = [leg_frame(design, i)[:, 1] for i in (1, 2, 3)]
    rho_y = [loc.get(v, v) for v in (S.rho1y, S.rho2y, S.rho3y)]
    # two legs whose passive axes are not parallel
    j, k = next((a, b) for a, b in ((0, 1), (0, 2), (1, 2))
                if K.reduce(K.to_generator(n[a][0] * n[b][1] - n[a][1] * n[b][0])) != 0)
    O = sp.Matrix(sp.symbols("O_x O_y"))
    tg = K.to_generator
    sol = sp.solve([tg(n[j][0] * O[0] + n[j][1] * O[1] - rho_y[j]), tg(n[k][0] * O[0] + n[k][1] * O[1] - rho_y[k])],
                   list(O), dict=True)[0]
    O = sp.Matrix([red(_field_normal(sol[O[0]], K)), red(_field_normal(sol[O[1]], K)), h])
    Vbar = sum(platform_points(design), sp.zeros(3, 1)) / 3
    R = rotation_matrix([subs[q] for q in S.quaternion])
    P = sp.Matrix([subs[S.x], subs[S.y], subs[S.z]])
    G = (R * Vbar + P).applyfunc(red)
    # instantaneous centre: (I - C_i) . u_i = 0 for two legs with non-parallel axes (in the plane z = h)
    Ix, Iy = sp.symbols("I_x I_y")
    eqI = [tg((sp.Matrix([Ix, Iy, h]) - C[i]).dot(u[i])) for i in (j, k)]
    solI = sp.solve(eqI, [Ix, Iy], dict=True)[0]
    I = sp.Matrix([red(_field_normal(solI[Ix], K)), red(_field_normal(solI[Iy], K)), h])
    Im = (R.T * (I - P)).applyfunc(red)
    other = ({0, 1, 2} - {j, k}).pop()

    def d2(a, b):
        return red(sum(((a[i] - b[i]) ** 2 for i in range(3)), sp.Integer(0)))
    return {
        "kind": kind, "common_point": O, "centre": G, "centre_radius2": d2(G, O),
        "vertices": C, "axis_offsets": [red(n[i].dot(C[i] - O)) for i in range(3)],
        "third_normal_check": red((I - C[other]).dot(u[other])),
        "passive": [red(u[i].dot(C[i])) for i in range(3)],
        "instant_centre": I, "fixed_centrode_radius2": d2(I, O),
        "instant_centre_moving": Im, "moving_centrode_radius2": d2(Im, Vbar),
        "circumradius2": sp.nsimplify(design.edge**2 / 3),
    }


# ---------------------------------------------------------------------------
# The motion of any self-motion family, numerically (drawings and numeric checks)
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


def fit_circle(points):
    """Least-squares circle through 2-D points: (centre (2,), radius, largest ``|distance - radius|``)."""
    import numpy as np
    p = np.asarray(points, float)
    A = np.column_stack([2 * p[:, 0], 2 * p[:, 1], np.ones(len(p))])
    b = np.sum(p**2, axis=1)
    (cx, cy, c0), *_ = np.linalg.lstsq(A, b, rcond=None)
    centre = np.array([cx, cy])
    radius = float(np.sqrt(max(c0 + cx**2 + cy**2, 0.0)))
    return centre, radius, float(np.max(np.abs(np.linalg.norm(p - centre, axis=1) - radius)))


def cardanic_numeric(design: Design, actuated: dict, phis) -> dict:
    """The planar motion of a self-motion family, numerically, at actuated values on a component.

    The horizontal projection of the platform along a family R = Rz(phi) R0 is a planar
    rigid motion.  For each angle phi (:class:`ppps.dkm.SelfMotionFamily`): the vertices,
    the instantaneous centre I (from finite differences of the family: the point of the
    moving plane with zero velocity) and I in the moving plane's coordinates
    Rz(-phi) (I - P).  Circles are fitted to both centrodes; the motion is Cardanic when
    the fixed centrode is a circle of radius 2 r about the common point O of the passive
    axes and the moving centrode a circle of radius r.

    Returns
    -------
    dict
        ``O`` (2,), ``C`` (n, 3, 3), ``I`` (n, 2), ``I_moving`` (n, 2), ``axis_offsets`` (n, 3),
        ``poses`` (list), ``fixed_fit`` and ``moving_fit`` (centre, radius, largest residual),
        ``circumradius`` (r, the moving centrode's radius), ``Vbar`` (its centre in the moving
        plane), ``G`` (n, 2) (its centre in the world: the centre of the rolling circle).
    """
    import numpy as np
    from .geometry import rotation_matrix
    fam = _family_of(design, actuated)
    O, nd = _common_point(design, actuated)
    V = nd["V"]
    out = {"O": O, "C": [], "I": [], "I_moving": [], "axis_offsets": [], "poses": [], "P": [], "phi": []}
    step = 1e-6

    def frame(pose):
        R = rotation_matrix([pose[k] for k in ("q1", "q2", "q3", "q4")])
        return R, np.array([pose["x"], pose["y"], pose["z"]])
    for phi in phis:
        pose = fam.pose(phi)
        R, P = frame(pose)
        C = (R @ V.T).T + P
        # planar velocity field: v(X) = omega J (X - P) + vP
        (Ra, Pa), (Rb, Pb) = frame(fam.pose(phi + step)), frame(fam.pose(phi - step))
        vP = (Pa - Pb)[:2] / (2 * step)
        omega = ((Ra - Rb) @ R.T / (2 * step))[1, 0]
        I = P[:2] + np.array([-vP[1], vP[0]]) / omega
        c, s = np.cos(phi), np.sin(phi)
        out["I"].append(I)
        out["I_moving"].append(np.array([[c, s], [-s, c]]) @ (I - P[:2]))
        out["C"].append(C)
        out["P"].append(P[:2])
        out["phi"].append(phi)
        out["axis_offsets"].append([nd["n"][i] @ (C[i, :2] - O) for i in range(3)])
        out["poses"].append(pose)
    out = {k: (np.array(v) if k not in ("poses", "O") else v) for k, v in out.items()}
    out["fixed_fit"] = fit_circle(out["I"])
    out["moving_fit"] = fit_circle(out["I_moving"])
    Vbar, r, _ = out["moving_fit"]
    out["circumradius"] = r
    out["Vbar"] = Vbar
    rot = np.stack([np.stack([np.cos(out["phi"]), -np.sin(out["phi"])], -1),
                    np.stack([np.sin(out["phi"]), np.cos(out["phi"])], -1)], -2)
    out["G"] = np.einsum("nij,j->ni", rot, Vbar) + out["P"]
    return out


def cardanic_drawing(design: Design, actuated: dict, n: int = 8, phase: float = 0.0) -> dict:
    """Data for the posture figure (the paper's Figure 2) and its animation: n postures, the passive axes and the circles.

    The postures are at phi = phase + 2 pi k / n along the family (phi: rotation about z).
    The circles are those of :func:`cardanic_numeric` (computed from a finer sample).

    Returns
    -------
    dict
        ``poses``, ``axes_lines`` [(point, direction)], ``circles`` (centre path, fixed centrode,
        rolling circle at the first posture), ``circles_per_frame`` (the rolling circle follows the platform).
    """
    import numpy as np
    if not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    phis = phase + 2 * np.pi * np.arange(max(n, 12)) / max(n, 12)
    num = cardanic_numeric(design, actuated, phis)
    shown = cardanic_numeric(design, actuated, phase + 2 * np.pi * np.arange(n) / n)
    O, nd = _common_point(design, actuated)
    u = np.stack([np.cos(nd["theta"]), np.sin(nd["theta"])], axis=1)
    rc = num["circumradius"]
    fixed = {"centre path": (O, rc), "fixed centrode": (O, 2 * rc)}
    G = np.einsum("nij,j->ni", np.stack([np.stack([np.cos(shown["phi"]), -np.sin(shown["phi"])], -1),
                                        np.stack([np.sin(shown["phi"]), np.cos(shown["phi"])], -1)], -2),
                  num["Vbar"]) + shown["P"]
    per_frame = [dict(fixed, **{"rolling circle": (G[j], rc)}) for j in range(n)]
    return {"poses": shown["poses"], "axes_lines": [(O, u[i]) for i in range(3)],
            "circles": per_frame[0], "circles_per_frame": per_frame, "numeric": num}


def axes_concurrency_condition(design: Design):
    """When the three passive axes meet in one point (paper, §2.2, the concurrent-axes remark).

    In the plane, the passive axis of leg i is the line n_i . p = rho_iy (n_i the
    leg frame's y axis).  With lambda = (n2 x n3, n3 x n1, n1 x n2), sum lambda_i n_i = 0,
    so the three lines have a common point exactly when sum lambda_i rho_iy = 0
    (when two axes are parallel, this says that they coincide).

    Returns
    -------
    (list, sympy.Expr, list)
        lambda (exact, in the design's field), the concurrency condition (an expression
        equal to zero), and the angles between the axes in degrees (modulo 180).

    Examples
    --------
    >>> from ppps import paper_design
    >>> axes_concurrency_condition(paper_design())[1]
    sqrt(3)*rho1y/2 + sqrt(3)*rho2y/2 + sqrt(3)*rho3y/2
    """
    require_design(design)
    lam = list(planar_invariants(design).lam)
    condition = sp.expand(sum(l * S.rho[i + 1]["y"] for i, l in enumerate(lam)))
    a = design.leg_angles_deg
    angles = sorted({sp.nsimplify(sp.Rational(a[i]) - sp.Rational(a[j])) % 180 for i, j in ((0, 1), (1, 2), (0, 2))})
    return lam, condition, angles


def _solve_linear(eqs, design):
    """Solve equations linear in the actuated joints for their last-listed unknowns."""
    unknowns = []
    for e in eqs:
        cand = [v for v in (S.rho3y, S.rho2y, S.rho1y, S.rho3z, S.rho2z, S.rho1z)
                if sp.expand(e).has(v) and v not in unknowns]
        unknowns.append(cand[0])
    # linsolve, not solve: the joints are real symbols, and a component without real points has
    # complex constants
    sol = list(sp.linsolve([sp.expand(e) for e in eqs], unknowns))
    if len(sol) != 1 or any(v.has(*unknowns) for v in sol[0]):
        raise ArithmeticError(f"design {design.name!r}: could not solve {eqs} for {unknowns}")
    out = {}
    for k, v in zip(unknowns, sol[0]):
        re, im = sp.expand(v).as_independent(sp.I, as_Add=True) if v.has(sp.I) else (v, 0)
        out[k] = _field_normal(re, design.field) + (sp.I * _field_normal(sp.expand(im / sp.I), design.field)
                                                    if im != 0 else 0)
    return out


def restricted_polynomial(design: Design, equations) -> list:
    """The DKM polynomial's coefficients on the set cut out by ``equations`` (linear in the actuated
    joints, coefficients in the design's field), reduced in the field: all zero exactly when the
    polynomial vanishes identically there."""
    require_design(design)
    K = design.field
    sol = _solve_linear([K.to_generator(e) for e in equations], design)
    out = []
    for c in _dkm_coefficients_in_generator(design):
        e = sp.expand(c.xreplace(sol))  # sol: each unknown in terms of the others only
        re, im = e.as_independent(sp.I, as_Add=True) if e.has(sp.I) else (e, 0)
        out.append(K.reduce(re) + (sp.I * K.reduce(sp.expand(im / sp.I)) if im != 0 else 0))
    return out


def dropped_condition_polynomials(design: Design, component: SelfMotionComponent | None = None) -> list:
    """For each generator of an exact component: the DKM polynomial where only the others hold.

    Each entry is (dropped generator, substitution used, coefficients of the restricted
    polynomial).  A generator is needed when its restricted polynomial is not identically zero.
    The component defaults to the first one of :func:`ppps.self_motion_conditions`; it must
    have no named constants.
    """
    component = self_motion_conditions(design)[0] if component is None else component
    if component.constants:
        raise ValueError("the component's generators use named square roots outside the field")
    gens = list(component.generators)
    out = []
    for k, cond in enumerate(gens):
        kept = [c for j, c in enumerate(gens) if j != k]
        sol = _solve_linear([design.field.to_generator(c) for c in kept], design)
        out.append((cond, {a: design.field.from_generator(b) for a, b in sol.items()},
                    restricted_polynomial(design, kept)))
    return out


# ---------------------------------------------------------------------------
# Checks of the chapter on the direct kinematics (section 2.2), for any design
# ---------------------------------------------------------------------------
_HEIGHTS = (S.rho1z, S.rho2z, S.rho3z)


def equal_height_polynomial(design: Design) -> dict:
    """Eq. (19): the DKM polynomial at zero heights, and whether a common height h changes it.

    Returns
    -------
    dict
        ``polynomial`` (at rho_iz = 0, an expression in rho_1x), ``poly`` (the same as a Poly in
        rho_1x), ``height_free`` (the polynomial at rho_iz = h minus the one at 0 reduces to zero),
        ``common_factor`` (of its coefficients, monic, 1 when none), ``concurrency`` (d), and
        ``vanishes_on_concurrency`` (every coefficient vanishes where also d = 0),
        ``leading_at_common_height`` (the leading coefficient of D at equal heights, reduced).

    Examples
    --------
    >>> from ppps import paper_design
    >>> q = equal_height_polynomial(paper_design())
    >>> q["poly"].degree(), q["height_free"], q["vanishes_on_concurrency"], q["leading_at_common_height"]
    (2, True, True, 0)
    """
    K = design.field
    P = dkm_polynomial(design)
    # the expression from the coefficients (Poly.as_expr over EX tests every coefficient for zero)
    expr = sp.Add(*(c * S.rho1x**k for k, c in enumerate(reversed(P.all_coeffs()))))
    at_zero = sp.expand(expr.xreplace(dict.fromkeys(_HEIGHTS, sp.Integer(0))))
    at_h = sp.expand(expr.xreplace(dict.fromkeys(_HEIGHTS, h)))
    poly = sp.Poly(at_zero, S.rho1x)
    common = sp.Integer(0)
    for c in (K.to_generator(c) for c in poly.all_coeffs()):
        common = sp.gcd(common, c) if c != 0 else common
    free = sorted(common.free_symbols - {K.generator}, key=str)
    common = sp.factor(K.from_generator(sp.Poly(common, *free).monic().as_expr())) if free else sp.Integer(1)
    d = planar_invariants(design).concurrency
    return {"polynomial": at_zero, "poly": poly, "height_free": K.reduce(K.to_generator(at_h - at_zero)) == 0,
            "common_factor": common, "concurrency": d,
            "vanishes_on_concurrency": all(c == 0 for c in restricted_polynomial(design, [d, *_HEIGHTS])),
            "leading_at_common_height": K.reduce(K.to_generator(sp.expand(P.all_coeffs()[0].xreplace(
                dict.fromkeys(_HEIGHTS, h)))))}


def generator_matrix(design: Design, component: SelfMotionComponent) -> tuple:
    """Numeric (A, b), complex, with the component's generators = A @ actuated + b (they are linear)."""
    gens = [sp.expand(design.field.numeric(g)) for g in component.exact_generators()]
    A = np.array([[complex(sp.N(g.coeff(s), 20)) for s in S.actuated] for g in gens])
    b = np.array([complex(sp.N(g.subs({s: 0 for s in S.actuated}), 20)) for g in gens])
    return A, b


def check_component(design: Design, component: SelfMotionComponent, rng, n: int = 5, step: float = 1e-3) -> dict:
    """One self-motion component checked (§2.2): infinite fibres on it, finite ones off it, D = 0 on it.

    On a real component, ``n`` random points (:func:`component_point`) must carry a positive-dimensional
    fibre of :func:`ppps.direct_kinematics`, and each moved off it by ``step`` along each generator
    must not.  The DKM polynomial must vanish on the component: proved by substitution and reduction
    in the field when the generators are exact in it (and then each generator is needed: without it
    the polynomial is not zero), otherwise measured at ``n`` numeric (complex) points.

    Returns
    -------
    dict
        ``real``, ``independent`` (the generators are independent linear equations), ``on``, ``off``,
        ``off_total``, ``n``, ``exact`` (proved rather than measured), ``vanishes``, ``size`` (largest
        coefficient at the measured points; 0 when exact), ``needed`` (for each generator whether it
        is needed, for a real exact component; else None).
    """
    A, b = generator_matrix(design, component)
    out = {"real": component.real, "n": n, "on": 0, "off": 0, "off_total": 0, "needed": None, "size": 0.0,
           "independent": np.abs(A.imag).max() < 1e-12 and np.linalg.matrix_rank(A.real) == len(A),
           "exact": not component.constants}
    if component.real:
        pinv = np.linalg.pinv(A.real)
        for _ in range(n):
            pt = component_point(design, component, rng)
            out["on"] += direct_kinematics(design, pt).positive_dimensional
            x = np.array([pt[s] for s in ACTUATED_NAMES])
            for e in np.eye(len(A)) * step:
                out["off_total"] += 1
                out["off"] += not direct_kinematics(design, dict(zip(ACTUATED_NAMES, x + pinv @ e))).positive_dimensional
    if out["exact"]:
        out["vanishes"] = all(r == 0 for r in restricted_polynomial(design, component.generators))
        if component.real:
            out["needed"] = [any(r != 0 for r in rest) for _, _, rest in dropped_condition_polynomials(design, component)]
        return out
    points = []
    for _ in range(n):
        x = rng.uniform(-0.5, 0.5, 6).astype(complex)
        points.append(x - np.linalg.pinv(A) @ (A @ x + b))
    out["size"] = max(float(np.max(np.abs(dkm_polynomial_coefficients(design, dict(zip(ACTUATED_NAMES, x))))))
                      for x in points)
    out["vanishes"] = out["size"] < 1e-9
    return out


def concurrency_remainders(design: Design, conditions) -> list:
    """For each component: the concurrency condition minus the multiple of its first generator that
    matches one rho_iy coefficient, reduced in the field (all zero: concurrency is a condition of every
    component, the concurrent-axes remark of §2.2)."""
    K = design.field
    conc = axes_concurrency_condition(design)[1]
    out = []
    for c in conditions:
        g = c.generators[0]
        v = next(s for s in (S.rho1y, S.rho2y, S.rho3y) if g.has(s))
        ratio = sp.Poly(conc, *S.actuated).coeff_monomial(v) / sp.Poly(g, *S.actuated).coeff_monomial(v)
        out.append(K.reduce(K.to_generator(sp.expand(conc - ratio * g))))
    return out


def axes_angles(design: Design) -> dict:
    """The angles between the passive axes (§2.2): directed, from axis 1 to 2, 2 to 3 and 3 to 1
    (differences of the leg angles modulo 360°), and as undirected lines (between 0° and 90°).

    Examples
    --------
    >>> from ppps import paper_design
    >>> a = axes_angles(paper_design())
    >>> a["directed"], a["lines"], a["parallel"]
    ([120, 120, 120], [60, 60, 60], False)
    """
    th = [sp.nsimplify(a) for a in design.leg_angles_deg]
    directed = [sp.Mod(th[j] - th[i], 360) for i, j in ((0, 1), (1, 2), (2, 0))]
    return {"directed": directed, "lines": [sp.Min(x % 180, 180 - x % 180) for x in directed],
            "parallel": any(a == 0 for a in axes_concurrency_condition(design)[2])}


def home_solution_set(design: Design) -> dict:
    """The complete solution set at the home actuated values rho_iy = rho_iz = 0 (§2.2), exact and numeric.

    Returns
    -------
    dict
        ``pieces`` (:func:`solution_components` at the home values, in order), ``isolated`` (one dict
        per real isolated mode: ``exact``, ``float``, ``r33``, ``is_home`` (it is the pose of Figure 1),
        in the order of the pieces), ``families`` (the pieces of dimension ≥ 1), ``home_pose``
        (Figure 1's pose, floats), ``home_is_solution`` (that pose has these actuated values),
        ``home_isolated`` (it is one of the isolated modes), ``numeric`` (:func:`ppps.direct_kinematics`
        at the home values).

    Examples
    --------
    >>> from ppps import paper_design
    >>> s = home_solution_set(paper_design())
    >>> len(s["families"]), len(s["isolated"]), s["home_isolated"], s["numeric"].positive_dimensional
    (1, 2, True, True)
    """
    from .kinematics import home_pose, inverse_kinematics
    pieces = solution_components(design, dict.fromkeys(ACTUATED_NAMES, 0))
    home = {k: float(design.field.numeric(v)) for k, v in home_pose(design).items()}
    ik = inverse_kinematics(design, home)
    isolated = [{"exact": p, "float": fl, "r33": r33, "is_home": same_pose(fl, home, 1e-9)}
                for c in pieces if c["dimension"] == 0 for p, fl, r33 in zip(c["points"], c["float_points"], c["r33"])]
    return {"pieces": pieces, "isolated": isolated, "families": [c for c in pieces if c["dimension"] >= 1],
            "home_pose": home, "home_is_solution": max(abs(ik[k]) for k in ACTUATED_NAMES) < 1e-9,
            "home_isolated": any(p["is_home"] for p in isolated),
            "numeric": direct_kinematics(design, dict.fromkeys(ACTUATED_NAMES, 0.0))}


def measured_motions(design: Design, conditions, rng, phis) -> list:
    """The planar motion of each real self-motion component, measured (:func:`cardanic_numeric`).

    At one random point of each real component (:func:`component_point`): the rolling-circle radius r,
    the fits of both centrodes, the distance of the fixed centrode's centre from the common point O,
    the largest distance of a vertex from its axis and the inverse-kinematics error of the sampled
    modes; the motion counts as Cardanic when every deviation is below 10⁻⁶ (times the edge if larger).

    Returns
    -------
    list of dict
        ``k`` (the component's number, from 1), ``component``, ``point``, ``num``, ``dev`` (the
        deviations by name), ``ik``, ``r`` (moving centrode radius), ``R`` (fixed centrode radius),
        ``cardanic``.
    """
    from .kinematics import inverse_kinematics
    out = []
    for k, c in enumerate(conditions, start=1):
        if not c.real:
            continue
        pt = component_point(design, c, rng)
        num = cardanic_numeric(design, pt, phis)
        (cf, rf, resf), (cm, rm, resm) = num["fixed_fit"], num["moving_fit"]
        dev = {"fixed centrode fit": resf, "moving centrode fit": resm,
               "|centre - O|": float(np.linalg.norm(cf - np.asarray(num["O"]))),
               "R_fixed - 2 r": abs(rf - 2 * rm), "n_i.(C_i - O)": float(np.max(np.abs(num["axis_offsets"])))}
        ik = max(max(abs(inverse_kinematics(design, p)[a] - pt[a]) for a in ACTUATED_NAMES) for p in num["poses"])
        out.append({"k": k, "component": c, "point": pt, "num": num, "dev": dev, "ik": ik, "r": rm, "R": rf,
                    "cardanic": max(dev.values()) < 1e-6 * max(1.0, float(design.edge))})
    return out


def exact_cardanic_motion(design: Design, component: SelfMotionComponent) -> dict:
    """The family of a horizontal component solved exactly, and whether it is exactly Cardanic (§2.2).

    Exactly Cardanic: the six constraint equations vanish on the family (:func:`family_residuals`), the
    centroid G stays at the circumradius r = e/√3 from O, the instantaneous centre at 2r from O and at r
    from the centroid in the platform, and every vertex on its axis (:func:`cardanic_geometry`).

    Returns
    -------
    dict
        ``kind`` and ``family`` (:func:`cardanic_family`), ``residuals``, ``geometry``, ``holds``.
    """
    kind, fam = cardanic_family(design, component)
    residuals = family_residuals(design, component)
    geo = cardanic_geometry(design, component)
    rc2 = geo["circumradius2"]
    holds = (all(r == 0 for r in residuals) and geo["centre_radius2"] == rc2 and geo["fixed_centrode_radius2"] == 4 * rc2
             and geo["moving_centrode_radius2"] == rc2 and geo["axis_offsets"] == [0, 0, 0]
             and geo["third_normal_check"] == 0)
    return {"kind": kind, "family": fam, "residuals": residuals, "geometry": geo, "holds": holds}


def cardanic_deviation(design: Design, actuated: dict, phis) -> dict:
    """How far the family at ``actuated`` is from a Cardanic motion of radius r (largest deviations):
    ``|G-O| - r``, ``|I-O| - 2r`` and ``n_i.(C_i - O)`` over the angles ``phis``."""
    num = cardanic_numeric(design, actuated, phis)
    O, r = np.asarray(num["O"]), num["circumradius"]
    return {"|G-O| - r": float(np.max(np.abs(np.linalg.norm(num["G"] - O, axis=1) - r))),
            "|I-O| - 2r": float(np.max(np.abs(np.linalg.norm(num["I"] - O, axis=1) - 2 * r))),
            "n_i.(C_i - O)": float(np.max(np.abs(num["axis_offsets"])))}


def figure_base(design: Design, component: SelfMotionComponent, numeric_home, rng) -> tuple:
    """Actuated values at which to draw a component's self-motion (Figure 2): the home values when the
    solver finds a family of that component's tilt sign there, else a random point of the component.

    Returns
    -------
    (bool, dict)
        Whether the home values are used, and the actuated values (floats).
    """
    tilt = component.tilt[2]
    down = tilt is not None and float(design.field.numeric(_substitute(tilt, dict(component.constants)))) < 0
    at_home = numeric_home.positive_dimensional and any(
        f.branch == ("R33 <= 0" if down else "R33 >= 0") for f in numeric_home.families)
    return at_home, (dict.fromkeys(ACTUATED_NAMES, 0.0) if at_home else component_point(design, component, rng))


def slice_locus(design: Design, components, base: dict, names: tuple, u, span: float) -> list:
    """Where the plane of actuated values through ``base`` in which only the joints ``names`` = (u, v)
    vary meets the given real components: a list of (u values, v values), a point or a line.

    ``u`` gives the abscissae of a line; a line u = const is drawn over v within ``span`` of base[v].
    """
    out = []
    iu, iv = ACTUATED_NAMES.index(names[0]), ACTUATED_NAMES.index(names[1])
    x0 = np.array([base[a] for a in ACTUATED_NAMES])
    for c in components:
        A, b = generator_matrix(design, c)
        A = A.real
        rhs = -(b.real + A @ x0 - A[:, iu] * x0[iu] - A[:, iv] * x0[iv])
        M = A[:, [iu, iv]]
        sol, *_ = np.linalg.lstsq(M, rhs, rcond=None)
        if np.abs(M @ sol - rhs).max() > 1e-9:
            continue
        rank = np.linalg.matrix_rank(M, tol=1e-9)
        if rank == 2:
            out.append((np.array([sol[0]]), np.array([sol[1]])))
        elif rank == 1:
            row = M[np.argmax(np.abs(M).sum(axis=1))]
            if abs(row[1]) > 1e-9:
                out.append((u, sol[1] + (sol[0] - u) * row[0] / row[1]))
            else:
                out.append((np.full(len(u), sol[0]), np.linspace(base[names[1]] - span, base[names[1]] + span, len(u))))
    return out


def solution_map_slices(design: Design, base: dict, components, n: int) -> list:
    """The number of real assembly modes (:func:`ppps.dkm.count_real_solutions`, -1 for a self-motion)
    on two n x n slices of the actuated space through ``base``: (rho1y, rho1z) and (rho1y, rho2y).

    Returns
    -------
    list of dict
        Per slice: ``names`` (the two joints), ``u``, ``v`` (the axes), ``counts`` (n x n, rows along v),
        ``locus`` (:func:`slice_locus` of the real ``components``).
    """
    from .dkm import count_real_solutions
    e = float(design.edge)
    out = []
    for names, half in ((("rho1y", "rho1z"), 1.2 * e), (("rho1y", "rho2y"), 2.2 * e)):
        u = base[names[0]] + np.linspace(-2.2 * e, 2.2 * e, n)
        v = base[names[1]] + np.linspace(-half, half, n)
        U, V = np.meshgrid(u, v)
        out.append({"names": names, "u": u, "v": v, "counts": count_real_solutions(design, dict(base, **{names[0]: U, names[1]: V})),
                    "locus": slice_locus(design, components, base, names, u, 2.2 * e)})
    return out


def solution_map_agreement(design: Design, base: dict, slice_: dict, rng, n: int = 60) -> int:
    """At how many of ``n`` random grid points of a slice the vectorised count equals the scalar solver's."""
    i_j = rng.integers(0, len(slice_["u"]), size=(n, 2))
    a, b = slice_["names"]
    agree = 0
    for i, j in i_j:
        s = direct_kinematics(design, dict(base, **{a: slice_["u"][j], b: slice_["v"][i]}))
        agree += int(slice_["counts"][i, j]) == (-1 if s.positive_dimensional else len(s.poses))
    return agree


def sigma_cofactors(poly, form=None) -> tuple:
    """The coefficients of a polynomial divided by form², form = rho1y + rho2y + rho3y by default
    (the paper's remark after Eq. (19)), factored, and the coefficients where form = 0 (solved for rho3y).

    Examples
    --------
    >>> x = sp.Symbol("x"); s = S.rho1y + S.rho2y + S.rho3y
    >>> sigma_cofactors(sp.Poly(s**2 * x**2 + 3 * s**2, x))
    ([1, 0, 3], [0, 0, 0])
    """
    form = S.rho1y + S.rho2y + S.rho3y if form is None else form
    solved = sp.solve(form, S.rho3y)[0]
    return ([sp.factor(sp.cancel(c / form**2)) for c in poly.all_coeffs()],
            [sp.expand(c.subs(S.rho3y, solved)) for c in poly.all_coeffs()])
