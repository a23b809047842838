r"""Designs that are the same robot: the operations that leave a 3-PPPS unchanged, canonical forms.

A design is given by its leg frames F_i = Rz(a_i) (paper, Eqs. (4)-(6)), whose x axis carries the
passive joint rho_ix and whose y and z axes carry the actuated joints rho_iy, rho_iz, and by the
platform points V_i (Eqs. (7)-(9)) of edge e.  Leg i reaches the vertex C_i = R V_i + P (Eq. (11)):
rho_i = F_i^T (R V_i + P).  Two designs are *the same mechanism* when a map of poses and a map of
joint values take every solution of one set of constraint equations (Eqs. (12)-(17)) to a solution
of the other.  The maps considered here are those of the following operations.

*Turning the robot as a whole* (a proper rigid motion G of the world).  The passive axes must stay
horizontal, so G keeps the vertical up to sign: G = Rz(alpha) Hᵘ with H = Rx(pi), u = 0 (a turn
of the base by alpha) or u = 1 (the whole robot turned upside down as well).  Its leg frames become
G F_i T_i with T_i = Hᵘ, so a_i -> alpha + (-1)ᵘ a_i.

*Reversing a passive axis* (following it in the opposite direction).  The leg frame turns by 180°
about z: F_i -> F_i Rz(pi), a_i -> a_i + 180°, and (rho_ix, rho_iy, rho_iz) -> (-rho_ix, -rho_iy,
rho_iz): the passive joint and the horizontal actuated joint change sign, the height does not.
Combined with u = 1 the signs are T_i = Rz(pi)ʳⁱ Hᵘ, diagonal with entries
((-1)ʳⁱ, (-1)ʳⁱ⁺ᵘ, (-1)ᵘ).

*Renumbering the legs* by a permutation sigma (leg i becomes leg sigma(i)).  The platform points are
fixed by Eqs. (7)-(9), so the platform's frame must be changed with the legs: v -> Q v + t with
Q V_i + t = V_sigma(i).  For every sigma there is exactly one such proper motion of the triangle: a
turn by ±120° about its normal for a cyclic renumbering, a half-turn about a median for a swap of
two legs (which turns the platform's frame over).  No reflection is needed.

*Scaling* by lambda > 0: the edge, the positions and every joint value are multiplied by lambda.

With G, Q, t, T_i and lambda, the maps are

    R' = G R Q^T,    P' = lambda (G P - R' t),    rho'_sigma(i) = lambda T_i rho_i,

and the new design has a'_sigma(i) = alpha + (-1)ᵘ a_i + 180° r_i and edge lambda e.  The identity
F'_sigma(i)^T (R' V'_sigma(i) + P') = lambda T_i F_i^T (R V_i + P) is proved for a general layout
by :func:`group_action_identities`.  On quaternions the pose map is q' = q_G q conj(q_Q).

*Reflections.*  A mirror image (an improper motion of the world, with the platform's frame
reflected so that R' stays a rotation) identifies no new layouts: it is a proper operation above
composed with the reflection in the base plane (z -> -z in the world and in the platform's
frame), which maps every design onto itself with rho_iz -> -rho_iz (also proved by
:func:`group_action_identities`).  The group is therefore taken of proper motions only.

The tilt R33 of the platform becomes chi R33 with chi = sign(sigma) (-1)ᵘ: a swap of two legs or
turning the robot upside down changes its sign; a turn, a reversal or a cyclic renumbering does
not.

Canonical form.  Only the directions of the passive axes modulo 180° survive reversals; modulo
turns, the upside-down turn and renumbering, the three gaps between consecutive directions on the
circle of directions (of length 180°), taken as an unordered triple, are a complete invariant
(:func:`axis_gaps`).  The canonical design (:func:`canonical_design`) has legs at 0, g1, g1 + g2
for the sorted gaps g1 <= g2 <= g3 (leg 2 at 180° when g1 = 0) and edge 1.
"""
from __future__ import annotations

import functools
import math
import re
import time
from dataclasses import dataclass
from itertools import permutations, product

import numpy as np
import sympy as sp

from . import symbols as S
from .typeset import signed
from .design import Design, _exact, paper_design, require_design
from .findings import Finding
from .geometry import frame_matrix, platform_points, rotation_matrix, vertices_in_frames
from .memo import shared_result

__all__ = [
    "MechanismMap", "MechanismEquivalence", "MapCheck", "MechanismGroup", "PlaneSymmetry",
    "axis_gaps", "canonical_design", "same_mechanism", "group_by_mechanism",
    "group_action_identities", "tilt_sign_identity", "layout_orientation",
    "layout_plane_group", "fundamental_domain", "canonical_grid_points", "layout_plane_symmetry",
    "mechanism_findings", "profile_equivalence", "tilt_sign_at", "MAP_CHECK_TOLERANCE", "PROOF_MAX_DEGREE",
    "PROFILE_ITEMS",
]

#: largest deviation accepted by :meth:`MechanismEquivalence.check` (relative to the pose size)
MAP_CHECK_TOLERANCE = 1e-10
#: largest degree of the common number field in which :meth:`MechanismEquivalence.prove` works
PROOF_MAX_DEGREE = 12

_AXES = "xyz"


# ---------------------------------------------------------------------------
# Quaternions, for numbers and for SymPy expressions alike
# ---------------------------------------------------------------------------
def _qmul(a, b) -> tuple:
    """The Hamilton product a b of two scalar-first quaternions (numbers or expressions)."""
    a0, a1, a2, a3 = a
    b0, b1, b2, b3 = b
    return (a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3,
            a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2,
            a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1,
            a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0)


def _qconj(a) -> tuple:
    return (a[0], -a[1], -a[2], -a[3])


@functools.lru_cache(maxsize=None)
def _unit_platform() -> tuple:
    """The platform points V_i of Eqs. (7)-(9) for edge 1, with radicals (:func:`ppps.geometry.platform_points`)."""
    return tuple(sp.ImmutableMatrix(V) for V in platform_points(paper_design()))


def _wrap(angle):
    """An exact angle in degrees reduced to (-180, 180]; symbolic angles are returned unchanged."""
    angle = sp.sympify(angle)
    if not angle.is_number:
        return angle
    a = sp.Mod(angle, 360)
    return a - 360 if a > 180 else a


def _permutation_sign(p) -> int:
    p = list(p)
    sign = 1
    for i in range(len(p)):
        for j in range(i + 1, len(p)):
            if p[i] > p[j]:
                sign = -sign
    return sign


