"""The wording of the atlas of layouts: sentences made from its computed results.

Each function takes the profiles' records (``ppps.book.atlas_records.load_profiles``) or what the
atlas page computed from them and returns Markdown for ``notebooks/06-atlas.ipynb``.  Counts are
written with :func:`ppps.book.atlas_records.counted` and :func:`ppps.book.atlas_records.number_word`.
"""
from __future__ import annotations

import numpy as np
import sympy as sp

from ppps.book.atlas_records import counted, number_text, number_word, scientific
from ppps.book.chapters.layout import group_name

__all__ = ["design_names", "profile_list", "overview_sentence", "determinant_sentence", "gaps_of",
           "domain_sentence", "laws_sentence", "galois_sentence", "reach_sentence", "turned_sentence",
           "edge_sentence", "summary", "mechanisms_intro", "derivation_dropdown", "NO_TURNED", "NO_TWO_EDGES"]


def design_names(records) -> str:
    """The designs' names in italics, ``*delta*, *u-shaped*``, or ``none``.

    >>> design_names([{"name": "delta"}, {"name": "t-like"}, {"name": "x"}]), design_names([])
    ('*delta*, *t-like* and *x*', 'none')
    """
    names = [f"*{r['name']}*" for r in records]
    if len(names) < 2:
        return "".join(names) or "none"
    return ", ".join(names[:-1]) + " and " + names[-1]


def profile_list(records) -> str:
    """One bullet per design: a link to its page, its description and reference."""
    return "\n".join(f"- {{doc}}`{r['name']} <{r['run']}>`: {r['description']}"
                     + (f" {{cite}}`{r['reference']}`" if r.get("reference") else "") for r in records)


def overview_sentence(records, degrees, on_home, motions, singular) -> str:
    """The DKM degrees, the designs whose home actuation is on a self-motion, the motions, singular homes."""
    return (f"Across the {number_word(len(records))} designs the DKM polynomial has degree "
            + " or ".join(map(str, degrees)) + ". The home actuation lies on a self-motion for "
            + f"{design_names(on_home)}; every other design has isolated real assembly modes there. Every real "
            "self-motion is " + " or ".join(f"*{m}*" for m in motions) + ", as {ref}`proved <atlas-laws>` for every "
            "layout; the family sampled on each design's page agrees. "
            + (f"The home pose is a parallel singularity for {design_names(singular)}." if singular else
               "The home pose is a parallel singularity for none of them."))


def determinant_sentence(n_designs: int, worst: float, n_points: int, common) -> str:
    """The agreement of the general det A with every design's factors, and its common factor."""
    return (f"For all {number_word(n_designs)} designs the specialised general determinant equals the design's factors "
            f"(largest difference {scientific(worst)} over {n_points} random unit quaternions each), and "
            f"${sp.latex(common)}$, which is $R_{{33}}$ on unit quaternions, is a factor of every one: every layout is "
            "singular when the platform stands vertical. Only $L$ depends on the layout, through the two pairs "
            "$(X_1, Y_1)$ and $(X_2, Y_2)$.")


def gaps_of(point) -> str:
    """The three gaps of a point (g1, g1 + g2) of the fundamental domain, ``60°, 60°, 60°``.

    >>> gaps_of((60, 120))
    '60°, 60°, 60°'
    """
    g1, g12 = point
    return ", ".join(number_text(g) + "°" for g in (g1, g12 - g1, 180 - g12))


def domain_sentence(sym: dict, classes: dict, step_deg: float, n_checked: int) -> str:
    """The mechanisms of the grid's fundamental domain by class, and the map's check at the named layouts."""
    horizontal = "; ".join(gaps_of(p) for p in classes["horizontal"]) or "none"
    return (f"On the fundamental domain the {sym['mechanisms']} mechanisms of the {step_deg:g}° grid are: "
            f"{counted(len(classes['horizontal']), 'mechanism')} with horizontal self-motions ($|R_{{33}}| = 1$; gaps "
            f"{horizontal}), {counted(len(classes['vertical']), 'mechanism')} with vertical ones ($R_{{33}} = 0$) and "
            f"{counted(len(classes['tilted']), 'mechanism')} with tilted ones ({{ref}}`why <atlas-laws>`). At each of "
            f"the {number_word(n_checked)} named layouts the map's value equals the $R_{{33}}$ found on that design's own "
            "page, and the domain's value at its canonical point equals its $|R_{33}|$.")


