"""The wording of chapter 2, the direct kinematics and the self-motion: sentences made from its computed results."""
from __future__ import annotations

import numpy as np
import sympy as sp

from ppps import typeset
from ppps.book.atlas_records import counted, counted_of, number_word, scientific

__all__ = ["design_sentence", "distance_text", "quartic_text", "equal_heights_text", "branches_text",
           "component_heading", "components_text", "component_table", "home_pieces", "home_text", "axes_text",
           "posture_text", "motion_table", "motion_text", "family_orientation", "cardanic_text",
           "perturbation_table", "perturbation_text", "map_text", "checks_list", "summary_text", "BRANCH",
           "yes", "tex_or_size", "orientation", "design_name", "roots_text", "math_block", "cardanic_read_off", "exact_family_intro"]

#: the tilt branches of the self-motion components in words
BRANCH = {"flipped": "flipped horizontal platforms ($R_{33}=-1$)", "upright": "upright horizontal platforms ($R_{33}=1$)",
          "tilted": "tilted platforms", "vertical": "vertical platforms ($R_{33}=0$)", "any tilt": "any tilt",
          "no real tilt": "no real tilt"}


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
            + f" modulo the unit norm; at {n} random poses the largest residual after inverse kinematics is "
            f"{scientific(check['residual'])}. "
            + ("Each equation is a monic quadratic in every passive joint it contains." if check["monic"] else
               "Not every equation is monic in its passive joints."))


def quartic_text(P, lead, K) -> str:
    """The DKM polynomial's degree, its terms per coefficient and its leading coefficient."""
    coeffs = P.all_coeffs()
    n_terms = [len(sp.Add.make_args(sp.expand(c))) for c in coeffs]
    lead_vars = ", ".join(sp.latex(v) for v in sorted(coeffs[0].free_symbols - {K.generator}, key=str))
    return (f"Degree of $D$ in $\\rho_{{1x}}$: {P.degree()}; terms per coefficient (highest degree first): "
            f"{', '.join(map(str, n_terms))}, {sum(n_terms)} in all. The leading coefficient depends only on "
            f"${lead_vars}$ and is " + tex_or_size(lead, 400) + ".")