# ---------------------------------------------------------------------------
# One operation of the group
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class MechanismMap:
    """One operation taking a design to the same robot (see the module docstring).

    Attributes
    ----------
    turn_deg : number
        The turn alpha of the world about the vertical axis, degrees (reduced to (-180, 180]).
    upside_down : bool
        Whether the robot is also turned upside down (the half-turn H about the world's x axis,
        applied before the turn).
    reversed_legs : tuple of three bool
        Which passive axes are followed in the opposite direction (legs of the source design).
    relabel : tuple of three int
        ``relabel[i - 1]`` is the new number of leg i.
    scale : positive number
        The factor lambda of edges, positions and joint values.

    Examples
    --------
    >>> from ppps import paper_design
    >>> m = MechanismMap(reversed_legs=(False, False, True), relabel=(1, 3, 2))
    >>> m.apply(paper_design()).leg_angles_deg, m.chi
    ((0, 60, 120), -1)
    >>> m.describe()
    'reverse the passive axis of leg 3, swap legs 2 and 3'
    """

    turn_deg: object = 0
    upside_down: bool = False
    reversed_legs: tuple = (False, False, False)
    relabel: tuple = (1, 2, 3)
    scale: object = 1

    def __post_init__(self):
        turn = sp.sympify(_exact(self.turn_deg, "turn_deg") if isinstance(self.turn_deg, (int, float)) else self.turn_deg)
        if turn.is_number:
            turn = _wrap(_exact(turn, "turn_deg"))
        object.__setattr__(self, "turn_deg", turn)
        if not isinstance(self.upside_down, (bool, np.bool_)):
            raise ValueError(f"upside_down must be True or False, got {self.upside_down!r}")
        object.__setattr__(self, "upside_down", bool(self.upside_down))
        legs = tuple(bool(r) for r in self.reversed_legs)
        if len(legs) != 3:
            raise ValueError(f"reversed_legs must name three legs, got {self.reversed_legs!r}")
        object.__setattr__(self, "reversed_legs", legs)
        relabel = tuple(int(k) for k in self.relabel)
        if sorted(relabel) != [1, 2, 3]:
            raise ValueError(f"relabel must be a permutation of (1, 2, 3), got {self.relabel!r}")
        object.__setattr__(self, "relabel", relabel)
        scale = sp.sympify(_exact(self.scale, "scale") if isinstance(self.scale, (int, float)) else self.scale)
        if scale.is_number:
            scale = _exact(scale, "scale")
            if not scale > 0:
                raise ValueError(f"scale must be positive, got {self.scale!r}")
        object.__setattr__(self, "scale", scale)

    # -- the action on designs -----------------------------------------------------------------
    @property
    def chi(self) -> int:
        """The sign taken by R33: sign(relabel) (-1)ᵘpside_down."""
        return _permutation_sign(self.relabel) * (-1 if self.upside_down else 1)

    def leg_angles(self, angles, turn=None) -> tuple:
        """The new leg angles a'_sigma(i) = alpha + (-1)ᵘ a_i + 180° r_i (exact; symbols allowed)."""
        turn = self.turn_deg if turn is None else turn
        sign = -1 if self.upside_down else 1
        new = [None] * 3
        for i, a in enumerate(angles):
            new[self.relabel[i] - 1] = _wrap(turn + sign * sp.sympify(a) + 180 * int(self.reversed_legs[i]))
        return tuple(new)

    def apply(self, design: Design) -> Design:
        """The image of ``design``: the same robot, with turned, reversed, renumbered and scaled legs.

        ``base_radius`` (which only places the base in drawings) is scaled too.

        Raises
        ------
        ValueError
            When the image has two legs at one angle, which :class:`~ppps.Design` does not accept
            (reversing one of two antiparallel axes); the same mechanism is the design with that
            reversal left out.
        """
        require_design(design)
        return Design(leg_angles_deg=self.leg_angles(design.leg_angles_deg), edge=self.scale * design.edge,
                      base_radius=self.scale * design.base_radius)

    # -- the matrices of the maps -------------------------------------------------------------
    def half_turn(self) -> tuple:
        """(cos alpha/2, sin alpha/2), exact."""
        h = sp.pi * self.turn_deg / 360
        return sp.cos(h), sp.sin(h)

    def world_quaternion(self, half=None) -> tuple:
        """q_G = (cos alpha/2, 0, 0, sin alpha/2) Hᵘ, H = (0, 1, 0, 0) (half turn given as (c, s) or exact)."""
        c, s = self.half_turn() if half is None else half
        q = (c, 0, 0, s)
        return _qmul(q, (0, 1, 0, 0)) if self.upside_down else q

    def platform_quaternion(self) -> tuple:
        """q_Q of the proper motion of the platform triangle renumbering its vertices (exact)."""
        return _platform_quaternion(self.relabel)

    def _platform_plane_map(self) -> sp.Matrix:
        return _platform_plane_map(self.relabel)

    def platform_rotation(self) -> sp.Matrix:
        """Q = R(q_Q): Q V_i + t = V_sigma(i) with t = V_sigma(1) (for any edge)."""
        return rotation_matrix(self.platform_quaternion()).applyfunc(sp.nsimplify)

    def platform_offset(self, edge) -> sp.Matrix:
        """t = V_sigma(1) for a platform of edge ``edge``."""
        return sp.sympify(edge) * _unit_platform()[self.relabel[0] - 1]

    def leg_signs(self, leg: int) -> tuple:
        """The diagonal of T_i = Rz(pi)ʳⁱ Hᵘ for source leg ``leg``: signs of (rho_x, rho_y, rho_z)."""
        r, u = int(self.reversed_legs[leg - 1]), int(self.upside_down)
        return ((-1) ** r, (-1) ** (r + u), (-1) ** u)

    # -- the maps ---------------------------------------------------------------------------
    def pose_substitution(self, edge, half=None, scale=None) -> dict:
        """The pose map as an explicit substitution {x: x', ..., q4: q4'} in the source's pose symbols.

        ``edge`` is the source design's edge; ``half`` (cos alpha/2, sin alpha/2) and ``scale`` may
        be symbols (for :func:`group_action_identities`), exact values otherwise.
        """
        lam = self.scale if scale is None else scale
        q = _qmul(_qmul(self.world_quaternion(half), S.quaternion), _qconj(self.platform_quaternion()))
        q = tuple(sp.expand(c) for c in q)
        Rp = rotation_matrix(q)
        G = rotation_matrix(self.world_quaternion(half))
        P = lam * (G * sp.Matrix(S.position) - Rp * self.platform_offset(edge))
        return {**{s: sp.expand(v) for s, v in zip(S.position, P)}, **dict(zip(S.quaternion, q))}

    def joint_substitution(self, scale=None) -> dict:
        """The joint map as a substitution {new joint symbol: expression in the source's joints}."""
        lam = self.scale if scale is None else scale
        out = {}
        for i in (1, 2, 3):
            signs = self.leg_signs(i)
            for a, t in zip(_AXES, signs):
                out[S.rho[self.relabel[i - 1]][a]] = lam * t * S.rho[i][a]
        return out

    def actuated_substitution(self, scale=None) -> dict:
        """The actuated part of :meth:`joint_substitution` (six entries)."""
        sub = self.joint_substitution(scale)
        return {k: sub[k] for k in S.actuated}

    def map_pose(self, design: Design, pose: dict) -> dict:
        """The image of a numeric pose of ``design`` (a dict x, y, z, q1..q4 of floats)."""
        from .kinematics import validate_pose
        p = validate_pose(pose)
        c, s = (math.cos(math.radians(float(self.turn_deg)) / 2), math.sin(math.radians(float(self.turn_deg)) / 2))
        qG = tuple(float(v) for v in self.world_quaternion((c, s)))
        qQ = tuple(float(v) for v in self.platform_quaternion())
        q = _qmul(_qmul(qG, [p[str(k)] for k in S.quaternion]), _qconj(qQ))
        Rp = rotation_matrix(q)
        G = rotation_matrix(qG)
        t = np.array([float(v) for v in self.platform_offset(design.edge)])
        P = float(self.scale) * (G @ np.array([p["x"], p["y"], p["z"]]) - Rp @ t)
        return {"x": float(P[0]), "y": float(P[1]), "z": float(P[2]),
                **{str(k): float(v) for k, v in zip(S.quaternion, q)}}

    def map_joints(self, joints: dict) -> dict:
        """The image of numeric joint values (nine, or the six actuated ones) as a dict of floats."""
        given = {str(k): float(v) for k, v in joints.items()}
        lam = float(self.scale)
        out = {}
        for i in (1, 2, 3):
            for a, t in zip(_AXES, self.leg_signs(i)):
                if f"rho{i}{a}" in given:
                    out[f"rho{self.relabel[i - 1]}{a}"] = lam * t * given[f"rho{i}{a}"]
        return {str(k): out[str(k)] for k in S.joints if str(k) in out}

    def describe(self) -> str:
        """The operation in words, e.g. ``'turn the base by 15°, reverse the passive axis of leg 3'``."""
        parts = []
        if self.upside_down:
            parts.append("turn the robot upside down")
        if self.turn_deg != 0:
            parts.append(f"turn the base by {_degrees(self.turn_deg)}°")
        rev = [str(i + 1) for i, r in enumerate(self.reversed_legs) if r]
        if rev:
            parts.append(f"reverse the passive ax{'es' if len(rev) > 1 else 'is'} of leg{'s' if len(rev) > 1 else ''} "
                         + _and(rev))
        if self.relabel != (1, 2, 3):
            moved = [i + 1 for i in range(3) if self.relabel[i] != i + 1]
            if len(moved) == 2:
                parts.append(f"swap legs {moved[0]} and {moved[1]}")
            else:
                parts.append("renumber legs 1, 2, 3 as " + ", ".join(str(k) for k in self.relabel))
        if self.scale != 1:
            parts.append(f"scale by {_degrees(self.scale)}")
        return ", ".join(parts) if parts else "the identity"


@functools.lru_cache(maxsize=None)
def _platform_plane_map(relabel) -> sp.ImmutableMatrix:
    """The 2 x 2 linear part L of the triangle's isometry: L (V_i - V_1) = V_sigma(i) - V_sigma(1)."""
    V = _unit_platform()
    img = [V[relabel[i] - 1] for i in range(3)]
    W = sp.Matrix([[V[k][j] - V[0][j] for k in (1, 2)] for j in (0, 1)])
    Wp = sp.Matrix([[img[k][j] - img[0][j] for k in (1, 2)] for j in (0, 1)])
    return sp.ImmutableMatrix((Wp * W.inv()).applyfunc(sp.nsimplify))


