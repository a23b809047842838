"""Groebner elimination: where the self-motions live (paper, end of section 3).

The paper adds the self-motion conditions to the constraint equations and
eliminates, with a Groebner basis, everything but the quaternion components
q2, q3, q4; it prints six polynomials (Eq. (23)) and describes their zeros,
together with the singularity surfaces (Eq. (22)), as a unit circle
(Figure 4).  This module recomputes that elimination and provides what is
needed to compare, decompose and interpret its result:

* :func:`groebner_timed`, :func:`eliminate` -- timed reduced Groebner bases
  with three interchangeable engines (SymPy; python-flint's naive Buchberger
  on integer polynomials; Singular, when installed);
* :func:`membership_certificate`, :func:`compare_ideals`,
  :func:`basis_properties` -- ideal equality, membership with the cofactors
  that prove it, and whether a set of polynomials is a (reduced) basis;
* :func:`components` -- the zero set split into irreducible pieces by a
  factorizing Groebner computation, with the dimension of each piece;
* :func:`ppps.orientations.self_motion_orientations` -- the paper's Eq. (23), recomputed.

The elimination order
---------------------
Lexicographic, with the generators in the order of :data:`ELIMINATION_ORDER`::

    rho1y > rho1z > rho2y > rho2z > rho3y > rho3z > x > y > z > q1 > q2 > q3 > q4

Every variable to be eliminated is greater than q2, q3, q4, so the elements
of the lex basis free of the first ten variables form the reduced lex basis
(q2 > q3 > q4) of the elimination ideal.

Integer engines and sqrt(3)
---------------------------
python-flint's ``fmpz_mpoly`` and Singular's ``ring r = 0`` work over the
rationals.  The paper's equations contain sqrt(3); it is brought in as an
extra, smallest variable :data:`SQRT3` (named ``s``) with the relation
``s**2 - 3``.
"""
from __future__ import annotations

import itertools
import math
import re
import resource
import shutil
import subprocess
import tempfile
import time
from dataclasses import dataclass, field

import sympy as sp

from . import symbols as S
from .algebra import SQRT3, lift_sqrt3, unit_norm
from .design import Design
from .kinematics import constraint_equations
from .numberfield import algebraic_tower, charge_engine, remaining_cpu_seconds

__all__ = [
    "ELIMINATED", "KEPT", "ELIMINATION_ORDER", "SQRT3", "ENGINES", "TimedBasis",
    "groebner_timed", "timed", "eliminate", "available_engines", "lift_sqrt3",
    "Certificate", "membership_certificate", "lift_certificate", "IdealComparison", "compare_ideals",
    "basis_properties", "generating_subsets", "dimension", "split_by_factors", "Component", "components", "vanishes_on", "curve_meets",
    "opposite_quaternion_pairs", "components_over_field", "numeric_points", "in_ideal_singular",
    "lift_to_quaternion", "rotation_of", "sphere",
    "gradients_parallel", "curve_tangent_in_surface", "surfaces_along_curve", "fibre", "poses_on_fibre",
]

#: Variables eliminated (paper, section 3): the six actuated joints, the position and q1.
ELIMINATED = tuple(S.actuated) + (S.x, S.y, S.z, S.q1)
#: Variables kept: the vector part of the quaternion.
KEPT = (S.q2, S.q3, S.q4)
#: The lex order of the elimination, greatest first.
ELIMINATION_ORDER = ELIMINATED + KEPT
#: The Groebner engines this module knows.
ENGINES = ("sympy", "flint", "singular")

#: Residual accepted by :func:`poses_on_fibre` for floating-point quaternions.
TOLERANCE = 1e-9
#: CPU limit of one Singular call made outside any step budget (seconds).
SINGULAR_TIMEOUT = 120

_ORDERS = {"lex": ("lex", "lp"), "grevlex": ("degrevlex", "dp")}


# ---------------------------------------------------------------------------
# Timed reduced bases
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class TimedBasis:
    """A reduced Groebner basis and how long it took.

    Attributes
    ----------
    exprs : tuple of sympy.Expr
        The reduced basis, each element monic for the order (SymPy's convention).
    gens : tuple of sympy.Symbol
        The generators, greatest first.
    order : str
        ``"lex"`` or ``"grevlex"``.
    seconds : float
        Wall-clock time of the engine call (for an elimination, of the whole
        basis from which the elimination ideal is read).
    engine : str
        ``"sympy"``, ``"flint"`` or ``"singular"``.
    label : str
        What was computed, for display.
    """

    exprs: tuple
    gens: tuple
    order: str
    seconds: float
    engine: str
    label: str = ""
    full_size: int | None = field(default=None, compare=False)

    @property
    def is_one(self) -> bool:
        """True when the ideal is the whole ring (no common zero, even complex)."""
        return len(self.exprs) == 1 and sp.expand(self.exprs[0] - 1) == 0

    def basis(self) -> sp.GroebnerBasis:
        """The basis as a SymPy ``GroebnerBasis`` (cheap: it is already reduced)."""
        return sp.groebner(list(self.exprs), *self.gens, order=self.order)

    def key(self) -> frozenset:
        """The basis as a set of expanded expressions, for comparisons."""
        return frozenset(sp.expand(e) for e in self.exprs)

    def _repr_markdown_(self):
        what = f"{self.label}: " if self.label else ""
        order = " > ".join(map(str, self.gens))
        extra = f" (read off a basis of {self.full_size} polynomials)" if self.full_size else ""
        return (f"{what}{len(self.exprs)} polynomials, order {self.order} with {order}; "
                f"computed by **{self.engine}** in **{self.seconds:.3f} s**{extra}.")

    def __repr__(self):
        return self._repr_markdown_()


def _check_polys(polys, gens):
    if isinstance(polys, (sp.Basic, str)) or not hasattr(polys, "__iter__"):
        raise TypeError(f"polys must be a list of SymPy expressions, got {type(polys).__name__}")
    polys = [sp.sympify(p) for p in polys]
    if not polys:
        raise ValueError("polys must hold at least one polynomial")
    gens = tuple(gens)
    if not gens or not all(isinstance(g, sp.Symbol) for g in gens):
        raise TypeError("gens must be a non-empty sequence of SymPy symbols")
    if len(set(gens)) != len(gens):
        raise ValueError(f"gens must be distinct, got {gens}")
    for p in polys:
        extra = {v for v in p.free_symbols - set(gens) if not (str(v).startswith("gamma") and str(v)[5:].isdigit())}
        if extra:
            raise ValueError(f"{p} involves {sorted(map(str, extra))}, which are not among the generators")
        if not p.is_polynomial(*gens):
            raise ValueError(f"{p} is not a polynomial in {gens}")
    return polys, gens


