r"""Aspects: the connected components of the non-singular poses, for every layout.

An *aspect* is a maximal connected set of poses free of parallel singularity (D. Chablat and
P. Wenger, "Working modes and aspects in fully parallel manipulators", ICRA 1998,
arXiv:0707.2006).  The 3-PPPS has one inverse-kinematic solution per pose (one working mode) and
det B never vanishes (paper, section 3), and det A depends on the orientation only (Eq. (21)), so
the aspects are R^3 times the connected components of the non-singular orientations, q and -q
identified (the real projective space RP^3).

The theorem (every layout)
--------------------------
By :func:`ppps.singularity.general_parallel_singularity` and :func:`general_uniqueness_identity`,
on unit quaternions

    det A = (e^3 / 4) R33 L,    R33 = ‖z1‖^2 - ‖z2‖^2,    L = (2 sqrt(3) / e) D,
    D = Im(K_1 conj(z1^2) + K_2 conj(z2^2)),

with z1 = q1 + i q4, z2 = q2 + i q3, e the platform's edge and K_1, K_2 the layout's planar
invariants (:func:`ppps.selfmotion.planar_invariants`).  R33 and D are quadratic forms, so their
signs are well defined on RP^3.

*Count.*  On the side R33 > 0 (z1 ≠ 0), q -> (w, zeta) = (z1^2 / ‖z1‖^2, z2 / z1) maps the
orientations (q ~ -q) homeomorphically onto a circle times the open unit disc, and there

    D = -‖z1‖^2 Im(w h(zeta)),    h(zeta) = conj(K_1) + conj(K_2) zeta^2.

h vanishes at no more than two points Z of the disc when (K_1, K_2) ≠ 0, which holds for
every layout: with V_1 = 0, K_1 = K_2 = 0 would need lambda_2 = lambda_3 = 0 (as conj(V_2) / V_2
≠ conj(V_3) / V_3), i.e. all three legs along one line, which three distinct leg directions
exclude; so det A never vanishes identically.  Over every zeta
outside Z the sign of D is that of -sin(u + arg h(zeta)) on the circle w = e^{iu}: one open arc
of each sign.  So {D > 0} is a bundle of arcs over the connected set "disc minus Z", hence
connected, and so is {D < 0}.  The side R33 < 0 is the same with z1 and z2 exchanged
(zeta' = z1 / z2, h'(zeta') = conj(K_1) zeta'^2 + conj(K_2)).  Hence exactly **four aspects**,
the four sign patterns of (R33, D), each connected.  The circles over Z, on which D vanishes for
every w, are the orientations of the self-motions of that side (each aspect of the side winds
around them).  :func:`aspect_path` builds the path of this argument between two orientations.

*No two assembly modes of one actuation share an aspect.*  On one tilt branch of the direct
kinematics (:func:`ppps.dkm.tilt_equation_coefficients`) the orientations are Rz(phi) R0, so
z1^2 and z2^2 turn by e^{i phi}, and the modes are the roots of Re(e^{-i phi}(a + ib)) = d with
a + ib = K_1 conj(z1^2) + K_2 conj(z2^2) at R0.  D is the derivative in phi of the left side,
which has opposite signs at its two simple roots; modes on the two branches have opposite signs
of R33.  So every aspect is a uniqueness domain, and no non-singular assembly-mode change (the
behaviour of the 3-RPR studied by Zein, Wenger and Chablat) is possible.

*Self-motions.*  Along a self-motion a = b = d = 0, so D = 0: its postures are singular.  A
self-motion with tilt R33 = r ≠ 0 borders exactly the two aspects of its side (D is an
indefinite form, so it takes both signs near each of its zeros); a vertical one (r = 0) borders
all four (the map (R33, D) is a submersion at all its postures but two,
:func:`vertical_transversality`).  A point of the closure of an aspect is reached by a path
inside the aspect (curve selection lemma for semialgebraic sets), so a robot assembled as in
Figure 1 can arrive at a self-motion without crossing a parallel singularity on the way exactly
when the self-motion borders Figure 1's aspect.

Each design's numbers are checked exactly in its number field (:attr:`Aspects.certificate`); a
union-find on a grid of S^3 with exhibited paths (:func:`grid_components`), perturbations around
the self-motions and random actuations (:attr:`Aspects.sharing`) check the results numerically.

Examples
--------
>>> from ppps import paper_design
>>> a = aspects(paper_design())
>>> a.count, a.standing, a.home
(4, 'proved', 1)
>>> [s.borders for s in a.self_motions], a.reachable
([(3, 4)], False)
"""
from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, require_design
from .findings import Finding
from .memo import shared_result

__all__ = ["Aspect", "Aspects", "SelfMotionBorder", "aspects", "aspect_findings", "aspect_pieces", "aspect_path",
           "path_stays", "general_uniqueness_identity", "vertical_transversality", "grid_components", "hopf_grid",
           "home_reaches_self_motion", "figure_1_reach_law", "figure_1_layout_factor", "reach_finding",
           "ASPECT_TOLERANCE", "GRID_RESOLUTION"]

#: a piece (R33 or the layout factor) below this, relative to its largest coefficient, counts as zero
ASPECT_TOLERANCE = 1e-9
#: the default Hopf grid of :func:`grid_components`: points in (beta, alpha, gamma)
GRID_RESOLUTION = (32, 64, 64)
#: the sign patterns (R33, det A) of aspects 1, 2, 3, 4
_PATTERNS = ((1, 1), (1, -1), (-1, 1), (-1, -1))


# ---------------------------------------------------------------------------
# General lemmas (a symbolic layout), computed once
# ---------------------------------------------------------------------------
def _laurent(expr, thetas, ws):
    """A trigonometric polynomial in ``thetas`` as a Laurent polynomial in w_k = e^{i theta_k}."""
    e = sp.expand_trig(sp.expand(sp.sympify(expr)))
    e = e.subs({**{sp.cos(t): (w + 1 / w) / 2 for t, w in zip(thetas, ws)},
                **{sp.sin(t): (w - 1 / w) / (2 * sp.I) for t, w in zip(thetas, ws)}})
    e = e.subs({sp.exp(sp.I * t): w for t, w in zip(thetas, ws)})
    return sp.expand(e)


@shared_result
def general_uniqueness_identity() -> dict:
    r"""kappa_1 = -2i K_1 / e and kappa_2 = 2i K_2 / e for a symbolic layout, exactly.

    kappa_1, kappa_2 are the layout factor's coefficients of
    :class:`ppps.singularity.GeneralSingularity` (written with the leg angles theta_i, independent
    of the edge e); K_1 = sum lambda_i nu_i conj(V_i), K_2 = sum lambda_i nu_i V_i are the planar
    invariants of :func:`ppps.selfmotion.planar_invariants` for legs at theta_1, theta_2, theta_3
    (lambda_i = sin(theta_k - theta_j), cyclic; nu_i = i e^{i theta_i}; V_i the platform points
    0, e(-sqrt(3)/2 +- i/2), paper Eqs. (7)-(9)).  Both sides are written as Laurent polynomials in
    w_k = e^{i theta_k} and their difference expands to zero.  Consequence:
    L = (2 sqrt(3) / e) Im(K_1 conj(z1^2) + K_2 conj(z2^2)), the derivative of the direct
    kinematics' planar equation along a rotation about z (module docstring).

    Returns
    -------
    dict
        ``"upright"``, ``"flipped"``: whether each identity holds (bool, exact);
        ``"K_1"``, ``"K_2"``: the invariants for edge e, in theta.

    Examples
    --------
    >>> r = general_uniqueness_identity()
    >>> r["upright"], r["flipped"]
    (True, True)
    """
    from .singularity import EDGE, THETA, general_parallel_singularity
    t1, t2, t3 = THETA
    lam = [sp.sin(t3 - t2), sp.sin(t1 - t3), sp.sin(t2 - t1)]
    nu = [sp.I * sp.exp(sp.I * t) for t in THETA]
    V = [sp.Integer(0), EDGE * (-sp.sqrt(3) / 2 + sp.I / 2), EDGE * (-sp.sqrt(3) / 2 - sp.I / 2)]
    K1 = sum(l_ * n_ * sp.conjugate(v) for l_, n_, v in zip(lam, nu, V))
    K2 = sum(l_ * n_ * v for l_, n_, v in zip(lam, nu, V))
    C = general_parallel_singularity().coefficients
    k1 = C["upright"][0] + sp.I * C["upright"][1]
    k2 = C["flipped"][0] + sp.I * C["flipped"][1]
    ws = sp.symbols("w1:4")
    return {"upright": _laurent(EDGE * k1 + 2 * sp.I * K1, THETA, ws) == 0,
            "flipped": _laurent(EDGE * k2 - 2 * sp.I * K2, THETA, ws) == 0,
            "K_1": K1, "K_2": K2}


