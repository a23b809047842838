r"""Laws of the layout plane, with proofs: the tilt classes, the Cardanic motion, the tilt formula, det A.

The atlas (:mod:`ppps.atlas`) sorts layouts by the tilt R33 of their real self-motions.  This module
proves, for a *general* layout (the leg directions as symbols), why the classes are what they are:

- :func:`tilt_derivation`: R33 = (‖K2‖ - ‖K1‖) / (‖K1‖ + ‖K2‖), derived from the constraint
  equations (paper, Eqs. (12)-(17)) step by step;
- :func:`invariant_moduli`: ‖K1‖^2 and ‖K2‖^2 as trigonometric polynomials of the leg angles;
- :func:`tilt_class_laws`: for each class (flipped horizontal, upright horizontal, vertical,
  tilted) the exact condition on the leg directions, its proof and its locus in the layout plane
  (:func:`class_loci`), checked at every grid point of the map (:func:`layout_plane_law_check`);
- :func:`cardanic_proof`: every real self-motion of every layout is a Cardanic motion;
- :func:`det_A_structure`: why det A factors as (e^3/4) ``|q|^2`` R33 L (paper, Eq. (21)).

Each proof is a :class:`Derivation`: a list of :class:`Step` (a sentence, the identity in LaTeX,
how it was checked and whether the check holds), which the book prints step by step.

Notation (the general layout).  Leg i has its frame at the angle theta_i; its passive axis has the
direction u_i = (c_i, s_i) = (cos theta_i, sin theta_i), its horizontal actuated joint the direction
n_i = (-s_i, c_i), in complex form nu_i = -s_i + i c_i = i e^{i theta_i}.  With (i, j, k) cyclic,
lambda_i = n_j x n_k = sin(theta_k - theta_j), so that sum lambda_i n_i = 0.  The platform points are
v_1 = 0, v_2 = e(-sqrt3 + i)/2, v_3 = e(-sqrt3 - i)/2 as complex numbers (Eqs. (7)-(9)), the planar
part of the rotation is v -> mu v + eta conj(v) with mu = (q1 + i q4)^2, eta = (q2 + i q3)^2, and

    K_1 = sum lambda_i nu_i conj(v_i),   K_2 = sum lambda_i nu_i v_i,   d = sum lambda_i rho_iy

(:func:`ppps.selfmotion.planar_invariants` for one design).  z_i = e^{2 i theta_i} is the passive axis
of leg i as a line, Lambda = lambda_1 lambda_2 lambda_3 and
Sigma = lambda_1^2 + lambda_2^2 + lambda_3^2.
"""
from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
import sympy as sp

from . import symbols as S
from .memo import shared_result

__all__ = [
    "Step", "Derivation", "ClassLaw", "Line", "GeneralLayout", "general_layout", "tilt_derivation", "invariant_moduli",
    "tilt_class_laws", "layout_law", "class_loci", "layout_plane_law_check", "cardanic_proof",
    "cardanic_radius", "proved_motion_type", "det_A_structure", "law_findings", "CLASS_NAMES",
]

#: the four classes of the atlas, in the reader's names of :func:`ppps.atlas.tilt_class`
CLASS_NAMES = ("flipped horizontal", "upright horizontal", "vertical", "tilted")

#: stand-in for sqrt(3) in reductions (with the relation r3^2 = 3)
_R3 = sp.Symbol("r3")


# ---------------------------------------------------------------------------
# Records the book prints
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Step:
    """One exact step of a derivation.

    Attributes
    ----------
    title : str
        A short name ("the heights fix the tilt").
    text : str
        A sentence for the reader (LaTeX inside ``$...$``).
    latex : str
        The identity or statement of the step, LaTeX (display math, without delimiters).
    holds : bool
        Whether the machine check of the step holds.
    check : str
        How it was checked (e.g. "expansion", "reduction modulo the circle relations").
    """

    title: str
    text: str
    latex: str
    holds: bool
    check: str

    def record(self) -> dict:
        """The step as plain JSON data."""
        return {"title": self.title, "text": self.text, "latex": self.latex, "holds": bool(self.holds),
                "check": self.check}


@dataclass(frozen=True)
class Derivation:
    """A proof as a sequence of checked steps.

    Attributes
    ----------
    title : str
    result : str
        The conclusion, LaTeX (display math, without delimiters).
    scope : str
        What the derivation covers.
    steps : tuple of Step
    seconds : float
        CPU time of the computation (``time.process_time``), measured when it was made.
    data : dict
        Objects the book may show (matrices, points, constants).
    """

    title: str
    result: str
    scope: str
    steps: tuple
    seconds: float = 0.0
    data: dict = field(default_factory=dict, compare=False)

    @property
    def holds(self) -> bool:
        """Whether every step's check holds."""
        return all(s.holds for s in self.steps)

    def latex_lines(self) -> list:
        """One LaTeX line per step (for a ``\\begin{aligned}`` block or a list)."""
        return [s.latex for s in self.steps]

    def markdown(self) -> str:
        """The derivation as Markdown for the book: one numbered paragraph per step, its identity displayed,
        and how it was checked.

        Examples
        --------
        >>> print(invariant_moduli().markdown().splitlines()[0][:51])
        1. **Turning the base.** Turning every leg frame by
        """
        out = []
        for i, s in enumerate(self.steps, 1):
            title = s.title[0].upper() + s.title[1:]
            verdict = "" if s.holds else " The check fails."
            out.append(f"{i}. **{title}.** {s.text}\n\n   $$\n   {s.latex}\n   $$\n\n   Checked by {s.check}.{verdict}")
        return "\n\n".join(out)

    def record(self) -> dict:
        """The derivation as plain JSON data (``data`` left out)."""
        return {"title": self.title, "result": self.result, "scope": self.scope, "holds": self.holds,
                "seconds": round(self.seconds, 3), "steps": [s.record() for s in self.steps]}


def _prose(text: str) -> str:
    """Text for the book (Markdown): a reference ``:func:`name``` becomes the dotted name in code."""
    import re
    return re.sub(r":func:`([^`]+)`", lambda m: "`" + (m.group(1) if "." in m.group(1) else f"ppps.laws.{m.group(1)}")
                  + "`", text)


def _step(title, text, latex, holds, check) -> Step:
    return Step(title, _prose(text), latex, bool(holds), _prose(check))


# ---------------------------------------------------------------------------
# Exact tools: reductions and complex parts
# ---------------------------------------------------------------------------
def _re_im(x):
    """(real part, imaginary part) of an expression in real symbols, by its coefficients of i."""
    x = sp.expand(x)
    return sp.expand(x.coeff(sp.I, 0)), sp.expand(x.coeff(sp.I, 1))


def _conj(x):
    """Complex conjugate of an expression in real symbols."""
    re, im = _re_im(x)
    return re - sp.I * im


def _abs2(x):
    re, im = _re_im(x)
    return sp.expand(re**2 + im**2)


def _reduce(expr, circles=(), quaternion=False) -> sp.Expr:
    """Normal form of ``expr`` modulo c^2 + s^2 - 1 for each pair (c, s) in ``circles``, the unit-norm
    relation (if ``quaternion``) and r3^2 - 3 (sqrt(3) written as r3).

    The relations have pairwise coprime leading monomials (s^2, q1^2, r3^2 in lex order), so they are
    a Groebner basis and the remainder is zero exactly when ``expr`` lies in their ideal: then it
    vanishes on every real point (the circles, the unit quaternions, sqrt(3)).
    """
    expr = sp.expand(sp.expand(sp.sympify(expr)).subs(sp.sqrt(3), _R3))
    if expr == 0:
        return sp.Integer(0)
    circles = [tuple(p) for p in circles]
    rels = [c**2 + s**2 - 1 for c, s in circles]
    lead = [s for _, s in circles]
    if quaternion:
        rels.append(S.q1**2 + S.q2**2 + S.q3**2 + S.q4**2 - 1)
        lead.append(S.q1)
    rels.append(_R3**2 - 3)
    rest = sorted(expr.free_symbols - set(lead) - {_R3}, key=str)
    gens = lead + rest + [_R3]
    rem = sp.reduced(expr, rels, *gens, order="lex")[1]
    return sp.expand(sp.expand(rem).subs(_R3, sp.sqrt(3)))


def _zero(expr, circles=(), quaternion=False) -> bool:
    return _reduce(expr, circles, quaternion) == 0


def _rational_zero(expr) -> bool:
    """A rational function is zero: its numerator expands to zero."""
    return sp.expand(sp.numer(sp.together(sp.expand(expr)))) == 0


# ---------------------------------------------------------------------------
# The general layout
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class GeneralLayout:
    """The symbolic layout: leg directions (c_i, s_i), edge e, and what the laws are made of.

    Attributes
    ----------
    cos, sin : tuple of Symbol
        c_1, c_2, c_3 and s_1, s_2, s_3 (:data:`ppps.singularity.LAYOUT_COS`, ``LAYOUT_SIN``).
    edge : Symbol
        e (:data:`ppps.singularity.EDGE`).
    points : list of Matrix
        The platform points V_i (Eqs. (7)-(9)) with edge e.
    equations : list
        The six constraint equations (Eqs. (12)-(17)) of the general layout.
    n, u : list of tuple
        The actuated horizontal directions n_i and the passive axis directions u_i.
    nu, v : list
        n_i and V_i as complex numbers.
    lam : tuple
        lambda_i = n_j x n_k (cyclic).
    K1, K2 : sympy.Expr
        The planar invariants (complex).
    d : sympy.Expr
        sum lambda_i rho_iy.
    mu, eta : sympy.Expr
        (q1 + i q4)^2 and (q2 + i q3)^2.
    """

    cos: tuple
    sin: tuple
    edge: sp.Symbol
    points: list
    equations: list
    n: list
    u: list
    nu: list
    v: list
    lam: tuple
    K1: sp.Expr
    K2: sp.Expr
    d: sp.Expr
    mu: sp.Expr
    eta: sp.Expr

    @property
    def circles(self) -> list:
        """The pairs (c_i, s_i), for reductions modulo c_i^2 + s_i^2 = 1."""
        return list(zip(self.cos, self.sin))

    @property
    def z(self) -> list:
        """z_i = (c_i + i s_i)^2 = e^{2 i theta_i}: the passive axes as lines."""
        return [sp.expand((c + sp.I * s) ** 2) for c, s in zip(self.cos, self.sin)]


#: the pairs (j, k) of lambda_i = n_j x n_k, legs numbered 0, 1, 2
_PAIRS = ((1, 2), (2, 0), (0, 1))


@functools.lru_cache(maxsize=None)
def general_layout() -> GeneralLayout:
    """The general layout: the constraint equations with the leg directions and the edge as symbols.

    Examples
    --------
    >>> G = general_layout()
    >>> G.lam[2]
    c1*s2 - c2*s1
    >>> G.equations[0]
    rho1y - c1*y + s1*x
    """
    from .design import paper_design
    from .geometry import frame_matrix, platform_points, vertices_in_frames
    from .kinematics import constraint_equations_from
    from .singularity import EDGE, LAYOUT_COS, LAYOUT_SIN
    e = EDGE
    points = [p * e for p in platform_points(paper_design())]          # the paper's edge is 1
    frames = [frame_matrix(c, s) for c, s in zip(LAYOUT_COS, LAYOUT_SIN)]
    equations = constraint_equations_from(vertices_in_frames(frames, points))
    n = [(-s, c) for c, s in zip(LAYOUT_COS, LAYOUT_SIN)]
    u = [(c, s) for c, s in zip(LAYOUT_COS, LAYOUT_SIN)]
    nu = [a + sp.I * b for a, b in n]
    v = [p[0] + sp.I * p[1] for p in points]
    lam = tuple(sp.expand(n[j][0] * n[k][1] - n[j][1] * n[k][0]) for j, k in _PAIRS)
    K1 = sp.expand(sum(l * m * _conj(w) for l, m, w in zip(lam, nu, v)))
    K2 = sp.expand(sum(l * m * w for l, m, w in zip(lam, nu, v)))
    d = sp.expand(sum(l * S.rho[i + 1]["y"] for i, l in enumerate(lam)))
    q1, q2, q3, q4 = S.quaternion
    mu, eta = sp.expand((q1 + sp.I * q4) ** 2), sp.expand((q2 + sp.I * q3) ** 2)
    return GeneralLayout(LAYOUT_COS, LAYOUT_SIN, e, points, equations, n, u, nu, v, lam, K1, K2, d, mu, eta)


def _epsilon():
    return sp.Rational(-1, 2) + sp.I * sp.sqrt(3) / 2


# ---------------------------------------------------------------------------
# The tilt formula
# ---------------------------------------------------------------------------
_K1, _K2 = sp.symbols("k_1 k_2", positive=True)     # |K_1|, |K_2|


def _tilt_of_moduli(k1=_K1, k2=_K2):
    return (k2 - k1) / (k1 + k2)


