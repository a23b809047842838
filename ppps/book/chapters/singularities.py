"""The wording of chapter 3, the parallel singularities: sentences made from its computed results.

Each function takes what :mod:`ppps.singularity` computed for one design and returns Markdown (with
``$...$`` math) or LaTeX for a displayed formula; the notebook glues or displays it.  Nothing here
computes a result: the conditional words (one factor or several, which case of the layout applies,
whether a check held) are read off the values passed in.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ... import symbols as S
from ...typeset import break_sum, largest_residual_words, sci, tex_width
from . import design_legs, printed_elsewhere

__all__ = ["plural", "equation", "design_sentence", "surface_names", "factors_tex", "twist_words", "glance",
           "det_A_display", "det_A_sentence", "printed_factor_lines", "printed_product_sentence", "design_legs",
           "general_display", "common_sentence", "layout_values", "layout_case", "general_checks", "why_factors",
           "variables_sentence", "position_table", "elimination_sentence", "printed_surfaces_sentence",
           "classification_table", "surface_types", "quadric_sentence", "family_lines", "concurrency_lines",
           "rotation_forms_display", "tilt_torsion_display", "tilt_torsion_det", "tilt_torsion_sentence",
           "twist_lines", "aspects_sentence", "sigma_lines", "scan_sentence", "scan_labels", "comparison_table",
           "comparison_sentence", "summary", "verdicts_note", "jacobian_A_markdown", "serial_sentence",
           "printed_elsewhere", "surface_count_sentence"]


def plural(n: int, noun: str, plural_form: str | None = None) -> str:
    """``n`` in digits with its noun in the right number (``plural(1, "factor")`` is ``'1 factor'``).

    Examples
    --------
    >>> plural(1, "surface"), plural(3, "surface")
    ('1 surface', '3 surfaces')
    """
    return f"{n} {noun if n == 1 else (plural_form or noun + 's')}"


def _latex_list(values) -> str:
    return ", ".join(f"${sp.latex(v)}$" for v in values)


def equation(lhs: str, f, rhs: str = "= 0", gens=S.quaternion) -> str:
    """``lhs f rhs`` for a displayed formula, the polynomial ``f`` broken over lines when wide.

    Examples
    --------
    >>> equation(r"\\Sigma_1:\\ ", S.q2**2 + S.q3**2 - 1)
    '\\\\Sigma_1:\\\\  q_{2}^{2} + q_{3}^{2} - 1 = 0'
    """
    return break_sum(lhs, f, rhs, gens=[g for g in gens if g in sp.expand(f).free_symbols] or None)


def design_sentence(design) -> str:
    """The run's design in one sentence: leg angles, edge, and how its exact numbers are written."""
    K = design.field
    if K.radicals:
        field = "Its exact numbers are written with radicals."
    else:
        field = (f"Its exact numbers lie in the number field $\\mathbb Q(\\gamma_{{{K.N}}})$ with "
                 f"${K.latex_definition()}$; they are written as polynomials in $\\gamma_{{{K.N}}}$ below.")
    angles = ", ".join(f"{sp.latex(a)}^\\circ" for a in design.leg_angles_deg)
    return (f"This run's design: leg frames at $\\theta_1, \\theta_2, \\theta_3 = {angles}$, platform edge "
            f"$e = {sp.latex(design.edge)}$. " + field)


def surface_names(n: int) -> list:
    r"""The names ``\Sigma_1, ..., \Sigma_n`` of the singularity surfaces (LaTeX)."""
    return [rf"\Sigma_{{{k}}}" for k in range(1, n + 1)]


def factors_tex(factors, sep: str = r"\,") -> str:
    r"""``\left(f_1\right)\,\left(f_2\right)^2 ...`` for ``(factor, multiplicity)`` pairs."""
    return sep.join(rf"\left({sp.latex(f)}\right)" + (f"^{m}" if m > 1 else "") for f, m in factors)