def available_engines() -> tuple:
    """The engines usable here: SymPy always, flint if importable, Singular if on PATH.

    Examples
    --------
    >>> "sympy" in available_engines()
    True
    """
    out = ["sympy"]
    try:
        import flint  # noqa: F401
        out.append("flint")
    except ImportError:  # pragma: no cover - depends on the environment
        pass
    if shutil.which("Singular"):
        out.append("singular")
    return tuple(out)


def _monic(exprs, gens, order):
    out = []
    for e in exprs:
        p = sp.Poly(e, *gens)
        if p.is_zero:
            continue
        out.append(sp.expand(p.as_expr() / p.LC(order=order)))
    return tuple(out)


def _sympy_basis(polys, gens, order):
    G = sp.groebner(polys, *gens, order=order)
    return tuple(G.exprs)


def _flint_basis(polys, gens, order):
    import flint
    ctx = flint.fmpz_mpoly_ctx.get(tuple(str(g) for g in gens), _ORDERS[order][0])
    vec = []
    for p in polys:
        terms = sp.Poly(p, *gens).terms()
        vec.append(ctx.from_dict({m: int(c) for m, c in terms}))
    G = flint.fmpz_mpoly_vec(vec, ctx).buchberger_naive().autoreduction(groebner=True)
    out = []
    for g in G:
        out.append(sum((sp.Integer(int(c)) * sp.Mul(*[v**k for v, k in zip(gens, m)])
                        for m, c in g.to_dict().items()), sp.Integer(0)))
    return tuple(out)


def _singular_basis(polys, gens, order):
    names = ",".join(map(str, gens))
    # integer coefficients: Singular reads "g^2/3" as g^(2/3)
    body = ",\n".join(str(sp.expand(sp.fraction(sp.together(sp.expand(p)))[0])).replace("**", "^") for p in polys)
    script = (f"ring r = 0, ({names}), {_ORDERS[order][1]};\noption(redSB);\n"
              f"ideal I = {body};\nideal G = std(I);\n"
              "int i; for (i = 1; i <= size(G); i++) { print(G[i]); }\nquit;\n")
    stdout = _singular_stdout(script)
    table = {str(g): g for g in gens}
    out = []
    for line in stdout.splitlines():
        line = line.strip()
        if line:
            out.append(sp.expand(sp.parse_expr(line.replace("^", "**"), local_dict=table)))
    return tuple(out)


def _singular_eliminate(polys, eliminated, kept, label, over_field: bool = True):
    """Singular's ``eliminate`` (degree order), then the reduced lex basis in the kept variables
    (``over_field``: see :func:`_singular_elimination_script`)."""
    polys, gens = _check_polys(polys, tuple(eliminated) + tuple(kept))
    if "singular" not in available_engines():
        raise RuntimeError("engine 'singular' is not available here")
    lifted, extras, relations = algebraic_tower(polys)
    kept_all = tuple(kept) + tuple(e for e in extras if e not in kept)
    script = _singular_elimination_script(lifted, extras, relations, tuple(eliminated), tuple(kept), over_field)
    start = time.perf_counter()
    exprs = _run_singular(script, kept_all)
    seconds = time.perf_counter() - start
    exprs = _sort(_monic(exprs, kept_all, "lex"), kept_all, "lex")
    exprs = tuple(e for e in exprs if e.free_symbols & set(kept))
    used = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    gens = tuple(g for g in kept_all if g in kept or g in used)
    return TimedBasis(exprs, gens, "lex", seconds, "singular", label)


def _singular_integral(p) -> str:
    """``p`` with its denominators cleared, in Singular's syntax (Singular reads "g^2/3" as g^(2/3))."""
    return str(sp.expand(sp.fraction(sp.together(sp.expand(p)))[0])).replace("**", "^")


def _singular_elimination_script(lifted, extras, relations, eliminated, kept, over_field: bool = True) -> str:
    """The Singular script of :func:`_singular_eliminate`: ``eliminate`` in a degree order, then the
    reduced lex basis (leading coefficients 1) in the kept variables, printed one element a line.

    With one algebraic constant (a design's generator gamma_N and its minimal polynomial, the usual
    case) Singular computes over the number field itself, the constant a parameter with ``minpoly``:
    the reduced basis of the same ideal, its coefficients reduced modulo the minimal polynomial, as
    with the constant a variable smallest in lex order (tested), and 15 times faster at legs 0, 100,
    -130 degrees (field of degree 6).  With several
    constants, or without ``over_field``, each is a variable with its relation.
    """
    product = "*".join(map(str, eliminated))
    single = over_field and (len(extras) == 1 and len(relations) == 1 and extras[0] not in kept
              and relations[0].free_symbols == {extras[0]})
    if single:
        (a,), minpoly = extras, _singular_integral(relations[0])
        ground, ext = f"(0,{a})", f"minpoly = {minpoly};\n"
        body, small = ",\n".join(map(_singular_integral, lifted)), kept
    else:
        ground, ext = "0", ""
        body = ",\n".join(map(_singular_integral, list(lifted) + list(relations)))
        small = tuple(kept) + tuple(e for e in extras if e not in kept)
    names = ",".join(map(str, tuple(eliminated) + tuple(small)))
    # the rings' names are not names of variables (K_12's constant is the variable s)
    return (f"ring ppps_dp = {ground}, ({names}), dp;\n{ext}option(redSB);\nideal I = {body};\n"
            f"ideal E = eliminate(I, {product});\n"
            f"ring ppps_lp = {ground}, ({','.join(map(str, small))}), lp;\n{ext}option(redSB);\n"
            "ideal E = imap(ppps_dp, E);\n"
            "ideal G = simplify(std(E), 1);\nint i; for (i = 1; i <= size(G); i++) { print(G[i]); }\nquit;\n")


def _singular_stdout(script: str) -> str:
    """Run a Singular script; its printed output, or a RuntimeError with Singular's message."""
    exe = shutil.which("Singular")
    if not exe:
        raise RuntimeError("Singular is not installed (no 'Singular' on PATH)")
    with tempfile.NamedTemporaryFile("w", suffix=".sing", delete=False) as fh:
        fh.write(script)
    left = remaining_cpu_seconds()
    limit = SINGULAR_TIMEOUT if left is None else max(1, math.ceil(left))

    def cpu_limit():  # in the child: the step's remaining CPU budget is Singular's own limit
        resource.setrlimit(resource.RLIMIT_CPU, (limit, limit + 1))

    run = subprocess.run([exe, "-q", "--no-tty", fh.name], capture_output=True, text=True, preexec_fn=cpu_limit)
    charge_engine(stopped=run.returncode < 0)  # its CPU time counts against the running budget (stops the step when used up)
    if run.returncode < 0 and left is None:
        raise RuntimeError(f"Singular stopped by signal {-run.returncode} after {limit} s of CPU time")
    if run.returncode != 0 or "?" in run.stdout:
        raise RuntimeError(f"Singular failed: {run.stderr.strip() or run.stdout.strip()[:300]}")
    return run.stdout