@shared_result
def tilt_derivation() -> Derivation:
    r"""The derivation of R33 = (‖K2‖ - ‖K1‖) / (‖K1‖ + ‖K2‖) for every layout, step by step.

    Every step is an identity checked exactly for the general layout (leg directions and edge as
    symbols): by expansion, or by reduction modulo ‖q‖^2 = 1 and c_i^2 + s_i^2 = 1.  The last step
    writes the tilt with the leg directions alone (:func:`invariant_moduli`):
    2 R33 / (1 + R33^2) = -2 sqrt3 lambda_1 lambda_2 lambda_3 / (lambda_1^2 + lambda_2^2 + lambda_3^2).

    Returns
    -------
    Derivation
        ``data``: ``K1``, ``K2``, ``d`` (the general expressions), ``tilt_in_lambdas``.

    Examples
    --------
    >>> D = tilt_derivation()
    >>> D.holds, len(D.steps), D.result
    (True, 11, 'R_{33} = \\frac{|K_2| - |K_1|}{|K_1| + |K_2|}')
    """
    t0 = time.process_time()
    G = general_layout()
    from .geometry import rotation_matrix
    from .atlas import _turned
    q1, q2, q3, q4 = S.quaternion
    R = rotation_matrix(S.quaternion)
    mu, eta = G.mu, G.eta
    P = S.x + sp.I * S.y
    steps = []

    # 1. the planar part of R
    X, Y = sp.symbols("X Y", real=True)
    w = R * sp.Matrix([X, Y, 0])
    lhs = w[0] + sp.I * w[1]
    rhs = mu * (X + sp.I * Y) + eta * (X - sp.I * Y)
    ok = all(_zero(p, quaternion=True) for p in _re_im(lhs - rhs))
    steps.append(_step(
        "the planar part of the rotation",
        r"For a point $V = (X, Y, 0)$ of the platform, written $v = X + \mathrm{i}Y$, the horizontal part of $RV$ "
        r"(Eq. (10)) is $\mu v + \eta \bar v$ with $\mu = (q_1 + \mathrm{i} q_4)^2$, $\eta = (q_2 + \mathrm{i} q_3)^2$.",
        r"(RV)_x + \mathrm{i}\,(RV)_y = \mu\, v + \eta\, \bar v", ok, "reduction modulo $|q|^2 = 1$"))

    # 2. the y-equation of each leg
    ok = True
    for i in range(3):
        C = R * G.points[i] + sp.Matrix(S.position)
        planar = mu * G.v[i] + eta * _conj(G.v[i]) + P
        expected = S.rho[i + 1]["y"] - _re_im(_conj(G.nu[i]) * planar)[0]
        ok &= _zero(G.equations[2 * i] - expected, quaternion=True)
        ok &= sp.expand(G.equations[2 * i] - (S.rho[i + 1]["y"] - (G.n[i][0] * C[0] + G.n[i][1] * C[1]))) == 0
    steps.append(_step(
        "the horizontal actuator of each leg",
        r"The $y$ equation of leg $i$ (Eqs. (12), (14), (16)) says that the plan view of $\mathbf C_i$ lies on the "
        r"passive axis $n_i \cdot p = \rho_{iy}$; in complex form, with $p = x + \mathrm{i}y$ and "
        r"$\nu_i = -s_i + \mathrm{i} c_i = \mathrm{i} \mathrm{e}^{\mathrm{i}\theta_i}$:",
        r"\rho_{iy} - n_i \cdot \mathbf C_i = \rho_{iy} - \operatorname{Re}\big(\bar\nu_i(\mu v_i + \eta \bar v_i + p)\big)",
        ok, "expansion; reduction modulo $|q|^2 = 1$"))

    # 3. lambda
    comb = [sp.expand(sum(l * n_[a] for l, n_ in zip(G.lam, G.n))) for a in (0, 1)]
    steps.append(_step(
        "the position drops out",
        r"With $\lambda_i = n_j \times n_k = \sin(\theta_k - \theta_j)$ ($i, j, k$ cyclic), "
        r"$\sum \lambda_i n_i = 0$ (Cramer's rule), so $\sum \lambda_i \nu_i = 0$ and $p$ leaves the sum of "
        r"the three equations weighted by $\lambda_i$.",
        r"\lambda_1 n_1 + \lambda_2 n_2 + \lambda_3 n_3 = 0", all(c == 0 for c in comb), "expansion"))

    # 4. one equation
    E = sp.expand(sum(l * G.equations[2 * i] for i, l in enumerate(G.lam)))
    expected = G.d - _re_im(G.K1 * _conj(mu) + G.K2 * _conj(eta))[0]
    steps.append(_step(
        "one equation is left",
        r"The weighted sum is $d - \operatorname{Re}(K_1 \bar\mu + K_2 \bar\eta)$ with "
        r"$d = \sum \lambda_i \rho_{iy}$, $K_1 = \sum \lambda_i \nu_i \bar v_i$ and "
        r"$K_2 = \sum \lambda_i \nu_i v_i$: constants of the layout.",
        r"\sum_i \lambda_i\,(\rho_{iy} - n_i \cdot \mathbf C_i) = d - \operatorname{Re}\big(K_1 \bar\mu + K_2 \bar\eta\big)",
        _zero(E - expected, quaternion=True), "reduction modulo $|q|^2 = 1$"))

    # 5. the heights
    ok_h, det = _height_identity()
    steps.append(_step(
        "the heights fix the tilt",
        r"The $z$ equations are linear in $(R_{31}, R_{32}, z)$ with the determinant "
        rf"${sp.latex(det)} \neq 0$: the heights $\rho_{{iz}}$ fix the third row of $R$ up to the sign of "
        r"$R_{33}$, and the orientations of a fibre are $R = R_z(\varphi) R_0$.",
        r"\rho_{iz} = R_{31} V_{ix} + R_{32} V_{iy} + z \quad (i = 1, 2, 3)", ok_h, "expansion"))

    # 6. turning about the vertical
    ch, sh = sp.symbols("c_h s_h", real=True)
    qt = _turned(S.quaternion, ch, sh)
    mu_t, eta_t = sp.expand((qt[0] + sp.I * qt[3]) ** 2), sp.expand((qt[1] + sp.I * qt[2]) ** 2)
    turn = sp.expand((ch + sp.I * sh) ** 2)
    ok = sp.expand(mu_t - turn * mu) == 0 and sp.expand(eta_t - turn * eta) == 0
    cphi, sphi = ch**2 - sh**2, 2 * ch * sh
    Rz = sp.Matrix([[cphi, -sphi, 0], [sphi, cphi, 0], [0, 0, 1]])
    diff = (rotation_matrix(list(qt)) - Rz * R).applyfunc(sp.expand)
    ok &= all(_zero(x, circles=[(ch, sh)], quaternion=True) for x in diff)
    steps.append(_step(
        "turning about the vertical",
        r"Turning the platform by $\varphi$ about the vertical, $q \mapsto q_z(\varphi)\, q$ with "
        r"$q_z = (\cos\frac{\varphi}{2}, 0, 0, \sin\frac{\varphi}{2})$, gives $R \mapsto R_z(\varphi) R$ and "
        r"multiplies both $\mu$ and $\eta$ by $\mathrm{e}^{\mathrm{i}\varphi}$.",
        r"(\mu, \eta) \mapsto (\mathrm{e}^{\mathrm{i}\varphi}\mu,\; \mathrm{e}^{\mathrm{i}\varphi}\eta)", ok,
        "expansion; reduction modulo $|q|^2 = 1$ and $\\cos^2\\frac{\\varphi}{2} + \\sin^2\\frac{\\varphi}{2} = 1$"))

    # 7. the family
    a, b, phi_c, phi_s = sp.symbols("a b C S", real=True)
    wv = a + sp.I * b
    ok = sp.expand(_re_im((phi_c - sp.I * phi_s) * wv)[0] - (a * phi_c + b * phi_s)) == 0
    steps.append(_step(
        "the equation along a family",
        r"On $R = R_z(\varphi) R_0$ the equation reads $a \cos\varphi + b \sin\varphi = d$ with "
        r"$a + \mathrm{i}b = K_1 \bar\mu_0 + K_2 \bar\eta_0$ (:func:`ppps.dkm.tilt_equation_coefficients`); it holds "
        r"for every $\varphi$ exactly when $a = b = d = 0$. So a self-motion needs $d = 0$ (the passive axes "
        r"meet in one point) and:",
        r"\operatorname{Re}\big(\mathrm{e}^{-\mathrm{i}\varphi}(a + \mathrm{i}b)\big) = a\cos\varphi + b\sin\varphi, \qquad "
        r"K_1 \bar\mu_0 + K_2 \bar\eta_0 = 0", ok, "expansion"))

    # 8. moduli of mu and eta
    ok = sp.expand(_abs2(mu) - (q1**2 + q4**2) ** 2) == 0 and sp.expand(_abs2(eta) - (q2**2 + q3**2) ** 2) == 0
    ok &= _zero(R[2, 2] - (q1**2 + q4**2 - q2**2 - q3**2), quaternion=True)
    steps.append(_step(
        r"the tilt in $\mu$ and $\eta$",
        r"$|\mu| = q_1^2 + q_4^2$ and $|\eta| = q_2^2 + q_3^2$, so on unit quaternions $|\mu| + |\eta| = 1$ "
        r"and $R_{33} = 2q_1^2 + 2q_4^2 - 1$ (Eq. (10)) is $|\mu| - |\eta|$.",
        r"|\mu| + |\eta| = 1, \qquad R_{33} = |\mu| - |\eta|", ok,
        "expansion; reduction modulo $|q|^2 = 1$"))

    # 9. taking moduli
    m = sp.Symbol("m", positive=True)
    sol = sp.solve(_K1 * m - _K2 * (1 - m), m)
    mu_abs, eta_abs = _K2 / (_K1 + _K2), _K1 / (_K1 + _K2)
    ok = len(sol) == 1 and _rational_zero(sol[0] - mu_abs) and _rational_zero(1 - mu_abs - eta_abs)
    steps.append(_step(
        "taking moduli",
        r"The moduli of $K_1 \bar\mu_0 = -K_2 \bar\eta_0$ give $|K_1||\mu_0| = |K_2||\eta_0|$, which with "
        r"$|\mu_0| + |\eta_0| = 1$ has one solution:",
        r"|\mu_0| = \frac{|K_2|}{|K_1| + |K_2|}, \qquad |\eta_0| = \frac{|K_1|}{|K_1| + |K_2|}", ok,
        "solving the linear equation; expansion"))

    # 10. the tilt
    ok = _rational_zero(mu_abs - eta_abs - _tilt_of_moduli())
    steps.append(_step(
        "the tilt",
        r"Hence the tilt of every real self-motion. Conversely, phases of $\mu_0$ and $\eta_0$ with "
        r"$K_1\bar\mu_0 = -K_2\bar\eta_0$ exist, and so do unit quaternions with these $\mu_0, \eta_0$: every "
        r"layout has real self-motions, at this tilt.",
        r"R_{33} = |\mu_0| - |\eta_0| = \frac{|K_2| - |K_1|}{|K_1| + |K_2|}", ok, "expansion"))

    # 11. in the leg directions
    x = _tilt_of_moduli()
    ok = _rational_zero(2 * x / (1 + x**2) - (_K2**2 - _K1**2) / (_K1**2 + _K2**2))
    moduli = invariant_moduli()
    ok &= moduli.holds
    Lam, Sig = sp.Symbol(r"\Lambda"), sp.Symbol(r"|\lambda|^{2}")
    law = -2 * sp.sqrt(3) * Lam / Sig
    steps.append(_step(
        "the tilt in the leg directions",
        r"With $|K_1|^2 + |K_2|^2 = e^2|\lambda|^2$ and $|K_1|^2 - |K_2|^2 = 2\sqrt3\, e^2 \Lambda$ "
        r"(:func:`invariant_moduli`), where $\Lambda = \lambda_1\lambda_2\lambda_3$ and "
        r"$|\lambda|^2 = \lambda_1^2 + \lambda_2^2 + \lambda_3^2$, the tilt depends on the leg directions only, "
        r"not on the edge:",
        r"\frac{2 R_{33}}{1 + R_{33}^2} = \frac{|K_2|^2 - |K_1|^2}{|K_1|^2 + |K_2|^2} = "
        r"-\frac{2\sqrt3\,\lambda_1\lambda_2\lambda_3}{\lambda_1^2 + \lambda_2^2 + \lambda_3^2}", ok,
        "expansion; the laws of :func:`invariant_moduli`"))
    return Derivation(
        "The tilt of the self-motions", r"R_{33} = \frac{|K_2| - |K_1|}{|K_1| + |K_2|}",
        "every layout: horizontal passive axes, three distinct leg directions, equilateral platform of any edge",
        tuple(steps), time.process_time() - t0,
        {"K1": G.K1, "K2": G.K2, "d": G.d, "tilt_in_lambdas": law})


def _height_identity():
    """The z equations are rho_iz - (R31 V_ix + R32 V_iy + z); their determinant in (R31, R32, z)."""
    from .geometry import rotation_matrix
    G = general_layout()
    R = rotation_matrix(S.quaternion)
    ok = all(sp.expand(G.equations[2 * i + 1] - (S.rho[i + 1]["z"] - (R[2, 0] * V[0] + R[2, 1] * V[1] + S.z))) == 0
             for i, V in enumerate(G.points))
    M = sp.Matrix([[V[0], V[1], 1] for V in G.points])
    det = sp.factor(M.det())
    return ok and det != 0, det


