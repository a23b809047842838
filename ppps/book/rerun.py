"""The commands that execute a page again from what is published: the site or the archive alone.

Every command the book prints for a reader to run is made here, as a list of arguments, and
printed by :func:`shell`, which quotes each argument for a POSIX shell (``shlex.quote``): a
description with an apostrophe, quotes or non-ASCII letters is one argument again once the shell
has read it.  The rerun box of each page (:mod:`ppps.book.provenance`), the reproducibility
appendix (:mod:`ppps.book.ledger`) and the archive's README (:mod:`ppps.book.dist`) use them.

Two routes need no clone of the repository:

- **from the site**: download ``environment.txt``, the wheel of ``ppps``, the page's template and
  its parameters file (``<output>.parameters.yaml``, written by :func:`write_parameter_files`);
  create a virtual environment from the pinned environment, install the wheel, run papermill;
- **from the archive** (``make dist``): the same environment in the unpacked folder, then the build
  driver ``python -m ppps.book`` in its ``source/`` folder (the source distribution, unpacked).

Examples
--------
>>> print(shell(["papermill", "a.ipynb", "b.ipynb", "-r", "description", "The paper's base."],
...             env={"PPPS_RECORD_FILE": "b.records.json"}))
PPPS_RECORD_FILE=b.records.json papermill a.ipynb b.ipynb -r description 'The paper'"'"'s base.'
"""
from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import yaml

from .. import __version__
from .atlas_records import PROFILE_FILE_VARIABLE as PROFILE_FILE
from .plan import BOOK, PlanError, Run, check_variant_name
from .record import RECORD_FILE_VARIABLE as RECORD_FILE

__all__ = ["VENV", "PYTHON", "SOURCE", "SETUP_LABEL", "shell", "parameter_file_name", "parameter_file", "parameters_yaml",
           "write_parameter_files", "setup_commands", "papermill_command", "papermill_options", "example_change",
           "driver_command", "variant_example", "variant_command", "parameter_rows", "archive_name", "ARCHIVE",
           "site_example", "archive_example", "write_examples", "COMMAND_WIDTH", "logical_lines"]

#: the virtual environment the reader creates, in the folder of the downloads or of the archive
VENV = "venv"
#: the Python the pinned environment is for
PYTHON = "python3.11"
#: the archive's folder holding the study's sources (the source distribution, unpacked)
SOURCE = "source"
#: The label of the reproducibility appendix's section "Rerunning", which gives the setup commands once
#: for every page (each page's box links to it).
SETUP_LABEL = "rerunning"
PARAMETER_FILES = BOOK / "_generated" / "parameters"


#: The widest line of a command the book's pages show (the rerun box's column at 800 px): longer ones are broken
#: between arguments (:func:`shell`); the archive's README and the terminal take them whole.
COMMAND_WIDTH = 64


def shell(argv: list[str], env: dict | None = None, width: int | None = None) -> str:
    """One command of shell: the variable assignments ``env``, then ``argv``, each argument quoted.

    ``shlex.split`` of the line gives the assignments and ``argv`` back, whatever they hold.  With ``width``, a
    command longer than that is broken between its arguments into lines of at most ``width`` characters where it
    can, each ended by a backslash (the shell's line continuation) and the next indented; an option stays on the
    line of its value.  A page shows its commands so, rather than letting the browser wrap them where it likes
    (after a hyphen inside a file name).

    Examples
    --------
    >>> line = shell(["echo", "l'été", 'a "b"', "[0, 90, -90]"])
    >>> print(line)
    echo 'l'"'"'été' 'a "b"' '[0, 90, -90]'
    >>> shlex.split(line)
    ['echo', "l'été", 'a "b"', '[0, 90, -90]']
    >>> print(shell(["papermill", "01-geometry.ipynb", "out.ipynb", "-k", "python3", "-p", "seed", "7"], width=34))
    papermill 01-geometry.ipynb \\
      out.ipynb -k python3 -p seed 7
    """
    assignments = [f"{k}={shlex.quote(str(v))}" for k, v in (env or {}).items()]
    words = assignments + [shlex.quote(str(a)) for a in argv]
    if width is None or len(" ".join(words)) <= width:
        return " ".join(words)
    units = []  # an option and the values that follow it are one unit
    for w in words:
        if units and units[-1][0].startswith("-") and not w.startswith("-") and len(units[-1]) < 3:
            units[-1].append(w)
        else:
            units.append([w])
    lines, current = [], ""
    for unit in (" ".join(u) for u in units):
        if current and len(current) + 1 + len(unit) > width - 2:
            lines.append(current)
            current = "  " + unit
        else:
            current = f"{current} {unit}" if current else unit
    return " \\\n".join(lines + [current])


