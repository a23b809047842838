"""The wording of chapter 4, the self-motion orientations: sentences made from its computed results.

Each function takes results computed by :mod:`ppps.orientations`, :mod:`ppps.groebner` and the other
mathematics modules and returns what the page shows (``Markdown``, ``Math`` or a numbered table of
:func:`ppps.book.record.table`), or records a verdict (:func:`ppps.book.record.verdict`).  Nothing
here computes a result: the choices are of words (which case applies to the design, how many).
"""
from __future__ import annotations

import sympy as sp
from IPython.display import Markdown, Math

from .. import record
from ..atlas_records import counted, counted_of, number_word, shown_value
from ...typeset import largest_residual_words, sci

__all__ = [
    "READER_NAMES", "long_latex", "inline_latex", "basis_words", "basis_shown", "pieces_math", "yes",
    "design_line", "components_table", "conditions_shown", "constants_math", "components_sentence",
    "system_sentence", "pose_conditions_math", "expected_pose_ideal", "elimination_shown",
    "membership_sentence", "comparison_intro", "comparison_shown", "printed_basis_shown",
    "subsets_sentence", "printed_set_sentence", "eq23_verdict", "norm_shown", "residual_sentence",
    "pieces_shown", "zero_set_sentence", "ranks_sentence", "determinant_shown", "order_words",
    "singularity_table", "singular_sentence", "tilt_sentence", "square_sentence", "singular_verdict",
    "unit_circle_verdict", "intersection_sentence", "tangency_list", "surface_items",
    "tangential_verdict", "spreads_sentence", "fibre_table", "any_position_verdict", "figure_verdict",
    "point_label", "summary", "glance", "split_budget_sentence", "condition_residual_sentence",
    "engines_sentence", "engines_skipped", "home_fibre_shown", "orientation_name",
    "POSITION_FREE", "NO_NORM_NOT_COMPUTED", "PIECES_INTRO", "INTERSECTION_PIECES", "HOME_ISOLATED"]

#: the names the reader sees for the computation's helper symbols: s is sqrt(3), X and Y the tilt
#: entries R31 and R32 of the rotation (Eq. (1))
READER_NAMES = {sp.Symbol("s"): sp.sqrt(3), sp.Symbol("X"): sp.Symbol("R_{31}"), sp.Symbol("Y"): sp.Symbol("R_{32}")}
#: how each engine certified the members of an elimination basis
_MEMBERSHIP = {"singular": "Singular {cite:p}`singular` normal forms",
               "sympy": "SymPy {cite:p}`meurer2017sympy` division with cofactors, checked by expansion"}


def _aligned(rows) -> Math:
    return Math(r"\begin{aligned}" + r"\\ ".join(rows) + r"\end{aligned}")


def long_latex(e, per_line: int = 4) -> str:
    r"""A polynomial in LaTeX, its terms broken over lines (``\\ &\quad``) so that it fits the column.

    Examples
    --------
    >>> long_latex(sp.Symbol("s") * sp.Symbol("q2"))
    '\\sqrt{3} q_{2}'
    """
    e = sp.expand(sp.sympify(e).xreplace(READER_NAMES))
    terms = sp.Add.make_args(e)
    if len(terms) <= per_line and len(sp.latex(e)) < 90:
        return sp.latex(sp.factor(e)) if len(sp.latex(sp.factor(e))) < 90 else sp.latex(e)
    out = []
    for k in range(0, len(terms), per_line):
        s = sp.latex(sp.Add(*terms[k:k + per_line], evaluate=False))
        out.append(("" if k == 0 or s.startswith("-") else "+ ") + s)
    return r"\\ &\quad ".join(out)


def inline_latex(e, width: int = 80) -> str:
    """A polynomial in LaTeX on one line, or its degree and number of terms when it would not fit.

    Examples
    --------
    >>> q2, q3 = sp.symbols("q2 q3")
    >>> print(inline_latex(q2**2 - q3**2), inline_latex((q2 + q3)**9, width=20), sep="; ")
    q_{2}^{2} - q_{3}^{2}; \\text{(a polynomial of degree 9 with 10 terms)}
    """
    e = sp.expand(sp.sympify(e).xreplace(READER_NAMES))
    text = sp.latex(sp.factor(e)) if len(sp.latex(sp.factor(e))) <= len(sp.latex(e)) else sp.latex(e)
    if len(text) <= width:
        return text
    deg = sp.Poly(e, *sorted(e.free_symbols, key=str)).total_degree()
    return rf"\text{{(a polynomial of degree {deg} with {len(sp.Add.make_args(e))} terms)}}"


def basis_words(tb) -> str:
    """What a Groebner basis (a :class:`ppps.groebner.TimedBasis`) is, in words: its size, order,
    variables and engine."""
    order = " > ".join(sp.latex(g.xreplace(READER_NAMES)) for g in tb.gens if g != sp.Symbol("s"))
    root = ", with $\\sqrt 3$ as a variable" if sp.Symbol("s") in tb.gens else ""
    return (f"{len(tb.exprs)} polynomials, {'lexicographic' if tb.order == 'lex' else tb.order} order "
            f"${order}${root}, computed by {tb.engine}.")


def basis_shown(tb, name: str, letter: str = "g") -> list:
    """A basis for the page: its name and :func:`basis_words`, then its polynomials ``g_1, g_2, ...``
    (``letter`` names them: the page keeps ``g`` for the elimination basis, ``g'`` for the one without
    the unit norm and a barred g for the intersection with the singularity)."""
    return [Markdown(f"**{name}**: " + basis_words(tb)),
            _aligned(f"{letter}_{{{i}}} &= {long_latex(e)}" for i, e in enumerate(tb.exprs, start=1))]


def pieces_math(pieces) -> Math:
    """Each piece of a zero set on its own lines: its kind, then its equations (no ``0 = 0``).

    An entry may also be a pair ``(piece, mate)`` of :func:`ppps.groebner.opposite_quaternion_pairs`: a piece
    whose mate (its image under ``q -> -q``, the same poses) is said in its label, not shown again."""
    rows = []
    for entry in pieces:
        p, mate = entry if isinstance(entry, tuple) else (entry, None)
        factored = (sp.factor(sp.sympify(e).xreplace(READER_NAMES)) for e in p.exprs)
        eqs = [f"{sp.latex(f)} = 0" for f in factored if f != 0]
        chunks = [r",\ ".join(eqs[k:k + 3]) for k in range(0, len(eqs), 3)]
        label = rf"\text{{{p.kind}:}}" if mate is None else rf"\text{{{p.kind} (also }} -q\text{{):}}"
        rows.append(rf"{label}\ & " + r"\\ & ".join(chunks))
    return Math(r"\begin{aligned}" + r"\\[4pt] ".join(rows) + r"\end{aligned}")


