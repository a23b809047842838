"""The wording of chapter 2, the direct kinematics and the self-motion: sentences made from its computed results."""
from __future__ import annotations

import re

import numpy as np
import sympy as sp

from ppps import typeset
from ppps.typeset import largest_residual_words
from ppps.book.atlas_records import counted, counted_of, number_word, scientific

from . import printed_elsewhere

__all__ = ["design_sentence", "distance_text", "quartic_text", "equal_heights_text", "branches_text",
           "component_heading", "components_text", "component_table", "home_pieces", "home_text", "axes_text",
           "posture_text", "posture_summary", "motion_table", "motion_text", "family_orientation", "cardanic_text",
           "perturbation_table", "perturbation_text", "map_text", "checks_list", "summary_text", "paper_closing", "BRANCH",
           "yes", "tex_or_size", "orientation", "PRINTED", "eq19_reason", "equal_heights_reason", "eq19_display", "equation",
           "quartic_failures", "component_failures", "home_failures", "perturbation_failures", "map_failures",
           "distance_failures", "height_failures", "motion_failures", "components_markdown", "fig2_text", "map_panels",
           "page_checks", "exact_family_text", "perturbation_directions", "design_name", "roots_text", "math_block", "cardanic_read_off", "exact_family_intro",
           "printed_elsewhere", "conditions_sentence", "NO_ANIMATION", "epsilon_tex"]

#: the tilt branches of the self-motion components in words
BRANCH = {"flipped": "flipped horizontal platforms with $R_{33}=-1$", "upright": "upright horizontal platforms with $R_{33}=1$",
          "tilted": "tilted platforms", "vertical": "vertical platforms with $R_{33}=0$", "any tilt": "any tilt",
          "no real tilt": "no real tilt"}


#: What the animation's place says for a design without a real self-motion.
NO_ANIMATION = "No self-motion to animate."


def conditions_sentence(same_ideal: bool) -> str:
    """Whether the computed self-motion conditions are the paper's three (the paper's page only).

    Examples
    --------
    >>> conditions_sentence(True)
    "The computed conditions are the paper's three (one component, equal reduced Groebner bases)."
    """
    return ("The computed conditions " + ("are" if same_ideal else "are not")
            + " the paper's three (one component, equal reduced Groebner bases).")


def yes(flag) -> str:
    """``"yes"`` or ``"no"``."""
    return "yes" if flag else "no"


def tex_or_size(expr, limit: int = 160) -> str:
    """Inline LaTeX of an expression when it fits the column, else a description of its size.

    >>> x = sp.Symbol("x"); tex_or_size(x + 1), tex_or_size(sum(x**k for k in range(60)), 40)
    ('$x + 1$', 'a polynomial of 60 terms')
    """
    t = sp.latex(expr)
    return f"${t}$" if len(t) <= limit else f"a polynomial of {len(sp.Add.make_args(sp.expand(expr)))} terms"


def design_sentence(design, print_applies: bool) -> str:
    """The opening line: the design's legs, edge, how its exact values are written, whether the print applies."""
    K = design.field
    angles = ", ".join(f"{sp.latex(sp.nsimplify(a))}^\\circ" for a in design.leg_angles_deg)
    field = ("exact values are written with square roots" if K.radicals else
             f"exact values are written as polynomials in the design constant ${K.latex_definition()}$ "
             f"(degree {K.degree} over the rationals)")
    return (f"Design {design_name(design, print_applies)}: legs at ${angles}$, platform edge "
            f"${sp.latex(sp.nsimplify(design.edge))}$; {field}. "
            + ("The paper's printed formulas apply to this design." if print_applies else
               "The paper's printed formulas do not apply to this design; the derived ones are shown."))


def design_name(design, print_applies: bool) -> str:
    """The design's name in bold, or "of this page" for an unnamed design."""
    return f"**{design.name}**" if (print_applies or design.name != "paper") else "of this page"


def distance_text(check: dict, n: int) -> str:
    """What the check of Eq. (18) found (:func:`ppps.dkm.distance_equation_check`)."""
    return ("Substituting the joints as functions of the pose, each condition reduces to "
            + ("zero" if all(r == 0 for r in check["remainders"]) else "a nonzero remainder")
            + f" modulo the unit norm; at {n} random poses the residual after inverse kinematics is "
            f"{largest_residual_words([check['residual']])}. "
            + ("Each equation is a monic quadratic in every passive joint it contains." if check["monic"] else
               "Not every equation is monic in its passive joints."))


def quartic_text(P, lead, K) -> str:
    """The DKM polynomial's degree, its terms per coefficient and its leading coefficient."""
    coeffs = P.all_coeffs()
    n_terms = [len(sp.Add.make_args(sp.expand(c))) for c in coeffs]
    lead_vars = ", ".join(sp.latex(v) for v in sorted(coeffs[0].free_symbols - {K.generator}, key=str))
    return (f"Degree of $D$ in $\\rho_{{1x}}$: {P.degree()}; terms per coefficient (highest degree first): "
            f"{', '.join(map(str, n_terms))} ({sum(n_terms)} in all). The leading coefficient depends only on "
            f"${lead_vars}$ and is " + tex_or_size(lead, 400) + ".")


def roots_text(check: dict, degree: int) -> str:
    """What the round trip through the solver found (:func:`ppps.dkm.quartic_root_check`); ``degree`` is the
    DKM polynomial's degree in rho1x."""
    n = check["n"]
    kept = (f"so the degree is {degree} at every sampled input" if check["lc_min"] > 0 else
            "so at some sampled input the polynomial's degree drops")
    return (f"The solver recovers {check['recovered']} of {n} random poses among its assembly modes. "
            f"At each pose the polynomial, divided by its largest coefficient, is at most {scientific(check['vanish'])} "
            f"at the pose's $\\rho_{{1x}}$. Four real assembly modes occurred at {check['four_mode_cases']} of the {n} "
            f"poses; in {'all ' if check['matched'] == check['four_mode_cases'] else ''}{check['matched']} of them the "
            "polynomial divided by its leading coefficient equals "
            "$\\prod_k(\\rho_{1x}-\\rho_{1x}^{(k)})$ over the four modes $k$ (its four roots are exactly the modes' "
            f"$\\rho_{{1x}}$). Smallest absolute value of the leading coefficient over the sample: "
            f"{scientific(check['lc_min'], 2)}, {kept}.")


def equal_heights_text(q: dict) -> str:
    """The polynomial at equal heights (:func:`ppps.selfmotion.equal_height_polynomial`) in words."""
    c = q["common_factor"]
    return (f"At zero heights the polynomial has degree {q['poly'].degree()} in $\\rho_{{1x}}$. With a common height $h$ "
            + ("instead of zero it is the same polynomial (the difference reduces to zero). " if q["height_free"] else
               "instead of zero the polynomial changes. ")
            + (f"Its coefficients share the factor ${sp.latex(c)}$. " if c != 1 else "Its coefficients have no common factor. ")
            + f"Where the passive axes are concurrent as well, ${sp.latex(q['concurrency'])} = 0$, "
            + ("every coefficient vanishes." if q["vanishes_on_concurrency"] else "the coefficients do not all vanish."))


