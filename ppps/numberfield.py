r"""The exact numbers of a design: one number field for every leg layout.

Every quantity of the study is a polynomial whose coefficients are built from
the platform's :math:`\sqrt 3` (paper, Eqs. (7)-(9)) and the cosines and sines
of the leg-frame angles (paper, Eqs. (4)-(6)).  When the angles are rational
numbers of degrees, all of these lie in one real cyclotomic field

.. math:: K_N = \mathbb Q(\gamma_N), \qquad \gamma_N = 2\cos(360^\circ/N),

where :math:`360/N` is the largest angle dividing 30° and every leg angle.
The generator :math:`\gamma_N` is an algebraic integer whose minimal polynomial
is monic with integer coefficients, and :math:`2\cos(k\,360^\circ/N)` is the
integer polynomial :math:`C_k(\gamma_N)` (:math:`C_0 = 2`, :math:`C_1 = \gamma`,
:math:`C_{k+1} = \gamma C_k - C_{k-1}`), so every engine (SymPy, python-flint,
Singular) computes in :math:`K_N` with :math:`\gamma_N` as one extra variable
and its minimal polynomial as one extra relation.

How results are written for a reader:

* when :math:`N` divides 24 (every angle a multiple of 15°) the field lies in
  :math:`\mathbb Q(\sqrt 2, \sqrt 3)` and results are shown with radicals;
* otherwise the field has no such radical form and results are shown as
  polynomials in the named design constant :math:`\gamma_N` (for example
  :math:`\gamma_{36} = 2\cos 10^\circ`), never as nested trigonometric values.

Examples
--------
>>> from ppps import Design, paper_design
>>> K = design_field(paper_design())
>>> K.N, K.degree, K.minimal_polynomial
(12, 2, gamma12**2 - 3)
>>> K.cos(120), K.sin(120)
(-1/2, sqrt(3)/2)
>>> K100 = design_field(Design(leg_angles_deg=(0, 100, -130)))
>>> K100.N, K100.degree, K100.radicals
(36, 6, False)
>>> K100.cos(100)
gamma36**4/2 - 5*gamma36**2/2 + 2
"""
from __future__ import annotations

import contextlib
import functools
import os
import resource
import signal
import threading

import sympy as sp

__all__ = ["DesignField", "design_field", "ComputationLimitError", "time_budget", "MAX_DEGREE",
           "STEP_SECONDS", "STEP_SECONDS_VARIABLE", "algebraic_tower", "cpu_seconds", "remaining_cpu_seconds", "charge_engine", "remembers_limits"]

#: Largest degree of a design's number field that the exact routines accept.
MAX_DEGREE = 12
#: The environment variable that sets :data:`STEP_SECONDS` for a process (seconds of CPU time), read once
#: at import: e.g. a slower machine's longer budget, or a test that must see a step stopped sooner.
STEP_SECONDS_VARIABLE = "PPPS_STEP_SECONDS"


def _step_seconds(default: float = 30) -> float:
    value = os.environ.get(STEP_SECONDS_VARIABLE, "").strip()
    try:
        seconds = float(value) if value else default
    except ValueError:
        raise ValueError(f"{STEP_SECONDS_VARIABLE} must be a number of seconds, not {value!r}") from None
    if not seconds > 0:
        raise ValueError(f"{STEP_SECONDS_VARIABLE} must be positive, not {value!r}")
    return int(seconds) if float(seconds).is_integer() else seconds


#: Default budget of one symbolic step (seconds of CPU time, :func:`cpu_seconds`): 30, or the value of
#: :data:`STEP_SECONDS_VARIABLE`.
STEP_SECONDS = _step_seconds()


class ComputationLimitError(RuntimeError):
    """An exact computation exceeded a limit; the message names the design, the step and the limit."""

    def __init__(self, design, step: str, limit: str):
        self.design, self.step, self.limit = design, step, limit
        name = getattr(design, "name", None) or str(design)
        super().__init__(f"design {name!r}: the step '{step}' exceeds the limit {limit}")


def cpu_seconds() -> float:
    """CPU time used so far by this process and by the engines it ran (finished child processes).

    The clock of every step budget: it does not advance while the machine serves other work, so a
    step's fate is the same on a quiet machine and a loaded one.

    Examples
    --------
    >>> cpu_seconds() > 0
    True
    """
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


