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
__all__ += ["cardanic_figure", "cardanic_animation", "animation_html", "solution_map_figure", "perturbation_figure"]
__all__ += ["self_motion_locus_figure"]
__all__ += ["singularity_surfaces_figure", "singular_poses_figure", "sigma_min_scan_figure", "uncontrolled_twist_figure"]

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


#: where :func:`publish` writes the figures' vector files, relative to the working directory
FIGURE_FILES = "figures"


def publish(name: str, fig) -> None:
    """Glue ``fig`` under ``name`` for a ``{glue:figure}`` directive, save it as SVG for reuse, and close it.

    The SVG is written to ``figures/<name>-<digest>.svg`` (the digest of its bytes keeps the
    files of two pages apart when they glue the same name) and its path is glued, not shown,
    under ``<name>.file``, for the book to link it from the caption.  Closing keeps the
    notebook's inline backend from showing the figure a second time, uncaptioned, under the
    code cell.
    """
    import hashlib
    import io
    import os

    from myst_nb import glue

    svg = io.BytesIO()
    fig.savefig(svg, format="svg", metadata={"Date": None})
    data = svg.getvalue()
    os.makedirs(FIGURE_FILES, exist_ok=True)
    path = f"{FIGURE_FILES}/{name}-{hashlib.sha256(data).hexdigest()[:12]}.svg"
    with open(path, "wb") as out:
        out.write(data)
    glue(name, fig, display=False)
    glue(f"{name}.file", path, display=False)
    plt.close(fig)


def _np(v):
    return np.array([float(c) for c in v], dtype=float)


def _box(ax, centre, axis, color, face, size=0.12):
    """A small prismatic-joint block: a square marker around ``centre`` along ``axis``."""
    ax.scatter(*centre, s=110, marker="s", facecolor=face, edgecolor=color, linewidth=1.6,
               depthshade=False, zorder=5)


def _design_np(design: Design, v):
    """A design vector (exact, possibly in the field generator gamma_N) as floats."""
    return np.array([float(design.field.numeric(c)) for c in v], dtype=float)


def draw_platform(ax, design: Design, pose, *, color=None, face=None, alpha=0.55, labels=True,
                  linewidth=2.0):
    """Draw the platform triangle at ``pose`` on a 3-D axis; return its vertices (3 x 3 array)."""
    p = validate_pose(pose)
    R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
    P = np.array([p["x"], p["y"], p["z"]])
    C = np.array([R @ _design_np(design, V) + P for V in platform_points(design)])
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    poly = Poly3DCollection([C], facecolor=face or COLORS["platform_face"], edgecolor=color or COLORS["platform"],
                            linewidth=linewidth, alpha=alpha)
    ax.add_collection3d(poly)
    ax.scatter(*C.T, s=28, color=color or COLORS["platform"], depthshade=False, zorder=6)
    if labels:
        g = C.mean(axis=0)
        for i, c in enumerate(C, start=1):
            out = (c - g) / (np.linalg.norm(c - g) or 1.0)
            side = np.array([out[1], -out[0], 0.0])      # beside the vertex, off the rod to its carriage
            ax.text(c[0] + 0.3 * side[0], c[1] + 0.3 * side[1], c[2] + 0.05, f"$C_{i}$", color="black",
                    fontsize=11, ha="center", va="center")
    return C


def _frame_np(design: Design, i: int) -> np.ndarray:
    """Leg frame i as a float 3 x 3 array."""
    return np.array(leg_frame(design, i).applyfunc(design.field.numeric).evalf(), dtype=float)


def draw_robot(ax, design: Design, pose, *, labels=True, rail=0.9):
    """Draw the whole robot (base, legs, platform) at ``pose`` on a 3-D axis.

    Leg i's carriage sits at A_i + rho_iy y_i + rho_iz z_i (actuated, blue; rails dashed, of
    length ``2*rail``); the passive rod (grey) slides in it along the leg frame's x axis to C_i.
    The passive joint rho_ix is measured along that axis from the base centre's vertical line,
    not from A_i: with ``labels`` a thin dotted line from there to C_i shows it (labelled for leg 1).
    """
    joints = inverse_kinematics(design, pose)
    A = [_design_np(design, a) for a in base_points(design)]
    base = np.array(A + [A[0]])
    ax.plot(*base.T, color=COLORS["base"], linewidth=1.2, linestyle=":")
    origins = []
    for i in (1, 2, 3):
        F = _frame_np(design, i)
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
        o = F @ np.array([0.0, ry, rz])          # where rho_ix = 0 on leg i's passive axis
        origins.append(o)
        if labels:
            ax.plot(*np.array([o, c]).T, color="black", linewidth=0.8, linestyle=(0, (1, 2)))
        ax.scatter(*a, s=40, color=COLORS["base"], marker="^", depthshade=False)
        if labels:
            out = a / (np.linalg.norm(a[:2]) or 1.0)
            ax.text(a[0] + 0.45 * out[0], a[1] + 0.45 * out[1], a[2] - 0.2, f"$A_{i}$", fontsize=11,
                    ha="center", va="top")
            if i == 1:
                m = (o + c) / 2
                ax.text(m[0], m[1] + 0.12, m[2] + 0.12, r"$\rho_{1x}$", fontsize=10, ha="center", va="bottom")
    for o in origins if labels else ():
        ax.scatter(*o, s=14, color="black", depthshade=False)
    C = draw_platform(ax, design, pose, labels=labels)
    return C