def twist_words(g: dict) -> str:
    """A sentence part naming an uncontrolled twist, from :func:`ppps.singularity.twist_geometry`.

    Examples
    --------
    >>> twist_words({"kind": "rotation", "vertical": True, "horizontal": False, "through_centroid": True,
    ...              "normal_to_platform": True, "in_platform_plane": False})
    "a rotation about the vertical through the platform's centroid"
    """
    if g["kind"] == "translation":
        return "a translation" + (" in the platform's plane" if g["in_platform_plane"] else "")
    where = "the vertical" if g["vertical"] else "a horizontal line" if g["horizontal"] else "a line"
    where += " through the platform's centroid" if g["through_centroid"] else ""
    where += " (normal to the platform)" if g["normal_to_platform"] and not g["vertical"] else ""
    where += ", lying in the platform's plane" if g["in_platform_plane"] else ""
    if g["kind"] == "rotation":
        return f"a rotation about {where}"
    return f"a screw motion about {where}, of pitch ${sci(g['pitch'], 3)}$ (length per radian)"


def _torsion_zeros(kappa) -> str:
    return (r"$\tau = \pm 90^\circ$" if kappa["Y_1"] == 0 else
            r"$\tau = \arg\kappa_1 \pm 90^\circ$ (the angle of the complex coefficient "
            r"$\kappa_1 = X_1 + \mathrm{i}Y_1$ of the layout factor's upright block, defined below)")


def _tilt_torsion_bullet(kappa, det_tt, print_applies) -> str:
    flipped_free = kappa["X_2"] == 0 and kappa["Y_2"] == 0
    text = r"- **In tilt-and-torsion angles** (azimuth $\psi$, tilt $\beta$, torsion $\tau$): "
    if not flipped_free:
        return text + (r"$\det\mathbf A$ is a constant times $\cos\beta$ times the layout factor "
                       r"$L(\psi, \beta, \tau)$ given below.")
    return (text + f"$\\det\\mathbf A = {sp.latex(det_tt)}$: singular when the platform is vertical "
            r"($\beta = 90^\circ$), at torsion " + _torsion_zeros(kappa)
            + r", and doubly at the half-turns $\beta = 180^\circ$, where $1+\cos\beta$ has a double zero"
            + (" — the circle that carries the paper's self-motion (next chapter)." if print_applies else
               "; the next chapter locates this design's self-motions."))


def glance(det_B, c_A, factors, kappa, det_tt, names, types, geometries, print_applies) -> str:
    """The bullets of "Results at a glance": every one read off the computed results.

    ``geometries`` holds, per surface, the :func:`ppps.singularity.twist_geometry` of its uncontrolled twists.
    """
    flipped_free = kappa["X_2"] == 0 and kappa["Y_2"] == 0
    twists = "; ".join(f"on ${n}$, " + (" and ".join(twist_words(g) for g in gs) if gs else
                                        "none found at the sample orientation") for n, gs in zip(names, geometries))
    return "\n".join([
        f"- **No serial singularity**: $\\mathbf B$ is constant, $\\det\\mathbf B = {sp.latex(det_B)}$.",
        f"- **Parallel singularity**: on unit quaternions $\\det\\mathbf A$ is ${sp.latex(c_A)}$ times "
        f"${factors_tex(factors)}$; it depends on the orientation only.",
        "- **What it means**: the factor $q_1^2-q_2^2-q_3^2+q_4^2$, common to every layout, is $R_{33}$: "
        "the platform's plane is vertical. The rest, $L$, depends on the upper-left $2\\times 2$ block of "
        "$\\mathbf R$ only" + ("; for this design it is a multiple of $q_1^2-q_4^2 = (R_{11}+R_{22})/2$."
                               if flipped_free and kappa["Y_1"] == 0 else "."),
        _tilt_torsion_bullet(kappa, det_tt, print_applies),
        "- **Singular surfaces** in $(q_2, q_3, q_4)$: " + "; ".join(f"${n}$ is a {t}" for n, t in zip(names, types)) + ".",
        "- **Uncontrolled motion** with the actuators locked: " + twists + ".",
    ])


def det_A_display(F, width: float = 58) -> str:
    r"""``\det\mathbf A = c\,|q|^{2p}\,f_1 \cdots``, exact, for a :class:`ppps.singularity.DetAFactorization`."""
    c = rf"\left({sp.latex(F.constant)}\right)" if F.constant.is_Add else sp.latex(F.constant)
    if F.dropped_power:
        c += r"\left(q_1^2+q_2^2+q_3^2+q_4^2\right)" + (f"^{F.dropped_power}" if F.dropped_power > 1 else "")
    lines = [c]
    for f, m in F.factors:
        t = factors_tex([(f, m)])
        if tex_width(lines[-1] + t) > width:
            lines.append(t)
        else:
            lines[-1] += r"\," + t
    return r"\begin{aligned}\det\mathbf A &= " + r" \\ &\quad \cdot ".join(lines) + r"\end{aligned}"