#: the budgets running now, innermost last: (design, step, seconds, deadline on the cpu_seconds clock)
_RUNNING: list = []


def _arm():
    """Set the process CPU timer to the innermost deadline (or switch it off)."""
    if not _RUNNING:
        signal.setitimer(signal.ITIMER_PROF, 0)
        return
    left = min(b[3] for b in _RUNNING) - cpu_seconds()
    signal.setitimer(signal.ITIMER_PROF, max(left, 1e-3))


def _exceeded():
    first = min(_RUNNING, key=lambda b: b[3])
    design, step, seconds, _ = first
    return ComputationLimitError(design, step, f"of {seconds:g} s of CPU time")


def remaining_cpu_seconds():
    """CPU seconds left to the innermost running budget (``None`` outside any budget).

    An engine run as a child process (Singular) gets this as its own CPU limit; its time counts
    against the budget when it ends (:func:`charge_engine`).
    """
    if not _RUNNING:
        return None
    return min(b[3] for b in _RUNNING) - cpu_seconds()


def charge_engine(stopped: bool = False):
    """After a child engine finished: stop the step if the budget is used up, else re-arm the timer.

    ``stopped`` says the engine was stopped by the CPU limit it was given.
    """
    if not _RUNNING:
        return
    if stopped or remaining_cpu_seconds() <= 0:
        raise _exceeded()
    _arm()


@contextlib.contextmanager
def time_budget(design, step: str, seconds: float = STEP_SECONDS):
    """Stop a symbolic step that uses more than ``seconds`` of CPU time with :class:`ComputationLimitError`.

    The budget counts CPU time (:func:`cpu_seconds`: this process and the engines it runs), not
    wall-clock time: a step is stopped, or not, whatever else the machine is doing.  Budgets nest
    (an inner step cannot outlive the outer one).  The timer is a signal, available in the main
    thread only; elsewhere the step runs without a budget.

    Examples
    --------
    >>> import time
    >>> with time_budget(None, "sleeping, which uses no CPU", 0.05):
    ...     time.sleep(0.2)
    >>> with time_budget(None, "counting", 0.05):
    ...     while True:
    ...         pass
    Traceback (most recent call last):
    ...
    ppps.numberfield.ComputationLimitError: design 'None': the step 'counting' exceeds the limit of 0.05 s of CPU time
    """
    if threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer"):
        yield
        return

    def stop(signum, frame):
        if _RUNNING and remaining_cpu_seconds() <= 1e-3:
            raise _exceeded()
        _arm()

    previous = signal.signal(signal.SIGPROF, stop)
    _RUNNING.append((design, step, seconds, cpu_seconds() + seconds))
    _arm()
    try:
        yield
    finally:
        _RUNNING.pop()
        _arm()
        signal.signal(signal.SIGPROF, previous)


def remembers_limits(function):
    """Decorator: once a call has used up its budget, the same call fails again at once.

    ``functools.lru_cache`` keeps results, not exceptions; a step that used up its CPU budget would
    otherwise spend the whole budget again each time it is asked for.

    Examples
    --------
    >>> calls = []
    >>> @remembers_limits
    ... def heavy(n):
    ...     calls.append(n)
    ...     raise ComputationLimitError(None, "heavy", "of 1 s of CPU time")
    >>> for _ in range(2):
    ...     try:
    ...         heavy(3)
    ...     except ComputationLimitError:
    ...         pass
    >>> calls
    [3]
    """
    failed = {}

    @functools.wraps(function)
    def wrapper(*args, **kwargs):
        key = (args, tuple(sorted(kwargs.items())))
        if key in failed:
            raise failed[key]
        try:
            return function(*args, **kwargs)
        except ComputationLimitError as exc:
            failed[key] = exc
            raise

    wrapper.__wrapped__ = getattr(function, "__wrapped__", function)  # the uncached function, as lru_cache's
    return wrapper


def _chebyshev(k: int, g: sp.Symbol) -> sp.Expr:
    """C_k(g) with 2 cos(k t) = C_k(2 cos t)."""
    a, b = sp.Integer(2), g
    if k == 0:
        return a
    for _ in range(k - 1):
        a, b = b, sp.expand(g * b - a)
    return b