def robot_figure(design: Design, pose, *, title=None, elev=35, azim=-110):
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
    from matplotlib.ticker import MaxNLocator
    ax.xaxis.set_major_locator(MaxNLocator(5))  # fewer ticks: the default ones run into each other
    ax.yaxis.set_major_locator(MaxNLocator(5))
    ax.set_zticks([-1.0, 0.0, 1.0])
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
# Chapter 02: direct kinematics and the Cardanic self-motion
# ---------------------------------------------------------------------------
def _float_vector(design: Design, v):
    """A design vector (exact, possibly in the field generator gamma_N) as floats."""
    return np.array([float(design.field.numeric(c)) for c in v], dtype=float)


def _triangle(design: Design, pose):
    p = validate_pose(pose)
    R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
    P = np.array([p["x"], p["y"], p["z"]])
    return np.array([R @ _float_vector(design, V) + P for V in platform_points(design)])


def _circle_xy(centre, radius, n=200):
    t = np.linspace(0, 2 * np.pi, n)
    return centre[0] + radius * np.cos(t), centre[1] + radius * np.sin(t)


def _plan_view(ax, design, poses, axes_lines, circles, highlight=None, extra=None, reach=1.6):
    """Plan view of postures on a 2-D axis (shared by Figure 2 and its animation)."""
    for k, (point, direction) in enumerate(axes_lines, start=1):
        seg = np.array([point - reach * direction, point + reach * direction])
        ax.plot(seg[:, 0], seg[:, 1], color=COLORS["passive"], lw=1.2, ls="--",
                label="passive joint axes" if k == 1 else None)
    styles = {"centre path": dict(color=COLORS["accent"], lw=1.4),
              "fixed centrode": dict(color=COLORS["base"], lw=1.0, ls=":"),
              "rolling circle": dict(color=COLORS["actuated"], lw=1.4, ls="-.")}
    for name, (centre, radius) in circles.items():
        xs, ys = _circle_xy(centre, radius)
        ax.plot(xs, ys, label=name, **styles.get(name, {}))
    n = len(poses)
    for j, pose in enumerate(poses):
        C = _triangle(design, pose)
        strong = highlight is None or j == highlight
        ax.fill(C[:, 0], C[:, 1], facecolor=COLORS["platform_face"], alpha=0.5 if strong else 0.12,
                edgecolor=COLORS["platform"], lw=2.0 if strong else 0.8,
                label=("platform postures (numbered)" if j == 0 and highlight is None else
                       ("platform" if strong and highlight is not None else None)))
        ax.plot(C[0, 0], C[0, 1], "o", ms=4 if strong else 2.5, color=COLORS["platform"])
        if highlight is None and n > 1:
            g = C.mean(axis=0)
            ax.text(g[0], g[1], str(j + 1), ha="center", va="center", fontsize=9, color=COLORS["platform"],
                    fontweight="bold")
    if extra is not None:
        C = _triangle(design, extra)
        ax.fill(C[:, 0], C[:, 1], facecolor="none", edgecolor="black", lw=1.2, ls=(0, (4, 2)),
                label="home pose of Figure 1 (isolated)")
    ax.set_aspect("equal")
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")


def _facing(pose) -> str:
    """How the platform of ``pose`` faces, in words (Figure 1's faces up), from its R33 and the classes of
    :func:`ppps.atlas.tilt_class`.

    Examples
    --------
    >>> _facing({"q1": 0, "q2": 1, "q3": 0, "q4": 0}), _facing({"q1": 1, "q2": 0, "q3": 0, "q4": 0})
    ('face down', 'face up')
    """
    from .atlas import tilt_class

    q1, q4 = (float(pose[k]) for k in ("q1", "q4"))
    r33 = 2 * q1 * q1 + 2 * q4 * q4 - 1
    kind = tilt_class(r33)
    side = "face down" if r33 < 0 else "face up"
    return {"vertical": "vertical", "tilted": f"tilted, {side}"}.get(kind, side)