# ---------------------------------------------------------------------------
# |K_1| and |K_2| in the leg directions
# ---------------------------------------------------------------------------
@functools.lru_cache(maxsize=None)
def invariant_moduli() -> Derivation:
    r"""‖K1‖^2 and ‖K2‖^2 as trigonometric polynomials of the leg angles, proved for the general layout.

    ‖K1‖^2 = (e^2 / 2) (Sigma + 2 sqrt3 Lambda) and ‖K2‖^2 = (e^2 / 2) (Sigma - 2 sqrt3 Lambda), with
    Lambda = lambda_1 lambda_2 lambda_3, Sigma = lambda_1^2 + lambda_2^2 + lambda_3^2; equivalently
    2 ‖K1‖ = e ‖z1 + eps z2 + eps^2 z3‖ and 2 ‖K2‖ = e ‖z1 + eps^2 z2 + eps z3‖, z_i = e^{2 i theta_i},
    eps = e^{2 pi i / 3}.  Turning the base multiplies K1 and K2 by one unit complex number, reversing a
    leg changes their signs: their moduli depend only on the passive axes as lines, up to a turn.

    Examples
    --------
    >>> D = invariant_moduli()
    >>> D.holds, [s.title for s in D.steps][:2]
    (True, ['turning the base', 'reversing a leg'])
    """
    t0 = time.process_time()
    G = general_layout()
    e = G.edge
    circ = G.circles
    steps = []
    ca, sa = sp.symbols("c_alpha s_alpha", real=True)
    turn = {}
    for c, s in circ:
        turn[c] = c * ca - s * sa
        turn[s] = s * ca + c * sa
    ok = True
    for K in (G.K1, G.K2):
        turned = sp.expand(K.subs(turn, simultaneous=True))
        ok &= all(_zero(p, circles=circ + [(ca, sa)]) for p in _re_im(turned - (ca + sp.I * sa) * K))
    ok &= all(_zero(l.subs(turn, simultaneous=True) - l, circles=[(ca, sa)]) for l in G.lam)
    steps.append(_step(
        "turning the base",
        r"Turning every leg frame by $\alpha$ leaves each $\lambda_i$ unchanged and multiplies $K_1$ and $K_2$ "
        r"by $\mathrm{e}^{\mathrm{i}\alpha}$: their moduli depend on the differences of the leg angles only.",
        r"\theta_i \mapsto \theta_i + \alpha: \quad (K_1, K_2) \mapsto (\mathrm{e}^{\mathrm{i}\alpha} K_1,\; \mathrm{e}^{\mathrm{i}\alpha} K_2)", ok,
        r"reduction modulo $c_i^2 + s_i^2 = 1$, $\cos^2\alpha + \sin^2\alpha = 1$"))
    ok = True
    for i in range(3):
        rev = {G.cos[i]: -G.cos[i], G.sin[i]: -G.sin[i]}
        ok &= all(sp.expand(K.subs(rev, simultaneous=True) + K) == 0 for K in (G.K1, G.K2))
    steps.append(_step(
        "reversing a leg",
        r"Turning one leg frame by $180^\circ$ (the same passive axis, its joints counted the other way) "
        r"changes the signs of $K_1$ and $K_2$: their moduli depend only on the passive axes as lines, "
        r"$z_i = \mathrm{e}^{2\mathrm{i}\theta_i} = (c_i + \mathrm{i} s_i)^2$.",
        r"\theta_i \mapsto \theta_i + 180^\circ: \quad (K_1, K_2) \mapsto (-K_1, -K_2)", ok, "expansion"))
    eps = _epsilon()
    z = G.z
    A1 = z[0] + eps * z[1] + eps**2 * z[2]
    A2 = z[0] + eps**2 * z[1] + eps * z[2]
    N1, N2 = _abs2(G.K1), _abs2(G.K2)
    ok = _zero(4 * N1 - e**2 * _abs2(A1), circ) and _zero(4 * N2 - e**2 * _abs2(A2), circ)
    steps.append(_step(
        "the discrete Fourier coefficients of the axes",
        r"$|K_1|$ and $|K_2|$ are, up to $e/2$, the moduli of the two non-trivial discrete Fourier "
        r"coefficients of the three axes $z_i$ (weighted by the cube roots of unity $1$, $\mathrm{e}^{2\pi\mathrm{i}/3}$, "
        r"$\mathrm{e}^{4\pi\mathrm{i}/3}$):",
        r"\begin{gathered}2|K_1| = e\,\big|z_1 + \mathrm{e}^{2\pi\mathrm{i}/3} z_2 + \mathrm{e}^{4\pi\mathrm{i}/3} z_3\big|, \\ "
        r"2|K_2| = e\,\big|z_1 + \mathrm{e}^{4\pi\mathrm{i}/3} z_2 + \mathrm{e}^{2\pi\mathrm{i}/3} z_3\big|\end{gathered}", ok,
        r"reduction modulo $c_i^2 + s_i^2 = 1$"))
    Sig = sp.expand(sum(l**2 for l in G.lam))
    Lam = sp.expand(G.lam[0] * G.lam[1] * G.lam[2])
    steps.append(_step(
        "their sum",
        r"The sum of the squared moduli is the sum of the squared sines of the angles between the axes:",
        r"|K_1|^2 + |K_2|^2 = e^2\,(\lambda_1^2 + \lambda_2^2 + \lambda_3^2)",
        _zero(N1 + N2 - e**2 * Sig, circ), r"reduction modulo $c_i^2 + s_i^2 = 1$"))
    steps.append(_step(
        "their difference",
        r"The difference is the product of these sines: it vanishes exactly when two passive axes are "
        r"parallel.",
        r"|K_1|^2 - |K_2|^2 = 2\sqrt3\, e^2\, \lambda_1\lambda_2\lambda_3",
        _zero(N1 - N2 - 2 * sp.sqrt(3) * e**2 * Lam, circ), r"reduction modulo $c_i^2 + s_i^2 = 1$"))
    return Derivation(
        "The moduli of the planar invariants",
        r"|K_{1,2}|^2 = \frac{e^2}{2}\Big(\lambda_1^2 + \lambda_2^2 + \lambda_3^2 \pm "
        r"2\sqrt3\,\lambda_1\lambda_2\lambda_3\Big), \qquad \lambda_i = \sin(\theta_k - \theta_j)",
        "every layout: any leg angles, equilateral platform of any edge", tuple(steps),
        time.process_time() - t0, {"Sigma": Sig, "Lambda": Lam, "N1": N1, "N2": N2})


# ---------------------------------------------------------------------------
# The classes: exact conditions on the leg directions
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Line:
    """A line of the layout plane: a2 theta_2 + a3 theta_3 = c (mod 360 degrees), leg 1 at 0."""

    a2: int
    a3: int
    c: Fraction

    def latex(self) -> str:
        """E.g. ``\\theta_3 = \\theta_2 + 180^\\circ``."""
        c = _degrees_latex(self.c)
        if self.a3 == 0:
            return rf"\theta_2 = {c}"
        if self.a2 == 0:
            return rf"\theta_3 = {c}"
        other = r"\theta_2" if self.a2 * self.a3 < 0 else r"-\theta_2"
        return rf"\theta_3 = {other} + {c}" if self.c else rf"\theta_3 = {other}"

    def text(self) -> str:
        """The line in words (degrees), e.g. "θ3 = θ2 + 180°"."""
        return (self.latex().replace(r"\theta_2", "θ2").replace(r"\theta_3", "θ3")
                .replace("^\\circ", "°"))


def _degrees_latex(value) -> str:
    v = Fraction(value)
    return (f"{v.numerator}" if v.denominator == 1 else rf"\tfrac{{{v.numerator}}}{{{v.denominator}}}") + r"^\circ"


def _deg(value) -> str:
    """An angle in degrees for prose (integers without decimals)."""
    v = Fraction(value)
    text = f"{v.numerator}" if v.denominator == 1 else f"{float(v):g}"
    return text.replace("-", "\u2212") + "°"


def _rat(f) -> sp.Rational:
    f = Fraction(f)
    return sp.Rational(f.numerator, f.denominator)


def _wrap(deg) -> Fraction:
    """An angle in degrees as a Fraction in [-180, 180)."""
    v = Fraction(deg) % 360
    return v - 360 if v >= 180 else v


@dataclass(frozen=True)
class ClassLaw:
    """The exact characterisation of one tilt class by the leg directions.

    Attributes
    ----------
    name : str
        One of :data:`CLASS_NAMES`.
    invariant : str
        The condition on the planar invariants, LaTeX (e.g. ``K_2 = 0``).
    condition : str
        The condition on the leg angles, LaTeX.
    meaning : str
        Its geometric meaning, in words (LaTeX inside ``$...$``).
    points : tuple of (Fraction, Fraction)
        The class's isolated points (theta_2, theta_3) of the layout plane (leg 1 at 0), in [-180, 180).
    lines : tuple of Line
        The class's lines in the layout plane (without the points that are not layouts).
    proof : Derivation
    residues : tuple
        For the horizontal classes: theta_2 - theta_1 and theta_3 - theta_1 modulo 180 degrees.
    """

    name: str
    invariant: str
    condition: str
    meaning: str
    points: tuple
    lines: tuple
    proof: Derivation
    residues: tuple = ()


@functools.lru_cache(maxsize=None)
def _zero_set(which: int):
    """The real zeros of K_which (1 or 2) with leg 1 at 0: Groebner pieces and their points.

    Returns (pieces, points): ``pieces`` the reduced lex bases (in s3, c3, s2, c2, r3), ``points`` the
    real points (theta_2, theta_3) in degrees (Fractions in [-180, 180)), with r3 = sqrt(3).
    """
    from .groebner import dimension, split_by_factors
    G = general_layout()
    c2, c3 = G.cos[1:]
    s2, s3 = G.sin[1:]
    K = (G.K1, G.K2)[which - 1]
    K = sp.expand(sp.cancel(K.subs({G.cos[0]: 1, G.sin[0]: 0}) / G.edge).subs(sp.sqrt(3), _R3))
    gens = (s3, c3, s2, c2, _R3)
    polys = list(_re_im(K)) + [c2**2 + s2**2 - 1, c3**2 + s3**2 - 1, _R3**2 - 3]
    pieces = split_by_factors(polys, gens, "lex")
    points = []
    for basis in pieces:
        if dimension(basis, gens) != 0:
            raise ArithmeticError(f"a piece of K_{which} = 0 is not zero-dimensional: {basis}")
        for sol in sp.solve(list(basis), list(gens), dict=True):
            if sol[_R3] != sp.sqrt(3) or not all(v.is_real for v in sol.values()):
                continue
            t2 = sp.nsimplify(sp.atan2(sol[s2], sol[c2]) * 180 / sp.pi)
            t3 = sp.nsimplify(sp.atan2(sol[s3], sol[c3]) * 180 / sp.pi)
            # each point is a zero of K (exact substitution)
            val = K.subs({c2: sol[c2], s2: sol[s2], c3: sol[c3], s3: sol[s3], _R3: sp.sqrt(3)})
            if sp.expand(val) != 0:
                raise ArithmeticError(f"point {sol} is not a zero of K_{which}")
            points.append((_wrap(Fraction(int(t2.p), int(t2.q))), _wrap(Fraction(int(t3.p), int(t3.q)))))
    return tuple(tuple(p) for p in pieces), tuple(sorted(set(points)))


def _is_layout(t2, t3, t1=0) -> bool:
    """Three distinct leg directions (modulo 360 degrees)."""
    return len({Fraction(t) % 360 for t in (t1, t2, t3)}) == 3


def _lambda_zero(t1, t2, t3):
    """For each lambda_i = sin(theta_k - theta_j): whether it vanishes (theta_k = theta_j mod 180)."""
    t = (Fraction(t1), Fraction(t2), Fraction(t3))
    return tuple((t[k] - t[j]) % 180 == 0 for j, k in _PAIRS)


def _sin_sign(deg: Fraction) -> int:
    x = Fraction(deg) % 360
    return 0 if x % 180 == 0 else (1 if x < 180 else -1)


def _lambda_sign(t1, t2, t3) -> int:
    """The sign of Lambda = lambda_1 lambda_2 lambda_3, exactly."""
    t = (Fraction(t1), Fraction(t2), Fraction(t3))
    return _sin_sign(t[2] - t[1]) * _sin_sign(t[0] - t[2]) * _sin_sign(t[1] - t[0])


@functools.lru_cache(maxsize=None)
def _horizontal_law(which: int):
    """Residues (theta_2 - theta_1, theta_3 - theta_1) mod 180 of the layouts with K_which = 0."""
    pieces, points = _zero_set(which)
    layouts = [p for p in points if _is_layout(*p)]
    residues = sorted({(p[0] % 180, p[1] % 180) for p in layouts})
    if len(residues) != 1:
        raise ArithmeticError(f"K_{which} = 0: the layouts {layouts} are not one residue class modulo 180")
    r2, r3 = residues[0]
    full = sorted({(_wrap(r2 + a), _wrap(r3 + b)) for a in (0, 180) for b in (0, 180)})
    return pieces, points, tuple(layouts), (r2, r3), full == sorted(layouts)


def _platform_turn_sense() -> int:
    """+1 when the platform's vertices V_1, V_2, V_3 run counterclockwise (Eqs. (7)-(9)), else -1."""
    V = general_layout().points
    cross = (V[1][0] - V[0][0]) * (V[2][1] - V[0][1]) - (V[1][1] - V[0][1]) * (V[2][0] - V[0][0])
    return 1 if sp.sympify(cross / general_layout().edge**2) > 0 else -1


def _cyclic_steps(r2, r3):
    """theta_2 - theta_1, theta_3 - theta_2, theta_1 - theta_3 modulo 180 for residues (r2, r3)."""
    return tuple(Fraction(x) % 180 for x in (r2, r3 - r2, -r3))


