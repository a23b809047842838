"""The wording of chapter 1, the geometry and the constraint equations: sentences made from its computed results.

Each function takes what ``notebooks/01-geometry.ipynb`` computed (with :mod:`ppps.geometry`,
:mod:`ppps.kinematics` and ``ppps.algebra.compare_printed``) and returns Markdown or LaTeX;
the template displays or glues it.  Numbers in statements go through :func:`ppps.typeset.sci` and
``ppps.book.atlas_records.shown_value``.
"""
from __future__ import annotations

import sympy as sp

from ppps import typeset
from ppps.book.atlas_records import number_word, shown_value

__all__ = ["ORIGIN_REMARK", "design_sentence", "long_equation", "printed_for_delta", "base_radius_sentence",
           "leg_point_label", "leg_point_reason", "edges_latex", "rotation_sentence", "non_unit_sentence",
           "double_cover_sentence", "constraint_note", "constraint_reason", "rigid_sentence", "home_sentence",
           "home_reason", "home_joints_tex", "check_pose_sentence", "check_pose_joints", "summary"]

#: the remark of the verdicts on Eqs. (1)-(3), the leg origins
ORIGIN_REMARK = ("The leg origins never enter Eqs. (4)–(17): the passive joint $\\rho_{ix}$ is measured along the leg "
                 "frame's $x$ axis from the base centre, not from $\\mathbf A_i$; changing the base radius leaves the constraint, "
                 "passive-joint and distance equations unchanged")


def design_sentence(design) -> str:
    """The run's leg angles and edge, with the design constant gamma_N where its field needs one."""
    angles = ", ".join(f"{sp.latex(a)}^\\circ" for a in design.leg_angles_deg)
    constant = ("" if design.field.radicals else
                f" Its exact numbers are written with the design constant ${design.field.latex_definition()}$.")
    return (f"This run's design: leg frames at $\\theta_1, \\theta_2, \\theta_3 = {angles}$, platform edge "
            f"$e = {sp.latex(design.edge)}$." + constant)


def long_equation(design, lhs: str, expr, rhs: str = "") -> str:
    """LaTeX of ``lhs expr rhs``, the terms of a long ``expr`` on aligned lines no wider than the text column."""
    gens = sorted(sp.expand(expr).free_symbols - {design.field.generator}, key=str)
    return typeset.break_sum(lhs, expr, rhs, gens=None if design.field.radicals else gens)


def printed_for_delta(equations: str) -> str:
    """The sentence shown instead of a comparison with printed formulas on a design other than the paper's.

    >>> printed_for_delta("Eqs. (1)–(6)")[:36]
    'The printed Eqs. (1)–(6) are written'
    """
    return (f"The printed {equations} are written for the paper's Delta base (legs at $0^\\circ$, $120^\\circ$, "
            "$-120^\\circ$, edge $1$); this run's design is another one, so the derived form shown here takes their place.")


def base_radius_sentence(base_radius, other_radius) -> str:
    """What replacing the base radius left unchanged (said once the check passed)."""
    return (f"With the base radius ${sp.latex(base_radius)}$ replaced by ${sp.latex(other_radius)}$ the six "
            "constraint equations, the three passive-joint expressions and the three distance equations are "
            "unchanged term by term: the $\\mathbf A_i$ only place the drawing's base, and $\\rho_{ix}$ is measured from "
            "the base centre.")


def leg_point_label(n: int) -> str:
    r"""The point of Eq. (n), n = 1..6: ``\mathbf A_n`` for the leg origins, ``\mathbf C_{n-3}`` after."""
    return rf"\mathbf A_{n}" if n <= 3 else rf"\mathbf C_{n - 3}"


def leg_point_reason(n: int) -> str:
    """The reason of the verdict on Eq. (n) of the leg origins and the vertices from the joints."""
    return ("The leg frame applied to the base radius on its $x$ axis gives the printed point." if n <= 3
            else "The leg frame applied to the joint vector gives the printed point.")


def edges_latex(edges) -> str:
    """``|V_1V_2|, |V_1V_3|, |V_2V_3| = ...``."""
    return r"|V_1V_2|,\ |V_1V_3|,\ |V_2V_3| = " + ", ".join(sp.latex(e) for e in edges)


def rotation_sentence(comparison) -> str:
    """How the built rotation matrix compares with the printed Eq. (10)."""
    return ("Compared with the printed Eq. (10), the matrix is "
            + ("the same term by term" if comparison.verdict == "exact" else f"judged *{comparison.verdict}*")
            + (", using the unit norm." if comparison.needs_unit_norm else ", without using the unit norm."))