def cardanic_figure(design: Design, poses, axes_lines, circles, *, home=None, circles_per_pose=None,
                    elev=28, azim=-62, columns=3):
    """Postures along a self-motion (Figure 2 for the paper's design): small multiples and a 3-D view.

    One plan-view panel per posture (that posture drawn strong, its vertices labelled, the
    others faint), each titled with how its platform faces (face up as in Figure 1, face down, tilted
    or vertical), then a 3-D view of the robot at the first posture with the other postures
    faint.

    Parameters
    ----------
    poses : list of pose dicts along the motion
    axes_lines : list of (point, direction) arrays, the passive joint axes in the plane of motion
    circles : dict name -> (centre (2,), radius): e.g. "centre path", "fixed centrode", "rolling circle"
    home : pose dict, optional; drawn dashed in every panel for comparison
    circles_per_pose : list of such dicts, optional (the rolling circle of each posture)

    Examples
    --------
    >>> from ppps import paper_design, home_pose
    >>> fig = cardanic_figure(paper_design(), [home_pose(paper_design())], [], {})
    >>> len(fig.axes)
    2
    """
    n = max(len(poses), 1)
    cols = min(columns, n)
    rows = -(-n // cols)
    fig = plt.figure(figsize=(7.0, 2.45 * rows + 3.9))
    gs = fig.add_gridspec(rows + 1, cols, height_ratios=[1.0] * rows + [1.75], hspace=0.22, wspace=0.08)
    lines = [(np.asarray(p, float), np.asarray(d, float)) for p, d in axes_lines]
    reach = 1.6 * max(1.0, float(design.edge))
    tri = [_triangle(design, p) for p in poses]
    pts = np.vstack([t[:, :2] for t in tri] + [np.zeros((1, 2))])
    for centre, radius in circles.values():
        pts = np.vstack([pts, np.asarray(centre)[None, :2] + radius, np.asarray(centre)[None, :2] - radius])
    lo, hi = pts.min(axis=0) - 0.15, pts.max(axis=0) + 0.15
    first = None
    for j, C in enumerate(tri):
        ax = fig.add_subplot(gs[j // cols, j % cols], sharex=first, sharey=first)
        first = first or ax
        own = dict(circles)
        if circles_per_pose is not None:
            own.update(circles_per_pose[j])
        for point, direction in lines:
            seg = np.array([point - reach * direction, point + reach * direction])
            ax.plot(seg[:, 0], seg[:, 1], color=COLORS["passive"], lw=0.9, ls="--")
        for name, (centre, radius) in own.items():
            xs, ys = _circle_xy(centre, radius)
            ax.plot(xs, ys, lw=1.0, **{"centre path": dict(color=COLORS["accent"]),
                                       "fixed centrode": dict(color=COLORS["base"], ls=":"),
                                       "rolling circle": dict(color=COLORS["actuated"], ls="-.")}.get(name, {}))
        for k, other in enumerate(tri):
            if k != j:
                ax.fill(other[:, 0], other[:, 1], facecolor="none", edgecolor=COLORS["platform"], lw=0.5, alpha=0.35)
        if home is not None:
            H = _triangle(design, home)
            ax.fill(H[:, 0], H[:, 1], facecolor="none", edgecolor="black", lw=0.9, ls=(0, (3, 2)))
        ax.fill(C[:, 0], C[:, 1], facecolor=COLORS["platform_face"], edgecolor=COLORS["platform"], lw=1.8, alpha=0.9)
        g = C[:, :2].mean(axis=0)
        for i, c in enumerate(C, start=1):
            off = c[:2] - g
            off = off / (np.linalg.norm(off) or 1.0) * 0.16 * max(1.0, float(design.edge))
            ax.text(c[0] + off[0], c[1] + off[1], f"$C_{i}$", fontsize=10.5, ha="center", va="center")
        ax.set_title(f"posture {j + 1}, {_facing(poses[j])}", fontsize=10.5, pad=2)
        ax.set_aspect("equal")
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.tick_params(labelsize=9.5, length=2)
        if j % cols:
            ax.tick_params(labelleft=False)
        if j // cols != rows - 1 and j + cols < n:
            ax.tick_params(labelbottom=False)
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    handles = [Patch(facecolor=COLORS["platform_face"], edgecolor=COLORS["platform"], label="platform"),
               Line2D([], [], color=COLORS["passive"], ls="--", label="passive joint axes")]
    handles += [Line2D([], [], lw=1.0, label=name, **{"centre path": dict(color=COLORS["accent"]),
                                                       "fixed centrode": dict(color=COLORS["base"], ls=":"),
                                                       "rolling circle": dict(color=COLORS["actuated"], ls="-.")}.get(name, {}))
                for name in circles]
    if home is not None:
        handles.append(Line2D([], [], color="black", lw=0.9, ls=(0, (3, 2)), label="home pose of Figure 1"))
    ax3 = fig.add_subplot(gs[rows, :], projection="3d")
    if poses:
        draw_robot(ax3, design, poses[0], labels=False)
        for C in tri[1:]:
            from mpl_toolkits.mplot3d.art3d import Poly3DCollection
            ax3.add_collection3d(Poly3DCollection([C], facecolor="none", edgecolor=COLORS["platform"],
                                                  linewidth=0.6, alpha=0.5))
    r = float(design.base_radius) * 1.1
    ax3.set_xlim(-r, r)
    ax3.set_ylim(-r, r)
    zs = np.concatenate([t[:, 2] for t in tri]) if tri else np.zeros(1)
    zmid = float(zs.mean())
    ax3.set_zlim(zmid - 1.0, zmid + 1.0)
    ax3.set_box_aspect((1, 1, 0.4), zoom=1.25)
    ax3.set_xlabel("$x$", labelpad=-4)
    ax3.set_ylabel("$y$", labelpad=-4)
    ax3.set_zlabel("$z$", labelpad=-6)
    ax3.tick_params(labelsize=9.5, pad=0)
    from matplotlib.ticker import MaxNLocator
    ax3.xaxis.set_major_locator(MaxNLocator(5))
    ax3.yaxis.set_major_locator(MaxNLocator(5))
    ax3.set_zticks(np.round([zmid - 1.0, zmid, zmid + 1.0], 2))
    ax3.view_init(elev=elev, azim=azim)
    ax3.set_title(f"the robot at posture 1, platform {_facing(poses[0])} (other postures outlined)" if poses else
                  "the robot", fontsize=10.5)
    fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False, fontsize=9.5, bbox_to_anchor=(0.5, 0.0))
    fig.subplots_adjust(left=0.07, right=0.98, top=0.97, bottom=0.07)
    return fig


def cardanic_animation(design: Design, poses, axes_lines, circles_per_frame, *, dpi=60):
    """An animation (plan view) of the Cardanic self-motion, one frame per pose.

    ``circles_per_frame`` is a list (one per pose) of dicts as in :func:`cardanic_figure`
    (the rolling circle moves with the platform).  Returns a
    ``matplotlib.animation.FuncAnimation``; call ``.to_jshtml()`` for a page that
    plays offline.
    """
    from matplotlib.animation import FuncAnimation
    fig, ax = plt.subplots(figsize=(3.6, 3.6), dpi=dpi)
    lines = [(np.asarray(p, float), np.asarray(d, float)) for p, d in axes_lines]
    everything = np.array([_triangle(design, p)[:, :2] for p in poses]).reshape(-1, 2)
    lo, hi = everything.min(axis=0) - 0.5, everything.max(axis=0) + 0.5

    def frame(j):
        ax.clear()
        _plan_view(ax, design, [poses[j]], lines, circles_per_frame[j], highlight=0)
        ax.set_xlim(lo[0], hi[0])
        ax.set_ylim(lo[1], hi[1])
        ax.set_title(f"frame {j + 1}/{len(poses)}", fontsize=9)
        return []

    fig.subplots_adjust(left=0.2, bottom=0.16, right=0.97, top=0.9)
    anim = FuncAnimation(fig, frame, frames=len(poses), interval=120, blit=False)
    plt.close(fig)
    return anim


def solution_map_figure(panels):
    """Maps of the number of real DKM solutions over 2-D slices of the actuated space.

    Parameters
    ----------
    panels : list of dict
        Each with ``u``, ``v`` (1-D grids), ``counts`` (2-D int array, shape (len(v), len(u)),
        -1 = self-motion), ``xlabel``, ``ylabel``, ``title``, and ``locus``: a list of
        (xs, ys) curves or single points where the slice meets the self-motion locus.
    """
    from matplotlib.colors import BoundaryNorm, ListedColormap
    values = [-1, 0, 1, 2, 3, 4]
    cmap = ListedColormap(["#000000", "#f2f2f2", "#c6dbef", "#6baed6", "#fdae6b", "#2171b5"])
    norm = BoundaryNorm([v - 0.5 for v in values] + [4.5], cmap.N)
    fig, axs = plt.subplots(1, len(panels), figsize=(7.0, 3.6), squeeze=False, layout="constrained")
    present = set()
    for ax, p in zip(axs[0], panels):
        u, v = np.asarray(p["u"]), np.asarray(p["v"])
        present |= {int(c) for c in np.unique(p["counts"])}
        im = ax.pcolormesh(u, v, p["counts"], cmap=cmap, norm=norm, shading="nearest", rasterized=True)
        for k, (xs, ys) in enumerate(p["locus"]):
            xs, ys = np.atleast_1d(xs), np.atleast_1d(ys)
            style = dict(color=COLORS["accent"], lw=2.2) if xs.size > 1 else dict(color=COLORS["accent"],
                                                                                   marker="*", ms=13, ls="none")
            ax.plot(xs, ys, label="self-motion locus" if k == 0 else None, **style)
        ax.set_xlabel(p["xlabel"])
        ax.set_ylabel(p["ylabel"])
        ax.set_title(p["title"], fontsize=10)
        ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    present |= {-1}
    cb = fig.colorbar(im, ax=axs[0].tolist(), ticks=values, shrink=0.9)
    cb.ax.set_yticklabels([("self-motion" if v == -1 else f"{v} mode" + ("s" if v != 1 else ""))
                           + ("" if v in present else " (none)") for v in values])
    cb.set_label("real assembly modes")
    return fig


def perturbation_figure(studies):
    """What a numerical solver sees near the self-motion, for several perturbation directions.

    Parameters
    ----------
    studies : dict label -> list of records from :func:`ppps.dkm.perturbation_study`
        (eps > 0 only).  Three panels: number of real modes, largest condition number
        of the actuated Jacobian, and the real parts of the DKM polynomial's roots in rho_1x.
    """
    fig, axs = plt.subplots(3, 1, figsize=(7.0, 9.4), sharex=True)
    markers = ["o", "s", "^", "D"]
    for k, (label, recs) in enumerate(studies.items()):
        eps = np.array([r["eps"] for r in recs])
        m = markers[k % len(markers)]
        flagged = np.array([r["positive_dimensional"] for r in recs])
        counts = np.array([r["count"] for r in recs], dtype=float)
        real_roots = np.array([np.sum(np.abs(np.imag(r["roots"])) < 1e-8 * (1 + np.abs(r["roots"]))) for r in recs])
        shift = 0.08 * (k - 1)
        axs[0].semilogx(eps, np.where(flagged, 5.0, counts) + shift, marker=m, ms=5, lw=1, color=f"C{k}",
                        label=label + " (closed form)")
        axs[0].semilogx(eps, real_roots + shift, marker=m, ms=4, lw=0.8, ls=":", mfc="none", color=f"C{k}",
                        label="real roots of the polynomial" if k == 0 else None)
        conds = [max(r["conditions"]) if r["conditions"] else np.nan for r in recs]
        axs[1].loglog(eps, np.where(flagged, np.nan, conds), marker=m, ms=4, lw=1, label=label)
        for j, r in enumerate(recs):
            real = np.real(r["roots"][np.abs(np.imag(r["roots"])) < 1e-8 * (1 + np.abs(r["roots"]))])
            axs[2].semilogx(np.full(real.shape, r["eps"]), real + shift / 4, ls="none", marker=m, ms=4,
                            color=f"C{k}", label=label if j == 0 else None)
    axs[0].set_ylabel("number of solutions")
    axs[0].set_yticks([0, 1, 2, 3, 4, 5])
    axs[0].set_yticklabels(["0", "1", "2", "3", "4", "self-motion\nreported"])
    axs[0].set_ylim(-0.3, 5.6)
    axs[1].set_ylabel("largest condition\nnumber of the Jacobian")
    axs[2].set_ylabel(r"real roots $\rho_{1x}$")
    axs[2].set_xlabel(r"distance $\varepsilon$ from the self-motion conditions")
    for ax in axs:
        ax.grid(True, which="major", alpha=0.3)
    # the legend above the panels, in the figure's text size (inside the top panel it would cover its points)
    handles, labels = axs[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", ncol=1, frameon=False, fontsize=10, bbox_to_anchor=(0.5, 1.0))
    fig.tight_layout(rect=(0, 0, 1, 1 - 1.0 / 9.4))
    return fig


def animation_html(anim, frame_format: str = "png") -> str:
    """The animation as self-contained HTML/JavaScript (frames embedded; plays without a network)."""
    if frame_format not in ("png", "jpeg"):
        raise ValueError(f"frame_format must be 'png' or 'jpeg', got {frame_format!r}")
    with matplotlib.rc_context({"animation.frame_format": frame_format}):
        return anim.to_jshtml(default_mode="loop", embed_frames=True)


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
    section by the plane q3 = 0, where tangencies show as touching curves.  Surfaces of revolution about the q4 axis
    are drawn from their profile; any other surface (numeric coefficients) from
    :func:`ppps.singularity.surface_mesh`, with its trace on q3 = 0 as a contour.

    Parameters
    ----------
    curves : list of (label, array of shape (n, 3))
        Sampled curves of the locus (e.g. the circle), in (q2, q3, q4).
    points : list of (label, (q2, q3, q4)) or (label, list of (q2, q3, q4))
        Isolated orientations of the locus: a point, or the points of one orientation (on the unit sphere, q and
        -q are one rotation: ``ppps.orientations.orientations_modulo_sign``), drawn with one marker and one label.
    surfaces : list of (label, SymPy polynomial in q2, q3, q4)
        The singularity surfaces (numeric coefficients), drawn inside the unit ball.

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
        try:
            profile = _revolution_profile(f, q4_grid)
        except ValueError:
            profile = None
        if profile is None:
            # any other surface: its mesh inside the ball, and the contour of its trace on q3 = 0
            import sympy as sp
            from . import symbols as S
            from .singularity import surface_mesh
            X, Y, Z = surface_mesh(f, 50)
            ax.plot_surface(X, Y, Z, color=c, alpha=0.28, linewidth=0, shade=False)
            g = np.linspace(-1, 1, 401)
            G2, G4 = np.meshgrid(g, g)
            fn = sp.lambdify((S.q2, S.q4), sp.expand(f).subs(S.q3, 0), "numpy")
            vals = np.broadcast_to(np.asarray(fn(G2, G4), dtype=float), G2.shape).copy()
            vals[G2**2 + G4**2 > 1] = np.nan
            sec.contour(G2, G4, vals, levels=[0], colors=[c], linewidths=1.8)
            handles.append(Line2D([], [], color=c, linewidth=1.8, label=label))
            continue
        for br in profile:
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
    for k, (label, group) in enumerate(points):
        m = markers[k % len(markers)]
        for p in np.asarray(group, dtype=float).reshape(-1, 3):
            ax.scatter(*p, s=45, color="black", marker=m, depthshade=False, zorder=11)
            if abs(p[1]) < 1e-9:
                sec.scatter(p[0], p[2], s=45, color="black", marker=m, zorder=11)
        handles.append(Line2D([], [], color="black", marker=m, linestyle="none", label=label))
    ax.set_xlabel("$q_2$", labelpad=-6)
    ax.set_ylabel("$q_3$", labelpad=-6)
    ax.set_zlabel("$q_4$", labelpad=-6)
    for setter in (ax.set_xticks, ax.set_yticks, ax.set_zticks):
        setter([-1, 0, 1])
    ax.tick_params(pad=-2, labelsize=9)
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
    fig.legend(handles=handles, loc="lower center", ncol=2, frameon=False, fontsize=9.5)
    fig.subplots_adjust(left=0.0, right=0.98, bottom=0.27, top=0.94, wspace=0.3)
    return fig


# ---------------------------------------------------------------------------
# Parallel singularities (paper, section 3, Figure 3).
# ---------------------------------------------------------------------------

def singularity_surfaces_figure(surfaces, labels, *, resolution=60, elev=22, azim=-58, title=None, keep=None):
    """The singularity surfaces in (q2, q3, q4) inside the unit ball (regenerates the paper's Figure 3).

    Parameters
    ----------
    surfaces : list of SymPy polynomials in q2, q3, q4 (from ``ppps.singularity_surfaces``), of any degree
    labels : list of str, one legend entry per surface
    resolution : int, samples per surface parameter
    keep : optional function mapping points (n, 3) to a boolean mask; points outside it are not drawn
        (e.g. ``lambda u: ppps.singularity.singular_mask(factors, u)`` to draw only the singular part)

    Examples
    --------
    >>> from ppps import paper_design, singularity_surfaces
    >>> fig = singularity_surfaces_figure(singularity_surfaces(paper_design()), ["a", "b"], resolution=12)
    >>> fig.axes[0].get_xlabel()
    '$q_2$'
    """
    from matplotlib.patches import Patch
    from .singularity import kept_sheets

    if len(labels) != len(surfaces):
        raise ValueError(f"need one label per surface: {len(surfaces)} surfaces, {len(labels)} labels")
    palette = [COLORS["surface_a"], COLORS["surface_b"], COLORS["platform"], COLORS["accent"], "#9467bd"]
    fig = plt.figure(figsize=(7.0, 6.0))
    ax = fig.add_subplot(projection="3d")
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 37), np.linspace(0, np.pi, 19))
    ax.plot_wireframe(np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v), color="0.75", linewidth=0.4,
                      rstride=2, cstride=2)
    handles = []
    for k, (f, label) in enumerate(zip(surfaces, labels)):
        color = palette[k % len(palette)]
        for pts in kept_sheets(f, resolution, keep):
            X, Y, Z = pts[..., 0], pts[..., 1], pts[..., 2]
            stride = 1 if np.isnan(X).any() else max(1, resolution // 20)   # sampled sheets end at folds: full detail
            ax.plot_surface(X, Y, Z, color=color, alpha=0.32, linewidth=0.25 if stride > 1 else 0.0, edgecolor=color,
                            shade=True, rstride=stride, cstride=stride)
        handles.append(Patch(facecolor=color, edgecolor=color, alpha=0.6, label=label))
    handles.append(Patch(facecolor="white", edgecolor="0.6", label="unit sphere $q_2^2+q_3^2+q_4^2=1$"))
    ax.set_xlim(-1, 1)
    ax.set_ylim(-1, 1)
    ax.set_zlim(-1, 1)
    ax.set_box_aspect((1, 1, 1))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):   # three ticks: neighbouring axes' end labels must not touch
        axis.set_ticks([-1, 0, 1])
    ax.tick_params(labelsize=9.5, pad=1)
    ax.set_xlabel("$q_2$", labelpad=2)
    ax.set_ylabel("$q_3$", labelpad=2)
    ax.set_zlabel("$q_4$", labelpad=2)
    ax.view_init(elev=elev, azim=azim)
    ax.legend(handles=handles, loc="upper left", frameon=False)
    if title:
        ax.set_title(title)
    fig.subplots_adjust(left=0.0, right=0.95, bottom=0.02, top=0.97)
    return fig


