"""Where the self-motions live in orientation space: the Groebner elimination (paper, end of §3, Eq. (23)).

The paper adds the self-motion conditions to the constraint equations and eliminates the
actuated joints, the position and q1, keeping q2, q3, q4.  Here the conditions are those of
one computed self-motion component (:func:`ppps.selfmotion.self_motion_conditions`), so the
same elimination runs for every layout; the general Groebner tools are in :mod:`ppps.groebner`.

When a component's generators hold named square roots (a layout whose field has no radical
form, see :mod:`ppps.numberfield`), each root becomes an extra variable with its square
relation; the ring then also holds the conjugate components, and the eliminated ideal
describes their union.
"""
from __future__ import annotations

import functools

import sympy as sp

from . import symbols as S
from .algebra import unit_norm
from .design import Design, require_design
from .groebner import ELIMINATED, KEPT, TimedBasis, eliminate, groebner_timed
from .kinematics import constraint_equations
from .numberfield import STEP_SECONDS, remembers_limits, time_budget
from .groebner import available_engines
from .selfmotion import self_motion_conditions, self_motion_union

__all__ = ["lowered", "real_components", "elimination_parameter", "elimination_relations", "self_motion_pieces", "substituted_system", "self_motion_system", "self_motion_elimination", "self_motion_orientations",
           "self_motion_conditions_on_pose", "orientations_modulo_sign", "numeric_constants", "constant_value",
           "family_quaternions", "basis_residual", "fibre_ranks", "joint_spread", "condition_residuals",
           "vanishing_order", "curve_and_surface", "against_singularity", "touches_sphere_along", "real_points",
           "pose_conditions", "elimination_is_reduced", "elimination_members", "missing_without_norm",
           "lies_on_piece", "tilts_along", "on_some_surface", "curve_for_drawing", "piece_information",
           "spread_along_circle", "sample_families", "circle_poses", "det_at_orientations",
           "random_unit_quaternions"]


def real_components(design: Design) -> list:
    """The self-motion components of ``design`` that have real points.

    Examples
    --------
    >>> from ppps import paper_design
    >>> [c.branch for c in real_components(paper_design())]
    ['flipped']
    """
    return [c for c in self_motion_conditions(require_design(design)) if c.real]


def _component(design, component):
    comps = real_components(design)
    if not comps:
        raise ValueError(f"design {design.name!r} has no real self-motion component")
    if isinstance(component, bool) or not isinstance(component, int) or not 0 <= component < len(comps):
        raise ValueError(f"component must be an index from 0 to {len(comps) - 1}, got {component!r}")
    return comps[component]


def self_motion_system(design: Design, component: int = 0, with_unit_norm: bool = True) -> list:
    """The polynomials whose common zeros are the poses of one self-motion component.

    The six constraint equations (Eqs. (12)-(17)), the exact generators of the real
    self-motion component number ``component`` and, unless ``with_unit_norm`` is False,
    the unit-norm relation of the quaternion.

    Examples
    --------
    >>> from ppps import paper_design
    >>> len(self_motion_system(paper_design()))
    10
    """
    require_design(design)
    comp = _component(design, component)
    conditions = comp.exact_generators()
    polys = list(constraint_equations(design)) + conditions
    if with_unit_norm:
        polys.append(unit_norm())
    return polys


@remembers_limits
@functools.lru_cache(maxsize=None)
def _elimination(design, component, with_unit_norm, engine):
    label = "elimination ideal in (q2, q3, q4)" + ("" if with_unit_norm else ", without the unit norm")
    if engine == "auto":
        heavy = design.field.degree > 4 or any(c.constants for c in real_components(design))
        engine = "singular" if heavy and "singular" in available_engines() else "sympy"
    comp = _component(design, component)
    with time_budget(design, f"Groebner elimination of the self-motion system ({engine})", STEP_SECONDS):
        if not comp.constants and design.field.degree <= 4:
            return eliminate(self_motion_system(design, component, with_unit_norm), ELIMINATED, KEPT, engine, label)
        # two steps: the actuated joints are linear (rho = function of the pose), so substituting the
        # constraint equations eliminates them exactly; the conditions are then free of x, y, z
        if not comp.constants:
            polys = _conditions_on_pose(design, comp.generators)
            params = ()
        else:
            # the tilt (R31, R32) = (X, Y) of the component is a root of polynomials over the field:
            # keep X, Y as the smallest variables with those relations (all conjugate components at once)
            from .geometry import rotation_matrix
            from .selfmotion import _tilt_points
            kept_xy, X, Y = _tilt_points(design, symbols_only=True)
            R = rotation_matrix(S.quaternion)
            polys = _conditions_on_pose(design, comp.generators[:1]) + [sp.expand(R[2, 0] - X), sp.expand(R[2, 1] - Y)]
            polys += [design.field.from_generator(k) for k in kept_xy]
            params = (X, Y)
        if with_unit_norm:
            polys.append(unit_norm())
        return eliminate(polys, (S.q1,), KEPT + params, engine, label + " (joints substituted first)")


