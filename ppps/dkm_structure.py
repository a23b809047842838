r"""The algebraic structure of the direct kinematics: factorization, Galois group, square roots.

Paper, §1 and §2.2.  The univariate DKM polynomial (:func:`ppps.dkm.dkm_polynomial`) is a quartic
in the kept passive joint; the paper's introduction says that for a U-shaped base the DKM "can be
solved with only quadratic equations".  This module asks, for any layout and for each kept joint
:math:`\rho_{1x}`, :math:`\rho_{2x}`, :math:`\rho_{3x}`, how the quartic factors over the design's
field :math:`K` (:mod:`ppps.numberfield`) at generic actuated values, what its Galois group over
:math:`K(\text{actuated})` is, and whether its roots are reached by square roots.

The answer, proved for every layout and every edge (:func:`layout_plane_theorem`):

* the direct kinematics is always solvable by square roots: the heights fix the tilt up to the
  sign of :math:`R_{33}` (one square root), and on each tilt branch the rotation about the vertical
  solves :math:`a\cos\varphi + b\sin\varphi = d` (a second one), so the Galois group of the four
  assembly modes lies in the dihedral group :math:`D_4` of order 8;
* it is :math:`D_4` (the second square root is taken of an expression holding the first) when no
  two passive axes are parallel, and the Klein four-group :math:`V_4` (two independent square
  roots) when two are, because the discriminants of the two branches differ by
  :math:`2\sqrt3\, e^2 \lambda_1\lambda_2\lambda_3 R_{33}` (:math:`\lambda_i` the cross products of
  the legs' actuated directions, zero exactly for a parallel pair);
* every kept joint's quartic is irreducible with that group, except the joint of the third leg of a
  parallel pair: its quartic is the square of an irreducible quadratic (group :math:`C_2`), so the
  answer depends on the kept joint exactly for layouts with a parallel pair.

For one design, :func:`dkm_structure` computes the quartic of each kept joint at random rational
actuated values (denominator 97, fixed seed: cheap exact elimination before any symbolic work),
factors it over :math:`K` and finds its Galois group (:mod:`ppps.galois`), and compares with the
theorem.  The theorem bounds the generic group from above and a specialisation bounds it from
below (the Galois group at a rational point where the quartic stays squarefree of degree 4 is a
subgroup of the generic one), so agreement proves the design's structure.

Examples
--------
>>> from ppps import paper_design
>>> st = dkm_structure(paper_design(), samples=1)
>>> [j.group for j in st.joints], st.nested, st.standing
(['D4', 'D4', 'D4'], True, 'proved')
"""
from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, paper_design, require_design
from .findings import Finding
from .galois import GROUP_ORDERS, FieldPolynomials, elementary_groups, square_root_groups
from .memo import shared_result

__all__ = ["RHO_X", "DEFAULT_SEED", "DEFAULT_SAMPLES", "random_actuations", "kept_joint_polynomial",
           "PolynomialStructure", "polynomial_structure", "Lemma", "LayoutTheorem", "layout_plane_theorem",
           "generic_structure", "no_common_zero", "dkm_structure_map", "JointStructure", "DKMStructure",
           "dkm_structure",
           "UShapedVerdict", "u_shaped_claim", "dkm_structure_findings", "GROUP_WORDS", "GROUP_TEX"]

#: the passive joints, one of which the univariate DKM polynomial keeps
RHO_X = (S.rho1x, S.rho2x, S.rho3x)
#: the seed of the random rational actuations of :func:`dkm_structure`
DEFAULT_SEED = 2018
#: the number of random rational actuations of :func:`dkm_structure`
DEFAULT_SAMPLES = 4
#: the denominator of the random rational actuated values
DENOMINATOR = 97

#: the groups in statements (LaTeX)
GROUP_TEX = {"D4": "$D_4$", "V4": "$V_4$", "C4": "$C_4$", "C2": "$C_2$", "trivial": "the trivial group", "C3": "$C_3$",
             "S3": "$S_3$", "A4": "$A_4$", "S4": "$S_4$"}
#: how statements name the groups in words
GROUP_WORDS = {"D4": "the dihedral group $D_4$ of order 8", "V4": "the Klein four-group $V_4$",
               "C4": "the cyclic group $C_4$", "C2": "the group $C_2$ of order 2", "trivial": "the trivial group",
               "C3": "the cyclic group $C_3$", "S3": "the symmetric group $S_3$", "A4": "the alternating group $A_4$",
               "S4": "the symmetric group $S_4$"}


# ---------------------------------------------------------------------------
# The quartic of each kept joint at rational actuated values (exact, python-flint)
# ---------------------------------------------------------------------------
def random_actuations(samples: int, seed: int = DEFAULT_SEED, denominator: int = DENOMINATOR,
                      bound: int = 60) -> list:
    """``samples`` actuations {rho1y: k/denominator, ...} with integers k drawn in [-bound, bound] (fixed seed).

    Examples
    --------
    >>> random_actuations(1, seed=1)[0]["rho1y"]
    -3/97
    """
    if not isinstance(samples, int) or samples < 1:
        raise ValueError(f"samples must be a positive integer, got {samples!r}")
    rng = np.random.default_rng(seed)
    names = [str(a) for a in S.actuated]
    return [{n: sp.Rational(int(k), denominator) for n, k in zip(names, rng.integers(-bound, bound + 1, size=6))}
            for _ in range(samples)]


@functools.lru_cache(maxsize=None)
def _flint_equations(design: Design):
    """Eq. (18) as fmpq_mpoly in (gamma, rho1x, rho2x, rho3x, actuated), and the minimal polynomial."""
    import flint
    from .dkm import distance_equations
    from .engines import to_flint

    K = design.field
    gens = (K.generator,) + RHO_X + S.actuated
    ctx = flint.fmpq_mpoly_ctx.get(tuple(str(g) for g in gens), "lex")
    eqs = tuple(to_flint(e, gens, ctx, K) for e in distance_equations(design))
    modulus = to_flint(K.minimal_polynomial, gens, ctx) if K.degree > 1 else None
    return ctx, eqs, modulus


