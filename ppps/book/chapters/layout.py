"""The wording of the atlas's profile of one layout: sentences made from its computed results.

Each function takes what :func:`ppps.atlas.layout_profile` (and the checks of the profile page)
computed and returns Markdown or LaTeX for the page ``notebooks/05-layout.ipynb``; the template
displays or glues it.  Counts are written with :func:`ppps.book.atlas_records.counted`, values
with ``ppps.book.atlas_records.shown_value`` and :func:`ppps.book.atlas_records.scientific`.
"""
from __future__ import annotations

import sympy as sp

from ppps.atlas_figures import latex_rows
from ppps.atlas import tilt_words
from ppps.book.atlas_records import counted, counted_of, fitted_ratio, number_text, scientific, shown_value

__all__ = ["degree_list", "opening", "design_line", "home_sentence", "component_heading", "component_equations",
           "constants_sentence", "motion_sentence", "gaps_text", "mechanism_sentence", "det_A_formulas",
           "singularity_sentence", "aspects_sentence", "border_sentence", "sharing_sentence",
           "det_check_sentence", "canonical_check_sentence", "aspects_check_sentence", "group_name",
           "rotation_sentence", "summary", "components_in_all", "borders_text"]


def degree_list(angles) -> str:
    """Angles in degrees as a list of inline math, ``$0$, $120$, $-120$``.

    >>> degree_list((0, 120, -120))
    '$0$, $120$, $-120$'
    """
    return ", ".join(f"${sp.latex(sp.nsimplify(a))}$" for a in angles)


def opening(description: str, reference: str) -> str:
    """The run's description, with its reference cited when it has one.

    >>> opening(" A base. ", "chablat2018selfmotion")
    'A base. Reference: {cite}`chablat2018selfmotion`.'
    """
    text = description.strip()
    return text + (f" Reference: {{cite}}`{reference}`." if reference else "")


def design_line(design) -> str:
    """The leg angles, the edge and the design's number field (with its constant gamma_N in words)."""
    K = design.field
    field = "." if K.radicals else (f", its numbers written as polynomials in the design constant "
                                    f"${K.latex_definition()}$.")
    return (f"Leg frames at {degree_list(design.leg_angles_deg)} degrees, platform edge ${sp.latex(design.edge)}$; "
            f"the design's number field has degree {K.degree}{field}")


def home_sentence(profile) -> str:
    """The DKM degree and the assembly modes at the home actuation (or its self-motion families)."""
    if profile.home_self_motion:
        home = (f"The home actuation lies on a self-motion: the direct kinematics has "
                f"{counted(profile.home_families, 'one-parameter family', 'one-parameter families')} of assembly modes "
                f"there, and {counted(profile.home_isolated_modes, 'isolated real assembly mode')} beside them.")
    else:
        home = (f"The home actuation is not on a self-motion: it has "
                f"{counted(profile.home_isolated_modes, 'real assembly mode')}.")
    return f"The DKM polynomial has degree {profile.dkm_degree} in $\\rho_{{1x}}$. " + home


def component_heading(n: int, c) -> str:
    """``**Component n** (dimension d in the six actuated joints; real, platform flipped):``."""
    return (f"**Component {n}** (dimension {c.dimension} in the six actuated joints; "
            + (f"real, platform {c.branch}):" if c.real else "no real point):"))


def component_equations(c, comp) -> str:
    """The component's generators, one ``0 = ...`` a line (with its named constants where it has them)."""
    gens = comp.generators if comp.constants else c.generators
    return r"\begin{aligned}" + r"\\ ".join(f"0 &= {latex_rows(g)}" for g in gens) + r"\end{aligned}"


#: what each named constant of :attr:`ppps.selfmotion.SelfMotionComponent.constants` is, in words
CONSTANT_WORDS = {
    "delta": "the square root of the discriminant of the quadratic equation whose roots are the values of $R_{32}^2$ "
             "on the tilts where the platform can have a self-motion",
    "xi_+": (r"the square root of that quadratic's root taken with $+\delta$, so that "
             r"$R_{32} = \pm\xi_{+}$ on this component's tilt"),
    "xi_-": (r"the square root of that quadratic's root taken with $-\delta$, so that "
             r"$R_{32} = \pm\xi_{-}$ on this component's tilt"),
}