@shared_result
def vertical_transversality() -> dict:
    r"""The Jacobian of (R33, L) along a vertical self-motion, in Hopf coordinates, exactly.

    With z1 = cos(beta/2) e^{i alpha}, z2 = sin(beta/2) e^{i gamma} and ‖kappa_1‖ = ‖kappa_2‖ = k
    (the layouts with vertical self-motions), kappa_j = k e^{i delta_j}, a vertical self-motion
    posture has beta = pi/2 and 2 alpha - delta_1 = 2 gamma - delta_2 = theta (there L = 0 and
    R33 = 0).  The minor d(R33, L)/d(beta, alpha) is computed from the quaternion forms.  It is
    sqrt(3) k sin(theta): non-zero at every posture but the two with sin(theta) = 0, so there
    (R33, L) is a submersion and all four sign patterns occur arbitrarily close to the posture.

    Returns
    -------
    dict
        ``"minor"`` (the minor at the posture, in k and theta), ``"holds"`` (it equals
        sqrt(3) k sin(theta), exact), ``"values_vanish"`` (R33 = L = 0 at the posture, exact).

    Examples
    --------
    >>> vertical_transversality()["holds"]
    True
    """
    beta, alpha, gamma = sp.symbols("beta alpha gamma", real=True)
    # half angles: theta = 2 t, delta_j = 2 a_j, so that alpha = t + a_1 and gamma = t + a_2 at the posture
    t, a1, a2 = sp.symbols("t a1 a2", real=True)
    k = sp.Symbol("k", positive=True)
    q1, q2, q3, q4 = S.quaternion
    X1, Y1, X2, Y2 = k * sp.cos(2 * a1), k * sp.sin(2 * a1), k * sp.cos(2 * a2), k * sp.sin(2 * a2)
    L = sp.sqrt(3) * (X1 * (q1**2 - q4**2) + 2 * Y1 * q1 * q4 - X2 * (q2**2 - q3**2) - 2 * Y2 * q2 * q3)
    R33 = q1**2 - q2**2 - q3**2 + q4**2
    hopf = {q1: sp.cos(beta / 2) * sp.cos(alpha), q2: sp.sin(beta / 2) * sp.cos(gamma),
            q3: sp.sin(beta / 2) * sp.sin(gamma), q4: sp.cos(beta / 2) * sp.sin(alpha)}
    Lh, Rh = L.subs(hopf), R33.subs(hopf)
    minor = sp.diff(Rh, beta) * sp.diff(Lh, alpha) - sp.diff(Rh, alpha) * sp.diff(Lh, beta)
    posture = {beta: sp.pi / 2, alpha: t + a1, gamma: t + a2}
    ths, ws = (t, a1, a2), sp.symbols("u1:4")
    minor_at = minor.subs(posture)
    holds = _laurent(minor_at - sp.sqrt(3) * k * sp.sin(2 * t), ths, ws) == 0
    vanish = all(_laurent(f.subs(posture), ths, ws) == 0 for f in (Lh, Rh))
    minor_at = sp.sqrt(3) * k * sp.sin(sp.Symbol("theta", real=True)) if holds else minor_at
    return {"minor": minor_at, "holds": holds, "values_vanish": vanish}


# ---------------------------------------------------------------------------
# The pieces of det A for one design
# ---------------------------------------------------------------------------
def _exact_sign(expr, K) -> int:
    """The sign of an exact number of the design's field (reader's or generator form): -1, 0 or 1."""
    z = K.reduce(K.to_generator(sp.expand(sp.sympify(expr))))
    if z == 0:
        return 0
    v = sp.N(K.numeric(z), 40)
    if abs(v) < sp.Float(10) ** -30:  # pragma: no cover - a non-zero field element this small
        raise ArithmeticError(f"cannot decide the sign of {expr}")
    return 1 if v > 0 else -1


@dataclass(frozen=True)
class _Pieces:
    r33: sp.Expr
    layout: sp.Expr                  # the product of det A's layout factors
    layout_factors: tuple
    constant: sp.Expr
    constant_sign: int
    invariants: tuple                # (Re K_1, Im K_1, Re K_2, Im K_2), exact, generator form
    K: tuple                         # (K_1, K_2) as complex floats
    functions: tuple                 # numpy functions of (q1..q4): R33, layout
    scales: tuple                    # largest coefficients (for the tolerance)


@functools.lru_cache(maxsize=None)
def _pieces(design: Design) -> _Pieces:
    from .selfmotion import planar_invariants
    from .singularity import parallel_singularity
    K = design.field
    constant, factors = parallel_singularity(design)
    r33 = S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2
    inv = planar_invariants(design)
    invariants = tuple(K.to_generator(c) for c in inv.K_upright + inv.K_flipped)
    values = [float(sp.N(K.numeric(c), 30)) for c in invariants]
    Kc = (complex(values[0], values[1]), complex(values[2], values[3]))
    if constant == 0:  # pragma: no cover - no layout of three distinct leg directions has det A = 0
        return _Pieces(r33, sp.Integer(0), (), constant, 0, invariants, Kc, (), ())
    common = [f for f, _ in factors if sp.expand(f - r33) == 0]
    if len(common) != 1:  # pragma: no cover - the general factorization fixes R33 as a factor
        raise RuntimeError(f"{design.name}: R33 is not a factor of det A")
    layout_factors = tuple((f, m) for f, m in factors if sp.expand(f - r33) != 0)
    layout = sp.expand(sp.Mul(*(f**m for f, m in layout_factors)))
    funcs, scales = [], []
    for piece in (r33, layout):
        num = sp.expand(K.numeric(piece))
        funcs.append(sp.lambdify(S.quaternion, num, "numpy"))
        scales.append(max(abs(float(c)) for c in sp.Poly(num, *S.quaternion).coeffs()))
    return _Pieces(r33, layout, layout_factors, constant, _exact_sign(constant, K), invariants, Kc,
                   tuple(funcs), tuple(scales))


def aspect_pieces(design: Design) -> tuple:
    """(R33, P): the two quadratic forms whose signs label the aspects (paper, Eq. (21)).

    R33 = q1^2 - q2^2 - q3^2 + q4^2 is det A's factor common to every layout; P is the product of
    det A's other factors (:func:`ppps.parallel_singularity`), the layout factor up to a constant.
    Both have even degree, so their signs are the same at q and -q.

    Examples
    --------
    >>> from ppps import paper_design
    >>> aspect_pieces(paper_design())
    (q1**2 - q2**2 - q3**2 + q4**2, q1**2 - q4**2)
    """
    p = _pieces(require_design(design))
    return p.r33, p.layout


def _quaternions(orientation) -> np.ndarray:
    """Unit quaternions (..., 4) from a pose dict, a sequence of four numbers or an array (..., 4)."""
    if isinstance(orientation, dict):
        missing = [k for k in ("q1", "q2", "q3", "q4") if k not in orientation]
        if missing:
            raise ValueError(f"an orientation needs the keys q1, q2, q3, q4; missing: {', '.join(missing)}")
        orientation = [orientation[k] for k in ("q1", "q2", "q3", "q4")]
    try:
        q = np.asarray([[float(sp.N(c)) for c in orientation]] if _is_sympy_sequence(orientation)
                       else orientation, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"an orientation must be numeric quaternions, got {type(orientation).__name__}") from None
    if q.shape[-1:] != (4,):
        raise ValueError(f"quaternions have four components on the last axis, got shape {q.shape}")
    if not np.all(np.isfinite(q)):
        raise ValueError("quaternions must be finite")
    norm = np.linalg.norm(q, axis=-1, keepdims=True)
    if np.any(norm < 1e-12):
        raise ValueError("a quaternion must not be zero")
    return q / norm


def _is_sympy_sequence(o) -> bool:
    return isinstance(o, (list, tuple)) and any(isinstance(c, sp.Basic) for c in o)


def _signs(design: Design, q: np.ndarray) -> np.ndarray:
    """Signs (..., 2) of (R33, P) at unit quaternions q (..., 4); 0 where a piece is below the tolerance."""
    p = _pieces(design)
    out = []
    for f, scale in zip(p.functions, p.scales):
        v = np.broadcast_to(np.asarray(f(q[..., 0], q[..., 1], q[..., 2], q[..., 3]), dtype=float), q.shape[:-1])
        out.append(np.where(np.abs(v) <= ASPECT_TOLERANCE * scale, 0, np.sign(v)).astype(int))
    return np.stack(out, axis=-1)


def _labels(signs: np.ndarray, constant_sign: int) -> np.ndarray:
    """Aspect numbers 1..4 of sign pairs (R33, P) (..., 2), 0 where a sign is 0 (a singular orientation).

    Aspects 1, 2, 3, 4 have (R33, det A) signs (+, +), (+, -), (-, +), (-, -); det A has the sign of
    ``constant_sign`` R33 P.
    """
    r, l_ = signs[..., 0], signs[..., 1]
    det = constant_sign * r * l_
    return np.where(det == 0, 0, 1 + 2 * (r < 0) + (det < 0)).astype(int)


def _label(design: Design, q: np.ndarray) -> np.ndarray:
    """Aspect numbers of unit quaternions q (..., 4), 0 at singular orientations."""
    return _labels(_signs(design, q), _pieces(design).constant_sign)