def det_A_sentence(F) -> str:
    """What the exact factorization is: the constant, the dropped power of ``|q|^2``, the factors' degrees."""
    n = len(F.factors)
    return (f"the constant ${sp.latex(F.constant)}$ times "
            + (f"$|q|^{{{2 * F.dropped_power}}}$ times " if F.dropped_power else "")
            + f"{n} irreducible factor{'s' if n != 1 else ''} of degree{'s' if n != 1 else ''} "
            + ", ".join(map(str, F.degrees)))


def printed_factor_lines(printed, matches) -> str:
    """One bullet per printed factor of Eq. (21): derived up to which constant, or not derived.

    ``matches`` maps each printed factor to the constant of :func:`ppps.algebra.proportionality` (``None``
    when it is among no derived factor).
    """
    return "\n".join(f"- printed factor ${sp.latex(p)}$: " + (("derived exactly" if k == 1 else f"derived, up to the constant ${sp.latex(k)}$")
                                                             if k is not None else "**not among the derived factors**")
                     for p, k in zip(printed, matches))


def printed_product_sentence(cmp) -> str:
    """The printed product of Eq. (21) against det A, from ``ppps.algebra.compare_printed``."""
    return (f"Printed product against $\\det\\mathbf A$: **{cmp.verdict}**"
            + (f", printed $=$ ${sp.latex(cmp.constant)}\\,\\det\\mathbf A$" if cmp.constant not in (None, 1) else "")
            + (" on unit quaternions." if cmp.needs_unit_norm else "."))


def general_display(G) -> str:
    """The general factorization of det A, the form of L and its trigonometric coefficients (LaTeX)."""
    (X1, Y1), (X2, Y2) = G.coefficients["upright"], G.coefficients["flipped"]
    return (r"\begin{aligned}\det\mathbf A &= " + sp.latex(G.constant) + r"\,\left(q_1^2+q_2^2+q_3^2+q_4^2\right)\,"
            + factors_tex([(f, 1) for f in G.common]) + r"\, L(q),\\ L(q) &= \sqrt{3}\left(X_1\,(q_1^2 - q_4^2) "
            r"+ 2 Y_1\, q_1 q_4 - X_2\,(q_2^2 - q_3^2) - 2 Y_2\, q_2 q_3\right),\\ X_1 &= " + sp.latex(X1)
            + r",\\ Y_1 &= " + sp.latex(Y1) + r",\\ X_2 &= " + sp.latex(X2) + r",\\ Y_2 &= " + sp.latex(Y2)
            + r".\end{aligned}")


def common_sentence(G, common_free: bool) -> str:
    """What every layout shares: the constant, ``|q|^2`` and the common factors."""
    return (f"the constant ${sp.latex(G.constant)}$, the factor $|q|^2$ and " + " and ".join(f"${sp.latex(f)}$" for f in G.common)
            + (", which involve no leg angle" if common_free else ""))


def layout_values(kappa) -> str:
    """``X_1 = 3,\\quad Y_1 = 0, ...``: the design's layout coefficients (LaTeX)."""
    return r",\quad ".join(f"{k} = {sp.latex(v)}" for k, v in kappa.items())


def layout_case(kappa, n_factors: int, n_common: int) -> str:
    """Which block of L vanishes for this design, and how many factors L gives."""
    extra = n_factors - n_common
    if kappa["X_2"] == 0 and kappa["Y_2"] == 0:
        case = "Here the block in $(q_2, q_3)$ vanishes, so $L$ is a binary form in $(q_1, q_4)$ alone"
    elif kappa["X_1"] == 0 and kappa["Y_1"] == 0:
        case = "Here the block in $(q_1, q_4)$ vanishes, so $L$ is a binary form in $(q_2, q_3)$ alone"
    else:
        case = "Here both blocks are non-zero, so $L$ is a quadratic form of rank four and does not split"
    return (case + f"; over this design's field it gives {extra} factor{'s' if extra != 1 else ''} of "
            "$\\det\\mathbf A$ besides the common one.")