def _run_singular(script, gens):
    stdout = _singular_stdout(script)
    table = {str(g): g for g in gens}
    return tuple(sp.expand(sp.parse_expr(line.strip().replace("^", "**"), local_dict=table))
                 for line in stdout.splitlines() if line.strip())


_ENGINE_FUNCTIONS = {"sympy": _sympy_basis, "flint": _flint_basis, "singular": _singular_basis}


def groebner_timed(polys, gens, order: str = "lex", engine: str = "sympy", label: str = "") -> TimedBasis:
    """The reduced Groebner basis of ``polys`` for ``order``, timed.

    Parameters
    ----------
    polys : list of sympy.Expr
        Generators of the ideal.
    gens : sequence of sympy.Symbol
        The variables, greatest first.
    order : {"lex", "grevlex"}
    engine : {"sympy", "flint", "singular"}
        ``"flint"`` and ``"singular"`` take rational coefficients: algebraic
        constants (sqrt(3) as :data:`SQRT3`, a design's generator gamma_N, other
        square roots) are appended as the smallest generators together with their
        relations (:func:`ppps.numberfield.algebraic_tower`); SymPy does the same
        when gamma_N appears.  Bases are made monic like SymPy's.
    label : str
        A description used when the result is displayed.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> groebner_timed([a**2 - b, a*b - a], [a, b]).exprs
    (a**2 - b, a*b - a, b**2 - b)
    >>> groebner_timed([a**2 - b, a*b - a], [a, b], engine="flint").exprs
    (a**2 - b, a*b - a, b**2 - b)
    """
    polys, gens = _check_polys(polys, gens)
    if order not in _ORDERS:
        raise ValueError(f"order must be one of {sorted(_ORDERS)}, got {order!r}")
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {ENGINES}, got {engine!r}")
    if engine != "sympy" and engine not in available_engines():
        raise RuntimeError(f"engine {engine!r} is not available here")
    lifted, extras, relations = algebraic_tower(polys)
    if extras:
        if set(extras) & set(gens):
            raise ValueError(f"{sorted(map(str, set(extras) & set(gens)))} are reserved for algebraic constants")
        gens = gens + tuple(e for e in extras if e not in gens)
        polys = lifted + relations
    if engine != "sympy":
        for p in polys:
            bad = [c for c in sp.Poly(p, *gens).coeffs() if not c.is_Rational]
            if bad:
                raise ValueError(f"the {engine} engine needs rational coefficients (after writing square roots "
                                 f"and the field generator as variables); {p} has the coefficient {bad[0]}")
    start = time.perf_counter()
    exprs = _ENGINE_FUNCTIONS[engine](polys, gens, order)
    seconds = time.perf_counter() - start
    exprs = _sort(_monic(exprs, gens, order), gens, order)
    return TimedBasis(exprs, gens, order, seconds, engine, label)


def _sort(exprs, gens, order):
    """Sort a basis by decreasing leading monomial (SymPy's output order)."""
    key = sp.polys.orderings.monomial_key(order)
    return tuple(sorted(exprs, key=lambda e: key(sp.Poly(e, *gens).monoms(order=order)[0]), reverse=True))


def timed(function, *args, **kwargs):
    """Call ``function(*args, **kwargs)``; return ``(result, seconds)`` (wall clock).

    For Groebner-based steps that do not return a :class:`TimedBasis`
    (such as :func:`components`).

    Examples
    --------
    >>> result, seconds = timed(sum, [1, 2, 3])
    >>> result, seconds >= 0
    (6, True)
    """
    start = time.perf_counter()
    result = function(*args, **kwargs)
    return result, time.perf_counter() - start


def eliminate(polys, eliminated, kept, engine: str = "sympy", label: str = "") -> TimedBasis:
    """The reduced lex basis of the elimination ideal ``<polys>`` intersected with Q[kept].

    The lex basis is computed with every variable of ``eliminated`` greater than
    every variable of ``kept``; its elements free of ``eliminated`` are the
    reduced lex basis of the elimination ideal (elimination theorem).  The time
    shown is that of the whole computation.

    Examples
    --------
    >>> t, u, v = sp.symbols("t u v")
    >>> eliminate([u - t**2, v - t**3], [t], [u, v]).exprs
    (u**3 - v**2,)
    """
    eliminated, kept = tuple(eliminated), tuple(kept)
    if set(eliminated) & set(kept):
        raise ValueError("a variable cannot be both eliminated and kept")
    if engine == "singular":
        return _singular_eliminate(polys, eliminated, kept, label)
    full = groebner_timed(polys, eliminated + kept, "lex", engine)
    drop = set(eliminated)
    # keep the elements free of the eliminated variables, less the relations of algebraic constants
    exprs = tuple(e for e in full.exprs if not (e.free_symbols & drop) and e.free_symbols & set(kept))
    used = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    gens = tuple(g for g in full.gens if g not in drop and (g in kept or g in used))
    return TimedBasis(exprs, gens, "lex", full.seconds, engine, label, full_size=len(full.exprs))


# ---------------------------------------------------------------------------
# Membership, ideal comparison, basis properties
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Certificate:
    """f = sum(cofactors[i] * generators[i]) + remainder, checked by expansion.

    ``holds`` is True when the remainder is zero and the identity expands to
    zero: then f lies in the ideal of the generators, with the cofactors as proof.
    """

    f: sp.Expr
    generators: tuple
    cofactors: tuple
    remainder: sp.Expr

    @property
    def holds(self) -> bool:
        identity = self.f - sum(c * g for c, g in zip(self.cofactors, self.generators)) - self.remainder
        return self.remainder == 0 and sp.expand(identity) == 0

    def latex(self, names=None) -> str:
        """The identity in LaTeX; ``names`` optionally labels the generators."""
        terms = []
        for i, (c, g) in enumerate(zip(self.cofactors, self.generators)):
            if c == 0:
                continue
            gl = names[i] if names else f"\\left({sp.latex(sp.factor(g))}\\right)"
            c = sp.sympify(c)
            if c == 1:
                terms.append(gl)
            elif c == -1:
                terms.append(f"-{gl}")
            elif c.is_Add:
                terms.append(f"\\left({sp.latex(c)}\\right) {gl}")
            else:  # one term: no brackets
                terms.append(f"{sp.latex(c)}\\, {gl}")
        rhs = " + ".join(terms).replace("+ -", "- ") or "0"
        if self.remainder != 0:
            rhs += f" + {sp.latex(self.remainder)}"
        return f"{sp.latex(sp.factor(self.f))} = {rhs}"