# ---------------------------------------------------------------------------
# The numeric check: a union-find on a grid of S^3
# ---------------------------------------------------------------------------
def hopf_grid(resolution=GRID_RESOLUTION, seed: int = 0) -> dict:
    r"""A grid on the unit 3-sphere in Hopf coordinates, its neighbour edges and its antipodes.

    q = p * (cos(beta/2) cos(alpha), sin(beta/2) cos(gamma), sin(beta/2) sin(gamma),
    cos(beta/2) sin(alpha)) with beta at the centres of ``n_beta`` equal steps of [0, pi] and alpha,
    gamma at ``n_alpha``, ``n_gamma`` equal steps of the circle (both even), turned by a random unit
    quaternion p (left product, drawn with ``seed``) so that no grid point is special.  Edges join
    neighbours in each coordinate (wrapping around in alpha and gamma); across the circles z2 = 0
    and z1 = 0 the innermost ring joins gamma to gamma + pi (and alpha to alpha + pi).  Since
    -q = p * (alpha + pi, gamma + pi), every grid point's antipode is a grid point.

    Returns
    -------
    dict
        ``points`` (N, 4), ``edges`` (E, 2) of indices, ``antipode`` (N,), ``resolution``, ``seed``.

    Examples
    --------
    >>> g = hopf_grid((4, 8, 8))
    >>> g["points"].shape, bool(np.allclose(g["points"][g["antipode"]], -g["points"]))
    ((256, 4), True)
    """
    nb, na, ng = (int(n) for n in resolution)
    if nb < 2 or na < 4 or ng < 4 or na % 2 or ng % 2:
        raise ValueError(f"resolution must be (n_beta >= 2, even n_alpha >= 4, even n_gamma >= 4), got {resolution!r}")
    from .singularity import quaternion_product
    beta = (np.arange(nb) + 0.5) * np.pi / nb
    alpha = 2 * np.pi * np.arange(na) / na
    gamma = 2 * np.pi * np.arange(ng) / ng
    B, A, G = np.meshgrid(beta, alpha, gamma, indexing="ij")
    base = np.stack([np.cos(B / 2) * np.cos(A), np.sin(B / 2) * np.cos(G), np.sin(B / 2) * np.sin(G),
                     np.cos(B / 2) * np.sin(A)], axis=-1).reshape(-1, 4)
    p = np.random.default_rng(seed).normal(size=4)
    p /= np.linalg.norm(p)
    points = np.asarray(quaternion_product(p[None, :], base), dtype=float)
    idx = np.arange(nb * na * ng).reshape(nb, na, ng)
    edges = [np.stack([idx[:-1].ravel(), idx[1:].ravel()], 1),
             np.stack([idx.ravel(), np.roll(idx, -1, axis=1).ravel()], 1),
             np.stack([idx.ravel(), np.roll(idx, -1, axis=2).ravel()], 1),
             np.stack([idx[0].ravel(), np.roll(idx[0], -ng // 2, axis=1).ravel()], 1),
             np.stack([idx[-1].ravel(), np.roll(idx[-1], -na // 2, axis=0).ravel()], 1)]
    antipode = np.roll(np.roll(idx, -na // 2, axis=1), -ng // 2, axis=2).ravel()
    return {"points": points, "edges": np.concatenate(edges), "antipode": antipode,
            "resolution": (nb, na, ng), "seed": seed}


def _connected_components(n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Root labels of the graph on n nodes with edges (u, v): hooking roots and pointer jumping, vectorized."""
    parent = np.arange(n)
    while True:
        pu, pv = parent[u], parent[v]
        differ = pu != pv
        if not differ.any():
            return parent
        lo, hi = np.minimum(pu[differ], pv[differ]), np.maximum(pu[differ], pv[differ])
        np.minimum.at(parent, hi, lo)
        while True:
            nxt = parent[parent]
            if np.array_equal(nxt, parent):
                break
            parent = nxt


def _h(zeta, side: int, K1: complex, K2: complex):
    """h(zeta) = conj(K1) + conj(K2) zeta^2 (side R33 > 0) or h'(zeta) = conj(K1) zeta^2 + conj(K2) (side R33 < 0)."""
    return np.conj(K1) + np.conj(K2) * zeta**2 if side > 0 else np.conj(K1) * zeta**2 + np.conj(K2)


def _segment(a: complex, b: complex, n: int) -> np.ndarray:
    return a + (b - a) * np.linspace(0.0, 1.0, n)


def aspect_path(design: Design, start, end, samples: int = 200) -> np.ndarray:
    """A path of unit quaternions from ``start`` to ``end`` inside their common aspect, built as in the proof.

    On the side of R33 of both orientations, in the coordinates (w, zeta) of the module docstring,
    zeta moves from its start to its end value along a straight segment (or two, around the zeros of
    h) while w turns so that arg(w h(zeta)) stays fixed; then arg(w h) moves to its end value inside
    its half circle.  The signs of R33 and D are therefore constant along the path; that is what
    :func:`path_stays` checks on the samples.

    Parameters
    ----------
    design : Design
    start, end : orientations (see :meth:`Aspects.aspect_of`)
        Two non-singular orientations with the same signs of (R33, P).
    samples : int
        Points per piece of the path (two or three pieces).

    Returns
    -------
    numpy.ndarray (n, 4)
        Unit quaternions, continuous, from ``start`` to ``end`` or to ``-end`` (the same orientation).

    Raises
    ------
    ValueError
        If an endpoint is singular or the two lie in different aspects.

    Examples
    --------
    >>> from ppps import paper_design
    >>> path = aspect_path(paper_design(), [1, 0, 0, 0], [0.6, 0.0, 0.0, 0.8])
    Traceback (most recent call last):
    ...
    ValueError: the endpoints lie in aspects 1 and 2: no path joins them without crossing a singularity
    >>> path = aspect_path(paper_design(), [1, 0, 0, 0], [0.8, 0.36, 0.0, 0.48])
    >>> path_stays(paper_design(), path)
    True
    """
    require_design(design)
    qa, qb = _quaternions(start).reshape(4), _quaternions(end).reshape(4)
    la, lb = (int(_label(design, q)) for q in (qa, qb))
    if la == 0 or lb == 0:
        raise ValueError("an endpoint is a singular orientation: it lies in no aspect")
    if la != lb:
        raise ValueError(f"the endpoints lie in aspects {la} and {lb}: "
                         "no path joins them without crossing a singularity")
    side = 1 if la in (1, 2) else -1
    K1, K2 = _pieces(design).K

    def coords(q):
        z1, z2 = complex(q[0], q[3]), complex(q[1], q[2])
        big, small = (z1, z2) if side > 0 else (z2, z1)
        return big**2 / abs(big)**2, small / big
    (wa, za), (wb, zb) = coords(qa), coords(qb)
    # zeta's route: straight, or through a waypoint, whichever keeps |h| largest (h has at most two zeros)
    mid, perp = (za + zb) / 2, 1j * (zb - za) / 2
    waypoints = [None, 0j] + [np.clip(abs(c), 0, 0.95) * np.exp(1j * np.angle(c)) for c in (mid + perp, mid - perp)]
    best = None
    for wp in waypoints:
        route = _segment(za, zb, samples) if wp is None else np.concatenate(
            [_segment(za, wp, samples), _segment(wp, zb, samples)[1:]])
        margin = float(np.min(np.abs(_h(route, side, K1, K2))))
        if best is None or margin > best[0] * 1.5:
            best = (margin, route)
    zetas = best[1]
    arg_h = np.unwrap(np.angle(_h(zetas, side, K1, K2)))
    psi_a = np.angle(wa * _h(za, side, K1, K2))
    psi_b = np.angle(wb * _h(zb, side, K1, K2))      # same sign of sin as psi_a: both in (0, pi) or (-pi, 0)
    psis = np.linspace(psi_a, psi_b, samples)[1:]
    ws = np.concatenate([np.exp(1j * (psi_a - arg_h)), np.exp(1j * (psis - arg_h[-1]))])
    zs = np.concatenate([zetas, np.full(len(psis), zetas[-1])])
    big = np.sqrt(ws) / np.sqrt(1 + np.abs(zs)**2)
    small = zs * big
    z1, z2 = (big, small) if side > 0 else (small, big)
    q = np.stack([z1.real, z2.real, z2.imag, z1.imag], axis=-1)
    # a continuous choice of sign (the square root of w may jump to its opposite)
    flips = np.sign(np.einsum("ij,ij->i", q[1:], q[:-1]))
    q = q * np.concatenate([[1.0], np.cumprod(np.where(flips == 0, 1.0, flips))])[:, None]
    if q[0] @ qa < 0:
        q = -q
    return q


def path_stays(design: Design, path, label: int | None = None) -> bool:
    """Whether every sample of a path of orientations lies in one aspect (``label``, or the first sample's).

    Examples
    --------
    >>> from ppps import paper_design
    >>> path_stays(paper_design(), [[1, 0, 0, 0], [0.6, 0.0, 0.0, 0.8]])
    False
    """
    lab = _label(require_design(design), _quaternions(path))
    target = int(lab[0]) if label is None else label
    return bool(target > 0 and np.all(lab == target))


def grid_components(design: Design, resolution=GRID_RESOLUTION, seed: int = 0, path_samples: int = 200) -> dict:
    """The non-singular orientations' components by union-find on a grid of RP^3, then joined by exhibited paths.

    Every point of :func:`hopf_grid` is labelled by the signs of (R33, P) (:func:`aspect_pieces`);
    two neighbours are joined when both are non-singular with the same signs and the normalized
    midpoint of their chord has them too; each point is joined to its antipode (q ~ -q).  Grid
    points in the thin wedges where the surfaces R33 = 0 and P = 0 touch come out as small
    separate components; each such component is then joined to the largest component of its sign
    pattern when :func:`aspect_path` from one of its points to that component stays in the aspect
    at all its samples.  Equal signs at samples do not prove a segment non-singular: the count is
    observed, at the stated resolution, seed and path sampling.

    Returns
    -------
    dict
        ``grid_components`` (found by the union-find), ``components`` (after the exhibited paths),
        ``per_pattern`` (components after the paths for aspects 1..4), ``paths`` (exhibited),
        ``largest_share`` (fraction of the non-singular points in the four largest components),
        ``points``, ``singular_points``, ``resolution``, ``seed``, ``path_samples``.

    Examples
    --------
    >>> from ppps import paper_design
    >>> g = grid_components(paper_design(), (12, 24, 24))
    >>> g["grid_components"], g["components"]
    (4, 4)
    """
    require_design(design)
    g = hopf_grid(resolution, seed)
    pts, (u, v) = g["points"], g["edges"].T
    lab = _label(design, pts)
    mid = pts[u] + pts[v]
    mid /= np.linalg.norm(mid, axis=1, keepdims=True)
    mlab = _label(design, mid)
    keep = (lab[u] > 0) & (lab[u] == lab[v]) & (mlab == lab[u])
    n = len(pts)
    roots = _connected_components(n, np.concatenate([u[keep], np.arange(n)]),
                                  np.concatenate([v[keep], g["antipode"]]))
    valid = lab > 0
    found = int(len(np.unique(roots[valid])))
    per, paths, in_largest = [], 0, 0
    for k in (1, 2, 3, 4):
        mine = valid & (lab == k)
        comps, first, sizes = np.unique(roots[mine], return_index=True, return_counts=True)
        if not len(comps):
            per.append(0)
            continue
        members = np.nonzero(mine)[0]
        main = int(np.argmax(sizes))
        in_largest += int(sizes[main])
        target = pts[members[first[main]]]
        joined = 1
        for c in range(len(comps)):
            if c == main:
                continue
            path = aspect_path(design, pts[members[first[c]]], target, path_samples)
            paths += 1
            joined += 0 if path_stays(design, path, k) else 1
        per.append(joined)
    return {"grid_components": found, "components": int(sum(per)), "per_pattern": per, "paths": paths,
            "largest_share": round(in_largest / max(int(valid.sum()), 1), 6), "points": n,
            "singular_points": int((~valid).sum()), "resolution": g["resolution"], "seed": seed,
            "path_samples": path_samples}


# ---------------------------------------------------------------------------
# The result for one design
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class Aspect:
    """One aspect: the orientations where R33 and det A have given signs.

    Attributes
    ----------
    index : int
        1 to 4: (R33, det A) signs (+, +), (+, -), (-, +), (-, -).
    signs : tuple of int
        The signs of R33 and of P (:func:`aspect_pieces`, the product of det A's other factors).
    conditions : tuple of sympy.Expr
        Two expressions, each positive on the aspect (R33 or -R33, P or -P).
    det_sign : int
        The sign of det A on the aspect.
    side : str
        ``"platform facing up"`` (R33 > 0) or ``"platform facing down"`` (R33 < 0).
    """

    index: int
    signs: tuple
    conditions: tuple
    det_sign: int
    side: str

    def latex(self) -> str:
        r"""The aspect in LaTeX by the signs of R33 and det A, e.g. ``R_{33} > 0,\ \det\mathbf{A} > 0``."""
        return ("R_{33} > 0" if self.signs[0] > 0 else "R_{33} < 0") + r",\ \det\mathbf{A} " \
            + (">" if self.det_sign > 0 else "<") + " 0"

    def factor_latex(self) -> str:
        """The aspect in LaTeX by the signs of det A's factors (R33 and P, :func:`aspect_pieces`)."""
        return ("R_{33} > 0" if self.signs[0] > 0 else "R_{33} < 0") + r",\ " + sp.latex(self.conditions[1]) + " > 0"

    def record(self) -> dict:
        """The aspect as JSON values."""
        return {"index": self.index, "signs": list(self.signs), "conditions": [str(c) for c in self.conditions],
                "conditions_latex": [sp.latex(c) for c in self.conditions], "latex": self.latex(),
                "factor_latex": self.factor_latex(), "det_sign": self.det_sign, "side": self.side}


@dataclass(frozen=True)
class SelfMotionBorder:
    """Which aspects one real self-motion component borders, and whether Figure 1's aspect is among them.

    Attributes
    ----------
    component : int
        Its number in :func:`ppps.self_motion_conditions` (from 1).
    generators : tuple of str
        Its exact generators.
    branch : str
        The platform's branch (``"flipped"``, ``"upright"``, ``"tilted"``, ``"vertical"``).
    r33 : float
        The tilt R33 along the motion.
    side : int
        The exact sign of R33 along the motion (0 for a vertical platform).
    borders : tuple of int
        The aspects whose closure holds the self-motion (proved, module docstring).
    reachable : bool or None
        Whether Figure 1's aspect is among them (``None`` when Figure 1's pose is singular).
    sampled : dict
        The numeric check: ``postures`` along a sampled family, ``perturbations`` at each, their
        ``radius``, the ``seed``, the aspects ``observed`` among the perturbed orientations, the
        largest ``‖P‖`` relative value at the postures (``posture_value``, zero to rounding: singular).
    """

    component: int
    generators: tuple
    branch: str
    r33: float
    side: int
    borders: tuple
    reachable: bool | None
    sampled: dict

    def record(self) -> dict:
        """The border as JSON values."""
        return {"component": self.component, "generators": list(self.generators), "branch": self.branch,
                "r33": self.r33, "side": self.side, "borders": list(self.borders), "reachable": self.reachable,
                "standing": "proved", "sampled": self.sampled}


@dataclass(frozen=True)
class Aspects:
    """The aspects of one design (see :func:`aspects` and the module docstring).

    Attributes
    ----------
    design : Design
    count : int
        The number of aspects (4 unless det A vanishes identically, then 0).
    aspects : tuple of Aspect
    pieces : tuple of sympy.Expr
        (R33, P) of :func:`aspect_pieces`.
    standing : str
        ``"proved"``: the count and the labels follow from the exact identities of ``certificate``
        and the argument of the module docstring.
    method : str
        The proof in one phrase.
    certificate : dict
        The exact checks (name: bool) behind the proof for this design.
    invariants : tuple
        (Re K_1, Im K_1, Re K_2, Im K_2), the planar invariants (:func:`ppps.selfmotion.planar_invariants`).
    self_motion_holes : dict
        The number of self-motion circles inside each side (``"up"``: R33 > 0, ``"down"``), the
        zeros of h in the open disc: each aspect of that side winds around them.
    grid : dict
        The union-find check (:func:`grid_components`).
    home : int
        The aspect of Figure 1's pose (:func:`ppps.home_pose`), 0 when that pose is singular; exact.
    home_modes : tuple of dict
        The assembly modes at the home actuation (all actuated joints zero): isolated modes with
        their aspect (and whether the mode is Figure 1's pose), families (self-motions) with their
        tilt and the aspects they border.
    self_motions : tuple of SelfMotionBorder
        One per real self-motion component.
    reachable : bool or None
        Whether some real self-motion borders Figure 1's aspect (``None`` if that pose is singular).
    shared_aspect : bool
        Whether two assembly modes of one actuation can lie in one aspect (a non-singular
        assembly-mode change); proved ``False`` for every layout (module docstring).
    sharing : dict
        The numeric check on random actuations: ``actuations``, ``seed``, ``modes`` (how many
        actuations had 1, 2, 3, 4 modes), ``shared`` (actuations with two modes in one aspect),
        ``all_four`` (actuations whose four modes fill the four aspects), ``singular_modes``.
    seconds : float
        CPU time of the computation (process time); not in :meth:`record`, which is deterministic.
    """

    design: Design
    count: int
    aspects: tuple
    pieces: tuple
    standing: str
    method: str
    certificate: dict
    invariants: tuple
    self_motion_holes: dict
    grid: dict
    home: int
    home_modes: tuple
    self_motions: tuple
    reachable: bool | None
    shared_aspect: bool
    sharing: dict
    seconds: float = field(default=0.0, compare=False)

    def aspect_of(self, orientation):
        """The aspect (1 to 4) of an orientation, 0 if it is singular; vectorized.

        Parameters
        ----------
        orientation : dict, sequence of 4 numbers or array (..., 4)
            A pose (its keys q1..q4 are read) or quaternions; they are normalized, q and -q alike.

        Returns
        -------
        int or numpy.ndarray of int

        Examples
        --------
        >>> from ppps import paper_design
        >>> a = aspects(paper_design())
        >>> a.aspect_of([1, 0, 0, 0]), a.aspect_of([0, 0, 0, -1]), a.aspect_of(np.array([[0.0, 1, 0, 0]]))
        (1, 2, array([0]))
        """
        q = _quaternions(orientation)
        lab = _label(self.design, q)
        return int(lab) if lab.ndim == 0 else lab

    def aspect(self, index: int) -> Aspect:
        """The :class:`Aspect` with this number (1 to 4)."""
        for a in self.aspects:
            if a.index == index:
                return a
        raise ValueError(f"no aspect {index!r}; the aspects are numbered 1 to {self.count}")

    def record(self) -> dict:
        """The result as JSON values (numbers, strings, LaTeX).

        Examples
        --------
        >>> from ppps import paper_design
        >>> r = aspects(paper_design()).record()
        >>> r["count"], r["home"], r["reachable"], r["shared_aspect"]["value"]
        (4, 1, False, False)
        """
        return {
            "count": self.count, "standing": self.standing, "method": self.method,
            "aspects": [a.record() for a in self.aspects],
            "pieces": [str(p) for p in self.pieces], "pieces_latex": [sp.latex(p) for p in self.pieces],
            "certificate": dict(self.certificate),
            "invariants": [str(self.design.field.from_generator(c)) for c in self.invariants],
            "self_motion_holes": dict(self.self_motion_holes),
            "grid": {**self.grid, "resolution": list(self.grid["resolution"]), "standing": "observed"},
            "home": self.home,
            "home_modes": [dict(m) for m in self.home_modes],
            "self_motions": [s.record() for s in self.self_motions],
            "reachable": self.reachable,
            "shared_aspect": {"value": self.shared_aspect, "standing": "proved", "sampling": dict(self.sharing)},
        }


def _side_name(sign: int) -> str:
    return "platform facing up" if sign > 0 else "platform facing down"


def _certificate(design: Design, P: _Pieces) -> dict:
    """The exact identities behind the proof for one design, checked in its number field."""
    K = design.field
    q1, q2, q3, q4 = S.quaternion
    a1, b1, a2, b2 = P.invariants
    D = K.reduce(sp.expand(b1 * (q1**2 - q4**2) - 2 * a1 * q1 * q4 + b2 * (q2**2 - q3**2) - 2 * a2 * q2 * q3))
    Pg = K.reduce(K.to_generator(P.layout))
    PD, PP = sp.Poly(D, *S.quaternion), sp.Poly(Pg, *S.quaternion)
    # P is a constant times D: cross-multiplied at one monomial where D does not vanish
    monom = PD.monoms()[0] if PD.monoms() else None
    dc, pc = (PD.coeff_monomial(monom), PP.coeff_monomial(monom)) if monom else (0, 0)
    proportional = monom is not None and K.reduce(sp.expand(Pg * dc - D * pc)) == 0
    forms = _complex_forms()
    general = general_uniqueness_identity()
    return {
        "det_A_factors": True,    # parallel_singularity reproduces det A from its factors exactly, or raises
        "P_proportional_to_D": bool(proportional),
        "P_over_D_sign": (_exact_sign(pc, K) * _exact_sign(dc, K)) if proportional else 0,
        "invariants_not_zero": any(K.reduce(c) != 0 for c in P.invariants),
        "R33_complex_form": forms["R33"],
        "D_complex_form": forms["D"],
        "D_side_forms": forms["sides"],
        "L_is_2_sqrt3_over_e_times_D": bool(general["upright"] and general["flipped"]),
        "vertical_transversality": bool(vertical_transversality()["holds"]),
    }


#: What each exact identity of the aspects' proof (:func:`_certificate`) says, for a reader.
CERTIFICATE_WORDS = {
    "det_A_factors": r"$\det\mathbf A$ is the product of its factors",
    "P_proportional_to_D": r"the layout factor is a constant multiple of $\tilde L$",
    "invariants_not_zero": "the layout's invariants do not all vanish",
    "R33_complex_form": r"$R_{33} = |\mu| - |\eta|$",
    "D_complex_form": r"the complex form of $\tilde L$",
    "D_side_forms": r"the form of $\tilde L$ on each side of $R_{33} = 0$",
    "L_is_2_sqrt3_over_e_times_D": r"$L = \tfrac{2\sqrt3}{e}\,\tilde L$ for a symbolic layout",
    "vertical_transversality": r"$\det\mathbf A$ changes sign across $R_{33} = 0$",
}


@functools.lru_cache(maxsize=None)
def _complex_forms() -> dict:
    """The complex forms of R33 and D used in the proof, as exact identities (symbolic K_1, K_2)."""
    q1, q2, q3, q4 = S.quaternion
    a1, b1, a2, b2 = sp.symbols("a1 b1 a2 b2", real=True)
    K1, K2 = a1 + sp.I * b1, a2 + sp.I * b2
    z1, z2 = q1 + sp.I * q4, q2 + sp.I * q3
    D = b1 * (q1**2 - q4**2) - 2 * a1 * q1 * q4 + b2 * (q2**2 - q3**2) - 2 * a2 * q2 * q3
    Dc = sp.im(sp.expand(K1 * sp.conjugate(z1)**2 + K2 * sp.conjugate(z2)**2))
    R33 = sp.expand(z1 * sp.conjugate(z1) - z2 * sp.conjugate(z2))
    # D = -|z1|^2 Im(w h(zeta)), w = z1^2 / |z1|^2, zeta = z2 / z1 (and the same with z1, z2 exchanged)
    up = -sp.im(sp.expand(sp.cancel(z1**2 * (sp.conjugate(K1) + sp.conjugate(K2) * z2**2 / z1**2))))
    down = -sp.im(sp.expand(sp.cancel(z2**2 * (sp.conjugate(K1) * z1**2 / z2**2 + sp.conjugate(K2)))))
    return {"R33": sp.expand(R33 - (q1**2 - q2**2 - q3**2 + q4**2)) == 0,
            "D": sp.expand(Dc - D) == 0,
            "sides": sp.expand(up - D) == 0 and sp.expand(down - D) == 0}


def _holes(design: Design, P: _Pieces) -> dict:
    """The zeros of h (side R33 > 0) and h' (side R33 < 0) in the open disc: the self-motion circles of each side."""
    K = design.field
    a1, b1, a2, b2 = P.invariants
    N1, N2 = K.reduce(sp.expand(a1**2 + b1**2)), K.reduce(sp.expand(a2**2 + b2**2))
    # side up: conj(K2) zeta^2 = -conj(K1) has |zeta|^2 = |K1| / |K2|, inside the disc iff N1 < N2
    if N1 == 0 and N2 == 0:  # pragma: no cover - det A = 0
        return {"up": 0, "down": 0}
    up = 1 if N1 == 0 else (0 if N2 == 0 else (2 if _exact_sign(N2 - N1, K) > 0 else 0))
    down = 1 if N2 == 0 else (0 if N1 == 0 else (2 if _exact_sign(N1 - N2, K) > 0 else 0))
    return {"up": up, "down": down}


def _home_aspect(design: Design, P: _Pieces) -> int:
    from .kinematics import home_pose
    K = design.field
    h = home_pose(design)
    at = {s: h[str(s)] for s in S.quaternion}
    signs = np.array([_exact_sign(P.r33.subs(at), K), _exact_sign(P.layout.subs(at), K)])
    return int(_labels(signs, P.constant_sign))


def _borders(side: int) -> tuple:
    """The aspects a self-motion with exact tilt sign ``side`` borders (module docstring)."""
    return (1, 2) if side > 0 else ((3, 4) if side < 0 else (1, 2, 3, 4))


def _component_side(design, component) -> int:
    """The exact sign of R33 along a real self-motion: R33 = (‖K_2‖ - ‖K_1‖) / (‖K_1‖ + ‖K_2‖)."""
    if component.branch in ("flipped", "upright", "vertical"):
        return {"flipped": -1, "upright": 1, "vertical": 0}[component.branch]
    K = design.field
    a1, b1, a2, b2 = _pieces(design).invariants
    return _exact_sign(K.reduce(sp.expand(a2**2 + b2**2 - a1**2 - b1**2)), K)


def _tangent_perturbations(q: np.ndarray, rng, m: int, radius: float) -> np.ndarray:
    """m unit quaternions at angular distance ``radius`` from q in random tangent directions."""
    t = rng.normal(size=(m, 4))
    t -= (t @ q)[:, None] * q[None, :]
    t /= np.linalg.norm(t, axis=1, keepdims=True)
    return np.cos(radius) * q[None, :] + np.sin(radius) * t


def _reach_path(design, home: int, posture: np.ndarray, near: np.ndarray, samples: int = 200) -> dict:
    """An exhibited path from Figure 1's pose (q = 1) to a self-motion posture, in Figure 1's aspect until it arrives.

    :func:`aspect_path` from q = 1 to ``near`` (a perturbed posture in that aspect), then the arc of
    the great circle from ``near`` to ``posture``, sampled at geometrically shrinking distances.
    """
    path = aspect_path(design, [1.0, 0.0, 0.0, 0.0], near, samples)
    dist = float(np.arccos(np.clip(near @ posture, -1.0, 1.0)))
    tangent = near - (near @ posture) * posture
    tangent /= np.linalg.norm(tangent)
    s = dist * 2.0 ** -np.arange(0, 40)
    arc = np.cos(s)[:, None] * posture[None, :] + np.sin(s)[:, None] * tangent[None, :]
    lab = _label(design, arc)
    inside = int(np.argmin(lab == home)) if not np.all(lab == home) else len(lab)
    # closer than the last sample inside, the pieces fall below ASPECT_TOLERANCE (label 0), never into another aspect
    return {"samples": int(len(path) + inside), "closest_distance": float(s[inside - 1]) if inside else dist,
            "stays": bool(path_stays(design, path, home) and inside > 0 and np.all(lab[inside:] == 0)),
            "arrives_singular": int(_label(design, posture)) == 0}


def _self_motion_borders(design, P, home, rng, postures, perturbations, radius) -> tuple:
    from .atlas import component_sample
    from .dkm import direct_kinematics
    from .selfmotion import self_motion_conditions
    out = []
    for n, comp in enumerate(self_motion_conditions(design), start=1):
        if not comp.real:
            continue
        side = _component_side(design, comp)
        borders = _borders(side)
        sol = direct_kinematics(design, component_sample(design, comp, rng))
        qs = np.array([[p[k] for k in ("q1", "q2", "q3", "q4")] for f in sol.families for p in f.poses(postures)])
        if not len(qs):  # pragma: no cover - a real component always carries a family
            raise ArithmeticError(f"{design.name}: no self-motion family at a point of component {n}")
        r33 = float(np.mean(qs[:, 0]**2 - qs[:, 1]**2 - qs[:, 2]**2 + qs[:, 3]**2))
        posture_value = float(np.max(np.abs(P.functions[1](*qs.T)))) / P.scales[1]
        seen, near_home = set(), None
        for q in qs:
            moved = _tangent_perturbations(q, rng, perturbations, radius)
            lab = _label(design, moved)
            seen |= set(int(v) for v in lab)
            if near_home is None and home and np.any(lab == home):
                near_home = (q, moved[int(np.argmax(lab == home))])
        seen.discard(0)
        sampled = {"postures": len(qs), "perturbations": perturbations, "radius": radius,
                   "observed": sorted(seen), "posture_value": posture_value,
                   "agrees": sorted(seen) == list(borders)}
        if near_home is not None:
            sampled["path_from_figure_1"] = _reach_path(design, home, *near_home)
        out.append(SelfMotionBorder(n, tuple(str(g) for g in comp.exact_generators()), comp.branch, r33, side,
                                    borders, (home in borders) if home else None, sampled))
    return tuple(out)


def _home_modes(design: Design, a_home: int) -> tuple:
    from .atlas import ZERO_ACTUATION
    from .dkm import direct_kinematics
    from .kinematics import home_pose
    sol = direct_kinematics(design, ZERO_ACTUATION)
    figure = home_pose(design)
    figure = np.array([float(sp.N(design.field.numeric(figure[k]))) for k in ("x", "y", "z", "q1", "q2", "q3", "q4")])
    out = []
    for p in sol.poses:
        q = np.array([p[k] for k in ("q1", "q2", "q3", "q4")])
        lab = int(_label(design, q))
        position = np.array([p["x"], p["y"], p["z"]])
        figure_1 = bool(np.allclose(np.abs(q), figure[3:], atol=1e-9) and np.allclose(position, figure[:3], atol=1e-9))
        out.append({"kind": "isolated", "quaternion": [float(v) for v in q],
                    "position": [p["x"], p["y"], p["z"]], "aspect": lab, "figure_1": figure_1})
    for f in sol.families:
        r3 = np.asarray(f.R0, dtype=float)[2]
        r33 = float(r3[2])
        side = 0 if abs(r33) < 1e-12 else (1 if r33 > 0 else -1)
        borders = _borders(side)
        out.append({"kind": "self-motion", "r33": r33, "borders": list(borders),
                    "reachable": (a_home in borders) if a_home else None})
    return tuple(out)


def _sharing(design: Design, samples: int, seed: int) -> dict:
    from .dkm import ACTUATED_NAMES, direct_kinematics
    from .kinematics import inverse_kinematics, random_poses
    rng = np.random.default_rng(seed)
    modes = {1: 0, 2: 0, 3: 0, 4: 0}
    shared = all_four = singular = 0
    for pose in random_poses(rng, samples):
        ik = inverse_kinematics(design, pose)
        sol = direct_kinematics(design, {k: ik[k] for k in ACTUATED_NAMES})
        if sol.positive_dimensional or not sol.poses:  # pragma: no cover - not at random actuations
            continue
        qs = np.array([[p[k] for k in ("q1", "q2", "q3", "q4")] for p in sol.poses])
        lab = _label(design, qs)
        singular += int((lab == 0).sum())
        good = lab[lab > 0]
        modes[len(qs)] = modes.get(len(qs), 0) + 1
        shared += int(len(np.unique(good)) < len(good))
        all_four += int(len(qs) == 4 and sorted(good.tolist()) == [1, 2, 3, 4])
    return {"actuations": samples, "seed": seed, "modes": {str(k): v for k, v in modes.items()},
            "shared": shared, "all_four": all_four, "singular_modes": singular,
            "method": "random poses (positions in [-1, 1]^3, orientations uniform), their actuated joints by inverse "
                      "kinematics, all assembly modes by ppps.direct_kinematics, each labelled by its aspect"}


@functools.lru_cache(maxsize=None)
def _aspects(design, resolution, samples, seed):
    import time
    start = time.process_time()
    P = _pieces(design)
    if P.constant == 0:  # pragma: no cover - no layout of three distinct leg directions has det A = 0
        raise NotImplementedError(f"{design.name}: det A vanishes identically, every pose is singular")
    cert = _certificate(design, P)
    failed = [k for k, v in cert.items() if v is False]
    if failed:  # pragma: no cover - guards the proof
        raise ArithmeticError(f"{design.name}: the aspect proof's identities fail: {failed}")
    found = []
    for index, (sr, sdet) in enumerate(_PATTERNS, start=1):
        sl = sdet * P.constant_sign * sr
        conditions = (sp.expand(sr * P.r33), sp.expand(sl * P.layout))
        found.append(Aspect(index, (sr, sl), conditions, sdet, _side_name(sr)))
    home = _home_aspect(design, P)
    rng = np.random.default_rng(seed)
    borders = _self_motion_borders(design, P, home, rng, postures=8, perturbations=48, radius=1e-3)
    reach = None if not home else any(b.reachable for b in borders)
    grid = grid_components(design, resolution, seed)
    method = (r"$\det\mathbf A = c_{\mathbf A}\,R_{33}\,\tilde L$ on unit quaternions, with $c_{\mathbf A}$ a constant of "
              r"the design and "
              r"$\tilde L = \operatorname{Im}(K_1\bar\mu + K_2\bar\eta)$ a constant multiple of the layout factor $L$, "
              r"where $\mu = (q_1 + \mathrm{i} q_4)^2$, $\eta = (q_2 + \mathrm{i} q_3)^2$ (chapter 2) and the complex numbers $K_1$, $K_2$ "
              r"are fixed by the layout; on each side of $R_{33} = 0$ the orientations form a circle times a disc, with "
              r"coordinates $w = \mu/|\mu|$ and $\zeta = (q_2 + \mathrm{i} q_3)/(q_1 + \mathrm{i} q_4)$ (or the same with the two pairs "
              r"exchanged), on which $\tilde L$ has the sign of $-\operatorname{Im}(w\,\Theta(\zeta))$, "
              r"$\Theta(\zeta) = \bar K_1 + \bar K_2\,\zeta^2$ vanishing at two points at most, so each sign pattern of "
              r"$(R_{33}, \tilde L)$ is one connected set; the identities checked exactly in the design's number field")
    out = Aspects(design=design, count=4, aspects=tuple(found), pieces=(P.r33, P.layout), standing="proved",
                  method=method, certificate=cert, invariants=P.invariants, self_motion_holes=_holes(design, P),
                  grid=grid, home=home, home_modes=_home_modes(design, home), self_motions=borders,
                  reachable=reach, shared_aspect=False, sharing=_sharing(design, samples, seed))
    object.__setattr__(out, "seconds", round(time.process_time() - start, 3))
    return out


def aspects(design: Design, resolution=GRID_RESOLUTION, samples: int = 200, seed: int = 0) -> Aspects:
    """The aspects of a design: their number, description, and where Figure 1's pose and the self-motions are.

    Parameters
    ----------
    design : Design
    resolution : tuple of three ints
        The Hopf grid of the union-find check (:func:`grid_components`).
    samples : int
        Random actuations for the check that no two assembly modes share an aspect.
    seed : int
        Seeds the grid's turn, the self-motion samples and the random actuations.

    Returns
    -------
    Aspects
        The count (proved: 4 for every layout), the four aspects as sign patterns of det A's factors,
        the aspect of Figure 1's pose and of the home assembly modes, the aspects each real self-motion
        borders, whether Figure 1's aspect reaches a self-motion, whether two assembly modes of one
        actuation can share an aspect (proved: never), with the numeric checks.

    Examples
    --------
    >>> from ppps import Design
    >>> a = aspects(Design(leg_angles_deg=(0, 90, -90)))
    >>> a.count, a.home, [s.borders for s in a.self_motions], a.reachable
    (4, 1, [(1, 2, 3, 4), (1, 2, 3, 4)], True)
    >>> sorted(m["aspect"] for m in a.home_modes)
    [1, 2, 3, 4]
    """
    require_design(design)
    res = tuple(resolution) if not isinstance(resolution, (str, bytes)) else resolution
    if (not isinstance(res, tuple) or len(res) != 3
            or not all(isinstance(n, (int, np.integer)) and not isinstance(n, bool) for n in res)):
        raise ValueError(f"resolution must be three integers (n_beta, n_alpha, n_gamma), got {resolution!r}")
    for name, value in (("samples", samples), ("seed", seed)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
            raise ValueError(f"{name} must be a non-negative integer, got {value!r}")
    return _aspects(design, tuple(int(n) for n in res), int(samples), int(seed))


# ---------------------------------------------------------------------------
# The layout plane
# ---------------------------------------------------------------------------
def home_reaches_self_motion(leg_angles_deg, edge: float = 1.0, tol: float = 1e-9) -> dict:
    """Whether Figure 1's pose reaches a self-motion without crossing a singularity, over layouts (vectorized).

    Figure 1's pose (q = 1) has R33 = 1 and L = (2 sqrt(3) / e) Im(K_1) (module docstring): it is
    singular exactly when Im K_1 = 0, and otherwise lies on the side R33 > 0.  A real self-motion
    borders that aspect exactly when its tilt R33 = (‖K_2‖ - ‖K_1‖) / (‖K_1‖ + ‖K_2‖) is not
    negative (:func:`ppps.atlas.layout_tilt`).

    Parameters
    ----------
    leg_angles_deg : array (..., 3)
        Leg angles in degrees.
    edge : float
    tol : float
        Relative tolerance for R33 = 0 and Im K_1 = 0.

    Returns
    -------
    dict
        ``reachable`` (bool array), ``home_singular`` (bool array), ``r33`` (the self-motions' tilt).

    Examples
    --------
    >>> r = home_reaches_self_motion([[0, 120, -120], [0, 90, -90], [0, 100, -130]])
    >>> r["reachable"].tolist(), r["home_singular"].tolist()
    ([False, True, False], [False, False, False])
    """
    from .atlas import _invariants_numeric, _r33
    K1, K2 = _invariants_numeric(np.radians(np.asarray(leg_angles_deg, float)), edge)
    r33 = _r33(K1, K2)
    scale = np.maximum(np.abs(K1) + np.abs(K2), 1e-300)
    singular = np.abs(K1.imag) <= tol * scale
    reach = (r33 >= -tol) & ~singular
    return {"reachable": reach, "home_singular": singular, "r33": r33}


@shared_result
def figure_1_reach_law():
    r"""When a robot assembled as in Figure 1 can reach a self-motion, for every layout, proved step by step.

    Figure 1's pose is the flat, unturned platform, q = (1, 0, 0, 0) (wherever it sits: det A
    depends on the orientation only).  With the general factorization
    det A = (e^3/4) ``|q|^2`` R33 L (:func:`ppps.singularity.general_parallel_singularity`) and
    the theorem of the module docstring:

    1. at q = 1, R33 = 1 and L = sqrt(3) X_1, with X_1 = (2/e) Im K_1 (the coefficient X_1 of the
       general factorization);
    2. Im K_1 = det[u_i, u_i . C_i] for the vertices C_i = V_i + P of the flat platform placed
       anywhere (sum lambda_i u_i = 0): it vanishes exactly when the three lines through the C_i
       along the horizontal actuated directions n_i have a common point;
    3. a self-motion borders Figure 1's aspect (R33 > 0) exactly when its tilt is not negative,
       and the self-motions' R33 is not negative exactly when ‖K_1‖ is at most ‖K_2‖, i.e. when
       lambda_1 lambda_2 lambda_3 is not positive (‖K_1‖^2 - ‖K_2‖^2 = 2 sqrt(3) e^2 lambda_1 lambda_2 lambda_3).

    So a robot assembled as in Figure 1 reaches a self-motion without crossing a parallel
    singularity exactly when lambda_1 lambda_2 lambda_3 is not positive and X_1 is not zero.

    Returns
    -------
    ppps.laws.Derivation
        Its ``data`` holds ``X_1`` (in c_i, s_i, from the general factorization).

    Examples
    --------
    >>> law = figure_1_reach_law()
    >>> law.holds, [s.title for s in law.steps]
    (True, ["Figure 1's pose in det A", 'the horizontal lines of action', "the self-motions Figure 1's aspect borders"])
    """
    import time

    from .laws import Derivation, _abs2, _re_im, _step, _zero, general_layout
    from .singularity import general_parallel_singularity
    start = time.process_time()
    G, Gs = general_layout(), general_parallel_singularity()
    e, circ = G.edge, G.circles
    q1, q2, q3, q4 = S.quaternion
    home = {q1: 1, q2: 0, q3: 0, q4: 0}
    # X_1, in c_i, s_i: the layout factor's coefficient of q1^2 over sqrt(3) (GeneralSingularity.coefficients
    # writes the same coefficient with the leg angles, as the book displays it)
    X1 = sp.expand(sp.Poly(Gs.layout_factor, *S.quaternion).coeff_monomial(q1**2) / sp.sqrt(3))
    X1_theta = Gs.coefficients["upright"][0]
    im_K1 = _re_im(G.K1)[1]
    ok1 = (sp.expand((q1**2 - q2**2 - q3**2 + q4**2).subs(home)) == 1
           and _zero(Gs.determinant.subs(home) - sp.sqrt(3) / 4 * e**3 * X1, circ)
           and _zero(X1 - 2 * im_K1 / e, circ))
    steps = [_step(
        "Figure 1's pose in det A",
        r"At Figure 1's orientation $q = (1, 0, 0, 0)$ the general factorization has $R_{33} = 1$ and leaves the "
        r"layout factor $L = \sqrt3\,X_1$, where $X_1$ is a coefficient of the general factorization and "
        r"equals $\tfrac{2}{e}\operatorname{Im}K_1$:",
        r"\begin{gathered}\det\mathbf A\big|_{q = (1, 0, 0, 0)} = \tfrac{\sqrt3}{4}\,e^3 X_1 = "
        r"\tfrac{\sqrt3}{2}\,e^2 \operatorname{Im} K_1, \\ X_1 = " + sp.latex(X1_theta) + r"\end{gathered}", ok1,
        r"substitution of $q = (1, 0, 0, 0)$ into the general $\det\mathbf A$, and reduction modulo $c_i^2 + s_i^2 = 1$")]
    px, py = sp.symbols("p_x p_y", real=True)
    M = sp.Matrix([[c, s, c * (V[0] + px) + s * (V[1] + py)] for c, s, V in zip(G.cos, G.sin, G.points)])
    ok2 = _zero(sp.expand(M.det()) - im_K1, circ)
    # the concurrency d = sum lambda_i rho_iy of Figure 1's actuated values (rho_iy = n_i . C_i) is Re K_1
    d_home = sum(l * (n[0] * (V[0] + px) + n[1] * (V[1] + py)) for l, n, V in zip(G.lam, G.n, G.points))
    ok2 = ok2 and _zero(sp.expand(d_home) - _re_im(G.K1)[0], circ)
    steps.append(_step(
        "the horizontal lines of action",
        r"The horizontal actuated joint of leg $i$ pushes the vertex $\mathbf C_i$ along $n_i$, so its line of "
        r"action is $\{p : u_i\cdot p = u_i\cdot\mathbf C_i\}$ in plan view, $u_i = (c_i, s_i)$ the direction of the "
        r"passive axis. For the flat platform placed anywhere, $\mathbf C_i = \mathbf V_i + \mathbf P$, the "
        r"determinant of the three lines is $\operatorname{Im}K_1$ (the position drops out because "
        r"$\sum_i \lambda_i u_i = 0$): Figure 1's pose is singular exactly when the three lines have a common point, "
        r"about which the platform can start to turn with every horizontal actuator locked. The concurrency "
        r"$d = \sum_i \lambda_i\rho_{iy}$ of Figure 1's actuated values is $\operatorname{Re}K_1$ in the same way, and "
        r"$a + \mathrm{i}b = K_1$ there: where $K_1 = 0$ Figure 1's pose lies on a self-motion itself.",
        r"\begin{gathered}\det\begin{bmatrix} c_i & s_i & u_i\cdot(\mathbf V_i + \mathbf P)\end{bmatrix}_{i = 1, 2, 3}"
        r" = \operatorname{Im} K_1, \\ \textstyle\sum_i \lambda_i\, n_i\cdot(\mathbf V_i + \mathbf P) = "
        r"\operatorname{Re} K_1 \quad\text{for every } \mathbf P\end{gathered}", ok2,
        r"reduction modulo $c_i^2 + s_i^2 = 1$, with the position $(p_x, p_y)$ as symbols"))
    lam = sp.expand(G.lam[0] * G.lam[1] * G.lam[2])
    ok3 = _zero(_abs2(G.K1) - _abs2(G.K2) - 2 * sp.sqrt(3) * e**2 * lam, circ)
    steps.append(_step(
        "the self-motions Figure 1's aspect borders",
        r"Figure 1's pose has $R_{33} = 1 > 0$. A self-motion borders the two aspects of its side of $R_{33} = 0$, "
        r"and all four when it is vertical (`ppps.aspects`), and a path inside an aspect reaches every point of "
        r"its closure; so a robot assembled as in Figure 1 reaches a self-motion without crossing a parallel "
        r"singularity exactly when the self-motion's $R_{33} = (|K_2| - |K_1|)/(|K_1| + |K_2|)$ is not negative, "
        r"that is when $|K_1| \le |K_2|$:",
        r"|K_1|^2 - |K_2|^2 = 2\sqrt3\,e^2\,\lambda_1\lambda_2\lambda_3", ok3,
        r"reduction modulo $c_i^2 + s_i^2 = 1$"))
    return Derivation(
        title="When Figure 1's assembly reaches a self-motion",
        result=(r"\text{Figure 1's assembly reaches a self-motion without crossing a parallel singularity} \iff "
                r"\lambda_1\lambda_2\lambda_3 \le 0 \ \text{and}\ X_1 \ne 0"),
        scope="every layout with horizontal passive axes, any edge; Figure 1's pose q = (1, 0, 0, 0)",
        steps=tuple(steps), seconds=time.process_time() - start, data={"X_1": X1})


@functools.lru_cache(maxsize=None)
def _x1_numeric():
    from .singularity import LAYOUT_COS, LAYOUT_SIN
    return sp.lambdify(LAYOUT_COS + LAYOUT_SIN, figure_1_reach_law().data["X_1"], "numpy")


def figure_1_layout_factor(leg_angles_deg):
    """X_1 of :func:`figure_1_reach_law` at given layouts (vectorized): Figure 1's pose is singular where it is 0.

    Parameters
    ----------
    leg_angles_deg : array (..., 3)
        Leg angles in degrees.

    Returns
    -------
    numpy.ndarray
        X_1 = (2/e) Im K_1, of shape (...); its zero set is a curve of the layout plane.

    Examples
    --------
    >>> [round(float(x), 9) + 0.0 for x in figure_1_layout_factor([[0, 120, -120], [0, 30, -120]])]
    [3.0, 0.0]
    """
    t = np.radians(np.asarray(leg_angles_deg, float))
    c, s_ = np.cos(t), np.sin(t)
    return np.asarray(_x1_numeric()(c[..., 0], c[..., 1], c[..., 2], s_[..., 0], s_[..., 1], s_[..., 2]), float) + 0.0 * t[..., 0]


def reach_finding(step_deg: float = 5.0, tol: float = 1e-9) -> Finding:
    r"""The law of :func:`figure_1_reach_law` as a finding, checked at every layout of the map's grid.

    On the grid of :func:`ppps.atlas.layout_plane_map` (leg 1 at 0, ``step_deg``) the law's condition (lambda_1 lambda_2 lambda_3 not
    positive, X_1 not zero) is compared with :func:`home_reaches_self_motion` (the sign of the tilt computed from
    K_1 and K_2, and Im K_1), layout by layout.

    Examples
    --------
    >>> f = reach_finding()
    >>> f.id, f.standing
    ('aspects-reach-law', 'proved')
    """
    law = figure_1_reach_law()
    if not law.holds:  # pragma: no cover - guards the proof
        raise ArithmeticError(f"{law.title}: a step fails: {[s.title for s in law.steps if not s.holds]}")
    from .atlas import layout_plane_map
    grid = layout_plane_map(float(step_deg))
    T2, T3 = np.meshgrid(grid["theta2"], grid["theta3"])
    theta = np.stack([np.zeros_like(T2), T2, T3], axis=-1)
    rad = np.radians(theta)
    distinct = ~np.isnan(grid["r33"])  # the map leaves out the points with two legs along one direction
    lam = np.sin(rad[..., 2] - rad[..., 1]) * np.sin(rad[..., 0] - rad[..., 2]) * np.sin(rad[..., 1] - rad[..., 0])
    x1 = figure_1_layout_factor(theta)
    by_law = (lam <= tol) & (np.abs(x1) > tol)
    direct = home_reaches_self_motion(theta, tol=tol)
    if not np.array_equal(by_law[distinct], direct["reachable"][distinct]):  # pragma: no cover - guards the check
        raise ArithmeticError("the reach law disagrees with the layout-plane computation")
    n, yes, singular = int(distinct.sum()), int(by_law[distinct].sum()), int((np.abs(x1) <= tol)[distinct].sum())
    from .laws import tilt_class_laws
    n_upright = len(tilt_class_laws()["upright horizontal"].points)
    return Finding(
        id="aspects-reach-law",
        statement=(r"A robot assembled as in Figure 1 can reach its self-motions without crossing a parallel singularity "
                   r"exactly when $\lambda_1\lambda_2\lambda_3 \le 0$, with $\lambda_i = \sin(\theta_k - \theta_j)$ for "
                   r"$(i, j, k)$ cyclic (the self-motions face up or stand vertical, $R_{33} \ge 0$), and Figure 1's pose"
                   r" is not itself singular. Figure 1's pose is singular exactly when the lines of action of the three "
                   r"horizontal actuators, through the vertices of the flat platform, have a common point: "
                   r"$\operatorname{Im}K_1 = 0$, or $X_1 = 0$ in the general factorization of $\det\mathbf A$, a curve of"
                   r" the layout plane and not a region. Where $\lambda_1\lambda_2\lambda_3 > 0$ the self-motions face "
                   r"down and every path to them from Figure 1's pose crosses the vertical platform $R_{33} = 0$. Where "
                   r"$K_1 = 0$ (the upright horizontal class, "
                   + f"{_NUMBER_WORDS.get(n_upright, str(n_upright))} point{'s' if n_upright != 1 else ''} of the "
                   r"layout plane) Figure 1's pose, singular, lies on an upright self-motion itself."),
        scope="every layout with horizontal passive axes (three distinct leg directions, any edge), Figure 1's pose",
        standing="proved",
        method=f"{len(law.steps)} exact steps on the general layout, with the aspect theorem",
        function="ppps.aspects.figure_1_reach_law",
        checks=(f"on the {step_deg:g}° grid the law's condition agrees with the tilt and $\\operatorname{{Im}}K_1$ "
                f"computed from $K_1$, $K_2$ at every one of the {n} layouts: yes at {yes}, Figure 1's pose "
                f"singular at {singular}",))


# ---------------------------------------------------------------------------
# Findings
# ---------------------------------------------------------------------------
def _slug(name: str) -> str:
    s = re.sub(r"-(?=\d)", "m", name.lower())
    return re.sub(r"[^a-z0-9]+", "-", s).strip("-")


def _listing(items, sep: str = ", ") -> str:
    items = list(items)
    if len(items) <= 2:
        return " and ".join(items)
    return sep.join(items[:-1]) + sep + "and " + items[-1]


def _angle(a) -> str:
    return str(a).replace("-", "−") + "°"


def _design_phrase(design: Design) -> str:
    """``the paper's design`` or ``the layout (0°, 90°, −90°)``, with the edge when it is not 1."""
    if design.name == "paper":
        return "the paper's design"
    text = "the layout (" + ", ".join(_angle(a) for a in design.leg_angles_deg) + ")"
    return text + (f" with edge {design.edge}" if design.edge != 1 else "")


def _designs_phrase(designs) -> str:
    phrases = [_design_phrase(d) for d in designs]
    return _listing(phrases, sep="; " if len(phrases) > 2 else ", ")


def _aspect_words(indices) -> str:
    indices = list(indices)
    if len(indices) == 4:
        return "all four aspects"
    return ("aspect " if len(indices) == 1 else "aspects ") + _listing(str(i) for i in indices)


def _tilt_words(r33: float, plural: bool = False) -> str:
    """``flipped horizontal platform``, ``vertical platforms``, ``platform tilted to $R_{33} = 0.4693$``, ..."""
    from .atlas import tilt_class
    kind = tilt_class(r33)
    noun = "platforms" if plural else "platform"
    if kind in ("flipped horizontal", "upright horizontal", "vertical"):
        return f"{kind} {noun}"
    return f"{noun} tilted to $R_{{33}} = {r33:.4f}$"


_NUMBER_WORDS = {0: "no", 1: "one", 2: "two", 3: "three", 4: "four"}


def aspect_findings(designs) -> list:
    r"""The results on aspects as :class:`ppps.findings.Finding` objects, for a list of designs.

    ``aspects-count`` and ``aspects-uniqueness`` hold for every layout (proved, with each design's
    checks); ``aspects-home-NAME`` (one per design) says where Figure 1's pose and the home
    assembly modes are, which aspects the self-motions border, and whether a robot assembled as in
    Figure 1 can reach a self-motion without crossing a parallel singularity.

    Examples
    --------
    >>> from ppps import paper_design
    >>> fs = aspect_findings([paper_design()])
    >>> [f.id for f in fs]
    ['aspects-count', 'aspects-uniqueness', 'aspects-home-paper']
    >>> print(fs[2].statement)  # doctest: +NORMALIZE_WHITESPACE
    For the paper's design, Figure 1's pose lies in aspect 1 ($R_{33} > 0,\ \det\mathbf{A} > 0$); at the home
    actuation the other isolated assembly mode lies in aspect 2; the self-motion (flipped horizontal platform)
    borders aspects 3 and 4 only, so a robot assembled as in Figure 1 cannot reach a self-motion without first
    crossing the parallel singularity $R_{33} = 0$ (a vertical platform).
    """
    designs = [require_design(d, "designs[i]") for d in designs]
    if not designs:
        raise ValueError("aspect_findings needs at least one design")
    results = [aspects(d) for d in designs]
    names = _designs_phrase(designs)
    counts = sorted({r.count for r in results})
    if len(counts) == 1:
        count_statement = (
            "For every layout with horizontal passive axes the non-singular orientations form exactly "
            f"{_NUMBER_WORDS.get(counts[0], str(counts[0]))} aspects, one for each sign pattern of $R_{{33}}$ and "
            f"$\\det\\mathbf{{A}}$, and each of them is connected. The argument rests on the factorization of "
            "$\\det\\mathbf{A}$, proved for the general layout; its identities were also checked exactly in the "
            f"number field of {names}.")
    else:  # pragma: no cover - the count is four for every layout
        count_statement = "The numbers of aspects differ: " + "; ".join(
            f"{_design_phrase(r.design)} has {r.count}" for r in results) + "."
    checks = []
    for r in results:
        g = r.grid
        joined = (f", joined into {g['components']} by {g['paths']} exhibited paths of {g['path_samples']} samples "
                  "each" if g["paths"] else ", with no path left to exhibit")
        checks.append(
            f"{_design_phrase(r.design)}: union-find on a Hopf grid of {' × '.join(str(n) for n in g['resolution'])} "
            f"points (seed {g['seed']}) finds {g['grid_components']} connected sets of non-singular orientations"
            + joined)
        exact = [CERTIFICATE_WORDS.get(k, k) for k, v in r.certificate.items() if v is True]
        checks.append(f"{_design_phrase(r.design)}, exactly: " + "; ".join(exact))
    out = [Finding(
        id="aspects-count", statement=count_statement,
        scope="every layout with horizontal passive axes (three distinct leg directions, any edge)",
        standing="proved", method=results[0].method, function="ppps.aspects.aspects", checks=tuple(checks))]
    sharing_checks = tuple(
        f"{_design_phrase(r.design)}: {r.sharing['actuations']} random actuations (seed {r.sharing['seed']}), "
        f"{r.sharing['shared']} with two modes in one aspect; the {r.sharing['modes'].get('4', 0)} with four modes "
        f"fill the four aspects in {r.sharing['all_four']} cases" for r in results)
    out.append(Finding(
        id="aspects-uniqueness",
        statement=("For every layout with horizontal passive axes no two assembly modes of one actuation lie in one "
                   "aspect, so every aspect is a uniqueness domain and no non-singular assembly-mode change exists: "
                   "the modes with one sign of $R_{33}$ are the two roots of one equation "
                   "$a\\cos\\varphi + b\\sin\\varphi = d$ in the turn $\\varphi$ about the vertical, and "
                   "$\\det\\mathbf{A}$ is a multiple of the derivative of its left side."),
        scope="every layout with horizontal passive axes (three distinct leg directions, any edge)",
        standing="proved",
        method=(r"$L = \tfrac{2\sqrt3}{e}\,\operatorname{Im}(K_1\bar\mu + K_2\bar\eta)$ for a symbolic layout "
                r"($e$ the edge, $\mu$, $\eta$, $K_1$, $K_2$ as in the count of the aspects), exactly: it is, up to a "
                r"positive constant, the derivative in $\varphi$ of the left side of the planar equation of the direct "
                r"kinematics, which has opposite signs at its two roots"),
        function="ppps.aspects.aspects", checks=sharing_checks))
    out.extend(_home_finding(r) for r in results)
    return out


def _home_finding(r: Aspects) -> Finding:
    d = r.design
    if r.home:
        where = f"Figure 1's pose lies in aspect {r.home} (${r.aspect(r.home).latex()}$)"
    else:
        where = "Figure 1's pose is itself a parallel singularity"
    isolated = [m for m in r.home_modes if m["kind"] == "isolated"]
    others = [m["aspect"] for m in isolated if not m["figure_1"] and m["aspect"]]
    families = [m for m in r.home_modes if m["kind"] == "self-motion"]
    home_parts = []
    if isolated:
        mode_word = "mode lies" if len(others) == 1 else "modes lie"
        prefix = "the other isolated assembly " if len(others) < len(isolated) else "the isolated assembly "
        if others:
            home_parts.append(prefix + mode_word + " in " + _aspect_words(sorted(others))
                              + (", one in each" if len(others) > 1 else ""))
    for f in families:
        home_parts.append(f"the self-motion ({_tilt_words(f['r33'])}) borders {_aspect_words(f['borders'])}"
                          + (" only" if len(f["borders"]) < 4 else ""))
    home_text = ("at the home actuation " + "; ".join(home_parts)) if home_parts else ""
    groups = {}
    for s in r.self_motions:
        groups.setdefault((_tilt_words(s.r33), s.borders), []).append(s)
    motion_parts = []
    if not families:
        for (tilt, borders), members in groups.items():
            many = len(members) > 1
            motion_parts.append(
                (f"its {_NUMBER_WORDS.get(len(members), str(len(members)))} self-motions "
                 f"({_tilt_words(members[0].r33, True)}) border " if many else f"its self-motion ({tilt}) borders ")
                + _aspect_words(borders)
                + (" only" if len(borders) < 4 else ""))
    reach = [s for s in r.self_motions if s.reachable]
    if r.home and not reach:
        tail = ("so a robot assembled as in Figure 1 cannot reach a self-motion without first crossing the parallel "
                "singularity $R_{33} = 0$ (a vertical platform)")
    elif r.home:
        tail = ("so a robot assembled as in Figure 1 can reach "
                + ("every" if len(reach) == len(r.self_motions) else "a")
                + " self-motion along a path that crosses no parallel singularity before it arrives")
    else:
        tail = "so a robot assembled as in Figure 1 already stands on a parallel singularity"
    middle = "; ".join(p for p in (home_text, *motion_parts) if p)
    statement = f"For {_design_phrase(d)}, {where}; " + (f"{middle}, " if middle else "") + f"{tail}."
    samp = []
    for s in r.self_motions:
        samp.append(f"self-motion {s.component}: aspects {', '.join(map(str, s.sampled['observed']))} found among "
                    f"{s.sampled['postures']} postures × {s.sampled['perturbations']} perturbations of "
                    f"{s.sampled['radius']:g} rad (seed {r.sharing['seed']})")
        path = s.sampled.get("path_from_figure_1")
        if path:
            samp.append(f"self-motion {s.component}: an exhibited path of {path['samples']} samples from Figure 1's "
                        f"pose stays in aspect {r.home} until it arrives" if path["stays"] else
                        f"self-motion {s.component}: the exhibited path from Figure 1's pose left aspect {r.home}")
    return Finding(
        id=f"aspects-home-{_slug(d.name)}", statement=statement,
        scope="one design, legs at " + ", ".join(_angle(a) for a in d.leg_angles_deg) + f", edge {d.edge}",
        standing="proved",
        method=(r"exact signs of $R_{33}$ and $\det\mathbf A$ at $q = (1, 0, 0, 0)$ and at the assembly modes; a "
                r"self-motion borders the two aspects with the sign of its $R_{33}$ (all four if its $R_{33}$ is "
                r"zero); a path inside an aspect reaches every point of its closure"),
        function="ppps.aspects.aspects", checks=tuple(samp))
