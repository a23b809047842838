"""Benchmark of the whole study: prints figures, asserts nothing.

Usage::

    python -m ppps.book.bench            # everything (cold build in a scratch copy: a few minutes)
    python -m ppps.book.bench --quick    # symbolic steps and the solver only

Measured in one run on the current machine:

- the cold build (a scratch copy of the repository with no caches: every
  notebook executed, then the HTML), a rebuild with nothing changed, and a
  rebuild after editing one chapter (which must re-execute that chapter only);
- adding one layout to the design atlas (``book/atlas.yml``): only its profile and the atlas's
  summary must be re-executed;
- a variant run: the four chapters executed for a design other than the paper's
  (:data:`VARIANT`), then the book rebuilt (reported as failed, with its first error line, when
  a chapter fails for that design);
- each notebook's execution time;
- each symbolic step of the study with SymPy and with the independent engine
  (python-flint), as a ratio;
- the vectorized direct-kinematics solver against a per-point loop, as a ratio.

The figures are also written to ``_build/benchmark.json`` and, as a Markdown
table, to ``book/_generated/benchmark.md`` (shown in the reproducibility appendix).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
#: a layout whose angles are not multiples of 15 degrees (field of degree 6): each symbolic step <= 30 s
SYMBOLIC_LAYOUT = (0, 100, -130)
#: the hardest layout tried (whole degrees, field of degree 12): each step in CPU seconds, within its budget
HARD_LAYOUT = (0, 95, -125)
#: the design of the variant-run measure: leg angles that are not multiples of 15 degrees, edge 1.5
VARIANT = {"name": "bench-variant", "leg_angles_deg": [0, 100, -130], "edge": 1.5}
#: a layout added to the atlas by the benchmark (angles not multiples of 15 degrees)
ATLAS_LAYOUT = {"name": "bench-layout", "description": "A layout added by the benchmark.",
                "leg_angles_deg": [0, 70, -160], "edge": 1}
TARGETS = {"cold build (s)": 150.0, "unchanged rebuild (s)": 5.0, "solver speed-up": 100.0, "symbolic step (s)": 10.0}


def _copy_repository(dest: Path) -> Path:
    ignore = shutil.ignore_patterns(".venv", "_build", ".git", "__pycache__", "*.records.json", "*.profile.json", ".pytest_cache")
    shutil.copytree(ROOT, dest, ignore=ignore)
    for nb in (dest / "book").glob("*.ipynb"):
        nb.unlink()
    return dest


class BuildFailed(RuntimeError):
    """A driver run of the benchmark failed; ``line`` is its first error line."""

    def __init__(self, copy, stdout, stderr):
        super().__init__(f"build failed in {copy}:\n{stdout}\n{stderr}")
        errors = [ln for ln in stderr.splitlines() if ln.startswith("error:")]
        self.line = (errors[0][len("error: "):] if errors else (stderr.strip().splitlines() or ["no output"])[-1])


def _drive(copy: Path, *args) -> tuple[float, str]:
    env = dict(os.environ, PYTHONPATH=str(copy))
    t = time.perf_counter()
    proc = subprocess.run([sys.executable, "-m", "ppps.book", *args], cwd=copy, env=env,
                          capture_output=True, text=True)
    elapsed = time.perf_counter() - t
    if proc.returncode != 0:
        raise BuildFailed(copy, proc.stdout, proc.stderr)
    return elapsed, proc.stdout


def _executed(stdout: str) -> dict:
    """``{run: seconds}`` for the notebooks a driver run executed (cached ones excluded)."""
    out = {}
    for line in stdout.splitlines():
        m = re.match(r"\s+(\S+)\s+([0-9.]+)s\s+ok", line)
        if m:
            out[m.group(1)] = float(m.group(2))
    return out


def measure_builds() -> dict:
    with tempfile.TemporaryDirectory(prefix="ppps-bench-") as tmp:
        copy = _copy_repository(Path(tmp) / "repo")
        cold, out = _drive(copy)
        notebooks = _executed(out)
        unchanged, out2 = _drive(copy)
        re_unchanged = _executed(out2)
        templates = sorted((copy / "notebooks").glob("*.ipynb"))
        edited = templates[0]
        nb = json.loads(edited.read_text())
        md = next(c for c in nb["cells"] if c["cell_type"] == "markdown")
        src = "".join(md["source"]) if isinstance(md["source"], list) else md["source"]
        md["source"] = src + "\n\n<!-- benchmark edit -->\n"
        edited.write_text(json.dumps(nb, indent=1))
        one, out3 = _drive(copy)
        re_one = _executed(out3)
        atlas = measure_atlas_layout(copy)
        variant = measure_variant(copy)
    return {"cold build (s)": cold, "unchanged rebuild (s)": unchanged,
            "rebuild after editing one chapter (s)": one, "edited template": edited.name,
            "re-executed when unchanged": sorted(re_unchanged), "re-executed after the edit": sorted(re_one),
            "notebooks (s)": notebooks, "atlas": atlas, "variant run": variant}


def measure_atlas_layout(copy: Path) -> dict:
    """One layout (:data:`ATLAS_LAYOUT`) added to the atlas of the built copy, then the book rebuilt."""
    import yaml

    path = copy / "book" / "atlas.yml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    data["designs"].append(dict(ATLAS_LAYOUT))
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    try:
        seconds, out = _drive(copy)
    except BuildFailed as exc:
        return {"layout": ATLAS_LAYOUT, "failed": exc.line}
    return {"layout": ATLAS_LAYOUT, "seconds": seconds, "re-executed": sorted(_executed(out))}


def measure_variant(copy: Path) -> dict:
    """The four chapters executed for :data:`VARIANT` in the built copy, then the book rebuilt."""
    args = ["--variant", VARIANT["name"], "--set", "leg_angles_deg=" + json.dumps(VARIANT["leg_angles_deg"]),
            "--set", f"edge={VARIANT['edge']}"]
    try:
        seconds, out = _drive(copy, *args)
    except BuildFailed as exc:
        return {"design": VARIANT, "failed": exc.line}
    return {"design": VARIANT, "seconds": seconds, "notebooks (s)": _executed(out)}


def _timed(fn, *args, repeat=1):
    best = float("inf")
    result = None
    for _ in range(repeat):
        t = time.perf_counter()
        result = fn(*args)
        best = min(best, time.perf_counter() - t)
    return best, result


def measure_symbolic() -> list[dict]:
    """Each symbolic step with SymPy and, where there is one, with the independent engine."""
    import ppps
    from ppps import engines
    from ppps.typeset import angles_words

    rows = []
    for d in (ppps.paper_design(), ppps.Design(leg_angles_deg=SYMBOLIC_LAYOUT)):
        label = "" if d == ppps.paper_design() else f" [legs {angles_words(SYMBOLIC_LAYOUT)}]"
        for name, sympy_step, flint_step in engines.benchmark_steps(d):
            t_sympy, _ = _timed(sympy_step)
            t_flint = _timed(flint_step)[0] if flint_step else None
            rows.append({"step": name + label, "sympy (s)": t_sympy, "flint (s)": t_flint,
                         "ratio sympy/flint": (t_sympy / t_flint) if t_flint else None,
                         "target": 10 if not label else 30})
    return rows


def measure_hard_layout(angles=HARD_LAYOUT) -> list[dict]:
    """Each symbolic step of the chapters at the hardest layout tried, in CPU seconds, within the
    step budget (:data:`ppps.numberfield.STEP_SECONDS`); a step past it is listed as such (the
    chapter then goes on without it, see :func:`ppps.book.record.within_budget`)."""
    import ppps
    from ppps import engines, numberfield, orientations

    d = ppps.Design(leg_angles_deg=angles)
    rows = []
    steps = [(name, step) for name, step, _ in engines.benchmark_steps(d)]
    # chapter 4's check of the first component's elimination basis (reduced, in the ideal), the basis made first
    elim, relations = orientations.self_motion_elimination(d, component=0), orientations.elimination_relations(d, 0)
    steps.append(("checks of the elimination basis (reduced, in the ideal)",
                  lambda: orientations.basis_checks(d, 0, elim, relations)))
    for name, step in steps:
        start = numberfield.cpu_seconds()
        try:
            with numberfield.time_budget(d, name):
                step()
            over = False
        except numberfield.ComputationLimitError:
            over = True
        rows.append({"step": name, "cpu (s)": numberfield.cpu_seconds() - start, "over budget": over,
                     "budget (s)": numberfield.STEP_SECONDS, "layout": list(angles)})
    return rows


#: The layouts at which the findings' per-layout computations are timed: the paper's, a skew one
#: (a field of degree 6) and the U-shaped one (two parallel passive axes).
FINDINGS_LAYOUTS = ((0, 120, -120), SYMBOLIC_LAYOUT, (0, 90, -90))


def measure_findings() -> list[dict]:
    """CPU seconds of what the findings beyond the paper compute: once for all layouts (the proofs of the
    laws, the layout-plane theorem of the direct kinematics, the mechanism operations, the general aspect
    identities), then for each of :data:`FINDINGS_LAYOUTS` (the canonical form and a turned copy's check,
    the DKM structure, the aspects).  Each computation is made afresh, not read from a cache."""
    import ppps
    from ppps import aspects, dkm_structure, laws, mechanism, numberfield

    def timed(step, layout, function):  # the target (10 s) is for a computation made once per layout
        start = numberfield.cpu_seconds()
        function()
        return {"step": step, "layout": layout, "cpu (s)": numberfield.cpu_seconds() - start,
                "target": 10 if layout else None}

    general = [("laws: the tilt classes, the tilt formula, the Cardanic motion, the structure of det A",
                lambda: (laws.tilt_class_laws.__wrapped__(),  # the tilt formula's derivation with it
                         laws.cardanic_proof.__wrapped__.__wrapped__(), laws.det_A_structure.__wrapped__.__wrapped__())),
               ("DKM structure: the layout-plane theorem", dkm_structure.layout_plane_theorem.__wrapped__.__wrapped__),
               ("mechanisms: the operations' identities", mechanism.group_action_identities.__wrapped__.__wrapped__),
               ("aspects: the identities for every layout", lambda: (aspects.general_uniqueness_identity.__wrapped__.__wrapped__(),
                                                                    aspects.vertical_transversality.__wrapped__.__wrapped__())),
               ("aspects: the law of reaching a self-motion from Figure 1, with its grid check",
                lambda: (aspects.figure_1_reach_law.__wrapped__.__wrapped__(), aspects.reach_finding()))]
    rows = [timed(name, None, f) for name, f in general]
    for angles in FINDINGS_LAYOUTS:
        d = ppps.Design(leg_angles_deg=angles)
        turned = ppps.Design(leg_angles_deg=[a + 15 for a in angles])
        rows.append(timed("mechanism: canonical form and the check of a turned copy", list(angles),
                          lambda: (mechanism.canonical_design(d), mechanism.same_mechanism(d, turned))))
        rows.append(timed("DKM structure: factors and Galois group of each kept joint", list(angles),
                          lambda: dkm_structure.dkm_structure(d)))
        rows.append(timed("aspects: count, home modes, borders, reachability", list(angles),
                          lambda: aspects._aspects.__wrapped__(d, aspects.GRID_RESOLUTION, 200, 0)))
    return rows


def measure_solver(n_grid: int = 200) -> dict:
    import numpy as np

    import ppps
    from ppps import dkm

    d = ppps.paper_design()
    rng = np.random.default_rng(0)
    actuated = {k: rng.uniform(-0.3, 0.3, size=n_grid * n_grid) for k in ("rho1y", "rho1z", "rho2y", "rho2z", "rho3y", "rho3z")}
    t_vec, _ = _timed(dkm.count_real_solutions, d, actuated, repeat=3)
    n_loop = 200
    t = time.perf_counter()
    for i in range(n_loop):
        ppps.direct_kinematics(d, {k: float(v[i]) for k, v in actuated.items()})
    t_loop = (time.perf_counter() - t) / n_loop
    per_point_vec = t_vec / (n_grid * n_grid)
    return {"points": n_grid * n_grid, "vectorized (s)": t_vec, "vectorized per point (s)": per_point_vec,
            "loop per point (s)": t_loop, "solver speed-up": t_loop / per_point_vec}


def _fmt(v):
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
    return str(v)


def _escape_cell(text: str) -> str:
    """A table cell's text: no pipe, no newline."""
    return text.replace("|", "\\|").replace("\n", " ")


