"""Figures of the design atlas: the layout-plane map and a plan sketch of one layout.

Both take computed data (:func:`ppps.atlas.layout_plane_map`, a :class:`ppps.Design`) and return
a matplotlib figure in the study's style (:mod:`ppps.figures`).
"""
from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
import sympy as sp

from .atlas import layout_coordinates
from .design import Design, require_design
from .figures import COLORS, apply_style

__all__ = ["layout_map_figure", "fundamental_domain_figure", "layout_sketch_figure", "latex_rows"]


def layout_map_figure(the_map: dict, marks: dict, symmetry: dict | None = None, figure_1_factor=None):
    """The tilt R33 of the real self-motions over the layout plane, with named layouts marked.

    Parameters
    ----------
    the_map : dict
        From :func:`ppps.atlas.layout_plane_map`.
    marks : dict
        ``{label: leg angles in degrees}``; each layout is drawn at its (theta_2, theta_3) with
        leg 1 turned to 0 (:func:`ppps.atlas.layout_coordinates`).  Layouts that coincide share
        one numbered marker; the key under the map names the layouts of each number.
    symmetry : dict, optional
        From :func:`ppps.mechanism.layout_plane_symmetry`: the map is then drawn filled
        (``r33_filled``: layouts with two legs at one angle take the value of the same mechanism)
        and the fundamental domain is outlined.
    figure_1_factor : array, optional
        X_1 of :func:`ppps.aspects.figure_1_layout_factor` on the map's grid: its zero curve, where
        Figure 1's pose is itself singular, is drawn dotted.

    Examples
    --------
    >>> from ppps.atlas import layout_plane_map
    >>> fig = layout_map_figure(layout_plane_map(5.0), {"delta": (0, 120, -120)})
    >>> len(fig.axes)
    2
    """
    apply_style()
    step = the_map["step_deg"]
    values = the_map["r33"] if symmetry is None else symmetry["r33_filled"]
    edges = np.concatenate([the_map["theta2"], [the_map["theta2"][-1] + step]]) - step / 2
    fig, ax = plt.subplots(figsize=(6.4, 6.4))
    mesh = ax.pcolormesh(edges, edges, values, cmap="coolwarm_r", vmin=-1, vmax=1, shading="flat")
    if symmetry is None:
        ax.contour(the_map["theta2"], the_map["theta3"], values, levels=[0.0], colors="k", linewidths=0.8)
    else:  # R33 = 0 exactly where two passive axes are parallel (the sign identity of the tilt)
        for c in (-180, 0, 180):
            ax.plot([c, c], [-180, 180], color="k", lw=0.8)
            ax.plot([-180, 180], [c, c], color="k", lw=0.8)
            ax.plot([-180, 180], [-180 + c, 180 + c], color="k", lw=0.8)
        ax.set_xlim(edges[0], edges[-1])
        ax.set_ylim(edges[0], edges[-1])
        corners = np.array(symmetry["vertices"] + (symmetry["vertices"][0],), dtype=float)
        ax.plot(corners[:, 0], corners[:, 1], color="k", lw=1.6, ls="--")
    if figure_1_factor is not None:
        ax.contour(the_map["theta2"], the_map["theta3"], figure_1_factor, levels=[0.0], colors="k",
                   linestyles=":", linewidths=1.8)
    bar = fig.colorbar(mesh, ax=ax, shrink=0.85)
    bar.set_label(r"$R_{33} = \cos\beta$ of the real self-motions")
    key = _numbered_marks(ax, {label: layout_coordinates(angles) for label, angles in marks.items()})
    fig.text(0.02, 0.01, "\n".join(key), fontsize=10, va="bottom", ha="left")
    ax.set_xlabel(r"$\theta_2$ (degrees), leg 1 at $0$")
    ax.set_ylabel(r"$\theta_3$ (degrees)")
    ax.set_xticks(range(-180, 181, 60))
    ax.set_yticks(range(-180, 181, 60))
    ax.set_aspect("equal")
    fig.tight_layout(rect=(0, 0.04 + 0.034 * len(key), 1, 1))
    return fig


def _numbered_marks(ax, points: dict, letters: bool = False) -> list:
    """Numbered white markers at ``{label: (x, y)}``, one per distinct point; returns the key lines.
    With ``letters`` the markers are A, B, ...: a figure whose points group the designs otherwise than the
    layout map's (one point per mechanism) does not reuse the map's numbers for other groups."""
    groups: dict = {}
    for label, xy in points.items():
        groups.setdefault(tuple(float(v) for v in xy), []).append(label)
    key = []
    for n, ((x, y), labels) in enumerate(groups.items(), start=1):
        ax.plot([x], [y], marker="o", ms=15, mfc="white", mec="k", mew=1.0, ls="none", clip_on=False)
        mark = chr(ord("A") + n - 1) if letters else str(n)
        ax.annotate(mark, (x, y), ha="center", va="center", fontsize=10, annotation_clip=False)
        key.append(f"{mark}: {', '.join(labels)}")
    return key


