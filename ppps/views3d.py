"""Interactive 3-D views of the paper's Figures 1, 3 and 4, to turn and zoom in a browser.

Each builder takes the same data as the static figure of :mod:`ppps.figures` and returns a
:class:`plotly.graph_objects.Figure`; :func:`view_html` turns it into an HTML fragment that
needs only one copy of ``plotly.min.js`` loaded by the page (no network, no inlined library,
no MathJax).  The static figures stay the reference (print, PDF); these views add rotation,
zoom and, for Figure 1, a slider that moves the robot through a self-motion of its design.

Labels may be written in the notebooks' LaTeX (``$q_2$``): :func:`plain_label` turns the simple
TeX used there into Unicode text, since the views are drawn without MathJax.
"""
from __future__ import annotations

import re

import numpy as np

from .design import Design
from .geometry import base_points, leg_frame, numeric_value, platform_points, rotation_matrix
from .kinematics import home_pose, inverse_kinematics, validate_pose

__all__ = ["plain_label", "robot_geometry", "self_motion_poses", "robot_view", "singularity_surfaces_view",
           "self_motion_locus_view", "view_html"]

#: the colours of :data:`ppps.figures.COLORS` (repeated here so that this module needs no matplotlib)
ACTUATED, PASSIVE, PLATFORM, BASE, ACCENT = "#1f5fbf", "#8c8c8c", "#2ca02c", "#444444", "#d62728"
SURFACE_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"]
HEIGHT = 520

_SUB = str.maketrans("0123456789+-=()ix", "₀₁₂₃₄₅₆₇₈₉₊₋₌₍₎ᵢₓ")
_SUP = str.maketrans("0123456789+-=()", "⁰¹²³⁴⁵⁶⁷⁸⁹⁺⁻⁼⁽⁾")
_MACROS = {r"\geq": "≥", r"\ge": "≥", r"\leq": "≤", r"\le": "≤", r"\pm": "±", r"\cdot": "·", r"\times": "×",
           r"\pi": "π", r"\theta": "θ", r"\varphi": "φ", r"\phi": "φ", r"\rho": "ρ", r"\sigma": "σ",
           r"\Sigma": "Σ", r"\Delta": "Δ", r"\Gamma": "Γ", r"\gamma": "γ", r"\lambda": "λ",
           r"\min": "min", r"\circ": "°", r"\quad": " ", r"\,": " ", r"\;": " ", r"\ ": " ", r"\infty": "∞"}


def plain_label(text: str) -> str:
    """A label in the notebooks' inline TeX as plain Unicode text (for views drawn without MathJax).

    Dollar signs are dropped, sub- and superscripts of digits and single letters become Unicode
    sub- and superscripts, and a few macros become their symbols; anything else is left as it is.

    Examples
    --------
    >>> plain_label(r"self-motion circle $q_4 = 0,\\ q_2^2 + q_3^2 = 1$")
    'self-motion circle q₄ = 0, q₂² + q₃² = 1'
    >>> plain_label(r"quaternion ball ($q_1 \\geq 0$)")
    'quaternion ball (q₁ ≥ 0)'
    """
    out = str(text).replace("$", "")
    for macro in sorted(_MACROS, key=len, reverse=True):
        out = re.sub(re.escape(macro) + (r"(?![A-Za-z])" if macro[-1].isalpha() else ""), _MACROS[macro], out)
    out = re.sub(r"_\{([0-9+\-=()ix]+)\}|_([0-9ix])", lambda m: (m.group(1) or m.group(2)).translate(_SUB), out)
    out = re.sub(r"\^\{([0-9+\-=()]+)\}|\^([0-9])", lambda m: (m.group(1) or m.group(2)).translate(_SUP), out)
    out = re.sub(r"\\(mathbf|mathrm|text|operatorname)\{([^{}]*)\}", r"\2", out)
    return re.sub(r"[{}]", "", out)


def _vec(design: Design, v) -> np.ndarray:
    return np.array([numeric_value(design, c) for c in v], dtype=float)