def self_motion_elimination(design: Design, with_unit_norm: bool = True, engine: str = "auto",
                            component: int = 0) -> TimedBasis:
    """Eq. (23) recomputed and timed: the elimination ideal of :func:`self_motion_system` in q2, q3, q4.

    Lex order :data:`ppps.groebner.ELIMINATION_ORDER`; algebraic constants (sqrt(3) as ``s``,
    the design's generator gamma_N) are the smallest variables.  ``engine="auto"`` takes
    Singular (when installed) for a field of degree above four or a component with named
    roots, SymPy otherwise.
    """
    require_design(design)
    comp = _component(design, component)
    # components with named roots share one computation (their conjugates are all in it)
    key = -1 if comp.constants else component
    return _elimination(design, key if key >= 0 else 0, with_unit_norm, engine)


def _without_constants(basis: TimedBasis) -> TimedBasis:
    """The basis elements in q2, q3, q4 that involve no algebraic constant's relation alone."""
    kept = tuple(e for e in basis.exprs if e.free_symbols & set(KEPT))
    gens = tuple(g for g in basis.gens if g in KEPT)
    return TimedBasis(kept, gens, basis.order, basis.seconds, basis.engine, basis.label, basis.full_size)


def self_motion_orientations(design: Design, component: int = 0):
    """The reduced lex basis (q2 > q3 > q4) of the orientations of a self-motion component (Eq. (23)).

    Elimination of the actuated joints, the position and q1 from the constraint
    equations, the component's generators and the unit-norm relation.  A SymPy
    ``GroebnerBasis`` when the basis has rational coefficients; otherwise the
    :class:`~ppps.groebner.TimedBasis` of the elimination in the reader's form
    (:func:`lowered`), whose generators then include the design constant gamma_N and, for a
    component whose tilt needs roots outside the field, the tilt (X, Y) = (R31, R32)
    with its defining polynomials.

    Examples
    --------
    >>> from ppps import paper_design
    >>> G = self_motion_orientations(paper_design())
    >>> G.gens, len(G.exprs)
    ((q2, q3, q4), 5)
    >>> G.exprs[-1]
    q4**3 - q4
    """
    elim = self_motion_elimination(design, component=component)
    extras = [g for g in elim.gens if g not in KEPT]
    if not extras:
        return elim.basis()
    return lowered(design, elim)


def lowered(design: Design, elim: TimedBasis) -> TimedBasis:
    """An elimination basis in the reader's form: ``s`` back to sqrt(3), the field's generator
    to radicals (radical fields) or kept as the design constant gamma_N; relations dropped."""
    K = design.field
    back = {sp.Symbol("s"): sp.sqrt(3)}
    exprs = tuple(K.from_generator(sp.expand(e.xreplace(back))) for e in elim.exprs if e.free_symbols & set(KEPT))
    gens = tuple(g for g in elim.gens if g != sp.Symbol("s") and (K.radicals is False or g != K.generator))
    return TimedBasis(exprs, gens, elim.order, elim.seconds, elim.engine, elim.label, elim.full_size)


def _joint_values(design):
    values = {}
    for eq in constraint_equations(design):
        (rho,) = [a for a in S.actuated if eq.has(a)]
        values[rho] = sp.solve(eq, rho)[0]
    return values


def _conditions_on_pose(design, conditions) -> list:
    """Conditions on the actuated joints written in the pose, reduced in the design's field."""
    K = design.field
    values = _joint_values(design)
    out = [K.reduce(K.to_generator(sp.expand(c.subs(values)))) for c in conditions]
    if any(e.free_symbols & set(S.position) for e in out):  # pragma: no cover - sum lambda_i n_i = 0
        raise RuntimeError("the self-motion conditions on the pose depend on the position")
    return out