def _kept_joint_coefficients(design: Design, actuated: dict, kept: int) -> list:
    """The univariate DKM polynomial in rho_kx, k the kept leg, at rational actuated values: K-elements, constant first.

    The other two passive joints are eliminated by resultants, as in :func:`ppps.dkm.dkm_polynomial`
    (for ``kept = 1``: rho_2x from the (1,2) and (2,3) equations, then rho_3x with the (1,3) one).
    """
    import flint

    if kept not in (1, 2, 3):
        raise ValueError(f"kept must be 1, 2 or 3 (the leg whose passive joint is kept), got {kept!r}")
    ctx, (e12, e13, e23), modulus = _flint_equations(design)
    values = {str(a): flint.fmpq(int(sp.Rational(actuated[str(a)]).p), int(sp.Rational(actuated[str(a)]).q))
              for a in S.actuated}
    eq = {(1, 2): e12.subs(values), (1, 3): e13.subs(values), (2, 3): e23.subs(values)}
    i, j = [leg for leg in (1, 2, 3) if leg != kept]

    def E(a, b):
        return eq[(min(a, b), max(a, b))]

    def reduce(p):
        return divmod(p, modulus)[1] if modulus is not None else p
    r1 = reduce(E(kept, i).resultant(E(i, j), f"rho{i}x"))
    r2 = reduce(E(kept, j).resultant(r1, f"rho{j}x"))
    parts = {}
    for monom, c in r2.to_dict().items():
        parts.setdefault(monom[kept], {})[monom[0]] = c
    degree = max(parts)
    out = []
    for k in range(degree + 1):
        cs = parts.get(k, {})
        out.append(flint.fmpq_poly([cs.get(g, 0) for g in range(max(cs) + 1)]) if cs else flint.fmpq_poly([]))
    return out


@functools.lru_cache(maxsize=None)
def _arithmetic(field) -> FieldPolynomials:
    return FieldPolynomials(field)


def kept_joint_polynomial(design: Design, actuated: dict, kept: int = 1) -> sp.Poly:
    """The univariate DKM polynomial in the kept passive joint at exact actuated values (paper, §2.2).

    Parameters
    ----------
    design : Design
    actuated : dict
        ``rho1y .. rho3z``: rational numbers (or integers).
    kept : int
        1, 2 or 3: the leg k whose passive joint rho_kx is kept; the other two are eliminated by
        resultants of the monic quadratics of Eq. (18).

    Returns
    -------
    sympy.Poly
        In ``rho{kept}x``, coefficients in the design's field (reader's form).  For ``kept = 1`` it
        is :func:`ppps.dkm.dkm_polynomial` at these values, up to a constant factor.

    Examples
    --------
    >>> from ppps import paper_design
    >>> act = dict(rho1y=1, rho1z=0, rho2y=0, rho2z=0, rho3y=0, rho3z=sp.Rational(1, 2))
    >>> kept_joint_polynomial(paper_design(), act, 1).degree()
    4
    """
    require_design(design)
    F = _arithmetic(design.field)
    coeffs = _kept_joint_coefficients(design, actuated, kept)
    return sp.Poly.from_list([F.to_sympy(c) for c in reversed(coeffs)], RHO_X[kept - 1], domain=sp.EX)


class _GroupWords:
    """What a Galois group (the attribute ``group``) says of solving by radicals."""

    @property
    def square_roots(self) -> bool:
        """The roots are reached by a chain of square roots (the group has 2-power order)."""
        return self.group in square_root_groups

    @property
    def nested(self) -> bool:
        """Some square root must be taken of an expression holding another one (group not elementary abelian)."""
        return self.group not in elementary_groups


@dataclass(frozen=True)
class PolynomialStructure(_GroupWords):
    """The factorization and Galois group of one univariate polynomial over a field.

    Attributes
    ----------
    factor_degrees : tuple of (int, int)
        (degree, multiplicity) of each irreducible factor, sorted.
    group : str
        The Galois group of its splitting field (see :meth:`ppps.galois.FieldPolynomials.galois_group`).
    resolvent_roots : int
        Roots of the resolvent cubic in the field, with multiplicity (quartics only, else 0).
    square_roots, nested : bool
        Whether the roots come by square roots alone, and whether those must be nested (read from ``group``).
    """

    factor_degrees: tuple
    group: str
    resolvent_roots: int



def polynomial_structure(F: FieldPolynomials, coeffs) -> PolynomialStructure:
    """:class:`PolynomialStructure` of a polynomial over F's field (a K[x] list, constant first).

    Examples
    --------
    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> Q = FieldPolynomials(None)
    >>> polynomial_structure(Q, Q.from_sympy((x**2 - 2)**2, x))
    PolynomialStructure(factor_degrees=((2, 2),), group='C2', resolvent_roots=3)
    """
    f = F.trim(coeffs)
    return PolynomialStructure(tuple(F.factor_degrees(f)), F.galois_group(f),
                               F.resolvent_roots(f) if len(f) == 5 else 0)


def _sympy_group_over_rationals(coeffs) -> str | None:
    """SymPy's Galois group over Q of an irreducible rational quartic (``None`` when it does not apply)."""
    from sympy.polys.numberfields.galoisgroups import galois_group

    if any(c.degree() > 0 for c in coeffs) or len(coeffs) != 5:
        return None
    x = sp.Dummy("x")
    poly = sp.Poly([sp.Rational(int(c(0).p), int(c(0).q)) for c in reversed(coeffs)], x, domain=sp.QQ)
    if not poly.is_irreducible:
        return None
    group, _ = galois_group(poly, by_name=True)
    return {"V": "V4"}.get(group.name, group.name)


# ---------------------------------------------------------------------------
# The theorem for every layout (symbolic leg directions)
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Lemma:
    """One exact step of :func:`layout_plane_theorem`: what it shows and whether the computation confirms it."""

    name: str
    statement: str
    verified: bool
    cpu_seconds: float

    def record(self) -> dict:
        return {"name": self.name, "statement": self.statement, "verified": self.verified,
                "cpu_seconds": round(self.cpu_seconds, 3)}