def laws_sentence(check: dict, classes: dict, sym: dict) -> str:
    """What the class laws leave on the fundamental domain (the grid's non-layouts, the horizontal points);
    ``sym`` is :func:`ppps.mechanism.layout_plane_symmetry`'s result, which says how many points it fills."""
    points = ", ".join(f"({number_text(a)}°, {number_text(b)}°)" for a, b in classes["horizontal"])
    return (f"The grid's {check['not_layouts']} points with two legs along one direction, which no design has, are, "
            f"but for the {number_word(sym['blank_after'])} where all three axes would be parallel, the same mechanisms "
            "as layouts of the vertical class (one of those passive axes followed the other way); the map shows "
            f"those {sym['filled_points']} with their value ({{ref}}`above <atlas-map>`). On the fundamental domain the laws "
            f"leave {counted(len(classes['horizontal']), 'point')} of the horizontal classes, {points} (gaps "
            + "; ".join(gaps_of(p) for p in classes["horizontal"]) + "); the vertical class is the domain's edge "
            "$\\theta_2 = 0$ (two parallel axes), and every other mechanism is tilted.")


def galois_sentence(n_v4: int, n_d4: int, groups_seen: dict, u_verdict: str) -> str:
    """Where the DKM's Galois group is V4 or D4 over the plane, each design's, and the U-shaped verdict."""
    return (f"Over the layout plane the group is $V_4$ at the {n_v4} grid layouts with two parallel passive axes, "
            "the black lines of the map, where the self-motions are vertical, and $D_4$ at the other "
            f"{n_d4}: it changes only on those lines, so it needs no map of its own. In this atlas: "
            + "; ".join(f"*{n}* {group_name(g)}" for n, g in groups_seen.items())
            + f". For the U-shaped claim chapter 2 records the verdict *{u_verdict}*.")


def reach_sentence(yes, no) -> str:
    """Which designs of the atlas reach a self-motion from Figure 1's assembly (their pages' exact answers)."""
    down = ("their self-motions face down, and every path from Figure 1's pose to them passes through a vertical "
            "platform, singular for every layout")
    if yes:
        text = ("A robot assembled as in Figure 1 reaches a self-motion without crossing a parallel singularity for "
                + design_names(yes) + (f"; it cannot for {design_names(no)}: {down}" if no else ""))
    else:
        text = ("For no design of this atlas can a robot assembled as in Figure 1 reach a self-motion without crossing "
                f"a parallel singularity: for {design_names(no)} {down}")
    return text + ". The law below says where on the layout plane the answer is yes, and why."


def turned_sentence(r: dict) -> str:
    """A turned design's comparison with its original, from its record's ``rotation_equivalence``."""
    eq = r["rotation_equivalence"]
    return (f"*{r['name']}* is the design with legs at its original's angles turned by {eq['alpha_deg']} degrees. Its "
            "page computed both profiles and found them equal item by item: DKM degree, home modes, self-motion "
            "components, whether the home pose is singular, and $\\det\\mathbf{A}$ at the turned orientation (largest "
            f"difference {scientific(eq['det_A_largest_difference'])}). The surfaces after eliminating $q_1$ "
            + ("have the same types." if eq["surface_types_same"] else
               "do not come out the same (in number or in type), since the turn mixes $q_1$ and $q_4$: the same "
               "singular orientations are drawn through another chart."))