def branches_text(r_branch, degenerate, tol: float) -> str:
    """Why equal heights degenerate: the size of (a, b) on each horizontal branch, and what follows."""
    names = ("upright", "flipped")
    sizes = ", ".join(f"the {names[m]} branch has $\\sqrt{{a^2+b^2}} = {typeset.sci(r if r >= tol else 0, 3)}$"
                      for m, r in enumerate(r_branch))
    if not degenerate:
        return (f"For this design, at equal heights, {sizes}. Neither branch has $a=b=0$ there, so equal heights give "
                "finitely many modes for this design; its self-motions, if any, need tilted platforms (see the "
                "components below).")
    return (f"For this design, at equal heights, {sizes}. On the {' and '.join(degenerate)} branch $a=b=0$, so for "
            "$d\\neq0$ it contributes no mode at all — the two roots of $D$ that it would give escape to infinity, "
            "which is why the leading coefficient of $D$ vanishes and the degree drops — and for $d=0$ it contributes "
            "a whole circle of modes. This is the branch that carries the horizontal self-motion"
            + (", the flipped platforms." if degenerate == ["flipped"] else "."))


def math_block(tex: str) -> str:
    """A displayed formula for a glued Markdown block.

    >>> print(math_block("x = 1"))
    $$
    x = 1
    $$
    """
    return f"$$\n{tex}\n$$"


def component_heading(k: int, c, r33_value) -> str:
    """*Component k* (real or not; its platforms; R33 when it varies by component; dimension), its generators.

    ``r33_value`` is R33 as a float (shown when its exact form is long), or None.
    """
    r33 = c.tilt[2]
    r33_txt = "" if (r33 is None or c.branch in ("flipped", "upright")) else (
        f", $R_{{33}} = {sp.latex(r33)}$" if len(sp.latex(r33)) < 90 else
        f", $R_{{33}} \\approx {r33_value:.4f}$" if c.real else "")
    head = (f"*Component {k}* ({'real' if c.real else 'no real point'}; {BRANCH.get(c.branch, c.branch)}"
            f"{r33_txt}; dimension {c.dimension}):")
    return "\n\n".join([head] + [math_block(sp.latex(g) + " = 0") for g in c.generators])


def components_text(conditions, union, actuated) -> str:
    """How many components, how many real, what they are made of, and the union's polynomials."""
    real = [c for c in conditions if c.real]
    n = len(conditions)
    made = ((("The real one is made of " if len(real) == 1 else "The real ones are made of ")
             + " and ".join(sorted({BRANCH.get(c.branch, c.branch) for c in real})) + ". ") if real else
            "The robot has no real self-motion. ")
    degrees = ", ".join(str(sp.Poly(u, *actuated).total_degree()) for u in union or [])
    return (f"There {'are' if n != 1 else 'is'} {counted_of(n, len(real), 'component', 'with real points')}. " + made
            + (f"Their union is defined over the design's field by {len(union)} polynomials (degrees {degrees})."
               if union else ""))


def component_table(checks: list):
    """The table of the component checks (:func:`ppps.selfmotion.check_component`, in order)."""
    from ppps.book.record import table
    rows = []
    for k, ch in enumerate(checks, start=1):
        fibres = f"{ch['on']}/{ch['n']} | {ch['off']}/{ch['off_total']} |" if ch["real"] else "– | – |"
        poly = ("exact: identically zero" if ch["exact"] and ch["vanishes"] else
                ("exact: not zero" if ch["exact"] else "numeric: " + scientific(ch["size"])))
        needed = ch["needed"]
        needed = "–" if needed is None else ("each one" if all(needed) else f"{sum(needed)} of {len(needed)}")
        rows.append(f"| {k} | {yes(ch['real'])} | {fibres} {poly} | {needed} |")
    return table("The self-motion components of this run: whether each is real, the fibres of the direct kinematics "
                 "on it and just off it, and its DKM polynomial.",
                 "| component | real | infinite fibre on it | finite fibre just off it | DKM polynomial on it | "
                 "generators needed (polynomial not zero without it) |\n|---|---|---|---|---|---|\n" + "\n".join(rows))


def orientation(r33: float) -> str:
    """A platform's tilt in words from R33.

    >>> orientation(-1.0), orientation(0.5)
    ('flipped', 'tilted, $R_{33}=0.500$')
    """
    return "flipped" if abs(r33 + 1) < 1e-9 else ("upright" if abs(r33 - 1) < 1e-9 else
                                                  ("vertical" if abs(r33) < 1e-9 else f"tilted, $R_{{33}}={r33:.3f}$"))


def home_pieces(home: dict, pose_symbols) -> tuple:
    """The pieces of the home solution set (:func:`ppps.selfmotion.home_solution_set`): the rows kept as
    evidence, (kind, LaTeX, orientation, is Figure 1's pose), and the Markdown that shows them."""
    rows, items, isolated = [], [], iter(home["isolated"])
    for c in home["pieces"]:
        if c["dimension"] == 0:
            for _ in c["points"]:
                p = next(isolated)
                t = ", ".join(sp.latex(p["exact"][str(s)]) for s in pose_symbols)
                if typeset.tex_width(t) > 40:
                    t = ", ".join(typeset.sci(p["float"][str(s)], 4) for s in pose_symbols)
                rows.append(("isolated", t, orientation(p["r33"]), p["is_home"]))
                items.append((f"an isolated {orientation(p['r33'])} mode" + (", the home pose of Figure 1" if p["is_home"] else ""),
                              r"(x,y,z,q_1,q_2,q_3,q_4) = (" + t + ")"))
        else:
            eqs = [sp.latex(bb) + "=0" for bb in c["basis"]]
            o = orientation(c["r33"][0]) if c["r33"] else "varying tilt"
            rows.append((f"family (dimension {c['dimension']})", ", ".join(eqs), o, False))
            items.append((f"a family of dimension {c['dimension']}, {o} platforms",
                          r"\begin{aligned}" + r" \\ ".join("&" + e for e in eqs) + r"\end{aligned}" if len(eqs) > 1 else eqs[0]))
    md = "\n\n".join(f"Piece {n}: {what}:\n\n" + math_block(tex) for n, (what, tex) in enumerate(items, start=1))
    return rows, md


def _count_of(kinds) -> str:
    """How many of each kind, in words: "flipped" (one item), "both upright", "one flipped, two upright"."""
    out = {}
    for o in kinds:
        out[o] = out.get(o, 0) + 1
    if len(out) == 1:
        (o, n), = out.items()
        return o if n == 1 else f"{'both' if n == 2 else 'all'} {o}"
    return ", ".join(f"{number_word(n)} {o}" for o, n in out.items())


