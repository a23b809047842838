"""Figures of the study: one fixed style, functions that take data and return a figure.

Colours follow the paper's Figure 1: actuated joints blue, passive joints
white/grey, the mobile platform green.  Notebooks choose captions; these
functions only draw.
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg") if matplotlib.get_backend().lower() == "agg" else None

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .design import Design  # noqa: E402
from .geometry import base_points, leg_frame, platform_points, rotation_matrix  # noqa: E402
from .kinematics import inverse_kinematics, validate_pose  # noqa: E402

__all__ = ["STYLE", "COLORS", "apply_style", "publish", "robot_figure", "draw_robot", "draw_platform"]
__all__ += ["singularity_surfaces_figure", "singular_poses_figure", "sigma_min_scan_figure"]

COLORS = {
    "actuated": "#1f5fbf",
    "passive": "#8c8c8c",
    "passive_face": "#ffffff",
    "platform": "#2ca02c",
    "platform_face": "#9be39b",
    "base": "#444444",
    "accent": "#d62728",
    "surface_a": "#1f77b4",
    "surface_b": "#ff7f0e",
}

#: Fixed rcParams: the same size, fonts and metadata in every build.
STYLE = {
    "figure.figsize": (7.0, 5.0),
    "figure.dpi": 110,
    "savefig.dpi": 110,
    "font.size": 11,
    "axes.titlesize": 12,
    "axes.labelsize": 11,
    "legend.fontsize": 9,
    "svg.hashsalt": "ppps",
    "svg.fonttype": "path",
    "path.simplify": True,
}


def apply_style():
    """Set the study's matplotlib style (called on import; safe to call again)."""
    plt.rcParams.update(STYLE)


apply_style()


def publish(name: str, fig) -> None:
    """Glue ``fig`` under ``name`` for a ``{glue:figure}`` directive, and close it.

    Closing keeps the notebook's inline backend from showing the figure a
    second time, uncaptioned, under the code cell.
    """
    from myst_nb import glue

    glue(name, fig, display=False)
    plt.close(fig)


def _np(v):
    return np.array([float(c) for c in v], dtype=float)


def _box(ax, centre, axis, color, face, size=0.12):
    """A small prismatic-joint block: a square marker around ``centre`` along ``axis``."""
    ax.scatter(*centre, s=110, marker="s", facecolor=face, edgecolor=color, linewidth=1.6,
               depthshade=False, zorder=5)


def draw_platform(ax, design: Design, pose, *, color=None, face=None, alpha=0.55, labels=True,
                  linewidth=2.0):
    """Draw the platform triangle at ``pose`` on a 3-D axis; return its vertices (3 x 3 array)."""
    p = validate_pose(pose)
    R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
    P = np.array([p["x"], p["y"], p["z"]])
    C = np.array([R @ _np(V) + P for V in platform_points(design)])
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    poly = Poly3DCollection([C], facecolor=face or COLORS["platform_face"], edgecolor=color or COLORS["platform"],
                            linewidth=linewidth, alpha=alpha)
    ax.add_collection3d(poly)
    ax.scatter(*C.T, s=28, color=color or COLORS["platform"], depthshade=False, zorder=6)
    if labels:
        for i, c in enumerate(C, start=1):
            ax.text(c[0], c[1], c[2] + 0.12, f"$C_{i}$", color="black", fontsize=11, ha="center")
    return C


def draw_robot(ax, design: Design, pose, *, labels=True, rail=0.9):
    """Draw the whole robot (base, legs, platform) at ``pose`` on a 3-D axis.

    Each leg i starts at A_i, moves along its frame's y axis by rho_iy and its
    z axis by rho_iz (actuated, blue), then along its x axis to C_i (passive,
    grey).  Rails of the actuated joints are drawn dashed, of length ``2*rail``.
    """
    joints = inverse_kinematics(design, pose)
    A = [_np(a) for a in base_points(design)]
    base = np.array(A + [A[0]])
    ax.plot(*base.T, color=COLORS["base"], linewidth=1.2, linestyle=":")
    for i in (1, 2, 3):
        F = np.array(leg_frame(design, i).evalf(), dtype=float)
        ex, ey, ez = F[:, 0], F[:, 1], F[:, 2]
        a = A[i - 1]
        ry, rz, rx = joints[f"rho{i}y"], joints[f"rho{i}z"], joints[f"rho{i}x"]
        b = a + ry * ey
        d = b + rz * ez
        c = F @ np.array([rx, ry, rz])
        for start, axis in ((a, ey), (b, ez)):
            seg = np.array([start - rail * axis, start + rail * axis])
            ax.plot(*seg.T, color=COLORS["actuated"], linewidth=1.0, linestyle="--", alpha=0.7)
        ax.plot(*np.array([a, b, d]).T, color=COLORS["actuated"], linewidth=3.0)
        _box(ax, b, ey, COLORS["actuated"], COLORS["actuated"])
        _box(ax, d, ez, COLORS["actuated"], COLORS["actuated"])
        ax.plot(*np.array([d, c]).T, color=COLORS["passive"], linewidth=2.5)
        _box(ax, (d + c) / 2, ex, COLORS["passive"], COLORS["passive_face"])
        ax.scatter(*a, s=40, color=COLORS["base"], marker="^", depthshade=False)
        if labels:
            ax.text(a[0] * 1.18, a[1] * 1.18, a[2] - 0.45, f"$A_{i}$", fontsize=12, ha="center")
    C = draw_platform(ax, design, pose, labels=labels)
    return C


