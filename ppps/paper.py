"""What the paper prints, as data, and the registry of its checkable items.

This is the one place where the paper's formulas are typed in.  They are
used only to be *compared* with what :mod:`ppps` derives; no result of the
study is taken from here.

Numbering follows the LaTeX source: every displayed line of a ``gather`` or
``equation`` environment that is not ``\\nonumber`` gets the next number, so
the leg origins are Eqs. (1)-(3), R is Eq. (10), the constraint equations are
Eqs. (12)-(17), the degenerate quadratic is Eq. (19), the factorization of
det A is Eq. (21), the singularity surfaces Eq. (22) and the six polynomials
of the Groebner elimination Eq. (23).

Reference: D. Chablat, E. Ottaviano, S. Venkateswaran, "Self-Motion of the
3-PPPS Parallel Robot with Delta-Shaped Base", arXiv:1806.03951.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from . import symbols as S

__all__ = ["Item", "ITEMS", "item", "items_for", "is_input", "INPUT_ITEMS", "VERDICTS", "VERDICT_DEFINITIONS", "OutOfScope",
           "OUT_OF_SCOPE", "printed_leg_origins",
           "printed_vertices_from_joints", "printed_platform_points", "printed_home_pose",
           "printed_rotation_matrix", "printed_constraint_equations",
           "printed_equal_height_quadratic", "printed_det_A_factors",
           "printed_singularity_surfaces", "printed_self_motion_orientations",
           "printed_self_motion_conditions"]

#: The verdicts a chapter may give an item.
VERDICTS = ("exact", "up to normalisation", "holds with a remark", "regenerated", "differs", "not reproduced",
            "not computed within the budget")

#: What each verdict means: the one definition, shown in the introduction and the ledger.
VERDICT_DEFINITIONS = {
    "exact": "the derived result is the printed one: their difference expands to zero (modulo the "
             "unit-quaternion relation where the print uses it), or, for a claim, the computation "
             "confirms it as stated.",
    "up to normalisation": "the same equation up to a nonzero constant factor c, which is given "
                           "(printed = c × derived); for instance the study writes each constraint "
                           "with unit coefficient on its actuated joint, where the print clears "
                           "denominators. Nothing but the scaling differs.",
    "holds with a remark": "the content holds, but the paper's text, notation, caption or figure has "
                           "a slip, an omission or a loose wording, which the remark states.",
    "regenerated": "a figure whose original image is not in the paper's LaTeX source: it is redrawn "
                   "from the computation and judged against its caption and the text, which it bears out; "
                   "a redrawn figure whose caption has a slip is graded \"holds with a remark\".",
    "differs": "a real discrepancy: the computation contradicts what the paper prints or states "
               "(neither a constant factor nor a slip of wording).",
    "not reproduced": "the study could not carry out the check; the item is neither confirmed nor refuted.",
    "not computed within the budget": "the exact step that decides the item used up its budget of CPU time "
                                      "(the same on a quiet and on a loaded machine) for this design; the "
                                      "chapter says so and goes on without it, so the item is neither "
                                      "confirmed nor refuted for this design.",
}
assert tuple(VERDICT_DEFINITIONS) == VERDICTS, "every verdict needs exactly one definition"

CHAPTERS = ("01-geometry", "02-direct-kinematics", "03-parallel-singularities",
            "04-self-motion-orientations")


@dataclass(frozen=True)
class Item:
    """One checkable item of the paper.

    Attributes
    ----------
    id : str
        Stable identifier, e.g. ``"eq-14"`` or ``"claim-no-serial-singularity"``.
    kind : str
        ``"equation"``, ``"figure"`` or ``"claim"``.
    location : str
        Section and number as the LaTeX source numbers them.
    summary : str
        What the item states, in the study's words.
    printed : str or None
        The printed form (LaTeX), where there is one.
    chapter : str
        The chapter expected to check it.
    role : str
        ``"result"`` for something the paper derives or claims, ``"input"`` for a datum or a
        definition it restates (a leg origin with the base radius taken from the print, a platform
        vertex, the placement of Eq. (11)): such an item is checked like the others but it is not a
        finding, so the ledger and Key results show it apart, "restated as input".
    """

    id: str
    kind: str
    location: str
    summary: str
    printed: str | None
    chapter: str
    role: str = "result"


#: The roles an item may have (see :class:`Item`).
ROLES = ("result", "input")


def _eq(n, section, summary, printed, chapter, role="result"):
    return Item(f"eq-{n:02d}", "equation", f"{section}, Eq. ({n})", summary, printed, chapter, role)


_G, _K, _S = "§2.1", "§2.2", "§3"
#: every printed equation (Eqs. (1)-(23)), figure (Figures 1-4) and claim of the paper, as :class:`Item` records
ITEMS = (
    _eq(1, _G, "Leg origin A1", r"{\bf A}_1=[2, 0, 0]^T", CHAPTERS[0], "input"),
    _eq(2, _G, "Leg origin A2", r"{\bf A}_2=[-1, \sqrt{3}, 0]^T", CHAPTERS[0], "input"),
    _eq(3, _G, "Leg origin A3", r"{\bf A}_3=[-1, -\sqrt{3}, 0]^T", CHAPTERS[0], "input"),
    _eq(4, _G, "C1 from the joints of leg 1", r"{\bf C}_1=[\rho_{1x}, \rho_{1y}, \rho_{1z}]^T", CHAPTERS[0],
        "input"),
    _eq(5, _G, "C2 from the joints of leg 2 (leg frame turned by 2pi/3)",
        r"{\bf C}_2=[-\rho_{2x}/2-\sqrt{3}\rho_{2y}/2, \sqrt{3}\rho_{2x}/2-\rho_{2y}/2, \rho_{2z}]^T", CHAPTERS[0]),
    _eq(6, _G, "C3 from the joints of leg 3 (leg frame turned by \u22122pi/3)",
        r"{\bf C}_3=[-\rho_{3x}/2+\sqrt{3}\rho_{3y}/2, -\sqrt{3}\rho_{3x}/2-\rho_{3y}/2, \rho_{3z}]^T", CHAPTERS[0]),
    _eq(7, _G, "Platform vertex V1 in the moving frame", r"{\bf V}_1=[0,0,0]^T", CHAPTERS[0], "input"),
    _eq(8, _G, "Platform vertex V2 in the moving frame", r"{\bf V}_2=[-\sqrt{3}/2, 1/2, 0]^T", CHAPTERS[0], "input"),
    _eq(9, _G, "Platform vertex V3 in the moving frame", r"{\bf V}_3=[-\sqrt{3}/2, -1/2, 0]^T", CHAPTERS[0], "input"),
    _eq(10, _G, "Rotation matrix of a unit quaternion",
        r"{\bf R}=\begin{bmatrix} 2q_1^2+2q_2^2-1 & -2q_1q_4+2q_2q_3 & 2q_1q_3+2q_2q_4\\"
        r" 2q_1q_4+2q_2q_3 & 2q_1^2+2q_3^2-1 & -2q_1q_2+2q_3q_4\\"
        r" -2q_1q_3+2q_2q_4 & 2q_1q_2+2q_3q_4 & 2q_1^2+2q_4^2-1\end{bmatrix}", CHAPTERS[0]),
    _eq(11, _G, "Platform vertices in the world", r"{\bf C}_i = {\bf R}{\bf V}_i + {\bf P},\ {\bf P}=[x,y,z]^T", CHAPTERS[0],
        "input"),
    _eq(12, _G, "Constraint equation, leg 1, y", r"\rho_{1y}=y", CHAPTERS[0]),
    _eq(13, _G, "Constraint equation, leg 1, z", r"\rho_{1z}=z", CHAPTERS[0]),
    _eq(14, _G, "Constraint equation, leg 2, y",
        r"(2q_1q_4-x)\sqrt{3}+2q_1^2+3q_2^2-q_3^2-y-2\rho_{2y}=1", CHAPTERS[0]),
    _eq(15, _G, "Constraint equation, leg 2, z",
        r"-\sqrt{3}q_1q_3+\sqrt{3}q_2q_4-q_1q_2-q_3q_4+\rho_{2z}=z", CHAPTERS[0]),
    _eq(16, _G, "Constraint equation, leg 3, y",
        r"(2q_1q_4+x)\sqrt{3}-2q_1^2-3q_2^2+q_3^2-y-2\rho_{3y}=-1", CHAPTERS[0]),
    _eq(17, _G, "Constraint equation, leg 3, z",
        r"-\sqrt{3}q_1q_3+\sqrt{3}q_2q_4+q_1q_2+q_3q_4+\rho_{3z}=z", CHAPTERS[0]),
    _eq(18, _K, "The platform's edges have unit length",
        r"\|{\bf C}_1-{\bf C}_2\| = \|{\bf C}_1-{\bf C}_3\| = \|{\bf C}_2-{\bf C}_3\| = 1", CHAPTERS[1]),
    _eq(19, _K, "The DKM polynomial at zero heights degenerates to a quadratic",
        r"9\Sigma^2\rho_{1x}^2+6\sqrt{3}\,\Sigma^2(\rho_{2y}-\rho_{3y})\rho_{1x}"
        r"+\Sigma^2(\rho_{1y}^2+2\rho_{1y}\rho_{2y}+2\rho_{1y}\rho_{3y}+4\rho_{2y}^2-4\rho_{2y}\rho_{3y}+4\rho_{3y}^2-3)=0,"
        r"\ \Sigma=\rho_{1y}+\rho_{2y}+\rho_{3y}", CHAPTERS[1]),
    _eq(20, _S, "Velocity relation between twist and actuated joint rates",
        r"{\bf A}{\bf t}+{\bf B}\dot{\boldsymbol\rho}=0", CHAPTERS[2]),
    _eq(21, _S, "Factorization of det A",
        r"(q_1^2-q_2^2-q_3^2+q_4^2)(q_1-q_4)(q_1+q_4)=0", CHAPTERS[2]),
    _eq(22, _S, "Parallel singularity after eliminating q1",
        r"(q_2^2+q_3^2+2q_4^2-1)(2q_2^2+2q_3^2-1)=0", CHAPTERS[2]),
    _eq(23, _S, "Groebner elimination of the self-motion conditions: six polynomials in q2, q3, q4",
        r"q_2q_4,\ q_3q_4,\ q_2(q_2^2+q_3^2-1),\ q_3(q_2^2+q_3^2-1),\ q_4^3-q_4,\ "
        r"q_2^4+(q_3^2+q_4^2-1)q_2^2+q_3^2q_4^2", CHAPTERS[3]),
    Item("fig-1", "figure", "§2.1, Figure 1",
         "The robot at its home position (actuated joints blue, passive white, platform green)", None, CHAPTERS[0]),
    Item("fig-2", "figure", "§2.2, Figure 2",
         "Postures of the Cardanic self-motion starting from the home position; the green platform is one "
         "assembly mode obtained at home", None, CHAPTERS[1]),
    Item("fig-3", "figure", "§3, Figure 3",
         "The parallel singularity surfaces in quaternion space", None, CHAPTERS[2]),
    Item("fig-4", "figure", "§3, Figure 4",
         "Location of the self-motions in quaternion space", None, CHAPTERS[3]),
    Item("claim-unique-orientation", "claim", "§2.1, after Eq. (10)",
         "With q1 >= 0 and |q| = 1 every orientation has a unique quaternion", None, CHAPTERS[0]),
    Item("claim-home-pose", "claim", "§2.1, Figure 1 caption",
         "The pose x = 1/sqrt(3), y = z = 0, q = (1, 0, 0, 0) is the home position, where all actuated joints are zero",
         None, CHAPTERS[0]),
    Item("claim-u-shaped-quadratics", "claim", "§1",
         "For a U-shaped base the direct kinematics is simple and is solved with quadratic equations only "
         "(judged for the study's reading of that base, legs at 0°, 90° and −90°)", None, CHAPTERS[1]),
    Item("claim-dkm-quartic", "claim", "§2.2",
         "Eliminating two passive joints from the distance equations leaves a fourth-degree polynomial", None, CHAPTERS[1]),
    Item("claim-home-infinite", "claim", "§2.2",
         "At the home actuated values the DKM has infinitely many solutions (a self-motion)", None, CHAPTERS[1]),
    Item("claim-equal-heights", "claim", "§2.2",
         "The same holds whenever the three heights rho_iz are equal", None, CHAPTERS[1]),
    Item("claim-quadratic-vanishes", "claim", "§2.2, after Eq. (19)",
         "Every coefficient of the quadratic vanishes when rho1y + rho2y + rho3y = 0", None, CHAPTERS[1]),
    Item("claim-cardanic", "claim", "§2.2",
         "The self-motion is a Cardanic motion, as for the 3-RPR robot", None, CHAPTERS[1]),
    Item("claim-concurrent-axes", "claim", "§2.2",
         "A self-motion occurs when the passive joint axes meet in one point at angles of 2pi/3", None, CHAPTERS[1]),
    Item("claim-self-motion-conditions", "claim", "§2.2",
         "The DKM is positive-dimensional exactly when rho1y + rho2y + rho3y = 0, rho1z = rho2z and rho2z = rho3z",
         r"\rho_{1y}+\rho_{2y}+\rho_{3y}=0,\ \rho_{1z}=\rho_{2z},\ \rho_{2z}=\rho_{3z}", CHAPTERS[1]),
    Item("claim-numerical-miss", "claim", "§3, last paragraph",
         "Numerical DKM solvers may miss the self-motion because its conditions are never met exactly", None, CHAPTERS[1]),
    Item("claim-no-serial-singularity", "claim", "§3",
         "det B never vanishes: the robot has no serial singularity", None, CHAPTERS[2]),
    Item("claim-orientation-only", "claim", "§3",
         "The parallel singularities depend only on the orientation of the platform", None, CHAPTERS[2]),
    Item("claim-cylinder-ellipsoid", "claim", "§3, after Eq. (22)",
         "One singularity surface is a cylinder and the other an ellipsoid", None, CHAPTERS[2]),
    Item("claim-self-motion-singular", "claim", "§2.2",
         "The self-motion postures are singular configurations", None, CHAPTERS[3]),
    Item("claim-unit-circle", "claim", "§3, after Eq. (23)",
         "The common zeros of Eq. (23) and Eq. (22) form the unit circle of the (q2, q3) plane", None, CHAPTERS[3]),
    Item("claim-tangential", "claim", "§3, after Eq. (23)",
         "That circle is tangential to the parallel singularity", None, CHAPTERS[3]),
    Item("claim-any-position", "claim", "§3, last paragraph",
         "Since the singularity does not depend on position, the self-motion exists for infinitely many positions",
         None, CHAPTERS[3]),
)



@dataclass(frozen=True)
class OutOfScope:
    """A statement of the paper that the ledger does not judge, and why.

    Attributes
    ----------
    id : str
        Stable identifier, e.g. ``"scope-chen-2012"``.
    location : str
        Where the paper makes it.
    claim : str
        What it states, in the study's words.
    reason : str
        One line: why the study does not check it.
    cites : tuple of str
        The keys (in ``book/references.bib``) of the works the statement is about, cited where it is shown.
    """

    id: str
    location: str
    claim: str
    reason: str
    cites: tuple = ()


_OTHER_WORK = "it is about another paper's robot or results, which the study does not model"
#: The paper's statements outside the ledger: with ITEMS, every claim of the paper is listed.
OUT_OF_SCOPE = (
    OutOfScope("scope-design-simplification", "§1",
               "Simplifying the design parameters of a parallel robot can create self-motions",
               "a general statement about the literature, not about this robot",
               ("husty1994", "karger2002", "wohlhart2002")),
    OutOfScope("scope-agile-eye", "§1",
               "Every singular orientation of the 3-RRR spherical Agile Eye is a self-motion",
               _OTHER_WORK, ("bonev2006agile",)),
    OutOfScope("scope-cardanic-literature", "§1, §2.2 and §4",
               "The Cardanic self-motion was found before on the 3-RPR robot and on the PamInsa",
               _OTHER_WORK + "; the study shows only that this robot's self-motion is Cardanic",
               ("chablat2006rpr", "briot2008selfmotions")),
    OutOfScope("scope-six-leg-workspace", "§1",
               "Six-leg UPS, RUS and PUS manipulators have a limited orientation workspace because their legs interfere",
               "a statement about other architectures; the study computes no workspace or leg interference"),
    OutOfScope("scope-mepam-variants", "§1",
               "MEPaM variants: orthogonal legs give up to six DKP solutions and non-singular assembly-mode changes",
               _OTHER_WORK + " (the U-shaped base's quadratic DKM, stated in the same paragraph, is judged for the "
               "study's reading of that base: the claim on §1)", ("caro2012",)),
    OutOfScope("scope-three-variants-position", "§1",
               "For all three MEPaM variants the parallel singularity does not depend on the position",
               "checked for this design only (claim on §3); the other two designs are other papers'"),
    OutOfScope("scope-mepam-origin", "§1 and §2",
               "The robot is a simplified MEPaM built at Monash University, derived from the 3-PPSP of Byun and Cho",
               "a historical statement; nothing to compute", ("chen2012mepam", "byun1997")),
    OutOfScope("scope-chen-2012", "§2.2",
               "Chen et al. (2012) obtained a quartic by dialytic elimination and detected no self-motion",
               "Chen et al.'s computation is not available to rerun; the study derives its own quartic (claim on §2.2)",
               ("chen2012mepam",)),
    OutOfScope("scope-siropa", "§2.2 and §3",
               "The conditions and det A were obtained with the Siropa library's InfiniteEquations and ParallelSingularities",
               "the results are checked, the closed Maple library itself cannot be run here", ("siropa",)),
    OutOfScope("scope-orientation-parameters", "§2.1",
               "Euler and tilt-and-torsion angles have a physical meaning but are singular at some orientations",
               "a general fact about parametrizations, not a result of the paper", ("caro2012", "bonev2005tilt")),
    OutOfScope("scope-singularity-literature", "§3",
               "The singularities of the 3-PPPS were studied before with Euler angles or quaternions",
               "a statement about earlier papers", ("chablat2017ushaped",)),
    OutOfScope("scope-algebraic-dkm", "§4",
               "Self-motions often explain failures of algebraic DKM solvers; Groebner bases detect them, but "
               "characterizing them for six-DOF robots is hard because of the size of the equations",
               "a general assessment; the study shows it for this robot only (claims on §2.2 and §3)"),
    OutOfScope("scope-capaman", "§4",
               "The CaPaMan of the University of Cassino has the same type of singularity",
               "the CaPaMan is not modelled in the study, so this could not be checked", ("capaman",)),
)

_BY_ID = {it.id: it for it in ITEMS}
assert len(_BY_ID) == len(ITEMS), "duplicate item id"
assert all(it.role in ROLES for it in ITEMS), "an item role is not one of ROLES"
#: the ids of the items that restate an input or a definition (shown apart from the findings)
INPUT_ITEMS = tuple(it.id for it in ITEMS if it.role == "input")


def is_input(item_id: str) -> bool:
    """Whether the item restates an input or a definition of the paper rather than a result.

    Examples
    --------
    >>> is_input("eq-07"), is_input("eq-14")
    (True, False)
    """
    return item(item_id).role == "input"


def item(item_id: str) -> Item:
    """The registry item called ``item_id``; ``KeyError`` names the unknown id."""
    try:
        return _BY_ID[item_id]
    except KeyError:
        raise KeyError(f"unknown paper item {item_id!r}; see ppps.paper.ITEMS") from None


def items_for(chapter: str) -> list:
    """The registry items a chapter is expected to check."""
    return [it for it in ITEMS if it.chapter == chapter]


# ---------------------------------------------------------------------------
# Printed formulas, transcribed for comparison only.
# ---------------------------------------------------------------------------
_r3 = sp.sqrt(3)
x, y, z, q1, q2, q3, q4 = S.pose
r1y, r1z, r2y, r2z, r3y, r3z = S.actuated


def printed_leg_origins() -> list:
    """Eqs. (1)-(3) as printed: the leg origins A_i."""
    return [sp.Matrix([2, 0, 0]), sp.Matrix([-1, _r3, 0]), sp.Matrix([-1, -_r3, 0])]


def printed_vertices_from_joints() -> list:
    """Eqs. (4)-(6) as printed: C_i in the world from the joints of leg i."""
    r = S.rho
    return [
        sp.Matrix([r[1]["x"], r[1]["y"], r[1]["z"]]),
        sp.Matrix([-r[2]["x"]/2 - _r3*r[2]["y"]/2, _r3*r[2]["x"]/2 - r[2]["y"]/2, r[2]["z"]]),
        sp.Matrix([-r[3]["x"]/2 + _r3*r[3]["y"]/2, -_r3*r[3]["x"]/2 - r[3]["y"]/2, r[3]["z"]]),
    ]


def printed_platform_points() -> list:
    """Eqs. (7)-(9) as printed: the platform vertices V_i in the moving frame."""
    h = _r3 / 2
    return [sp.Matrix([0, 0, 0]), sp.Matrix([-h, sp.Rational(1, 2), 0]), sp.Matrix([-h, -sp.Rational(1, 2), 0])]


def printed_home_pose() -> dict:
    """The pose given in the caption of Figure 1."""
    return {"x": 1/_r3, "y": 0, "z": 0, "q1": 1, "q2": 0, "q3": 0, "q4": 0}


def printed_rotation_matrix() -> sp.Matrix:
    """Eq. (10) as printed."""
    return sp.Matrix([
        [2*q1**2 + 2*q2**2 - 1, -2*q1*q4 + 2*q2*q3, 2*q1*q3 + 2*q2*q4],
        [2*q1*q4 + 2*q2*q3, 2*q1**2 + 2*q3**2 - 1, -2*q1*q2 + 2*q3*q4],
        [-2*q1*q3 + 2*q2*q4, 2*q1*q2 + 2*q3*q4, 2*q1**2 + 2*q4**2 - 1]])


def printed_constraint_equations() -> list:
    """Eqs. (12)-(17) as printed, each as (left side) - (right side)."""
    return [
        r1y - y,
        r1z - z,
        (2*q1*q4 - x)*_r3 + 2*q1**2 + 3*q2**2 - q3**2 - y - 2*r2y - 1,
        -_r3*q1*q3 + _r3*q2*q4 - q1*q2 - q3*q4 + r2z - z,
        (2*q1*q4 + x)*_r3 - 2*q1**2 - 3*q2**2 + q3**2 - y - 2*r3y + 1,
        -_r3*q1*q3 + _r3*q2*q4 + q1*q2 + q3*q4 + r3z - z,
    ]


def printed_equal_height_quadratic() -> sp.Expr:
    """Eq. (19) as printed (a polynomial in rho1x, for rho1z = rho2z = rho3z = 0)."""
    s = r1y + r2y + r3y
    r1x = S.rho1x
    return (9*s**2*r1x**2 + 6*_r3*s**2*(r2y - r3y)*r1x
            + s**2*(r1y**2 + 2*r1y*r2y + 2*r1y*r3y + 4*r2y**2 - 4*r2y*r3y + 4*r3y**2 - 3))


def printed_self_motion_conditions() -> list:
    """The three conditions the paper reports from Siropa's InfiniteEquations."""
    return [r1y + r2y + r3y, r1z - r2z, r2z - r3z]


def printed_det_A_factors() -> list:
    """The factors of Eq. (21)."""
    return [q1**2 - q2**2 - q3**2 + q4**2, q1 - q4, q1 + q4]


def printed_singularity_surfaces() -> list:
    """The factors of Eq. (22)."""
    return [q2**2 + q3**2 + 2*q4**2 - 1, 2*q2**2 + 2*q3**2 - 1]


def printed_self_motion_orientations() -> list:
    """The six polynomials of Eq. (23), in the printed order."""
    return [q2*q4, q3*q4, q2*(q2**2 + q3**2 - 1), q3*(q2**2 + q3**2 - 1), q4**3 - q4,
            q2**4 + (q3**2 + q4**2 - 1)*q2**2 + q3**2*q4**2]