def general_checks(check) -> str:
    """The three checks of the general factorization, from :func:`ppps.singularity.general_layout_check`."""
    return "\n".join([
        "- Specialized general factorization minus this design's $\\det\\mathbf A$, reduced in the field: "
        + ("$0$." if check.specialized_equal else "**not zero**."),
        f"- Largest difference between $X_1, Y_1, X_2, Y_2$ and the coefficients of $L$ at {check.n_layouts} "
        f"random layouts: ${sci(check.trig_error)}$.",
        "- Largest difference between the general formula and $\\det\\mathbf A$ of the numerical Jacobian at "
        f"{check.n_quaternions} random unit quaternions: ${sci(check.numeric_error)}$."])


def why_factors(from_H, from_Y) -> str:
    """Which factors come from det H (the vertical actuators) and which from det Y (the horizontal ones)."""
    one = len(from_Y) == 1
    return (f"For this design, ${sp.latex(from_H[0])}$ is $\\det\\mathbf H$'s factor: $\\det\\mathbf H$ is minus twice the signed area "
            "of the platform as seen from above, which is $R_{33}$ times the area of the triangle, so it vanishes "
            "exactly when the platform stands vertical and its three vertical lines of action lie in its plane. "
            + ("The factor " if one else "The factors ")
            + " and ".join(rf"$\left({sp.latex(f)}\right)$" + (f" (to the power {m})" if m > 1 else "") for f, m in from_Y)
            + f" {'is' if one else 'are'} $\\det\\mathbf Y$'s: $\\det\\mathbf Y$ vanishes exactly when the three horizontal lines of "
            "action, through the vertices and normal to the passive axes as seen from above, meet in one point; the "
            "platform can then turn about the vertical through that point with every actuator locked, to first order.")


def variables_sentence(vars_A, vars_det) -> str:
    """The variables of A and of det A, as math."""
    names = lambda vs: ", ".join(f"${sp.latex(sp.Symbol(v))}$" for v in vs)  # noqa: E731
    return f"$\\mathbf A$: {names(vars_A)}; $\\det\\mathbf A$: {names(vars_det)}."


def position_table(result: dict) -> str:
    """The rows of the table of finite-difference det A at random positions (Markdown table body)."""
    head = ("| orientation $q$ | $\\det(-\\mathbf B\\mathbf J)$, mean over 4 positions | spread (max − min) | "
            "symbolic $\\det\\mathbf A$ |\n|---|---|---|---|\n")
    return head + "\n".join(f"| $({', '.join(f'{v:.3f}' for v in q)})$ | ${m:.6f}$ | ${sci(s)}$ | ${d:.6f}$ |"
                            for q, m, s, d in result["rows"])


def elimination_sentence(n_factors: int, names, whole) -> str:
    """How many surfaces the factors give, and which of them are singular only in part."""
    partial = [n for n, w in zip(names, whole) if not w]
    text = (f"{n_factors} factor{'s' if n_factors != 1 else ''} of $\\det\\mathbf A$ give {plural(len(names), 'surface')} "
            "(each checked: the reduced factor, or factor times mirror image, is a constant multiple of the "
            "surface's polynomial). ")
    if not partial:
        return text + "Every factor is even in $q_1$ or comes with its mirror image, so every point of every surface is singular."
    return (text + "On " + ", ".join(f"${p}$" for p in partial) + " the factor is not even in $q_1$ and its mirror image "
            "is not a factor: the surface is the singular set together with its reflection $u \\to -u$ (the mirror "
            "image vanishes there), so only the part where the factor itself vanishes at "
            "$q_1 = +\\sqrt{1-q_2^2-q_3^2-q_4^2}$ is singular. The checks and the figure below use that part.")


def printed_surfaces_sentence(cmp, link) -> str:
    """The derived surfaces against the printed Eq. (22), and how the factors' product reduces to them."""
    return (f"Product of the derived surfaces against the printed Eq. (22): **{cmp.verdict}**"
            + (f" (printed $=$ ${sp.latex(cmp.constant)}\\,\\times$ derived)" if cmp.constant not in (None, 1) else "")
            + ". The product of the factors of $\\det\\mathbf A$, reduced modulo the unit norm, equals "
            + (("the product of the surfaces." if link == 1 else f"${sp.latex(link)}$ times the product of the surfaces.")
               if link is not None else "no multiple of it."))