def _label_vertices(ax, points, min_gap=0.15):
    """Label the plan-view vertices C_i outwards from their centroid; vertices closer than
    ``min_gap`` (e.g. above one another when the platform is vertical) share one label."""
    centre = points.mean(axis=0)
    done = set()
    for i in range(len(points)):
        if i in done:
            continue
        group = [j for j in range(len(points)) if j not in done and np.linalg.norm(points[j] - points[i]) < min_gap]
        done.update(group)
        out = points[i] - centre
        if np.linalg.norm(out) < 1e-9:
            out = np.array([1.0, 0.0])
        out = out / np.linalg.norm(out)
        text = ", ".join(f"$C_{j + 1}$" for j in group)
        if len(group) > 1:   # stacked vertices: label below the point, clear of the axes
            ax.annotate(text, points[i], textcoords="offset points", xytext=(0, -14), fontsize=10, ha="center", va="top")
            continue
        ax.annotate(text, points[i], textcoords="offset points", xytext=tuple(12 * out), fontsize=10,
                    ha="left" if out[0] >= 0 else "right", va="bottom" if out[1] >= 0 else "top")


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
        ax.tick_params(labelsize=9.5, pad=-2)
        ax.view_init(elev=24, azim=-72)
        ax.set_title(title, fontsize=11)
        top = fig.add_subplot(grid[1, k])
        p = validate_pose(pose)
        R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
        P = np.array([p["x"], p["y"], p["z"]])
        C = np.array([R @ _design_np(design, V) + P for V in platform_points(design)])
        top.fill(C[:, 0], C[:, 1], facecolor=COLORS["platform_face"], edgecolor=COLORS["platform"], lw=2,
                 label="platform (plan view)")
        for i in (1, 2, 3):
            F = _frame_np(design, i)
            ey = F[:, 1]
            line = np.array([C[i - 1] - 3 * ey, C[i - 1] + 3 * ey])
            top.plot(line[:, 0], line[:, 1], color=COLORS["actuated"], lw=1.0, ls="--",
                     label="horizontal constraint lines" if i == 1 else None)
        _label_vertices(top, C[:, :2])
        top.set_xlim(-1.6, 1.6)
        top.set_ylim(-1.6, 1.6)
        top.set_aspect("equal")
        top.set_xlabel("$x$")
        top.set_ylabel("$y$")
        if k == 0:
            top.legend(loc="lower left", fontsize=9.5, frameon=True)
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
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    ax.semilogy(scan["s"], scan["sigma"], color="black", lw=1.4, label=r"$\sigma_{\min}(\mathbf{A})$")
    for k, (roots, label) in enumerate(zip(scan["roots"], labels)):
        for j, s in enumerate(roots):
            ax.axvline(s, color=palette[k % len(palette)], ls="--", lw=1.2, label=label if j == 0 else None)
    ax.set_xlabel("angle $\\alpha$ along the great circle $q(\\alpha) = q^{(0)}\\cos\\alpha + q^{(1)}\\sin\\alpha$ (rad)")
    ax.set_ylabel(r"smallest singular value of $\mathbf{A}$")
    ax.set_xlim(scan["s"][0], scan["s"][-1])
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=10, ncol=2, frameon=False)
    fig.tight_layout()
    return fig