@dataclass(frozen=True)
class LayoutTheorem:
    """The structure of the DKM for every layout and edge (see :func:`layout_plane_theorem`)."""

    lemmas: tuple
    cpu_seconds: float

    @property
    def proved(self) -> bool:
        return all(lem.verified for lem in self.lemmas)

    def record(self) -> dict:
        return {"proved": self.proved, "cpu_seconds": round(self.cpu_seconds, 3),
                "lemmas": [lem.record() for lem in self.lemmas]}


def _layout_symbols():
    from .singularity import EDGE, LAYOUT_COS, LAYOUT_SIN
    return LAYOUT_COS, LAYOUT_SIN, EDGE


def _reduce_circle(expr, pairs):
    """``expr`` modulo c_i^2 + s_i^2 - 1 for the (c_i, s_i) in ``pairs`` (s_i^2 replaced by 1 - c_i^2)."""
    expr = sp.expand(expr)
    for c, s in pairs:
        expr = sp.expand(sp.Poly(expr, s).rem(sp.Poly(s**2 + c**2 - 1, s)).as_expr())
    return expr


def no_common_zero(polys, layout, relations=(), extra=()) -> bool:
    """Whether the polynomials have no common complex zero with the unit-circle relations of the layout.

    ``layout`` is (c_1, s_1, c_2, s_2, ...): each pair gets c^2 + s^2 - 1; ``relations`` in the
    variables ``layout + extra`` are added (e.g. s t - 1 to exclude s = 0).  True exactly when the
    reduced Groebner basis is {1}.

    Examples
    --------
    >>> c, s, t = sp.symbols("c s t")
    >>> no_common_zero([c * s], (c, s)), no_common_zero([c * s], (c, s), [c * t - 1, s * t - 1], (t,))
    (False, True)
    """
    gens = tuple(layout) + tuple(extra)
    circle = [layout[k]**2 + layout[k + 1]**2 - 1 for k in range(0, len(layout), 2)]
    basis = sp.groebner([sp.expand(p) for p in polys] + circle + list(relations), *gens, order="grevlex")
    return list(basis.exprs) == [1]


def _homogeneous_rotation() -> sp.Matrix:
    """Eq. (10) with each -1 written as -‖q‖^2: quadratic forms in q, ‖q‖^2 times a rotation for any q != 0."""
    from .geometry import rotation_matrix

    nq = sum(x**2 for x in S.quaternion)
    R = rotation_matrix(S.quaternion)
    return sp.Matrix(3, 3, lambda i, j: sp.expand(R[i, j] + (1 - nq if i == j else 0)))


def _timed(name, statement, check):
    t = time.process_time()
    ok = bool(check())
    return Lemma(name, statement, ok, time.process_time() - t)


def _signed_area_lemma() -> Lemma:
    from .dkm import distance_equations_from, leg_points_from_frames
    from .geometry import frame_matrix

    cos, sin, e = _layout_symbols()

    def check():
        frames = [frame_matrix(c, s) for c, s in zip(cos, sin)]
        e12, e13, e23 = distance_equations_from(frames, e)
        C = leg_points_from_frames(frames)
        v, w = C[1] - C[0], C[2] - C[0]
        tau = v[0] * w[1] - v[1] * w[0]
        h = {(i, j): S.rho[i]["z"] - S.rho[j]["z"] for i, j in ((1, 2), (1, 3), (2, 3))}
        D12, D13, D23 = (e**2 - h[k]**2 for k in ((1, 2), (1, 3), (2, 3)))

        def phi(a, b, c):          # |v|^2 |w|^2 - (v.w)^2 from the three squared plan-view edges
            return a * b - ((a + b - c) / 2)**2
        lagrange = sp.expand(tau**2 - phi(e12 + D12, e13 + D13, e23 + D23)) == 0
        H = sp.Poly(sp.expand(phi(D12, D13, D23)).subs({S.rho2z: 0, S.rho3z: 0}), S.rho1z)
        not_square = H.degree() > 0 and sp.gcd(H, H.diff(S.rho1z)).degree() == 0
        return lagrange and not_square
    return _timed(
        "signed area", "For any leg directions, the square of twice the signed area of the platform's plan view (a "
        "polynomial in the joints) differs, modulo the ideal of Eq. (18), from a polynomial in the heights that is not "
        "a square. The sign of that area splits the four assembly modes into two pairs, kept or swapped by every Galois "
        "automorphism, so the Galois group lies in $D_4$ (the stabiliser of a pairing): solvable by square roots.", check)


def _platform_plan_view(edge):
    """The homogeneous rotation R (quaternion not normalised), the platform's vertices Vᵢ (leg 1's at the
    origin) for the given edge, and their plan views, the (x, y) of R·Vᵢ."""
    R = _homogeneous_rotation()
    h = sp.sqrt(3) / 2
    V = [sp.Matrix([0, 0, 0]), sp.Matrix([-h * edge, edge / 2, 0]), sp.Matrix([-h * edge, -edge / 2, 0])]
    return R, V, [(R * v)[:2, 0] for v in V]