def _num_tex(v) -> str:
    return sp.latex(v) if not isinstance(v, sp.Float) else f"{float(v):.4f}"


def _semi_axes_cell(info) -> str:
    axes = ", ".join(f"${_num_tex(length)}$ along $({', '.join(_num_tex(c) for c in v)})$" for length, v in info["semi_axes"])
    if info["axis"] is None or not axes:
        return axes or "—"
    longest = max(l for l, _ in info["semi_axes"])
    reach = sp.sqrt(1 - longest**2) if info["exact"] else sp.Float(np.sqrt(1 - float(longest)**2), 4)
    return (axes + f"; axis $({', '.join(_num_tex(c) for c in info['axis'])})$, inside the unit ball for "
            f"the points of the axis at most ${_num_tex(reach)}$ from the centre")


def classification_table(names, classes) -> str:
    """The rows of the table of the surfaces: degree, type, semi-axes (Markdown table body)."""
    return ("| surface | degree | type | semi-axes |\n|---|---|---|---|\n"
            + "\n".join(f"| ${n}$ | {i['degree']} | {i['type']} | {_semi_axes_cell(i)} |" for n, i in zip(names, classes)))


def surface_types(names, types, bold: bool = False) -> str:
    """``$\\Sigma_1$ is a cylinder; $\\Sigma_2$ is a spheroid``."""
    mark = "**" if bold else ""
    return "; ".join(f"${n}$ is a {mark}{t}{mark}" for n, t in zip(names, types))


def quadric_sentence(s, info) -> str:
    """One quadric with its type, semi-axes and (for a cylinder) the part of its axis inside the ball."""
    text = f"${sp.latex(s)} = 0$ is a {info['type']} with semi-axes " + ", ".join(f"${sp.latex(l)}$" for l, _ in info["semi_axes"])
    if info["axis"] is not None:
        reach = sp.sqrt(1 - max(l for l, _ in info["semi_axes"])**2)
        text += (f" about the axis $({', '.join(sp.latex(c) for c in info['axis'])})$, of which only the part within "
                 f"${sp.latex(reach)}$ of the centre along the axis lies in the unit ball")
    return text


def _orientation_words(q) -> tuple:
    """(quaternion, angle in degrees, unit axis) as LaTeX, exact when ``q`` is, and whether it is."""
    exact = all(isinstance(c, sp.Basic) and not isinstance(c, sp.Float) for c in q)
    if exact:
        return ("(" + ", ".join(sp.latex(c) for c in q) + ")", sp.latex(sp.nsimplify(2 * sp.acos(q[0]) * 180 / sp.pi)),
                "(" + ", ".join(sp.latex(sp.radsimp(c / sp.sqrt(1 - q[0]**2))) for c in q[1:]) + ")", True)
    qf = [float(c) for c in q]
    axis = np.array(qf[1:]) / np.linalg.norm(qf[1:])
    return ("(" + ", ".join(f"{c:.4f}" for c in qf) + ")", f"{2 * np.degrees(np.arccos(qf[0])):.2f}",
            "(" + ", ".join(f"{c:.4f}" for c in axis) + ")", False)


def family_lines(names, orientations, sigmas) -> str:
    """One bullet per singular family: its orientation, as a rotation, and sigma_min of A there."""
    lines = []
    for name, q, sig in zip(names, orientations, sigmas):
        qt, angle, axis, exact = _orientation_words(q)
        lines.append(f"- on ${name}$: $q = {qt}$" + ("" if exact else " (numerical)") + f", a rotation by "
                     f"${angle}^\\circ$ about the unit axis ${axis}$; "
                     + f"$\\sigma_{{\\min}}(\\mathbf A)$ is {largest_residual_words([sig])}")
    return "\n".join(lines)


def concurrency_lines(names, determinants) -> str:
    """Whether the three horizontal constraint lines meet in one point, per family."""
    return "\n".join(f"- on ${n}$: " + ("the three lines meet in one point" if abs(c) < 1e-9 else
                                        f"they do not meet in one point (determinant ${c:.3f}$)")
                     for n, c in zip(names, determinants))