def yes(flag) -> str:
    """``"yes"`` or ``"no"`` for a table cell."""
    return "yes" if flag else "no"


def design_line(design) -> Markdown:
    """The design of the page in one sentence: name, leg frames, edge and number field."""
    K = design.field
    return Markdown(f"Design: **{design.name}**, leg frames at "
                    f"${', '.join(sp.latex(a) for a in design.leg_angles_deg)}$ degrees, platform edge "
                    f"${sp.latex(design.edge)}$. Number field of degree {K.degree}"
                    + ("" if K.radicals else f", with ${K.latex_definition()}$") + ".")


def components_table(design, components):
    """Table of the self-motion components: tilt branch, real points, tilt (R31, R32, R33), conditions."""
    from ...orientations import constant_value

    rows = []
    for c in components:
        tilt = ", ".join(shown_value(constant_value(design, v, c.constants)) if v is not None else "any"
                         for v in c.tilt) if c.real else "not real"
        rows.append(f"| {len(rows) + 1} | {c.branch} | {yes(c.real)} | $({tilt})$ | {len(c.generators)} |")
    return record.table("The self-motion components of this run: tilt branch, real points, tilt and number of "
                        "conditions.", "| component | branch | real points | tilt $(R_{31}, R_{32}, R_{33})$ | "
                        "conditions |\n|---|---|---|---|---|\n" + "\n".join(rows))


def conditions_shown(components) -> list:
    """The components' conditions on the actuated joints, one line per component."""
    return [Markdown("Their conditions on the actuated joints $\\rho_{iy}, \\rho_{iz}$ of the legs $i = 1, 2, 3$:"), _aligned(
        rf"&\text{{component {j + 1}:}}\quad " + r",\ ".join(f"{inline_latex(g, 60)} = 0" for g in c.generators)
        for j, c in enumerate(components))]


def constants_math(real) -> list:
    """The named square roots (δ, ξ₊, ξ₋) of each real component that has them, as equations."""
    return [Math(rf"\text{{component {k + 1}: }}" + r",\quad ".join(f"{sp.latex(n)} = {sp.latex(v)}"
                                                                   for n, v in c.constants))
            for k, c in enumerate(real) if c.constants]


def components_sentence(components, real, named: bool) -> Markdown:
    """How many components have real points and, when their generators hold named roots, how the
    elimination treats the conjugate components together."""
    text = (counted_of(len(components), len(real), "component", "with real points").capitalize()
            + (" (those without, left aside)" if 0 < len(real) < len(components) else "") + ".")
    if named:
        text += (" Their generators hold named square roots outside the design's field; the elimination below "
                 "keeps the tilt $(R_{31}, R_{32})$ as extra variables with its defining polynomials, so **one "
                 "basis describes all the conjugate components together** (the real ones and those without "
                 "real points).")
    return Markdown(text)


def system_sentence(design, system, component) -> Markdown:
    """The size of the self-motion system of component 1 and what it is made of."""
    from ...kinematics import constraint_equations

    return Markdown(f"The system of component 1 has {len(system)} polynomials: "
                    f"{len(constraint_equations(design))} constraint equations, {len(component.generators)} "
                    "conditions and the unit norm. The lexicographic order used for the elimination, greatest first:")


def pose_conditions_math(on_pose: dict) -> list:
    """The conditions written on the pose, one block per component."""
    return [Math(rf"\text{{component {k + 1}: }}\begin{{aligned}}"
                 + r"\\ ".join(f"&{long_latex(e, 6)} = 0" for e in v) + r"\end{aligned}") for k, v in on_pose.items()]


def expected_pose_ideal(same: bool) -> Markdown:
    """Whether the conditions on the pose generate the ideal the paper's section 3 gives."""
    return Markdown("Their ideal " + ("is" if same else "is **not**")
                    + " $\\langle q_1q_4,\\ q_1q_3 - q_2q_4,\\ q_1q_2 + q_3q_4\\rangle$ (same reduced basis).")


def elimination_shown(elim, relations, component: int, named: bool) -> list:
    """An elimination basis with its title and, when it has extra variables, their relations."""
    from ...groebner import KEPT

    title = (f"Component {component + 1}" if not named else "All conjugate components") \
        + " — elimination ideal, with the unit norm"
    shown = basis_shown(elim, title)
    if relations:
        extra = (sp.latex(g.xreplace(READER_NAMES)) for g in elim.gens if g not in KEPT)
        shown += [Markdown("The extra variables " + ", ".join(f"${g}$" for g in extra)
                           + " satisfy relations (their minimal polynomials and the polynomials defining the tilt):"),
                  _aligned(f"&{long_latex(r, 6)} = 0" for r in relations)]
    return shown


def membership_sentence(reduced: bool, member, engine: str) -> Markdown:
    """Whether the basis is reduced and its elements lie in the ideal of the system, and how."""
    return Markdown(("The basis is a reduced lex basis" if reduced else "The basis is **not** reduced")
                    + (", and every element lies in the ideal of the system" if all(member) else
                       ", but not every element lies in the ideal of the system") + f" ({_MEMBERSHIP[engine]}).")


def comparison_intro(print_applies: bool) -> Markdown:
    """What the comparison with the printed Eq. (23) decides, or why it is not made for this design."""
    if print_applies:
        return Markdown("The paper prints six polynomials. We decide three things: whether they generate the same "
                        "ideal as the computed basis (both reduced bases computed in the same order, and each "
                        "generator of one set divided by the reduced basis of the other), whether the printed set is "
                        "itself a Groebner basis or a reduced one, and whether any printed polynomial is redundant, "
                        "with the combination of the others that produces it.")
    return Markdown("The paper's Eq. (23) is printed for its Delta base (leg frames at 0, 120 and −120 degrees, "
                    "edge 1); it does not apply to this design, whose derived basis is the one shown above. "
                    "The comparisons of this section are made on the paper's page only.")