def _legs(angles) -> str:
    """``0°, 95°, −125°``: a layout's leg angles for the table."""
    from ppps.typeset import signed

    return ", ".join(f"{signed(a)}°" for a in angles)


def markdown(results: dict) -> str:
    lines = ["| measure | value | target |", "|---|---|---|"]
    b = results.get("builds", {})
    for key in ("cold build (s)", "unchanged rebuild (s)", "rebuild after editing one chapter (s)"):
        if key in b:
            target = TARGETS.get(key)
            lines.append(f"| {key} | {_fmt(b[key])} | {'≤ ' + _fmt(target) if target else ''} |")
    if b:
        lines.append(f"| notebooks re-executed when nothing changed | {', '.join(b['re-executed when unchanged']) or 'none'} | none |")
        lines.append(f"| notebooks re-executed after editing `{b['edited template']}` | "
                     f"{', '.join(b['re-executed after the edit']) or 'none'} | that chapter only |")
        for nb, sec in b["notebooks (s)"].items():
            lines.append(f"| notebook `{nb}` (s) | {_fmt(sec)} | |")
        atlas_nbs = {k: v for k, v in b["notebooks (s)"].items() if k == "atlas" or k.startswith("atlas-")}
        if atlas_nbs:
            lines.append(f"| design atlas: {len(atlas_nbs)} notebooks in the cold build, summed (s) | "
                         f"{_fmt(sum(atlas_nbs.values()))} | |")
        a = b.get("atlas")
        if a:
            value = f"failed: {a['failed']}" if "failed" in a else _fmt(a["seconds"])
            lines.append(f"| adding one layout to the atlas ({', '.join(map(str, a['layout']['leg_angles_deg']))}) "
                         f"and rebuilding (s) | {_escape_cell(value)} | |")
            if "re-executed" in a:
                lines.append(f"| notebooks re-executed after adding a layout | {', '.join(a['re-executed'])} | "
                             "its profile and the summary only |")
        v = b.get("variant run")
        if v:
            d = v["design"]
            what = (f"variant run: the four chapters for leg angles {d['leg_angles_deg']}, edge {d['edge']}, "
                    "and the rebuild (s)")
            value = f"failed: {v['failed']}" if "failed" in v else _fmt(v["seconds"])
            lines.append(f"| {what} | {_escape_cell(value)} | |")
    for row in results.get("symbolic", []):
        lines.append(f"| {row['step']}: first engine (s) / flint (s) / ratio | {_fmt(row['sympy (s)'])} / "
                     f"{_fmt(row['flint (s)'])} / {_fmt(row['ratio sympy/flint'])} | ≤ {row.get('target', 10)} |")
    for row in results.get("hard layout", []):
        legs = _legs(row["layout"])
        value = (f"past the budget after {_fmt(row['cpu (s)'])} (the chapter goes on without it)" if row["over budget"]
                 else _fmt(row["cpu (s)"]))
        lines.append(f"| legs {legs} (field of degree 12): {row['step']}, CPU (s) | {value} | ≤ {row['budget (s)']} |")
    for row in results.get("findings", []):
        where = f" at legs {_legs(row['layout'])}" if row["layout"] else " (once, for every layout)"
        target = f"≤ {row['target']}" if row["target"] else ""
        lines.append(f"| {row['step']}{where}, CPU (s) | {_fmt(row['cpu (s)'])} | {target} |")
    s = results.get("solver")
    if s:
        lines.append(f"| vectorized DKM, {s['points']} points (s) | {_fmt(s['vectorized (s)'])} | |")
        lines.append(f"| DKM speed-up, vectorized vs per-point loop | {_fmt(s['solver speed-up'])}× | ≥ 100× |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m ppps.book.bench", description="Benchmark of the study (prints figures).")
    p.add_argument("--quick", action="store_true", help="skip the three builds")
    a = p.parse_args(argv)
    import platform

    results = {"machine": {"cores": os.cpu_count(), "python": platform.python_version()}}
    if not a.quick:
        print("builds (scratch copy, no caches) ...", flush=True)
        results["builds"] = measure_builds()
    print("symbolic steps ...", flush=True)
    results["symbolic"] = measure_symbolic()
    print("symbolic steps at the hardest layout, in CPU time ...", flush=True)
    results["hard layout"] = measure_hard_layout()
    print("the findings beyond the paper, in CPU time ...", flush=True)
    results["findings"] = measure_findings()
    print("direct-kinematics solver ...", flush=True)
    results["solver"] = measure_solver()
    table = markdown(results)
    print()
    print(table)
    (ROOT / "_build").mkdir(exist_ok=True)
    (ROOT / "_build" / "benchmark.json").write_text(json.dumps(results, indent=1, default=str) + "\n")
    gen = ROOT / "book" / "_generated"
    gen.mkdir(exist_ok=True)
    (gen / "benchmark.md").write_text(
        f"Measured by `python -m ppps.book.bench` on a machine with {os.cpu_count()} cores:\n\n" + table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