def membership_certificate(f, generators, gens, order: str = "lex") -> Certificate:
    """Divide ``f`` by ``generators`` (as given) and return the certificate.

    A zero remainder proves membership with explicit cofactors.  When the
    generators are a Groebner basis for ``order`` a nonzero remainder also
    proves non-membership; otherwise it proves nothing (use
    :func:`compare_ideals`, which divides by a Groebner basis).

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> c = membership_certificate(a**2*b - b**2, [a**2 - b], [a, b])
    >>> c.cofactors, c.remainder, c.holds
    ((b,), 0, True)
    """
    generators = [sp.sympify(g) for g in generators]
    (f,), gens = _check_polys([f], gens)
    _check_polys(generators, gens)
    q, r = sp.reduced(sp.expand(f), generators, *gens, order=order)
    return Certificate(sp.expand(f), tuple(generators), tuple(sp.expand(c) for c in q), sp.expand(r))


def lift_certificate(f, generators, gens, max_degree: int = 6):
    """Cofactors c_i with f = sum(c_i * generators[i]), found by linear algebra.

    Division by generators that are not a Groebner basis may leave a remainder
    even when f is in their ideal.  This searches cofactors of total degree
    d = 0, 1, ..., ``max_degree`` by solving the linear system on their
    coefficients (exact rational arithmetic), and returns the first
    certificate found, or ``None``.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> membership_certificate(b, [a*b - b, a], [a, b]).holds
    False
    >>> c = lift_certificate(b, [a*b - b, a], [a, b])
    >>> c.cofactors, c.holds
    ((-1, b), True)
    """
    from sympy.polys.matrices import DomainMatrix
    generators = [sp.expand(sp.sympify(g)) for g in generators]
    (f,), gens = _check_polys([f], gens)
    _check_polys(generators, gens)
    f = sp.expand(f)
    gpolys = [sp.Poly(g, *gens) for g in generators]
    fpoly = sp.Poly(f, *gens)
    domain = sp.polys.domains.QQ
    for g in gpolys + [fpoly]:
        domain = domain.unify(g.get_domain())
    for d in range(max_degree + 1):
        shifts = [m for k in range(d + 1) for m in _exponents(len(gens), k)]
        columns = [(i, s) for i in range(len(gpolys)) for s in shifts]
        rows = {}
        entries = []
        for j, (i, s) in enumerate(columns):
            for m, c in gpolys[i].terms():
                key = tuple(a + b for a, b in zip(m, s))
                entries.append((rows.setdefault(key, len(rows)), j, c))
        rhs = [(rows.setdefault(m, len(rows)), c) for m, c in fpoly.terms()]
        n_rows, n_cols = len(rows), len(columns)
        table = [[domain.zero] * (n_cols + 1) for _ in range(n_rows)]
        for r, j, c in entries:
            table[r][j] += domain.convert(c)
        for r, c in rhs:
            table[r][n_cols] = domain.convert(c)
        rref, pivots = DomainMatrix(table, (n_rows, n_cols + 1), domain).rref()
        if n_cols in pivots:
            continue  # inconsistent at this degree
        values = [domain.zero] * n_cols
        dense = rref.to_Matrix()
        for r, p in enumerate(pivots):
            values[p] = dense[r, n_cols]
        cofactors = [sp.Integer(0)] * len(gpolys)
        for (i, s), v in zip(columns, values):
            if v != 0:
                cofactors[i] += domain.to_sympy(v) * sp.Mul(*[x**k for x, k in zip(gens, s)])
        cert = Certificate(f, tuple(generators), tuple(sp.expand(c) for c in cofactors), sp.Integer(0))
        if cert.holds:
            return cert
    return None


def _exponents(n, k):
    """All exponent tuples of length n and total degree k."""
    if n == 0:
        return [()] if k == 0 else []
    if n == 1:
        return [(k,)]
    return [(a,) + rest for a in range(k, -1, -1) for rest in _exponents(n - 1, k - a)]


@dataclass(frozen=True)
class IdealComparison:
    """Two generating sets compared: reduced bases and membership both ways."""

    first: TimedBasis
    second: TimedBasis
    first_in_second: tuple   # Certificates of each generator of the first set
    second_in_first: tuple

    @property
    def same_reduced_basis(self) -> bool:
        return self.first.key() == self.second.key()

    @property
    def same_ideal(self) -> bool:
        return all(c.holds for c in self.first_in_second + self.second_in_first)


def compare_ideals(first, second, gens, order: str = "lex", engine: str = "sympy") -> IdealComparison:
    """Decide whether two sets of polynomials generate the same ideal.

    Both reduced bases are computed (timed); each generator of one set is
    divided by the reduced basis of the other, which decides membership and,
    when it holds, gives the cofactors.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> cmp = compare_ideals([a*b, a**2 - b], [a**2 - b, a*b, b**2], [a, b])
    >>> cmp.same_ideal, cmp.same_reduced_basis
    (True, True)
    """
    first, gens = _check_polys(first, gens)
    second, _ = _check_polys(second, gens)
    A = groebner_timed(first, gens, order, engine, "first set")
    B = groebner_timed(second, gens, order, engine, "second set")
    in_b = tuple(membership_certificate(f, B.exprs, gens, order) for f in first)
    in_a = tuple(membership_certificate(g, A.exprs, gens, order) for g in second)
    return IdealComparison(A, B, in_b, in_a)


def _leading(e, gens, order):
    return sp.Poly(e, *gens).monoms(order=order)[0]


def _divides(m, n):
    return all(a <= b for a, b in zip(m, n))