def fundamental_domain_figure(symmetry: dict, marks: dict):
    """abs(R33) on the fundamental domain of the layout plane's symmetries, one point per mechanism, lettered.

    Parameters
    ----------
    symmetry : dict
        From :func:`ppps.mechanism.layout_plane_symmetry` (``r33_domain``, ``vertices``).
    marks : dict
        ``{label: (theta_2, theta_3)}``, canonical points of named designs (inside the triangle).

    Examples
    --------
    >>> from ppps.atlas import layout_plane_map
    >>> from ppps.mechanism import layout_plane_symmetry
    >>> fig = fundamental_domain_figure(layout_plane_symmetry(layout_plane_map(5.0)), {"delta": (60, 120)})
    >>> len(fig.axes)
    2
    """
    apply_style()
    step = symmetry["step_deg"]
    t2, t3 = np.asarray(symmetry["theta2"]), np.asarray(symmetry["theta3"])
    keep2, keep3 = (t2 >= -step / 2) & (t2 <= 60 + step / 2), (t3 >= -step / 2) & (t3 <= 120 + step / 2)
    values = np.asarray(symmetry["r33_domain"])[np.ix_(keep3, keep2)]
    e2 = np.concatenate([t2[keep2], [t2[keep2][-1] + step]]) - step / 2
    e3 = np.concatenate([t3[keep3], [t3[keep3][-1] + step]]) - step / 2
    fig, ax = plt.subplots(figsize=(5.2, 6.4))
    mesh = ax.pcolormesh(e2, e3, values, cmap="coolwarm_r", vmin=-1, vmax=1, shading="flat")
    corners = np.array(symmetry["vertices"] + (symmetry["vertices"][0],), dtype=float)
    ax.plot(corners[:, 0], corners[:, 1], color="k", lw=1.2, ls="--")
    bar = fig.colorbar(mesh, ax=ax, shrink=0.85)
    bar.set_label(r"$|R_{33}|$ of the mechanism")
    bar.ax.set_ylim(0, 1)
    key = _numbered_marks(ax, marks, letters=True)
    fig.text(0.02, 0.01, "\n".join(key), fontsize=10, va="bottom", ha="left")
    ax.set_xlabel(r"$\theta_2 = g_1$ (degrees)")
    ax.set_ylabel(r"$\theta_3 = g_1 + g_2$ (degrees)")
    ax.set_xticks(range(0, 61, 20))
    ax.set_yticks(range(0, 121, 30))
    ax.set_xlim(-step, 60 + step)
    ax.set_ylim(-step, 120 + step)
    ax.set_aspect("equal")
    fig.tight_layout(rect=(0, 0.04 + 0.034 * len(key), 1, 1))
    return fig


def layout_sketch_figure(design: Design):
    """Plan view of a layout: the three leg directions (actuated y axes and passive x axes) and the platform.

    Examples
    --------
    >>> from ppps import paper_design
    >>> layout_sketch_figure(paper_design()).axes[0].get_aspect()
    1.0
    """
    require_design(design)
    apply_style()
    fig, ax = plt.subplots(figsize=(3.6, 3.6))
    r = float(design.base_radius)
    for i, a in enumerate(design.leg_angles_deg, start=1):
        t = math.radians(float(a))
        u = np.array([math.cos(t), math.sin(t)])
        ax.plot([0, r * u[0]], [0, r * u[1]], color=COLORS["passive"], lw=1.0, ls="--")
        ax.annotate(f"leg {i}", r * u * 1.25, ha="center", va="center", fontsize=9)
        ax.plot([r * u[0]], [r * u[1]], marker="s", color=COLORS["actuated"], ms=6)
    e = float(design.edge)
    V = np.array([[0.0, 0.0], [-math.sqrt(3) / 2 * e, e / 2], [-math.sqrt(3) / 2 * e, -e / 2]])
    V = V - V.mean(axis=0)
    ax.fill(V[:, 0], V[:, 1], color=COLORS["platform_face"], ec=COLORS["platform"], lw=1.2)
    ax.set_xlim(-1.5 * r, 1.5 * r)
    ax.set_ylim(-1.5 * r, 1.5 * r)
    ax.set_aspect("equal")
    ax.set_axis_off()
    fig.tight_layout()
    return fig


def latex_rows(expr, per_row: int = 3, width: int = 70) -> str:
    """A polynomial's LaTeX broken into rows of at most ``per_row`` terms (for an ``aligned`` block).

    Examples
    --------
    >>> a, b, c, d = sp.symbols("a b c d")
    >>> latex_rows(a + b + c + d, per_row=2, width=4).count("&")
    1
    """
    expr = sp.expand(expr)
    text = sp.latex(expr)
    if len(text) <= width:
        return text
    terms = sp.Add.make_args(expr)
    rows = [terms[k:k + per_row] for k in range(0, len(terms), per_row)]
    out = []
    for k, row in enumerate(rows):
        s = sp.latex(sp.Add(*row, evaluate=False))
        out.append(s if k == 0 else ("" if s.startswith("-") else "+ ") + s)
    return r"\\ &\quad ".join(out)
