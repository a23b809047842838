"""Velocity Jacobians and parallel singularities (paper, section 3, Eqs. (20)-(22), Figure 3).

Twist convention
----------------
The twist of the platform is ``t = [v, omega]`` where ``v = dP/dt`` is the
velocity of the platform's reference point P = C1 (the vertex whose
coordinates are x, y, z) and ``omega`` is the angular velocity expressed in the
*world* (base) frame.  For a unit quaternion q (scalar first) the rates are
``dq/dt = 1/2 (0, omega) * q`` (quaternion product), i.e.
``dq/dt = E(q) omega`` with :func:`quaternion_rate_matrix`.

The Jacobians come from differentiating the six constraint equations
``F(pose, rho) = 0`` of :func:`ppps.constraint_equations` with respect to time
(paper, Eq. (20))::

    dF/dt = (dF/dpose) T(q) t + (dF/drho) rho_dot = A t + B rho_dot = 0,
    T(q) = blockdiag(I_3, E(q)),

with rho_dot the six actuated joint rates in the paper's order
(rho1y, rho1z, rho2y, rho2z, rho3y, rho3z).
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from . import symbols as S
from .algebra import proportionality, reduce_unit_norm, unit_norm
from .design import Design
from .geometry import rotation_matrix
from .kinematics import constraint_equations, constraint_equations_from, inverse_kinematics, validate_pose
from .memo import shared_result
from .numberfield import time_budget

__all__ = [
    "quaternion_rate_matrix", "jacobians", "parallel_singularity", "eliminate_q1",
    "singularity_surfaces", "classify_quadric", "surface_sheets", "kept_sheets", "surface_mesh", "singular_mask", "nearest_singular_orientation",
    "singular_family_orientations",
    "jacobian_function", "finite_difference_jacobian", "smallest_singular_value",
    "quaternion_product", "random_unit_quaternions", "great_circle_scan",
    "jacobians_of", "general_parallel_singularity", "GeneralSingularity", "LAYOUT_COS", "LAYOUT_SIN", "EDGE", "THETA",
    "quadratic_form_in_rotation", "rotation_form_latex", "unit_quaternion_identity", "tilt_torsion_quaternion",
    "in_tilt_torsion", "tilt_torsion_rotation", "layout_factor_tilt_torsion", "Twist", "uncontrolled_twists", "AZIMUTH", "TILT", "TORSION",
    "layout_coefficients", "det_A_tilt_torsion", "twist_geometry",
    "REFERENCE_SHIFT", "frame_change_determinants", "DetAFactorization", "det_A_factorization",
    "LAYOUT_COEFFICIENTS", "layout_form", "GeneralLayoutCheck", "general_layout_check", "orientation_pose",
    "pose_orientation", "random_position_poses", "position_independence", "finite_difference_errors",
    "elimination_check", "sphere_meet", "VERTICAL_FACTOR", "block_factors", "variables_of",
    "rotation_form_identities", "tilt_torsion_error", "horizontal_lines_concurrency", "sigma_min_on_surfaces",
    "surface_distances", "sigma_min_away", "scan_summary", "design_comparison",
]

_ORIENTATION = (S.q2, S.q3, S.q4)


def _check_design(design):
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")


def quaternion_rate_matrix(q) -> sp.Matrix:
    """The 4 x 3 matrix E(q) with dq/dt = E(q) omega, omega in the world frame.

    It is ``dq/dt = 1/2 (0, omega) * q`` written as a matrix (the kinematics of
    a scalar-first unit quaternion); used to turn the derivative of the
    constraint equations into the Jacobian A of Eq. (20).

    Examples
    --------
    >>> quaternion_rate_matrix((1, 0, 0, 0))
    Matrix([
    [  0,   0,   0],
    [1/2,   0,   0],
    [  0, 1/2,   0],
    [  0,   0, 1/2]])
    """
    if len(q) != 4:
        raise ValueError(f"a quaternion has four components (q1, q2, q3, q4), got {len(q)}")
    a, b, c, d = (sp.sympify(v) for v in q)
    return sp.Rational(1, 2) * sp.Matrix([[-b, -c, -d], [a, d, -c], [-d, a, b], [c, -b, a]])


def jacobians(design: Design):
    """The parallel and serial Jacobians (A, B) with A t + B rho_dot = 0 (paper, Eq. (20)).

    Parameters
    ----------
    design : Design

    Returns
    -------
    (A, B) : tuple of 6 x 6 SymPy matrices
        ``A = (dF/dpose) T(q)`` acts on the twist t = [v, omega] (velocity of
        C1, world-frame angular velocity; see the module docstring);
        ``B = dF/drho`` acts on the actuated rates in the paper's order.
        A depends on q1..q4 only; its angular columns are homogeneous
        quadratics in q (the constants of R drop out when differentiated).

    Examples
    --------
    >>> from ppps import paper_design
    >>> A, B = jacobians(paper_design())
    >>> B == sp.eye(6), A.shape
    (True, (6, 6))
    >>> A.free_symbols <= set(S.quaternion)
    True
    """
    _check_design(design)
    A, B = _jacobians(design)
    return A.copy(), B.copy()


def jacobians_of(equations, reduce=sp.expand):
    """(A, B) of Eq. (20) for any six constraint equations F(pose, rho) = 0 (see :func:`jacobians`)."""
    F = sp.Matrix(list(equations))
    T = sp.diag(sp.eye(3), quaternion_rate_matrix(S.quaternion))
    A = (F.jacobian(S.pose) * T).applyfunc(reduce)
    B = F.jacobian(S.actuated).applyfunc(reduce)
    return A, B


@functools.lru_cache(maxsize=None)
def _jacobians(design: Design):
    return jacobians_of(constraint_equations(design), design.field.reduce)


@functools.lru_cache(maxsize=None)
def _det_A_in_generator(design: Design) -> sp.Expr:
    """det A, exact, in the generator's form of the design's field (expanded, reduced).

    The determinant is taken over the polynomial ring Q[q, gamma_N] (SymPy's ``DomainMatrix``,
    fraction-free), then reduced modulo the minimal polynomial of gamma_N: the same polynomial as
    Berkowitz's expansion of the expression matrix, without its expression trees.
    """
    K = design.field
    A, _ = _jacobians(design)
    with time_budget(design, "det A"):
        M = DomainMatrix.from_Matrix(A.applyfunc(K.to_generator))
        return K.reduce(M.domain.to_sympy(M.det()))


@functools.lru_cache(maxsize=None)
def _det_A(design: Design) -> sp.Expr:
    """det A, exact, in the reader's form of the design's field."""
    return design.field.from_generator(_det_A_in_generator(design))


# ---------------------------------------------------------------------------
# The general layout: det A with the leg directions as symbols
# ---------------------------------------------------------------------------
#: cos and sin of the three leg-frame angles, and the platform edge, for the general layout.
LAYOUT_COS = sp.symbols("c1:4", real=True)
#: the sines s1, s2, s3 of the leg-frame angles, for the general layout
LAYOUT_SIN = sp.symbols("s1:4", real=True)
#: the platform edge e, for the general layout
EDGE = sp.Symbol("e", positive=True)
#: The leg-frame angles, for the trigonometric form of the general result.
THETA = sp.symbols("theta1:4", real=True)


@dataclass(frozen=True)
class GeneralSingularity:
    """det A for a symbolic layout (every layout whose passive axes are horizontal): Eq. (21) for any design.

    ``det A = constant * |q|^2 * prod(common) * layout_factor``, exactly (no unit norm used).

    Attributes
    ----------
    constant : sympy.Expr
        The numeric factor times the power of the edge.
    common : list
        Factors that do not depend on the layout (R33 = q1^2 - q2^2 - q3^2 + q4^2 on unit quaternions).
    layout_factor : sympy.Expr
        The layout-dependent quadratic form, in q and the symbols c_i, s_i.
    coefficients : dict
        ``{"upright": (X1, Y1), "flipped": (X2, Y2)}`` with
        layout_factor = sqrt(3) (X1 (q1^2 - q4^2) + 2 Y1 q1 q4 - X2 (q2^2 - q3^2) - 2 Y2 q2 q3),
        X, Y written with the leg angles theta_i.
    """

    determinant: sp.Expr
    constant: sp.Expr
    common: list
    layout_factor: sp.Expr

    @functools.cached_property
    def coefficients(self) -> dict:
        """The layout factor's coefficients written with the leg angles (see the class docstring)."""
        trig = {**dict(zip(LAYOUT_COS, (sp.cos(t) for t in THETA))), **dict(zip(LAYOUT_SIN, (sp.sin(t) for t in THETA)))}
        P = sp.Poly(self.layout_factor, *S.quaternion)

        def coefficient(monom, scale):
            return sp.factor(sp.trigsimp(sp.fu(sp.expand(P.coeff_monomial(monom) * scale).subs(trig))))
        q1, q2, q3, q4 = S.quaternion
        return {"upright": (coefficient(q1**2, 1 / sp.sqrt(3)), coefficient(q1 * q4, 1 / (2 * sp.sqrt(3)))),
                "flipped": (coefficient(q2**2, -1 / sp.sqrt(3)), coefficient(q2 * q3, -1 / (2 * sp.sqrt(3))))}


@shared_result
def general_parallel_singularity() -> GeneralSingularity:
    """det A factored once for a symbolic layout (paper, Eq. (21), for every horizontal layout).

    The constraint equations are written with the leg directions (c_i, s_i) = (cos theta_i,
    sin theta_i) and the edge e as symbols, det A is expanded (Berkowitz) and factored over
    Q(sqrt 3)[c, s, e, q].  The result: det A = (e^3 / 4) ``|q|^2`` (q1^2 - q2^2 - q3^2 + q4^2) L,
    where only L depends on the layout; L is a quadratic form in q whose coefficients are
    trilinear in the leg directions.

    Examples
    --------
    >>> G = general_parallel_singularity()
    >>> G.constant, G.common
    (e**3/4, [q1**2 - q2**2 - q3**2 + q4**2])
    """
    from .geometry import frame_matrix, vertices_in_frames
    # sqrt(3) as a free variable r3 during the factorization: python-flint's multivariate factoring is
    # deterministic (SymPy's Wang algorithm, with random evaluation points, can stall on this polynomial)
    r3 = sp.Symbol("r3")
    h = r3 / 2
    points = [sp.Matrix([0, 0, 0]), sp.Matrix([-h * EDGE, EDGE / 2, 0]), sp.Matrix([-h * EDGE, -EDGE / 2, 0])]
    frames = [frame_matrix(c, s_) for c, s_ in zip(LAYOUT_COS, LAYOUT_SIN)]
    equations = constraint_equations_from(vertices_in_frames(frames, points))
    A, _ = jacobians_of(equations)
    det_r3 = sp.expand(A.det(method="berkowitz"))
    constant, pieces = _flint_factor_list(det_r3)
    constant = sp.sympify(constant).subs(r3, sp.sqrt(3))
    pieces = [(sp.expand(f.subs(r3, sp.sqrt(3))), m) for f, m in pieces]
    det = sp.expand(det_r3.subs(r3, sp.sqrt(3)))
    norm = unit_norm() + 1
    const, common, layout = constant, [], sp.Integer(1)
    for f, m in pieces:
        if not f.free_symbols & set(S.quaternion):
            const *= f**m
        elif proportionality(f, norm) is not None:
            continue
        elif f.free_symbols & set(LAYOUT_COS + LAYOUT_SIN):
            layout *= f**m
        else:
            common.append(_normalized(f))
            const *= sp.Poly(f, *S.quaternion).LC() ** m
    # the platform's sqrt(3) belongs to the layout factor (its coefficients are sqrt(3) times trig terms)
    const, layout = sp.nsimplify(const / sp.sqrt(3)), sp.sqrt(3) * layout
    return GeneralSingularity(det, const, common, sp.expand(layout))


def _flint_factor_list(expr):
    """(constant, [(factor, multiplicity)]) of a polynomial with rational coefficients, by python-flint."""
    import flint

    gens = sorted(expr.free_symbols, key=str)
    ctx = flint.fmpq_mpoly_ctx.get(tuple(str(g) for g in gens), "lex")
    poly = sp.Poly(expr, *gens)
    f = ctx.from_dict({m: flint.fmpq(int(c.p), int(c.q)) for m, c in poly.terms()})
    constant, factors = f.factor()

    def back(p):
        return sp.Add(*(sp.Rational(int(c.p), int(c.q)) * sp.Mul(*(g**k for g, k in zip(gens, m)))
                        for m, c in p.to_dict().items()))
    return sp.Rational(int(constant.p), int(constant.q)), [(back(p), int(k)) for p, k in factors]