def _tilt_discriminant_lemma() -> Lemma:
    cos, sin, e = _layout_symbols()
    c2, c3, s2, s3 = cos[1], cos[2], sin[1], sin[2]

    def check():
        q = S.quaternion
        nq = sum(x**2 for x in q)
        R, V, w = _platform_plan_view(e)
        n = [sp.Matrix([-s, c]) for c, s in ((1, 0), (c2, s2), (c3, s3))]          # leg 1 at 0 degrees

        def cross(a, b):
            return a[0] * b[1] - a[1] * b[0]
        lam = [cross(n[1], n[2]), cross(n[2], n[0]), cross(n[0], n[1])]
        a = sum(lm * nm.dot(wm) for lm, nm, wm in zip(lam, n, w))
        b = sum(lm * nm.dot(sp.Matrix([-wm[1], wm[0]])) for lm, nm, wm in zip(lam, n, w))
        nu = [nm[0] + sp.I * nm[1] for nm in n]
        Vc = [v[0] + sp.I * v[1] for v in V]
        K1 = sp.expand(sum(lm * m * sp.conjugate(v) for lm, m, v in zip(lam, nu, Vc)))
        K2 = sp.expand(sum(lm * m * v for lm, m, v in zip(lam, nu, Vc)))

        def abs2(z):
            return sp.expand(z * sp.conjugate(z))
        cross_term = sp.expand(K1 * sp.conjugate(K2) * (R[2, 1] - sp.I * R[2, 0])**2)
        A_hat = ((abs2(K1) + abs2(K2)) * (nq**2 + R[2, 2]**2) / 4 + (abs2(K1) - abs2(K2)) * R[2, 2] * nq / 2
                 + sp.expand(cross_term + sp.conjugate(cross_term)) / 4)
        pairs = ((c2, s2), (c3, s3))
        ok_a = _reduce_circle(a**2 + b**2 - A_hat, pairs) == 0
        ok_q = _reduce_circle(abs2(K1) - abs2(K2) - 2 * sp.sqrt(3) * e**2 * lam[0] * lam[1] * lam[2], pairs) == 0
        return ok_a and ok_q
    return _timed(
        "tilt discriminants", r"On the branch of tilt $R_{33}$ the DKM is $a\cos\varphi + b\sin\varphi = d$ with "
        r"$a^2 + b^2 = \tfrac14(|K_1|^2 + |K_2|^2)(1 + R_{33}^2)$ $+\ \tfrac12(|K_1|^2 - |K_2|^2)\,R_{33}$ "
        r"$+\ \tfrac12\operatorname{Re}\big(K_1\bar K_2\,(R_{32} - \mathrm{i}R_{31})^2\big)$ ($K_1$, $K_2$ the planar invariants "
        r"of the layout, $e$ its edge, $\lambda_i = \sin(\theta_k - \theta_j)$ for the leg angles $\theta$ taken "
        r"cyclically), and $|K_1|^2 - |K_2|^2 = 2\sqrt3\,e^2\lambda_1\lambda_2\lambda_3$. So the two branches' "
        r"discriminants differ by $2\sqrt3\,e^2\lambda_1\lambda_2\lambda_3 R_{33}$; their product, a monic quartic "
        r"in $d = \sum_i \lambda_i\rho_{iy}$ over the field of the heights, is a square exactly when "
        r"$\lambda_1\lambda_2\lambda_3 = 0$: the group is $D_4$ unless two passive axes are parallel, and $V_4$ when "
        r"they are.", check)


def _separation_lemma() -> Lemma:
    cos, sin, e = _layout_symbols()
    c2, c3, s2, s3 = cos[1], cos[2], sin[1], sin[2]

    def check():
        q = S.quaternion
        R, _, w = _platform_plan_view(sp.Integer(1))
        dirs = ((1, 0), (c2, s2), (c3, s3))
        u = [sp.Matrix([c, s]) for c, s in dirs]
        n = [sp.Matrix([-s, c]) for c, s in dirs]

        def J(v):
            return sp.Matrix([-v[1], v[0]])
        ok = True
        for k in range(3):
            rows = [[n[m][0], n[m][1], n[m].dot(w[m]), n[m].dot(J(w[m]))] for m in range(3)]
            rows.append([u[k][0], u[k][1], u[k].dot(w[k]), u[k].dot(J(w[k]))])
            det = sp.Poly(sp.expand(sp.Matrix(rows).det()), *q)
            ok = ok and no_common_zero(det.coeffs(), (c2, s2, c3, s3))
        return ok
    return _timed(
        "separation", r"On one tilt branch the two assembly modes differ by a kernel vector of the three linear "
        r"leg conditions in $(x, y, \cos\varphi, \sin\varphi)$; they have the same $\rho_{kx}$ exactly when a "
        r"$4 \times 4$ determinant vanishes. For $k = 1, 2, 3$ its coefficients in the quaternion have no common zero "
        r"on any layout (their Groebner basis is $\{1\}$): each kept joint separates the two modes of a branch, so it "
        r"is never constant on the pairs of the tilt sign.", check)


def _parallel_chain_lemma() -> Lemma:
    from .dkm import distance_equations_from
    from .geometry import frame_matrix

    cos, sin, e = _layout_symbols()
    c, s = cos[1], sin[1]
    sigma, omega, t = sp.symbols("sigma omega t")
    r1x, r2x, r3x = RHO_X

    def never_zero(expr):
        """No layout (c, s) with s != 0 makes every coefficient of expr (in the joints and e) vanish."""
        return no_common_zero(sp.Poly(sp.expand(expr), *S.actuated, e).coeffs(), (c, s), [s * t - 1], (t,))

    def check():
        frames = [frame_matrix(1, 0), frame_matrix(c, s), frame_matrix(-1, 0)]     # legs 1 and 3 parallel
        e12, e13, e23 = (sp.expand(x.subs(r3x, sigma - r1x)) for x in distance_equations_from(frames, e))
        G = sp.expand(e**2 - (S.rho1z - S.rho3z)**2 - (S.rho1y + S.rho3y)**2)
        ok = sp.expand(e13 - (sigma**2 - G)) == 0
        Lp = sp.Poly(_reduce_circle(e12 - e23, [(c, s)]), r1x)
        ok = ok and Lp.degree() == 1 and sp.expand(Lp.LC() - 2 * sigma) == 0
        L1, L0 = Lp.all_coeffs()
        p2, p1, p0 = sp.Poly(e12, r1x).all_coeffs()          # L1^2 e12 at rho1x = -L0 / L1
        N = sp.Poly(_reduce_circle(p2 * L0**2 - p1 * L0 * L1 + p0 * L1**2, [(c, s)]), sigma)
        N = sp.Poly(N.rem(sp.Poly(sigma**2 - G, sigma)).as_expr(), sigma)
        ok = ok and N.degree() <= 0                       # free of sigma: rho2x satisfies a quadratic
        quad = sp.Poly(_reduce_circle(N.as_expr(), [(c, s)]), r2x)
        ok = ok and quad.degree() == 2 and never_zero(quad.LC())
        a2, a1, _ = quad.all_coeffs()
        # rho1x = -L0 / (2 sigma) = -sigma L0 / (2 G) with rho2x = -a1 / (2 a2) + omega, in the basis 1, sigma, omega,
        # sigma omega of the biquadratic field: it takes four values when two of the last three coefficients
        # are non-zero
        num = sp.Poly(sp.expand(-sigma * L0.subs(r2x, -a1 / (2 * a2) + omega) * a2), sigma, omega)
        num = sp.Poly(num.rem(sp.Poly(sigma**2 - G, sigma, omega)).as_expr(), sigma, omega)
        for joint in (num, sp.Poly(2 * G * a2 * sigma, sigma, omega) - num):        # rho1x and rho3x = sigma - rho1x
            for mono in (sigma, sigma * omega):
                coeff = sp.numer(sp.together(_reduce_circle(joint.coeff_monomial(mono), [(c, s)])))
                ok = ok and never_zero(coeff)
        return ok
    return _timed(
        "parallel chain", "With legs 1 and 3 parallel (at 0° and 180°, leg 2 at any other direction; every "
        "parallel layout is one of these up to a turn of the base and a relabelling of the legs): the (1,3) equation "
        r"is $s^2 = g$ with $s = \rho_{1x} + \rho_{3x}$ and $g$ free of the passive joints; the difference of the "
        r"other two is linear in $\rho_{1x}$; what is left is a quadratic in $\rho_{2x}$ over the field of the "
        r"actuated joints, free of $s$. So $\rho_{2x}$ takes two values and its quartic is the square of an "
        r"irreducible quadratic, while $\rho_{1x}$ and $\rho_{3x}$ have non-zero coordinates on $s$ and on $s\,w$ "
        r"($w$ the square root of that quadratic's discriminant) and take four values: their quartics are "
        r"irreducible with group $V_4$.", check)


