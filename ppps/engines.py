"""The independent engine (python-flint) for the study's symbolic steps, and the benchmark's step list.

SymPy computes every result shown in the book.  This module recomputes the
heavy steps with FLINT's multivariate polynomials, so that the two engines can
be compared (tests) and timed against each other (:mod:`ppps.bench`):

- the resultant elimination of the DKM polynomial (paper, section 2.2);
- det A of the parallel Jacobian (paper, Eq. (21));
- the Groebner bases of the self-motion chapter (in :mod:`ppps.groebner`).

sqrt(3) enters as the variable ``s`` (:data:`ppps.algebra.SQRT3`), reduced
modulo ``s**2 - 3``.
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


def to_flint(expr, gens, ctx=None):
    """A SymPy polynomial (sqrt(3) allowed) as an ``fmpq_mpoly`` in ``gens`` (``s`` first)."""
    import flint

    ctx = ctx or _context(gens)
    e = sqrt3_as_symbol(sp.sympify(expr))
    poly = sp.Poly(e, *gens)
    return ctx.from_dict({m: flint.fmpq(int(c.p), int(c.q)) for m, c in poly.terms()}) if not poly.is_zero \
        else ctx.from_dict({})


def from_flint(poly, gens) -> sp.Expr:
    """An ``fmpq_mpoly`` back as a SymPy expression, ``s`` replaced by sqrt(3)."""
    out = []
    for m, c in poly.to_dict().items():
        out.append(sp.Rational(int(c.p), int(c.q)) * sp.Mul(*[g**k for g, k in zip(gens, m)]))
    return sp.expand(sp.Add(*out).subs(SQRT3, sp.sqrt(3)))


def reduce_sqrt3(poly, ctx):
    """Remainder of ``poly`` modulo ``s**2 - 3`` (``s`` is the first, lex-largest variable)."""
    s = ctx.gens()[0]
    _, r = divmod(poly, s**2 - 3)
    return r


def flint_dkm_resultant(design: Design) -> sp.Expr:
    """The DKM polynomial in rho1x by FLINT resultants: Res_rho3x(e13, Res_rho2x(e12, e23)).

    The same elimination as :func:`ppps.dkm_polynomial`, with a general
    resultant instead of the closed form for monic quadratics.
    """
    from .dkm import distance_equations

    gens = (SQRT3, S.rho2x, S.rho3x, S.rho1x) + S.actuated
    ctx = _context(gens)
    e12, e13, e23 = (to_flint(e, gens, ctx) for e in distance_equations(design))
    r1 = reduce_sqrt3(e12.resultant(e23, str(S.rho2x)), ctx)
    r2 = reduce_sqrt3(e13.resultant(r1, str(S.rho3x)), ctx)
    return from_flint(r2, gens)


def flint_det(matrix, gens=None) -> sp.Expr:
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
    if gens is None:
        free = set().union(*(sp.sympify(e).free_symbols for e in M)) - {SQRT3}
        gens = (SQRT3,) + tuple(sorted(free, key=str))
    ctx = _context(gens)
    a = [[to_flint(M[i, j], gens, ctx) for j in range(n)] for i in range(n)]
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
    return sp.expand(sign * from_flint(reduce_sqrt3(a[n - 1][n - 1], ctx), gens))


def benchmark_steps(design: Design) -> list:
    """``(name, sympy_step, flint_step)`` for every symbolic step of the default runs.

    Each step is a function without arguments that recomputes (no cache) the
    step from the design; ``flint_step`` is ``None`` where no independent
    computation exists.
    """
    from . import dkm, groebner, singularity

    A = singularity.jacobians(design)[0]
    steps = [
        ("resultant elimination (DKM polynomial)", lambda: dkm._dkm_poly.__wrapped__(design),
         lambda: flint_dkm_resultant(design)),
        ("det A (Eq. (21))", lambda: sp.expand(A.det(method="berkowitz")), lambda: flint_det(A)),
        ("factorization of det A", lambda: singularity._parallel_singularity.__wrapped__(design), None),
    ]
    for with_norm in (True, False):
        name = "Groebner basis, self-motion elimination" + ("" if with_norm else " without the unit norm")
        steps.append((name, (lambda w=with_norm: groebner.self_motion_elimination(design, w, engine="sympy")),
                      (lambda w=with_norm: groebner.self_motion_elimination(design, w, engine="flint"))))
    return steps