def basis_properties(polys, gens, order: str = "lex", redundancy: bool = True) -> dict:
    """Whether ``polys`` is a Groebner basis, a minimal one, a reduced one; which elements are redundant.

    Returns
    -------
    dict
        ``is_groebner`` (the leading terms of ``polys`` generate the leading-term
        ideal of the ideal they generate), ``is_minimal`` (no leading monomial
        divides another), ``is_reduced`` (minimal, monic, and no term of an
        element divisible by another's leading monomial), ``leading_monomials``
        (as expressions) and ``redundant``: ``{index: Certificate}`` for every
        element that lies in the ideal of the others, the certificate dividing
        it by the others as given (or, if that leaves a remainder, by their
        reduced basis).  ``redundancy=False`` skips that search (faster).

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> p = basis_properties([a - b, b**2, a*b], [a, b])
    >>> p["is_groebner"], p["is_reduced"], sorted(p["redundant"])
    (True, False, [1, 2])
    """
    polys, gens = _check_polys(polys, gens)
    polys = [sp.expand(p) for p in polys]
    reduced = sp.groebner(polys, *gens, order=order)
    lms = [_leading(p, gens, order) for p in polys]
    is_groebner = all(any(_divides(m, _leading(g, gens, order)) for m in lms) for g in reduced.exprs)
    is_minimal = all(not _divides(lms[j], lms[i]) for i in range(len(polys)) for j in range(len(polys)) if i != j)
    monic = all(sp.Poly(p, *gens).LC(order=order) == 1 for p in polys)
    tail_ok = all(not _divides(lms[j], m) for i, p in enumerate(polys) for m in sp.Poly(p, *gens).monoms()
                  for j in range(len(polys)) if j != i)
    redundant = {}
    for i, p in enumerate(polys if redundancy else []):
        others = polys[:i] + polys[i + 1:]
        if not others:
            continue
        c = membership_certificate(p, others, gens, order)
        if not c.holds and vanishes_on(p, sp.groebner(others, *gens, order=order).exprs, gens, order):
            c = lift_certificate(p, others, gens)
        if c is not None and c.holds:
            redundant[i] = c
    mono = lambda m: sp.Mul(*[g**k for g, k in zip(gens, m)])  # noqa: E731
    return {"is_groebner": is_groebner, "is_minimal": is_minimal,
            "is_reduced": is_groebner and is_minimal and monic and tail_ok,
            "leading_monomials": [mono(m) for m in lms], "redundant": redundant}


# ---------------------------------------------------------------------------
# Components of a zero set
# ---------------------------------------------------------------------------
def generating_subsets(polys, target: TimedBasis, gens, order: str = "lex") -> tuple:
    """Which subsets of ``polys`` generate the ideal of ``target`` (paper, Eq. (23): which printed
    polynomials are needed), and which of those are reduced bases.

    Every subset is tried: its reduced basis (:func:`groebner_timed`) is compared with the target's
    (:meth:`TimedBasis.key`).

    Returns
    -------
    (same, reduced, minimal) : tuple of lists of index tuples
        The generating subsets, those that are reduced bases themselves, and the smallest ones
        (no generating proper subset).

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> generating_subsets([a, b, a + b], groebner_timed([a, b], [a, b]), [a, b])
    ([(0, 1), (0, 2), (1, 2), (0, 1, 2)], [(0, 1)], [(0, 1), (0, 2), (1, 2)])
    """
    same, reduced = [], []
    for k in range(1, len(polys) + 1):
        for subset in itertools.combinations(range(len(polys)), k):
            chosen = [polys[j] for j in subset]
            if groebner_timed(chosen, gens, order).key() == target.key():
                same.append(subset)
                if basis_properties(chosen, gens, order, redundancy=False)["is_reduced"]:
                    reduced.append(subset)
    minimal = [s for s in same if not any(set(t) < set(s) for t in same)]
    return same, reduced, minimal


def dimension(basis, gens, order: str = "lex") -> int:
    """Krull dimension of the ideal of a Groebner basis (-1 for the unit ideal).

    It is the largest number of generators no leading monomial is made of only.

    Examples
    --------
    >>> a, b, c = sp.symbols("a b c")
    >>> dimension([c, a**2 + b**2 - 1], [a, b, c])
    1
    """
    exprs = list(basis)
    gens = tuple(gens)
    if len(exprs) == 1 and sp.expand(exprs[0] - 1) == 0:
        return -1
    lms = [_leading(e, gens, order) for e in exprs]
    for size in range(len(gens), -1, -1):
        for subset in itertools.combinations(range(len(gens)), size):
            if all(any(m[k] > 0 for k in range(len(gens)) if k not in subset) for m in lms):
                return size
    return 0  # pragma: no cover


@dataclass(frozen=True)
class Component:
    """One irreducible piece of a zero set.

    Attributes
    ----------
    exprs : tuple
        Reduced lex basis of the piece's ideal.
    gens : tuple
    dimension : int
        1 for a curve, 0 for points.
    points : tuple
        For a zero-dimensional piece, its points as tuples (in ``gens`` order).
    """

    exprs: tuple
    gens: tuple
    dimension: int
    points: tuple = ()

    @property
    def kind(self) -> str:
        return {0: "point" if len(self.points) == 1 else "points", 1: "curve", 2: "surface"}.get(
            self.dimension, f"{self.dimension}-dimensional")

    def latex(self) -> str:
        return r",\ ".join(f"{sp.latex(sp.factor(e))} = 0" for e in self.exprs)


def vanishes_on(f, component_exprs, gens, order: str = "lex") -> bool:
    """True when ``f`` reduces to zero modulo the basis ``component_exprs``.

    For the prime ideal of an irreducible component, this is exactly "f
    vanishes on the whole component".

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> vanishes_on(a**3 - a*b**2, [a**2 - b**2], [a, b])
    True
    """
    _, r = sp.reduced(sp.expand(f), list(component_exprs), *gens, order=order)
    return sp.expand(r) == 0


def curve_meets(curve, f, gens=KEPT) -> str:
    """How the surface f = 0 meets an irreducible curve (its prime ideal's basis ``curve``), exactly:
    ``"on"`` (f vanishes on the curve), ``"disjoint"`` (the curve and f generate the unit ideal) or
    ``"meets"``.

    Examples
    --------
    >>> circle = [S.q4, S.q2**2 + S.q3**2 - 1]
    >>> ellipsoid, cylinder = S.q2**2 + S.q3**2 + 2*S.q4**2 - 1, S.q2**2 + S.q3**2 - 4
    >>> curve_meets(circle, ellipsoid), curve_meets(circle, cylinder), curve_meets(circle, S.q2)
    ('on', 'disjoint', 'meets')
    """
    if vanishes_on(f, curve, gens):
        return "on"
    return "disjoint" if groebner_timed(list(curve) + [f], gens).is_one else "meets"


def split_by_factors(exprs, gens, order: str = "lex") -> list:
    """Factorizing Groebner step: split on the first reducible element, recursively.

    Returns the reduced bases (tuples of expressions) of the pieces; the unit ideal gives none.
    """
    G = sp.groebner(list(exprs), *gens, order=order)
    if G.exprs == [1] or list(G.exprs) == [sp.Integer(1)]:
        return []
    for g in G.exprs:
        factors = [f for f, _ in sp.factor_list(g, *gens)[1]]
        if len(factors) > 1 or sp.factor_list(g, *gens)[1][0][1] > 1:
            out = []
            for f in factors:
                out.extend(split_by_factors(list(G.exprs) + [f], gens, order))
            return out
    return [tuple(G.exprs)]