def uncontrolled_twist_figure(design: Design, poses, twists, titles, *, reach=1.4):
    """The platform at one singular pose per family with the twist that no actuator controls.

    Each panel is a 3-D view of the platform (the legs left out for clarity) with the screw
    axis of the uncontrolled twist (dash-dotted) and an arrow along the angular velocity placed
    on the axis; a pure translation is drawn as an arrow at the centroid.

    Parameters
    ----------
    design : Design
    poses : list of pose dictionaries
    twists : list of ``ppps.singularity.Twist`` (one per pose)
    titles : list of str

    Examples
    --------
    >>> from ppps import paper_design
    >>> from ppps.singularity import uncontrolled_twists
    >>> q = [2**-0.5, 0, 0, 2**-0.5]
    >>> pose = dict(x=0.0, y=0.0, z=0.0, q1=q[0], q2=0.0, q3=0.0, q4=q[3])
    >>> fig = uncontrolled_twist_figure(paper_design(), [pose], uncontrolled_twists(paper_design(), q), ["a"])
    >>> len(fig.axes)
    1
    """
    if not (len(poses) == len(twists) == len(titles)) or not poses:
        raise ValueError("need one twist and one title per pose, and at least one pose")
    n = len(poses)
    fig = plt.figure(figsize=(3.6 * n, 3.8))
    for k, (pose, tw, title) in enumerate(zip(poses, twists, titles)):
        ax = fig.add_subplot(1, n, k + 1, projection="3d")
        p = validate_pose(pose)
        R = rotation_matrix((p["q1"], p["q2"], p["q3"], p["q4"]))
        P = np.array([p["x"], p["y"], p["z"]], dtype=float)
        C = np.array([R @ _design_np(design, V) + P for V in platform_points(design)])
        centre = C.mean(axis=0)
        tri = np.vstack([C, C[:1]])
        ax.plot(tri[:, 0], tri[:, 1], tri[:, 2], color=COLORS["platform"], lw=2)
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
        ax.add_collection3d(Poly3DCollection([C], facecolor=COLORS["platform_face"], alpha=0.6))
        for i in range(3):
            ax.text(*(C[i] + 0.3 * (C[i] - centre)), f"$C_{i + 1}$", fontsize=9, ha="center", va="center")
        point, direction = tw.axis(P)
        if tw.is_translation:
            ax.quiver(*centre, *(0.8 * direction), color=COLORS["accent"], lw=2)
        else:
            foot = point + ((centre - point) @ direction) * direction
            line = np.array([foot - reach * direction, foot + reach * direction])
            ax.plot(line[:, 0], line[:, 1], line[:, 2], color=COLORS["accent"], lw=1.6, ls="-.")
            ax.quiver(*foot, *(0.4 * direction), color=COLORS["accent"], lw=2.2, arrow_length_ratio=0.3)   # short of the vertices
        lim = 1.1
        ax.set_xlim(centre[0] - lim, centre[0] + lim)
        ax.set_ylim(centre[1] - lim, centre[1] + lim)
        ax.set_zlim(centre[2] - lim, centre[2] + lim)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_zticks([])
        ax.set_xlabel("$x$", labelpad=-12)
        ax.set_ylabel("$y$", labelpad=-12)
        ax.set_zlabel("$z$", labelpad=-12)
        ax.view_init(elev=22, azim=-60)
        ax.set_title(title, fontsize=10)
    fig.subplots_adjust(left=0.0, right=1.0, bottom=0.02, top=0.9, wspace=0.05)
    return fig
