"""The design atlas: one compact profile per leg layout, the layout-plane map, base rotations.

A *profile* (:func:`layout_profile`) gathers, for one design, what a designer asks of a 3-PPPS
layout, each item computed by the study's general routines:

- the degree of the univariate DKM polynomial (:func:`ppps.dkm.dkm_polynomial`, paper §2.2);
- the real assembly modes at the home actuation (all six actuated joints zero), or, when that
  actuation lies on a self-motion, the one-parameter families with the isolated modes beside them;
- the self-motion components (:func:`ppps.selfmotion.self_motion_conditions`), each with its exact
  generators, whether it has real points, its dimension, the platform's tilt and, for a real
  component, the type of motion found on a sampled family (:func:`motion_type`);
- det A factorized (paper, Eq. (21)) and the surfaces in (q2, q3, q4) after eliminating q1
  (Eq. (22)), each classified (:func:`ppps.singularity.classify_quadric`);
- whether the home pose (platform unrotated) is a parallel singularity.

The *layout-plane map* (:func:`layout_plane_map`) evaluates, with numpy on a whole grid of layouts
(leg 1 at 0 degrees, legs 2 and 3 at theta_2, theta_3), the tilt R33 of the real self-motions from
the planar invariants K_1, K_2 (:func:`ppps.selfmotion.planar_invariants`), written here for a
general layout.  :func:`base_rotation_equivalence` checks, by computing both profiles, that turning
the whole base by an angle changes nothing but the platform's reference orientation.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from . import symbols as S
from .design import Design, require_design
from .typeset import sci

__all__ = ["LayoutProfile", "ComponentProfile", "SurfaceProfile", "layout_profile", "motion_type",
           "home_modes", "home_pose_singular", "component_sample", "layout_plane_map", "layout_tilt", "map_value", "tilt_class",
           "base_rotation_equivalence", "rotated_design", "general_rotation_invariance",
           "CARDANIC_TOLERANCE", "EQUIVALENCE_ITEMS", "layout_coordinates", "LayoutMechanism", "layout_mechanism",
           "mechanism_id", "symmetry_findings", "is_universal_half_turn", "domain_classes",
           "dkm_structure_record", "aspects_record", "tilt_words", "factored_determinant_function",
           "general_determinant_difference", "component_family_checks", "general_factorization_form"]

#: largest relative misfit of the centrode circles for a sampled motion to count as Cardanic
CARDANIC_TOLERANCE = 1e-6
#: the items of :func:`base_rotation_equivalence` that must agree
EQUIVALENCE_ITEMS = ("dkm_degree", "home_modes", "self_motion_components", "det_A", "general_identity",
                     "home_singular")
#: |R33| this close to 1 (or to 0) counts as horizontal (or vertical) on the map
MAP_TOLERANCE = 1e-9


@dataclass(frozen=True)
class ComponentProfile:
    """One self-motion component of a profile.

    Attributes
    ----------
    generators : tuple of sympy.Expr
        Exact generators (named square roots replaced by radicals), each equal to zero.
    real : bool
        Whether the component has real points.
    dimension : int
        Dimension in the six-dimensional space of actuated values.
    branch : str
        The platform's branch (``"flipped"``, ``"upright"``, ``"tilted"``, ``"vertical"``, ...).
    r33 : float or None
        The tilt R33 of the platform along the motion (``None`` without real points).
    motion : str or None
        The type of motion, proved for every real self-motion (:func:`ppps.laws.cardanic_proof`;
        :func:`motion_type` with ``method="proved"``), ``None`` without real points.
    motion_evidence : dict
        The numbers behind ``motion``: the proved radii of the fixed and moving centrodes
        (``fixed_radius``, ``moving_radius``, ``ratio``, ``standing``) and the check on one sampled
        family (:func:`motion_type`): ``sampled_motion``, ``sampled_ratio``, ``sampled_moving_radius``,
        ``sampled_misfit``.
    """

    generators: tuple
    real: bool
    dimension: int
    branch: str
    r33: float | None
    motion: str | None
    motion_evidence: dict = field(default_factory=dict)


@dataclass(frozen=True)
class SurfaceProfile:
    """A singularity surface in (q2, q3, q4) (paper, Eq. (22)) and its type."""

    surface: sp.Expr
    type: str
    degree: int


@dataclass(frozen=True)
class LayoutProfile:
    """The profile of one design (see :func:`layout_profile`).

    Attributes
    ----------
    design : Design
    dkm_degree : int
        Degree in rho_1x of the univariate DKM polynomial.
    home_self_motion : bool
        Whether the home actuation (all actuated joints zero) lies on a self-motion.
    home_isolated_modes : int
        The isolated real assembly modes at the home actuation (beside the families, if any).
    home_families : int
        The one-parameter families of assembly modes at the home actuation.
    components : tuple of ComponentProfile
    det_constant : sympy.Expr
        The constant of det A = constant * prod(factors) on unit quaternions.
    factors : tuple of (sympy.Expr, int)
        The factors of det A and their multiplicities.
    surfaces : tuple of SurfaceProfile
    home_singular : bool
        Whether det A vanishes at the home pose (q = (1, 0, 0, 0)).
    mechanism : LayoutMechanism
        Which mechanism the design is (:func:`layout_mechanism`).
    dkm_structure : ppps.dkm_structure.DKMStructure or None
        How the DKM quartic of each kept joint factors, its Galois group (``complete=True`` only).
    aspects : ppps.aspects.Aspects or None
        The aspects, Figure 1's and the home modes', the self-motions' borders (``complete=True`` only).
    """

    design: Design
    dkm_degree: int
    home_self_motion: bool
    home_isolated_modes: int
    home_families: int
    components: tuple
    det_constant: sp.Expr
    factors: tuple
    surfaces: tuple
    home_singular: bool
    mechanism: "LayoutMechanism" = None
    dkm_structure: object = None
    aspects: object = None

    @property
    def home_modes(self):
        """``"self-motion"`` when the home actuation lies on a self-motion, else the number of real modes."""
        return "self-motion" if self.home_self_motion else self.home_isolated_modes

    def record(self) -> dict:
        """The profile as JSON values: expressions as SymPy strings and LaTeX, numbers as numbers.

        Examples
        --------
        >>> from ppps import paper_design
        >>> r = layout_profile(paper_design()).record()
        >>> r["dkm_degree"], r["home_modes"], r["home_isolated_modes"]
        (4, 'self-motion', 2)
        >>> r["self_motion_components"][0]["generators"]
        ['rho1y + rho2y + rho3y', 'rho1z - rho2z', 'rho2z - rho3z']
        >>> [s["type"] for s in r["surfaces"]]
        ['spheroid (oblate)', 'circular cylinder']
        """
        d = self.design
        return {
            "name": d.name,
            "leg_angles_deg": [_number(a) for a in d.leg_angles_deg],
            "edge": _number(d.edge),
            "field_degree": d.field.degree,
            "dkm_degree": self.dkm_degree,
            "home_modes": self.home_modes,
            "home_isolated_modes": self.home_isolated_modes,
            "home_families": self.home_families,
            "self_motion_components": [{
                "generators": [str(g) for g in c.generators],
                "generators_latex": [sp.latex(g) for g in c.generators],
                "real": c.real, "dimension": c.dimension, "branch": c.branch,
                "r33": c.r33, "motion": c.motion, "motion_evidence": c.motion_evidence,
            } for c in self.components],
            "det_constant": str(self.det_constant),
            "det_constant_latex": sp.latex(self.det_constant),
            "singularity_factors": [str(f) for f, _ in self.factors],
            "singularity_factors_latex": [sp.latex(f) for f, _ in self.factors],
            "multiplicities": [m for _, m in self.factors],
            "surfaces": [{"surface": str(s.surface), "latex": sp.latex(s.surface), "type": s.type,
                          "degree": s.degree} for s in self.surfaces],
            "home_singular": self.home_singular,
            "mechanism": self.mechanism.record() if self.mechanism is not None else None,
            "dkm_structure": dkm_structure_record(self.dkm_structure) if self.dkm_structure is not None else None,
            "aspects": aspects_record(self.aspects) if self.aspects is not None else None,
        }


def dkm_structure_record(st) -> dict:
    """The part of :meth:`ppps.dkm_structure.DKMStructure.record` a profile keeps (no sample details).

    Examples
    --------
    >>> from ppps import Design
    >>> from ppps.dkm_structure import dkm_structure
    >>> r = dkm_structure_record(dkm_structure(Design(leg_angles_deg=(0, 90, -90)), samples=1))
    >>> r["system_group"], [j["group"] for j in r["joints"]], r["quadratic_joints"]
    ('V4', ['C2', 'V4', 'V4'], ['rho1x'])
    """
    full = st.record()
    keep = ("field", "field_definition", "system_group", "parallel_pair", "square_roots", "nested",
            "depends_on_kept_joint", "quadratic_joints", "standing", "method", "seed", "samples", "samples_agreeing")
    out = {k: full[k] for k in keep}
    out["joints"] = [{k: j[k] for k in ("joint", "factor_degrees", "group", "degree", "square_roots", "nested")}
                     for j in full["joints"]]
    return out


def aspects_record(a) -> dict:
    """The part of :meth:`ppps.aspects.Aspects.record` a profile keeps (no grid or sample details).

    ``home`` is the aspect of Figure 1's pose, ``home_modes`` the aspects of the isolated assembly
    modes at the home actuation (and whether each is Figure 1's pose), ``self_motions`` per real
    component its tilt, the aspects it borders and whether Figure 1's aspect is one of them.
    """
    full = a.record()
    return {
        "count": full["count"], "standing": full["standing"], "home": full["home"],
        "aspects": [{k: x[k] for k in ("index", "latex", "factor_latex", "det_sign", "side")} for x in full["aspects"]],
        "home_modes": [{k: m[k] for k in ("kind", "aspect", "figure_1", "r33", "borders", "reachable") if k in m}
                       for m in full["home_modes"]],
        "self_motions": [{k: m[k] for k in ("component", "branch", "r33", "side", "borders", "reachable")}
                         for m in full["self_motions"]],
        "reachable": full["reachable"], "shared_aspect": full["shared_aspect"]["value"],
        "sharing": {k: full["shared_aspect"]["sampling"][k] for k in ("actuations", "seed", "shared", "all_four")},
        "grid": {k: full["grid"][k] for k in ("resolution", "seed", "components")},
    }


def _number(v):
    """An exact SymPy number as an int when integral, else a float (for JSON)."""
    v = sp.nsimplify(v)
    return int(v) if v.is_Integer else float(v)


ZERO_ACTUATION = {str(s): 0.0 for s in S.actuated}


def home_modes(design: Design) -> tuple:
    """(on a self-motion, isolated real modes, families) at the home actuation (all joints zero).

    Examples
    --------
    >>> from ppps import Design, paper_design
    >>> home_modes(paper_design())
    (True, 2, 1)
    >>> home_modes(Design(leg_angles_deg=(0, 90, -90)))
    (False, 4, 0)
    """
    from .dkm import direct_kinematics
    sol = direct_kinematics(require_design(design), ZERO_ACTUATION)
    return sol.positive_dimensional, len(sol.poses), len(sol.families)


def home_pose_singular(design: Design) -> bool:
    """Whether det A vanishes at the home pose, platform unrotated (q = (1, 0, 0, 0)); exact.

    Examples
    --------
    >>> from ppps import paper_design
    >>> home_pose_singular(paper_design())
    False
    """
    from .singularity import parallel_singularity
    K = require_design(design).field
    constant, factors = parallel_singularity(design)
    if constant == 0:
        return True
    home = {S.q1: 1, S.q2: 0, S.q3: 0, S.q4: 0}
    return any(K.reduce(K.to_generator(sp.expand(f.subs(home)))) == 0 for f, _ in factors)


def component_sample(design: Design, component, rng, scale: float = 0.5) -> dict:
    """A random real point of a real self-motion component, by linear algebra on its generators.

    The generators are linear in the six actuated joints: with their coefficients evaluated to
    30 digits (A rho + b = 0), a point drawn uniformly in [-scale, scale]^6 is projected onto the
    affine subspace, rho - A^+ (A rho + b).

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.selfmotion import self_motion_conditions
    >>> p = component_sample(paper_design(), self_motion_conditions(paper_design())[0], np.random.default_rng(1))
    >>> abs(p["rho1y"] + p["rho2y"] + p["rho3y"]) < 1e-12, abs(p["rho1z"] - p["rho3z"]) < 1e-12
    (True, True)
    """
    require_design(design)
    if not component.real:
        raise ValueError("this self-motion component has no real point")
    K = design.field
    rows, consts = [], []
    for g in component.exact_generators():
        p = sp.Poly(sp.expand(K.numeric(g)), *S.actuated)
        rows.append([float(sp.re(sp.N(p.coeff_monomial(v), 30))) for v in S.actuated])
        consts.append(float(sp.re(sp.N(p.coeff_monomial(1), 30))))
    A, b = np.array(rows), np.array(consts)
    x = rng.uniform(-scale, scale, size=len(S.actuated))
    x = x - np.linalg.pinv(A) @ (A @ x + b)
    return {str(v): float(val) for v, val in zip(S.actuated, x)}


def motion_type(design: Design, component, seed: int = 0, samples: int = 24, method: str = "sampled") -> tuple:
    """The type of motion of a real self-motion component, from one sampled family (or from the proof).

    With ``method="proved"`` the type and the radii come from :func:`ppps.laws.proved_motion_type`
    (every real self-motion is Cardanic, :func:`ppps.laws.cardanic_proof`), without sampling.

    A random real point of the component (:func:`component_sample`) gives a
    one-parameter family R = Rz(phi) R0; its plan view is a planar rigid motion
    (:func:`ppps.selfmotion.cardanic_numeric`).  Circles are fitted to the fixed and moving
    centrodes.  The motion is reported as ``"Cardanic"`` when the fixed centrode is a circle of
    twice the radius of the moving one about the common point O of the passive axes, as
    ``"Cardanic (elliptic trammel)"`` when, in addition, the plan views of the three vertices
    stay on three straight lines through O (each vertex slides on a line, every other point of
    the platform traces an ellipse), and as ``"planar motion, not Cardanic"`` otherwise.

    Returns
    -------
    (str, dict)
        The type and its evidence: ``fixed_radius``, ``moving_radius``, ``ratio``,
        ``misfit`` (largest relative residual of both circle fits and of the centre),
        ``vertex_line_offset`` (largest distance of a vertex from its line through O).

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.selfmotion import self_motion_conditions
    >>> kind, ev = motion_type(paper_design(), self_motion_conditions(paper_design())[0])
    >>> kind, round(ev["ratio"], 6)
    ('Cardanic (elliptic trammel)', 2.0)
    """
    if method == "proved":
        from .laws import proved_motion_type
        return proved_motion_type(design, component)
    if method != "sampled":
        raise ValueError(f"method must be 'sampled' or 'proved', got {method!r}")
    from .selfmotion import cardanic_numeric
    rng = np.random.default_rng(seed)
    actuated = component_sample(design, component, rng)
    phis = 2 * np.pi * np.arange(samples) / samples + 0.1
    num = cardanic_numeric(design, actuated, phis)
    (fc, fr, fres), (_, mr, mres) = num["fixed_fit"], num["moving_fit"]
    scale = max(mr, 1e-300)
    misfit = max(fres / scale, mres / scale, float(np.linalg.norm(fc - num["O"])) / scale, abs(fr / scale - 2.0))
    offset = float(np.max(np.abs(num["axis_offsets"]))) / scale
    evidence = {"fixed_radius": float(fr), "moving_radius": float(mr), "ratio": float(fr / scale),
                "misfit": float(misfit), "vertex_line_offset": offset}
    if misfit > CARDANIC_TOLERANCE:
        return "planar motion, not Cardanic", evidence
    return ("Cardanic (elliptic trammel)" if offset < CARDANIC_TOLERANCE else "Cardanic"), evidence


def _component_profile(design, c, seed) -> ComponentProfile:
    K = design.field
    r33 = None
    if c.real:
        from .selfmotion import _substitute
        r33 = float(sp.re(sp.N(K.numeric(_substitute(c.tilt[2], dict(c.constants))), 20)))
        motion, evidence = motion_type(design, c, seed, method="proved")
        sampled, fit = motion_type(design, c, seed)
        evidence = {**evidence, "sampled_motion": sampled, "sampled_ratio": fit["ratio"],
                    "sampled_moving_radius": fit["moving_radius"], "sampled_misfit": fit["misfit"]}
    else:
        motion, evidence = None, {}
    return ComponentProfile(tuple(c.exact_generators()), c.real, c.dimension, c.branch, r33, motion, evidence)


@functools.lru_cache(maxsize=None)
def _profile(design: Design, seed: int) -> LayoutProfile:
    from .dkm import dkm_degree
    from .selfmotion import self_motion_conditions
    from .singularity import classify_quadric, parallel_singularity, singularity_surfaces
    on, isolated, families = home_modes(design)
    components = tuple(_component_profile(design, c, seed) for c in self_motion_conditions(design))
    constant, factors = parallel_singularity(design)
    surfaces = []
    for s in singularity_surfaces(design):
        info = classify_quadric(s)
        surfaces.append(SurfaceProfile(s, info["type"], info["degree"]))
    return LayoutProfile(design, dkm_degree(design), on, isolated, families, components,
                         constant, tuple(factors), tuple(surfaces), home_pose_singular(design),
                         layout_mechanism(design))


def layout_profile(design: Design, seed: int = 0, complete: bool = False) -> LayoutProfile:
    """The profile of a design: DKM degree, home modes, self-motions, singularities, mechanism.

    Every item is computed by the study's general routines (see the module docstring); ``seed``
    fixes the random points on which the motion of each real self-motion is checked.  With
    ``complete=True`` the profile also holds the DKM structure (:func:`ppps.dkm_structure.dkm_structure`)
    and the aspects (:func:`ppps.aspects.aspects`, with its default seed), a few seconds more.

    Examples
    --------
    >>> from ppps import Design
    >>> p = layout_profile(Design(leg_angles_deg=(0, 90, -90)))
    >>> p.dkm_degree, p.home_modes, [c.branch for c in p.components]
    (4, 4, ['vertical', 'vertical'])
    >>> [c.motion for c in p.components]
    ['Cardanic (elliptic trammel)', 'Cardanic (elliptic trammel)']
    >>> [s.type for s in p.surfaces], p.home_singular
    (['circular cylinder', 'circular cylinder'], False)
    """
    require_design(design)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if not isinstance(complete, bool):
        raise ValueError(f"complete must be True or False, got {complete!r}")
    return _complete_profile(design, seed) if complete else _profile(design, seed)


@functools.lru_cache(maxsize=None)
def _complete_profile(design: Design, seed: int) -> LayoutProfile:
    from dataclasses import replace

    from .aspects import aspects
    from .dkm_structure import dkm_structure
    return replace(_profile(design, seed), dkm_structure=dkm_structure(design), aspects=aspects(design))


# ---------------------------------------------------------------------------
# Which mechanism a design is
# ---------------------------------------------------------------------------
def mechanism_id(gaps) -> str:
    """The mechanism's name from the sorted gaps between the passive axes' directions (degrees).

    Examples
    --------
    >>> mechanism_id((60, 60, 60)), mechanism_id((sp.Rational(45, 2), 60, sp.Rational(195, 2)))
    ('gaps-60-60-60', 'gaps-22.5-60-97.5')
    """
    return "gaps-" + "-".join(_angle_text(g) for g in gaps)


def _angle_text(v) -> str:
    v = sp.nsimplify(v)
    return str(int(v)) if v.is_Integer else f"{float(v):g}"


def is_universal_half_turn(m) -> bool:
    """Whether an operation is the half-turn about the vertical with every passive axis reversed.

    That operation gives every layout back (a_i + 180° + 180° = a_i), so it is a symmetry of every
    design and says nothing about a particular layout.
    """
    return (not m.upside_down and sp.Mod(m.turn_deg, 360) == 180 and all(m.reversed_legs)
            and m.relabel == (1, 2, 3) and m.scale == 1)


@dataclass(frozen=True)
class LayoutMechanism:
    """Which mechanism a design is (:mod:`ppps.mechanism`).

    Attributes
    ----------
    gaps : tuple
        The sorted gaps g1 <= g2 <= g3 between the passive axes' directions modulo 180°
        (:func:`ppps.mechanism.axis_gaps`), a complete invariant.
    canonical : Design
        The canonical design of the mechanism (:func:`ppps.mechanism.canonical_design`).
    to_canonical : ppps.mechanism.MechanismMap
        An operation taking the design to the canonical one.
    symmetries : tuple of ppps.mechanism.MechanismMap
        The operations mapping the design onto itself, other than the identity and the half-turn
        with every axis reversed that every layout has (:func:`is_universal_half_turn`).
    """

    gaps: tuple
    canonical: Design
    to_canonical: object
    symmetries: tuple

    @property
    def id(self) -> str:
        return mechanism_id(self.gaps)

    @property
    def symmetry_order(self) -> int:
        """The number of operations mapping the design onto itself (twice the listed ones and the identity)."""
        return 2 * (1 + len(self.symmetries))

    def record(self) -> dict:
        return {"id": self.id, "gaps_deg": [_number(g) for g in self.gaps],
                "canonical_leg_angles_deg": [_number(a) for a in self.canonical.leg_angles_deg],
                "to_canonical": self.to_canonical.describe(), "chi_to_canonical": self.to_canonical.chi,
                "symmetries": [m.describe() for m in self.symmetries],
                "symmetry_chi": [m.chi for m in self.symmetries], "symmetry_order": self.symmetry_order}


def layout_mechanism(design: Design) -> LayoutMechanism:
    """The mechanism of a design: its gaps, canonical design, the operation to it, its symmetries.

    Examples
    --------
    >>> from ppps import Design
    >>> m = layout_mechanism(Design(leg_angles_deg=(0, 100, -130)))
    >>> m.id, m.canonical.leg_angles_deg, m.to_canonical.describe()
    ('gaps-50-50-80', (0, 50, 100), 'reverse the passive axis of leg 3, swap legs 2 and 3')
    >>> [s.describe() for s in m.symmetries], [s.chi for s in m.symmetries]
    (['turn the robot upside down, turn the base by 100°, swap legs 1 and 2'], [1])
    >>> layout_mechanism(Design(leg_angles_deg=(0, 75, -150))).symmetries
    ()
    """
    from .mechanism import axis_gaps, canonical_design, same_mechanism
    require_design(design)
    canon, op = canonical_design(design)
    own = same_mechanism(design, design).maps
    # a symmetry composed with the universal half-turn is listed once (the one without reversals)
    kept = []
    for m in own:
        if m.relabel == (1, 2, 3) and not m.upside_down and (m.turn_deg == 0 or is_universal_half_turn(m)):
            continue
        twin = [k for k in kept if k.relabel == m.relabel and k.upside_down == m.upside_down]
        if not twin:
            kept.append(m)
    return LayoutMechanism(axis_gaps(design), canon, op, tuple(kept))


def symmetry_findings(designs) -> list:
    """Which of the given designs a non-trivial operation maps onto itself, as one finding.

    Every layout is mapped onto itself by the identity and by the half-turn about the vertical
    with every passive axis reversed; a further symmetry exists exactly when two gaps between the
    axes' directions are equal (or one is zero).  A symmetry with chi = -1 forces R33 = -R33, so
    R33 = 0 there (the tilt rule of :mod:`ppps.mechanism`), which is checked at the designs with
    the map's formula (:func:`layout_tilt`).  Designs that are one mechanism are named together.

    Examples
    --------
    >>> from ppps import Design
    >>> f = symmetry_findings([Design(leg_angles_deg=(0, 100, -130), name="skew"),
    ...                        Design(leg_angles_deg=(0, 75, -150), name="other")])[0]
    >>> print(f.statement.split("own: ")[1])
    skew (gaps 50°, 50°, 80°) has one more: turn the robot upside down, turn the base by 100°, swap legs 1 and 2; other (gaps 30°, 45°, 105°, all different) has none.
    """
    from .findings import Finding
    from .mechanism import _and
    groups: dict = {}
    for d in designs:
        require_design(d, "each design")
        m = layout_mechanism(d)
        groups.setdefault(m.id, (m, []))[1].append(d)
    parts, forced, worst = [], [], 0.0
    for m, ds in groups.values():
        named = _and([d.name for d in ds])
        k = len(m.symmetries)
        equal = len(set(m.gaps)) < 3
        gaps = _gap_list(m.gaps) + ("" if equal else ", all different")
        if k == 0:
            parts.append(f"{named} (gaps {gaps}) {'has' if len(ds) == 1 else 'have'} none")
            continue
        ops = "; ".join(s.describe() for s in m.symmetries)
        more = "one more" if k == 1 else f"{counted_word(k)} more"
        parts.append(f"{named} (gaps {gaps}) {'has' if len(ds) == 1 else 'have'} {more}"
                     + (f", for {ds[0].name}: " if len(ds) > 1 else ": ") + ops)
        if any(s.chi == -1 for s in m.symmetries):
            tilt = np.abs(layout_tilt([[float(a) for a in d.leg_angles_deg] for d in ds],
                                      float(ds[0].edge)))
            worst = max(worst, float(np.max(tilt)))
            forced.append(named)
    if worst > MAP_TOLERANCE:
        raise ArithmeticError(f"a symmetry with chi = -1 but |R33| = {worst}")
    statement = ("Besides the identity and the half-turn about the vertical with every passive axis reversed, "
                 "which map every layout onto itself (and each symmetry named here composed with that half-turn), "
                 "the designs have these symmetries of their own: " + "; ".join(parts) + "."
                 + (" A symmetry that turns the platform's frame over ($\\chi = -1$) maps the design's self-motions "
                    "to its own self-motions with $R_{33}$ changed to $-R_{33}$; the map's formula gives one "
                    f"value of $R_{{33}}$ per layout, so $R_{{33}} = 0$: the self-motions of {_and(forced)} are vertical." if forced else ""))
    return [Finding(
        id="mechanism-design-symmetries", statement=statement, scope="the given designs", standing="proved",
        method=("every operation of the group taking a design to itself, found exactly from its leg angles "
                "(the mechanism test of each design against itself)"),
        function="ppps.atlas.symmetry_findings",
        checks=((f"$R_{{33}}$ by the map's formula at the designs with such a symmetry, largest "
                 f"$|R_{{33}}|$ ${sci(worst)}$",) if forced else ()))]


def counted_word(n: int) -> str:
    words = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")
    return words[n] if 0 <= n < len(words) else str(n)


def _gap_list(gaps) -> str:
    return ", ".join(f"{_angle_text(g)}°" for g in gaps)


# ---------------------------------------------------------------------------
# The layout plane, vectorized
# ---------------------------------------------------------------------------
def _invariants_numeric(theta, edge=1.0):
    """K_1, K_2 (complex arrays) of :func:`ppps.selfmotion.planar_invariants` for angles theta (..., 3).

    n_i = (-sin theta_i, cos theta_i), lambda_i = n_j x n_k = sin(theta_k - theta_j) (cyclic),
    nu_i = i e^{i theta_i}, V_i the platform points 0, e(-sqrt3/2 +- i/2) (paper, Eqs. (7)-(9)).
    """
    theta = np.asarray(theta, float)
    t1, t2, t3 = theta[..., 0], theta[..., 1], theta[..., 2]
    lam = np.stack([np.sin(t3 - t2), np.sin(t1 - t3), np.sin(t2 - t1)], axis=-1)
    nu = 1j * np.exp(1j * theta)
    V = edge * np.array([0.0, -math.sqrt(3) / 2 + 0.5j, -math.sqrt(3) / 2 - 0.5j])
    K1 = np.sum(lam * nu * np.conj(V), axis=-1)
    K2 = np.sum(lam * nu * V, axis=-1)
    return K1, K2


def _r33(K1, K2):
    a1, a2 = np.abs(K1), np.abs(K2)
    total = a1 + a2
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(total > 0, (a2 - a1) / np.where(total > 0, total, 1.0), np.nan)


def layout_tilt(leg_angles_deg, edge: float = 1.0):
    """The map's formula at given layouts: R33 = (‖K_2‖ - ‖K_1‖) / (‖K_1‖ + ‖K_2‖), vectorized.

    ``leg_angles_deg`` has shape (..., 3) (degrees); the result has shape (...).

    Examples
    --------
    >>> round(float(layout_tilt([0, 120, -120])), 12)
    -1.0
    >>> [round(float(v), 4) for v in layout_tilt([[0, 90, -90], [0, 100, -130]])]
    [0.0, -0.6881]
    """
    K1, K2 = _invariants_numeric(np.radians(np.asarray(leg_angles_deg, float)), edge)
    return _r33(K1, K2)


def layout_plane_map(step_deg: float = 5.0, edge: float = 1.0) -> dict:
    """The tilt R33 of the real self-motions over the layout plane (leg 1 at 0 degrees), vectorized.

    For legs at (0, theta_2, theta_3) on a grid of ``step_deg`` over [-180, 180), the planar
    invariants K_1, K_2 are evaluated with numpy at every grid point at once, and
    R33 = (‖K_2‖ - ‖K_1‖) / (‖K_1‖ + ‖K_2‖) is the tilt of the real self-motion components
    (:func:`ppps.selfmotion.self_motion_conditions`): -1 is the flipped horizontal family (the
    paper's case; the home actuation then lies on it), +1 the upright one, 0 vertical platforms.
    Layouts with two legs along one direction are left out (``nan``).

    Returns
    -------
    dict
        ``theta2``, ``theta3`` (1-D, degrees), ``r33`` (2-D, rows theta3, columns theta2),
        ``step_deg``, ``edge``.

    Examples
    --------
    >>> m = layout_plane_map(5.0)
    >>> m["r33"].shape
    (72, 72)
    >>> round(float(map_value(m, 120, -120)), 12), round(float(map_value(m, 90, -90)), 12)
    (-1.0, 0.0)
    """
    if not (isinstance(step_deg, (int, float)) and 0 < step_deg <= 5 and (360 / step_deg).is_integer()):
        raise ValueError(f"step_deg must divide 360 and be at most 5 degrees, got {step_deg!r}")
    grid = np.arange(-180.0, 180.0, float(step_deg))
    T2, T3 = np.meshgrid(grid, grid)
    theta = np.radians(np.stack([np.zeros_like(T2), T2, T3], axis=-1))
    r33 = layout_tilt(np.degrees(theta), edge)
    distinct = (_wrapped(T2) != 0) & (_wrapped(T3) != 0) & (_wrapped(T2 - T3) != 0)
    r33 = np.where(distinct, r33, np.nan)
    return {"theta2": grid, "theta3": grid, "r33": r33, "step_deg": float(step_deg), "edge": float(edge)}


def domain_classes(symmetry: dict) -> dict:
    """The grid's mechanisms (points of the fundamental domain) sorted by the tilt of their self-motions.

    ``symmetry`` is :func:`ppps.mechanism.layout_plane_symmetry` of a map; each grid point of the
    fundamental domain with a value is one mechanism, classed by abs(R33): ``"horizontal"`` (1),
    ``"vertical"`` (0) or ``"tilted"``.

    Returns
    -------
    dict
        ``{class: [(theta_2, theta_3), ...]}`` (degrees; theta_2 = g_1, theta_3 = g_1 + g_2).

    Examples
    --------
    >>> from ppps.mechanism import layout_plane_symmetry
    >>> c = domain_classes(layout_plane_symmetry(layout_plane_map(5.0)))
    >>> c["horizontal"], len(c["vertical"]), len(c["tilted"])
    ([(60.0, 120.0)], 18, 107)
    """
    T2, T3 = np.meshgrid(symmetry["theta2"], symmetry["theta3"])
    values = np.abs(np.asarray(symmetry["r33_domain"]))
    out = {"horizontal": [], "vertical": [], "tilted": []}
    for t2, t3, v in zip(T2.ravel(), T3.ravel(), values.ravel()):
        if np.isnan(v):
            continue
        kind = "horizontal" if abs(v - 1) < MAP_TOLERANCE else ("vertical" if v < MAP_TOLERANCE else "tilted")
        out[kind].append((float(t2), float(t3)))
    return out


def _wrapped(deg):
    """Angles in degrees modulo 360 (to [0, 360))."""
    return np.mod(deg, 360.0)


def layout_coordinates(leg_angles_deg) -> tuple:
    """(theta_2, theta_3) of a layout after turning its base so that leg 1 is at 0, in [-180, 180)."""
    a = [float(sp.nsimplify(x)) for x in leg_angles_deg]
    return tuple(float((x - a[0] + 180.0) % 360.0 - 180.0) for x in a[1:])


def map_value(the_map: dict, theta2: float, theta3: float) -> float:
    """The map's value at grid point (theta_2, theta_3) (degrees; ``KeyError`` off the grid)."""
    step = the_map["step_deg"]
    i = (theta3 + 180.0) / step
    j = (theta2 + 180.0) / step
    if abs(i - round(i)) > 1e-9 or abs(j - round(j)) > 1e-9:
        raise KeyError(f"({theta2}, {theta3}) is not a grid point of step {step}")
    return the_map["r33"][int(round(i)) % len(the_map["theta3"]), int(round(j)) % len(the_map["theta2"])]


def tilt_words(r33: float) -> str:
    """How the platform sits at a tilt R33 (the z component of its normal), compared with Figure 1's pose.

    In Figure 1's pose (the home pose, q = (1, 0, 0, 0)) the platform is horizontal and its normal
    points up, R33 = 1; R33 is the cosine of the angle between the normal and the upward vertical.

    Examples
    --------
    >>> tilt_words(-1.0)
    'the platform is horizontal and upside down, its normal pointing straight down where in Figure 1 it points up'
    >>> tilt_words(-0.6881)
    'the platform faces down, its normal making 133.5° with the upward vertical (0° in Figure 1), the platform tilted 46.5° from the horizontal'
    >>> tilt_words(0.0)
    'the platform stands vertical, its normal horizontal, a quarter turn from Figure 1'
    """
    r = float(r33)
    angle = math.degrees(math.acos(max(-1.0, min(1.0, r))))
    if abs(r + 1) < MAP_TOLERANCE:
        return "the platform is horizontal and upside down, its normal pointing straight down where in Figure 1 it points up"
    if abs(r - 1) < MAP_TOLERANCE:
        return "the platform is horizontal and faces up, as in Figure 1"
    if abs(r) < MAP_TOLERANCE:
        return "the platform stands vertical, its normal horizontal, a quarter turn from Figure 1"
    side = "down" if r < 0 else "up"
    tilt = 180 - angle if r < 0 else angle
    return (f"the platform faces {side}, its normal making {angle:.1f}° with the upward vertical (0° in Figure 1), "
            f"the platform tilted {tilt:.1f}° from the horizontal")


def tilt_class(r33) -> str:
    """The reader's name of a self-motion tilt R33: flipped, upright, vertical or tilted.

    Examples
    --------
    >>> tilt_class(-1.0), tilt_class(0.0), tilt_class(0.3)
    ('flipped horizontal', 'vertical', 'tilted')
    """
    if r33 is None or (isinstance(r33, float) and math.isnan(r33)):
        return "none"
    if abs(r33 + 1) < MAP_TOLERANCE:
        return "flipped horizontal"
    if abs(r33 - 1) < MAP_TOLERANCE:
        return "upright horizontal"
    if abs(r33) < MAP_TOLERANCE:
        return "vertical"
    return "tilted"


# ---------------------------------------------------------------------------
# Turning the whole base
# ---------------------------------------------------------------------------
def rotated_design(design: Design, angle_deg) -> Design:
    """The same robot with every leg frame turned by ``angle_deg`` about the vertical axis."""
    require_design(design)
    return Design(leg_angles_deg=tuple(a + sp.nsimplify(angle_deg) for a in design.leg_angles_deg),
                  edge=design.edge, base_radius=design.base_radius)


def _turned(q, c, s):
    """q' = qz * q for the quaternion qz = (c, 0, 0, s) of a turn about z (half-angle cos c, sin s)."""
    q1, q2, q3, q4 = q
    return (c * q1 - s * q4, c * q2 - s * q3, c * q3 + s * q2, c * q4 + s * q1)


@functools.lru_cache(maxsize=None)
def general_rotation_invariance() -> bool:
    """Whether det A of the general layout is unchanged when the base and the platform turn together.

    Turning every leg frame by alpha (theta_i -> theta_i + alpha) and the platform by the same
    turn (q -> qz(alpha) q) must leave det A unchanged.  Checked exactly on the general
    factorization (:func:`ppps.singularity.general_parallel_singularity`): the layout factor is
    rewritten with cos(theta_i + alpha), sin(theta_i + alpha) and the turned quaternion (half-angle
    cosine c and sine s of alpha), expanded, and reduced with c_i^2 + s_i^2 = 1 and c^2 + s^2 = 1.

    Examples
    --------
    >>> general_rotation_invariance()
    True
    """
    from .singularity import LAYOUT_COS, LAYOUT_SIN, general_parallel_singularity
    G = general_parallel_singularity()
    c, s = sp.symbols("c_h s_h", real=True)
    C, Sn = c**2 - s**2, 2 * c * s          # cos(alpha), sin(alpha) from the half angle
    turn = {}
    for ci, si in zip(LAYOUT_COS, LAYOUT_SIN):
        turn[ci] = ci * C - si * Sn
        turn[si] = si * C + ci * Sn
    turned = dict(zip(S.quaternion, _turned(S.quaternion, c, s)))
    expr = sp.expand(G.layout_factor.subs({**turn, **turned}, simultaneous=True))
    diff = sp.expand(expr - G.layout_factor)
    relations = [ci**2 + si**2 - 1 for ci, si in zip(LAYOUT_COS, LAYOUT_SIN)] + [c**2 + s**2 - 1]
    gens = list(LAYOUT_SIN) + [s] + list(LAYOUT_COS) + [c] + list(S.quaternion)
    _, remainder = sp.reduced(diff, relations, *gens, order="lex")
    return sp.expand(remainder) == 0


def _generators_match(a, b, K_a, K_b, tol=1e-20) -> bool:
    """Whether two lists of generators are equal as sets, by 30-digit evaluation of every coefficient."""
    def coeffs(g, K):
        p = sp.Poly(sp.expand(K.numeric(g)), *S.actuated)
        return {m: complex(sp.N(c, 30)) for m, c in p.terms()}

    def close(u, v):
        keys = set(u) | set(v)
        return all(abs(u.get(k, 0) - v.get(k, 0)) < tol ** 0.5 for k in keys)
    ca = [coeffs(g, K_a) for g in a]
    cb = [coeffs(g, K_b) for g in b]
    return len(ca) == len(cb) and all(any(close(u, v) for v in cb) for u in ca)


def base_rotation_equivalence(design: Design, rotated: Design, seed: int = 0, points: int = 20) -> dict:
    """Check, by computing both profiles, that ``rotated`` is ``design`` with its base turned.

    ``rotated`` must have the same edge and every leg angle turned by one angle alpha.  The joint
    coordinates are those of each leg's frame, which turns with the base, while the platform keeps
    its own frame: a pose with rotation R of ``design`` is a pose with rotation Rz(alpha) R of
    ``rotated`` for the same joint values.  So the profiles must agree item by item:

    - the DKM degree, the home modes and the self-motion components (generators equal, coefficient
      by coefficient to 30 digits; same reality, dimension, tilt R33 and motion type);
    - det A: ``det A'(qz(alpha) q) = det A(q)`` at ``points`` random unit quaternions (from the two
      profiles' factors), after the general identity of :func:`general_rotation_invariance`;
    - whether the home pose is singular, which must agree as well.

    The surfaces in (q2, q3, q4) are *not* expected to agree: the turn mixes q1 with q4, so
    eliminating q1 (Eq. (22)) sees the same singular orientations through another chart; whether
    their types agree is reported (``surface_types_same``), not required.

    Returns
    -------
    dict
        ``alpha_deg`` and one boolean per item (``dkm_degree``, ``home_modes``,
        ``self_motion_components``, ``det_A``, ``general_identity``, ``home_singular``), ``all``
        (all of these), ``det_A_largest_difference`` and ``surface_types_same``.

    Examples
    --------
    >>> from ppps import paper_design
    >>> eq = base_rotation_equivalence(paper_design(), rotated_design(paper_design(), 15))
    >>> eq["alpha_deg"], eq["all"]
    (15, True)
    """
    require_design(design)
    require_design(rotated)
    shifts = {sp.nsimplify((b - a) % 360) for a, b in zip(design.leg_angles_deg, rotated.leg_angles_deg)}
    if len(shifts) != 1 or design.edge != rotated.edge:
        raise ValueError(f"{rotated.name!r} is not {design.name!r} with its base turned (angle shifts "
                         f"{sorted(map(str, shifts))}, edges {design.edge} and {rotated.edge})")
    alpha = shifts.pop()
    alpha = alpha - 360 if alpha > 180 else alpha
    p, r = layout_profile(design, seed), layout_profile(rotated, seed)
    comps = len(p.components) == len(r.components) and all(
        any(_generators_match(a.generators, b.generators, design.field, rotated.field)
            and a.real == b.real and a.dimension == b.dimension and a.motion == b.motion
            and ((a.r33 is None and b.r33 is None) or (a.r33 is not None and b.r33 is not None
                                                        and abs(a.r33 - b.r33) < 1e-12))
            for b in r.components) for a in p.components)
    rng = np.random.default_rng(seed)
    qs = rng.normal(size=(points, 4))
    qs /= np.linalg.norm(qs, axis=1, keepdims=True)
    half = math.radians(float(alpha)) / 2
    f_p = factored_determinant_function(design, p.det_constant, p.factors)
    f_r = factored_determinant_function(rotated, r.det_constant, r.factors)
    largest = 0.0
    for q in qs:
        turned = _turned(q, math.cos(half), math.sin(half))
        largest = max(largest, abs(float(f_r(*turned)) - float(f_p(*q))))
    scale = max(1.0, float(abs(design.field.numeric(p.det_constant))))
    out = {
        "alpha_deg": int(alpha) if sp.nsimplify(alpha).is_Integer else float(alpha),
        "dkm_degree": p.dkm_degree == r.dkm_degree,
        "home_modes": (p.home_self_motion, p.home_isolated_modes, p.home_families)
        == (r.home_self_motion, r.home_isolated_modes, r.home_families),
        "self_motion_components": bool(comps),
        "det_A": largest < 1e-12 * scale,
        "det_A_largest_difference": largest,
        "general_identity": general_rotation_invariance(),
        "home_singular": p.home_singular == r.home_singular,
        "surface_types_same": sorted(s.type for s in p.surfaces) == sorted(s.type for s in r.surfaces),
    }
    out["all"] = all(out[k] for k in EQUIVALENCE_ITEMS)
    return out


def factored_determinant_function(design: Design, constant, factors):
    """det A of a design, its constant times the product of its factors each to its multiplicity, as a
    numeric function of (q1, q2, q3, q4).

    ``factors`` are (factor, multiplicity) pairs in the design's field (as :attr:`LayoutProfile.factors`).

    Examples
    --------
    >>> from ppps import paper_design
    >>> p = layout_profile(paper_design())
    >>> f = factored_determinant_function(paper_design(), p.det_constant, p.factors)
    >>> round(float(f(1.0, 0.0, 0.0, 0.0)), 6)   # 3 sqrt(3)/4 at the home pose
    1.299038
    """
    K = require_design(design).field
    return sp.lambdify(S.quaternion, K.numeric(constant * sp.Mul(*(f**m for f, m in factors))))


@functools.lru_cache(maxsize=1)
def _general_determinant_function():
    from .singularity import EDGE, LAYOUT_COS, LAYOUT_SIN, general_parallel_singularity
    return sp.lambdify([*LAYOUT_COS, *LAYOUT_SIN, EDGE, *S.quaternion], general_parallel_singularity().determinant)


def general_determinant_difference(design: Design, constant, factors, quaternions) -> float:
    """Largest difference between the general det A (paper, Eq. (21) for a symbolic layout) at this
    design's leg angles and edge and the design's own factorization, over the given quaternions.

    The general determinant is :func:`ppps.singularity.general_parallel_singularity` with the leg
    cosines, sines and edge put in as floats; the design's is :func:`factored_determinant_function`.

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.singularity import random_unit_quaternions
    >>> p = layout_profile(paper_design())
    >>> general_determinant_difference(paper_design(), p.det_constant, p.factors, random_unit_quaternions(5, 0)) < 1e-12
    True
    """
    require_design(design)
    theta = np.radians(np.array([float(a) for a in design.leg_angles_deg]))
    general, mine = _general_determinant_function(), factored_determinant_function(design, constant, factors)
    layout = (*np.cos(theta), *np.sin(theta), float(design.edge))
    return max(abs(float(general(*layout, *q)) - float(mine(*q))) for q in quaternions)


def component_family_checks(design: Design, components, rng, shift: float = 0.05) -> tuple:
    """(on, off): for each real self-motion component, whether a random point of it carries a
    one-parameter family of assembly modes (``on``), and whether the point with rho_1z moved by
    ``shift`` carries none (``off``); both by :func:`ppps.dkm.direct_kinematics`.

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.selfmotion import self_motion_conditions
    >>> component_family_checks(paper_design(), self_motion_conditions(paper_design()), np.random.default_rng(0))
    ([True], [True])
    """
    from .dkm import direct_kinematics
    on, off = [], []
    for comp in components:
        if not comp.real:
            continue
        point = component_sample(design, comp, rng)
        on.append(direct_kinematics(design, point).positive_dimensional)
        off.append(not direct_kinematics(design, dict(point, rho1z=point["rho1z"] + shift)).positive_dimensional)
    return on, off


def general_factorization_form(G=None) -> tuple:
    """(form, product): whether the general det A (:func:`ppps.singularity.general_parallel_singularity`)
    is exactly of the form the atlas states, each by expansion.

    ``form``: the layout factor equals sqrt(3) (X1 (q1² - q4²) + 2 Y1 q1 q4 - X2 (q2² - q3²) - 2 Y2 q2 q3)
    with X1, Y1, X2, Y2 read off its coefficients of q1², q1 q4, q2², q2 q3 (so no other monomial occurs);
    ``product``: det A = constant (q1² + q2² + q3² + q4²) (common factors) (layout factor).

    Examples
    --------
    >>> general_factorization_form()
    (True, True)
    """
    from .singularity import general_parallel_singularity
    G = G or general_parallel_singularity()
    q1, q2, q3, q4 = S.quaternion
    X1, Y1, X2, Y2 = sp.symbols("X1 Y1 X2 Y2")
    shape = sp.sqrt(3) * (X1 * (q1**2 - q4**2) + 2 * Y1 * q1 * q4 - X2 * (q2**2 - q3**2) - 2 * Y2 * q2 * q3)
    P = sp.Poly(G.layout_factor, *S.quaternion)
    read = {X1: P.coeff_monomial(q1**2) / sp.sqrt(3), Y1: P.coeff_monomial(q1 * q4) / (2 * sp.sqrt(3)),
            X2: -P.coeff_monomial(q2**2) / sp.sqrt(3), Y2: -P.coeff_monomial(q2 * q3) / (2 * sp.sqrt(3))}
    form = sp.expand(G.layout_factor - shape.subs(read)) == 0
    product = sp.expand(G.determinant - G.constant * sum(q**2 for q in S.quaternion) * sp.Mul(*G.common)
                        * G.layout_factor) == 0
    return form, product