class DesignField:
    """The number field K_N = Q(gamma_N), gamma_N = 2 cos(360°/N), of a design.

    Parameters
    ----------
    N : int
        A multiple of 12 (so that K_N contains sqrt(3)).

    Attributes
    ----------
    generator : sympy.Symbol
        gamma_N, printed ``gammaN`` (LaTeX :math:`\\gamma_{N}`).
    minimal_polynomial : sympy.Expr
        Its minimal polynomial (monic, integer coefficients), in ``generator``.
    degree : int
        [K_N : Q].
    radicals : bool
        True when N divides 24: results are written with square roots.
    """

    def __init__(self, N: int):
        if N % 12:
            raise ValueError(f"N must be a multiple of 12 (sqrt(3) must lie in the field), got {N}")
        self.N = int(N)
        self.generator = sp.Symbol(f"gamma{self.N}", real=True)
        g = self.generator
        value = 2 * sp.cos(2 * sp.pi / self.N)
        self.minimal_polynomial = sp.minimal_polynomial(value, g)
        self.degree = int(sp.degree(self.minimal_polynomial, g))
        self.radicals = 24 % self.N == 0
        self.value = value
        self.float_value = float(value)
        self._poly = sp.Poly(self.minimal_polynomial, g)

    def __repr__(self):
        return f"DesignField(N={self.N}, degree={self.degree})"

    def __eq__(self, other):
        return isinstance(other, DesignField) and other.N == self.N

    def __hash__(self):
        return hash(("DesignField", self.N))

    # -- exact values --------------------------------------------------------------------------
    def _steps(self, angle_deg) -> int:
        k = sp.Rational(angle_deg) * self.N / 360
        if not k.is_integer:
            raise ValueError(f"{angle_deg} degrees is not a multiple of {sp.Rational(360, self.N)} degrees")
        return int(k) % self.N

    def cos_in_generator(self, angle_deg) -> sp.Expr:
        """cos(angle) as a polynomial in the generator (reduced modulo its minimal polynomial)."""
        return self.reduce(_chebyshev(self._steps(angle_deg), self.generator) / 2)

    def cos(self, angle_deg) -> sp.Expr:
        """cos(angle), exact: radicals in a radical field, else a polynomial in the generator."""
        return self.from_generator(self.cos_in_generator(angle_deg))

    def sin(self, angle_deg) -> sp.Expr:
        """sin(angle) = cos(90° - angle), exact (see :meth:`cos`)."""
        return self.cos(90 - sp.Rational(angle_deg))

    @property
    def sqrt3(self) -> sp.Expr:
        """sqrt(3) = 2 cos 30°, in this field's form."""
        return sp.sqrt(3) if self.radicals else 2 * self.cos_in_generator(30)

    # -- moving between the reader's form and the generator form --------------------------------
    @functools.cached_property
    def _radical_images(self) -> dict:
        """The square roots a radical field's values contain, written in the generator."""
        images = {sp.sqrt(3): 2 * self.cos_in_generator(30)}
        if self.N % 8 == 0:
            images[sp.sqrt(2)] = 2 * self.cos_in_generator(45)
            images[sp.sqrt(6)] = self.reduce(images[sp.sqrt(2)] * images[sp.sqrt(3)])
        return images

    def reduce(self, expr) -> sp.Expr:
        """``expr`` with the generator reduced modulo its minimal polynomial (expanded).

        Each term of the expansion is split as ``c * gamma**k``; a power ``k`` at or above the degree
        is replaced by its remainder modulo the minimal polynomial (computed once per power).  A term in which
        the generator does not appear as such a power is left to the polynomial division of the
        whole expression.

        Examples
        --------
        >>> from sympy import symbols
        >>> K, x = _field(36), symbols("x")
        >>> g = K.generator
        >>> K.reduce(x * K.minimal_polynomial + g)
        gamma36
        """
        expr = sp.expand(expr)
        g = self.generator
        if not expr.has(g) or self.degree == 1:
            return expr.subs(g, self.value) if self.degree == 1 else expr
        terms, high = [], False
        for term in sp.Add.make_args(expr):
            c, k = term.as_coeff_exponent(g)
            if not (k.is_Integer and k >= 0) or c.has(g):
                return self._reduce_by_division(expr)
            high = high or k >= self.degree
            terms.append((c, int(k)))
        if not high:
            return expr
        return sp.expand(sp.Add(*(c * (g**k if k < self.degree else self._power(k)) for c, k in terms)))

    def _reduce_by_division(self, expr) -> sp.Expr:
        g = self.generator
        others = sorted(expr.free_symbols - {g}, key=str)
        p = sp.Poly(expr, g, *others)
        return sp.expand(p.rem(sp.Poly(self.minimal_polynomial, g, *others)).as_expr())

    def _power(self, k: int) -> sp.Expr:
        """gamma**k reduced modulo the minimal polynomial (a polynomial in gamma of lower degree)."""
        powers = self.__dict__.setdefault("_powers", {})
        if k not in powers:
            g = self.generator
            powers[k] = sp.Poly(g**k, g).rem(self._poly).as_expr()
        return powers[k]

    def to_generator(self, expr) -> sp.Expr:
        """``expr`` with its square roots sqrt(2), sqrt(3), sqrt(6) replaced by polynomials in the generator."""
        expr = sp.expand(sp.sympify(expr))
        expr = sp.expand(expr.xreplace(self._radical_images))
        leftover = [a for a in expr.atoms(sp.Pow) if a.exp.is_Rational and not a.exp.is_integer
                    and not a.free_symbols]
        if leftover:
            raise ValueError(f"{leftover[0]} does not belong to the field K_{self.N}")
        return self.reduce(expr)

    def from_generator(self, expr) -> sp.Expr:
        """The reader's form of ``expr``: radicals in a radical field, else reduced in the generator."""
        expr = self.reduce(expr)
        if not self.radicals:
            return expr
        return sp.expand(expr.xreplace({self.generator: sp.expand(self.value)}))

    def lift(self, polys) -> list:
        """Polynomials with rational coefficients in the generator (denominators cleared).

        Raises
        ------
        ValueError
            If a coefficient is not in this field.
        """
        out = []
        for p in polys:
            e = self.to_generator(p)
            num, _ = sp.fraction(sp.together(e))
            num = sp.expand(num)
            gens = sorted(num.free_symbols, key=str) or [self.generator]
            for c in sp.Poly(num, *gens).coeffs():
                if not c.is_Rational:
                    raise ValueError(f"coefficient {c} of {p} does not lie in the field K_{self.N}")
            out.append(num)
        return out

    def numeric(self, expr):
        """``expr`` with the generator replaced by its floating-point value."""
        return sp.sympify(expr).subs(self.generator, sp.Float(self.float_value, 30))

    def latex_definition(self) -> str:
        r"""The generator's definition for a reader, e.g. ``\gamma_{36} = 2\cos 10^\circ``."""
        step = sp.Rational(360, self.N)
        return rf"{sp.latex(self.generator)} = 2\cos {sp.latex(step)}^\circ"

    def latex_name(self) -> str:
        r"""The field for a reader: ``\mathbb{Q}(\sqrt{3})``, ``\mathbb{Q}(\sqrt{2}, \sqrt{3})`` or
        ``\mathbb{Q}(\gamma_{N})`` (then :meth:`latex_definition` says what gamma_N is).

        Examples
        --------
        >>> _field(12).latex_name(), _field(36).latex_name()
        ('\\mathbb{Q}(\\sqrt{3})', '\\mathbb{Q}(\\gamma_{36})')
        """
        if self.radicals:
            return r"\mathbb{Q}(\sqrt{2}, \sqrt{3})" if self.N % 8 == 0 else r"\mathbb{Q}(\sqrt{3})"
        return rf"\mathbb{{Q}}({sp.latex(self.generator)})"

    def sqrt_of(self, expr) -> sp.Expr:
        """An exact square root of a non-negative element (reader's form)."""
        value = self.from_generator(expr)
        root = sp.sqrt(value)
        return sp.radsimp(sp.sqrtdenest(root)) if self.radicals else root


