"""The design atlas's records: one profile per design, the summary table, ``atlas.csv`` and the
``atlas`` list of ``results.json``.

A profile run (``notebooks/05-layout.ipynb``) computes :func:`ppps.atlas.layout_profile` and saves
its record with :func:`save_profile`; the build driver passes the file in the environment variable
``PPPS_PROFILE_FILE`` and keeps it as ``book/<output>.profile.json``.  The summary run
(``notebooks/06-atlas.ipynb``) and the files written after the HTML read these records only.
"""
from __future__ import annotations

import json
import os
from pathlib import Path

from ..typeset import sci

__all__ = ["PROFILE_FILE_VARIABLE", "save_profile", "load_profiles", "summary_frame", "atlas_entries",
           "write_csv", "scientific", "counted", "number_word", "markdown_table", "edge_comparison", "parse", "summary_row", "csv_row", "csv_frame", "CSV_COLUMNS", "CSV_NAME", "check_atlas_parameters", "check_summary_parameters", "SUMMARY_COLUMNS",
           "mechanism_text", "mechanism_table", "structure_cells"]

#: The environment variable naming the file where a profile run writes its record.
PROFILE_FILE_VARIABLE = "PPPS_PROFILE_FILE"
#: The name of the atlas table written next to the built pages.
CSV_NAME = "atlas.csv"
BOOK = Path(__file__).resolve().parents[2] / "book"
#: the summary table's columns (one row per design); the page splits them in two tables
SUMMARY_COLUMNS = ("design", "legs (deg)", "edge", "mechanism", "DKM degree", "home modes", "self-motion components",
                   "real components", "platform along the self-motion", "$R_{33} = \\cos\\beta$", "motion",
                   "det A factors", "surfaces (q1 eliminated)", "unrotated platform singular",
                   "DKM Galois group", "kept joint of degree 2", "aspects", "Figure 1's aspect",
                   "home modes' aspects", "self-motions border", "reached from Figure 1",
                   "non-singular mode change")


def check_atlas_parameters(description, reference, rotated_from) -> None:
    """Reject bad atlas parameters with one line naming the parameter (see :data:`ppps.book.params.SPECIFICATIONS`).

    Examples
    --------
    >>> check_atlas_parameters("The paper's base.", "", [])
    >>> check_atlas_parameters("", "", [])
    Traceback (most recent call last):
    ...
    ppps.book.params.ParameterError: parameter 'description' = '' is not accepted: must be one sentence ending with a full stop; expected a text, one sentence ending with a full stop (what the design is, on its atlas page)
    """
    from .params import check

    check("description", description)
    check("reference", reference)
    check("rotated_from", rotated_from)


def check_summary_parameters(map_step_deg, profiles) -> None:
    """Reject bad parameters of the atlas's summary with one line naming the parameter.

    Examples
    --------
    >>> check_summary_parameters(map_step_deg=10, profiles=["atlas-delta"])
    Traceback (most recent call last):
    ...
    ppps.book.params.ParameterError: parameter 'map_step_deg' = 10 is not accepted: must be a step of at most 5 degrees dividing 360; expected a number, at most 5, dividing 360 (the step of the layout-plane map, in degrees)
    """
    from .params import check

    check("map_step_deg", map_step_deg)
    check("profiles", profiles)


def save_profile(record: dict) -> Path | None:
    """Write a profile record to the file named by ``PPPS_PROFILE_FILE`` (nothing when it is unset)."""
    path = os.environ.get(PROFILE_FILE_VARIABLE)
    if not path:
        return None
    Path(path).write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return Path(path)


def load_profiles(outputs, book: Path | None = None) -> list[dict]:
    """The profile records of the runs named ``outputs`` (``<book>/<output>.profile.json``), in order.

    ``book`` defaults to the source tree's ``book/``; an installed ``ppps`` has none, and then the
    records are read from the working directory, where the design pages' rerun commands write them.
    """
    book = Path(book) if book else (BOOK if BOOK.is_dir() else Path.cwd())
    out = []
    for name in outputs:
        rec = json.loads((book / f"{name}.profile.json").read_text(encoding="utf-8"))
        out.append(dict(rec, run=name))
    return out


def _atlas_outputs(runs) -> list[str]:
    """The profile runs of the plan ``runs``, or, when it has none, those of ``book/atlas.yml``."""
    from . import plan
    mine = [r.output for r in runs if getattr(r, "atlas", None) == "profile"]
    if mine:
        return mine
    return [r.output for r in plan.atlas_runs(plan.load_atlas()) if r.atlas == "profile"]