def home_text(home: dict, rows) -> str:
    """The home solution set in words: families, isolated modes, the numeric solver, Figure 1's pose."""
    fams, iso, sol = home["families"], [r for r in rows if r[0] == "isolated"], home["numeric"]
    agree = sol.positive_dimensional == bool(fams) and len(sol.poses) == len(iso)
    nf = len(sol.families)
    families = ("no one-parameter family" if not fams else "a one-parameter family" if len(fams) == 1
                else f"{number_word(len(fams))} one-parameter families")
    return (f"At the home actuated values the solution set has {families}"
            + (f" ({_count_of(orientation(c['r33'][0]) if c['r33'] else 'varying' for c in fams)})" if fams else "")
            + f" and {counted(len(iso), 'isolated real assembly mode')}"
            + (f" ({_count_of(r[2] for r in iso)})" if iso else "") + ". "
            + ("The numeric solver agrees: " if agree else "The numeric solver finds ")
            + f"{counted(nf, 'family', 'families')} and {counted(len(sol.poses), 'isolated pose')}. The home pose of Figure 1 "
            + ("is one of the isolated solutions: it does not lie on the self-motion." if home["home_isolated"] else
               ("lies on a family." if home["home_is_solution"] else "is not a solution at these actuated values.")))


def axes_text(angles: dict, in_every: bool, meet, home: dict) -> str:
    """The passive axes: their angles, the concurrency condition in every component, where they meet at home."""
    directed = ", ".join(sp.latex(x) + r"^\circ" for x in angles["directed"])
    lines = ", ".join(sp.latex(x) + r"^\circ" for x in angles["lines"])
    fams, iso = home["families"], home["isolated"]
    return ("The passive axes point along the leg frames' $x$ axes, so the directed angles from axis 1 to 2, 2 to 3 and "
            f"3 to 1 are the differences of the leg angles, ${directed}$ (modulo $360^\\circ$); as undirected lines the "
            f"axes meet at ${lines}$ (between $0^\\circ$ and $90^\\circ$)"
            + (" (two legs have parallel passive axes)" if angles["parallel"] else "")
            + ". The concurrency condition " + ("is" if in_every else "is not") + " the first generator of every "
            f"self-motion component. At the home values the axes meet at $({meet[0] + 0.0:.3g}, {meet[1] + 0.0:.3g})$; "
            + "concurrent axes are necessary for a self-motion (the condition is in every component) but not "
            "sufficient: each component also puts conditions on the heights"
            + (", and at the home values the fibre is finite" if not fams else "") + ".")


def posture_text(tilt_r33: float, tilt_words: str, home_singular: bool) -> str:
    """R33 along the self-motions, and whether Figure 1's pose reaches them without a parallel singularity."""
    text = f"Along the real self-motions of this design $R_{{33}} = {round(tilt_r33, 4) + 0.0:g}$: {tilt_words}."
    if home_singular:
        return text + " Figure 1's pose is itself a parallel singularity of this design."
    if tilt_r33 < 0:
        return text + (" Along any motion of the platform $R_{33}$ changes continuously, so every path from Figure 1's "
                       "pose ($R_{33} = 1$) to the self-motion passes through $R_{33} = 0$, a vertical platform, where "
                       "$\\det\\mathbf{A}$ vanishes for every layout ({doc}`03-parallel-singularities`): a robot assembled "
                       "as in Figure 1 cannot reach this self-motion without crossing a parallel singularity; only a robot "
                       "assembled with its platform facing down can.")
    side = (" The self-motion lies on $R_{33} = 0$, where all four aspects meet" if abs(tilt_r33) < 1e-9 else
            " Figure 1's pose is on the same side, $R_{33} > 0$")
    return text + (side + ": by the aspects of "
                   "{doc}`03-parallel-singularities`, a robot assembled as in Figure 1 can reach the self-motion along "
                   "a path that crosses no parallel singularity before it arrives.")


def posture_summary(tilt_r33: float, home_singular: bool) -> str:
    """The summary's one sentence on the posture along the self-motions (:func:`posture_text` says why)."""
    tilt = f"$R_{{33}} = {round(tilt_r33, 4) + 0.0:g}$"
    if home_singular:
        return f"Along the real self-motions {tilt}, and Figure 1's pose is itself a parallel singularity."
    return (f"Along the real self-motions {tilt}, so a robot assembled as in Figure 1 "
            + ("cannot reach them without crossing a parallel singularity." if tilt_r33 < 0 else
               "can reach them without crossing a parallel singularity first."))


_MOTION_ROWS = ("platforms", "moving centrode radius $r$", "fixed centrode radius", "distance of the fixed centre from $O$",
                "worst circle fit", "largest distance of a vertex from its axis", "inverse kinematics error", "Cardanic")


def _zero_or_value(x: float, fit: float) -> str:
    """A distance expected to vanish, measured through fitted circles whose worst residual is ``fit``:
    "0 within the fit" when it is below ten times that (and below 1e-9), else its value."""
    return "$0$ within the fit" if abs(x) < min(1e-9, 10 * max(fit, 1e-15)) else scientific(x)


def motion_table(motions: list):
    """The table of the measured planar motions (:func:`ppps.selfmotion.measured_motions`)."""
    from ppps.book.record import table
    def column(m):
        fit = max(m["dev"]["fixed centrode fit"], m["dev"]["moving centrode fit"])
        return [m["component"].branch, f"${m['r']:.6f}$", f"${m['R']:.6f}$", _zero_or_value(m["dev"]["|centre - O|"], fit),
                scientific(fit), scientific(m["dev"]["n_i.(C_i - O)"]), scientific(m["ik"]), yes(m["cardanic"])]
    cols = [column(m) for m in motions]
    return table("The planar motion of each real self-motion component, measured on sampled assembly modes.",
                 "| quantity | " + " | ".join(f"component {m['k']}" for m in motions) + " |\n|---|" + "---|" * len(motions)
                 + "\n" + "\n".join(f"| {q} | " + " | ".join(c[n] for c in cols) + " |" for n, q in enumerate(_MOTION_ROWS)))


def motion_text(motions: list, edge: float) -> str:
    """The measured motions in words: Cardanic or not, the rolling radius, the platform's circumradius."""
    if not motions:
        return "The design has no real self-motion, so there is no motion to describe."
    n_c = sum(m["cardanic"] for m in motions)
    return (("Over 25 postures of the real family: " if len(motions) == 1 else
             f"Over 25 postures of each of the {len(motions)} real families: ")
            + ("every one is a Cardanic motion" if n_c == len(motions) else f"{n_c} of them are Cardanic motions")
            + ", with rolling-circle radius " + " or ".join(sorted({f"$r = {m['r']:.6f}$" for m in motions}))
            + f" (for comparison, the platform's circumradius is $e/\\sqrt3 = {edge / np.sqrt(3):.6f}$"
            + ("; a tilted platform projects to a smaller triangle, whose vertices still lie on the rolling circle)."
               if any(m["component"].branch not in ("flipped", "upright") for m in motions) else ")."))