def robot_geometry(design: Design, pose, rail: float = 0.9) -> dict:
    """Points of the robot at ``pose`` (the drawing of the paper's Figure 1), as float arrays.

    Leg i starts at its base point A_i, moves by rho_iy along its frame's y axis to B_i and by
    rho_iz along its z axis to D_i (the actuated joints), then along its x axis to the platform
    vertex C_i (the passive joint), as in Eqs. (1)-(6) and (11); the joint values are those of
    :func:`ppps.inverse_kinematics`.

    Returns
    -------
    dict
        ``A``, ``B``, ``D``, ``C`` (3 x 3 arrays, one row per leg) and ``rails``: for each
        actuated joint, the two ends of its rail (length ``2 * rail``).

    Examples
    --------
    >>> from ppps import paper_design
    >>> g = robot_geometry(paper_design(), home_pose(paper_design()))
    >>> bool(np.allclose(g["B"], g["A"]) and np.allclose(g["C"][:, 2], 0))
    True
    """
    p = {k: float(numeric_value(design, v)) for k, v in validate_pose(pose).items()}
    joints = inverse_kinematics(design, p)
    A = np.array([_vec(design, a) for a in base_points(design)])
    B, D, C, rails = [], [], [], []
    for i in (1, 2, 3):
        F = np.array([[numeric_value(design, c) for c in row] for row in leg_frame(design, i).tolist()], dtype=float)
        ey, ez = F[:, 1], F[:, 2]
        b = A[i - 1] + joints[f"rho{i}y"] * ey
        d = b + joints[f"rho{i}z"] * ez
        B.append(b)
        D.append(d)
        C.append(F @ np.array([joints[f"rho{i}x"], joints[f"rho{i}y"], joints[f"rho{i}z"]]))
        rails += [(A[i - 1] - rail * ey, A[i - 1] + rail * ey), (b - rail * ez, b + rail * ez)]
    return {"A": A, "B": np.array(B), "D": np.array(D), "C": np.array(C), "rails": rails}


def self_motion_poses(design: Design, n: int = 24, rng=None) -> tuple[list, str]:
    """Poses along one self-motion of ``design``, or, when it has none, along a turn of its home pose.

    The self-motion is the Cardanic family (paper, section 2.2, Figure 2) through real actuated values
    on the first real component of :func:`ppps.self_motion_conditions` (the home actuated values when
    they lie on it, otherwise a point drawn with ``rng``).  A design without a real component gets the
    home pose (Figure 1) turned about the vertical axis through the platform's centroid.

    Returns
    -------
    (poses, what) : a list of ``n`` pose dictionaries and a short description of the motion

    Examples
    --------
    >>> from ppps import paper_design
    >>> poses, what = self_motion_poses(paper_design(), n=6)
    >>> len(poses), what
    (6, 'self-motion at the home actuated values')
    """
    from . import selfmotion as sm

    if not isinstance(n, int) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    real = [c for c in sm.self_motion_conditions(design) if c.real]
    home = {k: float(numeric_value(design, v)) for k, v in home_pose(design).items()}
    if real:
        zero = {str(s): 0.0 for s in ("rho1y", "rho1z", "rho2y", "rho2z", "rho3y", "rho3z")}
        on_home = all(abs(float(design.field.numeric(g).subs({k: 0 for k in g.free_symbols}))) < 1e-12
                      for g in real[0].exact_generators())
        actuated = zero if on_home else sm.component_point(design, real[0], rng if rng is not None else np.random.default_rng(0))
        poses = sm.cardanic_drawing(design, actuated, n=n)["poses"]
        return [dict(p) for p in poses], ("self-motion at the home actuated values" if on_home
                                          else "self-motion at actuated values on a real component")
    V = np.array([_vec(design, v) for v in platform_points(design)])
    g = np.array([home["x"], home["y"], home["z"]]) + V.mean(axis=0)
    poses = []
    for phi in 2 * np.pi * np.arange(n) / n:
        q = (np.cos(phi / 2), 0.0, 0.0, np.sin(phi / 2))
        P = g - np.asarray(rotation_matrix(q), dtype=float) @ V.mean(axis=0)
        poses.append(dict(x=P[0], y=P[1], z=P[2], q1=q[0], q2=q[1], q3=q[2], q4=q[3]))
    return poses, "home pose turned about the vertical axis"


def _polyline(segments):
    """x, y, z lists of several segments joined by gaps (None), for one line trace."""
    xs, ys, zs = [], [], []
    for seg in segments:
        for p in seg:
            xs.append(float(p[0]))
            ys.append(float(p[1]))
            zs.append(float(p[2]))
        xs.append(None)
        ys.append(None)
        zs.append(None)
    return xs, ys, zs