def _legs(angles) -> str:
    return ", ".join(number_text(a) for a in angles)


def number_text(v) -> str:
    """A number for a table cell: integers as such, other values with at most four decimals."""
    if isinstance(v, int) or float(v).is_integer():
        return str(int(v))
    return f"{float(v):.4f}".rstrip("0")


_WORDS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten")


def number_word(n: int) -> str:
    """``n`` in words up to ten, in digits above (``number_word(3)`` is ``'three'``)."""
    return _WORDS[n] if 0 <= n < len(_WORDS) else str(n)


def counted(n: int, noun: str, plural: str | None = None) -> str:
    """``n`` in words with its noun in the right number.

    Examples
    --------
    >>> counted(1, "component"), counted(4, "component"), counted(0, "family", "families")
    ('one component', 'four components', 'no families')
    """
    return f"{number_word(n)} {noun if n == 1 else (plural or noun + 's')}"


def counted_of(n: int, part: int, noun: str, quality: str, plural: str | None = None) -> str:
    """``n`` things and how many of them have a quality, in words.

    Examples
    --------
    >>> counted_of(1, 1, "component", "real"), counted_of(2, 2, "component", "real")
    ('one component, which is real', 'two components, both real')
    >>> counted_of(4, 2, "component", "real"), counted_of(3, 0, "component", "real")
    ('four components, two of them real', 'three components, none of them real')
    >>> counted_of(1, 0, "component", "with real points")
    'one component, without real points'
    """
    whole = counted(n, noun, plural)
    if n == 1:
        if quality.startswith("with "):
            return f"{whole}, {quality}" if part else f"{whole}, {quality.replace('with ', 'without ', 1)}"
        return f"{whole}, which is {quality}" if part else f"{whole}, which is not {quality}"
    if part == n:
        return f"{whole}, {'both' if n == 2 else 'all'} {quality}"
    if part == 0:
        return f"{whole}, none of them {quality}"
    return f"{whole}, {number_word(part)} of them {quality}"


def fitted_ratio(ratio: float, expected: float = 2.0) -> str:
    """A fitted ratio as words: the expected value when it agrees to six decimals, else the number.

    Examples
    --------
    >>> fitted_ratio(2.0000000001), fitted_ratio(1.98)
    ('2 to six decimals', '1.980000')
    """
    if abs(ratio - expected) < 5e-7:
        return f"{expected:g} to six decimals"
    return f"{ratio:.6f}"


def shown_value(x: float, digits: int = 4) -> str:
    """A number rounded to ``digits`` decimals for prose, a rounded zero as 0 and minus as a true minus.

    Examples
    --------
    >>> shown_value(-1e-17), shown_value(-0.5), shown_value(0.123456)
    ('0', '−0.5', '0.1235')
    """
    v = round(float(x), digits) + 0.0
    text = f"{v:.{digits}f}".rstrip("0").rstrip(".") if v else "0"
    return text.replace("-", "−")


def scientific(x: float, digits: int = 1) -> str:
    r"""A small or large number as inline math, ``$2.4 \times 10^{-17}$`` (no e-notation; see
    :func:`ppps.typeset.sci`).

    Examples
    --------
    >>> print(scientific(2.4e-17), scientific(0.0), scientific(3.5), scientific(9.97e-15))
    $2.4 \times 10^{-17}$ $0$ $3.5$ $1.0 \times 10^{-14}$
    """
    return f"${sci(x, digits)}$"


def _minus(text: str) -> str:
    return text.replace("-", "−")


def summary_row(p: dict) -> dict:
    """One row of the summary table, in words and plain numbers (no program output)."""
    comps = p["self_motion_components"]
    real = [c for c in comps if c["real"]]
    branches = sorted({c["branch"] for c in real})
    r33 = sorted({round(c["r33"], 4) + 0.0 for c in real})
    motions = sorted({c["motion"] for c in real})
    home = ("on a self-motion, " + f"{p['home_isolated_modes']} isolated" if p["home_modes"] == "self-motion"
            else str(p["home_modes"]))
    return {
        "design": p["name"], "legs (deg)": _minus(_legs(p["leg_angles_deg"])), "edge": number_text(p["edge"]),
        "mechanism": mechanism_text(p),
        "DKM degree": p["dkm_degree"], "home modes": home, "self-motion components": len(comps),
        "real components": len(real), "platform along the self-motion": ", ".join(branches) or "none",
        "$R_{33} = \\cos\\beta$": _minus(", ".join(number_text(v) for v in r33)) or "—", "motion": "; ".join(motions) or "—",
        "det A factors": len(p["singularity_factors"]),
        "surfaces (q1 eliminated)": "; ".join(f"{s['type']}" for s in p["surfaces"]),
        "unrotated platform singular": "yes" if p["home_singular"] else "no",
        **structure_cells(p),
    }