def _names(letter: str, n: int) -> list:
    return [f"{letter}_{i}" for i in range(1, n + 1)]


def comparison_shown(printed, elim, cmp, computed_in_printed) -> list:
    """The printed and computed sets side by side, and the membership certificates both ways
    (``p_i = Σ_j Ω_ij g_j``, then each ``g_j`` in terms of the printed ones)."""
    first = ("The printed and the computed sets have the same reduced basis" if cmp.same_reduced_basis
             else "The printed and the computed sets have **different** reduced bases")
    first += "; every printed polynomial lies in the computed ideal" * all(c.holds for c in cmp.first_in_second)
    first += "; every computed polynomial lies in the printed ideal" * all(c.holds for c in cmp.second_in_first)
    sets = Math(r"\begin{aligned}" + r"\\ ".join(f"&p_{i} = {sp.latex(sp.factor(p))}" for i, p in enumerate(printed, 1))
                + r"\end{aligned}\qquad\begin{aligned}"
                + r"\\ ".join(f"&g_{i} = {sp.latex(sp.factor(g))}" for i, g in enumerate(elim.exprs, 1)) + r"\end{aligned}")
    how = Markdown("Membership certificates, checked by expansion: each printed polynomial in terms of the computed "
                   "ones ($p_i = \\sum_j \\Omega_{ij} g_j$, with polynomial coefficients $\\Omega_{ij}$), then each "
                   "computed one in terms of the printed ones (division by the printed set, which is a Groebner "
                   "basis, see below):")
    names_g, names_p = _names("g", len(elim.exprs)), _names("p", len(printed))
    return ([Markdown(first + "."), sets, how]
            + [Math(f"p_{i}: " + c.latex(names_g)) for i, c in enumerate(cmp.first_in_second, 1)]
            + [Math(f"g_{i} = " + c.latex(names_p).split(" = ", 1)[1]) for i, c in enumerate(computed_in_printed, 1)])


def printed_basis_shown(props) -> list:
    """The leading monomials of the printed set, whether it is a Groebner, minimal, reduced basis, and
    the certificates of its redundant polynomials."""
    names = _names("p", 6)
    head = Markdown(f"Leading monomials of $p_1, \\dots, p_6$ (lex, $q_2 > q_3 > q_4$): "
                    f"${', '.join(sp.latex(m) for m in props['leading_monomials'])}$. "
                    + "The printed set " + ("is" if props["is_groebner"] else "is not") + " a Groebner basis, "
                    + ("minimal" if props["is_minimal"] else "not minimal") + " and "
                    + ("reduced." if props["is_reduced"] else "not reduced."))
    return [head, Markdown("Printed polynomials that lie in the ideal of the other five, with the certificate "
                           "(a combination of the other printed polynomials, checked by expansion):")] + [
        Math(f"p_{i + 1} = " + c.latex([n for j, n in enumerate(names) if j != i]).split(" = ", 1)[1])
        for i, c in props["redundant"].items()]


def _subset(s) -> str:
    return "\\{" + ", ".join(f"p_{j + 1}" for j in s) + "\\}"


def subsets_sentence(generating, minimal, reduced) -> Markdown:
    """How many subsets of the printed set generate the ideal, the smallest ones, the reduced ones."""
    return Markdown(f"{len(generating)} subsets of the printed set generate the ideal. The smallest ones: "
                    + ", ".join(f"${_subset(s)}$" for s in minimal) + ". Those that are reduced bases: "
                    + ", ".join(f"${_subset(s)}$" for s in reduced) + ".")


def printed_set_sentence(props, minimal, reduced) -> Markdown:
    """What the printed set is, in one sentence (after the verdict on Eq. (23))."""
    redundant = ", ".join(f"$p_{i + 1}$" for i in props["redundant"])
    return Markdown("So the printed set " + ("is" if props["is_groebner"] else "is not") + " a Groebner basis of the "
                    "right ideal, " + ("reduced" if props["is_reduced"] else "not reduced")
                    + f". Redundant printed polynomials: {redundant}; the smallest generating subsets: "
                    f"{', '.join(f'${_subset(s)}$' for s in minimal)}; the only subsets that are reduced bases: "
                    f"{', '.join(f'${_subset(s)}$' for s in reduced)}.")


def eq23_verdict(elim, cmp, props, minimal):
    """Record and show the verdict on Eq. (23) (the six printed polynomials)."""
    names = _names("p", 6)
    sixth = props["redundant"][5].latex(names[:5]).split(" = ", 1)[1]
    return record.verdict(
        "eq-23", "exact", anchor="som-compare",
        reason="The six printed polynomials generate exactly the computed elimination ideal (membership "
               "certificates both ways, same reduced basis); the printed set is a Groebner basis, and the paper "
               "does not claim it is a reduced one (its sixth polynomial and $p_1$, $p_2$ are redundant).",
        derived=r",\ ".join(sp.latex(sp.factor(g)) for g in elim.exprs),
        remark="A precision, not a slip: the printed set is a Groebner basis, not a reduced one; the sixth polynomial, "
               f"$q_2^4 + (q_3^2 + q_4^2 - 1) q_2^2 + q_3^2 q_4^2$, is ${sixth}$ and redundant; the other "
               "five are the reduced basis. $p_1 = q_2 q_4$ and $p_2 = q_3 q_4$ are redundant as well: "
               "$p_3, \\dots, p_6$ alone generate the same ideal.",
        evidence={"same reduced basis": cmp.same_reduced_basis, "same ideal": cmp.same_ideal,
                  "printed is Groebner basis": props["is_groebner"], "printed is reduced": props["is_reduced"],
                  "redundant printed polynomials": [names[i] for i in props["redundant"]],
                  "smallest generating subsets": [[names[j] for j in m] for m in minimal],
                  "certificate p6": props["redundant"][5].latex(names[:5])})