def family_orientation(branch: str) -> str:
    """The exact family's orientation, cos ϑ and sin ϑ written out (the platform turns by 2ϑ about z)."""
    return (r"$q=(0,\cos\vartheta,\sin\vartheta,0)$" if branch == "flipped" else r"$q=(\cos\vartheta,0,0,\sin\vartheta)$")


def _theta_tex(v, names) -> str:
    return sp.latex(sp.sympify(v).subs(names))


def cardanic_text(exact: dict, c_t, s_t) -> str:
    """The exact family of a horizontal component and its geometry (:func:`ppps.selfmotion.exact_cardanic_motion`),
    with ``c_t``, ``s_t`` (the module's symbols) written as cos ϑ and sin ϑ."""
    th = sp.Symbol(r"\vartheta")
    names = {c_t: sp.cos(th), s_t: sp.sin(th)}
    geo, fam = exact["geometry"], exact["family"]
    def column(lhs, vec):
        return math_block(lhs + r" = \begin{bmatrix}" + r" \\ ".join(_theta_tex(v, names) for v in vec) + r"\end{bmatrix}")
    circle = r"$\cos^2\vartheta+\sin^2\vartheta=1$"
    parts = [math_block(r"\begin{aligned}" + r" \\ ".join(rf"{sp.latex(sp.Symbol(k))} &= {_theta_tex(v, names)}"
                                                          for k, v in fam.items()) + r"\end{aligned}"),
             f"The six constraint equations on it, reduced modulo {circle}, "
             + ("all vanish. " if all(r == 0 for r in exact["residuals"]) else "do not all vanish. ")
             + f"Geometry of the motion (all reduced modulo {circle}; $O$ the common point of the axes, $G$ the platform's "
             "centroid, $I$ the instantaneous centre, $\\mathbf V_G$ the centroid in the moving frame):",
             column("O", geo["common_point"]), column("G", geo["centre"]),
             column(r"\begin{bmatrix}\rho_{1x}\\ \rho_{2x}\\ \rho_{3x}\end{bmatrix}", geo["passive"]),
             column("I", geo["instant_centre"]),
             math_block(r"|G-O|^2 = " + _theta_tex(geo["centre_radius2"], names) + r",\qquad |I-O|^2 = "
                        + _theta_tex(geo["fixed_centrode_radius2"], names) + r",\qquad |\mathbf R^T(I-\mathbf P)-\mathbf V_G|^2 = "
                        + _theta_tex(geo["moving_centrode_radius2"], names)),
             "Every vertex stays on its axis: $n_i\\cdot(\\mathbf C_i-O)$ "
             + ("vanishes for $i=1,2,3$." if geo["axis_offsets"] == [0, 0, 0] else "does not vanish.")]
    return "\n\n".join(parts)


def cardanic_read_off(exact: dict) -> str:
    """What the exact geometry says: the centrodes' squared radii against r² = e²/3, Cardanic or not."""
    geo = exact["geometry"]
    return (f"Read off: the centroid $G$ moves on a circle of squared radius ${sp.latex(geo['centre_radius2'])}$ about $O$; "
            f"the instantaneous centre $I$ stays at squared distance ${sp.latex(geo['fixed_centrode_radius2'])}$ from $O$ "
            f"(fixed centrode) and, in the platform's frame, at squared distance ${sp.latex(geo['moving_centrode_radius2'])}$ "
            f"from the centroid (moving centrode), while $r^2=e^2/3={sp.latex(geo['circumradius2'])}$. "
            + ("So it is exactly a Cardanic motion with $r=e/\\sqrt3$." if exact["holds"] else
               "So it is not exactly a Cardanic motion with $r=e/\\sqrt3$."))


def epsilon_tex(x: float) -> str:
    """A step ε of the perturbation study as LaTeX, always as a power of ten (the study's steps are spaced
    evenly in its logarithm, so 0.00316 and 3.16e-4 are written alike).

    Examples
    --------
    >>> epsilon_tex(0.1), epsilon_tex(0.00316227766)
    ('10^{-1}', '3.2 \\\\times 10^{-3}')
    """
    m, e = f"{float(x):.1e}".split("e")
    return f"10^{{{int(e)}}}" if m == "1.0" else f"{m} \\times 10^{{{int(e)}}}"


def perturbation_table(label: str, recs: list, real_roots):
    """The table of one direction of the perturbation study (:func:`ppps.dkm.perturbation_study`): every ε
    of the study, so that the text (:func:`perturbation_text`) and the table cite the same values."""
    from ppps.book.record import table
    rows = [f"| ${epsilon_tex(r['eps'])}$ | {'self-motion + ' if r['positive_dimensional'] else ''}{r['count']} | "
            f"{real_roots(r)} | {scientific(max(r['conditions'])) if r['conditions'] else '–'} | "
            f"{scientific(np.abs(r['coefficients']).max())} |" for r in recs]
    return table(f"The direct kinematics as the inputs leave the self-motion in the direction {label}: assembly modes, "
                 "real roots of the DKM polynomial, conditioning and coefficient size.",
                 "| $\\varepsilon$ | modes | real roots of $D$ | largest condition number | largest coefficient of $D$ |\n"
                 "|---|---|---|---|---|\n" + "\n".join(rows))


def _direction_text(label: str, recs: list) -> str:
    finite = [max(r["conditions"]) for r in recs if not r["positive_dimensional"] and r["conditions"]]
    flagged = max([r["eps"] for r in recs if r["positive_dimensional"]], default=None)
    txt = f"In the direction {label}"
    if finite:
        lo, hi = min(finite), max(finite)
        if scientific(lo) == scientific(hi):
            txt += f" the largest condition number stays at {scientific(hi)}"
        elif hi < 1.5 * lo:  # the bounds, as the table prints them
            txt += f" the largest condition number stays between {scientific(lo)} and {scientific(hi)}"
        else:
            txt += f" the largest condition number grows from {scientific(lo)} to {scientific(hi)}"
    else:
        txt += " no isolated mode is found"
    return txt + (f"; the tolerance-based test reports a self-motion for $\\varepsilon\\le {epsilon_tex(flagged)}$ "
                  "although the exact solution set is finite there." if flagged is not None else
                  "; at none of the sampled $\\varepsilon>0$ does the solver report a self-motion.")


