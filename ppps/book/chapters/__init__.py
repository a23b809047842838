"""The wording of the chapters: small functions that turn a chapter's computed results into its sentences.

Each chapter template keeps its prose in markdown cells and brings computed values in with MyST-NB's
``glue``; where the wording depends on the result (a count, which case applies to the design), it
calls one of these functions.  One module per chapter: :mod:`~ppps.book.chapters.geometry`
(chapter 1), :mod:`~ppps.book.chapters.direct_kinematics` (chapter 2),
:mod:`~ppps.book.chapters.singularities` (chapter 3), :mod:`~ppps.book.chapters.orientations`
(chapter 4), :mod:`~ppps.book.chapters.layout` (the atlas profiles) and
:mod:`~ppps.book.chapters.atlas_page` (the atlas).
"""
from __future__ import annotations

import sympy as sp

__all__ = ["design_legs", "printed_elsewhere"]


def design_legs(design) -> str:
    """``$0^\\circ$, $100^\\circ$, $-130^\\circ$, edge $1$``: the design in words for a sentence."""
    return ", ".join(f"${sp.latex(a)}^\\circ$" for a in design.leg_angles_deg) + f", edge ${sp.latex(design.edge)}$"


#: What a printed item gives for the paper's Delta base, and what takes its place on another design's page.
_PRINTED_ELSEWHERE = {
    "eq-21": ("The printed Eq. (21) is the factorization for the paper's Delta base (legs at $0^\\circ$, "
              "$120^\\circ$, $-120^\\circ$, edge $1$), not for this design (legs at {legs}). Its place is taken by "
              "the derived factorization above, whose factors are:"),
    "eq-22": "The printed Eq. (22) gives the two surfaces of the paper's Delta base; for this design the derived "
             "surfaces above take its place.",
    "claim-cylinder-ellipsoid": "The paper names the two surfaces of its Delta base a cylinder and an ellipsoid; the "
                                "types of this design's surfaces are those listed above.",
    # chapter 2
    "eq-19": "The paper's Eq. (19) and its remarks on the coefficients are printed for its Delta base (legs at "
             "$0^\\circ$, $120^\\circ$, $-120^\\circ$, edge $1$); for this design (legs at {legs}) the derived "
             "polynomial above replaces them.",
    "claim-self-motion-conditions": "The paper prints the conditions $\\rho_{{1y}}+\\rho_{{2y}}+\\rho_{{3y}}=0$, "
                                    "$\\rho_{{1z}}=\\rho_{{2z}}=\\rho_{{3z}}$ for its Delta base; for this design the "
                                    "computed components above replace them.",
    "comparison": "This run is the paper's design itself; each variant's page sets its own design beside the paper's "
                  "here, quantity by quantity.",
}


def printed_elsewhere(item: str, design) -> str:
    """On a page where the print does not apply (or, for ``"comparison"``, on the paper's own page): what
    stands in the place of the printed ``item`` (chapter 2: ``eq-19``, ``claim-self-motion-conditions``;
    chapter 3: ``eq-21``, ``eq-22``, ``claim-cylinder-ellipsoid``).

    Examples
    --------
    >>> from ppps import Design
    >>> print(printed_elsewhere("eq-19", Design(leg_angles_deg=[0, 90, -90])).split("; ")[1])
    for this design (legs at $0^\\circ$, $90^\\circ$, $-90^\\circ$, edge $1$) the derived polynomial above replaces them.
    """
    return _PRINTED_ELSEWHERE[item].format(legs=design_legs(design))