def constants_sentence(comp, defined=()) -> str:
    r"""The definitions of the named constants of a component's equations, in words, leaving out those
    ``defined`` already on the page (as ``(symbol, value)`` pairs); ``""`` when nothing is left.

    >>> from types import SimpleNamespace
    >>> comp = SimpleNamespace(constants=((sp.Symbol("delta"), sp.sqrt(5)),))
    >>> constants_sentence(comp)[:44], constants_sentence(comp, defined=set(comp.constants))
    ('where $\\delta = \\sqrt{5}$ is the square root', '')
    """
    parts = [f"${sp.latex(k)} = {sp.latex(v)}$ is " + CONSTANT_WORDS.get(str(k), "a constant of the design's field")
             for k, v in comp.constants if (k, v) not in defined]
    if not parts:
        return ""
    return "where " + "; and ".join(parts) + " ($R_{32}$ the $(3, 2)$ entry of the rotation matrix)."


def motion_sentence(c) -> str:
    """The tilt and the motion along a real component, with the sampled family's agreement."""
    ev = c.motion_evidence
    return (f"Tilt along the motion: $R_{{33}} = {shown_value(c.r33)}$: {tilt_words(c.r33)}. Motion: "
            f"*{c.motion}*, as every real self-motion is ({{ref}}`proved <atlas-laws>`): a circle of radius "
            f"{ev['moving_radius']:.4f} rolls inside one of radius {ev['fixed_radius']:.4f}. A family sampled "
            f"here agrees (fitted radius {ev['sampled_moving_radius']:.4f}, ratio {fitted_ratio(ev['sampled_ratio'])}).")


def gaps_text(mech) -> str:
    """The mechanism's three gaps, ``60°, 60°, 60°``."""
    return ", ".join(f"{number_text(float(g))}°" for g in mech.gaps)


def mechanism_sentence(mech, canon_r33: float, real_r33: list) -> str:
    """The gaps, the operation to the canonical design, its effect on the tilt and the design's symmetries."""
    op = mech.to_canonical
    text = (f"The gaps are {gaps_text(mech)}. The operation *{op.describe()}* takes this design to the canonical one, "
            f"legs at {degree_list(mech.canonical.leg_angles_deg)} degrees with edge 1. ")
    if real_r33:
        text += (f"It {'keeps' if op.chi == 1 else 'changes'} the sign of $R_{{33}}$: its sign $\\chi = {op.chi}$ "
                 "($\\chi = 1$ when an operation keeps the platform's frame the right way up, $-1$ when it turns it "
                 f"over) multiplies $R_{{33}}$, and the canonical design's real self-motions have "
                 f"$R_{{33}} = {shown_value(canon_r33)}$, this design's ${shown_value(real_r33[0])}$. Only "
                 "$|R_{33}|$ belongs to the mechanism; its sign says how the legs are numbered and which way is up. ")
    if not mech.symmetries:
        return text + ("No operation maps this design onto itself except the identity and the half-turn about the "
                       "vertical with every passive axis reversed, which every layout has: its gaps are all different.")
    turns_over = any(s.chi == -1 for s in mech.symmetries)
    return text + ("Besides the half-turn about the vertical with every passive axis reversed, which every layout has, "
                   "this design is mapped onto itself by: " + "; ".join(f"*{s.describe()}*" for s in mech.symmetries)
                   + "." + (" Some of these turn the platform's frame over ($\\chi = -1$), which forces "
                            "$R_{33} = -R_{33} = 0$." if turns_over else ""))


def det_A_formulas(profile) -> list:
    """LaTeX of det A as its constant times named factors f_i (as chapter 3 names them), the factors, then each surface with its type."""
    names = [f"f_{{{i}}}" for i in range(1, len(profile.factors) + 1)]
    product = r" \, ".join(n + (f"^{{{m}}}" if m > 1 else "") for n, (_, m) in zip(names, profile.factors))
    constant = sp.latex(profile.det_constant)
    if profile.det_constant.is_Add:
        constant = r"\left(" + constant + r"\right)"
    shown = [r"\det \mathbf{A} = " + constant + r"\, " + product,
             r"\begin{aligned}" + r"\\ ".join(f"{n} &= {latex_rows(f, per_row=4)}"
                                              for n, (f, _) in zip(names, profile.factors)) + r"\end{aligned}"]
    return shown + [r"\begin{aligned}&\text{" + s.type + r":}\\ &" + latex_rows(s.surface, per_row=3) + r" = 0\end{aligned}"
                    for s in profile.surfaces]