def self_motion_conditions_on_pose(design: Design, component: int = 0) -> list:
    """The self-motion conditions written in the pose: joints replaced by the constraint equations.

    Each constraint equation is ``rho - (function of the pose)`` for one
    actuated joint; substituting these into the conditions of
    :func:`ppps.selfmotion.self_motion_conditions` gives polynomials in the
    pose alone; they are returned row-reduced (the same linear span, hence the
    same ideal).  For the paper's design they are q1*q2 + q3*q4,
    q1*q3 - q2*q4 and q1*q4: free of x, y, z (paper, section 3, last paragraph).

    Examples
    --------
    >>> from ppps import paper_design
    >>> self_motion_conditions_on_pose(paper_design())
    [q1*q2 + q3*q4, q1*q3 - q2*q4, q1*q4]
    """
    require_design(design)
    K = design.field
    comp = _component(design, component)
    joint_values = {}
    for eq in constraint_equations(design):
        (rho,) = [a for a in S.actuated if eq.has(a)]
        joint_values[rho] = sp.solve(eq, rho)[0]
    on_pose = [sp.expand(g.subs(joint_values)) for g in comp.generators]
    if not K.radicals:
        # coefficients in K (gamma_N) and the component's named roots: reduce, keep the roots named
        names = [n for n, _ in comp.constants]
        out = []
        for p in on_pose:
            p = K.reduce(K.to_generator(p))
            poly = sp.Poly(p, *S.pose)
            out.append(sp.expand(sum(K.reduce(c) * sp.Mul(*[v**k for v, k in zip(S.pose, m)])
                                     for m, c in poly.terms())))
        if any(e.free_symbols & set(S.position) for e in out):  # pragma: no cover - sum lambda_i n_i = 0
            raise RuntimeError("the self-motion conditions on the pose depend on the position")
        del names
        return out
    monomials = sorted(set().union(*(sp.Poly(p, *S.pose).monoms() for p in on_pose)), reverse=True)
    matrix = sp.Matrix([[sp.Poly(p, *S.pose).coeff_monomial(m) for m in monomials] for p in on_pose])
    rref, pivots = matrix.rref(simplify=True)
    rows = [sum((sp.nsimplify(rref[i, j]) * sp.Mul(*[v**k for v, k in zip(S.pose, m)])
                 for j, m in enumerate(monomials)), sp.Integer(0)) for i in range(len(pivots))]
    return [sp.expand(r) for r in rows]


def elimination_parameter(design: Design, elim: TimedBasis):
    """The field generator among an elimination basis's variables and its minimal polynomial.

    ``(None, None)`` when the basis has rational coefficients; ``(s, s**2 - 3)`` for
    sqrt(3) written as ``s``; ``(gammaN, minimal polynomial)`` for the design's generator.
    """
    for g in elim.gens:
        if str(g) == "s":
            return g, g**2 - 3
        if g == design.field.generator:
            return g, design.field.minimal_polynomial
    return None, None


def elimination_relations(design: Design, component: int = 0) -> list:
    """The polynomials in the extra variables that complete an elimination basis.

    :func:`self_motion_elimination` returns only the elements involving q2, q3, q4; its other
    variables (the field's generator, and for a component with named roots the tilt X, Y) satisfy
    these relations: the generator's minimal polynomial and the polynomials defining the tilt.
    """
    elim = self_motion_elimination(design, component=component)
    par, mp = elimination_parameter(design, elim)
    rel = [mp] if par is not None else []
    if sp.Symbol("X") in elim.gens:
        from .selfmotion import _tilt_points
        kept, _, _ = _tilt_points(design, symbols_only=True)
        rel = list(kept) + rel
    return rel


def self_motion_pieces(design: Design, component: int = 0, with_unit_norm: bool = True):
    """The irreducible pieces of the zero set of an elimination basis (Eq. (23)), over the design's field.

    Rational bases are split by :func:`ppps.groebner.components` (factorizing Groebner bases over
    Q); bases with the field's generator among their variables by
    :func:`ppps.groebner.components_over_field` (Singular over the field itself).  Returns
    ``None`` for a basis that keeps the tilt (X, Y) of components with named roots (that split,
    over a field of degree six in five variables, exceeds the time budget).
    """
    from .groebner import components, components_over_field
    elim = self_motion_elimination(design, component=component, with_unit_norm=with_unit_norm)
    par, mp = elimination_parameter(design, elim)
    if sp.Symbol("X") in elim.gens:
        return None
    with time_budget(design, "split of the zero set into irreducible pieces", STEP_SECONDS):
        if par is None:
            return components(elim.exprs, KEPT)
        return components_over_field(elim.exprs, KEPT, par, mp)