@shared_result
def layout_plane_theorem() -> LayoutTheorem:
    """The structure of the DKM for every layout and edge, proved with the leg directions as symbols.

    Four exact computations (each a :class:`Lemma`), over Q(sqrt 3)[c_i, s_i, e] modulo
    c_i^2 + s_i^2 = 1 where needed:

    1. signed area: the Galois group of the four assembly modes over K(actuated) lies in D4, so
       every kept joint is reached by square roots;
    2. tilt discriminants: it is D4 when no two passive axes are parallel, V4 when two are;
    3. separation: each kept joint separates the two assembly modes of a tilt branch; with (2) a
       non-parallel layout's quartic is irreducible with group D4 for every kept joint;
    4. parallel chain: for a parallel pair the third leg's joint satisfies a quadratic (its quartic
       is a square, group C2) and the pair's joints have irreducible quartics with group V4.

    Why a specialisation proves a design's structure (:func:`dkm_structure`): the Galois group at a
    rational point where the quartic keeps degree 4 and distinct roots is a subgroup of the generic
    one, and a factorization there bounds the generic factorization from below.

    Examples
    --------
    >>> theorem = layout_plane_theorem()
    >>> theorem.proved, [lem.name for lem in theorem.lemmas]
    (True, ['signed area', 'tilt discriminants', 'separation', 'parallel chain'])
    """
    t = time.process_time()
    lemmas = (_signed_area_lemma(), _tilt_discriminant_lemma(), _separation_lemma(), _parallel_chain_lemma())
    return LayoutTheorem(lemmas, time.process_time() - t)


# ---------------------------------------------------------------------------
# The structure over the layout plane
# ---------------------------------------------------------------------------
def _layout_class(t2, t3, same):
    """(valid, third leg of the parallel pair or 0) for legs at 0, t2, t3; ``same(a, b)`` compares angles mod 360."""
    valid = ~(same(t2, 0) | same(t3, 0) | same(t3, t2))
    third = np.where(same(t2, 180), 3, np.where(same(t3, 180), 2, np.where(same(t3 - t2, 180), 1, 0)))
    return valid, np.where(valid, third, 0)


def _generic_groups(third):
    """Per kept joint k = 1, 2, 3: the generic group ("C2" for the third leg of a parallel pair, else V4 or D4)."""
    third = np.asarray(third)
    return [np.where(third == k, "C2", np.where(third > 0, "V4", "D4")) for k in (1, 2, 3)]


def dkm_structure_map(theta2_deg, theta3_deg, atol: float = 1e-9) -> dict:
    """The generic DKM structure over the layout plane (leg 1 at 0°, legs 2 and 3 at theta2, theta3), vectorized.

    The structure is the one proved in :func:`layout_plane_theorem`; it changes only on the three
    lines where two passive axes are parallel (theta2 = 180°, theta3 = 180°, theta3 - theta2 = 180°).

    Parameters
    ----------
    theta2_deg, theta3_deg : array_like
        Leg angles in degrees (broadcast together).
    atol : float
        Tolerance in degrees of the parallel and coincidence tests.

    Returns
    -------
    dict of ndarray
        ``valid`` (three distinct directions), ``parallel`` (two passive axes parallel), ``quadratic_leg``
        (the leg whose kept joint satisfies a quadratic, 0 for none), ``system_group`` ("D4" or "V4"),
        ``nested`` (the square roots are nested), ``group_rho1x``, ``group_rho2x``, ``group_rho3x``.

    Examples
    --------
    >>> m = dkm_structure_map([120, 90, 90], [-120, -90, 180])
    >>> m["system_group"].tolist(), m["quadratic_leg"].tolist(), m["group_rho1x"].tolist()
    (['D4', 'V4', 'V4'], [0, 1, 2], ['D4', 'C2', 'V4'])
    """
    t2, t3 = np.broadcast_arrays(np.asarray(theta2_deg, dtype=float), np.asarray(theta3_deg, dtype=float))

    def same(a, b):
        r = np.mod(np.asarray(a) - b, 360.0)
        return (r < atol) | (r > 360.0 - atol)
    valid, third = _layout_class(t2, t3, same)
    parallel = third > 0
    groups = _generic_groups(third)
    out = {"valid": valid, "parallel": parallel, "quadratic_leg": third,
           "system_group": np.where(parallel, "V4", "D4"), "nested": ~parallel & valid}
    out.update({f"group_rho{k}x": np.where(valid, g, "") for k, g in zip((1, 2, 3), groups)})
    return out