@functools.lru_cache(maxsize=None)
def _platform_quaternion(relabel) -> tuple:
    """q_Q: a turn about the normal when L is a rotation, a half-turn about the in-plane axis at beta
    when L reflects the plane across the line at beta."""
    L = _platform_plane_map(relabel)
    if L.det() == 1:
        phi = sp.atan2(L[1, 0], L[0, 0])
        return (sp.cos(phi / 2), sp.Integer(0), sp.Integer(0), sp.sin(phi / 2))
    beta = sp.atan2(L[1, 0], L[0, 0]) / 2
    return (sp.Integer(0), sp.cos(beta), sp.sin(beta), sp.Integer(0))


def _degrees(v) -> str:
    """An exact number for a reader: an integer, a fraction or a short decimal."""
    v = sp.nsimplify(v)
    if v.is_Integer:
        return signed(int(v))
    f = float(v)
    return signed(f"{f:.6g}" if sp.Rational(str(round(f, 6))) == v else str(v))


def _and(items) -> str:
    items = list(items)
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


# ---------------------------------------------------------------------------
# The invariant and the canonical form
# ---------------------------------------------------------------------------
def axis_gaps(design: Design) -> tuple:
    """The sorted gaps g1 <= g2 <= g3 between the directions of the passive axes modulo 180°.

    Each direction a_i mod 180 is a point on a circle of length 180; the three arcs between
    consecutive points sum to 180.  Reversals do not move the points, turns rotate the circle,
    the upside-down turn reflects it and renumbering permutes the points, so the unordered gaps
    are invariant, and two layouts with the same gaps are related by these operations
    (:func:`canonical_design` constructs the operation): the gaps are a complete invariant.

    Examples
    --------
    >>> from ppps import Design, paper_design
    >>> axis_gaps(paper_design()), axis_gaps(Design(leg_angles_deg=(0, 90, 180)))
    ((60, 60, 60), (0, 90, 90))
    """
    require_design(design)
    d = sorted(sp.Mod(a, 180) for a in design.leg_angles_deg)
    return tuple(sorted([d[1] - d[0], d[2] - d[1], 180 - (d[2] - d[0])]))


def _canonical_angles(gaps) -> tuple:
    g1, g2, _ = gaps
    return (sp.Integer(0), g1 if g1 != 0 else sp.Integer(180), g1 + g2)


def _maps_between(d1: Design, d2: Design) -> tuple:
    """Every operation of the group taking d1 to d2, simplest first (fewest reversals, no upside-down turn, ...)."""
    found = []
    a, b = d1.leg_angles_deg, d2.leg_angles_deg
    for u in (False, True):
        sign = -1 if u else 1
        for relabel in permutations((1, 2, 3)):
            for rev in product((False, True), repeat=3):
                alpha = b[relabel[0] - 1] - sign * a[0] - 180 * int(rev[0])
                if all(sp.Mod(b[relabel[i] - 1] - alpha - sign * a[i] - 180 * int(rev[i]), 360) == 0
                       for i in (1, 2)):
                    found.append(MechanismMap(alpha, u, rev, relabel, d2.edge / d1.edge))
    found.sort(key=lambda m: (sum(m.reversed_legs), m.upside_down, m.relabel != (1, 2, 3),
                              abs(float(m.turn_deg)), m.relabel, m.reversed_legs))
    return tuple(found)


def canonical_design(design: Design) -> tuple:
    """The canonical representative of a design's mechanism, and an operation taking the design to it.

    The canonical design has edge 1 and legs at 0, g1, g1 + g2 for the sorted gaps of
    :func:`axis_gaps` (leg 2 at 180° when g1 = 0, two passive axes then being parallel); its
    legs' directions turn counterclockwise in the order 1, 2, 3.

    Returns
    -------
    (Design, MechanismMap)

    Examples
    --------
    >>> from ppps import Design, paper_design
    >>> c, m = canonical_design(paper_design())
    >>> c.leg_angles_deg, m.describe()
    ((0, 60, 120), 'reverse the passive axis of leg 3, swap legs 2 and 3')
    >>> c, m = canonical_design(Design(leg_angles_deg=(15, 135, -105), edge=2))
    >>> c.leg_angles_deg, c.edge, m.describe()
    ((0, 60, 120), 1, 'turn the base by −15°, reverse the passive axis of leg 3, swap legs 2 and 3, scale by 0.5')
    """
    require_design(design)
    canon = Design(leg_angles_deg=_canonical_angles(axis_gaps(design)), edge=1)
    return canon, _maps_between(design, canon)[0]


# ---------------------------------------------------------------------------
# The test of two designs
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class MapCheck:
    """The result of :meth:`MechanismEquivalence.check`: n random poses, their seed, the largest deviation."""

    n: int
    seed: int
    largest_deviation: float
    largest_residual: float
    passed: bool


@dataclass(frozen=True)
class MechanismEquivalence:
    """The result of :func:`same_mechanism`.

    Attributes
    ----------
    design, other : Design
    same : bool
        Whether an operation of the group takes ``design`` to ``other``.
    maps : tuple of MechanismMap
        Every such operation, simplest first (empty when ``same`` is false).
    gaps : tuple
        (axis gaps of ``design``, axis gaps of ``other``) (:func:`axis_gaps`).
    """

    design: Design
    other: Design
    same: bool
    maps: tuple
    gaps: tuple

    @property
    def map(self):
        """The simplest operation taking ``design`` to ``other`` (``None`` when not the same)."""
        return self.maps[0] if self.maps else None

    def _need(self):
        if not self.same:
            raise ValueError(f"{self.design.name!r} and {self.other.name!r} are not the same mechanism")
        return self.map

    def pose_map(self, pose: dict) -> dict:
        """A numeric pose of ``design`` mapped to the corresponding pose of ``other``."""
        return self._need().map_pose(self.design, pose)

    def joint_map(self, joints: dict) -> dict:
        """Numeric joint values of ``design`` mapped to those of ``other``."""
        return self._need().map_joints(joints)

    def pose_substitution(self) -> dict:
        """The pose map as exact expressions {x: ..., q4: ...} in the pose of ``design``."""
        return self._need().pose_substitution(self.design.edge)

    def actuated_substitution(self) -> dict:
        """{actuated joint of ``other``: expression in the actuated joints of ``design``}."""
        return self._need().actuated_substitution()

    def check(self, seed: int = 0, n: int = 20) -> MapCheck:
        """Inverse kinematics of ``design`` at n random poses, mapped, against that of ``other`` at the mapped poses.

        For each random pose p (:func:`ppps.kinematics.random_poses`, positions in a cube of
        half-width twice the edge), the joint values of ``other`` at the mapped pose must equal
        the mapped joint values of ``design`` at p, and the constraint equations of ``other``
        (Eqs. (12)-(17)) must vanish there.
        """
        from .kinematics import constraint_residuals, inverse_kinematics, random_poses
        m = self._need()
        rng = np.random.default_rng(seed)
        scale = float(self.other.edge)
        dev = res = 0.0
        for p in random_poses(rng, n, 2 * float(self.design.edge)):
            p2 = m.map_pose(self.design, p)
            mapped = m.map_joints(inverse_kinematics(self.design, p))
            direct = inverse_kinematics(self.other, p2)
            dev = max(dev, max(abs(mapped[k] - direct[k]) for k in direct) / scale)
            res = max(res, float(np.abs(constraint_residuals(self.other, p2, mapped)).max()) / scale)
        return MapCheck(n, seed, dev, res, dev < MAP_CHECK_TOLERANCE and res < MAP_CHECK_TOLERANCE)

    def prove(self):
        """Exactly: the constraint equations of ``other``, under the maps, are those of ``design``.

        Substituting the pose map and the joint map into each equation of
        :func:`ppps.constraint_equations` of ``other`` gives lambda times the sign t of that
        joint times the corresponding equation of ``design``; the difference is expanded in the
        common number field of both designs and the half turn (:class:`ppps.numberfield.DesignField`)
        and reduced modulo the unit-quaternion relation.  Returns ``True`` when every difference
        is zero, or ``None`` when the common field's degree exceeds :data:`PROOF_MAX_DEGREE`.
        """
        from .algebra import reduce_unit_norm
        from .kinematics import constraint_equations
        from .numberfield import DesignField
        m = self._need()
        angles = list(self.design.leg_angles_deg) + list(self.other.leg_angles_deg) + [m.turn_deg / 2]
        g = functools.reduce(sp.gcd, [sp.Rational(a) for a in angles] + [sp.Integer(30)])
        K = DesignField(int(sp.Rational(360) / g))
        if K.degree > PROOF_MAX_DEGREE:
            return None
        c = K.cos_in_generator(m.turn_deg / 2)
        s = K.cos_in_generator(90 - m.turn_deg / 2)
        pose = {k: K.to_generator(v) for k, v in m.pose_substitution(self.design.edge, half=(c, s)).items()}
        joints = m.joint_substitution()
        source = {}
        for i in (1, 2, 3):
            for k, a in ((0, "y"), (1, "z")):
                eq = constraint_equations(self.design)[2 * (i - 1) + k]
                source[(m.relabel[i - 1], a)] = (m.leg_signs(i)[1 + k], _embed(eq, self.design.field, K))
        for j, eq in enumerate(constraint_equations(self.other)):
            leg, a = j // 2 + 1, "yz"[j % 2]
            sign, target = source[(leg, a)]
            image = _embed(eq, self.other.field, K).subs({**pose, **joints}, simultaneous=True)
            diff = K.reduce(reduce_unit_norm(K.reduce(image - m.scale * sign * target)))
            if diff != 0:
                return False
        return True