def _robot_traces(design: Design, pose):
    import plotly.graph_objects as go

    g = robot_geometry(design, pose)
    A, B, D, C = g["A"], g["B"], g["D"], g["C"]

    def line(segments, color, width, name, dash=None, legend=True):
        x, y, z = _polyline(segments)
        return go.Scatter3d(x=x, y=y, z=z, mode="lines", name=name, showlegend=legend, hoverinfo="skip",
                            line=dict(color=color, width=width, dash=dash))

    def markers(points, color, face, name, symbol="square"):
        return go.Scatter3d(x=points[:, 0], y=points[:, 1], z=points[:, 2], mode="markers", name=name,
                            showlegend=False, hoverinfo="name",
                            marker=dict(size=5, color=face, symbol=symbol, line=dict(color=color, width=2)))

    tri = np.vstack([C, C[:1]])
    return [
        line([np.vstack([A, A[:1]])], BASE, 2, "base", dash="dot", legend=False),
        line(g["rails"], ACTUATED, 1, "rails", dash="dash", legend=False),
        line([[A[i], B[i], D[i]] for i in range(3)], ACTUATED, 7, "actuated prismatic joints"),
        markers(np.vstack([B, D]), ACTUATED, ACTUATED, "actuated joint"),
        line([[D[i], C[i]] for i in range(3)], PASSIVE, 6, "passive prismatic joints"),
        markers((D + C) / 2, PASSIVE, "#ffffff", "passive joint"),
        go.Mesh3d(x=C[:, 0], y=C[:, 1], z=C[:, 2], i=[0], j=[1], k=[2], color="#9be39b", opacity=0.6,
                  name="mobile platform", hoverinfo="skip", showlegend=False),
        line([tri], PLATFORM, 5, "mobile platform"),
        go.Scatter3d(x=A[:, 0], y=A[:, 1], z=A[:, 2], mode="markers+text", text=["A₁", "A₂", "A₃"],
                     textposition="bottom center", name="base points", showlegend=False, hoverinfo="text",
                     marker=dict(size=4, color=BASE, symbol="diamond")),
        go.Scatter3d(x=C[:, 0], y=C[:, 1], z=C[:, 2] + 0.12, mode="text", text=["C₁", "C₂", "C₃"],
                     name="vertices", showlegend=False, hoverinfo="skip"),
    ]


def _scene(ranges, aspect, titles=("x", "y", "z"), eye=(0.55, -1.7, 0.9)):
    return dict(xaxis=dict(title=titles[0], range=list(ranges[0])), yaxis=dict(title=titles[1], range=list(ranges[1])),
                zaxis=dict(title=titles[2], range=list(ranges[2])), aspectmode="manual",
                aspectratio=dict(x=aspect[0], y=aspect[1], z=aspect[2]),
                camera=dict(eye=dict(x=eye[0], y=eye[1], z=eye[2])))


def _layout(fig, title=None):
    fig.update_layout(height=HEIGHT, autosize=True, margin=dict(l=0, r=0, t=30 if title else 0, b=0),
                      title=dict(text=title, font=dict(size=13)) if title else None,
                      legend=dict(x=0, y=1, bgcolor="rgba(255,255,255,0.7)", font=dict(size=11)),
                      paper_bgcolor="white", font=dict(family="sans-serif"))
    return fig