def _horizontal_class_law(which: int) -> ClassLaw:
    t0 = time.process_time()
    name = ("upright horizontal", "flipped horizontal")[which - 1]
    other = 3 - which
    pieces, points, layouts, (r2, r3), complete = _horizontal_law(which)
    steps = []
    x = _tilt_of_moduli()
    target = 1 if which == 1 else -1
    zero_mod = _K1 if which == 1 else _K2
    ok = _rational_zero((x - target) * (_K1 + _K2) - (-2 * zero_mod if target == 1 else 2 * zero_mod))
    ok &= tilt_derivation().holds
    steps.append(_step(
        rf"$R_{{33}} = {target}$ exactly when $K_{which} = 0$",
        rf"By the tilt formula (:func:`tilt_derivation`), $R_{{33}} = {target}$ exactly when $K_{which} = 0$ "
        rf"(then $K_{other} \neq 0$, see below).",
        rf"R_{{33}} {'-' if target == 1 else '+'} 1 = {'-' if target == 1 else ''}"
        rf"\frac{{2|K_{which}|}}{{|K_1| + |K_2|}}",
        ok, "expansion"))
    steps.append(_step(
        "leg 1 at 0",
        r"Turning the base multiplies $K_1, K_2$ by $\mathrm{e}^{\mathrm{i}\alpha}$ (:func:`invariant_moduli`): the zeros of "
        rf"$K_{which}$ are found with $\theta_1 = 0$ and hold for every $\theta_1$ after a turn.",
        rf"K_{which}(\theta_1 + \alpha, \theta_2 + \alpha, \theta_3 + \alpha) = "
        rf"e^{{i\alpha}} K_{which}(\theta_1, \theta_2, \theta_3)",
        invariant_moduli().steps[0].holds, "the first law of :func:`invariant_moduli`"))
    shown = ", ".join(f"$({_deg(a)}, {_deg(b)})$" for a, b in points)
    steps.append(_step(
        rf"the zeros of $K_{which}$",
        rf"The real and imaginary parts of $K_{which}/e$ (with $\theta_1 = 0$), $c_2^2 + s_2^2 - 1$, "
        rf"$c_3^2 + s_3^2 - 1$ and $r^2 - 3$ ($r = \sqrt3$) have a lex Groebner basis that splits by "
        rf"factors into {len(pieces)} zero-dimensional pieces; their real points $(\theta_2, \theta_3)$ "
        rf"are {shown}, each checked by substitution.",
        rf"K_{which} = 0,\; c_2^2 + s_2^2 = c_3^2 + s_3^2 = 1 \iff (\theta_2, \theta_3) \in "
        r"\{" + ", ".join(f"({_degrees_latex(a)}, {_degrees_latex(b)})" for a, b in points) + r"\}",
        len(points) > 0, "Groebner bases split by factors (:func:`ppps.groebner.split_by_factors`), exact solution"))
    dropped = [p for p in points if p not in layouts]
    steps.append(_step(
        "the layouts among them",
        rf"{len(dropped)} of these points have two legs along one direction (not layouts: there all three "
        rf"axes are parallel); the other {len(layouts)} are exactly the points with "
        rf"$\theta_2 \equiv {_degrees_latex(r2)}$ and $\theta_3 \equiv {_degrees_latex(r3)}$ modulo $180^\circ$.",
        rf"\theta_2 - \theta_1 \equiv {_degrees_latex(r2)}, \quad \theta_3 - \theta_1 \equiv {_degrees_latex(r3)} "
        r"\pmod{180^\circ}", complete and all(sum(_lambda_zero(0, *p)) >= 2 for p in dropped),
        "comparison of the finite sets"))
    s12, s23, s31 = _cyclic_steps(r2, r3)
    steps.append(_step(
        "the axes turn by equal steps",
        r"So from each passive axis to the next (legs $1 \to 2 \to 3 \to 1$) the turn is the same, modulo "
        r"$180^\circ$: the three axes meet pairwise at $60^\circ$.",
        rf"\theta_2 - \theta_1 \equiv \theta_3 - \theta_2 \equiv \theta_1 - \theta_3 \equiv {_degrees_latex(s12)} "
        r"\pmod{180^\circ}", s12 == s23 == s31 and s12 in (60, 120), "arithmetic of the residues"))
    lam_values = [sp.nsimplify(sp.prod(sp.sin(sp.pi * _rat(p[k] - p[j]) / 180) for j, k in _PAIRS))
                  for p in [(Fraction(0),) + tuple(q) for q in layouts]]
    steps.append(_step(
        rf"$K_{other}$ does not vanish there",
        rf"At these layouts $\lambda_1\lambda_2\lambda_3 = {sp.latex(lam_values[0])} \neq 0$, so "
        rf"$|K_1| \neq |K_2|$ (:func:`invariant_moduli`) and $K_{other} \neq 0$: the self-motion is horizontal, "
        "not of any tilt.", r"\lambda_1\lambda_2\lambda_3 = " + sp.latex(lam_values[0]),
        len(set(lam_values)) == 1 and lam_values[0] != 0, "exact evaluation"))
    step = s12 if s12 <= 90 else s12 - 180              # the smaller turn from one axis to the next
    sense = "counterclockwise" if step > 0 else "clockwise"
    same = (step > 0) == (_platform_turn_sense() > 0)
    meaning = (rf"The passive axes meet pairwise at $60^\circ$, each turned {sense} by $60^\circ$ from the one "
               rf"before it (legs $1 \to 2 \to 3$), {'the same sense as' if same else 'against'} the order of the "
               "platform's vertices. Why: along a Cardanic motion the common point $O$ of the axes lies on the "
               "rolling circle with the plan views of the vertices (:func:`cardanic_proof`), so the axes, lines "
               "from $O$ to the vertices, meet at the angles inscribed in the plan view of the platform; a "
               "horizontal platform's plan view is the platform itself (upright) or its mirror image "
               "(flipped), an equilateral triangle.")
    derivation = Derivation(
        f"The {name} class", rf"K_{which} = 0 \iff \theta_2 - \theta_1 \equiv {_degrees_latex(r2)},\; "
        rf"\theta_3 - \theta_1 \equiv {_degrees_latex(r3)} \pmod{{180^\circ}}",
        "every layout: three distinct leg directions, any base turn, equilateral platform of any edge",
        tuple(steps), time.process_time() - t0, {"pieces": pieces, "points": points})
    return ClassLaw(name, rf"K_{which} = 0",
                    rf"\theta_2 - \theta_1 \equiv {_degrees_latex(r2)},\ \theta_3 - \theta_1 \equiv "
                    rf"{_degrees_latex(r3)} \pmod{{180^\circ}}", _prose(meaning), tuple(layouts), (), derivation,
                    (r2, r3))


def _vertical_lines():
    """The lines lambda_i = 0 of the layout plane (leg 1 at 0): (Line, is a layout line)."""
    out = []
    for j, k in _PAIRS:
        a = [0, 0, 0]
        a[k] += 1
        a[j] -= 1
        for c in (0, 180):
            # theta_k - theta_j = c; with theta_1 = 0 this is a2 theta_2 + a3 theta_3 = c
            line = Line(a[1], a[2], Fraction(c))
            if line.a3 < 0 or (line.a3 == 0 and line.a2 < 0):
                line = Line(-line.a2, -line.a3, Fraction(-c) % 360)
            out.append((line, c != 0))
    return out


def _vertical_class_law() -> ClassLaw:
    t0 = time.process_time()
    G = general_layout()
    steps = []
    x = _tilt_of_moduli()
    steps.append(_step(
        r"$R_{33} = 0$ exactly when $|K_1| = |K_2|$",
        r"By the tilt formula the platform is vertical exactly when $|K_1| = |K_2|$ ($\neq 0$).",
        r"R_{33} = \frac{|K_2| - |K_1|}{|K_1| + |K_2|}", _rational_zero(x.subs(_K2, _K1)), "expansion"))
    steps.append(_step(
        "the difference of the moduli",
        r"$|K_1|^2 - |K_2|^2 = 2\sqrt3\, e^2 \lambda_1\lambda_2\lambda_3$ (:func:`invariant_moduli`): "
        r"$|K_1| = |K_2|$ exactly when $\lambda_1\lambda_2\lambda_3 = 0$.",
        r"|K_1| = |K_2| \iff \lambda_1\lambda_2\lambda_3 = 0", invariant_moduli().steps[4].holds,
        r"reduction modulo $c_i^2 + s_i^2 = 1$"))
    th = sp.symbols("theta1:4", real=True)
    trig = {}
    for i in range(3):
        trig[G.cos[i]] = sp.cos(th[i])
        trig[G.sin[i]] = sp.sin(th[i])
    ok = all(sp.expand(sp.expand_trig(l.subs(trig) - sp.sin(th[k] - th[j]))) == 0
             for l, (j, k) in zip(G.lam, _PAIRS))
    steps.append(_step(
        "two parallel axes",
        r"$\lambda_i = n_j \times n_k = \sin(\theta_k - \theta_j)$ vanishes exactly when the passive axes of "
        r"legs $j$ and $k$ are parallel; with three distinct leg directions, when the two legs point in "
        r"opposite directions.",
        r"\lambda_i = \sin(\theta_k - \theta_j) = 0 \iff \theta_k = \theta_j + 180^\circ", ok,
        "expansion of the sine of a difference"))
    _, p1 = _zero_set(1)
    _, p2 = _zero_set(2)
    ok = all(_lambda_sign(0, *p) != 0 for p in p1 + p2 if _is_layout(*p))
    steps.append(_step(
        r"$K_1$ and $K_2$ do not vanish there",
        r"At the layouts where $K_1 = 0$ or $K_2 = 0$ (the horizontal classes) $\lambda_1\lambda_2\lambda_3 \neq 0$: "
        r"on $\lambda_1\lambda_2\lambda_3 = 0$ both are non-zero and the self-motions are vertical.",
        r"\lambda_1\lambda_2\lambda_3 = 0 \implies K_1 \neq 0,\ K_2 \neq 0", ok, "exact signs at the finite sets"))
    card = cardanic_proof()
    steps.append(_step(
        "the edge between the two legs is vertical",
        r"The axes of the two opposite legs are parallel and pass through the common point $O$: they are one "
        r"line. The pole of the plan-view motion lies on the normals to that line at both vertices "
        r"(:func:`cardanic_proof`); two normals to one line meet only when they coincide, so the two vertices "
        r"have the same plan view: the platform's edge between them stays vertical.",
        r"\lambda_i = 0 \implies \mathbf C_j - \mathbf C_k \parallel e_z", card.holds, "the pole step of :func:`cardanic_proof`"))
    lines = tuple(line for line, layout in _vertical_lines() if layout)
    meaning = (r"Two of the passive axes are parallel: two legs point in opposite directions. The self-motions "
               r"then have a vertical platform whose edge between those two legs' vertices is vertical.")
    derivation = Derivation(
        "The vertical class", r"R_{33} = 0 \iff \lambda_1\lambda_2\lambda_3 = 0",
        "every layout: three distinct leg directions, equilateral platform of any edge", tuple(steps),
        time.process_time() - t0, {"lines": lines})
    return ClassLaw("vertical", r"|K_1| = |K_2|", r"\sin(\theta_3 - \theta_2)\,\sin(\theta_1 - \theta_3)\,"
                    r"\sin(\theta_2 - \theta_1) = 0", meaning, (), lines, derivation)


def _tilted_class_law(others_hold: bool) -> ClassLaw:
    t0 = time.process_time()
    x = _tilt_of_moduli()
    steps = [
        _step("the rest", r"Every other layout has $K_1 \neq 0$, $K_2 \neq 0$ and $|K_1| \neq |K_2|$: "
              r"$0 < |R_{33}| < 1$.", r"\lambda_1\lambda_2\lambda_3 \neq 0,\ K_1 \neq 0,\ K_2 \neq 0",
              others_hold, "the complement of the three other laws, which hold"),
        _step("which way the platform faces",
              r"$R_{33}$ has the sign of $|K_2|^2 - |K_1|^2 = -2\sqrt3\, e^2\lambda_1\lambda_2\lambda_3$: the "
              r"platform faces down when $\lambda_1\lambda_2\lambda_3 > 0$ and up when it is negative.",
              r"R_{33} = \frac{|K_2|^2 - |K_1|^2}{(|K_1| + |K_2|)^2} = "
              r"-\frac{2\sqrt3\, e^2\lambda_1\lambda_2\lambda_3}{(|K_1| + |K_2|)^2}",
              _rational_zero(x - (_K2**2 - _K1**2) / (_K1 + _K2) ** 2) and invariant_moduli().holds,
              "expansion; :func:`invariant_moduli`"),
        _step("its value", r"The value follows from the leg directions alone (:func:`tilt_derivation`):",
              tilt_derivation().steps[-1].latex, tilt_derivation().steps[-1].holds, "see :func:`tilt_derivation`"),
    ]
    derivation = Derivation(
        "The tilted class", r"0 < |R_{33}| < 1, \qquad \operatorname{sign} R_{33} = "
        r"-\operatorname{sign}(\lambda_1\lambda_2\lambda_3)",
        "every layout: three distinct leg directions, equilateral platform of any edge", tuple(steps),
        time.process_time() - t0)
    meaning = (r"No two passive axes are parallel and the axes are not at $60^\circ$ from each other in equal "
               r"steps. The platform of each real self-motion faces down ($R_{33} < 0$) when "
               r"$\lambda_1\lambda_2\lambda_3 > 0$ and up when $\lambda_1\lambda_2\lambda_3 < 0$.")
    return ClassLaw("tilted", r"K_1 K_2 \neq 0,\ |K_1| \neq |K_2|",
                    r"\lambda_1\lambda_2\lambda_3 \neq 0 \text{ and not horizontal}", meaning, (), (), derivation)


@functools.lru_cache(maxsize=None)
def tilt_class_laws() -> dict:
    r"""The exact characterisation of each tilt class by the leg directions, with its proof.

    - flipped horizontal (R33 = -1): K2 = 0, i.e. theta_2 - theta_1 = theta_3 - theta_2 =
      theta_1 - theta_3 = 120 degrees (mod 180): the axes meet pairwise at 60 degrees, each turned
      clockwise by 60 degrees from the one before it;
    - upright horizontal (R33 = 1): K1 = 0, the same with 60 degrees (counterclockwise turns);
    - vertical (R33 = 0): lambda_1 lambda_2 lambda_3 = 0, two passive axes parallel;
    - tilted: the rest, R33 of the sign of -lambda_1 lambda_2 lambda_3.

    The residues are computed (Groebner bases of K = 0 on the circles of leg directions), not given.

    Returns
    -------
    dict
        ``{name: ClassLaw}`` for the names of :data:`CLASS_NAMES`.

    Examples
    --------
    >>> laws = tilt_class_laws()
    >>> laws["flipped horizontal"].residues, laws["upright horizontal"].residues
    ((Fraction(120, 1), Fraction(60, 1)), (Fraction(60, 1), Fraction(120, 1)))
    >>> [l.text() for l in laws["vertical"].lines]
    ['θ3 = θ2 + 180°', 'θ3 = 180°', 'θ2 = 180°']
    >>> all(l.proof.holds for l in laws.values())
    True
    """
    out = {"flipped horizontal": _horizontal_class_law(2), "upright horizontal": _horizontal_class_law(1),
           "vertical": _vertical_class_law()}
    out["tilted"] = _tilted_class_law(all(law.proof.holds for law in out.values()))
    return out