def substituted_system(design: Design, component: int = 0, with_unit_norm: bool = True) -> tuple:
    """The self-motion system with the actuated joints substituted: ``(polys, gens)``.

    Each constraint equation is ``rho - (function of the pose)`` with coefficient one, so
    replacing the joints by those functions is exact: a polynomial in q lies in the ideal of
    :func:`self_motion_system` exactly when it lies in the ideal of these polynomials (the
    conditions written on the pose and the unit norm; for a component with named roots, the
    tilt (X, Y) = (R31, R32) with its defining polynomials, as in :func:`self_motion_elimination`).
    The generators are q1, q2, q3, q4 (and X, Y); algebraic constants are left to
    :func:`ppps.groebner.groebner_timed`, which lifts them as the elimination does.
    """
    require_design(design)
    comp = _component(design, component)
    if comp.constants:
        from .geometry import rotation_matrix
        from .selfmotion import _tilt_points
        kept_xy, X, Y = _tilt_points(design, symbols_only=True)
        R = rotation_matrix(S.quaternion)
        polys = _conditions_on_pose(design, comp.generators[:1]) + [sp.expand(R[2, 0] - X), sp.expand(R[2, 1] - Y)]
        polys += list(kept_xy)
        gens = (S.q1,) + KEPT + (X, Y)
    else:
        polys = list(self_motion_conditions_on_pose(design, component))
        gens = (S.q1,) + KEPT
    if with_unit_norm:
        polys.append(unit_norm())
    return polys, gens


def orientations_modulo_sign(points, tol: float = 1e-9) -> list:
    """Group points (q2, q3, q4) of the unit ball into orientations.

    A point u with ‖u‖ < 1 is one quaternion (q1 = sqrt(1 - ‖u‖^2) > 0), hence one orientation;
    a point on the unit sphere has q1 = 0, and u and -u are then q and -q, the same rotation.

    Parameters
    ----------
    points : iterable of 3-sequences of numbers
    tol : float

    Returns
    -------
    list of lists
        Each inner list holds the points of one orientation (one point, or u and -u).

    Examples
    --------
    >>> orientations_modulo_sign([(0, 0, 0), (0, 0, 1), (0, 0, -1)])
    [[(0, 0, 0)], [(0, 0, 1), (0, 0, -1)]]
    """
    import numpy as np

    groups = []
    for u in points:
        v = np.array([float(c) for c in u])
        for g in groups:
            w = np.array([float(c) for c in g[0]])
            if abs(v @ v - 1) < tol and np.allclose(v, -w, atol=tol):
                g.append(u)
                break
        else:
            groups.append([u])
    return groups


# ---------------------------------------------------------------------------
# Numbers along the self-motion families: the chapter's numeric checks of the exact results
# ---------------------------------------------------------------------------
def numeric_constants(design: Design) -> dict:
    """Thirty-digit values of the algebraic constants an elimination basis may hold: ``s`` (sqrt(3))
    and the design's field generator.

    Examples
    --------
    >>> from ppps import paper_design
    >>> round(float(numeric_constants(paper_design())[sp.Symbol("s")]), 6)
    1.732051
    """
    K = require_design(design).field
    return {sp.Symbol("s"): sp.sqrt(3).evalf(30), K.generator: sp.Float(K.float_value, 30)}


def constant_value(design: Design, e, constants=()) -> float:
    """The real value of an exact constant of the design (a component's tilt, say): its named square
    roots ``constants`` (pairs name, value) substituted, then the field's constants.

    Examples
    --------
    >>> from ppps import paper_design
    >>> constant_value(paper_design(), sp.Symbol("s") / 2)
    0.8660254037844386
    """
    e = sp.sympify(e)
    for _ in range(3):
        e = e.xreplace(dict(constants))
    return complex(sp.N(e.xreplace(numeric_constants(design)))).real


def family_quaternions(family, phis) -> "np.ndarray":
    """The unit quaternions (q1, q2, q3, q4) of a self-motion family of the direct kinematics at the
    parameters ``phis``: one row per parameter."""
    import numpy as np

    poses = (family.pose(float(phi)) for phi in phis)
    return np.array([[p["q1"], p["q2"], p["q3"], p["q4"]] for p in poses])