def rotation_forms_display(identities) -> str:
    """The quadratic forms written with the entries of R, one aligned line each (LaTeX)."""
    from ...singularity import rotation_form_latex
    rows = [f"{sp.latex(i['form'])} &= {rotation_form_latex(i['C'], i['c'])}"
            + (rf"\quad\text{{({i['what']})}}" if i["what"] else "") for i in identities]
    return r"\begin{aligned}" + r"\\ ".join(rows) + r"\end{aligned}"


def tilt_torsion_display(kappa) -> str:
    """R33 and L in tilt-and-torsion angles for every layout, and this design's kappa_1, kappa_2 (LaTeX)."""
    return (r"\begin{aligned} R_{33} &= \cos\beta,\\ L &= \tfrac{\sqrt3}{2}\Big((1+\cos\beta)\,"
            r"\operatorname{Re}\big(\bar\kappa_1 \mathrm{e}^{\mathrm{i}\tau}\big) + (1-\cos\beta)\,\operatorname{Re}\big(\bar\kappa_2 "
            r"\mathrm{e}^{\mathrm{i}(2\psi-\tau)}\big)\Big),\\ \kappa_1 &= " + sp.latex(kappa["X_1"] + sp.I * kappa["Y_1"], imaginary_unit="ri")
            + r",\qquad \kappa_2 = " + sp.latex(kappa["X_2"] + sp.I * kappa["Y_2"], imaginary_unit="ri") + r"\end{aligned}")


def tilt_torsion_det(kappa, det_tt, constant) -> str:
    r"""``\det\mathbf A = ...`` in tilt-and-torsion angles: the product of cosines when kappa_2 = 0 (LaTeX)."""
    if kappa["X_2"] == 0 and kappa["Y_2"] == 0:
        return r"\det\mathbf A = " + sp.latex(det_tt)
    return r"\det\mathbf A = " + sp.latex(constant) + r"\,\cos\beta\; L(\psi, \beta, \tau)"


def tilt_torsion_sentence(kappa, error: float, n: int, print_applies: bool) -> str:
    """How the tilt-and-torsion form was checked, and where det A vanishes in these angles."""
    text = ("The form of $L$ is proved exactly (both sides written as exponentials and expanded); the resulting "
            f"$\\det\\mathbf A$ agrees with the numerical determinant at {n} random angle triples to ${sci(error)}$. ")
    if kappa["X_2"] != 0 or kappa["Y_2"] != 0:
        return text + ("Here $\\kappa_2 \\ne 0$, so at the half-turns ($\\beta = 180^\\circ$) $L = \\sqrt3\\,"
                       "\\operatorname{Re}(\\bar\\kappa_2 \\mathrm{e}^{\\mathrm{i}(2\\psi-\\tau)})$ vanishes only for two values of "
                       "$2\\psi - \\tau$, and not to second order.")
    upright = r"\cos\tau" if kappa["Y_1"] == 0 else r"\cos(\tau-\arg\kappa_1)"
    torsion = "$\\pm 90^\\circ$" if kappa["Y_1"] == 0 else "$\\arg\\kappa_1 \\pm 90^\\circ$"
    return (text + f"Here $\\kappa_2 = 0$: the flipped block vanishes and $\\det\\mathbf A \\propto \\cos\\beta\\,"
            f"(1+\\cos\\beta){upright}$. It vanishes when the platform is vertical ($\\beta = 90^\\circ$), when the "
            f"torsion is {torsion}, and at $\\beta = 180^\\circ$, the half-turns about horizontal axes, where "
            "$1 + \\cos\\beta$ has a double zero ($1+\\cos\\beta \\approx (\\beta-\\pi)^2/2$). There the two sheets "
            "$q_1 = \\pm q_4$ cross, and the torsion is not defined (only $2\\psi - \\tau$ is): the circle "
            "$q_1 = q_4 = 0$ is a double singularity"
            + (", and the next chapter finds the paper's self-motion on it." if print_applies else "."))


def twist_lines(names, kernels, geometries) -> str:
    """One bullet per uncontrolled twist: the kernel's dimension, the motion, its direction and residual."""
    lines = []
    for name, tws, gs in zip(names, kernels, geometries):
        for t, g in zip(tws, gs):
            d = ", ".join(f"{c:.3f}" for c in np.round(g["direction"], 3) + 0.0)
            lines.append(f"- on ${name}$: kernel of dimension {len(tws)}; {twist_words(g)}, direction $({d})$; "
                         f"$|\\mathbf A\\mathbf t|$ is {largest_residual_words([t.residual])}.")
    return "\n".join(lines)