def norm_shown(no_norm, missing, dimension) -> list:
    """What the unit norm adds: the computed polynomials missing without it, and the cone left (nothing
    when the elimination without the norm ``no_norm`` was not computed)."""
    if no_norm is None:
        return []
    if missing is not None:
        text = ("Computed polynomials $g_i$ (the basis with the unit norm, above) that are *not* in the ideal "
                "without the unit norm: "
                + (", ".join(f"$g_{{{i}}}$" for i in missing) if missing else "none") + ". ")
    else:
        text = ("Deciding which computed polynomials lie in this ideal exceeds the time budget for this design "
                "(Singular's normal forms over a field of degree six did not finish within two minutes). ")
    if dimension:
        text += (f"Without the relation the conditions are homogeneous in the quaternion, so the zero set is a cone; "
                 f"its shadow in $(q_2, q_3, q_4)$ has dimension {dimension}, unbounded. ")
    if missing:
        text += "The unit norm is what cuts it down to the bounded set below: it is needed."
    elif missing is not None:
        text += "Here the unit norm adds nothing to the elimination ideal."
    return [Markdown(text)]


def residual_sentence(along: dict, generic: dict, n: int) -> Markdown:
    """The basis residuals along each family and at random orientations (or why there are none)."""
    return Markdown(" ".join(
        f"Component {k + 1}: largest basis residual along its self-motion family ${sci(along[k])}$; smallest largest "
        f"residual at {n} random orientations {generic[k]:.2f}." for k in along)
        or "Without an elimination basis, the orientations of the self-motion are those of the families of the direct "
           "kinematics drawn above, computed from the closed form of the components.")


def split_budget_sentence(degree: int) -> Markdown:
    """Why a basis that keeps the tilt is not split into pieces (the time budget of a symbolic step)."""
    return Markdown("The split into pieces of this basis (five variables $q_2, q_3, q_4, R_{31}, R_{32}$ over a field "
                    f"of degree {degree}) exceeds the time budget of a symbolic step; the zero set is described "
                    "numerically instead: the self-motion curves below, sampled from the direct kinematics, lie on it.")


def pieces_shown(infos, elim=None, degree: int = 0, unfinished=None) -> list:
    """The pieces of one zero set: a numbered table (kind, real points, the self-motion each carries),
    then their equations.  ``infos`` is :func:`ppps.orientations.piece_information`; when it is None,
    nothing for a missing elimination ``elim``, else why the basis was not split (:func:`split_budget_sentence`).
    ``unfinished`` (the sentence of :func:`ppps.book.record.within_budget`) is shown alone: the split
    used up its budget."""
    if unfinished is not None:
        return [unfinished]
    if infos is None:
        return [] if elim is None else [split_budget_sentence(degree)]
    rows = []
    for j, v in enumerate(infos):
        p, pts = v["piece"], v["points"]
        if p.dimension == 0:
            what = (", ".join("$(" + ", ".join(shown_value(c) for c in pt) + ")$" for pt in pts)
                    + f" ({v['count'] - len(pts)} complex)" * (v["count"] > len(pts))) if v["count"] else "none"
        else:
            what = "a curve"
        who = ", ".join(f"component {kk + 1}" for kk in v["carries"]) or "none"
        rows.append(f"| {j + 1} | {p.kind} | {what} | {who} |")
    table = record.table("The pieces of the zero set of the elimination and the self-motions they belong to.",
                         "| piece | kind | real points $(q_2, q_3, q_4)$ | self-motion of |\n|---|---|---|---|\n"
                         + "\n".join(rows))
    return [table, Markdown("The pieces' equations in $(q_2, q_3, q_4)$, numbered as in the table:"), _aligned(
        rf"&\text{{piece {j + 1}:}}\quad " + r",\ ".join(f"{inline_latex(e, 50)} = 0" for e in v["piece"].exprs)
        for j, v in enumerate(infos))]


def zero_set_sentence(n_curves: int, n_points: int, n_orientations: int) -> Markdown:
    """The zero set in words: its curves (the self-motions) and isolated points (other assembly modes)."""
    return Markdown(
        f"The zero set consists of {counted(n_curves, 'curve')} and {counted(n_points, 'real isolated point')}"
        + (f", which are {counted(n_orientations, 'orientation')}" if n_points else "")
        + (" (a point on the unit sphere and its opposite are $q$ and $-q$, one rotation)" if n_orientations < n_points else "")
        + ". Each curve is the set of orientations of a self-motion family (it carries the sampled family)"
        + ("; the isolated points are orientations of other assembly modes with the same actuated values, isolated in "
           "their fibre: they satisfy the self-motion conditions without moving." if n_points else "."))


def ranks_sentence(ranks: dict) -> Markdown:
    """The Jacobian ranks of the fibre at poses of each family, and the fibre's dimension there."""
    return Markdown(" ".join(f"Component {k + 1}: ranks {', '.join(map(str, r))} at five poses of the family, "
                             f"so the fibre there has dimension {7 - max(r)}." for k, r in ranks.items()))


def determinant_shown(constant, factors, surfaces) -> list:
    """det A (constant times factors, modulo the unit norm) and the singularity surfaces."""
    from .singularities import surface_names

    rows = [f"\\left({long_latex(f, 5)}\\right)" + (f"^{m}" if m > 1 else "") for f, m in factors] or [""]
    rows = [rf"\det\mathbf{{A}} &\equiv {sp.latex(constant)}\," + rows[0]] + [r"&\quad\times" + r for r in rows[1:]]
    rows[-1] += r" \pmod{|q|^2 - 1}"
    return [_aligned(rows), Markdown("The surfaces of the parallel singularity, $q_1$ eliminated as in chapter 3:"),
            _aligned(f"{n}:\\ &{long_latex(f, 5)} = 0" for n, f in zip(surface_names(len(surfaces)), surfaces))]


def order_words(o: int) -> str:
    """An order of vanishing for the page (3 stands for "3 or more")."""
    return "3 or more" if o == 3 else str(o)


def singularity_table(against: dict, n_factors: int, n_surfaces: int):
    """Table: each real component against the factors of det A and the singularity surfaces
    (``against`` maps a component to :func:`ppps.orientations.against_singularity`)."""
    rows = [f"| {k + 1} | " + " | ".join(yes(z) for z in a["factor_zero"]) + " | "
            + ", ".join(order_words(o) for o in a["orders"]) + " | " + " | ".join(a["relations"]) + " |"
            for k, a in against.items()]
    head = ("| component | " + " | ".join(f"factor {i + 1} zero" for i in range(n_factors))
            + r" | order of $\det\mathbf{A}$ | " + " | ".join(f"$\\Sigma_{{{i + 1}}}$" for i in range(n_surfaces))
            + " |\n|---|" + "---|" * (n_factors + 1 + n_surfaces))
    return record.table("Each real self-motion component against the singularities: which factors of the determinant "
                        "vanish on it, to which order, and how it meets each singularity surface.",
                        head + "\n" + "\n".join(rows))