_GROUP_CELL = {"D4": "$D_4$ (nested square roots)", "V4": "$V_4$ (independent square roots)"}


def structure_cells(p: dict) -> dict:
    """The table cells of a profile's DKM structure and aspects (``"—"`` when the record has none).

    Examples
    --------
    >>> cells = structure_cells({"dkm_structure": {"system_group": "V4", "quadratic_joints": ["rho1x"]},
    ...     "aspects": {"count": 4, "home": 1, "home_modes": [{"kind": "isolated", "aspect": 1},
    ...     {"kind": "isolated", "aspect": 2}], "self_motions": [{"borders": [3, 4], "reachable": False}],
    ...     "shared_aspect": False}})
    >>> cells["DKM Galois group"], cells["kept joint of degree 2"], cells["home modes' aspects"]
    ('$V_4$ (independent square roots)', '$\\\\rho_{1x}$', '1, 2')
    >>> cells["self-motions border"], cells["reached from Figure 1"]
    ('3, 4', 'no')
    """
    st, a = p.get("dkm_structure"), p.get("aspects")
    out = dict.fromkeys(SUMMARY_COLUMNS[-8:], "—")
    if st:
        out["DKM Galois group"] = _GROUP_CELL.get(st["system_group"], st["system_group"])
        out["kept joint of degree 2"] = ", ".join(f"$\\rho_{{{j[3]}x}}$" for j in st["quadratic_joints"]) or "none"
    if a:
        out["aspects"] = str(a["count"])
        out["Figure 1's aspect"] = str(a["home"]) if a["home"] else "singular"
        isolated = sorted(m["aspect"] for m in a["home_modes"] if m["kind"] == "isolated")
        out["home modes' aspects"] = ", ".join(str(k) for k in isolated) or "—"
        borders = sorted({tuple(m["borders"]) for m in a["self_motions"]})
        out["self-motions border"] = "; ".join(", ".join(map(str, b)) for b in borders) or "—"
        reach = {m["reachable"] for m in a["self_motions"]}
        out["reached from Figure 1"] = ("—" if not reach else "yes" if reach == {True} else
                                                      "no" if reach == {False} else "some")
        out["non-singular mode change"] = "possible" if a["shared_aspect"] else "none"
    return out


def mechanism_text(p: dict) -> str:
    """The mechanism of a profile record for a reader: the gaps between its axes' directions (degrees).

    Examples
    --------
    >>> mechanism_text({"mechanism": {"gaps_deg": [50, 50, 80]}})
    'gaps 50, 50, 80'
    """
    m = p.get("mechanism")
    return "gaps " + ", ".join(number_text(g) for g in m["gaps_deg"]) if m else "—"


def mechanism_table(profiles: list[dict]) -> str:
    """The designs grouped by mechanism (the records' ``mechanism`` ids), as a MyST list-table."""
    groups: dict = {}
    for p in profiles:
        groups.setdefault(p["mechanism"]["id"], []).append(p)
    lines = ["```{list-table} The mechanisms of the atlas", ":header-rows: 1", "",
             "* - mechanism (gaps between the axes' directions, deg)", "  - canonical legs (deg)",
             "  - designs", "  - $|R_{33}|$ of the real self-motions"]
    for ps in groups.values():
        m = ps[0]["mechanism"]
        tilt = sorted({round(abs(c["r33"]), 4) + 0.0 for q in ps for c in q["self_motion_components"] if c["real"]})
        lines += ["* - " + ", ".join(number_text(g) for g in m["gaps_deg"]),
                  "  - " + ", ".join(number_text(a) for a in m["canonical_leg_angles_deg"]),
                  "  - " + ", ".join(q["name"] for q in ps),
                  "  - " + (", ".join(number_text(t) for t in tilt) or "—")]
    return "\n".join(lines + ["```", ""])