def aspects_sentence(asp, statement: str) -> str:
    """The design's aspects, each with its sign conditions and side of R33 = 0, then the finding's statement."""
    return (f"For this design the {len(asp.aspects)} aspects are: "
            + "; ".join(f"{a.index}, ${a.latex()}$, {a.side}" for a in asp.aspects) + ". Within one side of "
            "$R_{33} = 0$ the two aspects are separated by the zeros of $\\det\\mathbf Y$. " + statement)


def sigma_lines(names, on_surface, away: dict) -> str:
    """sigma_min of A on each surface and at random orientations away from them (bullets)."""
    return "\n".join(
        [f"- on ${n}$: {k} points, where $\\sigma_{{\\min}}$ is {largest_residual_words([m])}"
         for n, (k, m) in zip(names, on_surface)]
        + [f"- {away['n']} random orientations: {away['far']} of them farther than about ${away['gap']}$ from every "
           "surface (first-order distance $|f|/|\\nabla f|$); their smallest $\\sigma_{\\min}$ is "
           f"${away['smallest']:.3f}$"])


def scan_sentence(summary: dict) -> str:
    """The zeros found on the great circle and sigma_min at them and away from them."""
    return (f"{summary['zeros']} zeros of the factors on this circle; $\\sigma_{{\\min}}$ at them is "
            f"{largest_residual_words([summary['at_zeros']])}; smallest $\\sigma_{{\\min}}$ farther than ${summary['gap']}$ rad from them: "
            f"${summary['away']:.3f}$.")


def scan_labels(factors) -> list:
    """Legend entries of the scan figure: the factor's equation, or ``f_k = 0`` when it is long."""
    return [f"$f_{{{k}}} = 0$" if tex_width(sp.latex(f)) > 30 else f"${sp.latex(f)} = 0$"
            for k, f in enumerate(factors, start=1)]


_QUANTITIES = {"det B": "$\\det\\mathbf B$", "constant": "constant of $\\det\\mathbf A$",
               "factors": "degrees of the factors of $\\det\\mathbf A$", "types": "surface types",
               "position": "depends on the position"}


def _quantity_cell(name, value) -> str:
    if name == "factors":
        return ", ".join(str(sp.Poly(f, *S.quaternion).total_degree()) for f, _ in value)
    if name == "types":
        return ", ".join(value)
    if name == "position":
        return "yes" if value else "no"
    return f"${sp.latex(value)}$"


def comparison_table(rows) -> str:
    """The table body of this design against the paper's, from :func:`ppps.singularity.design_comparison`."""
    return ("| quantity | this run | paper's design | same? |\n|---|---|---|---|\n"
            + "\n".join(f"| {_QUANTITIES[k]} | {_quantity_cell(k, a)} | {_quantity_cell(k, b)} | "
                        f"{'yes' if same else '**no**'} |" for k, a, b, same in rows))


def comparison_sentence(rows) -> str:
    """Which rows of the comparison agree."""
    changed = [_QUANTITIES[k] for k, *_, same in rows if not same]
    unchanged = [_QUANTITIES[k] for k, *_, same in rows if same]
    if not changed:
        return "The two columns agree in every row (for the factors: the same polynomials, not only the same degrees)."
    return f"Different: {', '.join(changed)}. The same: {', '.join(unchanged) if unchanged else 'nothing'}."


def _aspects_bullet(asp) -> str:
    reach = ("" if asp.reachable is None else
             f", and a robot assembled as in Figure 1 {'can' if asp.reachable else 'cannot'} reach a self-motion "
             "without crossing a singularity")
    return f"- {len(asp.aspects)} aspects, each a uniqueness domain; Figure 1's pose lies in aspect {asp.home}{reach}."