def _angles(leg_angles_deg):
    out = []
    for a in leg_angles_deg:
        v = sp.nsimplify(a)
        if not v.is_Rational:
            raise ValueError(f"leg angles must be rational numbers of degrees, got {a!r}")
        out.append(Fraction(int(v.p), int(v.q)))
    return tuple(out)


def layout_law(leg_angles_deg) -> dict:
    """The tilt class of a layout by the laws of :func:`tilt_class_laws` (exact arithmetic on its angles).

    Parameters
    ----------
    leg_angles_deg : sequence of three rational numbers of degrees, or a :class:`ppps.Design`

    Returns
    -------
    dict
        ``class`` (one of :data:`CLASS_NAMES`, or ``"not a layout"`` when two legs share a direction),
        ``r33_sign`` (-1, 0 or 1), ``parallel`` (the pairs of legs, numbered from 1, with parallel axes).

    Examples
    --------
    >>> layout_law((0, 120, -120))["class"], layout_law((10, 130, 70))["class"]
    ('flipped horizontal', 'flipped horizontal')
    >>> layout_law((0, 90, -90))["parallel"], layout_law((0, 100, -130))["r33_sign"]
    ([(2, 3)], -1)
    """
    from .design import Design
    if isinstance(leg_angles_deg, Design):
        leg_angles_deg = leg_angles_deg.leg_angles_deg
    t = _angles(leg_angles_deg)
    if len(t) != 3:
        raise ValueError(f"a layout has three leg angles, got {len(t)}")
    laws = tilt_class_laws()
    zeros = _lambda_zero(*t)
    parallel = [tuple(sorted((j + 1, k + 1))) for (j, k), z in zip(_PAIRS, zeros) if z]
    if not _is_layout(t[1], t[2], t[0]):
        return {"class": "not a layout", "r33_sign": 0, "parallel": parallel}
    d2, d3 = (t[1] - t[0]) % 180, (t[2] - t[0]) % 180
    for name in ("flipped horizontal", "upright horizontal"):
        if (d2, d3) == laws[name].residues:
            return {"class": name, "r33_sign": -1 if name.startswith("flipped") else 1, "parallel": parallel}
    if parallel:
        return {"class": "vertical", "r33_sign": 0, "parallel": parallel}
    return {"class": "tilted", "r33_sign": -_lambda_sign(*t), "parallel": parallel}


# ---------------------------------------------------------------------------
# The loci in the layout plane, and the check at every grid point of the map
# ---------------------------------------------------------------------------
def class_loci() -> dict:
    r"""What each class is in the layout plane (leg 1 at 0; theta_2, theta_3 modulo 360 degrees).

    - flipped and upright horizontal: isolated points (four each);
    - vertical: straight lines (theta_3 = theta_2 + 180, theta_3 = 180, theta_2 = 180), each without
      its two points where two legs share a direction;
    - tilted: the open rest of the plane, split by the sign of lambda_1 lambda_2 lambda_3 into the
      layouts whose platform faces down and those whose platform faces up;
    - not layouts (two legs along one direction): the lines theta_2 = 0, theta_3 = 0, theta_3 = theta_2.

    Since the laws depend only on the passive axes as lines (:func:`invariant_moduli`), the map has
    period 180 degrees in theta_2 and in theta_3: the lines that are not layouts are the translates of
    the vertical lines.

    Returns
    -------
    dict
        ``{name: {"kind", "points", "lines"}}`` for the four classes and ``"not a layout"``.

    Examples
    --------
    >>> loci = class_loci()
    >>> loci["flipped horizontal"]["kind"], len(loci["flipped horizontal"]["points"])
    ('isolated points', 4)
    >>> loci["vertical"]["kind"], [l.text() for l in loci["not a layout"]["lines"]]
    ('lines', ['θ3 = θ2', 'θ3 = 0°', 'θ2 = 0°'])
    """
    laws = tilt_class_laws()
    out = {name: {"kind": "isolated points", "points": laws[name].points, "lines": ()}
           for name in ("flipped horizontal", "upright horizontal")}
    out["vertical"] = {"kind": "lines", "points": (), "lines": laws["vertical"].lines}
    out["tilted"] = {"kind": "open region", "points": (), "lines": ()}
    out["not a layout"] = {"kind": "lines", "points": (),
                           "lines": tuple(line for line, layout in _vertical_lines() if not layout)}
    return out


def _grid(step_deg):
    """Grid of the map: (n, D, A) with the grid angles -180 + k h times D as integers A (exact)."""
    h = Fraction(str(float(step_deg))).limit_denominator(10**6)
    n = Fraction(360) / h
    if n.denominator != 1:
        raise ValueError(f"step_deg must divide 360, got {step_deg!r}")
    n = int(n)
    dens = [h.denominator] + [Fraction(r).denominator for law in tilt_class_laws().values() for r in law.residues]
    D = math.lcm(*dens)
    A = np.array([int((-180 + k * h) * D) for k in range(n)], dtype=np.int64)
    return n, D, A


def _law_classes(T2, T3, D, laws):
    """The law's class codes on integer angle arrays (times D): 0 not a layout, 1..4 CLASS_NAMES; and sign."""
    M360, M180 = 360 * D, 180 * D
    T = [np.zeros_like(T2), T2, T3]
    diffs = [T[k] - T[j] for j, k in _PAIRS]
    not_layout = np.zeros(T2.shape, bool)
    parallel = np.zeros(T2.shape, bool)
    sign = np.ones(T2.shape, np.int64)
    for x in diffs:
        not_layout |= (x % M360) == 0
        parallel |= (x % M180) == 0
        sign *= np.where(x % M180 == 0, 0, np.where(x % M360 < M180, 1, -1))
    code = np.full(T2.shape, 4, np.int64)
    code[parallel] = 3
    for c, name in ((1, "flipped horizontal"), (2, "upright horizontal")):
        r2, r3 = laws[name].residues
        hit = ((T2 - int(r2 * D)) % M180 == 0) & ((T3 - int(r3 * D)) % M180 == 0)
        code[hit] = c
    code[not_layout] = 0
    return code, -sign


def _locus_mask(locus, n, D, A, layouts_only=True):
    """The grid points of a locus description (points and lines), as a boolean (n, n) mask (rows theta_3);
    with ``layouts_only`` the points where two legs share a direction are left out."""
    index = {int(a): k for k, a in enumerate(A)}
    mask = np.zeros((n, n), bool)

    def put(t2, t3):
        k2, k3 = index.get(int(_wrap(t2) * D)), index.get(int(_wrap(t3) * D))
        if k2 is not None and k3 is not None and (_is_layout(t2, t3) or not layouts_only):
            mask[k3, k2] = True
    for t2, t3 in locus["points"]:
        if (Fraction(t2) * D).denominator == 1 and (Fraction(t3) * D).denominator == 1:
            put(t2, t3)
    for line in locus["lines"]:
        for a in A:
            t = Fraction(int(a), D)
            if line.a3 == 0:                   # a2 theta_2 = c: theta_2 fixed, theta_3 free
                t2 = line.c / line.a2
                if (t2 * D).denominator == 1:
                    put(t2, t)
            else:
                t3 = (line.c - line.a2 * t) / line.a3
                if (t3 * D).denominator == 1:
                    put(t, t3)
    return mask


def layout_plane_law_check(step_deg: float = 5.0, edge: float = 1.0) -> dict:
    r"""The laws against the map at every grid point of :func:`ppps.atlas.layout_plane_map`, vectorized.

    At each grid point (theta_2, theta_3) the class given by the laws (:func:`tilt_class_laws`,
    exact integer arithmetic on the angles) is compared with :func:`ppps.atlas.tilt_class` of the
    map's R33 (computed from the numeric planar invariants); for tilted layouts the sign of R33 is
    compared with -sign(lambda_1 lambda_2 lambda_3).  The map's ``nan`` points must be exactly the
    points that are not layouts (two legs along one direction, which :class:`ppps.Design` refuses).
    The loci of :func:`class_loci`, enumerated on the grid, must give the same points.

    Returns
    -------
    dict
        ``agree`` (everything agrees), ``points``, ``layouts``, ``not_layouts``, ``nan_are_not_layouts``,
        ``counts_map`` and ``counts_law`` (per class), ``tilted_down``, ``tilted_up``, ``loci_agree``,
        ``disagreements`` (list of (theta_2, theta_3, law, map)), ``not_layouts_reason`` (a sentence for the
        book), ``step_deg``, ``edge``, ``seconds``.

    Examples
    --------
    >>> c = layout_plane_law_check(5.0)
    >>> c["agree"], c["counts_law"]["flipped horizontal"], c["counts_law"]["upright horizontal"]
    (True, 4, 4)
    >>> c["counts_law"]["vertical"], c["not_layouts"], c["layouts"]
    (210, 214, 4970)
    """
    from .atlas import layout_plane_map, tilt_class
    t0 = time.process_time()
    laws = tilt_class_laws()
    the_map = layout_plane_map(step_deg, edge)
    n, D, A = _grid(step_deg)
    T2, T3 = np.meshgrid(A, A)                      # rows theta_3, columns theta_2, as in the map
    code, sign = _law_classes(T2, T3, D, laws)
    names = ("not a layout",) + CLASS_NAMES
    r33 = the_map["r33"]
    map_names = np.array([[tilt_class(float(v)) for v in row] for row in r33])
    map_names = np.where(map_names == "none", "not a layout", map_names)
    law_names = np.array(names, dtype=object)[code]
    same = map_names == law_names
    tilted = code == 4
    sign_ok = np.where(tilted, np.sign(np.nan_to_num(r33)) == sign, True)
    bad = np.argwhere(~(same & sign_ok))
    disagreements = [(float(the_map["theta2"][j]), float(the_map["theta3"][i]), str(law_names[i, j]),
                      str(map_names[i, j])) for i, j in bad]
    loci = class_loci()
    loci_ok = True
    for c, name in enumerate(names):
        if name == "tilted":
            continue
        mask = _locus_mask(loci[name], n, D, A, layouts_only=name != "not a layout")
        loci_ok &= bool(np.array_equal(mask, code == c))
    counts_law = {name: int((code == c).sum()) for c, name in enumerate(names)}
    counts_map = {name: int((map_names == name).sum()) for name in names}
    nan_ok = bool(np.array_equal(np.isnan(r33), code == 0))
    return {
        "agree": not disagreements and loci_ok and nan_ok, "points": int(code.size),
        "layouts": int((code != 0).sum()), "not_layouts": int((code == 0).sum()),
        "nan_are_not_layouts": nan_ok, "counts_map": counts_map, "counts_law": counts_law,
        "tilted_down": int((tilted & (sign < 0)).sum()), "tilted_up": int((tilted & (sign > 0)).sum()),
        "loci_agree": bool(loci_ok), "disagreements": disagreements, "step_deg": float(step_deg),
        "not_layouts_reason": (
            f"{int((code == 0).sum())} grid points have two legs along one direction "
            f"(on the lines {_and('$' + line.latex() + '$' for line in loci['not a layout']['lines'])}): no design has them "
            "(a leg frame would be given twice). The laws depend only on the passive axes as lines, so reversing "
            "one of the two legs puts them on the vertical lines, unless all three axes are then parallel."),
        "edge": float(edge), "seconds": time.process_time() - t0,
    }


# ---------------------------------------------------------------------------
# Every real self-motion is Cardanic
# ---------------------------------------------------------------------------
def _cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