def _layout_values(design: Design) -> dict:
    """The symbols of the general layout replaced by the design's exact numbers (generator form)."""
    from .geometry import leg_direction
    K = design.field
    values = {EDGE: design.edge}
    for i in (1, 2, 3):
        c, s_ = leg_direction(design, i)
        values[LAYOUT_COS[i - 1]] = K.to_generator(c)
        values[LAYOUT_SIN[i - 1]] = K.to_generator(s_)
    return values


def _normalized(f) -> sp.Expr:
    """``f`` made primitive with a positive leading coefficient (lex order q1 > ... > q4).

    Coefficients may lie in a design's field (the generator gamma_N appears): the sign of
    the leading coefficient is then read from its value.
    """
    gens = [s for s in S.quaternion if s in f.free_symbols]
    p = sp.Poly(f, *gens)
    p = p.primitive()[1]
    lc = p.LC()
    value = lc.xreplace({g: _generator_value(g) for g in lc.free_symbols}) if lc.free_symbols else lc
    if value < 0:
        p = -p
    return p.as_expr()


def _generator_value(symbol):
    """2 cos(2 pi / N) for the field generator ``gammaN`` (see :mod:`ppps.numberfield`)."""
    name = str(symbol)
    if not (name.startswith("gamma") and name[5:].isdigit()):
        raise ValueError(f"unexpected symbol {symbol} in a coefficient")
    return 2 * sp.cos(2 * sp.pi / int(name[5:]))


def _is_generator(symbol) -> bool:
    name = str(symbol)
    return name.startswith("gamma") and name[5:].isdigit()


def _factor(expr):
    """(constant, [(factor, multiplicity)]) of a polynomial in q, factors normalized."""
    expr = sp.expand(expr)
    gens = [s for s in S.quaternion if s in expr.free_symbols]
    lc = sp.Poly(expr, *gens).LC()
    monic = sp.expand(expr / lc)
    coeffs = sp.Poly(monic, *gens).coeffs()
    if not all(c.is_rational for c in coeffs):
        lc, monic = sp.Integer(1), expr
    _, pieces = sp.factor_list(monic, *gens)
    factors = [(_normalized(f), m) for f, m in pieces if f.free_symbols]
    product = sp.Mul(*(f**m for f, m in factors))
    constant = sp.nsimplify(sp.radsimp(sp.cancel(expr / product)))
    if sp.expand(expr - constant * product) != 0:  # pragma: no cover - a sympy failure
        raise RuntimeError("factorization does not reproduce the polynomial")
    return constant, factors


def _order_key(item):
    f, _ = item
    return (sp.Poly(f, *S.quaternion).total_degree(), sp.default_sort_key(f))


def parallel_singularity(design: Design):
    """det A factorized on the unit quaternions (paper, Eq. (21)).

    det A is a homogeneous polynomial of degree 6 in q1..q4.  It is factored
    over the rationals (after dividing by its leading coefficient); every
    factor proportional to q1^2 + q2^2 + q3^2 + q4^2 equals one on unit
    quaternions and is folded into the constant.  That is the only use of the
    unit-norm relation: the result equals det A exactly when multiplied by the
    dropped powers of ``|q|^2``, and equals it modulo the unit-norm relation as is.

    Returns
    -------
    (constant, [(factor, multiplicity), ...])
        ``det A = constant * prod(factor**multiplicity)`` modulo
        ``q1^2 + q2^2 + q3^2 + q4^2 - 1``; factors are primitive with
        integer coefficients and a positive leading coefficient, sorted by
        degree.

    Examples
    --------
    >>> from ppps import paper_design
    >>> c, factors = parallel_singularity(paper_design())
    >>> c
    3*sqrt(3)/4
    >>> factors
    [(q1 - q4, 1), (q1 + q4, 1), (q1**2 - q2**2 - q3**2 + q4**2, 1)]
    """
    _check_design(design)
    return _parallel_singularity(design)


@functools.lru_cache(maxsize=None)
def _parallel_singularity(design: Design):
    K = design.field
    G = general_parallel_singularity()
    values = _layout_values(design)
    sqrt3 = K.to_generator(sp.sqrt(3))
    layout = K.reduce(sp.expand(G.layout_factor.xreplace({sp.sqrt(3): sqrt3}).xreplace(values)))
    constant = K.to_generator(G.constant.xreplace(values))
    # the specialized general result must be this design's det A, the whole polynomial, exactly
    product = constant * (unit_norm() + 1) * sp.Mul(*G.common) * layout
    if not _is_det_A(design, product):  # pragma: no cover - guards the general result
        raise RuntimeError(f"design {design.name!r}: det A differs from the specialized general factorization")
    factors = [(f, 1) for f in G.common]
    if layout == 0:
        return sp.Integer(0), []
    scalar, pieces = _split_layout_factor(layout, K, design)
    lead = scalar
    for f, m in pieces:
        monic, c = _monic_in_field(f, K)
        factors.append((monic, m))
        lead *= c**m
    constant = K.from_generator(K.reduce(constant * lead))
    factors = [(K.from_generator(f), m) for f, m in factors]
    factors.sort(key=_order_key)
    return _tidy_constant(constant), factors


def _is_det_A(design: Design, product) -> bool:
    """Whether ``product`` (a polynomial in q over the design's field, in the generator's form) is det A
    of ``design``: the difference, reduced in the field, is the zero polynomial.

    Examples
    --------
    >>> from ppps import paper_design
    >>> det = _det_A_in_generator(paper_design())
    >>> _is_det_A(paper_design(), det), _is_det_A(paper_design(), 2 * det)
    (True, False)
    """
    return design.field.reduce(sp.expand(_det_A_in_generator(design) - product)) == 0


def _tidy_constant(c):
    return sp.nsimplify(sp.radsimp(c)) if not c.free_symbols else sp.expand(c)


def _monic_in_field(f, K):
    """(f / c, c) with c in K chosen so that f / c has leading coefficient 1 (lex q1 > ... > q4)
    when c is rational, else made primitive with a positive leading coefficient."""
    from .selfmotion import _inverse
    p = sp.Poly(f, *S.quaternion)
    lc = p.LC()
    if not lc.free_symbols and lc.is_Rational:
        g = sp.Poly(f, *S.quaternion).primitive()[0]
        g = g if lc > 0 else -g
        return sp.expand(f / g), g
    return K.reduce(sp.expand(f * _inverse(lc, K))), lc


def _split_layout_factor(layout, K, design):
    """The layout factor L split into irreducible factors over K.

    L = B_1(q1, q4) + B_2(q2, q3) with two binary forms X(a^2 - b^2) + 2 Y a b, each zero or
    of rank two; with both non-zero L has rank four and is irreducible.  A single non-zero
    block splits into two linear forms over K exactly when X^2 + Y^2 is a square in K,
    which is decided by factoring t^2 - (X^2 + Y^2) over K.
    """
    q1, q2, q3, q4 = S.quaternion
    P = sp.Poly(layout, *S.quaternion)
    X1, Y1 = P.coeff_monomial(q1**2), P.coeff_monomial(q1 * q4) / 2
    X2, Y2 = -P.coeff_monomial(q2**2), -P.coeff_monomial(q2 * q3) / 2
    rebuilt = X1 * (q1**2 - q4**2) + 2 * Y1 * q1 * q4 - X2 * (q2**2 - q3**2) - 2 * Y2 * q2 * q3
    if sp.expand(layout - rebuilt) != 0:  # pragma: no cover - the general result fixes this shape
        raise RuntimeError("the layout factor is not of the form B1(q1, q4) + B2(q2, q3)")
    blocks = [(X1, Y1, q1, q4, 1), (X2, Y2, q2, q3, -1)]
    nonzero = [b for b in blocks if K.reduce(b[0]) != 0 or K.reduce(b[1]) != 0]
    if len(nonzero) != 1:
        return sp.Integer(1), [(layout, 1)]
    X, Y, a, b, sign = nonzero[0]
    # sign * (X (a^2 - b^2) + 2 Y a b) = sign * X (a - r1 b)(a - r2 b), r = (-Y +- sqrt(X^2 + Y^2)) / X
    t = sp.Symbol("t")
    N = K.reduce(X**2 + Y**2)
    with time_budget(design, "square root in the number field"):
        root = _field_sqrt(N, K, t)
    if root is None:
        return sp.Integer(1), [(layout, 1)]
    if K.reduce(X) == 0:   # 2 Y a b
        return K.reduce(sign * 2 * Y), [(a, 1), (b, 1)]
    from .selfmotion import _inverse
    invX = _inverse(X, K)
    r1, r2 = (K.reduce(sp.expand((-Y + sg * root) * invX)) for sg in (1, -1))
    lin1, lin2 = sp.expand(a - r1 * b), sp.expand(a - r2 * b)
    if K.reduce(sp.expand(sign * X * lin1 * lin2 - (layout))) != 0:  # pragma: no cover
        raise RuntimeError("the split of the layout factor does not reproduce it")
    return K.reduce(sign * X), [(lin1, 1), (lin2, 1)]


def _field_sqrt(N, K, t):
    """A square root of N in K (generator form), or None when N is not a square in K."""
    N = K.reduce(N)
    if not N.has(K.generator):
        r = sp.sqrt(N)
        return r if r.is_Rational else (None if not K.radicals else _radical_sqrt(N, K))
    value = sp.expand(K.value)
    pieces = sp.factor_list(sp.expand(t**2 - N.xreplace({K.generator: value})), t, extension=value)[1]
    for f, _ in pieces:
        if sp.degree(f, t) == 1:
            root = -sp.Poly(f, t).coeff_monomial(1) / sp.Poly(f, t).LC()
            return K.to_generator(_to_radicals_or_generator(root, K))
    return None


def _radical_sqrt(N, K):
    r = sp.sqrtdenest(sp.sqrt(K.from_generator(N)))
    try:
        return K.to_generator(r)
    except ValueError:
        return None


def _to_radicals_or_generator(expr, K):
    """An element written with cos(2 pi / N) (SymPy's form) back in the generator."""
    return sp.expand(expr.xreplace({sp.cos(2 * sp.pi / K.N): K.generator / 2}))


def eliminate_q1(factor) -> sp.Expr:
    """The condition on (q2, q3, q4) for ``factor = 0`` at some unit quaternion (paper, Eq. (22)).

    A factor even in q1 is reduced with q1^2 = 1 - q2^2 - q3^2 - q4^2.  A factor
    that is not (such as q1 - q4) is first multiplied by its image under
    q1 -> -q1 (here (q1 - q4)(q1 + q4) = q1^2 - q4^2), which is the resultant
    with the unit-norm relation up to a square: the orientation (q2, q3, q4)
    is singular for q1 = sqrt(1 - q2^2 - q3^2 - q4^2) or for -q1.

    Returns
    -------
    sympy.Expr
        A polynomial in q2, q3, q4, primitive with a positive leading coefficient.

    Examples
    --------
    >>> eliminate_q1(S.q1 - S.q4)
    q2**2 + q3**2 + 2*q4**2 - 1
    """
    f = sp.expand(sp.sympify(factor))
    if not {v for v in f.free_symbols if not _is_generator(v)} <= set(S.quaternion):
        raise ValueError(f"a factor must be a polynomial in q1..q4, got free symbols {f.free_symbols}")
    mirrored = sp.expand(f.subs(S.q1, -S.q1))
    if sp.expand(f - mirrored) != 0 and sp.expand(f + mirrored) != 0:
        f = sp.expand(f * mirrored)
    r = reduce_unit_norm(f)
    for g in [v for v in r.free_symbols if _is_generator(v)]:
        from .numberfield import _field
        r = _field(int(str(g)[5:])).reduce(r)
    if S.q1 in r.free_symbols:  # pragma: no cover - f is even in q1 by construction
        raise RuntimeError("q1 was not eliminated")
    if not r.free_symbols:
        raise ValueError(f"{factor} vanishes nowhere or everywhere on the unit quaternions")
    return _normalized(sp.sqf_part(r))