def robot_figure(design: Design, pose, *, title=None, elev=24, azim=-72):
    """A 3-D drawing of the robot at ``pose`` (the paper's Figure 1 at the home pose).

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> fig = robot_figure(paper_design(), home_pose(paper_design()))
    >>> len(fig.axes)
    1
    """
    fig = plt.figure(figsize=(7.0, 5.6))
    ax = fig.add_subplot(projection="3d")
    draw_robot(ax, design, pose)
    r = float(design.base_radius) * 1.1
    ax.set_xlim(-r, r)
    ax.set_ylim(-r, r)
    ax.set_zlim(-1.0, 1.0)
    ax.set_box_aspect((1, 1, 0.45))
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("$z$")
    ax.view_init(elev=elev, azim=azim)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color=COLORS["actuated"], lw=3, label="actuated prismatic joints"),
               Line2D([], [], color=COLORS["passive"], lw=2.5, marker="s", markerfacecolor="white",
                      label="passive prismatic joints"),
               Line2D([], [], color=COLORS["platform"], lw=2, label="mobile platform")]
    ax.legend(handles=handles, loc="upper left", frameon=False)
    if title:
        ax.set_title(title)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.98)
    return fig


# ---------------------------------------------------------------------------
# Parallel singularities (paper, section 3, Figure 3).
# ---------------------------------------------------------------------------