def components(basis, gens, order: str = "lex") -> list:
    """Split the zero set of ``basis`` into irreducible pieces (factorizing Groebner bases).

    Each element of a basis that factors gives branches (one per distinct
    factor); the branches' bases are recomputed and split again.  Pieces
    contained in a larger piece are dropped.  Zero-dimensional pieces get
    their points solved exactly.  Pieces are listed by decreasing dimension.

    Notes
    -----
    Irreducibility is over the rationals (what SymPy's factorization gives):
    a piece such as ``q2**2 + q3**2 + 1`` with no real point would still be
    listed; its ``points`` or the notebook's real check tell.

    Examples
    --------
    >>> a, b = sp.symbols("a b")
    >>> [c.exprs for c in components([a*b, a*(a - 1)], [a, b])]
    [(a,), (a - 1, b)]
    """
    gens = tuple(gens)
    pieces = list(dict.fromkeys(split_by_factors(basis, gens, order)))
    keep = []
    for i, p in enumerate(pieces):
        inside = any(j != i and all(vanishes_on(e, p, gens, order) for e in q) and set(q) != set(p)
                     for j, q in enumerate(pieces))
        if not inside:
            keep.append(p)
    out = []
    for p in keep:
        dim = dimension(p, gens, order)
        pts = ()
        if dim == 0:
            sols = sp.solve(list(p), list(gens), dict=True)
            pts = tuple(tuple(s.get(g, g) for g in gens) for s in sols)
        out.append(Component(p, gens, dim, pts))
    out.sort(key=lambda c: (-c.dimension, [str(e) for e in c.exprs]))
    return out


def opposite_quaternion_pairs(pieces, gens=None) -> list:
    """Pair the pieces of a zero set in pose coordinates that are one set of poses: ``q`` and ``-q`` are one
    rotation, so a piece and its image under ``q -> -q`` (the position kept) describe the same poses.

    Parameters
    ----------
    pieces : list of Component
        Irreducible pieces (:func:`components`) whose generators hold the quaternion ``q1, ..., q4``.

    Returns
    -------
    list of tuples
        In the pieces' order, ``(piece, mate)`` for a piece whose image is another piece of the list (the mate is
        not listed again), and ``(piece, None)`` for a piece that is its own image or has none.

    Examples
    --------
    >>> x = S.x
    >>> up, down = (components([x - 1, S.q1, S.q2, S.q3, S.q4 - s], [x, *S.quaternion]) for s in (1, -1))
    >>> [(a.exprs, b.exprs if b else None) for a, b in opposite_quaternion_pairs(up + down)]
    [((x - 1, q1, q2, q3, q4 - 1), (x - 1, q1, q2, q3, q4 + 1))]
    """
    flip = {q: -q for q in S.quaternion}
    listed, out = set(), []
    for i, p in enumerate(pieces):
        if i in listed:
            continue
        image = sp.groebner([sp.expand(e.xreplace(flip)) for e in p.exprs], *p.gens, order="lex")
        mate = next((j for j, r in enumerate(pieces) if j != i and j not in listed and r.gens == p.gens
                     and set(r.exprs) == set(image.exprs)), None)
        if mate is not None:
            listed.add(mate)
        out.append((p, pieces[mate] if mate is not None else None))
    return out


def components_over_field(basis, gens, parameter, minimal_polynomial, relations=()) -> list:
    """The irreducible pieces of a zero set over a number field Q(parameter), by Singular.

    ``basis`` holds polynomials in ``gens`` whose coefficients are polynomials in the
    symbol ``parameter`` (e.g. gamma_N or ``s`` = sqrt(3)), an algebraic number with the
    given ``minimal_polynomial``.  Singular's ``minAssGTZ`` (primdec.lib) computes the
    minimal associated primes over the field itself (``ring (0, parameter)`` with
    ``minpoly``), so pieces that split only over the field are separated, which a
    factorization over Q would miss.  ``relations`` are further polynomials added to the
    ideal (e.g. the defining polynomials of extra variables).  Points of zero-dimensional
    pieces are left to :func:`numeric_points` (they depend on the embedding of the field).

    Returns
    -------
    list of Component
        Reduced lex bases (coefficients in ``parameter``, reduced modulo its minimal
        polynomial), by decreasing dimension.
    """
    gens = tuple(gens)
    if "singular" not in available_engines():
        raise RuntimeError("components_over_field needs Singular (no 'Singular' on PATH)")
    a = sp.Symbol(str(parameter))
    polys = [sp.expand(sp.sympify(e).xreplace({parameter: a})) for e in list(basis) + list(relations)]
    polys = [e for e in polys if e.free_symbols & set(gens)]
    _check_polys(polys, gens + (a,))
    names = ",".join(map(str, gens))
    body = ",\n".join(str(sp.expand(sp.fraction(sp.together(e))[0])).replace("**", "^") for e in polys)
    mp = str(sp.expand(sp.sympify(minimal_polynomial).xreplace({parameter: a}))).replace("**", "^")
    script = (f'LIB "primdec.lib";\nring r = (0,{a}), ({names}), lp;\nminpoly = {mp};\noption(redSB);\n'
              f"short = 0;\nideal I = {body};\nlist L = minAssGTZ(I);\nint i; int j;\n"
              "for (i = 1; i <= size(L); i++) { ideal G = std(L[i]); print(\"COMPONENT\");"
              " for (j = 1; j <= size(G); j++) { print(G[j]); } kill G; }\nquit;\n")
    stdout = _singular_stdout(script)
    table = {str(g): g for g in gens}
    table[str(a)] = parameter
    pieces, current = [], None
    for line in stdout.splitlines():
        line = line.strip()
        if line == "COMPONENT":
            current = []
            pieces.append(current)
        elif line:
            current.append(sp.expand(sp.parse_expr(line.replace("^", "**"), local_dict=table)))
    out = []
    for exprs in pieces:
        exprs = _sort(_monic(exprs, gens, "lex"), gens, "lex")
        dim = dimension(exprs, gens, "lex")
        out.append(Component(tuple(exprs), gens, dim))
    out.sort(key=lambda c: (-c.dimension, [str(e) for e in c.exprs]))
    return out