def singular_sentence(orders: dict, iso_det: list) -> Markdown:
    """det A along the families (its orders) and its values at the isolated orientations (one per
    orientation, ``iso_det``)."""
    least = min(min(v) for v in orders.values())
    text = (f"Along every self-motion family $\\det\\mathbf{{A}}$ vanishes, to order "
            f"{', '.join(order_words(o) for o in sorted({o for v in orders.values() for o in v}))} across the family"
            + (" (a double singularity: two factors vanish there, or one to second order)" if least >= 2 else "") + ". ")
    if iso_det:
        text += (f"At the {counted(len(iso_det), 'isolated orientation')} of the zero set $\\det\\mathbf{{A}}$ is "
                 + ", ".join(f"${v:.3f}$" for v in iso_det) + ": not singular, consistent with their being isolated "
                 "in their fibre.")
    return Markdown(text)


def tilt_sentence(det_tt, tilts: dict) -> Markdown:
    """det A in the tilt β and torsion τ of chapter 3, and the tilt met along each family."""
    half_turns = all(t == [180.0] for t in tilts.values())
    return Markdown(
        "In the tilt-and-torsion angles of the chapter on the parallel singularities (the tilt $\\beta$ and the "
        f"torsion $\\tau$), $\\det\\mathbf A = {sp.latex(det_tt)}$. "
        + " ".join(f"Along the family of component {k + 1} the tilt is "
                   + (f"${t[0]:.0f}^\\circ$ throughout" if len(t) == 1 else f"between ${t[0]:.1f}^\\circ$ and ${t[-1]:.1f}^\\circ$")
                   + "." for k, t in tilts.items())
        + (" At $\\beta = 180^\\circ$ the factor $1 + \\cos\\beta$ has a double zero: that is why the self-motion "
           "is a double singularity." if half_turns else ""))


def square_sentence(circle_q, det_in_square: bool, square) -> Markdown:
    """Whether det A lies in the square of the ideal of the circle (second-order vanishing)."""
    return Markdown(f"Circle in quaternion space: ${circle_q.latex()}$. $\\det\\mathbf{{A}}$ "
                    + ("lies" if det_in_square else "does **not** lie") + " in the square of its ideal (reduced by a "
                    "basis of " + basis_words(square).rstrip(".") + "): it vanishes to second order on the circle.")


def orientation_name(q) -> str:
    """A rotation named from its unit quaternion ``(q1, q2, q3, q4)``, from :func:`ppps.geometry.axis_angle`: the
    identity, a half-turn about its axis, or a turn by its angle about its axis.

    Examples
    --------
    >>> orientation_name((1, 0, 0, 0)), orientation_name((0, 0, 0, -1)), orientation_name((0, 1, 0, 0))
    ('the identity', 'the half-turn about $z$', 'the half-turn about $x$')
    """
    from ...geometry import axis_angle

    angle, axis = axis_angle(q)
    if axis is None:
        return "the identity"
    where = {(1, 0, 0): "$x$", (0, 1, 0): "$y$", (0, 0, 1): "$z$"}.get(axis, "$(" + ", ".join(map(sp.latex, axis)) + ")$")
    return f"the half-turn about {where}" if angle == 180 else f"the turn by ${sp.latex(angle)}^\\circ$ about {where}"


def singular_verdict(det_A, circle_q, isolated, n_points: int, n_orientations: int, ellipsoid, cylinder):
    """Record and show the verdict on the claim that the self-motion happens at singular configurations
    (section 2.2); ``circle_q`` is the self-motion circle lifted to the quaternion, ``isolated`` the lifted isolated
    pieces (with their points).  Every formula of it is computed: the circle's ideal, the factors of det A that
    vanish on it, the platform's tilt there, the names of the isolated orientations."""
    from ... import groebner as gb, symbols as S

    ideal = ", ".join(sp.latex(e) for e in circle_q.exprs)
    vanishing = [f for f, _ in sp.factor_list(det_A, *S.quaternion)[1] if gb.vanishes_on(f, circle_q.exprs, S.quaternion)]
    from ...geometry import rotation_matrix

    _, r33_on = sp.reduced(sp.expand(rotation_matrix(S.quaternion)[2, 2]), list(circle_q.exprs), *S.quaternion,
                           order="lex")
    tilt = (f"tilt ${sp.latex(sp.deg(sp.acos(r33_on)))}^\\circ$" if r33_on.is_number else "")
    factors = (f"both factors ${sp.latex(vanishing[0])}$ and ${sp.latex(vanishing[1])}$ of $\\det\\mathbf A$ vanish there"
               if len(vanishing) == 2 else
               "the factor" + ("s " if len(vanishing) > 1 else " ") + ", ".join(f"${sp.latex(f)}$" for f in vanishing)
               + " of $\\det\\mathbf A$ vanish" + ("" if len(vanishing) > 1 else "es") + " there")
    names = list(dict.fromkeys(orientation_name(pt[:4]) for piece in isolated for pt in piece.points))
    return record.verdict(
        "claim-self-motion-singular", "exact", anchor="som-singularity",
        reason="$\\det\\mathbf A$ lies in the square of the ideal of the self-motion circle: every posture of the "
               "self-motion is a parallel singularity, to second order.",
        derived=rf"\det\mathbf{{A}} \in \langle {ideal}\rangle^2",
        remark="A precision, not a slip: every posture of the self-motion (orientation on the circle) is a parallel "
               f"singularity, and a double one: {factors}" + (f" ({tilt})" if tilt else "") + ". The elimination also "
               f"leaves {number_word(n_points)} isolated points of $(q_2, q_3, q_4)$, which are "
               f"{number_word(n_orientations)} orientations (" + " and ".join(names) + "), with actuated values "
               "satisfying the self-motion conditions; $\\det\\mathbf A$ does not vanish there, so those postures are "
               "isolated in their fibre.",
        evidence={"det A on the lifted circle": "0 (in the square of its ideal)",
                  "det A at the isolated orientations": [sp.latex(det_A.subs(dict(zip(S.quaternion, pt))))
                                                         for piece in isolated for pt in piece.points],
                  "surface containing the circle": sp.latex(sp.factor(ellipsoid)),
                  "surface disjoint from the circle": sp.latex(sp.factor(cylinder))})