def perturbation_text(studies: dict, finite_counts, at_zero: dict) -> str:
    """The perturbation study in words, from the same records as its tables."""
    coef = float(np.abs(at_zero["coefficients"]).max())
    parts = [f"Wherever it reports no self-motion the solver finds {' or '.join(number_word(n) for n in finite_counts)} "
             "assembly modes."] + [_direction_text(label, recs) for label, recs in studies.items()]
    parts.append("At $\\varepsilon=0$ the largest numeric coefficient of the polynomial is " + scientific(coef)
                 + (", exactly zero: a polynomial-based solver meets the zero polynomial rather than missing the family."
                    if coef == 0 else ": rounding leaves a nonzero polynomial, whose roots show no trace of the family.")
                 + (" The closed-form solver reports the self-motion there." if at_zero["positive_dimensional"] else
                    " The closed-form solver does not report the self-motion there."))
    return " ".join(parts)


def numerical_miss_remark(studies: dict, finite_counts, at_zero: dict) -> str:
    """The remark on the paper's "numerical solvers may miss the self-motion", from the perturbation study.

    The growth of the condition number is :func:`ppps.dkm.condition_growth` of the direction where it grows
    most; the tolerance's reach is the largest ε at which the solver
    reports a self-motion; the last clause reads the polynomial at ε = 0.
    """
    from ppps.dkm import condition_growth
    growth = None
    for label, recs in studies.items():
        slope = condition_growth(recs)
        if slope is not None and slope > 0.5 and (growth is None or slope > growth[0]):
            growth = (slope, label)
    flagged = max([r["eps"] for recs in studies.values() for r in recs if r["positive_dimensional"]], default=None)
    coef = float(np.abs(at_zero["coefficients"]).max())
    parts = [f"Near the conditions the DKM has {' or '.join(number_word(n) for n in finite_counts)} isolated real "
             "solutions"]
    if growth:
        p = round(growth[0]) if abs(growth[0] - round(growth[0])) < 0.15 else round(growth[0], 1)
        power = "\\varepsilon" if p == 1 else f"\\varepsilon^{{{p}}}"
        found = re.search(r"\((\$.*\$)\)$", growth[1])
        where = found.group(1) if found else growth[1]
        parts[0] += (f", some ill-conditioned (the largest condition number grows like $1/{power}$ when "
                     f"{where})")
    parts[0] += ", and the roots of the polynomial show no trace of the family"
    if flagged is not None:
        parts.append("a tolerance-based test errs the other way and reports a self-motion for "
                     f"$\\varepsilon \\le {epsilon_tex(flagged)}$, where the exact solution set is finite")
    if coef == 0:
        parts.append("and at exactly representable inputs such as the home values the conditions hold exactly in "
                     "floating point, so a polynomial-based solver meets an identically zero polynomial rather than "
                     "missing the self-motion")
    return "Loosely worded: a numerical solver does not only miss the self-motion. " + "; ".join(parts) + "."


def map_text(slices: list, agree: int, n_agree: int, base_count: int) -> str:
    """The two solution maps in words: the share of each count, the scalar check, the common point."""
    n = len(slices[0]["u"])
    summary = []
    for name, s in zip(("left", "right"), slices):
        values, freq = np.unique(s["counts"], return_counts=True)
        summary.append(f"{name}: " + ", ".join(f"{'self-motion' if v == -1 else str(v) + ' modes'} on "
                                               f"{100 * f / s['counts'].size:.1f}%" for v, f in zip(values, freq)))
    return (f"Two ${n} \\times {n}$ grids. Share of the grid points by number of real modes — " + "; ".join(summary)
            + f". Vectorised and scalar solvers agree at {agree} of {n_agree} random grid points; at the slices' common "
            f"point the vectorised solver reports {'a self-motion' if base_count == -1 else str(base_count) + ' modes'}.")


def checks_list(checks: dict) -> str:
    """The page's checks as a Markdown list, each with holds or fails."""
    return "\n".join(f"- {k}: **{'holds' if v else 'fails'}**" for k, v in checks.items())


def summary_text(r: dict) -> str:
    """The chapter's summary from its results ``r`` (keys as assembled at the end of the notebook)."""
    kinds = sorted({BRANCH.get(c.branch, c.branch) for c in r["real_components"]})
    motions, deg = r["motions"], r["degenerate"]
    lines = [("For the paper's design" if r["print_applies"] else f"For the design {r['name']}")
             + f" the distance equations of Eq. (18) reduce to a polynomial $D$ of degree {r['degree']} in $\\rho_{{1x}}$ "
             f"whose roots are exactly the assembly modes' $\\rho_{{1x}}$; at equal heights it has degree "
             f"{r['quadratic_degree']} and does not depend on the common height.",
             "The closed-form solver reduces the DKM to $a\\cos\\varphi+b\\sin\\varphi=d$ on each of the two tilt branches, "
             "so there are at most four assembly modes"
             + (f", and equal heights make $a=b=0$ on the {' and '.join(deg)} branch." if deg else "."),
             "The actuated values with an infinite solution set form "
             + counted_of(r["n_components"], len(r["real_components"]), "component", "real")
             + (f" ({', '.join(kinds)})" if kinds else "") + ("; each requires" if r["n_components"] > 1 else "; it requires") + " concurrent passive axes.",
             f"At the home actuated values the solution set has {counted(r['n_families'], 'family', 'families')} "
             f"and {counted(r['n_isolated'], 'isolated mode')}" + ("; the home pose of Figure 1 is one of the isolated "
             "modes, so it does not lie on the self-motion." if r["home_isolated"] else "."), r["posture"]]
    if motions:
        lines.append(("Every real self-motion is" if all(m["cardanic"] for m in motions) else
                      f"{sum(m['cardanic'] for m in motions)} of the {len(motions)} real self-motions are")
                     + " a Cardanic motion of the platform's horizontal projection: a circle of radius "
                     + " or ".join(sorted({f'{m["r"]:.4f}' for m in motions})) + " rolling inside one of twice that "
                     "radius about the common point of the passive axes"
                     + (", proved exactly for the horizontal family." if r["horizontal"] else "."))
    sizes = list(map(str, r["finite_counts"]))
    sizes = ", ".join(sizes[:-1]) + " and " + sizes[-1] if len(sizes) > 1 else "".join(sizes)
    lines.append(f"Near a self-motion a numerical solver sees finite sets of {sizes} "
                 "modes and no trace of the family" + (", while its tolerance-based test reports a self-motion close to it."
                                                       if r["flagged"] else "."))
    if r["print_applies"]:
        lines.append(paper_closing(r))
    return " ".join(lines)