def singularity_sentence(profile) -> str:
    """How many factors and surfaces, and whether the unrotated platform (the orientation of the home pose,
    whatever the actuated values are there for this design) is a parallel singularity."""
    return (f"{counted(len(profile.factors), 'factor').capitalize()} and {counted(len(profile.surfaces), 'surface')} "
            "after eliminating $q_1$. The unrotated platform, $q = (1, 0, 0, 0)$ (the orientation of Figure 1's pose), "
            + ("**is** a parallel singularity" if profile.home_singular else "is not a parallel singularity")
            + ", at every position, since $\\det\\mathbf A$ depends on the orientation only.")


def aspects_sentence(asp) -> str:
    """The aspects, each with its sign pattern and which way the platform faces."""
    return (f"This design has {counted(asp.count, 'aspect')}, by the signs of $R_{{33}}$ and $\\det\\mathbf{{A}}$: "
            + "; ".join(f"{a.index}: ${a.latex()}$ ({a.side})" for a in asp.aspects) + ".")


def border_sentence(s_, same=()) -> str:
    """Which aspects a self-motion borders (and the self-motions ``same`` with it), and from which assembly
    it is reached: one sentence for self-motions that share their tilt and their aspects."""
    numbers = [s_.component] + [o.component for o in same]
    who = (f"Self-motion {numbers[0]}" if len(numbers) == 1 else
           "Self-motions " + ", ".join(map(str, numbers[:-1])) + f" and {numbers[-1]}")
    verb = "borders" if len(numbers) == 1 else "border"
    its = "its platform stands" if len(numbers) == 1 else "their platforms stand"
    return (f"{who} ($R_{{33}} = {shown_value(s_.r33)}$) {verb} aspects {', '.join(map(str, s_.borders))}: "
            + ("those where the platform faces down, so " + ("it is" if len(numbers) == 1 else "they are")
               + " reached without crossing a singularity only from an assembly with the platform facing down."
               if s_.side < 0 else "those where the platform faces up." if s_.side > 0 else f"all four, since {its} vertical."))


def borders_text(self_motions) -> str:
    """:func:`border_sentence` for each group of self-motions with the same tilt and the same aspects.

    Examples
    --------
    >>> from types import SimpleNamespace as M
    >>> m = [M(component=1, r33=-0.5, borders=(3, 4), side=-1), M(component=2, r33=-0.5, borders=(3, 4), side=-1)]
    >>> borders_text(m)[:55]
    'Self-motions 1 and 2 ($R_{33} = −0.5$) border aspects 3'
    """
    groups = {}
    for s_ in self_motions:
        groups.setdefault((shown_value(s_.r33), tuple(s_.borders), s_.side), []).append(s_)
    return " ".join(border_sentence(g[0], g[1:]) for g in groups.values())


def sharing_sentence(asp) -> str:
    """Whether two assembly modes of one actuation can share an aspect (with the sampled count)."""
    if asp.shared_aspect:
        return ("Two assembly modes of one actuation can share an aspect: the robot can change assembly mode without "
                "crossing a singularity.")
    return ("No two assembly modes of one actuation lie in one aspect (proved for every layout on "
            "{doc}`03-parallel-singularities`; here " + f"{asp.sharing['shared']} of {asp.sharing['actuations']} random "
            f"actuations, seed {asp.sharing['seed']}, put two in one aspect): this robot cannot change its assembly "
            "mode without crossing a singularity.")


def det_check_sentence(det_err: float, n_points: int, n_real: int, map_r33: float) -> str:
    """The first checks: det A against the general factorization, the home count, the families, the map's tilt."""
    return (f"Checked: the general factorization of $\\det \\mathbf{{A}}$ evaluated at {n_points} random unit quaternions "
            f"matches this profile's factors (largest difference {scientific(det_err)}); the vectorized solver's count at "
            f"the home actuation agrees; {counted(n_real, 'random point')} of the real components carry a family "
            "of assembly modes and lose it when a height is moved; the map formula for the tilt, "
            f"$R_{{33}} = {shown_value(map_r33)}$, matches the real components.")