def _embed(expr, Kd, K):
    """An expression of a design's field Kd written in the generator of the larger field K."""
    expr = sp.sympify(expr)
    if not Kd.radicals:
        expr = expr.xreplace({Kd.generator: 2 * K.cos_in_generator(sp.Rational(360, Kd.N))})
    return K.to_generator(expr)


def same_mechanism(design: Design, other: Design) -> MechanismEquivalence:
    """Whether two designs are the same mechanism, with the maps of poses and joint values between them.

    Examples
    --------
    >>> from ppps import Design
    >>> u, t = Design(leg_angles_deg=(0, 90, -90)), Design(leg_angles_deg=(0, 90, 180), edge=2)
    >>> eq = same_mechanism(u, t)
    >>> eq.same, eq.map.describe()
    (True, 'turn the base by 90°, renumber legs 1, 2, 3 as 2, 3, 1, scale by 2')
    >>> eq.actuated_substitution()[S.rho2y], eq.check(seed=1, n=5).passed, eq.prove()
    (2*rho1y, True, True)
    >>> same_mechanism(u, Design(leg_angles_deg=(0, 100, -130))).same
    False
    """
    require_design(design)
    require_design(other, "other")
    gaps = (axis_gaps(design), axis_gaps(other))
    maps = _maps_between(design, other) if gaps[0] == gaps[1] else ()
    return MechanismEquivalence(design, other, bool(maps), maps, gaps)


@dataclass(frozen=True)
class MechanismGroup:
    """Designs that are one mechanism: the canonical design, the members and the operation taking each to it."""

    canonical: Design
    members: tuple
    maps: tuple

    @property
    def names(self) -> tuple:
        return tuple(d.name for d in self.members)


def group_by_mechanism(designs) -> tuple:
    """The designs grouped by mechanism, in order of first appearance.

    Examples
    --------
    >>> from ppps import Design, paper_design
    >>> groups = group_by_mechanism([paper_design(), Design(leg_angles_deg=(0, 90, -90)),
    ...                              Design(leg_angles_deg=(15, 135, -105)), Design(leg_angles_deg=(0, 90, 180))])
    >>> [g.names for g in groups]
    [('paper', 'legs 15, 135, -105 deg, edge 1'), ('legs 0, 90, -90 deg, edge 1', 'legs 0, 90, 180 deg, edge 1')]
    """
    groups: dict = {}
    for d in designs:
        require_design(d, "each design")
        canon, m = canonical_design(d)
        key = canon.leg_angles_deg
        if key not in groups:
            groups[key] = (canon, [], [])
        groups[key][1].append(d)
        groups[key][2].append(m)
    return tuple(MechanismGroup(c, tuple(ms), tuple(ops)) for c, ms, ops in groups.values())


#: the items of :func:`profile_equivalence` that must agree
PROFILE_ITEMS = ("dkm_degree", "home_modes", "self_motion_components", "det_A")


def profile_equivalence(design: Design, other: Design, seed: int = 0, points: int = 20) -> dict:
    """Check, by computing both profiles (:func:`ppps.atlas.layout_profile`), that two designs are one robot.

    Generalises :func:`ppps.atlas.base_rotation_equivalence` from a turned base to any operation
    of the group.  With the maps of :func:`same_mechanism`:

    - the DKM degree and the home modes must agree (the joint map is linear, so the home actuation,
      all actuated joints zero, maps to itself);
    - each self-motion component must map onto one of the other's: a random real point of it
      (:func:`ppps.atlas.component_sample`), mapped, satisfies the other's generators, and back;
      reality, dimension and motion type agree and the tilt follows R'33 = chi R33;
    - det A' at the mapped orientation is (-1)ʳ lambda^3 det A, r the number of reversed axes: the
      twists map with determinant lambda^3 (velocity of C1 scaled by lambda, angular velocity
      turned by G) and the six equations with determinant lambda^6 (-1)ʳ (the signs of rho_iy,
      rho_iz, legs moved in pairs of rows); checked at ``points`` random unit quaternions.

    Whether the home pose is singular, and the types of the surfaces in (q2, q3, q4), are reported
    but not required: the pose map moves the home orientation, and eliminating q1 (Eq. (22)) sees
    the same singular orientations through another chart.

    Returns
    -------
    dict
        ``operation`` (the map, in words), one boolean per item of :data:`PROFILE_ITEMS`, ``all``,
        ``det_A_ratio`` (the median measured ratio), ``det_A_expected`` ((-1)ʳ lambda^3) and
        ``det_A_spread`` (largest relative deviation of a ratio from it), ``home_singular_same``,
        ``surface_types_same``.

    Examples
    --------
    >>> from ppps import Design
    >>> eq = profile_equivalence(Design(leg_angles_deg=(0, 90, -90)), Design(leg_angles_deg=(0, 90, 180)))
    >>> eq["operation"], eq["all"], eq["surface_types_same"]
    ('turn the base by 90°, renumber legs 1, 2, 3 as 2, 3, 1', True, False)
    """
    from .atlas import component_sample, layout_profile
    from .kinematics import random_poses, validate_pose
    from .selfmotion import self_motion_conditions
    forward, backward = same_mechanism(design, other), same_mechanism(other, design)
    if not forward.same:
        raise ValueError(f"{design.name!r} and {other.name!r} are not the same mechanism")
    m = forward.map
    p, r = layout_profile(design, seed), layout_profile(other, seed)
    rng = np.random.default_rng(seed)

    def satisfies(d, comp, values):
        return all(abs(complex(sp.N(d.field.numeric(g).subs({S.by_name(k): v for k, v in values.items()}), 30)))
                   < 1e-9 * max(1.0, float(d.edge)) for g in comp.exact_generators())

    def matches(src, dst, eq, ps, pd):
        comps_s, comps_d = self_motion_conditions(src), self_motion_conditions(dst)
        for cs, prof in zip(comps_s, ps.components):
            if not cs.real:
                continue
            point = eq.map.map_joints(component_sample(src, cs, rng))
            hits = [k for k, cd in enumerate(comps_d) if cd.real and satisfies(dst, cd, point)]
            if len(hits) != 1:
                return False
            other_prof = pd.components[hits[0]]
            if (prof.dimension, prof.motion) != (other_prof.dimension, other_prof.motion) or \
                    abs(other_prof.r33 - eq.map.chi * prof.r33) > 1e-9:
                return False
        return sum(c.real for c in comps_s) == sum(c.real for c in comps_d) and len(comps_s) == len(comps_d)

    comps = matches(design, other, forward, p, r) and matches(other, design, backward, r, p)
    det_p = sp.lambdify(S.quaternion, design.field.numeric(p.det_constant * sp.Mul(*(f**k for f, k in p.factors))))
    det_r = sp.lambdify(S.quaternion, other.field.numeric(r.det_constant * sp.Mul(*(f**k for f, k in r.factors))))
    ratios = []
    for pose in random_poses(rng, points):
        q = [pose[k] for k in ("q1", "q2", "q3", "q4")]
        image = validate_pose(m.map_pose(design, pose))
        a = float(det_p(*q))
        if abs(a) > 1e-6:
            ratios.append(float(det_r(*(image[k] for k in ("q1", "q2", "q3", "q4")))) / a)
    ratio = float(np.median(ratios))
    expected = (-1) ** sum(m.reversed_legs) * float(m.scale) ** 3
    spread = float(np.max(np.abs(np.array(ratios) - expected))) / abs(expected)
    out = {
        "operation": m.describe(),
        "dkm_degree": p.dkm_degree == r.dkm_degree,
        "home_modes": (p.home_self_motion, p.home_isolated_modes, p.home_families)
        == (r.home_self_motion, r.home_isolated_modes, r.home_families),
        "self_motion_components": bool(comps),
        "det_A": len(ratios) > points // 2 and spread < 1e-9,
        "det_A_ratio": ratio, "det_A_expected": expected, "det_A_spread": spread,
        "home_singular_same": p.home_singular == r.home_singular,
        "surface_types_same": sorted(x.type for x in p.surfaces) == sorted(x.type for x in r.surfaces),
    }
    out["all"] = all(out[k] for k in PROFILE_ITEMS)
    return out