@shared_result
def cardanic_proof() -> Derivation:
    r"""Proof that every real self-motion of every layout is a Cardanic motion (paper, §2.2, Figure 2).

    The robot's part: on a fibre the heights fix the third row of R, so R = Rz(phi) R0 and the plan
    view of the platform moves rigidly in the plane; each vertex's plan view stays on its passive
    axis.  The plane's part, for two vertices on two non-parallel axes through O (directions u_j, u_k,
    sin(theta_k - theta_j) = D ≠ 0), with Delta = A' - B' the plan view of the edge between them in the
    moving plane: every point X' of the moving plane moves as

        X(phi) = O + e^{i phi} (X' - M') + Xi e^{-i phi},   ‖Xi‖ = r = ‖Delta‖ / (2 ‖D‖),

    which is the Cardanic motion: the pole is I = O + 2 Xi e^{-i phi}, the fixed centrode the circle
    of radius 2r about O, the moving centrode the circle of radius r about M' (through the plan views
    of the vertices), rolling inside it; the points of that circle move on diameters of the fixed one
    (elliptic trammel), the others on ellipses.  Each identity is checked by expansion or by reduction
    modulo the circle relations of u_j, u_k and of e^{i phi}.

    Returns
    -------
    Derivation
        ``data``: ``M`` (D M' in the moving plane), ``beta`` (D Xi), the symbols.

    Examples
    --------
    >>> P = cardanic_proof()
    >>> P.holds, len(P.steps)
    (True, 12)
    """
    t0 = time.process_time()
    from .geometry import rotation_matrix
    G = general_layout()
    steps = []
    ok_h, det = _height_identity()
    steps.append(_step(
        "the heights fix the tilt",
        rf"The $z$ equations give $(R_{{31}}, R_{{32}}, z)$ from the heights (determinant ${sp.latex(det)}$), "
        r"so along a fibre the third row of $R$ is constant (its sign $R_{33}$ cannot jump along a connected "
        r"family).", r"\rho_{iz} = R_{31} V_{ix} + R_{32} V_{iy} + z", ok_h, "expansion"))
    R = rotation_matrix(S.quaternion)
    ok = all(_zero(x, quaternion=True) for x in (R * R.T - sp.eye(3)))
    steps.append(_step(
        "a turn about the vertical",
        r"$R$ is orthogonal, so $Q = R R_0^T$ with $R^T e_z = R_0^T e_z$ fixes $e_z$: $Q = R_z(\varphi)$, "
        r"every orientation of the family is $R_z(\varphi) R_0$.", r"R R^T = I \implies R = R_z(\varphi) R_0",
        ok, "reduction modulo $|q|^2 = 1$"))
    C, Sp = sp.symbols("C S", real=True)                       # cos(phi), sin(phi)
    R0 = sp.Matrix(3, 3, list(sp.symbols("r0_1:10", real=True)))
    Vs = sp.Matrix(sp.symbols("V_x V_y V_z", real=True))
    Rz = sp.Matrix([[C, -Sp, 0], [Sp, C, 0], [0, 0, 1]])
    Rot = sp.Matrix([[C, -Sp], [Sp, C]])
    lhs = (Rz * R0 * Vs)[:2, 0]
    ok = (lhs - Rot * (R0 * Vs)[:2, 0]).applyfunc(sp.expand) == sp.zeros(2, 1)
    steps.append(_step(
        "the plan view moves rigidly",
        r"The plan view of a platform point is $p(\varphi) + \mathrm{Rot}(\varphi)\, x'$ with $x'$ the plan view "
        r"of $R_0 V$: a rigid motion of the plane, turning by $\varphi$.",
        r"\big(R_z(\varphi) R_0 V\big)_{xy} = \mathrm{Rot}(\varphi)\,(R_0 V)_{xy}", ok, "expansion"))
    ok = all(sp.expand(G.equations[2 * i] - (S.rho[i + 1]["y"] - (G.n[i][0] * c[0] + G.n[i][1] * c[1]))) == 0
             for i, c in enumerate(R * p + sp.Matrix(S.position) for p in G.points))
    steps.append(_step(
        "each vertex slides on its axis",
        r"The locked joint $\rho_{iy}$ keeps the plan view of $\mathbf C_i$ on the line $n_i \cdot p = \rho_{iy}$ of "
        r"direction $u_i$ (Eqs. (12), (14), (16)).", r"n_i \cdot \mathbf C_i = \rho_{iy}", ok, "expansion"))
    c2, c3 = G.cos[1:]
    s2, s3 = G.sin[1:]
    one = {G.cos[0]: 1, G.sin[0]: 0}
    basis = sp.groebner([sp.expand(l.subs(one)) for l in G.lam] + [c2**2 + s2**2 - 1, c3**2 + s3**2 - 1],
                        s3, c3, s2, c2, order="lex")
    ok = basis.contains(s2) and basis.contains(s3)
    steps.append(_step(
        "two axes are not parallel",
        r"If $\lambda_1 = \lambda_2 = \lambda_3 = 0$ then (leg 1 at 0) $s_2 = s_3 = 0$: the three directions "
        r"would lie in $\{0^\circ, 180^\circ\}$ and two legs would share one. So some pair $(j, k)$ has "
        r"$S_{jk} = \sin(\theta_k - \theta_j) \neq 0$; let $O$ be the point where their axes meet.",
        r"\lambda_1 = \lambda_2 = \lambda_3 = 0 \implies s_2 = s_3 = 0", ok, "Groebner basis"))
    # the plane: two points on two lines through O
    cj, sj, ck, sk = sp.symbols("c_j s_j c_k s_k", real=True)
    dx, dy, ax, ay, Ox, Oy, Xx, Xy = sp.symbols("delta_x delta_y a_x a_y O_x O_y X_x X_y", real=True)
    circ = [(C, Sp), (cj, sj), (ck, sk)]
    uj, uk = sp.Matrix([cj, sj]), sp.Matrix([ck, sk])
    J = sp.Matrix([[0, -1], [1, 0]])
    delta, Ap, O, Xp = sp.Matrix([dx, dy]), sp.Matrix([ax, ay]), sp.Matrix([Ox, Oy]), sp.Matrix([Xx, Xy])
    D = _cross(uj, uk)
    cosD = sp.expand(uj.dot(uk))
    w = Rot * delta
    aD, bD = _cross(w, uk), _cross(w, uj)             # a D and b D
    ok = (aD * uj - bD * uk - D * w).applyfunc(sp.expand) == sp.zeros(2, 1)
    steps.append(_step(
        "the two vertices",
        r"Write the plan views of $\mathbf C_j, \mathbf C_k$ as $\hat{\mathbf C}_j = O + \ell_j u_j$ and $\hat{\mathbf C}_k = O + \ell_k u_k$. Since "
        r"$\hat{\mathbf C}_j - \hat{\mathbf C}_k = \mathrm{Rot}(\varphi)\,\Delta$ with $\Delta$ the (constant) plan view of $\mathbf C_j - \mathbf C_k$ in the "
        r"moving plane, $\ell_j$ and $\ell_k$ are fixed by $\varphi$:",
        r"\begin{gathered}\ell_j = \frac{(\mathrm{Rot}(\varphi)\Delta) \times u_k}{S_{jk}}, \quad \ell_k = "
        r"\frac{(\mathrm{Rot}(\varphi)\Delta) \times u_j}{S_{jk}},\\ \ell_j u_j - \ell_k u_k = "
        r"\mathrm{Rot}(\varphi)\,\Delta\end{gathered}", ok, "expansion"))
    # closed form: X = O + a u_j + Rot (X' - A')
    XD = D * O + aD * uj + D * (Rot * (Xp - Ap))
    MD = D * (Ap - delta / 2) - cosD / 2 * (J * delta)            # D M'
    uju = (cj + sp.I * sj) * (ck + sp.I * sk)
    betaD = sp.expand(uju * (dx - sp.I * dy) / (2 * sp.I))        # D beta
    e_phi = C + sp.I * Sp
    rhs = D * (Ox + sp.I * Oy) + e_phi * (D * (Xx + sp.I * Xy) - (MD[0] + sp.I * MD[1])) + betaD * (C - sp.I * Sp)
    ok = all(_zero(p, circ) for p in _re_im(XD[0] + sp.I * XD[1] - rhs))
    steps.append(_step(
        "the closed form of the motion",
        r"Every point $X'$ of the moving plane moves as a sum of two opposite rotations, with "
        r"$M' = \frac{\hat{\mathbf C}'_j + \hat{\mathbf C}'_k}{2} - \frac{\cot(\theta_k - \theta_j)}{2} J\Delta$ and "
        r"$\Xi = \frac{u_j u_k \bar\Delta}{2\mathrm{i}S_{jk}}$ (complex form, $J$ the quarter turn):",
        r"X(\varphi) = O + \mathrm{e}^{\mathrm{i}\varphi}(X' - M') + \Xi\, \mathrm{e}^{-\mathrm{i}\varphi}", ok,
        "expansion; reduction modulo the circle relations of $u_j, u_k, \\mathrm{e}^{\\mathrm{i}\\varphi}$"))
    ok = _zero(4 * _abs2(betaD) - (dx**2 + dy**2), circ)
    steps.append(_step(
        "the radius",
        r"$|\Xi|$ is the radius of the rolling circle:",
        r"|\Xi| = r = \frac{|\Delta|}{2|\sin(\theta_k - \theta_j)|}",
        ok, "reduction modulo the circle relations"))
    steps.append(_step(
        "a true motion",
        r"$\varphi$ is not constant along a self-motion (else $\mathbf C_j, \mathbf C_k$ would translate along $u_j$ and $u_k$ by one "
        r"vector, zero since $S_{jk} \neq 0$), and $\Delta \neq 0$: else $\Xi = 0$, the motion would be a rotation about "
        r"$O$, and the third vertex, on a circle about $O$ and on a line, would stay at $O$ with the other two, "
        r"which no triangle does.", r"\Xi = 0 \implies |X(\varphi) - O| = |X' - M'|",
        steps[-1].holds and steps[-2].holds, "the closed form"))
    # pole and centrodes
    pD = D * O + aD * uj - D * (Rot * Ap)

    def dphi(e):
        return sp.expand(sp.diff(e, C) * (-Sp) + sp.diff(e, Sp) * C)
    IDm = pD + J * pD.applyfunc(dphi)                              # D I
    fixed = _zero((IDm - D * O).dot(IDm - D * O) - (dx**2 + dy**2), circ)
    pole = all(_zero(p, circ) for p in _re_im((IDm[0] - D * Ox) + sp.I * (IDm[1] - D * Oy)
                                                - 2 * betaD * (C - sp.I * Sp)))
    Im_ = Rot.T * (IDm - pD)                                       # D I'
    moving = _zero(4 * (Im_ - MD).dot(Im_ - MD) - (dx**2 + dy**2), circ)
    steps.append(_step(
        "the centrodes",
        r"The pole (the point at rest) is $I = p + J\,\frac{dp}{d\varphi} = O + 2\Xi \mathrm{e}^{-\mathrm{i}\varphi}$: it runs on "
        r"the circle of radius $2r$ about $O$ (fixed centrode), and in the moving plane on the circle of radius "
        r"$r$ about $M'$ (moving centrode), which rolls inside the fixed one, tangent at $I$: the Cardanic motion.",
        r"|I - O| = 2r, \qquad |I' - M'| = r", fixed and pole and moving,
        "reduction modulo the circle relations"))
    Bp = Ap - delta
    on_circle = all(_zero(4 * (D * P_ - MD).dot(D * P_ - MD) - (dx**2 + dy**2), circ) for P_ in (Ap, Bp))
    Iv, Xv, Ov = sp.Matrix(sp.symbols("I_x I_y", real=True)), sp.Matrix(sp.symbols("x_1 x_2", real=True)), O
    thales = sp.expand((Xv - (Ov + Iv) / 2).dot(Xv - (Ov + Iv) / 2) - (Iv - Ov).dot(Iv - Ov) / 4
                       - (Xv - Ov).dot(Xv - Iv)) == 0
    steps.append(_step(
        "the vertices are on the rolling circle",
        r"$|\hat{\mathbf C}'_j - M'| = |\hat{\mathbf C}'_k - M'| = r$; and the third vertex $\mathbf C_m$ too: its axis passes through $O$ (the "
        r"concurrency $d = 0$ of :func:`tilt_derivation`) and the pole lies on its normal at $\mathbf C_m$, so "
        r"$(\mathbf C_m - O) \cdot (\mathbf C_m - I) = 0$ and $\mathbf C_m$ is on the circle of diameter $OI$, the rolling circle "
        r"(Thales). The rolling circle is the circumcircle of the plan view of the platform.",
        r"|X - \tfrac{O + I}{2}|^2 - \tfrac{|I - O|^2}{4} = (X - O)\cdot(X - I)", on_circle and thales,
        "reduction modulo the circle relations; expansion"))
    rho_, r_, gam, b_, phi = sp.symbols("rho r gamma b varphi", real=True)
    psi = phi + (gam - b_) / 2
    lhs = sp.exp(-sp.I * (gam + b_) / 2) * (rho_ * sp.exp(sp.I * (phi + gam)) + r_ * sp.exp(sp.I * (b_ - phi)))
    rhs = (rho_ + r_) * sp.cos(psi) + sp.I * (rho_ - r_) * sp.sin(psi)
    ok = sp.simplify(sp.expand(sp.expand(lhs) - sp.expand(rhs.rewrite(sp.exp)))) == 0
    steps.append(_step(
        "an elliptic trammel",
        r"With $X' - M' = |X' - M'|\,\mathrm{e}^{\mathrm{i}\Phi}$ and $\Xi = r \mathrm{e}^{\mathrm{i}\Psi}$, the point moves on an ellipse of semi-axes "
        r"$|X' - M'| + r$ and $\big||X' - M'| - r\big|$ about $O$; the points of the rolling circle ($|X' - M'| = r$) move on diameters "
        r"of the fixed circle, of direction $\mathrm{e}^{\mathrm{i}(\Phi + \Psi)/2}$, so two vertices on one line through $O$ "
        r"coincide in plan view, and each vertex slides on its axis.",
        r"\begin{gathered}\mathrm{e}^{-\mathrm{i}\frac{\Phi + \Psi}{2}}\big(X(\varphi) - O\big) = (|X' - M'| + r)\cos\varphi' "
        r"+ \mathrm{i}(|X' - M'| - r)\sin\varphi',\\ \varphi' = \varphi + \tfrac{\Phi - \Psi}{2}\end{gathered}", ok,
        "expansion of exponentials"))
    return Derivation(
        "Every real self-motion is a Cardanic motion",
        r"X(\varphi) = O + \mathrm{e}^{\mathrm{i}\varphi}(X' - M') + \Xi \mathrm{e}^{-\mathrm{i}\varphi}, \qquad |\Xi| = r = "
        r"\frac{|\Delta_{jk}|}{2|\sin(\theta_k - \theta_j)|}, \qquad |I - O| = 2r",
        "every real self-motion of every layout: horizontal passive axes, three distinct leg directions, "
        "equilateral platform of any edge, any tilt", tuple(steps), time.process_time() - t0,
        {"M_times_D": MD, "beta_times_D": betaD, "D": D})