def numeric_points(exprs, gens, values=None, tol: float = 1e-7) -> list:
    """The points of a zero-dimensional lex basis, numerically (complex tuples in ``gens`` order).

    ``values`` substitutes numbers for other symbols first (e.g. the design's generator).
    The basis is solved from its last variable up (lex bases of zero-dimensional ideals are
    triangular); a candidate is kept when every element vanishes to ``tol``.
    """
    import numpy as np
    gens = tuple(gens)
    values = dict(values or {})
    polys = [sp.expand(sp.sympify(e).subs(values)) for e in exprs]
    sols = [{}]
    for k in range(len(gens) - 1, -1, -1):
        var = gens[k]
        later = set(gens[k + 1:])
        mine = [p for p in polys if var in p.free_symbols and p.free_symbols <= later | {var}]
        new = []
        for s in sols:
            cands = None
            for p in mine:
                ps = sp.Poly(sp.expand(p.subs(s)), var)
                coeffs = [complex(c) for c in ps.all_coeffs()]
                while coeffs and abs(coeffs[0]) < tol:
                    coeffs.pop(0)
                if len(coeffs) <= 1:
                    continue
                roots = np.roots(coeffs)
                if cands is None or len(roots) < len(cands):
                    cands = list(roots)
            if cands is None:
                raise ValueError(f"the basis does not fix {var}: not zero-dimensional")
            for r in cands:
                t = dict(s)
                t[var] = complex(r)
                ok = all(abs(complex(sp.N(p.subs(t)))) < tol * 100 for p in mine)
                if ok and not any(all(abs(t[v] - u[v]) < 1e-6 for v in t) for u in new):
                    new.append(t)
        sols = new
    return [tuple(s[g] for g in gens) for s in sols]


def in_ideal_singular(fs, polys, gens) -> tuple:
    """Whether each of ``fs`` lies in the ideal of ``polys`` (Singular: normal form modulo a
    degree-order standard basis is zero).  Algebraic constants are lifted as extra variables
    (:func:`ppps.numberfield.algebraic_tower`).  Returns ``(list of bool, seconds)``.
    """
    gens = tuple(gens)
    if "singular" not in available_engines():
        raise RuntimeError("in_ideal_singular needs Singular (no 'Singular' on PATH)")
    lifted, extras, relations = algebraic_tower([sp.sympify(p) for p in polys] + [sp.sympify(f) for f in fs])
    polys_l, fs_l = lifted[:len(polys)] + relations, lifted[len(polys):]
    allg = gens + tuple(e for e in extras if e not in gens)
    polys_l, _ = _check_polys(polys_l, allg)
    fmt = lambda e: str(sp.expand(sp.fraction(sp.together(sp.expand(e)))[0])).replace("**", "^")  # noqa: E731
    script = (f"ring r = 0, ({','.join(map(str, allg))}), dp;\noption(redSB);\n"
              f"ideal I = {', '.join(fmt(e) for e in polys_l)};\nideal G = std(I);\n"
              + "".join(f"print(reduce({fmt(f)}, G) == 0);\n" for f in fs_l) + "quit;\n")
    start = time.perf_counter()
    stdout = _singular_stdout(script)
    flags = [line.strip() == "1" for line in stdout.splitlines() if line.strip()]
    return flags, time.perf_counter() - start


def lift_to_quaternion(component: Component) -> list:
    """The unit quaternions above a component in (q2, q3, q4): q1 recovered from ``|q| = 1``.

    Returns the irreducible pieces (see :func:`components`) of the component's
    ideal plus the unit-norm relation, in the generators (q1, q2, q3, q4).

    Examples
    --------
    >>> c = Component((S.q2, S.q3, S.q4), KEPT, 0, ((0, 0, 0),))
    >>> [p.points for p in lift_to_quaternion(c)]
    [((-1, 0, 0, 0),), ((1, 0, 0, 0),)]
    """
    if not isinstance(component, Component):
        raise TypeError(f"component must be a Component, got {type(component).__name__}")
    return components(list(component.exprs) + [unit_norm()], S.quaternion)


def rotation_of(component: Component) -> dict:
    """Rotation angle and axis of the unit quaternions of a piece in (q1, q2, q3, q4).

    With q = (cos(t/2), sin(t/2) u) the rotation has angle t about the unit
    axis u.  The angle is read from q1 when q1 is constant on the piece
    (q1 >= 0 is taken, the paper's convention); the axis is the direction of
    (q2, q3, q4).

    Returns
    -------
    dict
        ``angle`` (SymPy number or ``None`` when q1 varies), ``q1``, and
        ``axis``: a LaTeX description of the set of axes.

    Examples
    --------
    >>> c = Component((S.q1 - 1, S.q2, S.q3, S.q4), S.quaternion, 0, ((1, 0, 0, 0),))
    >>> rotation_of(c)["angle"]
    0
    """
    if not isinstance(component, Component) or tuple(component.gens) != tuple(S.quaternion):
        raise ValueError("rotation_of needs a Component in the generators (q1, q2, q3, q4)")
    q1_value = None
    for e in component.exprs:
        if e.free_symbols == {S.q1} and sp.degree(e, S.q1) == 1:
            q1_value = sp.solve(e, S.q1)[0]
    if q1_value is None and component.points:
        values = {abs(p[0]) for p in component.points}
        if len(values) == 1:
            q1_value = values.pop()
    angle = None if q1_value is None else sp.simplify(2 * sp.acos(abs(q1_value)))
    vector = [e for e in component.exprs if not e.has(S.q1)]
    if component.points:
        axes = sorted({tuple(sp.sign(p[0]) * c if p[0] != 0 else c for c in p[1:]) for p in component.points}, key=str)
        axis = ", ".join(sp.latex(sp.Matrix(a).T) for a in axes) if angle != 0 else r"\text{none (identity)}"
    else:
        axis = r"(q_2, q_3, q_4) \text{ with } " + r",\ ".join(f"{sp.latex(sp.factor(e))} = 0" for e in vector)
    return {"q1": q1_value, "angle": angle, "axis": axis}


def sphere() -> sp.Expr:
    """The unit sphere q2^2 + q3^2 + q4^2 - 1 of the (q2, q3, q4) space (q1 = 0 there; the boundary of Figures 3 and 4).

    Unit quaternions with q1 >= 0 fill the closed unit ball of (q2, q3, q4); its
    boundary sphere holds the half-turns (q1 = 0).
    """
    return S.q2**2 + S.q3**2 + S.q4**2 - 1


def gradients_parallel(f, g, on, gens=KEPT) -> bool:
    """True when grad f x grad g reduces to zero modulo the basis ``on``.

    On a set where both f and g vanish, parallel gradients mean the two
    surfaces have the same tangent plane there (they touch).

    Examples
    --------
    >>> gradients_parallel(sphere(), S.q2**2 + S.q3**2 + 2*S.q4**2 - 1, [S.q4, S.q2**2 + S.q3**2 - 1])
    True
    """
    gens = tuple(gens)
    if len(gens) != 3:
        raise ValueError("gradients_parallel works in three variables")
    a = sp.Matrix([sp.diff(f, v) for v in gens])
    b = sp.Matrix([sp.diff(g, v) for v in gens])
    return all(vanishes_on(c, on, gens) for c in a.cross(b))