def summary(det_B, F, vars_det, G, kappa, det_tt, asp, names, types, fd_error: float, sigma_floor: float) -> str:
    """The chapter's summary bullets, each read off a computed result."""
    flipped_free = kappa["X_2"] == 0 and kappa["Y_2"] == 0
    return "\n".join([
        f"- $\\mathbf B$ is constant with $\\det\\mathbf B = {sp.latex(det_B)}$: no serial singularity.",
        f"- $\\det\\mathbf A$ is the constant ${sp.latex(F.constant)}$ times {len(F.factors)} factors of degrees "
        f"{', '.join(map(str, F.degrees))} on unit quaternions (the factor $|q|^{{{2 * F.dropped_power}}}$ dropped); it "
        f"depends on {', '.join(f'${sp.latex(sp.Symbol(v))}$' for v in vars_det)} only.",
        "- For every layout, $\\det\\mathbf A$ contains $|q|^2$ and " + " and ".join(f"${sp.latex(f)}$" for f in G.common)
        + "; only one quadratic form $L$ depends on the leg angles, and its specialization to this design equals the "
        "$\\det\\mathbf A$ computed directly.",
        "- On unit quaternions the common factor is $R_{33}$ (platform plane vertical); in tilt-and-torsion angles "
        + (f"$\\det\\mathbf A = {sp.latex(det_tt)}$" if flipped_free else
           "$\\det\\mathbf A$ is $\\cos\\beta$ times $L(\\psi, \\beta, \\tau)$") + ".",
        "- $\\det\\mathbf A = \\det\\mathbf Y \\det\\mathbf H$ for every layout: the vertical actuators' block gives $R_{33}$, the "
        "horizontal actuators' block the rest.",
        _aspects_bullet(asp),
        "- With $q_1$ eliminated: " + surface_types(names, types) + ".",
        f"- Finite differences agree with the symbolic Jacobians to ${sci(fd_error)}$; $\\sigma_{{\\min}}(\\mathbf A)$ "
        f"vanishes on the singular part of every surface and stays above ${sigma_floor:.3f}$ away from them in the samples.",
    ])


def verdicts_note(print_applies: bool) -> str:
    """Whether this page judges the paper's items (only on the paper's design)."""
    return ("Each verdict on the paper's items below names the claim it judges and why; the ledger collects them."
            if print_applies else
            "This run is not the paper's design; the paper's printed formulas are not compared here.")


def jacobian_A_markdown(A, width: float = 110) -> str:
    r"""A for a reader: the whole matrix when narrow, else ``[A_v A_w]`` with A_v and the non-zero entries of A_w.

    Markdown with ``$$...$$`` displays.
    """
    if tex_width(sp.latex(A)) <= width:
        return f"$$\\mathbf A = {sp.latex(A)}$$"
    parts = [r"$$\mathbf A = \begin{bmatrix}\mathbf A_v & \mathbf A_\omega\end{bmatrix},\qquad \mathbf A_v = "
             + sp.latex(A[:, :3]) + "$$", "The non-zero entries of $\\mathbf A_\\omega$:"]
    entry = r"(\mathbf A_\omega)_{%d%d} = "
    parts += ["$$" + equation(entry % (k + 1, j + 1), A[k, 3 + j], rhs="") + "$$"
              for k in range(6) for j in range(3) if A[k, 3 + j] != 0]
    return "\n\n".join(parts)


def serial_sentence(B, det_B) -> str:
    """Whether B is a constant regular matrix: the serial Jacobian's verdict in words."""
    constant = not B.free_symbols
    return (f"$\\mathbf B$ " + ("is constant" if constant else "depends on the pose")
            + f" and $\\det\\mathbf B = {sp.latex(det_B)}$: "
            + ("the serial Jacobian is never singular." if constant and det_B != 0 else "it can vanish."))


def factor_surfaces_sentence(factors, names, surface_of) -> str:
    """Which surface each factor of det A gives when q1 is eliminated, each factor written out."""
    parts = [f"$f_{{{k}}} = {sp.latex(f)}$ gives ${names[j]}$"
             for k, ((f, _), j) in enumerate(zip(factors, surface_of), start=1)]
    return "Of the factors of $\\det\\mathbf A$, " + "; ".join(parts) + ". The surfaces:"


def surface_count_sentence(names, types) -> str:
    """How many singularity surfaces this run has, and their types (bold names).

    Examples
    --------
    >>> surface_count_sentence(["S_1"], ["an ellipsoid"])[:24]
    'This run has 1 surface: '
    """
    return f"This run has {plural(len(names), 'surface')}: " + surface_types(names, types, bold=True) + "."