def singularity_surfaces(design: Design) -> list:
    """The singularity surfaces in (q2, q3, q4): factors of det A with q1 eliminated (Eq. (22)).

    Each factor of :func:`parallel_singularity` goes through
    :func:`eliminate_q1`; factors that give the same surface (q1 - q4 and
    q1 + q4) are listed once, in the order of first appearance.

    Examples
    --------
    >>> from ppps import paper_design
    >>> singularity_surfaces(paper_design())
    [q2**2 + q3**2 + 2*q4**2 - 1, 2*q2**2 + 2*q3**2 - 1]
    """
    _check_design(design)
    out = []
    for f, _ in parallel_singularity(design)[1]:
        g = eliminate_q1(f)
        if not any(proportionality(g, h) is not None for h in out):
            out.append(g)
    return out


def _has_generator(expr) -> bool:
    return any(_is_generator(v) for v in sp.sympify(expr).free_symbols)


def _numeric(expr):
    """``expr`` with every field generator gamma_N replaced by its value (30 digits)."""
    expr = sp.sympify(expr)
    gens = [v for v in expr.free_symbols if _is_generator(v)]
    return expr.xreplace({g: sp.N(_generator_value(g), 30) for g in gens}) if gens else expr


def _as_float(expr) -> float:
    return float(_numeric(expr))


def _surface_expr(surface) -> sp.Expr:
    f = sp.expand(sp.sympify(surface))
    if not {v for v in f.free_symbols if not _is_generator(v)} <= set(_ORIENTATION):
        raise ValueError(f"a surface must be a polynomial in q2, q3, q4, got {f}")
    return f


def surface_degree(surface) -> int:
    """Total degree of a surface polynomial f(q2, q3, q4).

    Examples
    --------
    >>> surface_degree(2*S.q2**2 + 2*S.q3**2 - 1)
    2
    """
    f = _surface_expr(surface)
    return sp.Poly(f, *_ORIENTATION).total_degree()


def _quadric_parts(surface):
    f = _surface_expr(surface)
    p = sp.Poly(f, *_ORIENTATION)
    if p.total_degree() != 2:
        raise ValueError(f"not a quadric (degree {p.total_degree()}): {f}")
    M = sp.Matrix(3, 3, lambda i, j: sp.diff(f, _ORIENTATION[i], _ORIENTATION[j]) / 2)
    b = sp.Matrix([sp.diff(f, s).subs({v: 0 for v in _ORIENTATION}) for s in _ORIENTATION])
    Gamma = f.subs({v: 0 for v in _ORIENTATION})
    return M, b, Gamma


_SURFACE_NAMES = {1: "plane", 3: "cubic surface", 4: "quartic surface"}


def _eigen_pairs(N):
    """(eigenvalue, unit eigenvector) pairs of the symmetric matrix N, exact when possible.

    Exact for a diagonal N or one without the field generator; otherwise floats."""
    if all(N[i, j] == 0 for i in range(3) for j in range(3) if i != j):
        return [(sp.radsimp(N[i, i]), [sp.Integer(int(k == i)) for k in range(3)]) for i in range(3)], True
    if not _has_generator(N):
        pairs = []
        for lam, _, vecs in N.eigenvects():
            for v in vecs:
                pairs.append((sp.nsimplify(lam), list(v / v.norm())))
        return pairs, True
    values, vectors = np.linalg.eigh(np.array(N.applyfunc(_as_float), dtype=float))
    return [(sp.Float(lam, 15), [sp.Float(c, 15) for c in vectors[:, k]]) for k, lam in enumerate(values)], False


def classify_quadric(surface) -> dict:
    """Type and dimensions of a singularity surface f(q2, q3, q4) = 0 (a quadric centred at the origin, or not).

    Used to decide whether the surfaces of Eq. (22) are the cylinder and the
    ellipsoid the paper names.  A quadric is written u^T M u + Gamma = 0; with no
    linear term, the eigenvalues of M (scaled by -Gamma) fix the type and the
    semi-axes 1/sqrt(lambda_i / -Gamma), the eigenvectors the axes.  A surface of
    another degree is not classified further: its type names the degree
    (``"quartic surface"``), with no semi-axes.

    Returns
    -------
    dict
        ``type`` (e.g. ``"spheroid (oblate)"``, ``"circular cylinder"``, ``"quartic surface"``),
        ``degree`` (total degree of f), ``quadric`` (bool),
        ``semi_axes``: list of (length, direction) for the finite axes,
        ``axis``: direction of a cylinder's axis (or ``None``),
        ``exact``: whether lengths and directions are exact (floats when the
        coefficients lie in a field without radicals and M is not diagonal).

    Examples
    --------
    >>> classify_quadric(2*S.q2**2 + 2*S.q3**2 - 1)["type"]
    'circular cylinder'
    >>> classify_quadric(S.q2**2 + S.q3**2 + 2*S.q4**2 - 1)["semi_axes"][0][0]
    sqrt(2)/2
    >>> classify_quadric(S.q2**4 + S.q3**2 - S.q4**2 - 1)["type"]
    'quartic surface'
    """
    degree = surface_degree(surface)
    if degree != 2:
        kind = _SURFACE_NAMES.get(degree, f"surface of degree {degree}")
        return {"type": kind, "degree": degree, "quadric": False, "semi_axes": [], "axis": None, "exact": True}
    M, b, Gamma = _quadric_parts(surface)
    if any(v != 0 for v in b):
        raise ValueError(f"only quadrics centred at the origin (no linear terms) are classified: {surface}")
    base = {"degree": 2, "quadric": True}
    if Gamma == 0:
        return {**base, "type": "cone or degenerate quadric", "semi_axes": [], "axis": None, "exact": True}
    pairs, exact = _eigen_pairs(M / -Gamma)
    pairs.sort(key=lambda p: -_as_float(p[0]))
    tol = 1e-12

    def sign(lam):
        v = _as_float(lam)
        return 0 if abs(v) < tol else (1 if v > 0 else -1)
    signs = [sign(lam) for lam, _ in pairs]
    pos, zero, neg = signs.count(1), signs.count(0), signs.count(-1)
    semi = [(sp.radsimp(1 / sp.sqrt(lam)) if exact else sp.Float(1 / math.sqrt(_as_float(lam)), 15), v)
            for (lam, v), sg in zip(pairs, signs) if sg > 0]
    axis = next((v for (lam, v), sg in zip(pairs, signs) if sg == 0), None)
    lengths = [_as_float(s) for s, _ in semi]

    def same(a, b):
        return abs(a - b) < 1e-12 * max(1.0, abs(a))
    if pos == 3:
        distinct = 1 + (not same(lengths[0], lengths[1])) + (not same(lengths[1], lengths[2]))
        if distinct == 1:
            kind = "sphere"
        elif distinct == 2:
            # lengths ascend: two long equal axes and a short one make a flattened (oblate) spheroid
            kind = "spheroid (oblate)" if same(lengths[1], lengths[2]) else "spheroid (prolate)"
        else:
            kind = "ellipsoid"
    elif pos == 2 and zero == 1:
        kind = "circular cylinder" if same(lengths[0], lengths[1]) else "elliptic cylinder"
    elif pos == 1 and zero == 2:
        kind = "pair of parallel planes"
    elif pos == 2 and neg == 1:
        kind = "hyperboloid of one sheet"
    elif pos == 1 and neg == 2:
        kind = "hyperboloid of two sheets"
    elif pos == 1 and neg == 1:
        kind = "hyperbolic cylinder"
    else:
        kind = "empty (no real points)"
    return {**base, "type": kind, "semi_axes": semi, "axis": axis, "exact": exact}


def _check_resolution(resolution):
    if isinstance(resolution, bool) or not isinstance(resolution, (int, np.integer)) or resolution < 8:
        raise ValueError(f"resolution must be an integer of at least 8, got {resolution!r}")


def _quadric_mesh(info, resolution):
    """The principal-axis parametrization of an ellipsoid or elliptic cylinder (None for other types)."""
    axes = [(_as_float(s), np.array([_as_float(c) for c in v])) for s, v in info["semi_axes"]]
    t = np.linspace(0.0, 2 * np.pi, resolution)
    if info["type"] in ("sphere", "ellipsoid", "spheroid (oblate)", "spheroid (prolate)"):
        phi = np.linspace(0.0, np.pi, resolution)
        T, PHI = np.meshgrid(t, phi)
        (a, ea), (b, eb), (c, ec) = axes
        pts = (a * np.cos(T) * np.sin(PHI))[..., None] * ea + (b * np.sin(T) * np.sin(PHI))[..., None] * eb \
            + (c * np.cos(PHI))[..., None] * ec
    elif info["type"] in ("circular cylinder", "elliptic cylinder"):
        (a, ea), (b, eb) = axes
        axis = np.array([_as_float(c) for c in info["axis"]])
        s = np.linspace(-1.0, 1.0, resolution)
        T, SS = np.meshgrid(t, s)
        ring = (a * np.cos(T))[..., None] * ea + (b * np.sin(T))[..., None] * eb
        height = np.sqrt(np.clip(1.0 - np.sum(ring**2, axis=-1), 0.0, None))
        pts = ring + (SS * height)[..., None] * axis
    else:
        return None
    outside = np.sum(pts**2, axis=-1) > 1.0 + 1e-12
    pts[outside] = np.nan
    return pts


def _homogeneous_parts(surface):
    """NumPy functions u -> f_k(u) of the homogeneous parts of f (f(r u) = sum_k f_k(u) r^k)."""
    f = _numeric(_surface_expr(surface))
    P = sp.Poly(f, *_ORIENTATION)
    parts = {}
    for monom, coeff in P.terms():
        k = sum(monom)
        parts[k] = parts.get(k, 0) + float(coeff) * sp.Mul(*(v**e for v, e in zip(_ORIENTATION, monom)))
    degree = P.total_degree()
    funcs = [sp.lambdify(_ORIENTATION, parts.get(k, sp.Integer(0)), "numpy") for k in range(degree + 1)]
    return funcs, degree


def _radial_sheets(surface, resolution):
    """Sheets of f = 0 in the unit ball by radial sampling: on each ray from the origin, the roots
    r in (0, 1] of the polynomial f(r u); the j-th smallest root of every ray forms sheet j."""
    funcs, degree = _homogeneous_parts(surface)
    theta = np.linspace(0.0, 2 * np.pi, resolution)
    phi = np.linspace(0.0, np.pi, resolution)
    T, PHI = np.meshgrid(theta, phi)
    U = np.stack([np.cos(T) * np.sin(PHI), np.sin(T) * np.sin(PHI), np.cos(PHI)], axis=-1)
    coeffs = np.stack([np.broadcast_to(np.asarray(g(U[..., 0], U[..., 1], U[..., 2]), dtype=float), T.shape)
                       for g in funcs], axis=-1)
    roots = np.full(T.shape + (degree,), np.nan)
    for idx in np.ndindex(T.shape):
        c = coeffs[idx]
        nz = np.nonzero(np.abs(c) > 1e-14 * max(1.0, np.abs(c).max()))[0]
        if len(nz) == 0 or nz[-1] == 0:
            continue
        found = []
        for z in np.roots(c[: nz[-1] + 1][::-1]):
            if abs(z.imag) > 1e-7 or not (1e-9 < z.real <= 1.0 + 1e-9):
                continue
            r = z.real
            for _ in range(3):  # Newton polish on the polynomial in r
                val = np.polyval(c[::-1], r)
                der = np.polyval(np.polyder(c[::-1]), r)
                if der == 0:
                    break
                r -= val / der
            if 0 < r <= 1.0 + 1e-9:
                found.append(min(r, 1.0))
        for j, r in enumerate(sorted(found)):
            roots[idx + (j,)] = r
    sheets = []
    for j in range(degree):
        R = roots[..., j]
        if np.all(np.isnan(R)):
            continue
        sheets.append(R[..., None] * U)
    return sheets


def surface_sheets(surface, resolution: int = 60) -> list:
    """Sampled sheets of a surface f(q2, q3, q4) = 0 inside the unit ball, for plotting (Figure 3).

    Ellipsoids and elliptic cylinders are parametrized in their principal axes
    (one sheet; a cylinder is cut exactly by the unit sphere).  Any other
    surface, a quartic for instance, is sampled along rays from the origin:
    for each direction u of a (theta, phi) grid on the sphere the roots
    r in (0, 1] of the polynomial f(r u) are found, and the j-th smallest root
    of every ray makes sheet j.  Points that do not exist are NaN.

    Returns
    -------
    list of arrays of shape (resolution, resolution, 3)

    Examples
    --------
    >>> sheets = surface_sheets(S.q2**2 - S.q3**2 + S.q4**2 - S.q4**4 - S.q2**2 * S.q3**2 - 0.1, 16)
    >>> bool(all(np.nanmax(np.sum(s**2, axis=-1)) <= 1 + 1e-12 for s in sheets))
    True
    """
    _check_resolution(resolution)
    info = classify_quadric(surface)
    if info["quadric"] and info["semi_axes"]:
        pts = _quadric_mesh(info, resolution)
        if pts is not None:
            return [pts]
    return _radial_sheets(surface, resolution)