def cardanic_radius(design, component) -> dict:
    """The rolling circle of a real self-motion component, from :func:`cardanic_proof`.

    r = ‖delta_jk‖ / (2 ‖sin(theta_k - theta_j)‖) for a pair (j, k) of legs with non-parallel axes, with
    ‖delta_jk‖^2 = e^2 - (R31 (V_j - V_k)_x + R32 (V_j - V_k)_y)^2 the squared plan view of the edge
    C_j C_k (its vertical extent is fixed by the tilt).  Every such pair must give the same r.

    Returns
    -------
    dict
        ``radius_squared`` (exact, in the design's field, when the component's tilt lies in the field;
        else ``None``), ``radius`` (float), ``pairs`` (the legs used, from 1), ``pairs_agree`` (all pairs
        give one radius, to 25 digits), ``vertical_edges`` (pairs of legs with parallel axes, whose
        edge is vertical: ‖delta‖ = 0).

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.selfmotion import self_motion_conditions
    >>> c = cardanic_radius(paper_design(), self_motion_conditions(paper_design())[0])
    >>> c["radius_squared"], c["pairs_agree"]
    (1/3, True)
    """
    from .design import require_design
    from .geometry import platform_points
    from .selfmotion import _inverse, _substitute
    require_design(design)
    if not component.real:
        raise ValueError("this self-motion component has no real point")
    K = design.field
    g_value = sp.Float(sp.N(K.value, 60), 60)

    def num(x):
        return sp.re(sp.N(sp.sympify(x).subs(K.generator, g_value), 40))
    tilt = [_substitute(t, dict(component.constants)) for t in component.tilt[:2]]
    V = platform_points(design)
    a = design.leg_angles_deg
    pairs, values, vertical, exact = [], [], [], None
    for j, k in ((0, 1), (0, 2), (1, 2)):
        sin_d = K.sin(sp.Rational(a[k]) - sp.Rational(a[j]))
        dv = V[j] - V[k]
        delta2 = design.edge**2 - (tilt[0] * dv[0] + tilt[1] * dv[1]) ** 2
        if abs(num(sin_d)) < 1e-30:
            if abs(num(delta2)) < 1e-25:
                vertical.append((j + 1, k + 1))
            continue
        pairs.append((j + 1, k + 1))
        values.append(num(delta2) / (4 * num(sin_d) ** 2))
        if exact is None and not component.constants:
            d2, s2 = K.reduce(K.to_generator(delta2)), K.reduce(K.to_generator(4 * sin_d**2))
            exact = K.from_generator(K.reduce(d2 * _inverse(s2, K)))
    return {"radius_squared": exact, "radius": float(sp.sqrt(values[0])), "pairs": pairs,
            "pairs_agree": max(values) - min(values) < 1e-25 * max(1, max(values)), "vertical_edges": vertical}


def proved_motion_type(design, component) -> tuple:
    """The type of motion of a real self-motion component by :func:`cardanic_proof` (no sampling).

    The same shape as :func:`ppps.atlas.motion_type`: every real self-motion is a Cardanic motion whose
    vertices slide on their axes (an elliptic trammel), with the radii of :func:`cardanic_radius`.

    Returns
    -------
    (str, dict)
        ``"Cardanic (elliptic trammel)"`` and the evidence: ``fixed_radius``, ``moving_radius``,
        ``ratio`` (2), ``standing`` ("proved"), ``proof`` (the function's name).

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.selfmotion import self_motion_conditions
    >>> kind, ev = proved_motion_type(paper_design(), self_motion_conditions(paper_design())[0])
    >>> kind, ev["ratio"], round(ev["moving_radius"], 12)
    ('Cardanic (elliptic trammel)', 2.0, 0.57735026919)
    """
    proof = cardanic_proof()
    if not proof.holds:
        raise ArithmeticError("the Cardanic proof does not hold")
    c = cardanic_radius(design, component)
    if not c["pairs_agree"]:
        raise ArithmeticError(f"the rolling circle's radius differs between pairs of legs: {c}")
    r = c["radius"]
    return "Cardanic (elliptic trammel)", {"fixed_radius": 2 * r, "moving_radius": r, "ratio": 2.0,
                                           "standing": "proved", "proof": "ppps.laws.cardanic_proof"}


# ---------------------------------------------------------------------------
# Why det A factors as it does
# ---------------------------------------------------------------------------
#: the twist in the order (v_x, v_y, omega_z | v_z, omega_x, omega_y), and the rows (y rows | z rows)
_COLUMNS = (0, 1, 5, 2, 3, 4)
_ROWS = (0, 2, 4, 1, 3, 5)


@shared_result
def det_A_structure() -> Derivation:
    r"""Why det A = (e^3/4) ``|q|^2`` (q1^2 - q2^2 - q3^2 + q4^2) L (paper, Eq. (21)), from the structure of A.

    Each row of A (Eq. (20)) is the line of action of one actuator through its vertex C_i: along n_i
    (the y rows) or vertical (the z rows).  The vertical actuators do not see the planar motions
    (v_x, v_y, omega_z), so, with the twist ordered (v_x, v_y, omega_z | v_z, omega_x, omega_y), A is
    block triangular and det A = det Y det H:

    - det H = -(sqrt3/2) e^2 ``|q|^2`` R33 is minus twice the signed area of the platform's plan view
      (the three vertical lines of action are dependent when the platform is vertical);
    - det Y = -Im(K1 conj(mu) + K2 conj(eta)) is zero when the three horizontal lines of action (the normals
      to the passive axes at the vertices, in plan view) meet in one point; it is the derivative, along a
      turn about the vertical, of the one equation Re(K1 conj(mu) + K2 conj(eta)) = d left by the direct
      kinematics (:func:`tilt_derivation`).

    Checked for the general layout against :func:`ppps.singularity.general_parallel_singularity`.

    Returns
    -------
    Derivation
        ``data``: ``Y``, ``H`` (the blocks), ``columns``, ``rows`` (the orders), ``sign``.

    Examples
    --------
    >>> D = det_A_structure()
    >>> D.holds, D.data["sign"], sp.factor(D.data["H"].det())
    (True, 1, -sqrt(3)*e**2*(q1**2 - q2**2 - q3**2 + q4**2)*(q1**2 + q2**2 + q3**2 + q4**2)/2)
    """
    from sympy.combinatorics import Permutation
    from .geometry import rotation_matrix
    from .singularity import general_parallel_singularity, jacobians_of, quaternion_rate_matrix
    t0 = time.process_time()
    G = general_layout()
    GS = general_parallel_singularity()
    e = G.edge
    q = S.quaternion
    q1, q2, q3, q4 = q
    norm = q1**2 + q2**2 + q3**2 + q4**2
    R = rotation_matrix(q)
    Rh = (R + (1 - norm) * sp.eye(3)).applyfunc(sp.expand)        # the homogeneous form of Eq. (10)
    A, _ = jacobians_of(G.equations)
    steps = []
    ez = sp.Matrix([0, 0, 1])
    rows = []
    w = [Rh * V for V in G.points]
    for i in range(3):
        n = sp.Matrix([G.n[i][0], G.n[i][1], 0])
        rows.append(-sp.Matrix([list(n) + list(w[i].cross(n))]))
        rows.append(-sp.Matrix([list(ez) + list(w[i].cross(ez))]))
    Ap = sp.Matrix.vstack(*rows)
    ok = (A - Ap).applyfunc(sp.expand) == sp.zeros(6, 6)
    ok &= (sp.Matrix([list(q)]) * quaternion_rate_matrix(q)).applyfunc(sp.expand) == sp.zeros(1, 3)
    steps.append(_step(
        "a row per actuator",
        r"Each row of $\mathbf A$ is, up to sign, the line of action of one actuator force through its vertex: "
        r"$(n_i, \hat w_i \times n_i)$ for the horizontal actuator and $(e_z, \hat w_i \times e_z)$ for the "
        r"vertical one ($e_z$ the vertical unit vector), $\hat w_i = \hat{\mathbf R} \mathbf V_i$ with "
        r"$\hat{\mathbf R} = \mathbf R + (1 - |q|^2)\,\mathbf 1$ (Eq. (10) made homogeneous; "
        r"the same $\mathbf A$, since $q^T \mathbf E(q) = 0$).",
        r"\mathbf A = -\begin{pmatrix} n_i^T & (\hat w_i \times n_i)^T \\ e_z^T & (\hat w_i \times e_z)^T "
        r"\end{pmatrix}_{i = 1, 2, 3}",
        ok, "expansion"))
    P = A.extract(list(_ROWS), list(_COLUMNS))
    sign = Permutation(list(_ROWS)).signature() * Permutation(list(_COLUMNS)).signature()
    Y, Z, H = P[:3, :3], P[:3, 3:], P[3:, 3:]
    ok = P[3:, :3].applyfunc(sp.expand) == sp.zeros(3, 3)
    steps.append(_step(
        "the vertical actuators do not see planar motions",
        r"A horizontal translation or a turn about the vertical $(v_x, v_y, \omega_z)$ leaves every height "
        r"unchanged: ordering the twist $(v_x, v_y, \omega_z \mid v_z, \omega_x, \omega_y)$ and the rows "
        r"with the horizontal actuators first, the lower left block of $\mathbf A$ is zero ($\mathbf Z$, the "
        r"upper right block, does not enter the determinant).",
        r"\mathbf A \sim \begin{pmatrix} \mathbf Y & \mathbf Z \\ 0 & \mathbf H \end{pmatrix}", ok, "expansion"))
    dY, dH = sp.expand(Y.det()), sp.expand(H.det())
    ok = sp.expand(sign * dY * dH - GS.determinant) == 0
    steps.append(_step(
        r"$\det\mathbf A = \det\mathbf Y \det\mathbf H$",
        rf"The permutations have sign ${sign}$; the product of the two $3 \times 3$ determinants is "
        r"$\det\mathbf A$ of :func:`ppps.singularity.general_parallel_singularity`.",
        r"\det\mathbf A = \det\mathbf Y \cdot \det\mathbf H", ok, "expansion"))
    area2 = sp.Matrix([[1, wi[0], wi[1]] for wi in w]).det()
    R33h = q1**2 - q2**2 - q3**2 + q4**2
    ok = sp.expand(dH + area2) == 0
    ok &= sp.expand(dH + sp.sqrt(3) / 2 * e**2 * norm * R33h) == 0
    ok &= sp.expand(Rh[2, 2] - R33h) == 0 and _zero(R[2, 2] - R33h, quaternion=True)
    steps.append(_step(
        r"$\det\mathbf H$: the plan view of the platform",
        r"$\mathbf H$ has the rows $-(1, \hat w_{iy}, -\hat w_{ix})$: $\det\mathbf H$ is minus twice the signed area of the plan "
        r"view of the platform, the area $\frac{\sqrt3}{4}e^2$ times $R_{33}$ (the plan view of a plane figure "
        r"shrinks by the cosine of its tilt). Here $q_1^2 - q_2^2 - q_3^2 + q_4^2$ is $\hat R_{33}$, the "
        r"homogeneous form of $R_{33} = 2q_1^2 + 2q_4^2 - 1$ (Eq. (10)); it vanishes when the platform is "
        r"vertical, the three vertical lines of action then lying in its plane.",
        r"\det\mathbf H = -\det\begin{pmatrix} 1 & \hat w_{ix} & \hat w_{iy} \end{pmatrix}_i = "
        r"-\frac{\sqrt3}{2}\, e^2\, |q|^2 \,(q_1^2 - q_2^2 - q_3^2 + q_4^2)", ok,
        "expansion; reduction modulo $|q|^2 = 1$"))
    m = [_cross((w[i][0], w[i][1]), G.n[i]) for i in range(3)]
    ok = sp.expand(dY + sum(l * mi for l, mi in zip(G.lam, m))) == 0
    steps.append(_step(
        r"$\det\mathbf Y$: the horizontal lines of action",
        r"$\mathbf Y$ has the rows $-(n_{ix}, n_{iy}, \hat w_i \times n_i)$, the plan-view lines through the vertices "
        r"normal to the passive axes; expanding along the last column gives the weights $\lambda_i$ "
        r"of :func:`tilt_derivation`. $\det\mathbf Y = 0$ exactly when the three lines meet in one point (or are "
        r"parallel): the platform can then turn about the vertical through it with every actuator locked, "
        r"to first order.", r"\det\mathbf Y = -\sum_i \lambda_i\, (\hat w_i \times n_i)", ok, "expansion"))
    Q = _re_im(G.K1 * _conj(G.mu) + G.K2 * _conj(G.eta))
    ok = sp.expand(sum(l * mi for l, mi in zip(G.lam, m)) - Q[1]) == 0
    steps.append(_step(
        r"$\det\mathbf Y$ in the planar invariants",
        r"With $\hat w_i = \mu v_i + \eta \bar v_i$ (exactly, for the homogeneous $\hat R$) and "
        r"$\hat w \times n = \operatorname{Im}(\bar{\hat w}\, \nu)$:",
        r"\det\mathbf Y = -\operatorname{Im}\big(K_1 \bar\mu + K_2 \bar\eta\big)", ok, "expansion"))
    a, b, C, Sp = sp.symbols("a b C S", real=True)
    f = a * C + b * Sp                                   # Re(e^{-i phi}(a + ib))
    df = sp.diff(f, C) * (-Sp) + sp.diff(f, Sp) * C
    ok = sp.expand(df - _re_im((C - sp.I * Sp) * (a + sp.I * b))[1]) == 0
    steps.append(_step(
        r"$\det\mathbf Y$ and the direct kinematics",
        r"On the orientations $R_z(\varphi) R_0$ of a fibre, $\operatorname{Im}(K_1\bar\mu + K_2\bar\eta) = "
        r"\operatorname{Im}(\mathrm{e}^{-\mathrm{i}\varphi}(a + \mathrm{i}b))$ is the derivative in $\varphi$ of the direct kinematics' "
        r"one equation $a\cos\varphi + b\sin\varphi = d$: $\det\mathbf Y$ vanishes where that equation has a double "
        r"root, where two assembly modes meet, and all along a self-motion.",
        r"\frac{d}{d\varphi}\operatorname{Re}\big(\mathrm{e}^{-\mathrm{i}\varphi}(a + \mathrm{i}b)\big) = "
        r"\operatorname{Im}\big(\mathrm{e}^{-\mathrm{i}\varphi}(a + \mathrm{i}b)\big)", ok, "expansion"))
    L = GS.layout_factor
    ok = sp.expand(L - 2 * sp.sqrt(3) / e * Q[1]) == 0
    PL = sp.Poly(L, *q)
    X1, Y1 = PL.coeff_monomial(q1**2) / sp.sqrt(3), PL.coeff_monomial(q1 * q4) / (2 * sp.sqrt(3))
    X2, Y2 = -PL.coeff_monomial(q2**2) / sp.sqrt(3), -PL.coeff_monomial(q2 * q3) / (2 * sp.sqrt(3))
    k1 = sp.expand(-2 * sp.I / e * G.K1)
    k2 = sp.expand(2 * sp.I / e * G.K2)
    ok &= all(sp.expand(x - y) == 0 for x, y in zip((X1, Y1, X2, Y2), _re_im(k1) + _re_im(k2)))
    steps.append(_step(
        "the layout factor",
        r"The layout factor $L$, what is left of $\det\mathbf A$ besides $|q|^2 \hat R_{33}$ (for the Delta base a "
        r"constant multiple of the factors $(q_1 - q_4)(q_1 + q_4)$ of Eq. (21)), is $\det\mathbf Y$ up to the "
        r"constant $-e/(2\sqrt3)$; its coefficients "
        r"$\kappa_1 = X_1 + \mathrm{i}Y_1$, $\kappa_2 = X_2 + \mathrm{i}Y_2$ (:func:`ppps.singularity.layout_coefficients`) are "
        r"the planar invariants turned by a quarter turn: $|\kappa_{1,2}| = 2|K_{1,2}|/e$.",
        r"L = \frac{2\sqrt3}{e}\operatorname{Im}\big(K_1\bar\mu + K_2\bar\eta\big), \qquad "
        r"\kappa_1 = -\frac{2\mathrm{i}}{e} K_1, \quad \kappa_2 = \frac{2\mathrm{i}}{e} K_2", ok, "expansion"))
    ok = (sp.expand(GS.constant - e**3 / 4) == 0 and len(GS.common) == 1
          and sp.expand(GS.common[0] - R33h) == 0
          and sp.expand(GS.determinant - e**3 / 4 * norm * R33h * L) == 0)
    steps.append(_step(
        "the constant",
        r"Together: $\det\mathbf A = \det\mathbf Y \det\mathbf H = \frac{\sqrt3}{2} e^2 |q|^2 \hat R_{33}\, "
        r"\operatorname{Im}(K_1\bar\mu + K_2\bar\eta)$, that is $\frac{e^3}{4}|q|^2\hat R_{33} L$; for the Delta base "
        r"this is Eq. (21) up to the constant factor the print leaves out.",
        r"\det\mathbf A = \frac{e^3}{4}\, |q|^2\, (q_1^2 - q_2^2 - q_3^2 + q_4^2)\, L", ok, "expansion"))
    return Derivation(
        "Why det A factors", r"\det\mathbf A = \det\mathbf Y \cdot \det\mathbf H = \frac{e^3}{4}\,|q|^2\, \hat R_{33}\, L",
        "every layout: horizontal passive axes, any leg angles, equilateral platform of any edge",
        tuple(steps), time.process_time() - t0,
        {"Y": Y, "H": H, "Z": Z, "H_constant": sp.factor(sp.cancel(dH / (norm * R33h))),
         "columns": ("v_x", "v_y", "omega_z", "v_z", "omega_x", "omega_y"),
         "rows": ("leg 1 y", "leg 2 y", "leg 3 y", "leg 1 z", "leg 2 z", "leg 3 z"), "sign": sign})