def basis_residual(design: Design, elim: TimedBasis):
    """A function of a unit quaternion: the largest absolute value of the elements of ``elim`` there.

    The tilt variables X, Y of a basis that keeps them take the values R31, R32 of the rotation
    (Eq. (1)); the field's constants their numeric values.  Zero on the orientations of the
    self-motion (Eq. (23)).
    """
    import numpy as np

    from .geometry import rotation_matrix

    values = numeric_constants(design)
    X, Y = sp.Symbol("X"), sp.Symbol("Y")
    f = sp.lambdify(elim.gens, [e.xreplace(values) if not (e.free_symbols & set(values)) else e
                                for e in elim.exprs], "numpy")

    def residual(q):
        q = np.asarray(q, dtype=float)
        R = rotation_matrix(q)
        at = {S.q2: q[1], S.q3: q[2], S.q4: q[3], X: R[2, 0], Y: R[2, 1]}
        at.update({g: float(v) for g, v in values.items()})
        return max(abs(complex(v)) for v in f(*[at[g] for g in elim.gens]))
    return residual


def fibre_ranks(design: Design, actuated: dict, family, phis) -> list:
    """Numeric ranks of the Jacobian of the fibre's seven equations (the six constraint equations,
    Eqs. (12)-(17), at the actuated values, and the unit norm) in the seven pose coordinates, at the
    poses of ``family`` with parameters ``phis``: rank six means a one-dimensional fibre there."""
    import numpy as np

    K = design.field
    J = sp.Matrix([K.numeric(e) for e in constraint_equations(design)] + [unit_norm()]).jacobian(list(S.pose))
    J_fun = sp.lambdify(list(S.pose) + list(S.actuated), J, "numpy")
    ranks = []
    for phi in phis:
        p = family.pose(float(phi))
        M = np.array(J_fun(*[p[str(v)] for v in S.pose], *[actuated[str(v)] for v in S.actuated]), dtype=float)
        sv = np.linalg.svd(M, compute_uv=False)
        ranks.append(int((sv > 1e-8 * sv[0]).sum()))
    return ranks


def joint_spread(design: Design, actuated: dict, poses) -> float:
    """The largest change of an actuated joint between ``actuated`` and the inverse kinematics at
    ``poses`` (zero along a self-motion: the actuators stay locked)."""
    import numpy as np

    from .kinematics import inverse_kinematics

    joints = np.array([[inverse_kinematics(design, p)[str(s)] for s in S.actuated] for p in poses])
    return float(np.abs(joints - np.array([actuated[str(s)] for s in S.actuated])).max())


def condition_residuals(design: Design, component, family, phis, generic_q) -> tuple:
    """The largest residual of the component's exact conditions at the actuated values of poses of
    its family (parameters ``phis``), and the smallest largest residual at the generic orientations
    ``generic_q`` (same position): ``(along, generic)``; the first is zero, the second is not."""
    from .kinematics import inverse_kinematics

    values = numeric_constants(design)
    conds = [sp.lambdify(list(S.actuated), design.field.numeric(g).xreplace(values), "numpy")
             for g in component.exact_generators()]

    def worst(pose):
        jv = inverse_kinematics(design, pose)
        return max(abs(complex(c(*[jv[str(s)] for s in S.actuated]))) for c in conds)
    along = max(worst(family.pose(float(t))) for t in phis)
    base = family.pose(0.0)
    generic = min(worst(dict(base, q1=abs(q[0]), q2=q[1], q3=q[2], q4=q[3])) for q in generic_q)
    return along, generic


def vanishing_order(det, q, t, h: float = 1e-3) -> int:
    """The order (0, 1, 2, or 3 for "3 or more") to which the function ``det`` of a quaternion vanishes
    at ``q`` across a curve of tangent ``t`` on the unit 3-sphere (central differences of step ``h``
    in the two directions orthogonal to ``q`` and ``t``).

    Examples
    --------
    >>> import numpy as np
    >>> f = lambda q1, q2, q3, q4: (q1 - q4) * (q1 + q4)
    >>> vanishing_order(f, np.array([0, 1.0, 0, 0]), np.array([0, 0, 1.0, 0]))
    2
    """
    import numpy as np

    q, t = np.asarray(q), np.asarray(t) / np.linalg.norm(t)
    basis = np.linalg.svd(np.array([q, t]))[2][2:]  # the two directions orthogonal to q and t
    if abs(det(*q)) > 1e-8:
        return 0
    d1 = max(abs(det(*(q + h * n)) - det(*(q - h * n))) / (2 * h) for n in basis)
    if d1 > 1e-5:
        return 1
    d2 = max(abs(det(*(q + h * n)) + det(*(q - h * n)) - 2 * det(*q)) / h**2 for n in basis)
    return 2 if d2 > 1e-5 else 3