def non_unit_sentence(q, orthogonality_error: float, determinant: float) -> str:
    """How far R is from a rotation at a quaternion that is not unit."""
    return (f"At the non-unit quaternion $q = ({', '.join(f'{v:g}' for v in q)})$ ($|q|^2 = {sum(v * v for v in q):g}$) "
            f"the largest entry of $|R^TR - I|$ is ${orthogonality_error:.3f}$ and $\\det R = {shown_value(determinant)}$: "
            + ("not a rotation." if orthogonality_error > 0.1 else "still close to a rotation."))


def double_cover_sentence(symbolic: bool, at_half_turn: bool, half_turn) -> str:
    """R(q) = R(-q), symbolically and at a half-turn with q1 = 0."""
    return ("$R(q) - R(-q)$ " + ("expands to zero" if symbolic else "does not expand to zero")
            + f". For $q = ({', '.join(f'{v:g}' for v in half_turn)})$ and $-q$ (both with $q_1 = 0$) the matrices "
            + ("coincide." if at_half_turn else "differ."))


def constraint_note(n: int, c) -> str:
    """The heading of Eq. (n) with its verdict, its constant and whether the unit norm was used."""
    note = c.verdict + (f": printed $= {sp.latex(c.constant)}\\times$ derived" if c.verdict == "up to normalisation" else "")
    return f"**Eq. ({n})** — {note}" + (", using the unit norm" if c.needs_unit_norm else "")


def printed_match_reason(c, derived: str) -> str:
    """The reason of a verdict on a printed vector or matrix, from its comparison ``c`` with the derivation
    (``derived`` names it: "The derived vertex of the equilateral platform").

    Examples
    --------
    >>> from types import SimpleNamespace as C
    >>> printed_match_reason(C(verdict="exact", constant=None), "The derived vertex")
    'The derived vertex equals the printed one, entry by entry.'
    >>> printed_match_reason(C(verdict="differs", constant=None), "The derived vertex")
    'The derived vertex differs from the printed one, and is not a constant multiple of it.'
    """
    if c.verdict == "exact":
        return f"{derived} equals the printed one, entry by entry."
    if c.verdict == "up to normalisation":
        return f"{derived} is ${sp.latex(c.constant)}$ times the printed one."
    return f"{derived} differs from the printed one, and is not a constant multiple of it."


def constraint_reason(c) -> str:
    """The reason of the verdict on a constraint equation compared with its printed form."""
    if c.verdict == "differs":
        return "The printed equation is not a constant multiple of the derived one."
    if c.verdict == "up to normalisation":
        return (f"The printed equation is ${sp.latex(c.constant)}$ times the derived one, which has unit coefficient on "
                "its actuated joint.")
    return "The printed equation minus the derived one expands to zero" + (" modulo the unit norm." if c.needs_unit_norm else ".")


def rigid_sentence(edges, round_trip) -> str:
    """The squared edges minus e^2 modulo the unit norm, and whether the leg-frame round trip vanishes."""
    back = all(all(v == 0 for v in m) for m in round_trip)
    return ("Squared edges minus $e^2$ modulo the unit norm: $" + ", ".join(sp.latex(e) for e in edges)
            + "$; the leg-frame round trip " + ("expands to zero." if back else "does **not** expand to zero."))


def _passive_values(joints) -> list:
    return sorted({sp.latex(joints[f"rho{i}x"]) for i in (1, 2, 3)})


def home_sentence(joints, actuated) -> str:
    """Which actuated joints vanish at the home pose, and the passive joints there.

    ``joints`` are :func:`ppps.kinematics.home_joints`, ``actuated`` the actuated joints' symbols.
    """
    nonzero = [s for s in actuated if joints[str(s)] != 0]
    passive = _passive_values(joints)
    return (("All six actuated joints vanish at the home pose. " if not nonzero else
             f"At the home pose {len(nonzero)} of the six actuated joints are not zero ("
             + ", ".join(f"${sp.latex(s)}$" for s in nonzero) + "): the leg frames' $x$ axes do not all pass through "
             "the platform's vertices. ")
            + ("The three passive joints are equal, $" + passive[0] + "$." if len(passive) == 1 else
               "The passive joints are $" + "$, $".join(sp.latex(joints[f'rho{i}x']) for i in (1, 2, 3)) + "$."))