def logical_lines(text: str) -> list[str]:
    """The commands of a block of shell, each on one line: continuation lines (a backslash at the end) joined by
    one space (:func:`shell` breaks a command between arguments only).

    Examples
    --------
    >>> logical_lines("cd source\\npapermill a.ipynb \\\\\\n  b.ipynb -k python3")
    ['cd source', 'papermill a.ipynb b.ipynb -k python3']
    """
    return [ln for ln in re.sub(r"\s*\\\n\s*", " ", text).splitlines() if ln.strip()]


#: the archive's name without its version
ARCHIVE = "3ppps-self-motion-study"


def archive_name(version: str = __version__) -> str:
    """The archive's name (and its top folder's) for a version: ``3ppps-self-motion-study-0.1.0``."""
    return f"{ARCHIVE}-{version}"


def parameter_file_name(run: Run) -> str:
    """The name of a run's papermill parameters file: ``01-geometry.parameters.yaml``."""
    return f"{run.output}.parameters.yaml"


def parameter_file(run: Run) -> Path:
    """Where the build writes a run's parameters file (``book/_generated/parameters/``), for the site."""
    return PARAMETER_FILES / parameter_file_name(run)


def parameters_yaml(run: Run) -> str:
    """A run's parameters as papermill's ``-f`` file reads them (YAML, one parameter a line).

    Examples
    --------
    >>> from ppps.book.plan import load_plan
    >>> print(parameters_yaml(next(r for r in load_plan() if r.output == "01-geometry")))
    # The parameters of the page 01-geometry (template notebooks/01-geometry.ipynb), for papermill -f.
    # What each one means and accepts: the page's rerun box, or ppps.book.params.SPECIFICATIONS.
    edge: 1
    leg_angles_deg: [0, 120, -120]
    seed: 2018
    n_random: 25
    check_pose: [0.2, -0.1, 0.3, 0.8, 0.0, 0.6, 0.0]
    <BLANKLINE>
    """
    from .plan import _relative

    head = (f"# The parameters of the page {run.output} (template {_relative(run.template)}), for papermill -f.\n"
            "# What each one means and accepts: the page's rerun box, or ppps.book.params.SPECIFICATIONS.\n")
    return head + yaml.safe_dump(dict(run.parameters), sort_keys=False, allow_unicode=True, default_flow_style=None,
                                 width=10_000)


def write_parameter_files(runs: list[Run]) -> None:
    """Write the parameters file of every run (only those that changed); remove those of other runs."""
    PARAMETER_FILES.mkdir(parents=True, exist_ok=True)
    wanted = {parameter_file(r): parameters_yaml(r) for r in runs}
    for old in PARAMETER_FILES.glob("*.yaml"):
        if old not in wanted:
            old.unlink()
    for path, text in wanted.items():
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")


def setup_commands() -> list[list[str]]:
    """Create the pinned environment and install ``ppps`` in it, in the folder of the downloads or the archive."""
    from .package import wheel_name

    pip = f"{VENV}/bin/pip"
    return [[PYTHON, "-m", "venv", VENV], [pip, "install", "-r", "environment.txt"],
            [pip, "install", "--no-deps", wheel_name()]]