def curve_and_surface(values) -> str:
    """How a sampled curve meets a surface f = 0, from the values of f along it: "lies on it",
    "misses it", "crosses it" (f changes sign) or "touches it".

    Examples
    --------
    >>> curve_and_surface([0.0, 0.0]), curve_and_surface([1.0, 2.0]), curve_and_surface([-1.0, 0.0, 1.0])
    ('lies on it', 'misses it', 'crosses it')
    """
    import numpy as np

    vals = np.asarray(values, dtype=float)
    if np.abs(vals).max() < 1e-8:
        return "lies on it"
    if np.abs(vals).min() > 1e-3:
        return "misses it"
    if (vals > 1e-9).any() and (vals < -1e-9).any():
        return "crosses it"
    return "touches it"


def against_singularity(design: Design, quaternions, det_constant, det_factors, surfaces) -> dict:
    """A sampled self-motion family against the parallel singularity (Eq. (22)).

    ``quaternions`` are consecutive samples of the family; det A is ``det_constant`` times the
    factors (f, m) of ``det_factors`` (:func:`ppps.singularity.parallel_singularity`), and
    ``surfaces`` are the singularity surfaces in (q2, q3, q4).  Returns ``orders`` (the
    orders of :func:`vanishing_order` met, sorted), ``factor_zero`` (whether each factor vanishes
    along the family) and ``relations`` (:func:`curve_and_surface` for each surface).
    """
    import numpy as np

    K, values = design.field, numeric_constants(design)
    det = det_constant * sp.Mul(*(f**m for f, m in det_factors))
    num_det = sp.lambdify(S.quaternion, K.numeric(det).xreplace(values), "numpy")
    factors = [sp.lambdify(S.quaternion, K.numeric(f).xreplace(values), "numpy") for f, _ in det_factors]
    surf = [sp.lambdify(KEPT, K.numeric(f).xreplace(values), "numpy") for f in surfaces]
    qs = np.asarray(quaternions)
    tang = np.gradient(qs, axis=0)
    return {"orders": sorted({vanishing_order(num_det, q, t) for q, t in zip(qs[::12], tang[::12])}),
            "factor_zero": [max(abs(f(*q)) for q in qs) < 1e-8 for f in factors],
            "relations": [curve_and_surface([f(*q[1:]) for q in qs]) for f in surf]}


def touches_sphere_along(design: Design, surface, quaternions) -> bool:
    """Whether the normals of ``surface`` (in q2, q3, q4) and of the unit sphere are parallel at the
    sampled quaternions (every tenth one): the two surfaces touch along the sampled curve."""
    import numpy as np

    from .groebner import sphere

    values = numeric_constants(design)

    def grad(f):
        return [sp.lambdify(KEPT, sp.diff(design.field.numeric(f).xreplace(values), v), "numpy") for v in KEPT]
    gf, gs = grad(surface), grad(sphere())
    return max(np.linalg.norm(np.cross([float(g(*q[1:])) for g in gf], [float(g(*q[1:])) for g in gs]))
               for q in np.asarray(quaternions)[::10]) < 1e-8


def real_points(piece, values=None) -> tuple:
    """The real points (q2, q3, q4) of a zero-dimensional piece of the zero set, and how many points
    it has in all (complex ones included, :func:`ppps.groebner.numeric_points`): ``(points, count)``.
    The exact points are returned when they are all real; a curve gives ``([], 0)``."""
    from .groebner import numeric_points

    if piece.dimension != 0:
        return [], 0
    pts = numeric_points(piece.exprs, KEPT, values)
    real = [tuple(z.real for z in pt) for pt in pts if all(abs(z.imag) < 1e-9 for z in pt)]
    if piece.points and all(v.is_real for pt in piece.points for v in pt):
        real = [tuple(pt) for pt in piece.points]
    return real, len(pts)


def pose_conditions(design: Design) -> dict:
    """The conditions of each real component written on the pose (:func:`self_motion_conditions_on_pose`),
    by component index; for a component with named roots, its first condition alone (the others fix the
    tilt, which the elimination keeps as R31, R32)."""
    out = {}
    for k, c in enumerate(real_components(design)):
        out[k] = (_conditions_on_pose(design, c.generators[:1]) if c.constants
                  else self_motion_conditions_on_pose(design, k))
    return out