def home_reason(ok: bool) -> str:
    """The reason of the verdict on the caption's home pose."""
    return ("The inverse kinematics at the caption's pose give all six actuated joints zero exactly." if ok
            else "The caption's pose does not give all actuated joints zero.")


def home_joints_tex(joints: dict) -> str:
    r"""The joints at the home pose as one formula, from their computed values (``{"rho1x": ..., ...}``): the legs
    written once with ``i`` where all three agree.

    Examples
    --------
    >>> import sympy as sp
    >>> home_joints_tex({f"rho{i}{a}": (1 / sp.sqrt(3) if a == "x" else 0) for i in (1, 2, 3) for a in "xyz"})
    '\\rho_{iy} = \\rho_{iz} = 0,\\ \\rho_{ix} = \\frac{\\sqrt{3}}{3}'
    """
    import sympy as sp

    def same(axis):
        values = {sp.simplify(joints[f"rho{i}{axis}"]) for i in (1, 2, 3)}
        return values.pop() if len(values) == 1 else None

    if all(same(a) is not None for a in "xyz") and same("y") == same("z") == 0:
        return rf"\rho_{{iy}} = \rho_{{iz}} = 0,\ \rho_{{ix}} = {sp.latex(same('x'))}"
    return r",\ ".join(rf"\rho_{{{k[3:]}}} = {sp.latex(v)}" for k, v in joints.items())


def check_pose_sentence(check_pose) -> str:
    """``At (x, y, z) = (...) and q = (...) the joints are:``.

    >>> check_pose_sentence([0.2, -0.1, 0.3, 0.8, 0.0, 0.6, 0.0])
    'At $(x, y, z) = (0.2, -0.1, 0.3)$ and $q = (0.8, 0, 0.6, 0)$ the joints are:'
    """
    return ("At $(x, y, z) = (%s)$ and $q = (%s)$ the joints are:"
            % (", ".join(f"{v:g}" for v in check_pose[:3]), ", ".join(f"{v:g}" for v in check_pose[3:])))


def check_pose_joints(joints, leg: int) -> str:
    r"""LaTeX of leg ``leg``'s three joints to four decimals, ``\rho_{1x} = 0.1234,\quad ...``."""
    return r",\quad ".join(rf"\rho_{{{leg}{a}}} = {joints[f'rho{leg}{a}']:.4f}" for a in "xyz")


def summary(print_applies: bool, constraint_rows, design, largest_residual: float, joints, actuated) -> str:
    """The chapter's summary: the comparison with the print (paper's design only), then what holds for every design."""
    if print_applies:
        constants = sorted({f"${sp.latex(c.constant)}$" for _, c in constraint_rows if c.verdict == "up to normalisation"})
        text = ("This run is the paper's design, so the model is compared with the paper's Section 2.1. The leg "
                "origins, leg frames, platform triangle and rotation matrix match the printed ones term by term. "
                f"{number_word(sum(c.verdict == 'exact' for _, c in constraint_rows)).capitalize()} of the six "
                "constraint equations are printed "
                "exactly as derived; " + " and ".join(f"Eq. ({n})" for n, c in constraint_rows if c.verdict != "exact")
                + " are printed multiplied by " + ", ".join(constants) + ", which is the same equation. ")
    else:
        text = ("The model of the paper's Section 2.1 is derived here for a design other than the paper's, so the "
                "printed formulas, which are for the Delta base, are not compared; the derived ones are shown instead. ")
    nonzero = [s for s in actuated if joints[str(s)] != 0]
    passive = _passive_values(joints)
    return text + ("For every design the rotation matrix is a rotation only for unit quaternions, and the sign rule "
                   "$q_1 \\ge 0$ leaves the half-turns ($q_1 = 0$) doubly represented; the placement is rigid (squared "
                   f"edges ${sp.latex(design.edge**2)}$ modulo the unit norm) and the inverse kinematics satisfies the "
                   f"constraint equations to ${typeset.sci(largest_residual)}$. At the home pose "
                   + ("every actuated joint is zero" if not nonzero else f"{len(nonzero)} of the six actuated joints are not zero")
                   + (", and every passive joint equals $" + passive[0] + "$." if len(passive) == 1 else ".")
                   + " The leg origins $\\mathbf A_i$ enter none of the constraint equations (changing the base radius changes "
                   "nothing): $\\rho_{ix}$ is measured from the base centre. The next chapter asks the converse "
                   "question: given the actuated joints, where can the platform be?")