def summary_frame(profiles: list[dict]):
    """The summary table (pandas), one row per design, columns :data:`SUMMARY_COLUMNS`."""
    import pandas as pd

    return pd.DataFrame([summary_row(p) for p in profiles], columns=list(SUMMARY_COLUMNS))


def markdown_table(frame, columns, caption: str, widths=None) -> str:
    """Some columns of the summary table as a MyST ``list-table`` (cells are plain text)."""
    lines = [f"```{{list-table}} {caption}", ":header-rows: 1"]
    if widths:
        lines.append(":widths: " + " ".join(str(w) for w in widths))
    lines.append("")
    lines += [("* - " if i == 0 else "  - ") + c for i, c in enumerate(columns)]
    for _, row in frame.iterrows():
        lines += [("* - " if i == 0 else "  - ") + (str(row[c]) or "—") for i, c in enumerate(columns)]
    return "\n".join(lines + ["```", ""])


def parse(text: str, design=None):
    """An expression of a record back as SymPy, with the study's symbols (real q_i, rho_i, gamma_N).

    Examples
    --------
    >>> from ppps import symbols as S
    >>> parse("q1**2 - q4**2") == S.q1**2 - S.q4**2
    True
    """
    import sympy as sp

    from .. import symbols as S
    names = {str(v): v for v in S.quaternion + S.actuated}
    if design is not None:
        names[str(design.field.generator)] = design.field.generator
    return sp.sympify(text, locals=names)


def _numeric_generator(text: str, design):
    import sympy as sp

    from .. import symbols as S
    p = sp.Poly(sp.expand(design.field.numeric(parse(text, design))), *S.actuated)
    return {m: complex(sp.N(c, 30)) for m, c in p.terms()}


def edge_comparison(a: dict, b: dict) -> dict:
    """Compare the records of one layout at two edges (``b`` at k times the edge of ``a``).

    Returns ``{"k", "same"}``: the edge ratio and, per item, whether it is unchanged (DKM degree,
    home modes, branches, tilts, det A factors, surfaces); ``"det_constant_ratio"`` and whether it is
    k^3; ``"generators_scale"``: whether every component of ``b`` is a component of ``a`` with every
    actuated joint scaled by k (g_b(rho) = k g_a(rho / k), to 30 digits); ``"radius_ratios"`` of the
    fixed centrodes of matching real components.
    """
    import sympy as sp

    from ..design import Design
    k = sp.nsimplify(b["edge"]) / sp.nsimplify(a["edge"])
    design = {r["name"]: Design(leg_angles_deg=tuple(sp.nsimplify(x) for x in r["leg_angles_deg"]),
                                edge=sp.nsimplify(r["edge"])) for r in (a, b)}
    comps = {r["name"]: r["self_motion_components"] for r in (a, b)}
    same = {
        "DKM degree": a["dkm_degree"] == b["dkm_degree"],
        "home modes": (a["home_modes"], a["home_isolated_modes"]) == (b["home_modes"], b["home_isolated_modes"]),
        "branches": sorted(c["branch"] for c in comps[a["name"]]) == sorted(c["branch"] for c in comps[b["name"]]),
        "tilts": sorted(round(c["r33"], 9) for c in comps[a["name"]] if c["real"])
        == sorted(round(c["r33"], 9) for c in comps[b["name"]] if c["real"]),
        "det A factors": a["singularity_factors"] == b["singularity_factors"],
        "surfaces": [x["surface"] for x in a["surfaces"]] == [x["surface"] for x in b["surfaces"]],
    }
    ratio = sp.nsimplify(sp.radsimp(sp.cancel(parse(b["det_constant"], design[b["name"]])
                                              / parse(a["det_constant"], design[a["name"]]))))
    kf = float(k)

    def scaled(ga, gb):
        ca, cb = _numeric_generator(ga, design[a["name"]]), _numeric_generator(gb, design[b["name"]])
        # g_b(rho) = k g_a(rho / k): linear terms equal, constant terms times k
        expect = {m: c * (kf if sum(m) == 0 else 1.0) for m, c in ca.items()}
        return all(abs(expect.get(m, 0) - cb.get(m, 0)) < 1e-12 * max(1.0, abs(cb.get(m, 0))) for m in set(ca) | set(cb))

    matches, radii = [], []
    for y in comps[b["name"]]:
        x = next((x for x in comps[a["name"]] if len(x["generators"]) == len(y["generators"])
                  and all(any(scaled(ga, gb) for ga in x["generators"]) for gb in y["generators"])), None)
        matches.append(x is not None)
        if x is not None and x["real"] and y["real"]:
            radii.append(y["motion_evidence"]["fixed_radius"] / x["motion_evidence"]["fixed_radius"])
    return {"k": k, "same": same, "det_constant_ratio": ratio, "det_constant_k3": sp.simplify(ratio - k**3) == 0,
            "generators_scale": all(matches), "radius_ratios": radii}