def paper_closing(r: dict) -> str:
    """The summary's sentence on the paper's claims, each part from this run's results ``r``: the three
    self-motion conditions (``same_ideal``), the Cardanic motion (``motions``), Eq. (19)
    (``eq19_constant``), and the two readings of "home" in Figure 2's caption (``n_families``: families
    at the home actuated values; ``home_isolated``: Figure 1's pose one of the isolated modes)."""
    conditions = "confirms its three conditions" if r["same_ideal"] else "does not confirm its three conditions"
    motions = r["motions"]
    cardanic = (" and the Cardanic motion" if motions and all(m["cardanic"] for m in motions) else
                ", not the Cardanic motion of every real self-motion")
    families = ("the moving platforms are assembly modes at the home actuated values of §2.2" if r["n_families"]
                else "no moving platform is an assembly mode at the home actuated values of §2.2")
    pose = (", but the home pose of Figure 1 is an isolated mode the motion never reaches" if r["home_isolated"]
            else ", and the home pose of Figure 1 is not one of the isolated modes")
    return (f"For the paper's design this {conditions}{cardanic}, shows that the quadratic of Eq. (19) is "
            f"${sp.latex(r['eq19_constant'])}$ times the derived one, and settles the caption of Figure 2 under both "
            f"readings of \"home\": {families}{pose}.")


def exact_family_intro(branch: str) -> str:
    """The sentence that introduces the exact family of a horizontal component."""
    return (f"The {branch} component consists of horizontal platforms, so its family can be solved exactly: on it "
            "(one $\\rho_{iy}$ eliminated by the concurrency condition, all heights $h$) the constraint equations are "
            f"solved with the orientation {family_orientation(branch)} (the platform turns by $2\\vartheta$ about $z$):")


#: The fixed words of the verdicts against the print (paper's design only): reason and remark by item id.
PRINTED = {
    "eq-18": dict(reason="Each squared distance condition reduces to zero modulo the unit norm once the joints are "
                         "written as functions of the pose."),
    "claim-quadratic-vanishes": dict(reason="Every coefficient is $\\Sigma^2$ times a cofactor, so all vanish on $\\Sigma = 0$."),
    "claim-self-motion-conditions": dict(
        reason="One component, whose reduced Groebner basis equals that of the three printed conditions."),
    "claim-home-infinite": dict(
        reason="At $\\rho_{iy}=\\rho_{iz}=0$ the exact solution set contains a one-parameter family of flipped platforms."),
    "claim-concurrent-axes": dict(
        reason="The concurrency condition is a nonzero multiple of $\\rho_{1y}+\\rho_{2y}+\\rho_{3y}$ and a "
               "generator of the self-motion component."),
    "fig-2": dict(
        reason="The paper's source has no image for Figure 2; it is regenerated: the postures are drawn from the computed family at the "
               "home actuated values $\\rho_{iy}=\\rho_{iz}=0$ of §2.2, where the flipped platforms ($q_1=q_4=0$) "
               "are assembly modes, and they match the caption's Cardanic motion."),
    "claim-numerical-miss": dict(
        reason="Just off the conditions the exact solution sets are finite, and the roots of the polynomial show no "
               "trace of the family."),
}


def quartic_reason(P, lead, roots: dict) -> str:
    """Why the degree-four claim holds: the polynomial's degree, its roots against the modes, its leading coefficient."""
    lc = sp.factor(lead)
    return (f"The eliminated polynomial has degree {P.degree()} in $\\rho_{{1x}}$, with no extraneous factor, and its "
            f"roots are the modes' $\\rho_{{1x}}$ in {'all ' if roots['matched'] == roots['four_mode_cases'] else ''}"
            f"{roots['matched']} of the {roots['four_mode_cases']} random cases with four real modes; its "
            f"leading coefficient, ${sp.latex(lc)}$, vanishes at equal heights, where the quartic degenerates as the "
            "paper says.")


def cardanic_reason(exact: dict) -> str:
    """Why the Cardanic claim holds: the exact radii of the family's circles (:func:`ppps.selfmotion.exact_cardanic_motion`)."""
    g = exact["geometry"]
    r = sp.sqrt(g["centre_radius2"])
    return (f"Exactly on the {exact['kind']} family the centroid moves on the circle of radius $r = {sp.latex(r)}$ about "
            f"$O$; the instantaneous centre stays at ${sp.latex(sp.sqrt(g['fixed_centrode_radius2']))}$ from $O$ and "
            f"at ${sp.latex(sp.sqrt(g['moving_centrode_radius2']))}$ from the centroid in the platform, and the "
            f"platform's circumradius is ${sp.latex(sp.sqrt(g['circumradius2']))}$.")


def cardanic_derived(exact: dict) -> str:
    """The Cardanic identities as one line of LaTeX, with the family's radius."""
    r = sp.sqrt(exact["geometry"]["centre_radius2"])
    return rf"|G-O|=r,\ |I-O|=2r,\ |\mathbf R^T(I-\mathbf P)-\mathbf V_G|=r,\ r={sp.latex(r)}"


def concurrent_axes_remark(axes: dict) -> str:
    """The remark on the paper's concurrency sentence, with the angles between this design's axes."""
    directed = sorted({int(a) if float(a).is_integer() else float(a) for a in axes["directed"]})
    lines = sorted({int(a) if float(a).is_integer() else float(a) for a in axes["lines"]})
    angle = " and ".join(f"{a}°" for a in directed)
    return ("Loosely worded: concurrency is necessary but not sufficient (the heights must also be equal), and the "
            f"angle $2\\pi/3$ is the directed angle between the axes' directions (here {angle}), a property of the "
            "design that holds for every input; as lines they meet at " + " and ".join(f"{a}°" for a in lines)
            + ". The axes meet in one point exactly when $\\rho_{1y}+\\rho_{2y}+\\rho_{3y} = 0$, and only the flipped "
            "platform moves (the upright assembly modes with the same inputs are isolated)")


def fig2_remark(home: dict) -> str:
    """The remark on Figure 2's "home", from the exact solution set at the home actuated values
    (:func:`ppps.selfmotion.home_solution_set`): Figure 1's pose, the other isolated modes, the family's equations."""
    from ppps import symbols as S
    from .orientations import orientation_name
    q_names = ("q1", "q2", "q3", "q4")
    pose = next((m["exact"] for m in home["isolated"] if m["is_home"]), home["home_pose"])
    others = [orientation_name(tuple(m["exact"][k] for k in q_names)) for m in home["isolated"] if not m["is_home"]]
    flipped = [f for f in home["families"] if f["r33"] and all(abs(r + 1) < 1e-9 for r in f["r33"])]
    family = (", apart from the family of flipped platforms $"
              + r",\ ".join(sp.latex(b) + " = 0" for b in flipped[0]["basis"] if not b.free_symbols & {S.x, S.y, S.z})
              + "$ that Figure 2 shows" if flipped else "")
    others_text = ("" if not others else f" (so is the mode whose orientation is {others[0]})" if len(others) == 1
                   else " (so are the modes whose orientations are " + ", ".join(others[:-1]) + " and " + others[-1] + ")")
    isolated = ("an isolated assembly mode" + others_text if home["home_isolated"] else "not an isolated assembly mode")
    return ("The paper uses \"home\" for two things: the pose of Figure 1 ($x = " + sp.latex(pose["x"])
            + ",\\ q = (" + ", ".join(sp.latex(pose[k]) for k in q_names) + ")$) and the actuated values "
            "$\\rho_{iy}=\\rho_{iz}=0$ of §2.2; Figure 2's motion starts from the second, not from the first. At those "
            f"actuated values the upright pose of Figure 1 is {isolated}{family}.")