def kept_sheets(surface, resolution: int = 60, keep=None) -> list:
    """The sheets of :func:`surface_sheets` with the points outside ``keep`` set to NaN (Figure 3).

    ``keep`` maps points (n, 3) to a boolean mask, e.g. ``lambda u: singular_mask(factors, u)``
    to keep only the singular part of a surface; ``None`` keeps every point.  Sheets with no
    point left are dropped.

    Examples
    --------
    >>> sheets = kept_sheets(2*S.q2**2 + 2*S.q3**2 - 1, 12, keep=lambda u: u[:, 2] > 0)
    >>> bool(all(np.all(np.isnan(s[..., 2]) | (s[..., 2] > 0)) for s in sheets))
    True
    """
    out = []
    for sheet in surface_sheets(surface, resolution):
        pts = sheet.copy()
        if keep is not None:
            flat = pts.reshape(-1, 3)
            ok = ~np.isnan(flat).any(axis=1)
            ok[ok] = np.asarray(keep(flat[ok]), dtype=bool)
            flat[~ok] = np.nan
        if not np.isnan(pts).all():
            out.append(pts)
    return out


def surface_mesh(surface, resolution: int = 60):
    """Points of a surface f(q2, q3, q4) = 0 inside the unit ball, for plotting (Figure 3).

    The sheets of :func:`surface_sheets` stacked along the first axis, separated
    by a row of NaN (so that a surface plot does not join them).  Points outside
    the ball or missing are NaN.

    Parameters
    ----------
    surface : sympy.Expr in q2, q3, q4
    resolution : int
        Number of samples along each parameter (at least 8).

    Returns
    -------
    (Q2, Q3, Q4) : three arrays of shape (k * (resolution + 1) - 1, resolution) for k sheets
        (``(resolution, resolution)`` for a quadric)

    Examples
    --------
    >>> Q2, Q3, Q4 = surface_mesh(2*S.q2**2 + 2*S.q3**2 - 1, 16)
    >>> Q2.shape, bool(np.nanmax(Q2**2 + Q3**2 + Q4**2) <= 1 + 1e-12)
    ((16, 16), True)
    """
    sheets = surface_sheets(surface, resolution)
    if not sheets:
        empty = np.full((resolution, resolution), np.nan)
        return empty, empty.copy(), empty.copy()
    gap = np.full((1, resolution, 3), np.nan)
    parts = []
    for k, s in enumerate(sheets):
        if k:
            parts.append(gap)
        parts.append(s)
    pts = np.concatenate(parts, axis=0)
    return pts[..., 0], pts[..., 1], pts[..., 2]


def _exact_nearest(surface, info, avoid, factors=()):
    shortest = min(float(p[0]) for p in info["semi_axes"])
    if shortest > 1:
        raise ValueError(f"{surface} has no point inside the unit ball")
    candidates = []
    for length, direction in info["semi_axes"]:
        if abs(float(length) - shortest) < 1e-12:
            for sign in (1, -1):
                vec = [sp.radsimp(sign * length * c) for c in direction]
                candidates.append((sp.radsimp(sp.sqrt(1 - sum(c**2 for c in vec))), *vec))

    def on(other, q):
        return sp.expand(sp.sympify(other).subs(dict(zip(_ORIENTATION, q[1:])))) == 0

    def singular(q):
        return not factors or any(abs(_as_float(sp.sympify(f).subs(dict(zip(S.quaternion, q))))) < 1e-12
                                  for f in factors)
    good = [q for q in candidates if singular(q)] or candidates
    for q in good:
        if not any(on(other, q) for other in avoid):
            return q
    return good[0]


def singular_mask(factors, points, tol: float = 1e-8) -> np.ndarray:
    """Which points u = (q2, q3, q4) of the unit ball are singular (the part of Eq. (22) drawn in Figure 3):
    some factor of det A vanishes at ``q = (sqrt(1 - |u|^2), u)`` (relative tolerance ``tol``).

    :func:`eliminate_q1` turns a factor f that is not even in q1 into the surface
    f(q1, u) f(-q1, u) = 0, which is the singular set together with its reflection
    u -> -u (f(-q1, u) = -f(q1, -u) for a linear f, and = f(q1, -u) for a quadratic
    form); with q1 >= 0 only the points where f itself vanishes are singular.

    Examples
    --------
    >>> bool(singular_mask([S.q1 - 2 * S.q4], [[0, 0, 5**-0.5], [0, 0, -5**-0.5]]).tolist() == [True, False])
    True
    """
    pts = np.atleast_2d(np.asarray(points, dtype=float))
    q1 = np.sqrt(np.clip(1.0 - np.sum(pts**2, axis=1), 0.0, None))
    q = np.column_stack([q1, pts])
    mask = np.zeros(len(pts), dtype=bool)
    for f in factors:
        f = _numeric(f)
        g = sp.lambdify(S.quaternion, f, "numpy")
        scale = sum(abs(float(c)) for c in sp.Poly(f, *S.quaternion).coeffs())
        vals = np.broadcast_to(np.asarray(g(*q.T), dtype=float), (len(pts),))
        mask |= np.abs(vals) <= tol * scale
    return mask


def _lagrange_polish(f_num, grad, hess, u):
    """Newton on the conditions of min ‖u‖^2 subject to f(u) = 0, started at ``u`` (None if it fails)."""
    g = np.array(grad(*u), dtype=float)
    lam = 2 * (u @ g) / (g @ g)
    x = np.concatenate([u, [lam]])
    for _ in range(40):
        u, lam = x[:3], x[3]
        g = np.array(grad(*u), dtype=float)
        H = np.array(hess(*u), dtype=float)
        F = np.concatenate([2 * u - lam * g, [f_num(*u)]])
        if np.abs(F).max() < 1e-14:
            return u
        J = np.zeros((4, 4))
        J[:3, :3] = 2 * np.eye(3) - lam * H
        J[:3, 3] = -g
        J[3, :3] = g
        try:
            x = x - np.linalg.solve(J, F)
        except np.linalg.LinAlgError:
            return None
    u = x[:3]
    return u if abs(f_num(*u)) < 1e-12 else None


def nearest_singular_orientation(surface, avoid=(), resolution: int = 48, factors=()) -> tuple:
    """A unit quaternion (q1 >= 0) of ``surface`` (one of Eq. (22)) closest to the identity.

    The points of the surface nearest the origin of (q2, q3, q4) have the
    largest q1, i.e. the smallest rotation angle.  For a quadric with exact
    semi-axes these are the ends of its shortest semi-axes, returned exactly;
    when several semi-axes are shortest, the first whose end is on none of the
    surfaces in ``avoid`` is taken, so that the orientation represents this
    family alone.  For any other surface (a quartic, or coefficients without a
    radical form) the point is found numerically: the radial samples of
    :func:`surface_sheets` nearest the origin, off the surfaces in ``avoid``,
    are refined by Newton's method on the Lagrange conditions of
    ``min |u|^2`` subject to f(u) = 0; the result is a tuple of floats.  With
    ``factors`` (factors of det A), only points where one of them vanishes at
    ``q1 = sqrt(1 - |u|^2)`` are taken (see :func:`singular_mask`).

    Examples
    --------
    >>> nearest_singular_orientation(S.q2**2 + S.q3**2 + 2*S.q4**2 - 1)
    (sqrt(2)/2, 0, 0, sqrt(2)/2)
    >>> nearest_singular_orientation(2*S.q2**2 + 2*S.q3**2 - 1, avoid=[2*S.q2**2 + 2*S.q4**2 - 1])
    (sqrt(2)/2, 0, sqrt(2)/2, 0)
    >>> q = nearest_singular_orientation(S.q2**4 + S.q3**2 + 2*S.q4**2 - S.q2**2 - 0.5)
    >>> [round(float(c), 6) for c in q]
    [0.866025, 0.0, 0.0, 0.5]
    """
    info = classify_quadric(surface)
    if info["quadric"] and info["semi_axes"] and info["exact"]:
        return _exact_nearest(surface, info, avoid, factors)
    f = _numeric(_surface_expr(surface))
    f_num = sp.lambdify(_ORIENTATION, f, "numpy")
    grad = sp.lambdify(_ORIENTATION, [sp.diff(f, v) for v in _ORIENTATION], "numpy")
    hess = sp.lambdify(_ORIENTATION, sp.hessian(f, _ORIENTATION).tolist(), "numpy")
    others = [sp.lambdify(_ORIENTATION, _numeric(_surface_expr(g)), "numpy") for g in avoid]
    pts = np.concatenate([s.reshape(-1, 3) for s in surface_sheets(surface, resolution)] or [np.zeros((0, 3))])
    pts = pts[~np.isnan(pts).any(axis=1)]
    if factors and len(pts):
        pts = pts[singular_mask(factors, pts)]
    if not len(pts):
        raise ValueError(f"{surface} has no point inside the unit ball")

    def off_others(u):
        return all(abs(float(g(*u))) > 1e-6 for g in others)
    order = np.argsort(np.sum(pts**2, axis=1))
    best = pts[order[0]]
    for k in order:
        u0 = pts[k]
        if not off_others(u0):
            continue
        u = _lagrange_polish(f_num, grad, hess, u0)
        best = u0 if u is None or u @ u > u0 @ u0 + 1e-9 or u @ u > 1 or not off_others(u) else u
        break
    q1 = math.sqrt(max(0.0, 1.0 - float(best @ best)))
    return (q1, float(best[0]), float(best[1]), float(best[2]))


def singular_family_orientations(design: Design) -> list:
    """One orientation per singularity surface of ``design`` (on that surface only, if possible).

    Exact where :func:`nearest_singular_orientation` is exact, floats otherwise.

    Examples
    --------
    >>> from ppps import paper_design
    >>> [q[3] for q in singular_family_orientations(paper_design())]
    [sqrt(2)/2, 0]
    """
    surfaces = singularity_surfaces(design)
    factors = [f for f, _ in parallel_singularity(design)[1]]
    return [nearest_singular_orientation(f, avoid=[g for g in surfaces if g is not f], factors=factors)
            for f in surfaces]


# ---------------------------------------------------------------------------
# Numerics: Jacobians at poses, finite differences, singular values.
# ---------------------------------------------------------------------------

@functools.lru_cache(maxsize=None)
def jacobian_function(design: Design):
    """A NumPy function q -> A(q) (shape (..., 6, 6)) of :func:`jacobians`' A.

    Examples
    --------
    >>> from ppps import paper_design
    >>> jacobian_function(paper_design())(np.array([1.0, 0, 0, 0])).shape
    (6, 6)
    """
    _check_design(design)
    A, _ = _jacobians(design)
    f = sp.lambdify(S.quaternion, A.applyfunc(design.field.numeric), "numpy")

    def evaluate(q):
        q = np.asarray(q, dtype=float)
        if q.shape[-1:] != (4,):
            raise ValueError(f"quaternions must have a last axis of length 4, got shape {q.shape}")
        if not np.all(np.isfinite(q)):
            raise ValueError("quaternions must be finite")
        flat = q.reshape(-1, 4)
        out = np.array([np.array(f(*row), dtype=float) for row in flat])
        return out.reshape(q.shape[:-1] + (6, 6))

    return evaluate