def _design_class(design: Design) -> int:
    """The third leg of the design's parallel pair (0 for none), with exact angles."""
    t1, t2, t3 = (sp.Rational(a) for a in design.leg_angles_deg)

    def same(a, b):
        return np.asarray(sp.Rational(a - b) % 360 == 0)
    _, third = _layout_class(t2 - t1, t3 - t1, same)
    return int(third)


_GENERIC = {"D4": PolynomialStructure(((4, 1),), "D4", 1), "V4": PolynomialStructure(((4, 1),), "V4", 3),
            "C2": PolynomialStructure(((2, 2),), "C2", 3)}


def generic_structure(design: Design) -> tuple:
    """The proved generic :class:`PolynomialStructure` of each kept joint (rho1x, rho2x, rho3x) of a design.

    Examples
    --------
    >>> [g.group for g in generic_structure(Design(leg_angles_deg=(0, 90, -90)))]
    ['C2', 'V4', 'V4']
    """
    require_design(design)
    return tuple(_GENERIC[str(g)] for g in _generic_groups(_design_class(design)))


# ---------------------------------------------------------------------------
# One design
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class JointStructure(_GroupWords):
    """The DKM structure when one passive joint is kept.

    Attributes
    ----------
    joint : str
        ``"rho1x"``, ``"rho2x"`` or ``"rho3x"``.
    factor_degrees : tuple of (int, int)
        The irreducible factors over the design's field at generic actuated values: (degree, multiplicity).
    group : str
        The Galois group over K(actuated) of the kept joint's values.
    resolvent_roots : int
        Roots of the resolvent cubic in K(actuated) (with multiplicity).
    degree : int
        Degree of the kept joint over K(actuated): 4, or 2 when the quartic is a square.
    group_over_rationals : str or None
        SymPy's ``galois_group`` over Q at the samples, where the quartic there has rational
        coefficients and is irreducible over Q (``None`` elsewhere).
    square_roots, nested : bool
        Whether the roots come by square roots alone, and whether those must be nested (read from ``group``).
    """

    joint: str
    factor_degrees: tuple
    group: str
    resolvent_roots: int
    degree: int
    group_over_rationals: str | None = None


    def record(self) -> dict:
        return {"joint": self.joint, "factor_degrees": [list(p) for p in self.factor_degrees], "group": self.group,
                "resolvent_roots": self.resolvent_roots, "degree": self.degree,
                "square_roots": self.square_roots, "nested": self.nested,
                "group_over_rationals": self.group_over_rationals}


@dataclass(frozen=True)
class DKMStructure:
    """The structure of a design's direct kinematics (see :func:`dkm_structure`).

    Attributes
    ----------
    design : Design
    field : str
        The design's field, LaTeX (:meth:`ppps.numberfield.DesignField.latex_name`).
    joints : tuple of JointStructure
        Kept joint rho1x, rho2x, rho3x.
    system_group : str
        The Galois group of the four assembly modes over K(actuated): D4 or V4.
    parallel_pair : tuple
        The two legs with parallel passive axes, or ().
    standing : str
        ``"proved"`` (the theorem's upper bound met by a specialisation) or ``"observed"``.
    method : str
    seed, samples : int
        The random rational actuations (denominator 97).
    samples_agreeing : int
        How many samples show the generic structure for every kept joint.
    sample_structures : tuple
        Per sample, per kept joint: (factor degrees, group).
    cpu_seconds : float
        Process time of the per-design computation (the theorem, computed once, excluded).
    """

    design: Design
    field: str
    joints: tuple
    system_group: str
    parallel_pair: tuple
    standing: str
    method: str
    seed: int
    samples: int
    samples_agreeing: int
    sample_structures: tuple = field(repr=False)
    cpu_seconds: float = 0.0

    @property
    def square_roots(self) -> bool:
        """Every kept joint is reached by square roots."""
        return all(j.square_roots for j in self.joints)

    @property
    def nested(self) -> bool:
        """The assembly modes need nested square roots (group D4)."""
        return self.system_group not in elementary_groups

    @property
    def depends_on_kept_joint(self) -> bool:
        """Whether the factorization or the group changes with the kept joint."""
        return len({(j.factor_degrees, j.group) for j in self.joints}) > 1

    @property
    def quadratic_joints(self) -> tuple:
        """The kept joints whose quartic is the square of a quadratic."""
        return tuple(j.joint for j in self.joints if j.degree == 2)

    def record(self) -> dict:
        """Plain JSON data: the design, per kept joint the structure, the verdicts and the standing."""
        K = self.design.field
        return {"design": self.design.describe(), "field": self.field,
                "field_definition": "" if K.radicals else K.latex_definition(),
                "joints": [j.record() for j in self.joints], "system_group": self.system_group,
                "parallel_pair": list(self.parallel_pair), "square_roots": self.square_roots,
                "nested": self.nested, "depends_on_kept_joint": self.depends_on_kept_joint,
                "quadratic_joints": list(self.quadratic_joints), "standing": self.standing,
                "method": self.method, "seed": self.seed, "samples": self.samples,
                "samples_agreeing": self.samples_agreeing,
                "sample_structures": [[{"factor_degrees": [list(p) for p in fd], "group": g} for fd, g in row]
                                      for row in self.sample_structures],
                "cpu_seconds": round(self.cpu_seconds, 3)}