# ---------------------------------------------------------------------------
# Proofs for a general layout
# ---------------------------------------------------------------------------
_HALF = sp.symbols("c_h s_h", real=True)
_SCALE = sp.Symbol("lambda", positive=True)
_THETA = sp.symbols("theta1:4", real=True)
_TURN = sp.Symbol("alpha", real=True)


def _general_layout():
    from .singularity import EDGE, LAYOUT_COS, LAYOUT_SIN
    return LAYOUT_COS, LAYOUT_SIN, EDGE


@functools.lru_cache(maxsize=None)
def _proof_ring():
    """The polynomial ring of the general proofs, lex with sqrt(3), s_h and q1 first, and its relations.

    sqrt(3) is the variable s (:data:`ppps.algebra.SQRT3`); the relations s^2 - 3, c_h^2 + s_h^2 - 1 and
    ‖q‖^2 - 1 have coprime leading terms s^2, s_h^2, q1^2, so they form a Groebner basis and the
    remainder on division by them is a normal form: an identity holds exactly when it is zero.
    """
    from sympy.polys.orderings import lex
    from sympy.polys.rings import ring
    from .algebra import SQRT3, unit_norm
    C, Sn, e = _general_layout()
    c, s = _HALF
    gens = [SQRT3, s, S.q1, c, S.q2, S.q3, S.q4, _SCALE, e, *C, *Sn, *S.position,
            *sp.symbols("r11:14 r21:24 r31:34")]
    R, *_ = ring(gens, sp.QQ, lex)
    relations = [R.from_expr(SQRT3**2 - 3), R.from_expr(c**2 + s**2 - 1), R.from_expr(unit_norm())]
    return R, relations


def _in_ring(expr):
    from .algebra import sqrt3_as_symbol
    R, _ = _proof_ring()
    return R.from_expr(sqrt3_as_symbol(expr))


def _vanishes(element) -> bool:
    """Whether a ring element is zero modulo the relations of :func:`_proof_ring`."""
    _, relations = _proof_ring()
    return element.rem(relations) == 0


def _identity_for(m: MechanismMap) -> bool:
    """The identity of the module docstring for one discrete type, turn, scale, edge and layout symbolic."""
    C, Sn, e = _general_layout()
    c, s = _HALF
    frames = [frame_matrix(ci, si) for ci, si in zip(C, Sn)]
    points = [e * V for V in _unit_platform()]
    source = vertices_in_frames(frames, points)
    # the new design's frames, from the angle formula of MechanismMap.leg_angles
    trig = {sp.cos(_TURN): c**2 - s**2, sp.sin(_TURN): 2 * c * s,
            **{sp.cos(t): ci for t, ci in zip(_THETA, C)}, **{sp.sin(t): si for t, si in zip(_THETA, Sn)}}
    new_angles = m.leg_angles([t * 180 / sp.pi for t in _THETA], turn=_TURN * 180 / sp.pi)
    new_frames = [frame_matrix(*(sp.expand(sp.expand_trig(f(sp.expand(a * sp.pi / 180)))).xreplace(trig)
                                 for f in (sp.cos, sp.sin))) for a in new_angles]
    new_points = [_SCALE * e * V for V in _unit_platform()]
    image = vertices_in_frames(new_frames, new_points)
    R, _ = _proof_ring()
    sub = [(R.gens[R.symbols.index(k)], _in_ring(v))
           for k, v in m.pose_substitution(e, half=_HALF, scale=_SCALE).items()]
    for i in (1, 2, 3):
        k = m.relabel[i - 1]
        for a in range(3):
            lhs = _in_ring(image[k - 1][a]).compose(sub)
            if not _vanishes(lhs - _in_ring(_SCALE * m.leg_signs(i)[a] * source[i - 1][a])):
                return False
    return True


def _reflection_identity() -> bool:
    """The reflection in the base plane, z -> -z in the world and in the platform's frame, maps each design onto itself.

    With M = diag(1, 1, -1): R' = M R M is a rotation, P' = M P, and F_i^T (R' V_i + P') = M F_i^T (R V_i + P)
    (M commutes with the leg frames and fixes the platform points), i.e. rho_iz -> -rho_iz.
    """
    C, Sn, e = _general_layout()
    M = sp.diag(1, 1, -1)
    R = sp.Matrix(3, 3, sp.symbols("r11:14 r21:24 r31:34"))
    P = sp.Matrix(S.position)
    for ci, si, V in zip(C, Sn, _unit_platform()):
        F = frame_matrix(ci, si)
        lhs = F.T * (M * R * M * (e * V) + M * P)
        rhs = M * F.T * (R * (e * V) + P)
        if (lhs - rhs).applyfunc(sp.expand) != sp.zeros(3, 1):
            return False
    return True


@shared_result
def group_action_identities() -> dict:
    """Prove, for a general layout, that every operation of the group maps solutions to solutions.

    For each of the 2 x 8 x 6 = 96 discrete types (upside-down or not, which axes reversed, which
    renumbering), with the leg directions (c_i, s_i), the edge e, the scale lambda and the half
    turn (c_h, s_h) as symbols: the leg-frame coordinates of the image design (its frames from the
    angle formula of :meth:`MechanismMap.leg_angles`, its points of edge lambda e) at the mapped
    pose (:meth:`MechanismMap.pose_substitution`, a quaternion map) equal lambda T_i times those
    of the source, by expansion and reduction modulo c_h^2 + s_h^2 = 1 and ‖q‖^2 = 1.  The
    y and z rows are the constraint equations (12)-(17); the x rows the passive joints.  Also
    proved: the reflection in the base plane maps every design onto itself (see the module
    docstring), and the tilt changes as R'33 = chi R33.

    Returns
    -------
    dict
        ``cases`` (96), ``holds`` (every case), ``failures`` (descriptions), ``reflection``,
        ``tilt`` (R'33 = chi R33 for every case), ``seconds`` (CPU time).

    Examples
    --------
    >>> r = group_action_identities()  # doctest: +SKIP
    >>> r["cases"], r["holds"], r["reflection"], r["tilt"]  # doctest: +SKIP
    (96, True, True, True)
    """
    start = time.process_time()
    failures, tilt = [], True
    cases = 0
    for u in (False, True):
        for rev in product((False, True), repeat=3):
            for relabel in permutations((1, 2, 3)):
                m = MechanismMap(0, u, rev, relabel)
                cases += 1
                if not _identity_for(m):
                    failures.append(m.describe())
                tilt = tilt and _tilt_rule(m)
    return {"cases": cases, "holds": not failures, "failures": failures, "reflection": _reflection_identity(),
            "tilt": tilt, "seconds": time.process_time() - start}


def _tilt_rule(m: MechanismMap) -> bool:
    """R'33 = chi R33 for the pose map of ``m`` (turn symbolic), modulo the relations."""
    _, _, e = _general_layout()
    sub = m.pose_substitution(e, half=_HALF, scale=_SCALE)
    R = rotation_matrix(S.quaternion)
    Rp = rotation_matrix(tuple(sub[q] for q in S.quaternion))
    return _vanishes(_in_ring(Rp[2, 2] - m.chi * R[2, 2]))


# ---------------------------------------------------------------------------
# The sign of the tilt: the orientation of the layout
# ---------------------------------------------------------------------------
def _lambdas(C, Sn):
    """lambda_i = n_j x n_k (cyclic) for n_i = (-sin theta_i, cos theta_i): lambda_1 = sin(theta_3 - theta_2)."""
    n = [(-s, c) for c, s in zip(C, Sn)]
    return [n[j][0] * n[k][1] - n[j][1] * n[k][0] for j, k in ((1, 2), (2, 0), (0, 1))]


@functools.lru_cache(maxsize=None)
def tilt_sign_identity() -> bool:
    """‖K_2‖^2 - ‖K_1‖^2 = -2 sqrt(3) e^2 lambda_1 lambda_2 lambda_3 for a general layout (exact).

    K_1 = sum lambda_i nu_i conj(V_i), K_2 = sum lambda_i nu_i V_i with nu_i = i e^{i theta_i}
    (:func:`ppps.selfmotion.planar_invariants`) and the tilt of the self-motions
    R33 = (‖K_2‖ - ‖K_1‖) / (‖K_1‖ + ‖K_2‖) (:func:`ppps.selfmotion.self_motion_conditions`).
    So R33 has the sign of -lambda_1 lambda_2 lambda_3 (:func:`layout_orientation`), and R33 = 0
    when two passive axes are parallel.  Proved by expansion with (c_i, s_i) and e as symbols;
    no relation is needed.

    Examples
    --------
    >>> tilt_sign_identity()
    True
    """
    C, Sn, e = _general_layout()
    lam = _lambdas(C, Sn)
    nu = [-s + sp.I * c for c, s in zip(C, Sn)]
    V = [e * (v[0] + sp.I * v[1]) for v in _unit_platform()]
    K1 = sum(l_ * m_ * sp.conjugate(v) for l_, m_, v in zip(lam, nu, V))
    K2 = sum(l_ * m_ * v for l_, m_, v in zip(lam, nu, V))

    def abs2(z):
        z = sp.expand(z)
        return sp.expand(sp.re(z) ** 2 + sp.im(z) ** 2)
    return sp.expand(abs2(K2) - abs2(K1) + 2 * sp.sqrt(3) * e**2 * lam[0] * lam[1] * lam[2]) == 0


