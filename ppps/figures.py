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

__all__ = ["STYLE", "COLORS", "apply_style", "publish", "robot_figure", "draw_robot", "draw_platform",
           "self_motion_locus_figure"]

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
# Figure 4: where the self-motions live, in (q2, q3, q4)
# ---------------------------------------------------------------------------
def _revolution_profile(surface, q4_values):
    """Radii r >= 0 with surface(r, 0, q4) = 0, for a surface of revolution about the q4 axis.

    The surface is read as a polynomial in w = q2^2 + q3^2 and q4; for each q4
    the real roots w >= 0 give r = sqrt(w).  Returns a list of (q4, r) arrays,
    one per branch, clipped to the unit ball.
    """
    import sympy as sp
    from . import symbols as S
    w = sp.Symbol("w", nonnegative=True)
    f = sp.expand(sp.sympify(surface))
    if f.free_symbols - {S.q2, S.q3, S.q4}:
        raise ValueError(f"a surface of Figure 4 must be a polynomial in q2, q3, q4; got {f}")
    in_w = sp.expand(f.subs({S.q3: 0}).subs(S.q2, sp.sqrt(w)))
    if in_w.has(sp.sqrt(w)) or sp.expand(in_w.subs(w, S.q2**2 + S.q3**2) - f) != 0:
        raise ValueError(f"{f} is not a surface of revolution about the q4 axis")
    poly = sp.Poly(in_w, w)
    coeffs = [sp.lambdify(S.q4, c, "numpy") for c in poly.all_coeffs()]
    branches = {}
    for q4 in q4_values:
        roots = np.roots([float(c(q4)) for c in coeffs]) if poly.degree() > 0 else []
        good = sorted(x.real for x in roots if abs(x.imag) < 1e-9 and x.real >= -1e-12
                      and x.real + q4**2 <= 1 + 1e-9)
        for k, w_value in enumerate(good):
            branches.setdefault(k, []).append((q4, np.sqrt(max(w_value, 0.0))))
    return [np.array(v) for v in branches.values() if len(v) > 1]


def _crossings(pts):
    """Points of a sampled closed curve where q3 changes sign (its trace on the plane q3 = 0)."""
    out = []
    for a, b in zip(pts, np.roll(pts, -1, axis=0)):
        if a[1] == 0:
            out.append(a)
        elif a[1] * b[1] < 0:
            s = a[1] / (a[1] - b[1])
            out.append(a + s * (b - a))
    return np.array(out).reshape(-1, 3)


def self_motion_locus_figure(curves, points, surfaces, *, elev=22, azim=-58):
    """The self-motion orientations in (q2, q3, q4) with the singularity surfaces (paper's Figure 4).

    Left: a 3-D view inside the unit ball of (q2, q3, q4) (unit quaternions
    with q1 >= 0), with the unit sphere as a light wireframe.  Right: the
    section by the plane q3 = 0, where tangencies show as touching curves.

    Parameters
    ----------
    curves : list of (label, array of shape (n, 3))
        Sampled curves of the locus (e.g. the circle), in (q2, q3, q4).
    points : list of (label, (q2, q3, q4))
        Isolated points of the locus.
    surfaces : list of (label, SymPy polynomial in q2, q3, q4)
        Surfaces of revolution about the q4 axis (the singularity surfaces),
        drawn inside the unit ball.

    Examples
    --------
    >>> from ppps import symbols as S
    >>> t = np.linspace(0, 2 * np.pi, 50)
    >>> fig = self_motion_locus_figure([("circle", np.c_[np.cos(t), np.sin(t), 0 * t])],
    ...     [("origin", (0, 0, 0))], [("ellipsoid", S.q2**2 + S.q3**2 + 2*S.q4**2 - 1)])
    >>> len(fig.axes)
    2
    """
    from matplotlib.lines import Line2D
    fig = plt.figure(figsize=(7.0, 4.8))
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    sec = fig.add_subplot(1, 2, 2)
    colors = [COLORS["surface_a"], COLORS["surface_b"], "#9467bd", "#8c564b"]
    q4_grid = np.linspace(-1, 1, 2001)
    theta = np.linspace(0, 2 * np.pi, 61)
    # unit sphere
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="#b0b0b0",
                      linewidth=0.4, alpha=0.6)
    tt = np.linspace(0, 2 * np.pi, 400)
    sec.plot(np.cos(tt), np.sin(tt), color="#808080", linewidth=1.0, linestyle="--")
    handles = [Line2D([], [], color="#808080", linestyle="--", label="unit sphere ($q_1 = 0$)")]
    for k, (label, f) in enumerate(surfaces):
        c = colors[k % len(colors)]
        for br in _revolution_profile(f, q4_grid):
            q4s, rs = br[:, 0], br[:, 1]
            T, Q4 = np.meshgrid(theta, q4s)
            R = np.repeat(rs[:, None], len(theta), axis=1)
            ax.plot_surface(R * np.cos(T), R * np.sin(T), Q4, color=c, alpha=0.28, linewidth=0,
                            shade=False, rstride=8, cstride=2)
            for sign in (1, -1):
                sec.plot(sign * rs, q4s, color=c, linewidth=1.8)
        handles.append(Line2D([], [], color=c, linewidth=1.8, label=label))
    for label, pts in curves:
        pts = np.asarray(pts, dtype=float)
        ax.plot(*pts.T, color=COLORS["accent"], linewidth=3.0, zorder=10)
        cut = _crossings(pts)
        sec.scatter(cut[:, 0], cut[:, 2], s=70, color=COLORS["accent"], zorder=10)
        handles.append(Line2D([], [], color=COLORS["accent"], linewidth=3.0, marker="o", label=label))
    markers = ["s", "D", "^", "v", "P"]
    for k, (label, p) in enumerate(points):
        p = np.asarray(p, dtype=float)
        m = markers[k % len(markers)]
        ax.scatter(*p, s=45, color="black", marker=m, depthshade=False, zorder=11)
        if abs(p[1]) < 1e-9:
            sec.scatter(p[0], p[2], s=45, color="black", marker=m, zorder=11)
        handles.append(Line2D([], [], color="black", marker=m, linestyle="none", label=label))
    ax.set_xlabel("$q_2$", labelpad=-6)
    ax.set_ylabel("$q_3$", labelpad=-6)
    ax.set_zlabel("$q_4$", labelpad=-6)
    for setter in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        setter([-1, 0, 1])
    ax.tick_params(pad=-2, labelsize=8)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_title("quaternion ball ($q_1 \\geq 0$)", fontsize=10)
    sec.set_aspect("equal")
    sec.set_xlim(-1.15, 1.15)
    sec.set_ylim(-1.15, 1.15)
    sec.set_xlabel("$q_2$")
    sec.set_ylabel("$q_4$")
    sec.set_title("section $q_3 = 0$", fontsize=10)
    sec.grid(True, linewidth=0.3, alpha=0.5)
    fig.legend(handles=handles, loc="lower center", ncol=2, frameon=False, fontsize=8.5)
    fig.subplots_adjust(left=0.0, right=0.98, bottom=0.27, top=0.94, wspace=0.3)
    return fig