def unit_circle_verdict(inter_printed, inter_computed, pieces):
    """Record and show the verdict on the claim that Eqs. (22) and (23) leave the unit circle (the one piece of
    ``pieces``, its equations as computed)."""
    piece = r",\ ".join(f"{sp.latex(sp.factor(e))} = 0" for e in pieces[0].exprs)
    return record.verdict(
        "claim-unit-circle", "exact", anchor="som-circle",
        reason="The printed and the computed systems give the same basis, whose zero set is one piece: "
               f"${piece}$.",
        derived=piece,
        evidence={"intersection basis (printed)": r",\ ".join(sp.latex(e) for e in inter_printed.exprs),
                  "intersection basis (computed)": r",\ ".join(sp.latex(e) for e in inter_computed.exprs),
                  "pieces": ", ".join(p.kind for p in pieces)})


def intersection_sentence(relations: dict, n_iso_on: int) -> Markdown:
    """For another design: which self-motion curves and isolated orientations the singularity surfaces
    contain (``relations`` maps a component to its curve's relation to each surface)."""
    kept = [f"the self-motion curve of component {k + 1}" for k, rel in relations.items() if "lies on it" in rel]
    return Markdown(
        "The printed intersection is for the paper's design. Here, the singularity surfaces contain "
        + (", ".join(kept) if kept else "no self-motion curve") + " and "
        + (f"{number_word(n_iso_on)} of the isolated orientations" if n_iso_on else "none of the isolated orientations")
        + "; the intersection with the surfaces is therefore "
        + (("these curves" if len(kept) > 1 else "this curve") if kept else "finitely many points or empty")
        + " (each self-motion curve's relation to each surface is in the table above).")


def tangency_list(relations: dict, on_sphere: dict, touch: dict) -> Markdown:
    """One item per self-motion curve: on the unit sphere or not, and its relation to each surface
    (with, where it lies on a surface and the sphere, whether they touch: ``touch[(k, i)]``)."""
    items = []
    for k, rel in relations.items():
        parts = []
        for i, r in enumerate(rel):
            extra = "" if (k, i) not in touch else (
                ", and along it that surface touches the unit sphere (parallel normals)" if touch[(k, i)]
                else ", where it crosses the unit sphere")
            parts.append(f"surface {i + 1}: {r}{extra}")
        items.append(f"* Self-motion curve of component {k + 1} "
                     + ("(on the unit sphere, $q_1 = 0$: half-turns)" if on_sphere[k] else "(not on the unit sphere)")
                     + " — " + "; ".join(parts) + ".")
    return Markdown("\n".join(items))


def surface_items(surfaces, on, tangent_in, meets, contact, parallel, double) -> list:
    """For the paper's circle: one item per singularity surface (lies on it, meets it or not; the
    surface's contact with the unit sphere)."""
    out = []
    for f, o, tan, m, c, par, dbl in zip(surfaces, on, tangent_in, meets, contact, parallel, double):
        contact_latex = r",\ ".join(sp.latex(e) for e in c.exprs)
        out.append(Markdown(
            f"- ${sp.latex(sp.factor(f))} = 0$: the circle "
            + ("lies on it" + (", its tangent in the surface's tangent planes" if tan else "") if o
               else ("meets it" if not m.is_one else "does not meet it"))
            + f"; the surface meets the unit sphere in ${contact_latex}$"
            + (", a double contact" if dbl else "")
            + ("; along the circle its normals are parallel to the sphere's" if par else "") + "."))
    return out


def tangential_verdict(along: dict, ellipsoid: int, cylinder: int, cylinder_radius):
    """Record and show the verdict on the word "tangential" (the circle and the singularity); ``along``
    is :func:`ppps.groebner.surfaces_along_curve` for the circle, ``ellipsoid`` and ``cylinder`` the
    indices of the two surfaces."""
    on_ellipsoid, meets_cylinder = along["on"][ellipsoid], along["meets"][cylinder]
    parallel, contact = along["parallel"][ellipsoid], along["contact"][ellipsoid]
    return record.verdict(
        "claim-tangential", "holds with a remark", anchor="som-tangency",
        reason="The ellipsoid and the unit sphere $q_1 = 0$ touch along the circle (double contact, parallel normals).",
        derived=r"q_2^2+q_3^2+2q_4^2-1 \in \langle q_4,\ q_2^2+q_3^2-1\rangle,\quad "
                r"\langle q_2^2+q_3^2+2q_4^2-1,\ q_2^2+q_3^2+q_4^2-1\rangle = \langle q_4^2,\ q_2^2+q_3^2-1\rangle",
        remark="Loosely worded: the circle does not merely touch the singularity, it lies on the ellipsoid "
               "$q_2^2 + q_3^2 + 2 q_4^2 = 1$ and misses the cylinder. The tangency is between the ellipsoid and the "
               "unit sphere $q_1 = 0$: they touch (double contact, parallel normals) exactly along the circle. In the "
               "quaternion 3-sphere the circle is the crossing of the two singular sheets $q_1 = q_4$ and $q_1 = -q_4$.",
        evidence={"circle on ellipsoid": on_ellipsoid, "circle meets cylinder": not meets_cylinder.is_one,
                  "normals of ellipsoid and sphere parallel on the circle": parallel,
                  "ellipsoid and sphere basis": r",\ ".join(sp.latex(e) for e in contact.exprs),
                  "distance circle to cylinder (radius)": f"1 - {sp.latex(cylinder_radius[0])}" if cylinder_radius else None})


def spreads_sentence(spreads, n: int, what: str = "each family") -> Markdown:
    """The largest change of an actuated joint along self-motions (``spreads``: a dict by component,
    or a list, one per self-motion)."""
    if isinstance(spreads, dict):
        return Markdown(f"The actuated joints stay put along {what} ({n} random poses each): their largest change is, "
                        + "; ".join(f"on component {k + 1}, {largest_residual_words([v])}" for k, v in spreads.items())
                        + ".")
    return Markdown(f"The actuated joints stay put along the self-motion through each of the first "
                    f"{counted(len(spreads), 'pose')} of the table ({n} random orientations of the circle each): their "
                    f"largest change is {largest_residual_words(spreads)}.")