def eq19_reason(comparison) -> str:
    """Why Eq. (19) gets its verdict: the constant between the printed and the derived quadratic."""
    if comparison.verdict == "up to normalisation":
        return f"The printed quadratic is ${sp.latex(comparison.constant)}$ times the derived one."
    return "The printed quadratic equals the derived one."


def equal_heights_reason(height_free: bool) -> str:
    """Why the equal-heights remark gets its verdict."""
    if height_free:
        return ("The polynomial at a common height $h$ minus the one at zero heights reduces to zero, so at the home "
                "values $\\rho_{iy} = 0$, where the paper makes the statement, every common height gives the same "
                "polynomial and an infinite solution set, the platform raised by that height.")
    return "The polynomial at a common height $h$ differs from the one at zero heights."


def eq19_display(comparison, cofactors) -> tuple:
    """The comparison with the printed Eq. (19) and the cofactors of Σ², as Markdown and a displayed formula."""
    from IPython.display import Markdown, Math
    text = (f"Against the printed Eq. (19): **{comparison.verdict}**"
            + (f", printed $= {sp.latex(comparison.constant)}\\times$ derived" if comparison.constant not in (None, 1) else "")
            + ". The cofactors of $\\Sigma^2$, $\\Sigma=\\rho_{1y}+\\rho_{2y}+\\rho_{3y}$, are")
    powers = {0: r"\rho_{1x}^{2}", 1: r"\rho_{1x}"}  # a first power is written without its exponent
    rows = [rf"&\text{{of }} {powers[n]}: && {sp.latex(c)}" if n < 2 else rf"&\text{{constant}}: && {sp.latex(c)}"
            for n, c in enumerate(cofactors)]
    return Markdown(text), Math(r"\begin{aligned}" + r" \\ ".join(rows) + r"\end{aligned}")


def equation(lhs: str, expr, K, rhs: str = "0"):
    """``lhs = expr = rhs`` as a displayed formula, its terms broken over lines no wider than the text column."""
    from IPython.display import Math
    gens = sorted(sp.expand(expr).free_symbols - {K.generator}, key=str)
    return Math(typeset.break_sum(f"{lhs} =" if lhs else "", expr, f"= {rhs}", gens=gens if not K.radicals else None))


# ---------------------------------------------------------------------------
# The page's checks: each function returns the messages of the checks that fail (empty when all hold)
# ---------------------------------------------------------------------------
def quartic_failures(P, roots: dict, n: int) -> list:
    """The checks of the DKM polynomial (:func:`ppps.dkm.quartic_root_check`): degree four, every random pose
    recovered, D zero at each pose's rho_1x, the four roots the four modes', a leading coefficient away from 0."""
    return [m for ok, m in [
        (P.degree() == 4, f"DKM polynomial of degree {P.degree()}, expected 4"),
        (roots["recovered"] == n, f"the DKM recovered only {roots['recovered']}/{n} random poses"),
        (roots["vanish"] < 1e-9, f"the DKM polynomial does not vanish at a pose's rho1x: {roots['vanish']:.3e}"),
        (roots["matched"] == roots["four_mode_cases"],
         f"four roots matched the four modes in {roots['matched']}/{roots['four_mode_cases']} cases"),
        (roots["lc_min"] > 1e-8, f"leading coefficient nearly zero at a random pose: {roots['lc_min']:.3e}")] if not ok]


def component_failures(checks: list, conditions) -> list:
    """The checks of each self-motion component (:func:`ppps.selfmotion.check_component`)."""
    out = []
    for k, (ch, c) in enumerate(zip(checks, conditions), start=1):
        if not ch["independent"]:
            out.append(f"component {k}: generators not independent linear equations: {c.generators}")
        if not ch["vanishes"]:
            out.append(f"component {k}: the DKM polynomial does not vanish on it (size {ch['size']:.3e})")
        if ch["real"] and ch["on"] != ch["n"]:
            out.append(f"component {k}: only {ch['on']}/{ch['n']} points on it have an infinite fibre")
        if ch["real"] and ch["off"] != ch["off_total"]:
            out.append(f"component {k}: {ch['off_total'] - ch['off']} points off it still have an infinite fibre")
        if ch["needed"] is not None and not all(ch["needed"]):
            out.append(f"component {k}: a generator is not needed: {ch['needed']}")
    return out


def home_failures(home: dict) -> list:
    """The exact and the numeric solution sets at the home values must agree (:func:`ppps.selfmotion.home_solution_set`)."""
    sol, fams, iso = home["numeric"], home["families"], home["isolated"]
    return [m for ok, m in [
        (sol.positive_dimensional == bool(fams),
         f"numeric solver positive-dimensional {sol.positive_dimensional}, exact families {len(fams)}"),
        (len(iso) == len(sol.poses), f"exact isolated modes {len(iso)}, numeric {len(sol.poses)}"),
        (len(sol.families) == len(fams), f"numeric families {len(sol.families)}, exact {len(fams)}")] if not ok]


def perturbation_failures(studies: dict, finite_counts, at_zero: dict) -> list:
    """The perturbation study's checks: the self-motion found at its base point, at most four isolated modes,
    no self-motion reported at the largest ε."""
    out = [] if at_zero["positive_dimensional"] else ["the solver misses the self-motion at its own base point"]
    if not all(c <= 4 for c in finite_counts):
        out.append(f"more than four isolated modes: {finite_counts}")
    out += [f"{label}: a self-motion reported at eps = {recs[0]['eps']}" for label, recs in studies.items()
            if recs[0]["positive_dimensional"]]
    return out


def map_failures(slices: list, n: int, agree: int, n_agree: int, on_self_motion: bool, base_count: int) -> list:
    """The maps' checks: grid shape, vectorised against scalar solver, the base point a self-motion when it
    should be, counts within -1..4."""
    values = set(np.unique(slices[0]["counts"])) | set(np.unique(slices[1]["counts"]))
    return [m for ok, m in [
        (slices[0]["counts"].shape == (n, n) and n >= 20, f"grid shape {slices[0]['counts'].shape}"),
        (agree == n_agree, f"vectorised and scalar solvers disagree at {n_agree - agree} of {n_agree} grid points"),
        (not on_self_motion or base_count == -1, f"the base point of the slices is not a self-motion: {base_count}"),
        (values <= {-1, 0, 1, 2, 3, 4}, f"a count outside -1..4: {sorted(values)}")] if not ok]