def quaternion_product(a, b) -> np.ndarray:
    """The product a * b of two scalar-first quaternions (NumPy).

    Examples
    --------
    >>> quaternion_product([0, 1, 0, 0], [0, 0, 1, 0])
    array([0., 0., 0., 1.])
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape[-1:] != (4,) or b.shape[-1:] != (4,):
        raise ValueError("quaternions must have a last axis of length 4")
    a0, av, b0, bv = a[..., 0], a[..., 1:], b[..., 0], b[..., 1:]
    scalar = a0 * b0 - np.sum(av * bv, axis=-1)
    vector = a0[..., None] * bv + b0[..., None] * av + np.cross(av, bv)
    return np.concatenate([scalar[..., None], vector], axis=-1)


def _moved_pose(pose, twist, h):
    v, w = np.asarray(twist[:3]), np.asarray(twist[3:])
    angle = h * np.linalg.norm(w)
    axis = w / np.linalg.norm(w) if angle else np.zeros(3)
    dq = np.concatenate([[math.cos(angle / 2)], math.sin(angle / 2) * axis])
    q = quaternion_product(dq, [pose["q1"], pose["q2"], pose["q3"], pose["q4"]])
    q /= np.linalg.norm(q)
    return {"x": pose["x"] + h * v[0], "y": pose["y"] + h * v[1], "z": pose["z"] + h * v[2],
            "q1": q[0], "q2": q[1], "q3": q[2], "q4": q[3]}


def finite_difference_jacobian(design: Design, pose, h: float = 1e-6) -> np.ndarray:
    """d rho_actuated / d t at ``pose`` by central differences of the inverse kinematics.

    The platform is moved by h times each unit twist (translation of C1,
    rotation about a world axis through C1), independently of the symbolic
    derivation; with Eq. (20), A = -B times this matrix.

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> J = finite_difference_jacobian(paper_design(), home_pose(paper_design()))
    >>> J.shape
    (6, 6)
    """
    _check_design(design)
    p = validate_pose(pose)
    if not (isinstance(h, float) and 0 < h < 1e-2):
        raise ValueError(f"h must be a float in (0, 0.01), got {h!r}")
    names = [str(s) for s in S.actuated]
    cols = []
    for j in range(6):
        twist = np.eye(6)[j]
        plus = inverse_kinematics(design, _moved_pose(p, twist, h))
        minus = inverse_kinematics(design, _moved_pose(p, twist, -h))
        cols.append([(plus[n] - minus[n]) / (2 * h) for n in names])
    return np.array(cols).T


def smallest_singular_value(design: Design, q) -> np.ndarray:
    """The smallest singular value of A at quaternions ``q`` (shape (..., 4)).

    Since B is the identity, it measures the distance of A to a singular
    matrix, i.e. to a parallel singularity.

    Examples
    --------
    >>> from ppps import paper_design
    >>> bool(smallest_singular_value(paper_design(), [2**-0.5, 0, 0, 2**-0.5]) < 1e-12)
    True
    """
    A = jacobian_function(design)(q)
    return np.linalg.svd(A, compute_uv=False)[..., -1]


def random_unit_quaternions(n: int, seed: int) -> np.ndarray:
    """``n`` uniformly distributed unit quaternions with q1 >= 0 (shape (n, 4)).

    Examples
    --------
    >>> q = random_unit_quaternions(5, 0)
    >>> bool(np.allclose(np.sum(q**2, axis=1), 1) and np.all(q[:, 0] >= 0))
    True
    """
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    rng = np.random.default_rng(seed)
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    q[q[:, 0] < 0] *= -1
    return q


def great_circle_scan(design: Design, seed: int, n: int = 721, tries: int = 50) -> dict:
    """The smallest singular value of A along a great circle of unit quaternions.

    The circle q(s) = cos(s) a + sin(s) b, s in [0, pi], through two random
    orthonormal quaternions a, b passes through every rotation class at most
    once.  The zeros of each factor of det A along the circle are located by
    bisection; sigma_min should vanish there and only there.  Circles are drawn
    from ``seed`` until one crosses every factor (at most ``tries`` circles;
    ``attempt`` in the result says how many were drawn).

    Returns
    -------
    dict
        ``s`` (n,), ``q`` (n, 4), ``sigma`` (n,), ``factors`` (list of
        factor expressions), ``roots``: for each factor the list of s where it
        vanishes, ``sigma_at_roots``: sigma_min at those s.

    Examples
    --------
    >>> from ppps import paper_design
    >>> scan = great_circle_scan(paper_design(), 1, 61)
    >>> bool(max(max(v, default=0) for v in scan["sigma_at_roots"]) < 1e-9)
    True
    """
    _check_design(design)
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 11:
        raise ValueError(f"n must be an integer of at least 11, got {n!r}")
    rng = np.random.default_rng(seed)
    for attempt in range(1, tries + 1):
        scan = _scan_circle(design, rng, n)
        if all(scan["roots"]):
            break
    scan["attempt"] = attempt
    return scan


def _scan_circle(design, rng, n):
    a = rng.normal(size=4)
    a /= np.linalg.norm(a)
    b = rng.normal(size=4)
    b -= (b @ a) * a
    b /= np.linalg.norm(b)

    def path(s):
        s = np.asarray(s, dtype=float)
        return np.cos(s)[..., None] * a + np.sin(s)[..., None] * b

    s = np.linspace(0.0, np.pi, n)
    q = path(s)
    sigma = smallest_singular_value(design, q)
    factors = [f for f, _ in parallel_singularity(design)[1]]
    roots, at_roots = [], []
    for f in factors:
        g = sp.lambdify(S.quaternion, design.field.numeric(f), "numpy")
        vals = np.array([g(*row) for row in q], dtype=float)
        found = []
        for k in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) < 0)[0]:
            lo, hi = s[k], s[k + 1]
            flo = g(*path(lo))
            for _ in range(60):
                mid = (lo + hi) / 2
                fm = g(*path(mid))
                if np.sign(fm) == np.sign(flo):
                    lo, flo = mid, fm
                else:
                    hi = mid
            found.append((lo + hi) / 2)
        roots.append(found)
        at_roots.append([float(smallest_singular_value(design, path(r))) for r in found])
    return {"s": s, "q": q, "sigma": sigma, "factors": factors, "roots": roots, "sigma_at_roots": at_roots}


# ---------------------------------------------------------------------------
# What the singularities mean: rotation entries, tilt-and-torsion angles, uncontrolled twists
# ---------------------------------------------------------------------------
#: Bonev's tilt-and-torsion angles (azimuth, tilt, torsion), named here psi, beta, tau
#: (theta_i are the leg angles and sigma the singular values of A in this study).
AZIMUTH, TILT, TORSION = sp.symbols("psi beta tau", real=True)


def _quadratic_monomials():
    q = S.quaternion
    return [q[i] * q[j] for i in range(4) for j in range(i, 4)]


def quadratic_form_in_rotation(form) -> tuple:
    """A homogeneous quadratic form in q written with the entries of R (Eq. (10)) and ‖q‖^2.

    The nine entries of R (with its constants -1 read as -‖q‖^2) and ‖q‖^2 span the ten
    quadratic monomials in q, so every quadratic form is, uniquely, ``sum C_ij R_ij + c |q|^2``;
    on unit quaternions it is ``sum C_ij R_ij + c``.

    Parameters
    ----------
    form : sympy.Expr
        A homogeneous quadratic polynomial in q1..q4.

    Returns
    -------
    (C, c) : (sympy.Matrix, sympy.Expr)
        The 3 x 3 coefficients of R and the coefficient of ‖q‖^2.

    Examples
    --------
    >>> C, c = quadratic_form_in_rotation(S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2)
    >>> C, c                                    # the factor of Eq. (21) is R33
    (Matrix([
    [0, 0, 0],
    [0, 0, 0],
    [0, 0, 1]]), 0)
    >>> quadratic_form_in_rotation(S.q1**2 - S.q4**2)[0]     # (R11 + R22) / 2
    Matrix([
    [1/2,   0, 0],
    [  0, 1/2, 0],
    [  0,   0, 0]])
    """
    form = sp.expand(sp.sympify(form))
    monos = _quadratic_monomials()
    P = sp.Poly(form, *S.quaternion)
    if not P.is_homogeneous or P.total_degree() != 2:
        raise ValueError(f"not a homogeneous quadratic form in q: {form}")
    norm2 = unit_norm() + 1
    # R's constant entries -1 read as -|q|^2, so that every entry is a quadratic form
    Rh = rotation_matrix(S.quaternion).applyfunc(
        lambda e: sp.expand(e - sp.Poly(e, *S.quaternion).coeff_monomial(1) * (1 - norm2)))
    unknowns = sp.symbols("k0:10")
    combo = sp.expand(sum(k * b for k, b in zip(unknowns, list(Rh) + [norm2])) - form)
    Pc = sp.Poly(combo, *S.quaternion)
    sol = sp.solve([Pc.coeff_monomial(m) for m in monos], unknowns, dict=True)
    if not sol or set(sol[0]) != set(unknowns):   # the ten forms are independent: one solution
        raise ValueError(f"{form} is not a unique combination of the entries of R and |q|^2")
    values = [sp.nsimplify(sol[0][k]) for k in unknowns]
    C = sp.Matrix(3, 3, values[:9])
    return C, values[9]


def rotation_form_latex(C, c=0) -> str:
    """LaTeX of ``sum C_ij R_ij + c`` (the value of a quadratic form on unit quaternions).

    Examples
    --------
    >>> rotation_form_latex(sp.Matrix([[sp.Rational(1, 2), 0, 0], [0, sp.Rational(1, 2), 0], [0, 0, 0]]))
    '\\\\frac{R_{11} + R_{22}}{2}'
    """
    Rs = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"R_{{{i + 1}{j + 1}}}"))
    e = sum((C[i, j] * Rs[i, j] for i in range(3) for j in range(3)), sp.Integer(0)) + c
    return sp.latex(sp.factor(e))


def unit_quaternion_identity(f, g, n: int = 200, seed: int = 0) -> tuple:
    """Decide f = g on unit quaternions: exact reduction modulo ‖q‖^2 = 1, and random points.

    Returns
    -------
    (holds, largest_numeric_difference) : (bool, float)
        ``holds`` is the exact verdict (:func:`ppps.algebra.reduce_unit_norm` of f - g is 0);
        the number is the largest ‖f - g‖ at ``n`` random unit quaternions.

    Examples
    --------
    >>> R = rotation_matrix(S.quaternion)
    >>> holds, err = unit_quaternion_identity(S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2, R[2, 2])
    >>> holds, err < 1e-14
    (True, True)
    """
    d = sp.expand(sp.sympify(f) - sp.sympify(g))
    holds = reduce_unit_norm(d) == 0
    fn = sp.lambdify(S.quaternion, d, "numpy")
    qs = random_unit_quaternions(n, seed)
    err = float(np.max(np.abs(np.broadcast_to(np.asarray(fn(*qs.T), dtype=float), (n,)))))
    return holds, err


def tilt_torsion_quaternion(azimuth=AZIMUTH, tilt=TILT, torsion=TORSION) -> list:
    """The unit quaternion of Bonev's tilt-and-torsion angles, R = Rz(psi) Ry(beta) Rz(tau - psi).

    The platform's normal is tilted by ``beta`` towards the azimuth ``psi`` and the platform is
    then turned by the torsion ``tau`` about its own normal (I. A. Bonev's parameterisation of
    the orientations of parallel mechanisms; the paper mentions these angles in section 2.1).

    Examples
    --------
    >>> tilt_torsion_quaternion()
    [cos(beta/2)*cos(tau/2), -sin(beta/2)*sin(psi - tau/2), sin(beta/2)*cos(psi - tau/2), sin(tau/2)*cos(beta/2)]
    """
    a, b, c = azimuth, tilt, torsion
    half = sp.Rational(1, 2)
    return [sp.cos(b * half) * sp.cos(c * half), -sp.sin(b * half) * sp.sin(a - c * half),
            sp.sin(b * half) * sp.cos(a - c * half), sp.sin(c * half) * sp.cos(b * half)]


def _trig_identity(lhs, rhs) -> bool:
    """Exact test of a trigonometric identity: both sides as exponentials, expanded, must agree."""
    d = sp.expand(sp.expand_trig(sp.sympify(lhs) - sp.sympify(rhs)).rewrite(sp.exp))
    return sp.simplify(d) == 0


def tilt_torsion_rotation(azimuth=AZIMUTH, tilt=TILT, torsion=TORSION) -> sp.Matrix:
    """R = Rz(psi) Ry(beta) Rz(tau - psi), the rotation of :func:`tilt_torsion_quaternion`.

    Examples
    --------
    >>> tilt_torsion_rotation()[2, 2]
    cos(beta)
    """
    def rz(t):
        return sp.Matrix([[sp.cos(t), -sp.sin(t), 0], [sp.sin(t), sp.cos(t), 0], [0, 0, 1]])
    ry = sp.Matrix([[sp.cos(tilt), 0, sp.sin(tilt)], [0, 1, 0], [-sp.sin(tilt), 0, sp.cos(tilt)]])
    return rz(azimuth) * ry * rz(torsion - azimuth)


def _quadratic_pieces(f):
    """``f`` as (constant, [quadratic forms]) with its linear factors multiplied in pairs."""
    const, facs = sp.factor_list(sp.expand(sp.sympify(f)), *S.quaternion)
    quads, linear = [], []
    for g, m in facs:
        deg = sp.Poly(g, *S.quaternion).total_degree()
        if deg == 2:
            quads += [g] * m
        elif deg == 1:
            linear += [g] * m
        else:
            raise NotImplementedError(f"factor of degree {deg}: {g}")
    if len(linear) % 2:
        raise NotImplementedError(f"an odd number of linear factors in {f}")
    quads += [sp.expand(linear[k] * linear[k + 1]) for k in range(0, len(linear), 2)]
    return const, quads


def in_tilt_torsion(f) -> sp.Expr:
    """A product of quadratic (and paired linear) forms in q, on unit quaternions, in tilt-and-torsion angles.

    Each quadratic piece is written with the entries of R (:func:`quadratic_form_in_rotation`),
    R is replaced by :func:`tilt_torsion_rotation`, and the result is collected in cos(beta),
    sin(beta) with trigonometric simplification of the coefficients.  The identity with ``f``
    evaluated at :func:`tilt_torsion_quaternion` is then checked exactly (exponential form)
    before the result is returned.

    Examples
    --------
    >>> in_tilt_torsion(S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2)
    cos(beta)
    >>> in_tilt_torsion((S.q1 - S.q4) * (S.q1 + S.q4))
    (cos(beta) + 1)*cos(tau)/2
    """
    const, quads = _quadratic_pieces(f)
    R = tilt_torsion_rotation()
    cb, sb = sp.symbols("cb sb")
    out = sp.sympify(const)
    for g in quads:
        C, c = quadratic_form_in_rotation(g)
        e = sp.expand(sp.expand_trig(sum((C[i, j] * R[i, j] for i in range(3) for j in range(3)), c)))
        e = sp.expand(e.subs({sp.cos(TILT): cb, sp.sin(TILT): sb}))
        P = sp.Poly(e, cb, sb)
        e = sum((sp.factor(sp.trigsimp(co)) * cb**i * sb**j for (i, j), co in P.terms()), sp.Integer(0))
        out *= sp.factor(e).subs({cb: sp.cos(TILT), sb: sp.sin(TILT)})
    out = sp.factor(out)
    qa = dict(zip(S.quaternion, tilt_torsion_quaternion()))
    if not _trig_identity(sp.sympify(f).subs(qa), out):
        raise ArithmeticError(f"tilt-and-torsion form of {f} failed its check")
    return out


def layout_factor_tilt_torsion(G: GeneralSingularity | None = None) -> dict:
    """The layout factor L of :func:`general_parallel_singularity` in tilt-and-torsion angles.

    With kappa_1 = X1 + i Y1 and kappa_2 = X2 + i Y2 (the upright and flipped coefficients),

        L = sqrt(3) ( cos^2(beta/2) Re(conj(kappa_1) e^{i tau})
                      + sin^2(beta/2) Re(conj(kappa_2) e^{i (2 psi - tau)}) ),

    i.e. L = sqrt(3)/2 ((1 + cos beta) ‖kappa_1‖ cos(tau - delta_1)
                        + (1 - cos beta) ‖kappa_2‖ cos(2 psi - tau - delta_2)).

    Returns
    -------
    dict
        ``"form"``: that expression with symbols ``kappa1_re, kappa1_im, kappa2_re, kappa2_im``;
        ``"symbols"``: those four symbols; ``"holds"``: the exact check that substituting the
        tilt-and-torsion quaternion in the general L (written with X, Y) gives the form.

    Examples
    --------
    >>> layout_factor_tilt_torsion()["holds"]
    True
    """
    k1r, k1i, k2r, k2i = sp.symbols("kappa1_re kappa1_im kappa2_re kappa2_im", real=True)
    q1, q2, q3, q4 = S.quaternion
    L = sp.sqrt(3) * (k1r * (q1**2 - q4**2) + 2 * k1i * q1 * q4 - k2r * (q2**2 - q3**2) - 2 * k2i * q2 * q3)
    a, b, c = AZIMUTH, TILT, TORSION
    form = sp.sqrt(3) * ((1 + sp.cos(b)) / 2 * (k1r * sp.cos(c) + k1i * sp.sin(c))
                         + (1 - sp.cos(b)) / 2 * (k2r * sp.cos(2 * a - c) + k2i * sp.sin(2 * a - c)))
    qa = dict(zip(S.quaternion, tilt_torsion_quaternion()))
    return {"form": form, "symbols": (k1r, k1i, k2r, k2i), "holds": _trig_identity(L.subs(qa), form),
            "quaternion_form": L}


@dataclass(frozen=True)
class Twist:
    """A platform twist t = [v, omega] (v: velocity of C1, omega: world-frame angular velocity).

    Attributes
    ----------
    v, omega : numpy.ndarray
        Unit-normalised together (‖t‖ = 1).
    residual : float
        ‖A t‖ at the orientation where it was computed.
    """

    v: np.ndarray
    omega: np.ndarray
    residual: float

    @property
    def is_translation(self) -> bool:
        """No rotation (‖omega‖ below 1e-9)."""
        return float(np.linalg.norm(self.omega)) < 1e-9

    @property
    def pitch(self) -> float:
        """omega . v / ‖omega‖^2 (0 for a pure rotation; infinite for a translation)."""
        w2 = float(self.omega @ self.omega)
        return float("inf") if w2 < 1e-18 else float(self.omega @ self.v) / w2

    def axis(self, origin) -> tuple:
        """(point, unit direction) of the screw axis, with C1 at ``origin``.

        The point is C1 + omega x v / ‖omega‖^2, the axis point closest to C1.
        """
        if self.is_translation:
            return np.asarray(origin, dtype=float), self.v / np.linalg.norm(self.v)
        w2 = float(self.omega @ self.omega)
        return np.asarray(origin, dtype=float) + np.cross(self.omega, self.v) / w2, self.omega / np.sqrt(w2)


def uncontrolled_twists(design: Design, q, tol: float = 1e-9) -> list:
    """The kernel of A at the orientation q: the twists that no actuator rate can control.

    Since A t + B rho_dot = 0 with B regular, a twist t with A t = 0 is possible with every
    actuator locked (to first order): it is the motion the robot cannot resist at a parallel
    singularity.  The kernel is computed by a singular value decomposition of the numerical A.

    Parameters
    ----------
    design : Design
    q : sequence of 4 numbers
        A unit quaternion (exact values are evaluated in floating point).
    tol : float
        Singular values below ``tol`` times the largest count as zero.

    Returns
    -------
    list of Twist
        One per zero singular value (empty away from the singularity).

    Examples
    --------
    >>> from ppps import paper_design
    >>> [t.is_translation for t in uncontrolled_twists(paper_design(), [1, 0, 0, 0])]
    []
    >>> t, = uncontrolled_twists(paper_design(), [2**-0.5, 2**-0.5, 0, 0])   # platform plane vertical
    >>> t.residual < 1e-12
    True
    """
    _check_design(design)
    qf = np.array([float(sp.N(c)) for c in q], dtype=float)
    if qf.shape != (4,) or abs(qf @ qf - 1) > 1e-9:
        raise ValueError(f"q must be a unit quaternion, got {q}")
    A = jacobian_function(design)(qf)
    _, sv, Vt = np.linalg.svd(A)
    out = []
    for k in np.nonzero(sv < tol * sv[0])[0]:
        t = Vt[k] / np.linalg.norm(Vt[k])
        big = np.argmax(np.abs(t))
        t = t * np.sign(t[big])
        out.append(Twist(t[:3].copy(), t[3:].copy(), float(np.linalg.norm(A @ t))))
    return out


def layout_coefficients(design: Design) -> dict:
    """The design's coefficients X1, Y1 (upright block) and X2, Y2 (flipped block) of the layout factor L.

    ``L = sqrt(3) (X1 (q1^2 - q4^2) + 2 Y1 q1 q4 - X2 (q2^2 - q3^2) - 2 Y2 q2 q3)`` is the
    layout-dependent factor of :func:`general_parallel_singularity`, specialized exactly (in the
    design's number field) to the design's leg directions and edge.

    Examples
    --------
    >>> from ppps import paper_design
    >>> layout_coefficients(paper_design())
    {'X_1': 3, 'Y_1': 0, 'X_2': 0, 'Y_2': 0}
    """
    from .geometry import leg_direction
    _check_design(design)
    K = design.field
    G = general_parallel_singularity()
    values = {EDGE: design.edge}
    for i in (1, 2, 3):
        c, s_ = leg_direction(design, i)
        values[LAYOUT_COS[i - 1]] = K.to_generator(c)
        values[LAYOUT_SIN[i - 1]] = K.to_generator(s_)
    P = sp.Poly(K.reduce(K.to_generator(G.layout_factor).xreplace(values)), *S.quaternion)
    q1, q2, q3, q4 = S.quaternion
    raw = {"X_1": P.coeff_monomial(q1**2), "Y_1": P.coeff_monomial(q1 * q4) / 2,
           "X_2": -P.coeff_monomial(q2**2), "Y_2": -P.coeff_monomial(q2 * q3) / 2}
    s3 = K.to_generator(sp.sqrt(3))
    out = {}
    for k, v in raw.items():
        v = K.from_generator(K.reduce(v * s3 / 3))
        out[k] = sp.nsimplify(v) if not v.free_symbols else v
    return out


def det_A_tilt_torsion(design: Design) -> sp.Expr:
    """det A of ``design`` on unit quaternions, in the tilt-and-torsion angles (psi, beta, tau).

    ``det A = constant * cos(beta) * L``, with L from :func:`layout_factor_tilt_torsion` and the
    design's :func:`layout_coefficients`; the common factor R33 is cos(beta).  For the paper's
    design the flipped coefficients vanish and det A is a constant times
    cos(beta) (1 + cos(beta)) cos(tau).

    Examples
    --------
    >>> from ppps import paper_design
    >>> det_A_tilt_torsion(paper_design())
    3*sqrt(3)*(cos(beta) + 1)*cos(beta)*cos(tau)/8
    """
    _check_design(design)
    G = general_parallel_singularity()
    L = layout_factor_tilt_torsion()
    kap = layout_coefficients(design)
    sub = dict(zip(L["symbols"], (kap["X_1"], kap["Y_1"], kap["X_2"], kap["Y_2"])))
    const = G.constant.subs(EDGE, design.edge)
    return sp.factor(const * sp.cos(TILT) * L["form"].subs(sub))


def twist_geometry(twist: Twist, design: Design, pose) -> dict:
    """Where an uncontrolled twist sits relative to the platform at ``pose``.

    Returns
    -------
    dict
        ``kind`` ("rotation", "screw" or "translation"), ``pitch``, ``direction`` (unit),
        ``point`` (axis point closest to C1, world frame), and the flags ``vertical``,
        ``horizontal``, ``through_centroid``, ``in_platform_plane``, ``normal_to_platform``.

    Examples
    --------
    >>> from ppps import paper_design
    >>> q = [2**-0.5, 0, 0, 2**-0.5]
    >>> pose = dict(x=0.0, y=0.0, z=0.0, q1=q[0], q2=0.0, q3=0.0, q4=q[3])
    >>> g = twist_geometry(uncontrolled_twists(paper_design(), q)[0], paper_design(), pose)
    >>> g["kind"], g["vertical"], g["through_centroid"]
    ('rotation', True, True)
    """
    from .geometry import platform_points
    p = validate_pose(pose)
    R = np.array(rotation_matrix(np.array([float(p[k]) for k in ("q1", "q2", "q3", "q4")])), dtype=float)
    P = np.array([float(p["x"]), float(p["y"]), float(p["z"])])
    V = [np.array([float(sp.N(design.field.numeric(c))) for c in v]) for v in platform_points(design)]
    C = np.array([R @ v + P for v in V])
    centre = C.mean(axis=0)
    normal = R[:, 2]
    point, d = twist.axis(P)
    kind = "translation" if twist.is_translation else ("rotation" if abs(twist.pitch) < 1e-9 else "screw")
    off = centre - point
    dist = float(np.linalg.norm(off - (off @ d) * d))
    return {"kind": kind, "pitch": twist.pitch, "direction": d, "point": point,
            "vertical": bool(abs(abs(d[2]) - 1) < 1e-9), "horizontal": bool(abs(d[2]) < 1e-9),
            "through_centroid": bool(kind != "translation" and dist < 1e-9),
            "in_platform_plane": bool(abs(d @ normal) < 1e-9
                                      and (kind == "translation" or abs((point - centre) @ normal) < 1e-9)),
            "normal_to_platform": bool(abs(abs(d @ normal) - 1) < 1e-9)}


# ---------------------------------------------------------------------------------------------
# The chapter's own checks of section 3, for any design: each returns the computed quantities
# and leaves the verdict (an assertion with its values) to the caller.
# ---------------------------------------------------------------------------------------------

#: The displacement (l1, l2, l3) of the twist's reference point, in :func:`frame_change_determinants`.
REFERENCE_SHIFT = sp.symbols("ell1:4", real=True)


def frame_change_determinants() -> tuple:
    r"""The determinants of the two changes of twist convention (paper, Eq. (20)).

    Moving the reference point by :math:`\boldsymbol\ell` multiplies the twist by
    ``[[I, -[l]x], [0, I]]``; writing omega in the platform frame multiplies A by
    ``diag(I, R)``.  Both leave det A unchanged on unit quaternions.

    Returns
    -------
    (det_shift, det_body)
        The first expanded, the second reduced modulo ``|q|^2 = 1``.

    Examples
    --------
    >>> frame_change_determinants()
    (1, 1)
    """
    l1, l2, l3 = REFERENCE_SHIFT
    skew = sp.Matrix([[0, -l3, l2], [l3, 0, -l1], [-l2, l1, 0]])
    shift = sp.Matrix(sp.BlockMatrix([[sp.eye(3), -skew], [sp.zeros(3), sp.eye(3)]]))
    body = sp.diag(sp.eye(3), rotation_matrix(S.quaternion))
    return sp.expand(shift.det()), reduce_unit_norm(body.det())


@dataclass(frozen=True)
class DetAFactorization:
    """det A of one design, exactly, with its factors on unit quaternions (paper, Eq. (21)).

    Attributes
    ----------
    det_A : sympy.Expr
        det A of :func:`jacobians` (the determinant over the polynomial ring, reduced in the design's field).
    constant, factors
        :func:`parallel_singularity`: the constant and the ``(factor, multiplicity)`` pairs.
    dropped_power : int
        The power of ``|q|^2`` that the factors leave out.
    degrees : list of int
        The total degree of each factor.
    exact : bool
        ``det A == constant |q|^(2 dropped_power) prod factors`` exactly in the field.
    """

    det_A: sp.Expr
    constant: sp.Expr
    factors: list
    dropped_power: int
    degrees: list
    exact: bool


def det_A_factorization(design: Design) -> DetAFactorization:
    """det A of ``design`` computed directly and checked exactly against :func:`parallel_singularity`.

    Examples
    --------
    >>> from ppps import paper_design
    >>> F = det_A_factorization(paper_design())
    >>> F.exact, F.dropped_power, F.degrees
    (True, 1, [1, 1, 2])
    """
    K = design.field
    det_gen = _det_A_in_generator(design)
    c, factors = parallel_singularity(design)
    product = sp.Mul(*(f**m for f, m in factors))
    dropped = (6 - sp.Poly(product, *S.quaternion).total_degree()) // 2
    exact = K.reduce(det_gen - K.to_generator(c * (unit_norm() + 1)**dropped * product)) == 0
    degrees = [sp.Poly(f, *S.quaternion).total_degree() for f, _ in factors]
    return DetAFactorization(_det_A(design), c, factors, dropped, degrees, exact)


#: The layout coefficients of L as symbols, in the order X1, Y1, X2, Y2.
LAYOUT_COEFFICIENTS = sp.symbols("X_1 Y_1 X_2 Y_2", real=True)


def layout_form(coefficients=LAYOUT_COEFFICIENTS) -> sp.Expr:
    """The layout factor ``L = sqrt(3) (X1 (q1^2 - q4^2) + 2 Y1 q1 q4 - X2 (q2^2 - q3^2) - 2 Y2 q2 q3)``.

    Examples
    --------
    >>> layout_form((1, 0, 0, 0))
    sqrt(3)*(q1**2 - q4**2)
    """
    X1, Y1, X2, Y2 = coefficients
    q1, q2, q3, q4 = S.quaternion
    return sp.sqrt(3) * (X1 * (q1**2 - q4**2) + 2 * Y1 * q1 * q4 - X2 * (q2**2 - q3**2) - 2 * Y2 * q2 * q3)


@dataclass(frozen=True)
class GeneralLayoutCheck:
    """The general factorization of det A against one design (see :func:`general_layout_check`).

    Attributes
    ----------
    form_holds : bool
        The general layout factor is exactly :func:`layout_form` with the coefficients read from it.
    common_free : bool
        The common factors involve no leg angle.
    specialized_equal : bool
        The general factorization at the design's exact directions and edge equals det A (in the field).
    trig_error : float
        Largest difference between the trigonometric X1, Y1, X2, Y2 and L's coefficients at random layouts.
    numeric_error : float
        Largest difference between the general formula and the numerical det A at random unit quaternions.
    n_layouts, n_quaternions : int
        The two sample sizes.
    """

    form_holds: bool
    common_free: bool
    specialized_equal: bool
    trig_error: float
    numeric_error: float
    n_layouts: int
    n_quaternions: int


def general_layout_check(design: Design, seed: int, n_layouts: int = 20, n_quaternions: int = 50) -> GeneralLayoutCheck:
    """Check :func:`general_parallel_singularity` exactly and numerically against ``design``.

    Random layouts come from ``seed + 4``, random unit quaternions from ``seed + 3``.

    Examples
    --------
    >>> from ppps import paper_design
    >>> c = general_layout_check(paper_design(), 0, 3, 5)
    >>> c.form_holds, c.specialized_equal, c.trig_error < 1e-12, c.numeric_error < 1e-9
    (True, True, True, True)
    """
    K, G = design.field, general_parallel_singularity()
    q1, q2, q3, q4 = S.quaternion
    PL = sp.Poly(G.layout_factor, *S.quaternion)
    read = [PL.coeff_monomial(q1**2) / sp.sqrt(3), PL.coeff_monomial(q1 * q4) / (2 * sp.sqrt(3)),
            -PL.coeff_monomial(q2**2) / sp.sqrt(3), -PL.coeff_monomial(q2 * q3) / (2 * sp.sqrt(3))]
    form_holds = sp.expand(layout_form(read) - G.layout_factor) == 0
    angles = set(LAYOUT_COS + LAYOUT_SIN + THETA)
    common_free = all(not (f.free_symbols & angles) for f in G.common)
    values = _layout_values(design)
    norm2 = unit_norm() + 1
    whole = G.constant * norm2 * sp.Mul(*G.common) * G.layout_factor
    det_gen = K.to_generator(det_A_factorization(design).det_A)
    specialized_equal = K.reduce(K.reduce(K.to_generator(whole.xreplace(values))) - det_gen) == 0
    trig = (G.coefficients["upright"][0], G.coefficients["upright"][1],
            G.coefficients["flipped"][0], G.coefficients["flipped"][1])
    rng = np.random.default_rng(seed + 4)
    trig_error = 0.0
    for _ in range(n_layouts):
        th = rng.uniform(-np.pi, np.pi, 3)
        sub_cs = {**dict(zip(LAYOUT_COS, np.cos(th))), **dict(zip(LAYOUT_SIN, np.sin(th)))}
        for a, b in zip(read, trig):
            trig_error = max(trig_error, abs(float(a.subs(sub_cs)) - float(b.subs(dict(zip(THETA, th))))))
    general = (G.constant * norm2 * sp.Mul(*G.common) * layout_form(trig)).subs(
        dict(zip(THETA, design.leg_angles))).subs(EDGE, design.edge).evalf()
    f = sp.lambdify(S.quaternion, general, "numpy")
    q = random_unit_quaternions(n_quaternions, seed + 3)
    numeric_error = float(np.max(np.abs(np.array([f(*row) for row in q]) - np.linalg.det(jacobian_function(design)(q)))))
    return GeneralLayoutCheck(form_holds, common_free, specialized_equal, trig_error, numeric_error,
                              n_layouts, n_quaternions)


def orientation_pose(design: Design, q) -> dict:
    """The pose of orientation ``q`` whose platform centroid is at the centroid of the home pose.

    Examples
    --------
    >>> from ppps import paper_design
    >>> p = orientation_pose(paper_design(), [1, 0, 0, 0])
    >>> round(p["q1"], 3), round(p["z"], 3)
    (1.0, 0.0)
    """
    from .geometry import numeric_value, platform_points
    from .kinematics import home_pose
    home = home_pose(design)
    V = [np.array([numeric_value(design, c) for c in v]) for v in platform_points(design)]
    centroid = np.array([numeric_value(design, home[k]) for k in ("x", "y", "z")]) + np.mean(V, axis=0)
    qf = np.array([float(c) for c in q])
    P = centroid - np.asarray(rotation_matrix(qf), dtype=float) @ np.mean(V, axis=0)
    return dict(x=float(P[0]), y=float(P[1]), z=float(P[2]), q1=float(qf[0]), q2=float(qf[1]), q3=float(qf[2]),
                q4=float(qf[3]))


def pose_orientation(pose) -> list:
    """The quaternion ``[q1, q2, q3, q4]`` of a pose dictionary."""
    return [pose[k] for k in ("q1", "q2", "q3", "q4")]


def random_position_poses(rng, q, n: int) -> list:
    """``n`` poses of orientation ``q`` at positions drawn uniformly in [-1, 1]^3 from ``rng``."""
    poses = []
    for _ in range(n):
        x0, y0, z0 = rng.uniform(-1.0, 1.0, 3)
        poses.append(dict(x=x0, y=y0, z=z0, q1=q[0], q2=q[1], q3=q[2], q4=q[3]))
    return poses


def position_independence(design: Design, rng, seed: int, n_orientations: int = 4, n_positions: int = 4) -> dict:
    """det A from finite differences at random positions, for a few random orientations (no symbolic input).

    Since ``A t + B rho_dot = 0``, ``A = -B J`` with J the finite-difference Jacobian of the
    inverse kinematics; its determinant must not change with the position.  Orientations come
    from ``seed``, positions from ``rng`` (consumed).

    Returns
    -------
    dict
        ``rows``: per orientation (q, mean of det(-B J), spread max - min, symbolic det A);
        ``sign_gaps``: relative differences between det(-J) and det(J); ``largest_spread``;
        ``fd_vs_symbolic``: the largest difference, in absolute value, between a mean and the symbolic det A.
    """
    _, B = jacobians(design)
    Bf = np.array(B.applyfunc(design.field.numeric), dtype=float)
    A_of = jacobian_function(design)
    rows, sign_gaps = [], []
    for q in random_unit_quaternions(n_orientations, seed):
        dets = []
        for pose in random_position_poses(rng, q, n_positions):
            J = finite_difference_jacobian(design, pose)
            dets.append(np.linalg.det(-Bf @ J))
            sign_gaps.append(abs(np.linalg.det(-J) - np.linalg.det(J)) / max(1.0, abs(np.linalg.det(J))))
        rows.append((q, float(np.mean(dets)), float(np.ptp(dets)), float(np.linalg.det(A_of(q)))))
    return {"rows": rows, "sign_gaps": sign_gaps, "largest_spread": max(s for _, _, s, _ in rows),
            "fd_vs_symbolic": max(abs(m - d) for _, m, _, d in rows)}


def finite_difference_errors(design: Design, rng, n: int, seed: int) -> list:
    """Largest entry of ``A + B J_fd`` at ``n`` random poses (orientations from ``seed``, positions from ``rng``)."""
    _, B = jacobians(design)
    A_of, Bn = jacobian_function(design), np.array(B, dtype=float)
    errors = []
    for q in random_unit_quaternions(n, seed):
        pose = random_position_poses(rng, q, 1)[0]
        errors.append(float(np.abs(A_of(q) + Bn @ finite_difference_jacobian(design, pose)).max()))
    return errors


def _even_in_q1(f) -> bool:
    m = sp.expand(f.subs(S.q1, -S.q1))
    return sp.expand(f - m) == 0 or sp.expand(f + m) == 0


def _mirror_is_factor(f, factors, K) -> bool:
    m = sp.expand(f.subs(S.q1, -S.q1))
    return any(K.reduce(K.to_generator(sp.expand(m * sp.Poly(g, *S.quaternion).LC()
                                                 - g * sp.Poly(m, *S.quaternion).LC()))) == 0 for g, _ in factors)


def elimination_check(design: Design, factors, surfaces) -> dict:
    """Which factor of det A gives which surface of Eq. (22), checked exactly.

    Each surface must be, up to a constant, the reduction modulo the unit norm of its factor
    (of the factor times its image under q1 -> -q1 when the factor is not even in q1).

    Returns
    -------
    dict
        ``surface_of``: for each factor (in order) the index of its surface; ``holds``: every
        check passed; ``whole``: per surface, whether every point of it is singular (each of its
        factors even in q1 or with its mirror image among the factors).

    Examples
    --------
    >>> from ppps import paper_design
    >>> d = paper_design()
    >>> r = elimination_check(d, parallel_singularity(d)[1], singularity_surfaces(d))
    >>> r["surface_of"], r["holds"], r["whole"]
    ([0, 0, 1], True, [True, True])
    """
    K = design.field
    surface_of = [next(j for j, s in enumerate(surfaces) if sp.expand(s - eliminate_q1(f)) == 0) for f, _ in factors]
    holds = True
    for (f, _), j in zip(factors, surface_of):
        r = reduce_unit_norm(f if _even_in_q1(f) else sp.expand(f * f.subs(S.q1, -S.q1)))
        r, s = K.to_generator(r), K.to_generator(surfaces[j])
        lr, ls = sp.Poly(r, *S.quaternion[1:]).LC(), sp.Poly(s, *S.quaternion[1:]).LC()
        holds &= K.reduce(sp.expand(r * ls - s * lr)) == 0
    whole = [all(_even_in_q1(f) or _mirror_is_factor(f, factors, K) for (f, _), k in zip(factors, surface_of) if k == j)
             for j in range(len(surfaces))]
    return {"surface_of": surface_of, "holds": bool(holds), "whole": whole}


def sphere_meet(design: Design, surface) -> sp.Expr:
    """The surface's polynomial minus the multiple of ``q2^2 + q3^2 + q4^2 - 1`` that removes its constant.

    It vanishes where the surface meets the unit sphere (q1 = 0, the half-turns).

    Examples
    --------
    >>> from ppps import paper_design
    >>> sphere_meet(paper_design(), S.q2**2 + S.q3**2 - 1)
    -q4**2
    """
    K = design.field
    c0 = sp.Poly(surface, *S.quaternion[1:]).coeff_monomial(1)
    meet = K.from_generator(K.to_generator(sp.expand(surface + c0 * (S.q2**2 + S.q3**2 + S.q4**2 - 1))))
    return sp.factor(meet) if K.radicals else meet


#: The common factor R33 of det A.
VERTICAL_FACTOR = S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2


def block_factors(factors) -> tuple:
    """The factors of det A split between det H (vertical actuators) and det Y (horizontal ones).

    Returns ``(from_H, from_Y)``: the factors equal to +-R33, and the other ``(factor, multiplicity)`` pairs.

    Examples
    --------
    >>> from ppps import paper_design
    >>> block_factors(parallel_singularity(paper_design())[1])[0]
    [q1**2 - q2**2 - q3**2 + q4**2]
    """
    is_vertical = lambda f: sp.expand(f - VERTICAL_FACTOR) == 0 or sp.expand(f + VERTICAL_FACTOR) == 0  # noqa: E731
    return [f for f, _ in factors if is_vertical(f)], [(f, m) for f, m in factors if not is_vertical(f)]


def variables_of(design: Design, expr) -> list:
    """The names of the variables of an expression or matrix, the design's field generator left out, sorted."""
    K = design.field
    constants = {K.generator} if hasattr(K, "generator") else set()
    return sorted(map(str, expr.free_symbols - constants))


def rotation_form_identities(factors, seed: int, n: int = 200) -> list:
    """The quadratic factors of det A (and the blocks of L) written with the entries of R (Eq. (10)).

    The quadratic factors, the product of the two linear factors when there are exactly two,
    then the blocks ``q1^2 - q4^2, 2 q1 q4, q2^2 - q3^2, 2 q2 q3`` of :func:`layout_form` not
    already listed.  Each identity is proved by reduction modulo ``|q|^2 = 1``
    (:func:`unit_quaternion_identity`) and checked at ``n`` random unit quaternions.

    Returns
    -------
    list of dict
        ``form``, ``what`` (None, or "the product of the two linear factors"), ``C`` and ``c``
        (``form = sum C_ij R_ij + c``), ``holds`` (exact) and ``error`` (numeric).

    Examples
    --------
    >>> r = rotation_form_identities([(VERTICAL_FACTOR, 1)], 0, 10)
    >>> len(r), all(i["holds"] for i in r), r[0]["C"][2, 2]
    (5, True, 1)
    """
    degree = lambda f: sp.Poly(f, *S.quaternion).total_degree()  # noqa: E731
    forms = [(f, None) for f, _ in factors if degree(f) == 2]
    linear = [f for f, _ in factors if degree(f) == 1]
    if len(linear) == 2:
        forms.append((sp.expand(linear[0] * linear[1]), "the product of the two linear factors"))
    q1, q2, q3, q4 = S.quaternion
    blocks = [q1**2 - q4**2, 2 * q1 * q4, q2**2 - q3**2, 2 * q2 * q3]
    forms += [(f, None) for f in blocks if all(sp.expand(f - g) != 0 for g, _ in forms)]
    R = rotation_matrix(S.quaternion)
    out = []
    for f, what in forms:
        C, c = quadratic_form_in_rotation(f)
        g = sum((C[i, j] * R[i, j] for i in range(3) for j in range(3)), c)
        holds, err = unit_quaternion_identity(f, g, n=n, seed=seed)
        out.append({"form": f, "what": what, "C": C, "c": c, "holds": bool(holds), "error": float(err)})
    return out


def tilt_torsion_error(design: Design, seed: int, n: int = 50) -> float:
    """Largest difference between :func:`det_A_tilt_torsion` and the numerical det A at ``n`` random angle triples."""
    K = design.field
    f = sp.lambdify((AZIMUTH, TILT, TORSION), K.numeric(det_A_tilt_torsion(design)), "numpy")
    A_of = jacobian_function(design)
    err = 0.0
    for ang in np.random.default_rng(seed).uniform(-np.pi, np.pi, size=(n, 3)):
        q = np.array([float(c) for c in sp.Matrix(tilt_torsion_quaternion(*ang)).evalf()])
        err = max(err, abs(float(f(*ang)) - float(np.linalg.det(A_of(q)))))
    return err


def horizontal_lines_concurrency(design: Design, pose) -> float:
    """The determinant of the three plan-view lines through C_i along the legs' y directions at ``pose``.

    It vanishes exactly when the three lines of the horizontal constraints meet in one point.

    Examples
    --------
    >>> from ppps import paper_design
    >>> d, h = paper_design(), 2**-0.5
    >>> abs(horizontal_lines_concurrency(d, orientation_pose(d, [h, 0, 0, h]))) < 1e-12
    True
    >>> abs(horizontal_lines_concurrency(d, orientation_pose(d, [1, 0, 0, 0]))) > 0.1
    True
    """
    from .geometry import leg_frame, numeric_value, platform_points
    K = design.field
    V = [np.array([numeric_value(design, c) for c in v]) for v in platform_points(design)]
    R = np.asarray(rotation_matrix(pose_orientation(pose)), dtype=float)
    rows = []
    for i in (1, 2, 3):
        C = R @ V[i - 1] + np.array([pose["x"], pose["y"], pose["z"]])
        e = np.array(leg_frame(design, i).applyfunc(K.numeric).evalf(), dtype=float)[:2, 1]
        n = np.array([-e[1], e[0]])
        rows.append([n[0], n[1], -n @ C[:2]])
    return float(np.linalg.det(np.array(rows)))


def sigma_min_on_surfaces(design: Design, surfaces, factors, resolution: int) -> list:
    """``(points, largest sigma_min(A))`` on the singular part of each surface (``q1 >= 0``).

    The points are those of :func:`surface_mesh` at ``resolution`` where a factor vanishes
    (:func:`singular_mask`).
    """
    factor_list = [f for f, _ in factors]
    out = []
    for s in surfaces:
        X, Y, Z = (a.ravel() for a in surface_mesh(s, resolution))
        keep = ~np.isnan(X)
        u = np.column_stack([X[keep], Y[keep], Z[keep]])
        u = u[singular_mask(factor_list, u)]
        q = np.column_stack([np.sqrt(np.clip(1 - np.sum(u**2, axis=1), 0, None)), u])
        out.append((len(q), float(smallest_singular_value(design, q).max())))
    return out


def surface_distances(design: Design, surfaces, u) -> np.ndarray:
    """The first-order distance ``min |f| / |grad f|`` of the points ``u`` (rows (q2, q3, q4)) to the surfaces."""
    K = design.field
    dist = np.full(len(u), np.inf)
    for s in surfaces:
        s_num = K.numeric(s)
        f_s = sp.lambdify(S.quaternion[1:], s_num, "numpy")
        g_s = sp.lambdify(S.quaternion[1:], [sp.diff(s_num, v) for v in S.quaternion[1:]], "numpy")
        vals = np.abs(np.asarray(f_s(*u.T), dtype=float))
        grads = np.linalg.norm(np.array([np.broadcast_to(np.asarray(g, dtype=float), vals.shape)
                                         for g in g_s(*u.T)]), axis=0)
        dist = np.minimum(dist, vals / np.maximum(grads, 1e-12))
    return dist


def sigma_min_away(design: Design, surfaces, seed: int, n: int = 400, gap: float = 0.05) -> dict:
    """sigma_min(A) at ``n`` random orientations (from ``seed``) farther than ``gap`` from every surface.

    Returns ``{"n", "gap", "far", "smallest"}``: the sample size, the gap, how many were far,
    and their smallest sigma_min.
    """
    q = random_unit_quaternions(n, seed)
    far = surface_distances(design, surfaces, q[:, 1:]) > gap
    sigma = smallest_singular_value(design, q)
    return {"n": n, "gap": gap, "far": int(far.sum()), "smallest": float(sigma[far].min())}


def scan_summary(scan: dict, gap: float = 0.05) -> dict:
    """The zeros of a :func:`great_circle_scan` and sigma_min at them and away from them.

    Returns ``{"zeros", "at_zeros", "away", "gap"}``: how many zeros, the largest sigma_min at
    them, the smallest sigma_min farther than ``gap`` (radians) from every zero.

    Examples
    --------
    >>> from ppps import paper_design
    >>> r = scan_summary(great_circle_scan(paper_design(), 1, 61))
    >>> r["at_zeros"] < 1e-9, r["away"] > 1e-3
    (True, True)
    """
    roots = sorted(r for rs in scan["roots"] for r in rs)
    at = max(v for vs in scan["sigma_at_roots"] for v in vs)
    gaps = np.min(np.abs(scan["s"][:, None] - np.array(roots)[None, :]), axis=1)
    return {"zeros": len(roots), "at_zeros": float(at), "away": float(scan["sigma"][gaps > gap].min()), "gap": gap}


def design_comparison(design: Design, reference: Design) -> list:
    """The quantities of section 3 for ``design`` beside ``reference``, with whether each is the same.

    Returns
    -------
    list of (name, this, reference, same)
        ``name`` one of "det B", "constant", "factors" (the ``(factor, multiplicity)`` lists;
        "same" means the same polynomials), "types" (surface types, as lists), "position"
        (whether det A depends on the position).

    Examples
    --------
    >>> from ppps import paper_design
    >>> all(same for *_, same in design_comparison(paper_design(), paper_design()))
    True
    """
    def quantities(d):
        A, B = jacobians(d)
        c, factors = parallel_singularity(d)
        types = [classify_quadric(s)["type"] for s in singularity_surfaces(d)]
        return {"det B": B.det(), "constant": c, "factors": factors, "types": types,
                "position": bool((A.free_symbols | _det_A(d).free_symbols) & set(S.position))}
    a, b = quantities(design), quantities(reference)
    fa, fb = [f for f, _ in a["factors"]], [f for f, _ in b["factors"]]
    same = {"det B": sp.expand(a["det B"] - b["det B"]) == 0, "constant": sp.expand(a["constant"] - b["constant"]) == 0,
            "factors": len(fa) == len(fb) and all(any(sp.expand(x - y) == 0 for y in fb) for x in fa),
            "types": sorted(a["types"]) == sorted(b["types"]), "position": a["position"] == b["position"]}
    return [(k, a[k], b[k], bool(same[k])) for k in a]