def fibre_table(poses, dims):
    """Table: poses (position, orientation) and the dimension of the fibre of the DKM through each."""
    rows = [f"| $({', '.join(sp.latex(p[k]) for k in ('x', 'y', 'z'))})$ | "
            f"$({', '.join(sp.latex(p[k]) for k in ('q1', 'q2', 'q3', 'q4'))})$ | {d} |" for p, d in zip(poses, dims)]
    on = len(poses) - 1
    return record.table(f"{counted(on, 'pose').capitalize()} on the self-motion circle at random positions, then a "
                        "generic pose, and the dimension of the fibre of the direct kinematics through each.", "| position $(x, y, z)$ | orientation $(q_1, q_2, q_3, q_4)$ | fibre dimension |\n"
                        "|---|---|---|\n" + "\n".join(rows))


def any_position_verdict(on_pose, dims, spreads):
    """Record and show the verdict on the claim that the self-motion exists for infinitely many positions."""
    return record.verdict(
        "claim-any-position", "holds with a remark", anchor="som-any-position",
        reason="The self-motion conditions written on the pose ($" + r",\ ".join(f"{sp.latex(c)} = 0" for c in on_pose)
               + "$) do not involve $x, y, z$, and the fibre through a pose of the circle is one-dimensional at each "
               f"of the {counted(len(dims) - 1, 'position')} tried.",
        remark="The paper's reason does not suffice by itself: a singularity independent of the position does not make "
               "a self-motion; the position-independence of the self-motion conditions does, and it gives more than "
               "infinitely many positions: a self-motion through every position.",
        evidence={"conditions on the pose": r",\ ".join(sp.latex(c) for c in on_pose),
                  "fibre dimensions (circle poses, generic pose)": ", ".join(str(d) for d in dims),
                  "max joint change along the self-motions": sci(max(spreads))})


#: the paper's labels of its isolated orientations in Figure 4, by the orientation's first point
_PRINTED_POINTS = {(0, 0, 0): "identity $(0, 0, 0)$", (0, 0, 1): "half-turn about $z$: $(0, 0, \\pm 1)$"}


def point_label(group, print_applies: bool) -> str:
    r"""The legend label of an isolated orientation in Figure 4, given its points (one, or ``u`` and ``-u`` on the
    unit sphere, as :func:`ppps.orientations.orientations_modulo_sign` groups them): the paper's names on its page,
    its coordinates otherwise.

    Examples
    --------
    >>> point_label([(0, 0, 1.0), (0, 0, -1.0)], True), point_label([(0.5, 0, 0)], False)
    ('half-turn about $z$: $(0, 0, \\pm 1)$', 'isolated $(0.500, 0.000, 0.000)$')
    >>> point_label([(0.6, 0.8, 0), (-0.6, -0.8, 0)], False)
    'isolated $\\pm(0.600, 0.800, 0.000)$'
    """
    key = tuple(round(float(v), 9) + 0.0 for v in group[0])
    if print_applies and key in _PRINTED_POINTS:
        return _PRINTED_POINTS[key]
    coords = "(" + ", ".join(f"{float(v):.3f}" for v in group[0]) + ")"
    return "isolated $" + ("\\pm" if len(group) > 1 else "") + coords + "$"


def _point_names(points) -> list:
    """The rotations of isolated points ``(q2, q3, q4)`` of the unit ball (``q1 >= 0`` from the unit norm), each named
    once (:func:`orientation_name`; ``u`` and ``-u`` on the sphere are one rotation).

    Examples
    --------
    >>> _point_names([(0, 0, 0), (0, 0, 1), (0, 0, -1)])
    ['the identity', 'the half-turn about $z$']
    """
    return list(dict.fromkeys(
        orientation_name((sp.sqrt(1 - sum(sp.nsimplify(c) ** 2 for c in p)),) + tuple(p)) for p in points))


def figure_verdict(n_points: int, n_orientations: int, n_checked: int, points, surfaces):
    """Record and show the verdict on Figure 4, regenerated from the computed circle and surfaces; its caption
    has a slip (the remark)."""
    return record.verdict(
        "fig-4", "holds with a remark", anchor="som-figure",
        reason="The paper's source holds no image for Figure 4; it is regenerated from the computed circle and "
               "surfaces, which lie where the caption places them.",
        remark="The caption speaks of the 'workspace', but the figure lives in orientation (quaternion) space, and "
               f"the locus also has {number_word(n_points)} isolated points ({number_word(n_orientations)} "
               f"orientations: {' and '.join(_point_names(points))}) that are not self-motions.",
        evidence={"circle samples checked against the basis": n_checked,
                  "isolated points": ", ".join("(" + ", ".join(sp.latex(c) for c in p) + ")" for p in points),
                  "surfaces drawn": ", ".join(sp.latex(f) for f in surfaces)})


def _elimination_line(elim, named: bool, n_groups: int) -> str:
    if elim is None:
        return ("* The Groebner elimination was not computed within its budget of CPU time for this design; the "
                "orientations of the self-motion are read from the closed form of the components (the families of "
                "the direct kinematics).")
    return (f"* Eliminating the joints, the position and $q_1$ gives {len(elim.exprs)} polynomials in $(q_2, q_3, q_4)$"
            + (" (with the tilt $R_{31}, R_{32}$ and the field's generator as extra variables, one basis for all "
               "conjugate components)" if named else "")
            + (" for the elimination; it is a reduced lex basis whose elements are " if n_groups == 1 else
               f" for each of the {number_word(n_groups)} eliminations; each is a reduced lex basis whose elements are ")
            + "certified members of the ideal of the system.")


def _zero_set_line(elim, split: bool, n_curves: int, n_points: int, n_orientations: int) -> str:
    if not split:
        return ("* The zero set's split into pieces exceeds the time budget; the self-motion families are checked to "
                "lie on it." if elim is not None else "* Without the basis, its zero set is not split into pieces.")
    return (f"* The zero set has {counted(n_curves, 'curve')} — the orientations of the self-motion families — and "
            f"{counted(n_points, 'real isolated point')}"
            + (f", which are {counted(n_orientations, 'orientation')}, regular and isolated in their fibre." if n_points else "."))