def edge_sentence(a: dict, b: dict, cmp: dict) -> str:
    """Two designs of one layout and two edges compared (``cmp`` from ``atlas_records.edge_comparison``)."""
    kept = [name for name, ok in cmp["same"].items() if ok]
    changed = [name for name, ok in cmp["same"].items() if not ok]
    radii = cmp["radius_ratios"]
    return (f"*{a['name']}* (edge {number_text(a['edge'])}) and *{b['name']}* (edge {number_text(b['edge'])}), "
            f"edge ratio $e'/e = {sp.latex(cmp['k'])}$. Unchanged: {', '.join(kept) or 'nothing'}"
            + (f"; changed: {', '.join(changed)}" if changed else "") + ". The constant of $\\det\\mathbf{A}$ is "
            f"multiplied by ${sp.latex(cmp['det_constant_ratio'])}$" + (r", which is $(e'/e)^3$" if cmp["det_constant_k3"] else "")
            + ". Every self-motion component of the larger design "
            + ("is the smaller one's with every actuated joint scaled by $e'/e$" if cmp["generators_scale"] else
               "is **not** obtained from the smaller one's by scaling the joints")
            + (f", and the fixed centrodes' radii are multiplied by {scientific(float(np.mean(radii)))}" if radii else "")
            + ".")


def summary(records, n_mechanisms: int, sym: dict, step_deg: float, on_home, motions, classes,
            layouts_proved: bool, yes) -> str:
    """The atlas's summary, one bullet per result."""
    degrees = sorted({r["dkm_degree"] for r in records})
    return (f"* {number_word(len(records)).capitalize()} designs; DKM degree " + " or ".join(map(str, degrees))
            + " for all.\n"
            f"* They are {number_word(n_mechanisms)} mechanisms; on the {step_deg:g}° grid the layout plane holds "
            f"{sym['mechanisms']}, one per point of a triangle that is {sym['share']} of the plane.\n"
            f"* The home actuation lies on a self-motion for {design_names(on_home)}.\n"
            "* Every real self-motion is " + " or ".join(motions) + " (proved for every layout); its tilt is horizontal "
            f"at {counted(len(classes['horizontal']), 'mechanism')} of the grid, vertical where two passive axes are "
            "parallel and tilted elsewhere.\n"
            "* The general factorization of $\\det\\mathbf{A}$ holds for every design; its common factor makes every "
            "layout singular with the platform vertical.\n"
            + ("* The direct kinematics is solved by square roots for every layout: nested ($D_4$) unless two passive "
               "axes are parallel ($V_4$).\n" if layouts_proved else
               "* Whether every layout's direct kinematics is solved by square roots was not established.\n")
            + "* A robot assembled as in Figure 1 reaches its self-motions without crossing a singularity exactly when "
            "$\\lambda_1\\lambda_2\\lambda_3 \\le 0$ and Figure 1's pose is not itself singular (proved for every layout): "
            + (f"in this atlas for {design_names(yes)} only.\n" if yes else "for no design of this atlas.\n"))


#: The atlas's sentence where no design is a turned copy of another.
NO_TURNED = "No design of this atlas is a turned copy of another."
#: The atlas's sentence where no layout appears with two edges.
NO_TWO_EDGES = "No layout of this atlas appears with two edges."


def mechanisms_intro(n_designs: int, n_mechanisms: int) -> str:
    """The sentence before the table of mechanisms.

    Examples
    --------
    >>> mechanisms_intro(8, 5)
    'The eight designs are five mechanisms:'
    """
    return f"The {number_word(n_designs)} designs are {number_word(n_mechanisms)} mechanisms:"


def derivation_dropdown(title: str, body: str) -> str:
    """A derivation in a closed admonition (MyST), opened by the reader.

    Examples
    --------
    >>> print(derivation_dropdown("The derivation, step by step", "Step 1."))
    :::{admonition} The derivation, step by step
    :class: dropdown
    <BLANKLINE>
    Step 1.
    :::
    """
    return f":::{{admonition}} {title}\n:class: dropdown\n\n{body}\n:::"