def tilt_sign_at(design: Design) -> bool:
    """The identity of :func:`tilt_sign_identity` at one design, exactly, from its planar invariants."""
    from .selfmotion import planar_invariants
    K = require_design(design).field
    inv = planar_invariants(design)
    k1 = sum(K.to_generator(v) ** 2 for v in inv.K_upright)
    k2 = sum(K.to_generator(v) ** 2 for v in inv.K_flipped)
    lam = [K.to_generator(v) for v in inv.lam]
    sqrt3 = K.to_generator(K.sqrt3)
    return K.reduce(k2 - k1 + 2 * sqrt3 * K.to_generator(design.edge) ** 2 * lam[0] * lam[1] * lam[2]) == 0


def layout_orientation(leg_angles_deg):
    """The orientation chi = -sign(lambda_1 lambda_2 lambda_3) of layouts, vectorized.

    +1 when the passive axes' directions (mod 180°) turn counterclockwise in the order 1, 2, 3,
    -1 when clockwise, 0 when two are parallel.

    ``leg_angles_deg`` has shape (..., 3); exact for angles that are multiples of a grid step
    (the signs of the sines are read from the angles modulo 360).

    Examples
    --------
    >>> [int(v) for v in layout_orientation([[0, 120, -120], [0, 60, 120], [0, 90, 180]])]
    [-1, 1, 0]
    """
    a = np.asarray(leg_angles_deg, float)

    def sign_sin(d):
        d = np.round(np.mod(d, 360.0), 9)
        return np.where((d == 0) | (d == 180), 0, np.where(d < 180, 1, -1))
    t1, t2, t3 = a[..., 0], a[..., 1], a[..., 2]
    return -(sign_sin(t3 - t2) * sign_sin(t1 - t3) * sign_sin(t2 - t1))


# ---------------------------------------------------------------------------
# The layout plane
# ---------------------------------------------------------------------------
@dataclass(frozen=True)
class PlaneSymmetry:
    """One map of the layout plane (theta_2, theta_3) -> matrix (theta_2, theta_3) + offset (mod 360°).

    ``operation`` is one operation of the group inducing it (its turn brings the new leg 1 to 0°
    and depends on the point; it is left at 0); ``chi`` the sign taken by R33.
    """

    matrix: tuple
    offset: tuple
    chi: int
    operation: MechanismMap

    def __call__(self, theta2, theta3):
        """The image of grid points (degrees), wrapped to [-180, 180)."""
        (a, b), (c, d) = self.matrix
        t2, t3 = np.asarray(theta2, float), np.asarray(theta3, float)
        u = a * t2 + b * t3 + float(self.offset[0])
        v = c * t2 + d * t3 + float(self.offset[1])
        return np.mod(u + 180.0, 360.0) - 180.0, np.mod(v + 180.0, 360.0) - 180.0


@functools.lru_cache(maxsize=None)
def layout_plane_group() -> tuple:
    """The operations of the group acting on the layout plane (leg 1 at 0°): distinct affine maps.

    Each discrete type (upside-down, reversals, renumbering) gives new angles a'_sigma(i) =
    (-1)ᵘ a_i + 180° r_i for (a_1, a_2, a_3) = (0, theta_2, theta_3); turning the new leg 1
    back to 0° gives an affine map of (theta_2, theta_3) modulo 360° with an integer matrix.
    The distinct maps form the group on the plane.

    Examples
    --------
    >>> G = layout_plane_group()
    >>> len(G), sorted({g.chi for g in G})
    (48, [-1, 1])
    """
    t2, t3 = sp.symbols("t2 t3", real=True)
    maps = {}
    for u in (False, True):
        for rev in product((False, True), repeat=3):
            for relabel in permutations((1, 2, 3)):
                m = MechanismMap(0, u, rev, relabel)
                new = m.leg_angles((0, t2, t3))
                rel = [sp.expand(new[k] - new[0]) for k in (1, 2)]
                matrix = tuple(tuple(int(r.coeff(t)) for t in (t2, t3)) for r in rel)
                offset = tuple(int(sp.Mod(r.subs({t2: 0, t3: 0}), 360)) for r in rel)
                key = (matrix, offset)
                if key in maps and maps[key].chi != m.chi:
                    raise ArithmeticError("two operations with one map of the plane change R33 differently")
                maps.setdefault(key, PlaneSymmetry(matrix, offset, m.chi, m))
    return tuple(maps.values())


@functools.lru_cache(maxsize=None)
def fundamental_domain() -> dict:
    """The fundamental domain of :func:`layout_plane_group` on the layout plane, exactly.

    The canonical form (:func:`canonical_design`) puts every layout at theta_2 = g1,
    theta_3 = g1 + g2 with 0 <= g1 <= g2 <= g3 = 180 - g1 - g2, that is in the triangle
    theta_2 >= 0, theta_3 >= 2 theta_2, 2 theta_3 <= 180 + theta_2.  Its corners are computed
    from these lines; its area times the group's order equals the area 360² of the plane, so
    its images cover the plane without overlap.

    Returns
    -------
    dict
        ``inequalities`` (expressions >= 0 in t2, t3), ``vertices`` (three (theta_2, theta_3)),
        ``area``, ``share`` (area / 360²), ``order``.

    Examples
    --------
    >>> D = fundamental_domain()
    >>> D["vertices"], D["share"], D["order"] * D["share"]
    (((0, 0), (0, 90), (60, 120)), 1/48, 1)
    """
    t2, t3 = sp.symbols("t2 t3", real=True)
    g1, g2 = t2, t3 - t2
    g3 = 180 - g1 - g2
    ineq = (g1, g2 - g1, g3 - g2)
    vertices = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        sol = sp.solve([ineq[i], ineq[j]], [t2, t3], dict=True)[0]
        vertices.append((sol[t2], sol[t3]))
    vertices = tuple(sorted(vertices))
    (x1, y1), (x2, y2), (x3, y3) = vertices
    area = abs((x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1)) / 2
    order = len(layout_plane_group())
    return {"inequalities": tuple(sp.expand(i) for i in ineq), "vertices": vertices, "area": area,
            "share": sp.Rational(area, 360**2), "order": order}


def _grid_units(step_deg):
    n = 360 / step_deg
    if not (float(n).is_integer() and int(round(n)) % 2 == 0):
        raise ValueError(f"step_deg must divide 180 degrees, got {step_deg!r}")
    return int(round(180 / step_deg))


def canonical_grid_points(theta2, theta3, step_deg: float = 5.0) -> dict:
    """Every layout (0, theta_2, theta_3) of a grid mapped to its canonical point, vectorized.

    Integer arithmetic in units of ``step_deg`` (which must divide 180°): the directions
    mod 180°, their sorted gaps g1 <= g2 <= g3, the canonical point (g1, g1 + g2) in the
    fundamental domain, the representative layout (the canonical design's theta_2, theta_3,
    with theta_2 = -180° standing for 180° when g1 = 0) and the orientation chi
    (:func:`layout_orientation`).

    Returns
    -------
    dict of arrays
        ``theta2``, ``theta3`` (canonical point), ``rep_theta2``, ``rep_theta3`` (the
        representative, on the grid [-180, 180)), ``gaps`` (..., 3), ``chi``, ``degenerate``
        (all three axes parallel: no design).

    Examples
    --------
    >>> c = canonical_grid_points([120, 90], [-120, 180])
    >>> c["theta2"].tolist(), c["theta3"].tolist(), c["rep_theta2"].tolist(), c["chi"].tolist()
    ([60.0, 0.0], [120.0, 90.0], [60.0, -180.0], [-1, 0])
    """
    h = _grid_units(step_deg)
    k2 = np.rint(np.asarray(theta2, float) / step_deg).astype(int)
    k3 = np.rint(np.asarray(theta3, float) / step_deg).astype(int)
    d = np.sort(np.stack([np.zeros_like(k2), np.mod(k2, h), np.mod(k3, h)], axis=-1), axis=-1)
    gaps = np.stack([d[..., 1] - d[..., 0], d[..., 2] - d[..., 1], h - (d[..., 2] - d[..., 0])], axis=-1)
    gaps = np.sort(gaps, axis=-1)
    c2, c3 = gaps[..., 0], gaps[..., 0] + gaps[..., 1]
    rep2 = np.where(c2 == 0, -h, c2)
    chi = layout_orientation(np.stack([np.zeros_like(k2), k2, k3], axis=-1) * float(step_deg))
    return {"theta2": c2 * float(step_deg), "theta3": c3 * float(step_deg), "rep_theta2": rep2 * float(step_deg),
            "rep_theta3": c3 * float(step_deg), "gaps": gaps * float(step_deg), "chi": chi,
            "degenerate": gaps[..., 2] == h}