def distance_failures(check: dict) -> list:
    """The checks of Eq. (18) (:func:`ppps.dkm.distance_equation_check`)."""
    return [m for ok, m in [
        (all(r == 0 for r in check["remainders"]), f"distance equations not identities modulo |q| = 1: {check['remainders']}"),
        (check["residual"] < 1e-12, f"distance residual after inverse kinematics {check['residual']:.3e}"),
        (check["monic"], "a distance equation is not monic in a passive joint")] if not ok]


def height_failures(quad: dict, branches: dict, horizontal) -> list:
    """Equal heights: D free of the common height, zero on concurrency exactly when a horizontal component
    exists, a degenerate branch exactly then, and the leading coefficient zero exactly then."""
    return [m for ok, m in [
        (quad["height_free"], "the DKM polynomial depends on a common height"),
        (quad["vanishes_on_concurrency"] == (horizontal is not None),
         f"polynomial at equal heights and d = 0 vanishes: {quad['vanishes_on_concurrency']}, horizontal component: {horizontal}"),
        (len(branches["degenerate"]) == (horizontal is not None),
         f"degenerate horizontal branches {branches}, horizontal component {horizontal}"),
        ((quad["leading_at_common_height"] == 0) == bool(branches["degenerate"]),
         f"leading coefficient of D at equal heights {quad['leading_at_common_height']}, degenerate branches {branches}")]
        if not ok]


def motion_failures(motions: list, exact, horizontal) -> list:
    """The motions' checks: the sampled modes reproduce the actuated values and keep their vertices on the axes;
    a horizontal component's family is exactly Cardanic, with the measured radius."""
    out = [f"component {m['k']}: family poses miss the actuated values by {m['ik']:.3e}" for m in motions if m["ik"] >= 1e-9]
    out += [f"component {m['k']}: vertices leave their axes by {m['dev']['n_i.(C_i - O)']:.3e}"
            for m in motions if m["dev"]["n_i.(C_i - O)"] >= 1e-9]
    if exact is not None:
        rc2 = float(exact["geometry"]["circumradius2"])
        if not exact["holds"]:
            out.append(f"exact Cardanic geometry fails: residuals {exact['residuals']}, {exact['geometry']}")
        out += [f"numeric rolling radius {m['r']} vs exact {rc2}" for m in motions
                if m["component"] == horizontal and abs(m["r"] ** 2 - rc2) >= 1e-8]
    return out


def components_markdown(conditions, K, union, actuated) -> str:
    """Every self-motion component with its generators, the named square roots, and the count in words."""
    from ppps.selfmotion import _substitute
    def r33(c):
        t = c.tilt[2]
        return float(K.numeric(_substitute(t, dict(c.constants)))) if c.real and t is not None else None
    constants = {name: value for c in conditions for name, value in c.constants}
    parts = [component_heading(k, c, r33(c)) for k, c in enumerate(conditions, start=1)]
    if constants:
        parts += ["with the named square roots (outside the design's field; the components come in conjugate pairs):"]
        parts += [math_block(sp.latex(n) + " = " + sp.latex(v)) for n, v in constants.items()]
    return "\n\n".join(parts + [components_text(conditions, union, actuated)])


def fig2_text(component, at_home: bool, actuated: dict, home_drawn: bool) -> str:
    """Where the postures of Figure 2 come from."""
    if component is None:
        return "The design has no real self-motion; the figure shows the home pose only."
    values = r",\ ".join(f"\\rho_{{{a[3:]}}}={v:.3f}" for a, v in actuated.items())
    return (f"The postures are those of component 1 ({BRANCH.get(component.branch, component.branch)}) at "
            + ("the home actuated values" if at_home else f"the actuated values ${values}$")
            + ("; the dashed black triangle is the home pose of Figure 1, an isolated assembly mode at the same actuated "
               "values." if home_drawn else "."))


def map_panels(slices: list) -> list:
    """The panels of the solution map figure (:func:`ppps.figures.solution_map_figure`) from the slices."""
    return [dict(u=s["u"], v=s["v"], counts=s["counts"], locus=s["locus"], title="others fixed",
                 xlabel=rf"$\rho_{{{s['names'][0][3:]}}}$", ylabel=rf"$\rho_{{{s['names'][1][3:]}}}$") for s in slices]


def page_checks(dist_check, P, roots, quad, component_checks, home, in_every, motions, agree, n_agree) -> dict:
    """The summary of the page's checks, each a sentence and whether it holds."""
    sol, fams = home["numeric"], home["families"]
    return {
        "distance equations hold modulo $|q|^2 = 1$ (Eq. (18))": all(r == 0 for r in dist_check["remainders"]),
        "DKM polynomial of degree 4, recovers random poses, no extraneous factor":
            P.degree() == 4 and roots["recovered"] == roots["n"] and roots["matched"] == roots["four_mode_cases"],
        "equal heights: polynomial independent of the common height": quad["height_free"],
        "each real self-motion component: infinite fibre on it, finite just off it":
            all(ch["on"] == ch["n"] and ch["off"] == ch["off_total"] for ch in component_checks if ch["real"]),
        "the DKM polynomial vanishes on every component": all(ch["vanishes"] for ch in component_checks),
        "home values: exact and numeric solution sets agree":
            len(home["isolated"]) == len(sol.poses) and sol.positive_dimensional == bool(fams),
        "concurrency is a condition of every component": in_every,
        "family poses reproduce the actuated values; vertices stay on the axes":
            all(m["ik"] < 1e-9 and m["dev"]["n_i.(C_i - O)"] < 1e-9 for m in motions),
        "vectorised map agrees with the scalar solver": agree == n_agree,
    }


def exact_family_text(exact, horizontal, c_t, s_t) -> str:
    """The exact family of the horizontal component (:func:`ppps.selfmotion.exact_cardanic_motion`), or why
    there is none."""
    if exact is None:
        return ("No real component of this design consists of horizontal platforms, so the families are only "
                "known numerically (above).")
    return "\n\n".join([exact_family_intro(horizontal.branch), cardanic_text(exact, c_t, s_t), cardanic_read_off(exact)])


def perturbation_directions(j: int) -> dict:
    """The three directions of the perturbation study, by their labels: the heights (rho_1z), the concurrency
    (rho_jy, j a leg whose lambda_j is not zero) and a mix of both."""
    return {r"heights ($\rho_{1z}=\varepsilon$)": {"rho1z": 1.0},
            rf"concurrency ($\rho_{{{j}y}}=\varepsilon$)": {f"rho{j}y": 1.0},
            rf"mixed ($\rho_{{1z}}=\varepsilon,\ \rho_{{2z}}=-\varepsilon/2,\ \rho_{{{j}y}}=0.3\varepsilon$)":
                {"rho1z": 1.0, "rho2z": -0.5, f"rho{j}y": 0.3}}