def robot_view(design: Design, poses, *, labels=None, title=None, slider_label="posture"):
    """The robot (paper's Figure 1) in 3-D, with a slider and a play button that step through ``poses``.

    Parameters
    ----------
    design : Design
    poses : list of pose dictionaries (x, y, z, q1..q4), at least one; e.g. from :func:`self_motion_poses`
    labels : optional list of str, one slider label per pose (default 1, 2, ...)
    title : optional str (plain text or the notebooks' inline TeX, see :func:`plain_label`)

    Examples
    --------
    >>> from ppps import paper_design
    >>> fig = robot_view(paper_design(), [home_pose(paper_design())])
    >>> len(fig.frames), fig.layout.scene.xaxis.title.text
    (1, 'x')
    """
    import plotly.graph_objects as go

    poses = list(poses)
    if not poses:
        raise ValueError("robot_view needs at least one pose")
    labels = [str(k + 1) for k in range(len(poses))] if labels is None else [plain_label(s) for s in labels]
    if len(labels) != len(poses):
        raise ValueError(f"need one label per pose: {len(poses)} poses, {len(labels)} labels")
    frames = [go.Frame(data=_robot_traces(design, p), name=f"f{k}") for k, p in enumerate(poses)]
    fig = go.Figure(data=frames[0].data, frames=frames)
    r = float(design.base_radius) * 1.15
    reach = max([1.0] + [float(np.abs(f.data[7].z[:3]).max()) + 0.3 for f in frames])
    fig.update_layout(scene=_scene(((-r, r), (-r, r), (-reach, reach)), (1, 1, 0.5 * reach / r * 2)))
    if len(poses) > 1:
        step = lambda k: dict(method="animate", label=labels[k],  # noqa: E731
                              args=[[f"f{k}"], dict(mode="immediate", frame=dict(duration=0, redraw=True),
                                                    transition=dict(duration=0))])
        fig.update_layout(
            sliders=[dict(active=0, currentvalue=dict(prefix=plain_label(slider_label) + ": "), pad=dict(t=10, b=5),
                          steps=[step(k) for k in range(len(poses))])],
            updatemenus=[dict(type="buttons", showactive=False, x=1, xanchor="right", y=1.02, yanchor="bottom",
                              buttons=[dict(label="▶ play", method="animate",
                                            args=[None, dict(frame=dict(duration=120, redraw=True), fromcurrent=True,
                                                             transition=dict(duration=0))])])])
    return _layout(fig, plain_label(title) if title else None)


def _ball_wireframe(n_lon=12, n_lat=7):
    """The unit sphere q2^2 + q3^2 + q4^2 = 1 (q1 = 0) as one light line trace (meridians and parallels)."""
    import plotly.graph_objects as go

    t = np.linspace(0, 2 * np.pi, 73)
    segs = []
    for lon in np.linspace(0, np.pi, n_lon, endpoint=False):
        segs.append(np.c_[np.cos(lon) * np.sin(t), np.sin(lon) * np.sin(t), np.cos(t)])
    for lat in np.linspace(-np.pi / 2, np.pi / 2, n_lat + 2)[1:-1]:
        segs.append(np.c_[np.cos(lat) * np.cos(t), np.cos(lat) * np.sin(t), np.full_like(t, np.sin(lat))])
    x, y, z = _polyline(segs)
    return go.Scatter3d(x=x, y=y, z=z, mode="lines", line=dict(color="#c0c0c0", width=1), hoverinfo="skip",
                        name="unit sphere q₂² + q₃² + q₄² = 1")


def _surface_trace(points, color, name, legend=True):
    import plotly.graph_objects as go

    X, Y, Z = (np.where(np.isnan(points[..., k]), None, points[..., k]) for k in range(3))
    return go.Surface(x=X.tolist(), y=Y.tolist(), z=Z.tolist(), colorscale=[[0, color], [1, color]], showscale=False,
                      opacity=0.55, name=name, showlegend=legend, hoverinfo="name",
                      lighting=dict(ambient=0.7, diffuse=0.5, specular=0.1))


def _quaternion_scene():
    # the unit cube seen from farther than the robot: from the robot's eye its lowest corner and the q2 axis
    # fall below the view's lower edge
    return _scene(((-1.05, 1.05),) * 3, (1, 1, 1), titles=("q₂", "q₃", "q₄"), eye=(0.75, -2.25, 1.2))


def singularity_surfaces_view(surfaces, labels, *, resolution=40, keep=None, title=None):
    """The parallel singularity surfaces in (q2, q3, q4) inside the unit ball (the paper's Figure 3), to turn.

    Same data as :func:`ppps.figures.singularity_surfaces_figure`: the surfaces of Eq. (22) from
    :func:`ppps.singularity_surfaces`, sampled by :func:`ppps.singularity.kept_sheets`; ``keep``
    (points (n, 3) to a boolean mask) hides the points that are not singular.

    Examples
    --------
    >>> from ppps import paper_design, singularity_surfaces
    >>> fig = singularity_surfaces_view(singularity_surfaces(paper_design()), ["a", "b"], resolution=10)
    >>> [t.name for t in fig.data]
    ['unit sphere q₂² + q₃² + q₄² = 1', 'a', 'b']
    """
    import plotly.graph_objects as go
    from .singularity import kept_sheets

    if len(labels) != len(surfaces):
        raise ValueError(f"need one label per surface: {len(surfaces)} surfaces, {len(labels)} labels")
    traces = [_ball_wireframe()]
    for k, (f, label) in enumerate(zip(surfaces, labels)):
        color = SURFACE_COLORS[k % len(SURFACE_COLORS)]
        for j, pts in enumerate(kept_sheets(f, resolution, keep)):
            traces.append(_surface_trace(pts, color, plain_label(label), legend=j == 0))
    fig = go.Figure(data=traces)
    fig.update_layout(scene=_quaternion_scene())
    return _layout(fig, plain_label(title) if title else None)