def canonical_check_sentence(mapped, exact) -> str:
    """The check of the operation to the canonical design (sampled, and exact where proved)."""
    return (f"Checked: the operation to the canonical design takes this design's inverse kinematics to the "
            f"canonical one's at {mapped.n} random poses (largest deviation "
            f"{scientific(max(mapped.largest_deviation, mapped.largest_residual))} of the edge)"
            + (", its constraint equations (12)–(17) map onto the canonical design's exactly" if exact else "")
            + ", and the canonical design's tilt is $\\chi R_{33}$.")


def group_name(group: str) -> str:
    """A Galois group's name for a reader: ``D4`` as ``D₄``.

    >>> group_name("V4")
    'V₄'
    """
    return group.replace("4", "₄")


def aspects_check_sentence(asp, st, parallel: bool) -> str:
    """The checks of the aspects and of the DKM structure."""
    return (f"Checked: Figure 1's pose lies in aspect {asp.home}; the tilts of the self-motions bordering the aspects are "
            f"those of the components; at {asp.sharing['actuations']} random actuations (seed {asp.sharing['seed']}) no "
            f"two assembly modes share an aspect; the union-find on a grid of orientations finds {asp.grid['components']} "
            f"components; the DKM's Galois group is {group_name(st.system_group)}, as the layout theorem says for "
            + ("a layout with two parallel passive axes." if parallel else "a layout without parallel passive axes."))


def rotation_sentence(rotated_from, equivalence: dict) -> str:
    """The comparison of a turned layout's profile with its original's."""
    return (f"**Same robot, base turned.** This layout is the one with legs at {degree_list(rotated_from)} degrees turned "
            f"by {equivalence['alpha_deg']} degrees. Both profiles were computed and compared: the DKM degree, the home "
            "modes, the self-motion components (generators, reality, dimension, tilt, motion) and whether the home pose "
            "is singular agree; $\\det \\mathbf{A}$ of this layout at the turned orientation $q_z q$ equals the "
            f"original's at $q$ (largest difference {scientific(equivalence['det_A_largest_difference'])} at 20 random "
            "unit quaternions), and the general factorization is invariant under the turn exactly. The surfaces after "
            "eliminating $q_1$ " + ("have the same types." if equivalence["surface_types_same"] else
                                    "do not come out the same (in number or in type): the turn mixes $q_1$ with $q_4$, "
                                    "so the same singular orientations are seen through another chart."))


def summary(profile, equivalence) -> str:
    """The page's summary, one bullet per section."""
    mech, st, asp = profile.mechanism, profile.dkm_structure, profile.aspects
    real = [c for c in profile.components if c.real]
    return (f"* DKM degree {profile.dkm_degree}; at the home actuation "
            + ("a self-motion" if profile.home_self_motion else counted(profile.home_isolated_modes, "real assembly mode"))
            + ".\n* " + counted_of(len(profile.components), len(real), "self-motion component", "real").capitalize()
            + "".join(f"; motion {m}" for m in sorted({c.motion for c in real})) + ".\n"
            + f"* {counted(len(profile.factors), 'factor').capitalize()} of $\\det \\mathbf{{A}}$; surfaces: "
            + ", ".join(s.type for s in profile.surfaces) + ".\n"
            + f"* Mechanism with gaps {gaps_text(mech)} (canonical legs {degree_list(mech.canonical.leg_angles_deg)} "
            f"degrees); {counted(len(mech.symmetries), 'symmetry', 'symmetries')} of its own besides the half-turn every "
            f"layout has.\n* DKM Galois group {group_name(st.system_group)}: "
            + ("nested square roots" if st.nested else "independent square roots") + ".\n"
            + f"* {counted(asp.count, 'aspect').capitalize()}; "
            + ("Figure 1's pose is singular.\n" if asp.reachable is None else
               f"Figure 1's pose in aspect {asp.home}; a robot assembled as in Figure 1 "
               + ("can" if asp.reachable else "cannot") + " reach a self-motion without crossing a singularity.\n")
            + ("* This layout is a turned copy of another, and the two profiles agree.\n" if equivalence else ""))


def components_in_all(components) -> str:
    """The profile's count of self-motion components and of those with real points.

    Examples
    --------
    >>> from types import SimpleNamespace as C
    >>> components_in_all([C(real=True), C(real=False)])
    'In all: two components, one of them with real points.'
    """
    return "In all: " + counted_of(len(components), sum(c.real for c in components), "component", "with real points") + "."