@functools.lru_cache(maxsize=None)
def _field(N: int) -> DesignField:
    return DesignField(N)


def design_field(design, max_degree: int = MAX_DEGREE) -> DesignField:
    """The number field of a design (leg cosines, sines and sqrt(3) all lie in it).

    Raises
    ------
    ComputationLimitError
        If a leg angle is not a rational number of degrees, or the field's degree
        exceeds ``max_degree`` (the exact routines would not finish in time).
    """
    angles = design.leg_angles_deg
    if not all(sp.sympify(a).is_Rational for a in angles):
        raise ComputationLimitError(design, "number field", "of rational leg angles in degrees")
    g = functools.reduce(sp.gcd, [sp.Rational(a) for a in angles] + [sp.Integer(30)])
    N = int(sp.Rational(360) / g)
    phi = int(sp.totient(N)) // 2
    if phi > max_degree:
        raise ComputationLimitError(
            design, "number field", f"of degree {max_degree} (the leg angles need cos and sin of multiples "
            f"of {sp.Rational(360, N)} degrees, a field of degree {phi})")
    return _field(N)


def algebraic_tower(polys, field: DesignField | None = None):
    """Polynomials with algebraic coefficients as polynomials over Q with extra variables.

    Every engine (SymPy, python-flint, Singular) then computes over Q: each algebraic
    constant becomes a variable, smaller than every other, with its defining relation.

    * the generator gamma_N of a design's field (symbol ``gammaN``) with its minimal polynomial;
    * sqrt(2), sqrt(3), sqrt(6): written in the generator of ``field`` (or of K_24 / K_12 when
      ``field`` is None; K_12 = Q(sqrt 3) uses the variable ``s`` with s^2 - 3);
    * any other square root sqrt(b): a new variable r_k with r_k^2 - b (b lifted first).

    Returns
    -------
    (list, tuple, list)
        The lifted polynomials (denominators cleared), the extra variables (greatest first)
        and their relations.  With no algebraic constant the polynomials come back unchanged
        and the other two are empty.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> algebraic_tower([x**2 - sp.sqrt(3)])
    ([-s + x**2], (s,), [s**2 - 3])
    """
    polys = [sp.expand(sp.sympify(p)) for p in polys]
    gammas = sorted({v for p in polys for v in p.free_symbols if str(v).startswith("gamma") and str(v)[5:].isdigit()},
                    key=str)
    roots = {a for p in polys for a in p.atoms(sp.Pow) if a.exp == sp.Rational(1, 2) and a.free_symbols <= set(gammas)}
    if field is None:
        if gammas:
            field = _field(int(str(gammas[0])[5:]))
        elif roots & {sp.sqrt(2), sp.sqrt(6)}:
            field = _field(24)
        elif sp.sqrt(3) in roots:
            field = None
    if field is None and not roots:
        return polys, (), []
    relations, extras = [], []
    if field is None:       # only sqrt(3) and foreign roots: the variable s
        s = sp.Symbol("s")
        images = {sp.sqrt(3): s} if sp.sqrt(3) in roots else {}
        base_relations = [s**2 - 3] if images else []
        base_extras = [s] if images else []

        def to_gen(e):
            return sp.expand(sp.expand(e).xreplace(images))
        reduce = sp.expand
    else:
        base_relations = [field.minimal_polynomial] if field.degree > 1 else []
        base_extras = [field.generator] if field.degree > 1 else []
        images = dict(field._radical_images)

        def to_gen(e):
            return sp.expand(sp.expand(e).xreplace(images))
        reduce = field.reduce
    foreign = {}
    counter = 0

    def lift(e):
        nonlocal counter
        e = to_gen(e)
        while True:
            pending = [a for a in e.atoms(sp.Pow) if a.exp == sp.Rational(1, 2) and a not in foreign
                       and a.free_symbols <= set(gammas) | set(foreign.values())]
            if not pending:
                break
            # innermost first: a root whose base holds no other pending root
            inner = [a for a in pending if not any(b != a and a.base.has(b) for b in pending)]
            for a in inner:
                counter += 1
                r = sp.Symbol(f"r{counter}")
                foreign[a] = r
                relations.append(sp.expand(r**2 - lift(a.base)))
                extras.append(r)
            e = sp.expand(e.xreplace(foreign))
        e = sp.expand(e.xreplace(foreign))
        return reduce(e) if field is not None else e
    lifted = [lift(p) for p in polys]
    out = []
    for e in lifted:
        num, _ = sp.fraction(sp.together(e))
        out.append(sp.expand(num))
    extras = extras[::-1] + base_extras
    relations = relations + base_relations
    return out, tuple(extras), relations