def papermill_options(changes: dict) -> list[str]:
    """papermill options setting parameters: ``-p NAME VALUE`` for a number or a boolean, ``-r NAME
    TEXT`` for a text, ``-y 'NAME: VALUE'`` (YAML) for a list or a mapping.

    Examples
    --------
    >>> papermill_options({"seed": 7, "design_name": "u", "leg_angles_deg": [0, 90, -90]})
    ['-p', 'seed', '7', '-r', 'design_name', 'u', '-y', 'leg_angles_deg: [0, 90, -90]']
    """
    out = []
    for name, value in changes.items():
        if isinstance(value, str):
            out += ["-r", name, value]
        elif isinstance(value, (bool, int, float)):
            out += ["-p", name, json.dumps(value).replace("true", "True").replace("false", "False")]
        else:
            out += ["-y", f"{name}: {json.dumps(value, ensure_ascii=False)}"]
    return out


def papermill_command(run: Run, changes: dict | None = None) -> tuple[dict, list[str]]:
    """``(environment, argv)`` of papermill executing ``run``'s template with its parameters file,
    then ``changes``; the executed notebook is ``<output>.rerun.ipynb``, the verdicts
    ``<output>.records.json`` (and an atlas profile ``<output>.profile.json``), in the working folder."""
    env = {RECORD_FILE: f"{run.output}.records.json"}
    if run.atlas == "profile":
        env[PROFILE_FILE] = f"{run.output}.profile.json"
    argv = [f"{VENV}/bin/papermill", Path(run.template).name, f"{run.output}.rerun.ipynb", "-k", "python3",
            "-f", parameter_file_name(run)]
    return env, argv + papermill_options(changes or {})


def example_change(run: Run) -> dict:
    """The one parameter the rerun box changes in its examples: the seed of the random test points.

    Examples
    --------
    >>> example_change(Run(Path("t.ipynb"), "t", {"seed": 2018})), example_change(Run(Path("t.ipynb"), "t", {"seed": 7}))
    ({'seed': 7}, {'seed': 8})
    """
    if "seed" not in run.parameters:
        return {}
    return {"seed": 8 if run.parameters["seed"] == 7 else 7}


def _set_value(value) -> str:
    """A value for ``--set NAME=VALUE`` (read as YAML by the driver)."""
    if isinstance(value, str) and yaml.safe_load(value) == value:
        return value
    return json.dumps(value, ensure_ascii=False)


def driver_command(run: Run, plan: list[Run], changes: dict | None = None, html: bool = False) -> list[str]:
    """``python -m ppps.book`` executing ``run`` again, from the archive's ``source/`` folder.

    A paper or atlas run: ``--only OUTPUT``.  A variant run: ``--variant NAME --only TEMPLATE`` with one
    ``--set`` per parameter that differs from the paper's run of its template.  ``changes`` make it a
    variant (see :func:`variant_example`).  Without ``html``, ``--no-html``: execute only.
    """
    head = [f"../{VENV}/bin/python", "-m", "ppps.book"]
    tail = [] if html else ["--no-html"]
    if not run.variant and not changes:
        return head + ["--only", run.output] + tail
    paper = next((r for r in plan if r.paper and r.template == run.template), None)
    base = paper.parameters if paper else {}
    merged = {**run.parameters, **(changes or {})}
    sets = []
    for k, v in merged.items():
        if k != "design_name" and base.get(k) != v:
            sets += ["--set", f"{k}={_set_value(v)}"]
    name = run.variant or ""
    if changes:
        suffix = "-".join(f"{k.replace('_', '')}{_set_value(v)}" for k, v in changes.items())
        name = f"{name}-{suffix}" if name else suffix
    return head + ["--variant", check_variant_name(name), "--only", Path(run.template).stem] + sets + tail


def variant_example(run: Run, plan: list[Run]) -> list[str] | None:
    """The ``--variant NAME --set KEY=VALUE`` command executing ``run``'s chapter with
    :func:`example_change`; None for a page of the atlas (it has no variants: its designs are
    listed in ``book/atlas.yml``)."""
    if run.atlas or not example_change(run):
        return None
    try:
        return driver_command(run, plan, example_change(run))
    except PlanError:
        return None