def dkm_structure(design: Design, seed: int = DEFAULT_SEED, samples: int = DEFAULT_SAMPLES) -> DKMStructure:
    """How the DKM quartic of each kept joint factors and what its Galois group is (paper, §1 and §2.2).

    At ``samples`` random rational actuations (denominator 97, ``seed``) the quartic of each kept
    joint is computed exactly (:func:`kept_joint_polynomial`), factored over the design's field and
    its Galois group found (resolvent cubic, :mod:`ppps.galois`; SymPy's ``galois_group`` as well
    where the coefficients are rational).  The generic structure is the one of
    :func:`layout_plane_theorem`; it is ``"proved"`` for the design when the theorem holds and a
    sample attains it (upper and lower bound meet), else the samples' structure is reported as
    ``"observed"``.

    Examples
    --------
    >>> st = dkm_structure(Design(leg_angles_deg=(0, 90, -90)), samples=1)
    >>> [j.factor_degrees for j in st.joints], st.quadratic_joints, st.depends_on_kept_joint
    ([((2, 2),), ((4, 1),), ((4, 1),)], ('rho1x',), True)
    """
    require_design(design)
    start = time.process_time()
    F = _arithmetic(design.field)
    rows, over_q = [], {k: set() for k in (1, 2, 3)}
    for act in random_actuations(samples, seed):
        row = []
        for k in (1, 2, 3):
            coeffs = _kept_joint_coefficients(design, act, k)
            row.append(polynomial_structure(F, coeffs))
            g = _sympy_group_over_rationals(coeffs)
            if g is not None:
                over_q[k].add(g)
        rows.append(tuple(row))
    elapsed = time.process_time() - start
    theorem = layout_plane_theorem()
    generic = generic_structure(design)
    agreeing = sum(1 for row in rows if row == generic)
    for act, row in zip(random_actuations(samples, seed), rows):
        for k, got, want in zip((1, 2, 3), row, generic):
            degree = sum(d * m for d, m in got.factor_degrees)
            if theorem.proved and degree == 4 and GROUP_ORDERS[want.group] % GROUP_ORDERS[got.group]:
                raise ArithmeticError(f"design {design.name!r}: at {act} the quartic in rho{k}x has group {got.group}, "
                                      f"not a subgroup of the proved generic group {want.group}")
    third = _design_class(design)
    pair = tuple(k for k in (1, 2, 3) if k != third) if third else ()
    if theorem.proved and agreeing:
        standing, structures = "proved", generic
        method = (f"upper bound: the layout theorem (symbolic leg directions); lower bound: exact factorization "
                  f"and Galois group at {agreeing} of {samples} random rational actuations (denominator "
                  f"{DENOMINATOR}, seed {seed})"
                  + (f"; at the other {samples - agreeing} the quartics split further or have a smaller group, a "
                     "subgroup of the generic one, as at special actuated values" if agreeing < samples else ""))
    else:
        standing = "observed"
        structures = max(set(rows), key=rows.count)
        method = f"exact factorization at {samples} random rational actuations (denominator {DENOMINATOR}, seed {seed})"
    joints = tuple(JointStructure(f"rho{k}x", s.factor_degrees, s.group, s.resolvent_roots,
                                  2 if s.factor_degrees == ((2, 2),) else 4,
                                  next(iter(over_q[k])) if len(over_q[k]) == 1 else None)
                   for k, s in zip((1, 2, 3), structures))
    system = "V4" if pair else "D4"
    return DKMStructure(design, design.field.latex_name(), joints, system, pair, standing, method, seed, samples,
                        agreeing, tuple(tuple((s.factor_degrees, s.group) for s in row) for row in rows), elapsed)


# ---------------------------------------------------------------------------
# The paper's U-shaped claim, and the findings
# ---------------------------------------------------------------------------
def _u_shaped_design() -> Design:
    return Design(leg_angles_deg=(0, 90, -90), edge=1, name="u-shaped")


@dataclass(frozen=True)
class UShapedVerdict:
    """The paper's claim (§1) that for a U-shaped base "the DKM can be solved with only quadratic equations".

    Attributes
    ----------
    verdict : str
        One of :data:`ppps.paper.VERDICTS`: ``"exact"`` when the study's reading confirms it.
    reading : Design
        The study's reading of the U-shaped base.
    structure : DKMStructure
        Its DKM structure.
    delta : DKMStructure
        The paper's Delta-shaped design, for comparison.
    every_layout : bool
        Whether every layout's DKM is solvable by square roots (the theorem): then the claim is not
        what sets the U-shaped base apart; what does is that its square roots are not nested.
    remark : str
        One sentence generated from the computation.
    """

    verdict: str
    reading: Design
    structure: DKMStructure
    delta: DKMStructure
    every_layout: bool
    remark: str

    def record(self) -> dict:
        return {"claim": "For a U-shaped base the DKM is simple and can be solved with only quadratic equations",
                "location": "§1", "out_of_scope_id": "scope-mepam-variants", "verdict": self.verdict,
                "reading": self.reading.describe(), "group": self.structure.system_group,
                "nested": self.structure.nested, "quadratic_joints": list(self.structure.quadratic_joints),
                "depends_on_kept_joint": self.structure.depends_on_kept_joint,
                "every_layout_solvable_by_square_roots": self.every_layout,
                "delta_group": self.delta.system_group, "delta_nested": self.delta.nested,
                "standing": self.structure.standing, "remark": self.remark}


def u_shaped_claim(design: Design | None = None, seed: int = DEFAULT_SEED,
                   samples: int = DEFAULT_SAMPLES) -> UShapedVerdict:
    """Check the paper's U-shaped claim on the study's reading of the U-shaped base (legs 0°, 90°, -90°).

    "Solved with only quadratic equations" is read as: every assembly mode is reached by square
    roots of elements of K(actuated) (no nesting), the kept joint rho1x by a single quadratic.

    Examples
    --------
    >>> v = u_shaped_claim(samples=1)
    >>> v.verdict, v.structure.quadratic_joints, v.delta.nested
    ('exact', ('rho1x',), True)
    """
    from .paper import VERDICTS

    reading = design if design is not None else _u_shaped_design()
    st = dkm_structure(reading, seed, samples)
    delta = dkm_structure(paper_design(), seed, samples)
    confirmed = st.square_roots and not st.nested and "rho1x" in st.quadratic_joints
    verdict = "exact" if confirmed else "differs"
    assert verdict in VERDICTS
    every = layout_plane_theorem().proved
    remark = (f"For the reading with legs at {_angles_text(reading)} the quartic in $\\rho_{{1x}}$ is the square of an "
              f"irreducible quadratic and the four assembly modes need two independent square roots (Galois group "
              f"{GROUP_TEX[st.system_group]}); the Delta base's DKM is also solved by square roots, nested ones "
              f"(Galois group {GROUP_TEX[delta.system_group]}): solvability by square roots holds for every layout, "
              f"and what sets the U-shaped base apart is that its square roots are independent, as for every layout "
              f"with two parallel passive axes")
    if not every:
        remark += "; whether every layout is solvable by square roots was not established"
    return UShapedVerdict(verdict, reading, st, delta, every, remark + ".")