def singularity_surfaces_figure(surfaces, labels, *, resolution=60, elev=22, azim=-58, title=None):
    """The singularity surfaces in (q2, q3, q4) inside the unit ball (regenerates the paper's Figure 3).

    Parameters
    ----------
    surfaces : list of SymPy quadrics in q2, q3, q4 (from ``ppps.singularity_surfaces``)
    labels : list of str, one legend entry per surface
    resolution : int, samples per surface parameter

    Examples
    --------
    >>> from ppps import paper_design, singularity_surfaces
    >>> fig = singularity_surfaces_figure(singularity_surfaces(paper_design()), ["a", "b"], resolution=12)
    >>> fig.axes[0].get_xlabel()
    '$q_2$'
    """
    from matplotlib.patches import Patch
    from .singularity import surface_mesh

    if len(labels) != len(surfaces):
        raise ValueError(f"need one label per surface: {len(surfaces)} surfaces, {len(labels)} labels")
    palette = [COLORS["surface_a"], COLORS["surface_b"], COLORS["accent"], COLORS["passive"]]
    fig = plt.figure(figsize=(7.0, 6.0))
    ax = fig.add_subplot(projection="3d")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 37), np.linspace(0, np.pi, 19))
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.75", linewidth=0.4,
                      rstride=2, cstride=2)
    handles = []
    for k, (f, label) in enumerate(zip(surfaces, labels)):
        color = palette[k % len(palette)]
        X, Y, Z = surface_mesh(f, resolution)
        ax.plot_surface(X, Y, Z, color=color, alpha=0.32, linewidth=0.25, edgecolor=color, shade=True,
                        rstride=max(1, resolution // 20), cstride=max(1, resolution // 20))
        handles.append(Patch(facecolor=color, edgecolor=color, alpha=0.6, label=label))
    handles.append(Patch(facecolor="white", edgecolor="0.6", label="unit sphere $q_2^2+q_3^2+q_4^2=1$"))
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(-1, 1)
    ax.set_box_aspect((1, 1, 1))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_ticks([-1, -0.5, 0, 0.5, 1])
    ax.set_xlabel("$q_2$")
    ax.set_ylabel("$q_3$")
    ax.set_zlabel("$q_4$")
    ax.view_init(elev=elev, azim=azim)
    ax.legend(handles=handles, loc="upper left", frameon=False)
    if title:
        ax.set_title(title)
    fig.subplots_adjust(left=0.0, right=0.95, bottom=0.02, top=0.97)
    return fig


def singular_poses_figure(design: Design, poses, titles):
    """The robot at one singular pose per family: 3-D view (top row) and plan view (bottom row).

    The plan view draws, through each vertex C_i, the line of the horizontal
    constraint that leg i puts on the platform (its actuated y direction).

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> pose = {k: float(v) for k, v in home_pose(paper_design()).items()}
    >>> len(singular_poses_figure(paper_design(), [pose], ["home"]).axes)
    2
    """
    if len(poses) != len(titles) or not poses:
        raise ValueError("need one title per pose, and at least one pose")
    n = len(poses)
    fig = plt.figure(figsize=(7.0, 6.8))
    grid = fig.add_gridspec(2, n, height_ratios=[1.25, 1.0])
    r = float(design.base_radius) * 1.1
    for k, (pose, title) in enumerate(zip(poses, titles)):
        ax = fig.add_subplot(grid[0, k], projection="3d")
        draw_robot(ax, design, pose, labels=False)
        ax.set_xlim(-r, r)
        ax.set_ylim(-r, r)
        ax.set_zlim(-1.0, 1.0)
        ax.set_box_aspect((1, 1, 0.6))
        ax.set_xticks([-2, 0, 2])
        ax.set_yticks([-2, 0, 2])
        ax.set_zticks([-1, 0, 1])
        ax.set_xlabel("$x$", labelpad=-6)
        ax.set_ylabel("$y$", labelpad=-6)
        ax.set_zlabel("$z$", labelpad=-6)
        ax.tick_params(labelsize=8, pad=-2)
        ax.view_init(elev=24, azim=-72)
        ax.set_title(title, fontsize=10)
        top = fig.add_subplot(grid[1, k])
        p = validate_pose(pose)
        R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
        P = np.array([p["x"], p["y"], p["z"]])
        C = np.array([R @ _np(V) + P for V in platform_points(design)])
        top.fill(C[:, 0], C[:, 1], facecolor=COLORS["platform_face"], edgecolor=COLORS["platform"], lw=2,
                 label="platform (plan view)")
        for i in (1, 2, 3):
            F = np.array(leg_frame(design, i).evalf(), dtype=float)
            ey = F[:, 1]
            line = np.array([C[i - 1] - 3 * ey, C[i - 1] + 3 * ey])
            top.plot(line[:, 0], line[:, 1], color=COLORS["actuated"], lw=1.0, ls="--",
                     label="horizontal constraint lines" if i == 1 else None)
            top.annotate(f"$C_{i}$", C[i - 1, :2], textcoords="offset points",
                         xytext=[(6, 4), (-16, 6), (-16, -14)][i - 1], fontsize=10)
        top.set_xlim(-1.6, 1.6)
        top.set_ylim(-1.6, 1.6)
        top.set_aspect("equal")
        top.set_xlabel("$x$")
        top.set_ylabel("$y$")
        if k == 0:
            top.legend(loc="lower left", fontsize=8, frameon=True)
    fig.subplots_adjust(left=0.08, right=0.98, bottom=0.07, top=0.96, wspace=0.3, hspace=0.12)
    return fig


def sigma_min_scan_figure(scan, labels):
    """sigma_min(A) along a great circle of quaternions, with the zeros of each factor of det A marked.

    ``scan`` is the dictionary of ``ppps.singularity.great_circle_scan``; ``labels`` names each factor.

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.singularity import great_circle_scan
    >>> scan = great_circle_scan(paper_design(), 1, 61)
    >>> fig = sigma_min_scan_figure(scan, ["a", "b", "c"])
    >>> fig.axes[0].get_yscale()
    'log'
    """
    if len(labels) != len(scan["factors"]):
        raise ValueError("need one label per factor")
    palette = [COLORS["surface_a"], COLORS["accent"], COLORS["surface_b"], COLORS["platform"]]
    fig, ax = plt.subplots(figsize=(7.0, 3.8))
    ax.semilogy(scan["s"], scan["sigma"], color="black", lw=1.4, label=r"$\sigma_{\min}(\mathbf{A})$")
    for k, (roots, label) in enumerate(zip(scan["roots"], labels)):
        for j, s in enumerate(roots):
            ax.axvline(s, color=palette[k % len(palette)], ls="--", lw=1.2, label=label if j == 0 else None)
    ax.set_xlabel("position $s$ on the great circle $q(s) = a\\cos s + b\\sin s$ (rad)")
    ax.set_ylabel(r"smallest singular value of $\mathbf{A}$")
    ax.set_xlim(scan["s"][0], scan["s"][-1])
    ax.legend(loc="lower right", fontsize=8, ncol=2)
    fig.tight_layout()
    return fig