def _index(values, grid, step):
    return np.rint((np.asarray(values, float) - grid[0]) / step).astype(int) % len(grid)


def layout_plane_symmetry(the_map: dict) -> dict:
    """The layout-plane map (:func:`ppps.atlas.layout_plane_map`) seen through the group.

    - ``r33_filled``: the map with its blank layouts (two legs at one angle) given the value of the
      layout with one of those legs reversed, which is the same mechanism with the same R33 (the
      poses are not moved); only the layouts with all three axes parallel stay blank;
    - ``r33_domain``: the map on the grid points of the fundamental domain (:func:`fundamental_domain`),
      nan elsewhere, each point showing its representative's value (theta_2 = 180° for the edge
      theta_2 = 0); it equals abs(R33), the mechanism's invariant;
    - the checks: R33(g x) = chi(g) R33(x) for every map g of :func:`layout_plane_group` at every grid
      point (``invariance_deviation``), R33 = chi(x) abs(R33(canonical x)) at every point
      (``canonical_deviation``), R33 = 0 where two axes are parallel (``parallel_largest``);
    - counts: ``blank`` before and after filling, ``layouts`` (grid points that are designs),
      ``mechanisms`` (their distinct canonical points), ``domain_points``.

    Examples
    --------
    >>> from ppps.atlas import layout_plane_map
    >>> s = layout_plane_symmetry(layout_plane_map(5.0))
    >>> s["order"], s["blank_before"], s["blank_after"], s["mechanisms"], s["invariance_deviation"] < 1e-12
    (48, 214, 4, 126, True)
    """
    step = float(the_map["step_deg"])
    grid2, grid3, r33 = np.asarray(the_map["theta2"]), np.asarray(the_map["theta3"]), np.asarray(the_map["r33"])
    h = _grid_units(step)
    T2, T3 = np.meshgrid(grid2, grid3)
    angles = np.stack([np.zeros_like(T2), T2, T3], axis=-1)
    blank = np.isnan(r33)
    # the same layout with one of two legs at one angle reversed (leg 2, else leg 3)
    k2, k3 = np.rint(T2 / step).astype(int) % (2 * h), np.rint(T3 / step).astype(int) % (2 * h)
    flip2 = (k2 == 0) | (k2 == k3)
    rev2 = np.where(flip2, T2 + 180.0, T2)
    rev3 = np.where(~flip2 & (k3 == 0), T3 + 180.0, T3)
    partner = r33[_index(rev3, grid3, step), _index(rev2, grid2, step)]
    filled = np.where(blank, partner, r33)
    canon = canonical_grid_points(T2, T3, step)
    rep = filled[_index(canon["rep_theta3"], grid3, step), _index(canon["rep_theta2"], grid2, step)]
    in_domain = (canon["theta2"] == T2) & (canon["theta3"] == T3)
    domain = np.where(in_domain, filled, np.nan)
    # checks on every grid point
    dev = 0.0
    for g in layout_plane_group():
        u, v = g(T2, T3)
        img = r33[_index(v, grid3, step), _index(u, grid2, step)]
        ok = ~np.isnan(img) & ~blank
        if ok.any():
            dev = max(dev, float(np.max(np.abs(img[ok] - g.chi * r33[ok]))))
    finite = ~np.isnan(filled)
    chi = canon["chi"]
    canonical_dev = float(np.max(np.abs(filled[finite] - chi[finite] * np.abs(rep[finite]))))
    parallel = finite & (chi == 0)
    valid = ~canon["degenerate"]
    keys = set(zip(canon["theta2"][valid].tolist(), canon["theta3"][valid].tolist()))
    negative_on_domain = float(np.nanmin(domain)) if np.any(~np.isnan(domain)) else float("nan")
    D = fundamental_domain()
    return {
        "step_deg": step, "theta2": grid2, "theta3": grid3, "order": D["order"], "share": D["share"],
        "vertices": D["vertices"], "r33_filled": filled, "r33_domain": domain, "in_domain": in_domain,
        "canonical": canon, "invariance_deviation": dev, "canonical_deviation": canonical_dev,
        "parallel_largest": float(np.max(np.abs(filled[parallel]))) if parallel.any() else 0.0,
        "parallel_points": int(parallel.sum()), "domain_smallest": negative_on_domain,
        "blank_before": int(blank.sum()), "blank_after": int(np.isnan(filled).sum()),
        "layouts": int(valid.sum()), "mechanisms": len(keys), "domain_points": int((in_domain & valid).sum()),
        "filled_points": int((blank & finite).sum()),
    }


# ---------------------------------------------------------------------------
# Findings
# ---------------------------------------------------------------------------
_SCOPE_ALL = ("every layout of three horizontal passive axes with an equilateral platform "
              "(any leg angles, any edge)")