def curve_tangent_in_surface(curve, surface, gens=KEPT) -> bool:
    """True when the tangent of the curve (two equations) is orthogonal to grad(surface) along it.

    The curve's tangent is grad c1 x grad c2; its dot product with the
    surface's gradient is reduced modulo the curve's basis.

    Examples
    --------
    >>> curve_tangent_in_surface([S.q4, S.q2**2 + S.q3**2 - 1], S.q2**2 + S.q3**2 + 2*S.q4**2 - 1)
    True
    """
    gens = tuple(gens)
    c1, c2 = curve
    grad = lambda h: sp.Matrix([sp.diff(h, v) for v in gens])  # noqa: E731
    tangent = grad(c1).cross(grad(c2))
    return vanishes_on(tangent.dot(grad(surface)), list(curve), gens)


def surfaces_along_curve(curve, surfaces, gens=KEPT) -> dict:
    """Each surface against a curve of (q2, q3, q4) and the unit sphere (paper, "tangential", end of §3).

    Lists, one entry per surface: ``on`` (:func:`vanishes_on`), ``tangent_in``
    (:func:`curve_tangent_in_surface`), ``meets`` (the basis of the curve with the surface; the unit
    ideal when they do not meet), ``contact`` (the basis of the surface with the unit sphere),
    ``parallel`` (on the curve, with normals parallel to the sphere's, :func:`gradients_parallel`)
    and ``double`` (the contact with the sphere is q4^2 = 0 without q4 = 0: a double contact).
    """
    curve = list(curve)
    contact = [groebner_timed([f, sphere()], gens, label="surface and unit sphere") for f in surfaces]
    on = [vanishes_on(f, curve, gens) for f in surfaces]
    return {"on": on, "tangent_in": [curve_tangent_in_surface(curve, f, gens) for f in surfaces],
            "meets": [groebner_timed(curve + [f], gens) for f in surfaces], "contact": contact,
            "parallel": [o and gradients_parallel(f, sphere(), curve, gens) for f, o in zip(surfaces, on)],
            "double": [vanishes_on(S.q4**2, c.exprs, gens) and not vanishes_on(S.q4, c.exprs, gens) for c in contact]}


def fibre(design: Design, pose, order: str = "lex", engine: str = "sympy") -> TimedBasis:
    """All poses with the same actuated joints as ``pose``: the DKM fibre, as a timed Groebner basis.

    The actuated joints are evaluated exactly at ``pose`` (give exact SymPy
    numbers, e.g. rationals); the constraint equations with these values and
    the unit-norm relation are then solved for the pose (x, y, z, q1, ..., q4).
    The :func:`dimension` of the result tells whether the platform can move
    with the actuators locked: 0 for finitely many assembly modes, 1 for a
    self-motion (paper, section 3, last paragraph).

    Examples
    --------
    >>> from ppps import paper_design
    >>> home = dict(x=0, y=0, z=0, q1=0, q2=sp.Rational(3, 5), q3=sp.Rational(4, 5), q4=0)
    >>> F = fibre(paper_design(), home)
    >>> dimension(F.exprs, F.gens, F.order)
    1
    """
    if not isinstance(design, Design):
        raise TypeError(f"design must be a ppps.Design, got {type(design).__name__}")
    if not hasattr(pose, "keys"):
        raise TypeError(f"pose must be a dict with keys x, y, z, q1, q2, q3, q4; got {type(pose).__name__}")
    values = {S.by_name(str(k)): sp.nsimplify(v) for k, v in pose.items()}
    if set(values) != set(S.pose):
        raise ValueError("pose must give exactly x, y, z, q1, q2, q3, q4")
    if sp.simplify(unit_norm().subs(values)) != 0:
        raise ValueError("pose must have an exact unit quaternion")
    eqs = constraint_equations(design)
    joints = {}
    for eq in eqs:
        (rho,) = [a for a in S.actuated if eq.has(a)]
        joints[rho] = sp.nsimplify(sp.solve(eq, rho)[0].subs(values))
    polys = [sp.expand(eq.subs(joints)) for eq in eqs] + [unit_norm()]
    return groebner_timed(polys, S.pose, order, engine, "DKM fibre through the pose")


def poses_on_fibre(fibre_basis: TimedBasis, quaternions) -> list:
    """Positions completing given quaternions to poses of a fibre (numbers, for checks and drawings).

    Each quaternion is substituted into the fibre's basis (see :func:`fibre`);
    the basis elements free of the position must vanish (exactly for
    rational input, to :data:`TOLERANCE` for floats), and the others are
    solved for (x, y, z).  A quaternion that is not on the fibre raises
    ``ValueError``.

    Returns
    -------
    list of dict
        Poses ``{x, y, z, q1, q2, q3, q4}`` as floats.

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> F = fibre(paper_design(), home_pose(paper_design()))
    >>> round(poses_on_fibre(F, [(0, 1, 0, 0)])[0]["x"], 6)
    1.154701
    """
    if not isinstance(fibre_basis, TimedBasis) or not set(S.pose) <= set(fibre_basis.gens):
        raise TypeError("fibre_basis must be the TimedBasis of ppps.groebner.fibre")
    position = {S.x, S.y, S.z}
    fix_s = {SQRT3: sp.sqrt(3)} if SQRT3 in fibre_basis.gens else {}
    on_q = [e.subs(fix_s) for e in fibre_basis.exprs if not (e.free_symbols & position)]
    placing = [e.subs(fix_s) for e in fibre_basis.exprs if e.free_symbols & position]
    solved = sp.solve(placing, [S.x, S.y, S.z], dict=True)
    if len(solved) != 1 or set(solved[0]) != position:
        raise ValueError("the fibre does not give the position as a function of the quaternion")
    out = []
    for q in quaternions:
        if len(q) != 4:
            raise ValueError(f"a quaternion has four components, got {q!r}")
        exact = all(isinstance(v, (int, sp.Rational, sp.Integer)) for v in q)
        subs = dict(zip(S.quaternion, (sp.nsimplify(v) if exact else sp.Float(v, 30) for v in q)))
        if any(abs(complex(sp.expand(e.subs(subs)))) > (0 if exact else TOLERANCE) for e in on_q):
            raise ValueError(f"the quaternion {q} is not on this fibre")
        pose = {str(k): float(v.subs(subs)) for k, v in solved[0].items()}
        pose.update({str(k): float(v) for k, v in zip(S.quaternion, q)})
        out.append(pose)
    return out