def self_motion_locus_view(curves, points, surfaces, *, resolution=40, title=None):
    """The self-motion orientations in (q2, q3, q4) with the singularity surfaces (the paper's Figure 4), to turn.

    Same arguments as :func:`ppps.figures.self_motion_locus_figure`: ``curves`` a list of (label,
    array (n, 3)) with NaN rows between pieces, ``points`` a list of (label, (q2, q3, q4)) or (label, list of
    points of one orientation),
    ``surfaces`` a list of (label, polynomial in q2, q3, q4 with numeric coefficients), sampled by
    :func:`ppps.singularity.surface_mesh`.

    Examples
    --------
    >>> from ppps import symbols as S
    >>> t = np.linspace(0, 2 * np.pi, 50)
    >>> fig = self_motion_locus_view([("circle", np.c_[np.cos(t), np.sin(t), 0 * t])], [("origin", (0, 0, 0))],
    ...                              [("ellipsoid", S.q2**2 + S.q3**2 + 2*S.q4**2 - 1)], resolution=10)
    >>> [t.type for t in fig.data]
    ['scatter3d', 'surface', 'scatter3d', 'scatter3d']
    """
    import plotly.graph_objects as go
    from .singularity import surface_mesh

    traces = [_ball_wireframe()]
    for k, (label, f) in enumerate(surfaces):
        X, Y, Z = surface_mesh(f, resolution)
        if np.isnan(X).all():
            continue
        traces.append(_surface_trace(np.stack([X, Y, Z], axis=-1), SURFACE_COLORS[k % len(SURFACE_COLORS)],
                                     plain_label(label)))
    for label, pts in curves:
        pts = np.asarray(pts, dtype=float)
        x, y, z = ([None if np.isnan(v) else float(v) for v in pts[:, k]] for k in range(3))
        traces.append(go.Scatter3d(x=x, y=y, z=z, mode="lines", name=plain_label(label), hoverinfo="name",
                                   line=dict(color=ACCENT, width=7)))
    symbols = ["square", "diamond", "cross", "circle", "x"]
    for k, (label, group) in enumerate(points):  # a point, or the points of one orientation (q and -q), one trace
        p = np.asarray(group, dtype=float).reshape(-1, 3)
        traces.append(go.Scatter3d(x=p[:, 0], y=p[:, 1], z=p[:, 2], mode="markers", name=plain_label(label),
                                   hoverinfo="name", marker=dict(size=5, color="black", symbol=symbols[k % len(symbols)])))
    fig = go.Figure(data=traces)
    fig.update_layout(scene=_quaternion_scene())
    return _layout(fig, plain_label(title) if title else None)


def view_html(fig, name: str, caption: str | None = None) -> str:
    """An HTML fragment showing ``fig``: no plotly.js, no MathJax (the page loads one plotly.min.js).

    The fragment is a ``div.ppps-view3d`` holding the plot (id ``ppps-view-<name>``, so that two
    builds write the same HTML) and an optional one-line ``caption`` (plain text or inline TeX).

    Examples
    --------
    >>> from ppps import paper_design
    >>> html = view_html(robot_view(paper_design(), [home_pose(paper_design())]), "robot")
    >>> 'id="ppps-view-robot"' in html, "plotly.min.js" in html, "cdn" in html
    (True, False, False)
    """
    import html as _html

    if not re.fullmatch(r"[A-Za-z0-9_@-]+", name):
        raise ValueError(f"a view's name is letters, digits, '-', '_' and '@': {name!r}")
    name = name.replace("@", "")  # a template's @run@ token (the driver replaces it by the page's name)
    body = fig.to_html(full_html=False, include_plotlyjs=False, include_mathjax=False, div_id=f"ppps-view-{name}",
                       default_width="100%", default_height=f"{HEIGHT}px",
                       config={"displaylogo": False, "responsive": True,
                               "modeBarButtonsToRemove": ["toImage"]})
    note = f'<p class="ppps-view3d-caption">{_html.escape(plain_label(caption))}</p>' if caption else ""
    return f'<div class="ppps-view3d" data-view="{name}">{body}{note}</div>'