# ---------------------------------------------------------------------------
# Findings
# ---------------------------------------------------------------------------
_SCOPE = ("every layout of the 3-PPPS: horizontal passive axes, three distinct leg directions (any angles), "
          "equilateral platform of any edge")


def _points_text(points) -> str:
    return ", ".join(f"({_deg(a)}, {_deg(b)})" for a, b in points)


def _and(words) -> str:
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def law_findings(step_deg: float = 5.0) -> list:
    r"""The laws as :class:`ppps.findings.Finding` objects (all "proved"), with the map's checks.

    One finding per class characterisation, one for the moduli of K1, K2, one for the Cardanic motion,
    one for the tilt formula and one for the structure of det A.  The grid checks of
    :func:`layout_plane_law_check` (at ``step_deg``) go into ``checks``.

    Examples
    --------
    >>> fs = law_findings()
    >>> [f.id for f in fs][:3]
    ['law-flipped-horizontal', 'law-upright-horizontal', 'law-vertical']
    >>> {f.standing for f in fs}
    {'proved'}
    """
    from .atlas import motion_type
    from .design import Design, paper_design
    from .findings import Finding
    from .selfmotion import self_motion_conditions
    laws = tilt_class_laws()
    for d in [law.proof for law in laws.values()] + [invariant_moduli(), tilt_derivation(), cardanic_proof(),
                                                     det_A_structure()]:
        if not d.holds:
            raise ArithmeticError(f"{d.title}: a step does not hold: {[s.title for s in d.steps if not s.holds]}")
    grid = layout_plane_law_check(step_deg)
    if not grid["agree"]:
        raise ArithmeticError(f"the laws disagree with the map: {grid['disagreements'][:5]}")
    counts = grid["counts_law"]
    step = f"{step_deg:g}°"
    grid_check = (f"agrees with the tilt class of the map at every one of the {grid['layouts']} layouts of the "
                  f"{step} grid (the grid's other {grid['not_layouts']} points have two legs along one direction, "
                  "which no design has)")
    out = []
    for name, which in (("flipped horizontal", 2), ("upright horizontal", 1)):
        law = laws[name]
        r2, r3 = law.residues
        s12 = _cyclic_steps(r2, r3)[0]
        turn = s12 if s12 <= 90 else s12 - 180
        sense = "counterclockwise" if turn > 0 else "clockwise"
        same = (turn > 0) == (_platform_turn_sense() > 0)
        r33 = -1 if which == 2 else 1
        out.append(Finding(
            id=f"law-{name.replace(' ', '-')}",
            statement=(f"A layout has {'an' if name[0] in 'aeiou' else 'a'} {name} self-motion "
                       f"($R_{{33}} = {r33}$) exactly when $K_{which} = 0$, that is "
                       f"when $\\theta_2 - \\theta_1 \\equiv {_degrees_latex(r2)}$ and $\\theta_3 - \\theta_1 \\equiv "
                       f"{_degrees_latex(r3)}$ modulo $180^\\circ$: the passive axes meet pairwise at 60°, each turned "
                       f"{sense} by 60° from the one before it, {'in the same sense as' if same else 'against'} the "
                       f"order of the platform's vertices. In the layout plane (leg 1 at 0°) these are "
                       f"{len(law.points)} isolated points $(\\theta_2, \\theta_3)$ = {_points_text(law.points)}; "
                       f"{counts[name]} of them lie on the {step} grid."),
            scope=_SCOPE, standing="proved",
            method=(f"exact zeros of $K_{which}$ on the circles of leg directions: lex Groebner bases split by factors, "
                    "after turning the base so that leg 1 is at 0"),
            function="ppps.laws.tilt_class_laws", checks=(grid_check,)))
    vert = laws["vertical"]
    out.append(Finding(
        id="law-vertical",
        statement=("A layout's real self-motions are vertical ($R_{33} = 0$) exactly when two of its passive axes are "
                   "parallel, $\\lambda_1\\lambda_2\\lambda_3 = 0$, i.e. two legs point in opposite directions; the "
                   "platform's edge between those two legs' vertices then stays vertical. In the layout plane the "
                   f"class is the {len(vert.lines)} straight lines {_and('$' + l.latex() + '$' for l in vert.lines)}, each without "
                   f"its two points where two legs share a direction: {counts['vertical']} points of the {step} grid."),
        scope=_SCOPE, standing="proved",
        method=("$|K_1|^2 - |K_2|^2 = 2\\sqrt3\\, e^2\\lambda_1\\lambda_2\\lambda_3$ for the general layout, and the "
                "pole of the Cardanic motion"),
        function="ppps.laws.tilt_class_laws", checks=(grid_check,)))
    out.append(Finding(
        id="law-tilted",
        statement=("Every other layout's real self-motions are tilted, at "
                   "$\\frac{2R_{33}}{1 + R_{33}^2} = -\\frac{2\\sqrt3\\,\\lambda_1\\lambda_2\\lambda_3}"
                   "{\\lambda_1^2 + \\lambda_2^2 + \\lambda_3^2}$ with $\\lambda_i = \\sin(\\theta_k - \\theta_j)$, "
                   "whatever the edge: the platform faces down where $\\lambda_1\\lambda_2\\lambda_3 > 0$ and up where "
                   "it is negative. They fill the open rest of the layout plane, where the level sets of $R_{33}$ are "
                   f"curves: {counts['tilted']} points of the {step} grid, {grid['tilted_down']} facing down and "
                   f"{grid['tilted_up']} up."),
        scope=_SCOPE, standing="proved", method="the tilt formula and the moduli of $K_1$, $K_2$ for the general layout",
        function="ppps.laws.tilt_class_laws",
        checks=(grid_check + "; the sign of $R_{33}$ agrees at every tilted grid point",)))
    moduli = invariant_moduli()
    out.append(Finding(
        id="law-invariant-moduli",
        statement=("For every layout $|K_1|^2 = \\frac{e^2}{2}(\\lambda_1^2 + \\lambda_2^2 + \\lambda_3^2 + "
                   "2\\sqrt3\\,\\lambda_1\\lambda_2\\lambda_3)$ and $|K_2|^2 = \\frac{e^2}{2}(\\lambda_1^2 + "
                   "\\lambda_2^2 + \\lambda_3^2 - 2\\sqrt3\\,\\lambda_1\\lambda_2\\lambda_3)$, with "
                   "$\\lambda_i = \\sin(\\theta_k - \\theta_j)$: the planar invariants depend only on the passive axes as "
                   "lines, their moduli are those of the discrete Fourier coefficients "
                   "$z_1 + \\mathrm{e}^{2\\pi\\mathrm{i}/3} z_2 + \\mathrm{e}^{4\\pi\\mathrm{i}/3} z_3$ and "
                   "$z_1 + \\mathrm{e}^{4\\pi\\mathrm{i}/3} z_2 + \\mathrm{e}^{2\\pi\\mathrm{i}/3} z_3$ of "
                   "the axes $z_i = \\mathrm{e}^{2\\mathrm{i}\\theta_i}$ (times $e/2$), and they are equal exactly when two axes are parallel."),
        scope="every layout: any leg angles, equilateral platform of any edge", standing="proved",
        method="reduction modulo $c_i^2 + s_i^2 = 1$ of the general layout's invariants",
        function="ppps.laws.invariant_moduli", checks=(grid_check,)))
    card = cardanic_proof()
    checks = []
    for design in (paper_design(), Design(leg_angles_deg=(0, 100, -130))):
        component = next(c for c in self_motion_conditions(design) if c.real)
        exact = cardanic_radius(design, component)
        _, sampled = motion_type(design, component)
        digits = int(-math.log10(max(abs(sampled["moving_radius"] / exact["radius"] - 1), 1e-15)))
        t2, t3 = (_deg(x) for x in _angles(design.leg_angles_deg)[1:])
        r2 = (f"$r^2 = {sp.latex(exact['radius_squared'])}$" if exact["radius_squared"] is not None and sp.count_ops(exact["radius_squared"]) < 12
              else f"$r = {exact['radius']:.6f}$")
        checks.append(f"legs at 0°, {t2}, {t3} ({component.branch} self-motion): {r2}, the same from every pair of "
                      f"non-parallel axes, and the centrode circles fitted to a sampled family agree with it to "
                      f"{digits} digits")
    out.append(Finding(
        id="cardanic-every-self-motion",
        statement=("Every real self-motion of every layout is a Cardanic motion of the platform's plan view: each "
                   "point moves as $X(\\varphi) = O + \\mathrm{e}^{\\mathrm{i}\\varphi}(X' - M') + \\Xi \\mathrm{e}^{-\\mathrm{i}\\varphi}$, a circle of radius "
                   "$r = |\\Delta_{jk}|/(2|\\sin(\\theta_k - \\theta_j)|)$ (the plan view's circumcircle) rolling inside "
                   "the circle of radius $2r$ about the common point $O$ of the passive axes, and each vertex slides on "
                   "its axis: an elliptic trammel, for every tilt."),
        scope="every real self-motion of every layout (flipped, upright, vertical and tilted)", standing="proved",
        method=f"{len(card.steps)} exact steps, each checked by expansion, reduction modulo circle relations or a Groebner basis",
        function="ppps.laws.cardanic_proof", checks=tuple(checks)))
    tilt = tilt_derivation()
    out.append(Finding(
        id="tilt-formula",
        statement=(f"On every real self-motion ${tilt.result}$: weighting the horizontal equations by $\\lambda_i$ "
                   "removes the position and leaves $\\operatorname{Re}(K_1\\bar\\mu + K_2\\bar\\eta) = d$, which holds "
                   "along a turn about the vertical only if $K_1\\bar\\mu_0 + K_2\\bar\\eta_0 = 0$; its moduli, with "
                   "$|\\mu| + |\\eta| = 1$ and $R_{33} = |\\mu| - |\\eta|$, give the tilt."),
        scope=_SCOPE, standing="proved", method=f"{len(tilt.steps)} identities of the general layout, each checked exactly",
        function="ppps.laws.tilt_derivation", checks=(grid_check,)))
    det = det_A_structure()
    out.append(Finding(
        id="det-A-structure",
        statement=("For every layout $\\det\\mathbf A = \\det\\mathbf Y \\cdot \\det\\mathbf H$: the vertical actuators do not see the planar "
                   "motions $(v_x, v_y, \\omega_z)$, so $\\mathbf A$ is block triangular; $\\det\\mathbf H = "
                   f"{sp.latex(det.data['H_constant'])}\\,|q|^2 (q_1^2 - q_2^2 - q_3^2 + q_4^2)$ "
                   "is minus twice the signed area of the platform's plan "
                   "view, zero when the platform is vertical, and $\\det\\mathbf Y = -\\operatorname{Im}(K_1\\bar\\mu + "
                   "K_2\\bar\\eta)$, zero when the normals to the passive axes at the vertices meet in one point; hence "
                   f"${det.result}$ with $L = \\frac{{2\\sqrt3}}{{e}}\\operatorname{{Im}}(K_1\\bar\\mu + K_2\\bar\\eta)$."),
        scope="every layout: horizontal passive axes, any leg angles, equilateral platform of any edge",
        standing="proved", method=f"{len(det.steps)} identities of the general layout, each checked by expansion",
        function="ppps.laws.det_A_structure",
        checks=(r"the product of the blocks equals the general $\det\mathbf A$ of chapter 3",)))
    return out