def _slug(text: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", text.lower()).strip("-")


def _angles_text(design: Design) -> str:
    return _and([f"{_degrees(a)}°" for a in design.leg_angles_deg])


def _sci(x) -> str:
    from .typeset import sci
    return f"${sci(x)}$"


def mechanism_findings(designs, seed: int = 0, n: int = 20, step_deg: float = 5.0) -> list:
    """The findings of the mechanism analysis, for the given designs and the layout-plane map.

    Returns
    -------
    list of ppps.findings.Finding
        ``mechanism-operations`` (the group acts on every layout, proved), ``mechanism-reflections``,
        ``mechanism-layout-plane`` (the group on the plane and its fundamental domain),
        ``mechanism-tilt-sign`` (the sign of R33 is the orientation of the legs),
        ``mechanism-map-repeats`` (how the map repeats), ``mechanism-blank-layouts``,
        ``mechanism-grid-count``, ``mechanism-designs`` (the designs grouped), one
        ``mechanism-of-NAME`` per group of two or more designs, and ``mechanism-maps-checked``
        (the maps on random poses).

    Examples
    --------
    >>> from ppps import Design, paper_design
    >>> fs = mechanism_findings([paper_design(), Design(leg_angles_deg=(0, 60, 120), edge=2)], n=3)  # doctest: +SKIP
    >>> [f.id for f in fs][:3]  # doctest: +SKIP
    ['mechanism-operations', 'mechanism-reflections', 'mechanism-layout-plane']
    """
    from .atlas import layout_plane_map
    designs = [require_design(d, "each design") for d in designs]
    out = []
    ident = group_action_identities()
    out.append(Finding(
        id="mechanism-operations",
        statement=(
            "Turning the base by any angle, turning the whole robot upside down, reversing any passive axis "
            "(its leg frame turned by 180°, which changes the signs of $\\rho_{ix}$ and $\\rho_{iy}$ but not of "
            "$\\rho_{iz}$), renumbering the legs (the platform's frame turned by 120° about its normal for a cyclic "
            "renumbering, or by a half-turn about a median for a swap of two legs) and scaling give the same robot: "
            f"for {'all' if ident['holds'] else 'only some'} of the {ident['cases']} combinations of the discrete "
            "operations the mapped poses and joint values satisfy the image's constraint equations (12)-(17), and "
            "$R_{33}$ becomes $R'_{33} = \\chi R_{33}$, with $\\chi = -1$ for an odd renumbering (a swap of two "
            "legs) or for the upside-down turn, and $\\chi = 1$ for both together or neither."),
        scope=_SCOPE_ALL, standing="proved",
        method=("symbolic identity with the leg directions, the edge, the scale and the turn of the base as symbols "
                "(through $c_h$ and $s_h$, the cosine and sine of half its angle), expanded and reduced modulo "
                "$c_h^2 + s_h^2 = 1$ and $|q|^2 = 1$"),
        function="ppps.mechanism.group_action_identities",
        checks=(f"{ident['cases']} discrete types, the turn symbolic", "the tilt rule for every type")))
    out.append(Finding(
        id="mechanism-reflections",
        statement=(
            "A mirror image identifies no further layouts: the reflection in the base plane, with the platform's "
            "frame reflected too, maps every design onto itself with $\\rho_{iz} \\mapsto -\\rho_{iz}$, so every "
            "mirror image is a proper operation of the group followed by it; the group is taken of proper motions."
            if ident["reflection"] else
            "The reflection in the base plane does not map a design onto itself."),
        scope=_SCOPE_ALL, standing="proved", method="expansion with a general rotation matrix and layout",
        function="ppps.mechanism.group_action_identities"))
    D = fundamental_domain()
    (a1, b1), (a2, b2), (a3, b3) = D["vertices"]
    out.append(Finding(
        id="mechanism-layout-plane",
        statement=(
            f"On the layout plane (leg 1 at 0°, legs 2 and 3 at $\\theta_2$, $\\theta_3$) the operations act as "
            f"{D['order']} distinct maps; the triangle with corners ({_degrees(a1)}°, {_degrees(b1)}°), "
            f"({_degrees(a2)}°, {_degrees(b2)}°) and ({_degrees(a3)}°, {_degrees(b3)}°), where the gaps between the "
            "directions of the passive axes modulo 180° satisfy $g_1 \\le g_2 \\le g_3$, is a fundamental domain "
            f"and holds 1/{sp.Rational(1, 1) / D['share']} of the plane."),
        scope="the layout plane, every layout with leg 1 at 0°", standing="proved",
        method=("exact enumeration of the 96 discrete operations as integer affine maps of the plane; the canonical "
                "form maps every layout into the triangle, and its area times the group's order is the plane's"),
        function="ppps.mechanism.fundamental_domain"))
    tilt_ok = tilt_sign_identity()
    at = [d for d in designs if _field_small(d)]
    if not all(tilt_sign_at(d) for d in at):
        raise ArithmeticError("the sign identity of the tilt fails at a design")
    out.append(Finding(
        id="mechanism-tilt-sign",
        statement=(
            "The $R_{33}$ of the self-motions has the sign of the legs' orientation: "
            "$|K_2|^2 - |K_1|^2 = -2\\sqrt{3}\\, e^2 \\lambda_1 \\lambda_2 \\lambda_3$, so $R_{33} < 0$ (the platform "
            "turned over) exactly when the directions of the passive axes modulo 180° turn clockwise in the order of "
            "the legs, $R_{33} > 0$ exactly when they turn counterclockwise and $R_{33} = 0$ exactly when two axes are "
            "parallel; "
            "$|R_{33}|$ is the mechanism's invariant, and its sign depends only on how the legs are numbered and "
            "which way is up."
            if tilt_ok else "The sign identity of the tilt fails."),
        scope=_SCOPE_ALL, standing="proved",
        method="expansion with the leg directions and the edge as symbols",
        function="ppps.mechanism.tilt_sign_identity",
        checks=tuple([f"exactly at the {len(at)} given designs from their planar invariants"] if at else [])))
    the_map = layout_plane_map(step_deg)
    sym = layout_plane_symmetry(the_map)
    edge_change = float(np.nanmax(np.abs(layout_plane_map(step_deg, edge=2.0)["r33"] - the_map["r33"])))
    keep = sum(1 for g in layout_plane_group() if g.chi == 1)
    out.append(Finding(
        id="mechanism-map-repeats",
        statement=(
            "The map of $R_{33}$ repeats with period 180° in $\\theta_2$ and in $\\theta_3$ (reversing a passive axis "
            "does not move the poses, so $R_{33}$ is unchanged), and changes sign under "
            "$(\\theta_2, \\theta_3) \\mapsto (\\theta_3, \\theta_2)$ (renumbering legs 2 and 3 turns the platform's "
            "frame over) and under $(\\theta_2, \\theta_3) \\mapsto (-\\theta_2, -\\theta_3)$ (the robot turned upside "
            f"down): it is made of {sym['order']} copies of the fundamental domain, {keep} showing "
            f"$|R_{{33}}|$ and {sym['order'] - keep} showing $-|R_{{33}}|$."),
        scope=f"the layout-plane map of step {_degrees(step_deg)}°", standing="proved",
        method="the tilt rule $R'_{33} = \\chi R_{33}$ of the pose maps, proved symbolically",
        function="ppps.mechanism.layout_plane_symmetry",
        checks=(f"every map of the group at every one of the {sym['theta2'].size * sym['theta3'].size} grid points, "
                f"largest difference {_sci(sym['invariance_deviation'])}",
                f"$R_{{33}} = \\chi |R_{{33}}|$ of the canonical point everywhere, largest difference "
                f"{_sci(sym['canonical_deviation'])}",
                f"the map for edge 2 (a scaling) against edge 1, largest difference {_sci(edge_change)}")))
    out.append(Finding(
        id="mechanism-blank-layouts",
        statement=(
            f"The map's {sym['blank_before']} grid points with two legs at one angle are no design (a leg frame "
            f"would be given twice). With one of those legs reversed, {sym['filled_points']} of them are the same "
            "mechanism as a layout with two parallel passive axes, whose self-motions are vertical "
            "($R_{33} = 0$), and the map shows them with that value; the other "
            f"{sym['blank_after']}, whose three axes are then all parallel, are no robot and stay blank."),
        scope=f"the layout-plane map of step {_degrees(step_deg)}°", standing="proved",
        method=("a reversal is an operation of the group that moves no pose, so it keeps $R_{33}$; "
                "$R_{33} = 0$ with two parallel axes by the sign identity of the tilt"),
        function="ppps.mechanism.layout_plane_symmetry",
        checks=(f"$R_{{33}}$ of the map on the {sym['parallel_points']} grid points with two parallel axes (those with "
                "two legs along one direction included), largest "
                f"{_sci(sym['parallel_largest'])}",)))
    out.append(Finding(
        id="mechanism-grid-count",
        statement=(f"The {sym['layouts']} points of the {_degrees(step_deg)}° grid (all but the {sym['blank_after']} "
                   f"with three parallel axes; those with two legs along one direction counted as the mechanism they "
                   f"are with one leg reversed) are {sym['mechanisms']} distinct mechanisms, one for each grid point "
                   "of the fundamental domain."),
        scope=f"the layout-plane map of step {_degrees(step_deg)}°", standing="proved",
        method="exact canonical forms of every grid layout (integer arithmetic)",
        function="ppps.mechanism.canonical_grid_points",
        checks=(f"{sym['domain_points']} grid points in the fundamental domain besides its corner with three "
                "parallel axes",)))
    groups = group_by_mechanism(designs)
    texts = []
    for g in groups:
        names = _and(list(g.names))
        texts.append(f"{names} (canonical legs {_angles_text(g.canonical)})")
    out.append(Finding(
        id="mechanism-designs",
        statement=(f"The {len(designs)} designs are "
                   + (f"{len(groups)} distinct mechanisms: " if len(groups) > 1 else "one mechanism: ")
                   + "; ".join(texts) + "."),
        scope="the given designs", standing="proved",
        method="exact canonical forms (the gaps between the passive axes' directions) and the proved operations",
        function="ppps.mechanism.group_by_mechanism"))
    checks, worst, pairs, proved = [], 0.0, 0, True
    for g in groups:
        if len(g.members) < 2:
            continue
        first = g.members[0]
        for other in g.members[1:]:
            eq = same_mechanism(first, other)
            ch = eq.check(seed, n)
            worst = max(worst, ch.largest_deviation, ch.largest_residual)
            pairs += 1
            p = eq.prove()
            proved = proved and p is not False
            checks.append(f"{other.name}: {eq.map.describe()}"
                          + ("; equations mapped exactly" if p else ""))
        ops = "; ".join(f"{d.name}: {m.describe()}" for d, m in zip(g.members, g.maps))
        out.append(Finding(
            id=f"mechanism-of-{_slug(first.name)}",
            statement=(f"{_and(list(g.names))} are one mechanism, whose canonical form has legs at "
                       f"{_angles_text(g.canonical)} and edge 1; the operations taking each to it are, for {ops}."),
            scope="these designs", standing="proved", method="exact canonical forms and the proved operations",
            function="ppps.mechanism.canonical_design"))
    if pairs:
        out.append(Finding(
            id="mechanism-maps-checked",
            statement=(f"For {'the pair' if pairs == 1 else f'each of the {pairs} pairs'} of designs found to be one "
                       "mechanism, the map of poses and "
                       f"joint values takes the inverse kinematics of one to that of the other at {n} random poses "
                       f"(seed {seed}); the largest deviation is {_sci(worst)} of the edge."),
            scope="the given designs", standing="observed",
            method=f"{n} random poses per pair, seed {seed}", function="ppps.mechanism.MechanismEquivalence.check",
            checks=tuple(checks)))
    return out


def _field_small(design: Design) -> bool:
    try:
        return design.field.degree <= 12
    except Exception:  # noqa: BLE001 - a design without a number field is simply skipped
        return False