def _angles_text(design: Design) -> str:
    parts = [f"{sp.latex(sp.Rational(a))}°".replace("-", "−") for a in design.leg_angles_deg]
    return ", ".join(parts[:-1]) + " and " + parts[-1]


def _slug(name: str) -> str:
    out = "".join(ch if ch.isalnum() else "-" for ch in name.lower())
    while "--" in out:
        out = out.replace("--", "-")
    return out.strip("-")


def _joint_tex(joint: str) -> str:
    return rf"$\rho_{{{joint[3:]}}}$"


def _field_text(design: Design) -> str:
    K = design.field
    text = f"${K.latex_name()}$"
    return text if K.radicals else text + f" with ${K.latex_definition()}$"


def _names(items) -> str:
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _design_statement(st: DKMStructure) -> str:
    d = st.design
    head = (f"For the layout with legs at {_angles_text(d)} and edge {d.edge}, at generic actuated values and over "
            f"{_field_text(d)}: ")
    by_group = {}
    for j in st.joints:
        by_group.setdefault((j.factor_degrees, j.group), []).append(j.joint)
    parts = []
    for (fd, group), joints in by_group.items():
        one = len(joints) == 1
        which = ("the quartic in " if one else "the quartics in ") + _names([_joint_tex(j) for j in joints])
        verb = "is" if one else "are"
        if fd == ((2, 2),):
            parts.append(f"{which} {verb} the square of an irreducible quadratic (Galois group {GROUP_TEX[group]})")
        elif fd == ((4, 1),):
            parts.append(f"{which} {verb} irreducible with Galois group {GROUP_TEX[group]}")
        else:
            degrees = " + ".join(f"{deg}" + (f" × {m}" if m > 1 else "") for deg, m in fd)
            parts.append(f"{which} {verb} a product of factors of degrees {degrees} (Galois group {GROUP_TEX[group]})")
    body = "; ".join(parts)
    if st.nested:
        tail = "; the DKM needs nested square roots"
        tail += ("" if st.depends_on_kept_joint else ", whichever passive joint is kept")
    else:
        tail = (f"; legs {_names([str(k) for k in st.parallel_pair])} have parallel passive axes, so the DKM is solved "
                f"by two independent square roots, and the answer depends on the kept joint")
    return head + body + tail + "."


def _lemma_check(lem) -> str:
    """A lemma as one check of a finding, ``name: statement``, the statement's first word in lower case
    (the check follows others in one sentence)."""
    text = lem.statement
    if len(text) > 1 and text[0].isupper() and text[1].islower():
        text = text[0].lower() + text[1:]
    return f"{lem.name}: {text}"


def dkm_structure_findings(designs, seed: int = DEFAULT_SEED, samples: int = DEFAULT_SAMPLES) -> list:
    """The findings of the DKM structure: for every layout, for each design given, and the U-shaped claim.

    Parameters
    ----------
    designs : iterable of Design
    seed, samples : int
        The random rational actuations of :func:`dkm_structure`.

    Returns
    -------
    list of ppps.findings.Finding
        ``dkm-square-roots-every-layout``, ``dkm-nesting-parallel-axes``, one ``dkm-structure-<name>``
        per design and ``dkm-u-shaped-quadratics``.

    Examples
    --------
    >>> fs = dkm_structure_findings([paper_design()], samples=1)
    >>> [f.id for f in fs]
    ['dkm-square-roots-every-layout', 'dkm-nesting-parallel-axes', 'dkm-structure-paper', 'dkm-u-shaped-quadratics']
    """
    designs = [require_design(d, "designs[]") for d in designs]
    theorem = layout_plane_theorem()
    standing = "proved" if theorem.proved else "observed"
    method = "exact symbolic computation with the leg directions as symbols: " + "; ".join(
        f"{lem.name} ({'verified' if lem.verified else 'not verified'})" for lem in theorem.lemmas)
    fn = "ppps.dkm_structure.layout_plane_theorem"
    out = [
        Finding("dkm-square-roots-every-layout",
                "For every layout of the three passive axes and every edge, the direct kinematics is solvable by "
                "square roots: the Galois group of the four assembly modes over the field of the actuated values lies "
                "in " + GROUP_WORDS["D4"] + ", so a chain of two quadratic equations gives every kept joint.",
                "every layout of three horizontal passive axes, any platform edge, generic actuated values",
                standing, method, fn, checks=tuple(_lemma_check(lem) for lem in theorem.lemmas[:1])),
        Finding("dkm-nesting-parallel-axes",
                "The Galois group of the assembly modes is " + GROUP_WORDS["D4"] + " (nested square roots, every kept "
                "joint's quartic irreducible) unless two passive axes are parallel; then it is " + GROUP_WORDS["V4"]
                + " (two independent square roots), the quartic in the third leg's passive joint is the square of a "
                "quadratic and the quartics in the other two are irreducible.",
                "every layout (leg 1 at 0°, legs 2 and 3 anywhere), any edge, generic actuated values",
                standing, method, fn, checks=tuple(_lemma_check(lem) for lem in theorem.lemmas[1:])),
    ]
    for d in designs:
        st = dkm_structure(d, seed, samples)
        out.append(Finding(f"dkm-structure-{_slug(d.name)}", _design_statement(st),
                           f"the design {d.name}, generic actuated values", st.standing, st.method,
                           "ppps.dkm_structure.dkm_structure",
                           checks=(f"{st.samples_agreeing} of {st.samples} samples show the generic structure "
                                   f"for every kept joint",)))
    v = u_shaped_claim(seed=seed, samples=samples)
    claim = ("confirms" if v.verdict == "exact" else "does not confirm")
    out.append(Finding("dkm-u-shaped-quadratics",
                       f"The study's reading of the U-shaped base {claim} that its DKM is solved with only quadratic "
                       f"equations: " + v.remark[0].lower() + v.remark[1:],
                       "the U-shaped base read as legs at 0°, 90° and −90°, edge 1 (paper, §1)", v.structure.standing,
                       v.structure.method, "ppps.dkm_structure.u_shaped_claim"))
    return out