#: the columns of ``atlas.csv``: one per quantity, numbers (ASCII minus, plain decimals) and
#: booleans where the quantity is one, text only where words are needed; ``results.json`` names
#: the same quantities in its list ``atlas``
CSV_COLUMNS = {
    "design": "the design's name",
    "leg_angle_1_deg": "the angle of leg 1's frame about the vertical axis, in degrees",
    "leg_angle_2_deg": "the angle of leg 2's frame, in degrees",
    "leg_angle_3_deg": "the angle of leg 3's frame, in degrees",
    "edge": "the platform's edge length",
    "dkm_degree": "the degree of the DKM polynomial in rho1x",
    "home_on_self_motion": "whether the home actuation (all actuated joints zero) lies on a self-motion",
    "home_isolated_modes": "the isolated real assembly modes at the home actuation",
    "self_motion_components": "the components of the self-motion conditions",
    "real_self_motion_components": "those with real points",
    "tilt_r33_min": "the smallest R33 (the cosine of the platform's tilt) along a real self-motion (empty: none)",
    "tilt_r33_max": "the largest such R33 (empty: none)",
    "det_a_factors": "the factors of det A",
    "singularity_surfaces": "the surfaces of parallel singularities once q1 is eliminated",
    "home_pose_singular": "whether the unrotated platform (the orientation of Figure 1's pose) is a parallel singularity",
    "platform_along_self_motion": "text: the platform's posture along the real self-motions",
    "motion": "text: the planar motion along the real self-motions",
    "surface_types": "text: the types of those surfaces, in order",
    "mechanism": "the mechanism's name, from the gaps between the passive axes' directions (designs that are one "
                 "robot share it)",
    "dkm_galois_group": "the Galois group of the DKM polynomial at generic actuated values (empty: not computed)",
    "dkm_by_square_roots": "whether the direct kinematics is solved by square roots (empty: not computed)",
    "aspects": "the number of aspects (empty: not computed)",
    "home_pose_aspect": "the aspect that holds the pose of Figure 1 (empty: not computed)",
    "self_motion_reachable": "whether a real self-motion is reached from the working mode of Figure 1 without "
                             "crossing a parallel singularity (empty: not computed)",
    "non_singular_mode_change": "whether two assembly modes of one actuation lie in one aspect (empty: not computed)",
}


def csv_row(p: dict) -> dict:
    """One row of ``atlas.csv`` from a profile record (see :data:`CSV_COLUMNS`).

    Examples
    --------
    >>> row = csv_row({"name": "d", "leg_angles_deg": [0, 120, -120], "edge": 1, "dkm_degree": 4,
    ...                "home_modes": "self-motion", "home_isolated_modes": 2, "singularity_factors": ["a"],
    ...                "self_motion_components": [{"real": True, "branch": "flipped", "r33": -1.0,
    ...                                            "motion": "Cardanic"}],
    ...                "surfaces": [{"type": "circular cylinder"}], "home_singular": False})
    >>> row["leg_angle_3_deg"], row["tilt_r33_min"], row["home_on_self_motion"], row["surface_types"]
    (-120, -1.0, True, 'circular cylinder')
    """
    comps = p["self_motion_components"]
    real = [c for c in comps if c["real"]]
    tilts = [float(c["r33"]) + 0.0 for c in real if c["r33"] is not None]  # + 0.0: no negative zero
    first, second, third = p["leg_angles_deg"]
    return {
        "design": p["name"], "leg_angle_1_deg": first, "leg_angle_2_deg": second, "leg_angle_3_deg": third,
        "edge": p["edge"], "dkm_degree": p["dkm_degree"], "home_on_self_motion": p["home_modes"] == "self-motion",
        "home_isolated_modes": p["home_isolated_modes"], "self_motion_components": len(comps),
        "real_self_motion_components": len(real), "tilt_r33_min": min(tilts) if tilts else None,
        "tilt_r33_max": max(tilts) if tilts else None, "det_a_factors": len(p["singularity_factors"]),
        "singularity_surfaces": len(p["surfaces"]), "home_pose_singular": bool(p["home_singular"]),
        "platform_along_self_motion": ", ".join(sorted({c["branch"] for c in real})) or "none",
        "motion": "; ".join(sorted({c["motion"] for c in real if c["motion"]})) or "none",
        "surface_types": "; ".join(s["type"] for s in p["surfaces"]),
        **_findings_cells(p),
    }