def roots_text(check: dict) -> str:
    """What the round trip through the solver found (:func:`ppps.dkm.quartic_root_check`)."""
    n = check["n"]
    return (f"The solver recovers {check['recovered']} of {n} random poses among its assembly modes. "
            f"At each pose the polynomial, divided by its largest coefficient, is at most {scientific(check['vanish'])} "
            f"at the pose's $\\rho_{{1x}}$. Four real assembly modes occurred at {check['four_mode_cases']} of the {n} "
            f"poses; in {check['matched']} of them the polynomial divided by its leading coefficient equals "
            "$\\prod_k(\\rho_{1x}-\\rho_{1x}^{(k)})$ over the four modes $k$ (its four roots are exactly the modes' "
            f"$\\rho_{{1x}}$). Smallest absolute value of the leading coefficient over the sample: "
            f"{scientific(check['lc_min'], 2)}, so the degree is four at generic inputs.")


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
    return (f"There {'are' if n != 1 else 'is'} {n} component{'s' if n != 1 else ''}, {len(real)} with real points and "
            f"{n - len(real)} without. " + made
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
    out = {}
    for o in kinds:
        out[o] = out.get(o, 0) + 1
    return ", ".join(f"{n} {o}" for o, n in out.items())


def home_text(home: dict, rows) -> str:
    """The home solution set in words: families, isolated modes, the numeric solver, Figure 1's pose."""
    fams, iso, sol = home["families"], [r for r in rows if r[0] == "isolated"], home["numeric"]
    agree = sol.positive_dimensional == bool(fams) and len(sol.poses) == len(iso)
    nf = len(sol.families)
    return (f"At the home actuated values the solution set has {len(fams)} one-parameter famil{'y' if len(fams) == 1 else 'ies'}"
            + (f" ({_count_of(orientation(c['r33'][0]) if c['r33'] else 'varying' for c in fams)})" if fams else "")
            + f" and {len(iso)} isolated real assembly mode{'s' if len(iso) != 1 else ''}"
            + (f" ({_count_of(r[2] for r in iso)})" if iso else "") + ". "
            + ("The numeric solver agrees: " if agree else "The numeric solver finds ")
            + f"{nf} famil{'y' if nf == 1 else 'ies'} and {len(sol.poses)} isolated poses. The home pose of Figure 1 "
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
            + ("there the DKM has isolated modes as well as a family, " if fams and iso else "")
            + ("the fibre there is finite, " if not fams else "")
            + "so concurrent axes are necessary for a self-motion but not sufficient.")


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
    return text + (" Figure 1's pose is on the same side, $R_{33} > 0$: by the aspects of "
                   "{doc}`03-parallel-singularities`, a robot assembled as in Figure 1 can reach the self-motion along "
                   "a path that crosses no parallel singularity before it arrives.")


_MOTION_ROWS = ("platforms", "moving centrode radius $r$", "fixed centrode radius", "distance of the fixed centre from $O$",
                "worst circle fit", "largest distance of a vertex from its axis", "inverse kinematics error", "Cardanic")


def motion_table(motions: list):
    """The table of the measured planar motions (:func:`ppps.selfmotion.measured_motions`)."""
    from ppps.book.record import table
    cols = [[m["component"].branch, f"${m['r']:.6f}$", f"${m['R']:.6f}$", scientific(m["dev"]["|centre - O|"]),
             scientific(max(m["dev"]["fixed centrode fit"], m["dev"]["moving centrode fit"])),
             scientific(m["dev"]["n_i.(C_i - O)"]), scientific(m["ik"]), yes(m["cardanic"])] for m in motions]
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
             "Every vertex stays on its axis: $n_i\\cdot(C_i-O)$ "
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


def perturbation_table(label: str, recs: list, real_roots):
    """The table of one direction of the perturbation study (:func:`ppps.dkm.perturbation_study`): every ε
    of the study, so that the text (:func:`perturbation_text`) and the table cite the same values."""
    from ppps.book.record import table
    rows = [f"| {scientific(r['eps'], 0)} | {'self-motion + ' if r['positive_dimensional'] else ''}{r['count']} | "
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
        txt += (f" the largest condition number stays near {scientific(hi)}" if hi < 1.5 * lo else
                f" the largest condition number grows from {scientific(lo)} to {scientific(hi)}")
    else:
        txt += " no isolated mode is found"
    return txt + (f"; the tolerance-based test reports a self-motion for $\\varepsilon\\le {typeset.sci(flagged, 0)}$ "
                  "although the exact solution set is finite there." if flagged is not None else
                  "; the solver never reports a self-motion for $\\varepsilon>0$.")


def perturbation_text(studies: dict, finite_counts, at_zero: dict) -> str:
    """The perturbation study in words, from the same records as its tables."""
    coef = float(np.abs(at_zero["coefficients"]).max())
    parts = [f"Off the self-motion the solver finds {' or '.join(number_word(n) for n in finite_counts)} assembly "
             "modes at each actuation tried."] + [_direction_text(label, recs) for label, recs in studies.items()]
    parts.append("At $\\varepsilon=0$ the largest numeric coefficient of the polynomial is " + scientific(coef)
                 + (", exactly zero: a polynomial-based solver meets the zero polynomial rather than missing the family."
                    if coef == 0 else ": rounding leaves a nonzero polynomial, whose roots show no trace of the family.")
                 + (" The closed-form solver reports the self-motion there." if at_zero["positive_dimensional"] else
                    " The closed-form solver does not report the self-motion there."))
    return " ".join(parts)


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
             + (f" ({', '.join(kinds)})" if kinds else "") + "; each requires concurrent passive axes.",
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
    lines.append(f"Near a self-motion a numerical solver sees finite sets of {', '.join(map(str, r['finite_counts']))} "
                 "modes and no trace of the family" + (", while its tolerance-based test reports a self-motion close to it."
                                                       if r["flagged"] else "."))
    if r["print_applies"]:
        lines.append("For the paper's design this confirms its three conditions and the Cardanic motion, shows that the "
                     f"quadratic of Eq. (19) is ${sp.latex(r['eq19_constant'])}$ times the derived one, and settles the "
                     "caption of Figure 2 under both readings of \"home\": the moving platforms are assembly modes at the "
                     "home actuated values of §2.2, but the home pose of Figure 1 is an isolated mode the motion never reaches.")
    return " ".join(lines)


def exact_family_intro(branch: str) -> str:
    """The sentence that introduces the exact family of a horizontal component."""
    return (f"The {branch} component consists of horizontal platforms, so its family can be solved exactly: on it "
            "(one $\\rho_{iy}$ eliminated by the concurrency condition, all heights $h$) the constraint equations are "
            f"solved with the orientation {family_orientation(branch)} (the platform turns by $2\\vartheta$ about $z$):")