def _named(design):
    return any(c.constants for c in real_components(design))


def elimination_is_reduced(design: Design, elim: TimedBasis, relations) -> bool:
    """Whether an elimination basis with its ``relations`` (:func:`elimination_relations`) is a reduced
    lex basis; for components with named roots, whether its part in q2, q3, q4 is that of the reduced
    lex basis of the basis and the tilt's relations (Singular)."""
    from .groebner import basis_properties

    if _named(design):
        K = design.field
        full = groebner_timed(list(elim.exprs) + [r for r in relations if r.free_symbols != {K.generator}],
                              tuple(g for g in elim.gens if g != K.generator), engine="singular")
        return ({e for e in full.exprs if e.free_symbols & set(KEPT)}
                == {e for e in elim.exprs if e.free_symbols & set(KEPT)})
    return basis_properties(list(elim.exprs) + list(relations), elim.gens, redundancy=False)["is_reduced"]


def basis_checks(design: Design, component: int, elim: TimedBasis, relations) -> dict:
    """The checks of an elimination basis, within one CPU budget: ``reduced``
    (:func:`elimination_is_reduced`), ``member`` and ``engine`` (:func:`elimination_members`).

    Raises
    ------
    ppps.numberfield.ComputationLimitError
        When the two checks together use more than :data:`ppps.numberfield.STEP_SECONDS` of CPU time
        (Singular's normal forms over a field of degree 12 can).
    """
    with time_budget(design, "checks of the elimination basis (reduced, in the ideal)", STEP_SECONDS):
        reduced = elimination_is_reduced(design, elim, relations)
        member, engine = elimination_members(design, component, elim)
    return {"reduced": reduced, "member": member, "engine": engine}


def elimination_members(design: Design, component: int, elim: TimedBasis) -> tuple:
    """Whether each element of ``elim`` lies in the ideal of the whole system (joints substituted
    exactly, :func:`substituted_system`): ``(list of bool, engine)``.  SymPy division by a grevlex basis
    with cofactors checked by expansion where the field is small and rational; Singular normal forms
    otherwise."""
    from .groebner import in_ideal_singular, membership_certificate

    polys, gens = substituted_system(design, component)
    if design.field.degree > 4 or _named(design) or elimination_parameter(design, elim)[0] is not None:
        return in_ideal_singular(elim.exprs, polys, gens)[0], "singular"
    G = groebner_timed(polys, gens, "grevlex")
    return [membership_certificate(g, G.exprs, G.gens, "grevlex").holds for g in elim.exprs], "sympy"


def missing_without_norm(design: Design, elim: TimedBasis, no_norm: TimedBasis) -> list:
    """The indices (from 1) of the elements of ``elim`` that do not vanish on the zero set of the
    elimination without the unit norm ``no_norm`` (with its field generator's minimal polynomial)."""
    from .groebner import vanishes_on

    par, mp = elimination_parameter(design, no_norm)
    basis = list(no_norm.exprs) + ([mp] if par is not None else [])
    return [i for i, g in enumerate(elim.exprs, start=1) if not vanishes_on(g, basis, no_norm.gens)]


def lies_on_piece(design: Design, piece, quaternions) -> bool:
    """Whether sampled quaternions of a family (every twentieth one) lie on a curve piece of the zero set."""
    if piece.dimension != 1:
        return False
    values = numeric_constants(design)
    ev = sp.lambdify(KEPT, [e.xreplace(values) for e in piece.exprs], "numpy")
    return max(abs(complex(v)) for q in quaternions[::20] for v in ev(*q[1:])) < 1e-8


def tilts_along(quaternions) -> list:
    """The tilts (degrees, arccos R33, rounded to six decimals) met along sampled quaternions, sorted.

    Examples
    --------
    >>> tilts_along([(0, 1, 0, 0), (1, 0, 0, 0)])
    [0.0, 180.0]
    """
    import numpy as np

    from .geometry import rotation_matrix

    return sorted({round(float(np.degrees(np.arccos(np.clip(rotation_matrix(q)[2, 2], -1, 1)))), 6)
                   for q in quaternions})