def _findings_cells(p: dict) -> dict:
    """The cells of the findings beyond the paper (mechanism, DKM structure, aspects); None where the profile
    does not hold them."""
    m, st, a = _mechanism_entry(p.get("mechanism")), _dkm_entry(p.get("dkm_structure")), _aspects_entry(p.get("aspects"))
    return {"mechanism": m["id"] if m else None,
            "dkm_galois_group": st["system_group"] if st else None,
            "dkm_by_square_roots": st["square_roots"] if st else None,
            "aspects": a["count"] if a else None, "home_pose_aspect": a["home_aspect"] if a else None,
            "self_motion_reachable": a["reachable"] if a else None,
            "non_singular_mode_change": a["non_singular_assembly_mode_change"] if a else None}


def csv_frame(profiles: list[dict]):
    """The table of ``atlas.csv`` (pandas), one row per design, columns :data:`CSV_COLUMNS`."""
    import pandas as pd

    return pd.DataFrame([csv_row(p) for p in profiles], columns=list(CSV_COLUMNS))


def write_csv(html_dir: Path, runs) -> Path | None:
    """Write ``atlas.csv`` (:func:`csv_frame`) into the built HTML folder; nothing without an atlas."""
    outputs = _atlas_outputs(runs)
    if not outputs:
        return None
    path = Path(html_dir) / CSV_NAME
    csv_frame(load_profiles(outputs)).to_csv(path, index=False, lineterminator="\n")
    return path


def atlas_entries(runs) -> list[dict]:
    """The ``atlas`` list of ``results.json``: one entry per design of the atlas (plan order)."""
    out = []
    for p in load_profiles(_atlas_outputs(runs)):
        out.append({
            "name": p["name"], "description": p["description"], "run": p["run"],
            "leg_angles_deg": p["leg_angles_deg"], "edge": p["edge"], "dkm_degree": p["dkm_degree"],
            "home_modes": p["home_modes"], "home_isolated_modes": p["home_isolated_modes"],
            "self_motion_components": [{"generators": c["generators"], "real": c["real"],
                                        "dimension": c["dimension"], "branch": c["branch"],
                                        "r33": c["r33"], "motion": c["motion"]}
                                       for c in p["self_motion_components"]],
            "singularity_factors": p["singularity_factors"],
            "surfaces": [{"surface": s["surface"], "type": s["type"]} for s in p["surfaces"]],
            "home_singular": p["home_singular"],
            "rotation_equivalence": p.get("rotation_equivalence"),
            "mechanism": _mechanism_entry(p.get("mechanism")),
            "dkm_structure": _dkm_entry(p.get("dkm_structure")),
            "aspects": _aspects_entry(p.get("aspects")),
        })
    return out


def _mechanism_entry(m):
    if not m:
        return None
    return {k: m[k] for k in ("id", "gaps_deg", "canonical_leg_angles_deg", "to_canonical", "symmetries",
                              "symmetry_order")}


def _dkm_entry(st):
    if not st:
        return None
    return {"system_group": st["system_group"], "square_roots": st["square_roots"], "nested": st["nested"],
            "parallel_pair": st["parallel_pair"], "quadratic_joints": st["quadratic_joints"],
            "depends_on_kept_joint": st["depends_on_kept_joint"], "standing": st["standing"],
            "joints": [{"joint": j["joint"], "group": j["group"], "factor_degrees": j["factor_degrees"]}
                       for j in st["joints"]]}


def _aspects_entry(a):
    if not a:
        return None
    return {"count": a["count"], "standing": a["standing"], "home_aspect": a["home"],
            "home_mode_aspects": [m["aspect"] for m in a["home_modes"] if m["kind"] == "isolated"],
            "self_motions": [{"component": m["component"], "r33": m["r33"], "borders": m["borders"],
                              "reachable": m["reachable"]} for m in a["self_motions"]],
            "reachable": a["reachable"], "non_singular_assembly_mode_change": a["shared_aspect"]}