def summary(elim, named, n_groups, print_applies, split, counts, orders, relations) -> Markdown:
    """The chapter's summary, one item per result; ``counts`` is (curves, isolated points, isolated
    orientations), ``relations`` maps a component to its curve's relation to each surface."""
    lines = [_elimination_line(elim, named, n_groups),
             "* The paper's six printed polynomials generate the same ideal; they form a Groebner basis but not a "
             "reduced one." if print_applies else "* The paper's printed Eq. (23) is for its Delta base"
             + ("; this design's basis is derived above." if elim is not None else "."),
             _zero_set_line(elim, split, *counts),
             "* The fibre at poses of the self-motion is one-dimensional; the self-motion is a parallel singularity, "
             f"$\\det\\mathbf A$ vanishing to order {min(min(v) for v in orders.values())} across it.",
             "* " + " ".join(f"Component {k + 1}: " + "; ".join(f"surface {i + 1} — {r}" for i, r in enumerate(rel))
                             + "." for k, rel in relations.items()),
             "* The conditions do not depend on the position, so there is a self-motion through every position."]
    return Markdown("\n".join(lines))


def _glance_orientations(elim, print_applies: bool) -> str:
    if elim is None:
        return ("- **Orientations**: the Groebner elimination was not computed within its budget; the self-motion "
                "orientations come from the closed form of the components.")
    if print_applies:
        return (f"- **Eq. (23)**: the elimination gives {len(elim.exprs)} polynomials in $(q_2, q_3, q_4)$; the paper's "
                "six generate the same ideal (a Groebner basis, not a reduced one).")
    return (f"- **Orientations**: the elimination gives {len(elim.exprs)} polynomials in $(q_2, q_3, q_4)$ (the printed "
            "Eq. (23) is for the paper's design).")


def _glance_zero_set(elim, split: bool, n_curves: int, n_points: int, n_orientations: int) -> str:
    if not split:
        return ("- **Zero set**: described numerically (the split exceeds the time budget)." if elim is not None
                else "- **Zero set**: not split (no elimination basis within the budget).")
    return (f"- **Zero set**: {counted(n_curves, 'curve')}, the self-motion orientations, and "
            f"{counted(n_points, 'isolated point')}"
            + (f", which are {counted(n_orientations, 'orientation')}, not self-motions." if n_points else "."))


def glance(n_real, elim, print_applies, split, counts, orders, double_half_turns, surfaces, relations) -> Markdown:
    """The findings at a glance (top of the page); ``double_half_turns`` says whether every family is
    made of half-turns where det A, in the tilt β, has the double zero of 1 + cos β."""
    singular = ("- **Singular**: along every self-motion the determinant of the Jacobian $\\mathbf A$ of the "
                f"parallel singularity, $\\det\\mathbf A$, vanishes, to order "
                f"{min(min(v) for v in orders.values())} or more"
                + (" — on the half-turns (tilt $\\beta = 180^\\circ$), where $\\det\\mathbf A \\propto \\cos\\beta\\,"
                   "(1+\\cos\\beta)\\cdots$ has a double zero" if double_half_turns else "") + ".")
    against = "- **Against the singularity surfaces**: " + " ".join(
        f"the self-motion curve of component {k + 1} " + "; ".join(
            f"{r.replace(' it', '')} ${sp.latex(sp.factor(f))} = 0$" for f, r in zip(surfaces, rel)) + "."
        for k, rel in relations.items())
    return Markdown("\n".join([
        f"- **Self-motion components**: {number_word(n_real)} with real points; their conditions, written on the "
        "pose, do not involve the position: **there is a self-motion through every position**.",
        _glance_orientations(elim, print_applies), _glance_zero_set(elim, split, *counts), singular, against]))


def condition_residual_sentence(residuals: dict) -> Markdown:
    """The exact conditions' residuals along each family and at generic orientations
    (``residuals[k]`` is :func:`ppps.orientations.condition_residuals` for component ``k``)."""
    return Markdown(" ".join(f"Component {k + 1}: largest condition residual along the family ${sci(a)}$; at "
                             f"generic orientations the smallest largest residual is {g:.3f}."
                             for k, (a, g) in residuals.items()))


def engines_sentence(with_norm: bool, repeated, first, agree: bool) -> Markdown:
    """The elimination repeated by a second engine, and whether its reduced basis is the same."""
    return Markdown(("With" if with_norm else "Without") + " the unit norm: " + basis_words(repeated)
                    + (" The reduced basis is the same as " if agree else " The reduced basis **differs** from ")
                    + f"{first.engine}'s.")


def engines_skipped(elim, degree: int) -> Markdown:
    """Why the elimination is not repeated by the second engine for this design."""
    if elim is None:
        return Markdown("Not repeated: the elimination did not finish within its budget for this design.")
    return Markdown(f"Not repeated for this design: its basis has coefficients in the field of degree {degree} "
                    "(carried as an extra variable), where the naive Buchberger algorithm is too slow; the "
                    "elimination was made by " + elim.engine + " and its members certified above.")


def home_fibre_shown(fibre, pieces) -> list:
    """For the paper's design: the fibre of the direct kinematics through the home pose, piece by piece
    (``pieces`` as :func:`ppps.groebner.opposite_quaternion_pairs` pairs them: a pose is shown once, not as q
    and as -q)."""
    return [Markdown("For the paper's design the home pose has actuated values on the self-motion component. "
                     "The fibre through the home pose (" + basis_words(fibre).rstrip(".") + "), piece by piece:"),
            pieces_math(pieces)]


#: After the conditions on the pose, once checked free of the position.
POSITION_FREE = Markdown("None of them involves $x, y, z$.")
#: In place of the elimination without the unit norm when the one with it did not finish.
NO_NORM_NOT_COMPUTED = Markdown("Not computed: the elimination with the unit norm did not finish within its budget.")
#: Before the pieces of the zero set without the unit norm.
PIECES_INTRO = Markdown("Its zero set, piece by piece:")
#: Before the pieces of the intersection of the self-motion orientations with the singularity surfaces.
INTERSECTION_PIECES = Markdown("Pieces of the intersection:")
#: The paper's home fibre (its page only), once checked: a curve, with the home posture an isolated point.
HOME_ISOLATED = Markdown("The fibre is one-dimensional, but the home posture itself is an isolated point of it: what "
                         "moves is a *flipped* platform with the same actuated values.")
