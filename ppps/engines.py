"""The independent engine (python-flint) for the study's symbolic steps, and the benchmark's step list.

SymPy computes every result shown in the book.  This module recomputes the
heavy steps with FLINT's multivariate polynomials, so that the two engines can
be compared (tests) and timed against each other (:mod:`ppps.book.bench`):

- the resultant elimination of the DKM polynomial (paper, section 2.2);
- det A of the parallel Jacobian (paper, Eq. (21));
- the Groebner bases of the self-motion chapter (in :mod:`ppps.groebner`).

The design's numbers enter as the generator gamma_N of its field (sqrt(3) as the
variable ``s`` when no field is given), reduced modulo the minimal polynomial
(:mod:`ppps.numberfield`).
"""
from __future__ import annotations

import sympy as sp

from . import symbols as S
from .design import Design
from .algebra import SQRT3, sqrt3_as_symbol

__all__ = ["to_flint", "from_flint", "reduce_sqrt3", "flint_dkm_resultant", "flint_det",
           "benchmark_steps"]


def _context(gens):
    import flint

    return flint.fmpq_mpoly_ctx.get(tuple(str(g) for g in gens), "lex")


def to_flint(expr, gens, ctx=None, field=None):
    """A SymPy polynomial as an ``fmpq_mpoly`` in ``gens``.

    With ``field`` (a :class:`ppps.numberfield.DesignField`) its radicals are written in the
    field's generator, which must be among ``gens``; without it sqrt(3) becomes ``s``.
    """
    import flint

    ctx = ctx or _context(gens)
    e = field.to_generator(sp.sympify(expr)) if field is not None else sqrt3_as_symbol(sp.sympify(expr))
    poly = sp.Poly(e, *gens)
    return ctx.from_dict({m: flint.fmpq(int(c.p), int(c.q)) for m, c in poly.terms()}) if not poly.is_zero \
        else ctx.from_dict({})


def from_flint(poly, gens, field=None) -> sp.Expr:
    """An ``fmpq_mpoly`` back as a SymPy expression: ``s`` replaced by sqrt(3), or the field's
    generator written in the reader's form when ``field`` is given."""
    out = []
    for m, c in poly.to_dict().items():
        out.append(sp.Rational(int(c.p), int(c.q)) * sp.Mul(*[g**k for g, k in zip(gens, m)]))
    e = sp.expand(sp.Add(*out))
    return field.from_generator(e) if field is not None else sp.expand(e.subs(SQRT3, sp.sqrt(3)))


def reduce_sqrt3(poly, ctx, field=None):
    """Remainder of ``poly`` modulo ``s**2 - 3`` (or the field's minimal polynomial); the
    constant's variable is the first, lex-largest one."""
    s = ctx.gens()[0]
    relation = s**2 - 3
    if field is not None:
        relation = to_flint(field.minimal_polynomial, (field.generator,) + tuple(
            sp.Symbol(n) for n in ctx.names()[1:]), ctx)
    _, r = divmod(poly, relation)
    return r


def flint_dkm_resultant(design: Design) -> sp.Expr:
    """The DKM polynomial in rho1x by FLINT resultants: Res_rho3x(e13, Res_rho2x(e12, e23)).

    The same elimination as :func:`ppps.dkm_polynomial`, with a general
    resultant instead of the closed form for monic quadratics.
    """
    from .dkm import distance_equations

    K = design.field
    gens = (K.generator, S.rho2x, S.rho3x, S.rho1x) + S.actuated
    ctx = _context(gens)
    e12, e13, e23 = (to_flint(e, gens, ctx, K) for e in distance_equations(design))
    r1 = reduce_sqrt3(e12.resultant(e23, str(S.rho2x)), ctx, K)
    r2 = reduce_sqrt3(e13.resultant(r1, str(S.rho3x)), ctx, K)
    return from_flint(r2, gens, K)


def flint_det(matrix, gens=None, field=None) -> sp.Expr:
    """Determinant of a square SymPy matrix of polynomials (sqrt(3) allowed), by fraction-free Bareiss.

    The elimination runs in Q[s, ...] with ``s`` free, where every Bareiss
    division is exact; the result is reduced modulo ``s**2 - 3`` at the end.

    Examples
    --------
    >>> flint_det(sp.Matrix([[S.q1, sp.sqrt(3)], [sp.sqrt(3), S.q2]]))
    q1*q2 - 3
    """
    M = sp.Matrix(matrix)
    n = M.rows
    if M.cols != n:
        raise ValueError(f"flint_det needs a square matrix, got {M.shape}")
    const = field.generator if field is not None else SQRT3
    if gens is None:
        free = set().union(*(sp.sympify(e).free_symbols for e in M)) - {SQRT3, const}
        gens = (const,) + tuple(sorted(free, key=str))
    ctx = _context(gens)
    a = [[to_flint(M[i, j], gens, ctx, field) for j in range(n)] for i in range(n)]
    one = ctx.from_dict({(0,) * len(gens): 1})
    prev, sign = one, 1
    for k in range(n - 1):
        if a[k][k].is_zero():
            swap = next((i for i in range(k + 1, n) if not a[i][k].is_zero()), None)
            if swap is None:
                return sp.Integer(0)
            a[k], a[swap] = a[swap], a[k]
            sign = -sign
        for i in range(k + 1, n):
            for j in range(k + 1, n):
                # exact division in Q[s, ...]; s is reduced modulo s^2 - 3 only at the end
                a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) / prev
        prev = a[k][k]
    return sp.expand(sign * from_flint(reduce_sqrt3(a[n - 1][n - 1], ctx, field), gens, field))


def benchmark_steps(design: Design) -> list:
    """``(name, sympy_step, flint_step)`` for every symbolic step of the default runs.

    Each step is a function without arguments that recomputes (no cache) the
    step from the design; ``flint_step`` is ``None`` where no independent
    computation exists.
    """
    from . import dkm, orientations, selfmotion, singularity

    A = singularity.jacobians(design)[0]
    K = design.field
    heavy = K.degree > 4 or any(c.constants for c in orientations.real_components(design))
    steps = [
        ("resultant elimination (DKM polynomial)", lambda: dkm._dkm_poly.__wrapped__(design),
         lambda: flint_dkm_resultant(design)),
        ("det A (Eq. (21))", lambda: singularity._det_A.__wrapped__(design), lambda: flint_det(A, field=K)),
        ("factorization of det A", lambda: singularity._parallel_singularity.__wrapped__(design), None),
        ("self-motion components", lambda: selfmotion._components.__wrapped__(design), None),
    ]
    for with_norm in (True, False):
        name = "Groebner basis, self-motion elimination" + ("" if with_norm else " without the unit norm")
        first = "singular" if heavy else "sympy"
        steps.append((name, (lambda w=with_norm, e=first: orientations._elimination.__wrapped__(design, 0, w, e)),
                      None if heavy else (lambda w=with_norm: orientations._elimination.__wrapped__(design, 0, w, "flint"))))
    return steps