def on_some_surface(design: Design, points, surfaces) -> list:
    """The points (q2, q3, q4) at which some singularity surface vanishes (to 1e-8)."""
    values = numeric_constants(design)
    fs = [sp.lambdify(KEPT, design.field.numeric(f).xreplace(values), "numpy") for f in surfaces]
    return [pt for pt in points if any(abs(f(*pt)) < 1e-8 for f in fs)]


def curve_for_drawing(quaternions, jump: float = 0.3) -> "np.ndarray":
    """Sampled quaternions as a curve in the ball (q2, q3, q4): the sign chosen so that q1 >= 0, and a
    NaN row where consecutive points jump by more than ``jump`` (the curve crosses the sphere)."""
    import numpy as np

    qs = np.asarray(quaternions) * np.where(np.asarray(quaternions)[:, :1] < 0, -1, 1)
    pts = qs[:, 1:].copy()
    jumps = np.linalg.norm(np.diff(pts, axis=0), axis=1) > jump
    return np.insert(pts, np.nonzero(jumps)[0] + 1, np.nan, axis=0) if jumps.any() else pts


def piece_information(design: Design, pieces, group, quaternions) -> list:
    """Per piece of one zero set (:func:`self_motion_pieces`): a dict with the ``piece``, its real
    ``points`` and their ``count`` with the complex ones (:func:`real_points`), and the components of
    ``group`` whose sampled family (``quaternions[k]``) lies on it (``carries``)."""
    values = numeric_constants(design)
    out = []
    for p in pieces:
        pts, count = real_points(p, values)
        out.append(dict(piece=p, points=pts, count=count,
                        carries=[k for k in group if lies_on_piece(design, p, quaternions[k])]))
    return out


def spread_along_circle(design: Design, pose: dict, fibre, phis) -> float:
    """The largest change of an actuated joint along the exact fibre ``fibre`` through ``pose``, at the
    orientations (0, cos t, sin t, 0) of the circle q1 = q4 = 0 (the paper's self-motion), t in ``phis``."""
    import numpy as np

    from .groebner import poses_on_fibre
    from .kinematics import inverse_kinematics

    qs = [(0.0, float(np.cos(t)), float(np.sin(t)), 0.0) for t in phis]
    start = inverse_kinematics(design, {k: float(v) for k, v in pose.items()})
    return joint_spread(design, start, poses_on_fibre(fibre, qs))


def sample_families(design: Design, rng) -> dict:
    """For each real component, actuated values drawn on it (:func:`ppps.selfmotion.component_point`)
    and the direct kinematics there (:func:`ppps.dkm.direct_kinematics`), whose families are the
    self-motions: ``{component index: (actuated, solution)}``."""
    from .dkm import direct_kinematics
    from .selfmotion import component_point

    out = {}
    for k, c in enumerate(real_components(design)):
        act = component_point(design, c, rng)
        out[k] = (act, direct_kinematics(design, act))
    return out


def circle_poses(rng) -> list:
    """Exact poses on the circle q1 = q4 = 0, q2² + q3² = 1 (three Pythagorean points) at random
    rational positions (sevenths between -2 and 2), then one generic pose (q = (1, 1, 1, 1)/2)."""
    R = sp.Rational
    circle = [(0, R(3, 5), R(4, 5), 0), (0, R(5, 13), R(-12, 13), 0), (0, R(-8, 17), R(15, 17), 0)]
    poses = [dict(zip(("x", "y", "z"), [R(int(v), 7) for v in rng.integers(-14, 15, size=3)]),
                  **dict(zip(("q1", "q2", "q3", "q4"), q))) for q in circle]
    return poses + [dict(x=R(1, 3), y=R(-2, 7), z=R(5, 4), q1=R(1, 2), q2=R(1, 2), q3=R(1, 2), q4=R(1, 2))]


def det_at_orientations(design: Design, det, points) -> list:
    """The values of det A (``det``, in q1..q4) at points (q2, q3, q4) of the unit ball, q1 >= 0."""
    import numpy as np

    f = sp.lambdify(S.quaternion, design.field.numeric(det).xreplace(numeric_constants(design)), "numpy")
    points = [tuple(float(c) for c in pt) for pt in points]
    return [f(np.sqrt(max(0.0, 1 - sum(c * c for c in pt))), *pt) for pt in points]


def random_unit_quaternions(rng, n: int) -> "np.ndarray":
    """``n`` unit quaternions drawn uniformly on the 3-sphere (normalized Gaussian vectors), one per row."""
    import numpy as np

    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1)[:, None]