def parameter_rows(run: Run) -> list[tuple[str, str, str, str, str]]:
    """``(name, value on this page, meaning, type, accepted values)`` for each parameter of ``run``,
    from :data:`ppps.book.params.SPECIFICATIONS`."""
    from .params import SPECIFICATIONS, RunParameters

    rows = []
    for name, value in run.parameters.items():
        spec = SPECIFICATIONS[name]
        shown = RunParameters.shown_value(name, value) if value not in ([], "", ()) else "empty"
        rows.append((name, shown, spec.meaning, spec.kind, spec.accepted))
    return rows


def site_example(plan: list[Run]) -> list[str]:
    """The commands rerunning a page from the site's downloads (the first chapter with another seed)."""
    first = next(r for r in plan if r.paper)
    env, argv = papermill_command(first, example_change(first))
    return [shell(c, width=COMMAND_WIDTH) for c in setup_commands()] + [shell(argv, env, COMMAND_WIDTH)]


def archive_example(plan: list[Run]) -> list[str]:
    """The commands rerunning a chapter from the unpacked archive (the first chapter with another seed)."""
    first = next(r for r in plan if r.paper)
    unpack = [PYTHON, "-m", "zipfile", "-e", f"{archive_name()}.zip", "."]
    return ([shell(unpack, width=COMMAND_WIDTH), shell(["cd", archive_name()])]
            + [shell(c, width=COMMAND_WIDTH) for c in setup_commands()]
            + [shell(["cd", SOURCE]), shell(variant_example(first, plan) or driver_command(first, plan), width=COMMAND_WIDTH)])


def variant_command(name: str, plan: list[Run], python: str = f"../{VENV}/bin/python") -> list[str]:
    """The command that makes the plan's variant ``name`` as the book has it: ``--variant NAME``, an
    ``--only`` per template unless it runs all four chapters, a ``--set`` per changed parameter.

    Examples
    --------
    >>> from ppps.book.plan import load_plan
    >>> print(shell(variant_command("legs90", load_plan())))
    ../venv/bin/python -m ppps.book --variant legs90 --only 03-parallel-singularities --set 'leg_angles_deg=[0, 90, -90]'
    """
    from .plan import CHAPTER_TEMPLATES, ROOT

    mine = [r for r in plan if r.variant == name]
    if not mine:
        raise PlanError(f"the plan has no variant {name!r}")
    stems = [Path(r.template).stem for r in mine]
    chapters = sorted(p.stem for p in ROOT.glob(CHAPTER_TEMPLATES))
    only = [] if sorted(stems) == chapters else [a for s in stems for a in ("--only", s)]
    sets = {}
    for r in mine:
        paper = next((x for x in plan if x.paper and x.template == r.template), None)
        for k, v in r.parameters.items():
            if k != "design_name" and (paper is None or paper.parameters.get(k) != v):
                sets.setdefault(k, v)
    return ([python, "-m", "ppps.book", "--variant", name] + only
            + [a for k, v in sets.items() for a in ("--set", f"{k}={_set_value(v)}")])


def write_examples(plan: list[Run]) -> None:
    """Write ``book/_generated/rerun-site.md``, ``rerun-archive.md`` and ``variants.md`` (bash blocks
    that the how-to-cite page and the introduction include), only when they changed."""
    names = list(dict.fromkeys(r.variant for r in plan if r.variant))
    variants = [shell(variant_command(n, plan), width=COMMAND_WIDTH) for n in names]
    for name, lines in (("rerun-site.md", site_example(plan)), ("rerun-archive.md", archive_example(plan)),
                        ("variants.md", variants or ["# the book has no variant"])):
        path = BOOK / "_generated" / name
        text = "```bash\n" + "\n".join(lines) + "\n```\n"
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
