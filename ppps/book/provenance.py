"""A Sphinx extension that says, on each chapter, where its figures and tables come from and how to rerun it.

For every page made from an executed notebook (listed in ``_config.yml``):

- under each glued figure, a line naming the ``ppps`` functions called by the cell that drew it
  (each linked to its entry in the API reference and to its source page), a link to that cell,
  and the figure's SVG file written by :func:`ppps.figures.publish` (a download);
- under each cell output that holds a table, the same line for the cell that computed it;
- at the end of the page, a "Rerun this page" box: the commands that execute the page again from
  the site alone (the pinned environment, the ``ppps`` wheel, the page's template and parameters
  file, papermill) and from the ``make dist`` archive alone (the build driver in its ``source/``
  folder), with one parameter changed as an example, the ``--variant NAME --set KEY=VALUE`` form,
  and each parameter's meaning, type and accepted values (:mod:`ppps.book.rerun`,
  :data:`ppps.book.params.SPECIFICATIONS`).

The functions are read from the cell's source: calls whose name resolves, through the
notebook's ``import`` statements, to a public name of ``ppps`` (one in its module's
``__all__``; the publishing helpers of ``ppps.book`` and :func:`ppps.figures.publish` left out).
Nothing is written into the notebooks.
"""
from __future__ import annotations

import ast
import html
import importlib
import json
import posixpath
import re
from pathlib import Path

from docutils import nodes
from sphinx import addnodes

__all__ = ["notebook_imports", "cell_functions", "setup"]

#: a ``{glue:figure}`` directive of a Markdown cell: its glue key and its options
_GLUE_FIGURE = re.compile(r"```\{glue:figure\}\s+(\S+)[^\n]*\n((?:\s*:[^\n]*\n)*)")
_NAME_OPTION = re.compile(r":name:\s*(\S+)")
#: ``ppps`` callables that are tooling, not results
_NOT_RESULTS = ("ppps.book.", "ppps.figures.publish")


def _source(cell) -> str:
    src = cell.get("source", "")
    return "".join(src) if isinstance(src, list) else src


def _parse(src: str):
    try:
        return ast.parse(src)
    except SyntaxError:  # a cell with magics or shell escapes
        return None


def notebook_imports(cells) -> dict:
    """The names bound to ``ppps`` objects by the notebook's imports: name -> dotted path.

    Examples
    --------
    >>> notebook_imports([{"cell_type": "code", "source": "import ppps\\nfrom ppps import singularity as sg\\n"
    ...                    "from ppps.figures import publish, robot_figure"}])
    {'ppps': 'ppps', 'sg': 'ppps.singularity', 'publish': 'ppps.figures.publish', 'robot_figure': 'ppps.figures.robot_figure'}
    """
    names = {}
    for cell in cells:
        if cell.get("cell_type") != "code":
            continue
        tree = _parse(_source(cell))
        for node in ast.walk(tree) if tree else ():
            if isinstance(node, ast.Import):
                for a in node.names:
                    if a.name == "ppps" or a.name.startswith("ppps."):
                        if a.asname:
                            names[a.asname] = a.name
                        else:
                            names["ppps"] = "ppps"
            elif isinstance(node, ast.ImportFrom) and node.module and (node.module == "ppps" or node.module.startswith("ppps.")):
                for a in node.names:
                    names[a.asname or a.name] = f"{node.module}.{a.name}"
    return names


def _dotted(func) -> str | None:
    parts = []
    while isinstance(func, ast.Attribute):
        parts.append(func.attr)
        func = func.value
    if isinstance(func, ast.Name):
        parts.append(func.id)
        return ".".join(reversed(parts))
    return None


def _resolve(path: str):
    """The object at a dotted path (``ppps.selfmotion.cardanic_drawing``), or None."""
    parts = path.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ImportError:
            continue
        try:
            for attr in parts[cut:]:
                obj = getattr(obj, attr)
        except AttributeError:
            return None
        return obj
    return None


def _public_name(obj) -> str | None:
    """``module.qualname`` of a callable that its module lists in ``__all__``; None otherwise."""
    module, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if not module or not qualname or not module.startswith("ppps") or "." in qualname:
        return None
    mod = importlib.import_module(module)
    if qualname not in getattr(mod, "__all__", ()):
        return None
    name = f"{module}.{qualname}"
    return None if name.startswith(_NOT_RESULTS) else name


def cell_functions(source: str, imports: dict) -> list[str]:
    """The public ``ppps`` functions and classes called in a cell, in order of first call.

    Examples
    --------
    >>> cell_functions("fig = robot_figure(design, ppps.home_pose(design))\\npublish('x', fig)",
    ...                {"ppps": "ppps", "robot_figure": "ppps.figures.robot_figure", "publish": "ppps.figures.publish"})
    ['ppps.figures.robot_figure', 'ppps.kinematics.home_pose']
    """
    tree = _parse(source)
    if tree is None:
        return []
    found = []
    calls = sorted((n for n in ast.walk(tree) if isinstance(n, ast.Call)), key=lambda n: (n.lineno, n.col_offset))
    for call in calls:
        dotted = _dotted(call.func)
        if not dotted:
            continue
        head, _, rest = dotted.partition(".")
        if head not in imports:
            continue
        obj = _resolve(imports[head] + (f".{rest}" if rest else ""))
        name = _public_name(obj) if obj is not None and callable(obj) else None
        if name and name not in found:
            found.append(name)
    return found


# ---------------------------------------------------------------------------------------------
def _plan(app):
    if not hasattr(app, "_ppps_plan"):
        from .plan import load_plan
        try:
            app._ppps_plan = load_plan()
        except Exception:  # a broken plan is reported by the driver; the pages still build
            app._ppps_plan = []
    return app._ppps_plan


def _root_prefix(docname: str) -> str:
    return "../" * docname.count("/")


def _api_link(name: str, docname: str) -> list:
    module, _, qual = name.rpartition(".")
    xref = addnodes.pending_xref("", nodes.literal("", name, classes=["xref", "py"]), refdomain="py", reftype="obj",
                                 reftarget=name, refexplicit=True, refdoc=docname, refwarn=True)
    src = f'{_root_prefix(docname)}_modules/{module.replace(".", "/")}.html#{qual}'
    return [xref, nodes.raw("", f' (<a href="{html.escape(src)}">source</a>)', format="html")]


def _download(text: str, target: str, docname: str):
    return addnodes.download_reference("", "", nodes.literal("", text), refdoc=docname, reftarget=target,
                                       refexplicit=True, refdomain="", reftype="download")


def _cell_id(docname: str, index: int) -> str:
    return nodes.make_id(f"{docname}-cell-{index + 1}")


def _provenance_line(verb: str, functions: list, docname: str, cells: list, extra=()) -> nodes.paragraph:
    p = nodes.paragraph(classes=["ppps-provenance"])
    if functions:
        p += nodes.Text(f"{verb} by ")
        for k, name in enumerate(functions):
            if k:
                p += nodes.Text(", ")
            p.extend(_api_link(name, docname))
        p += nodes.Text(" in ")
    else:
        p += nodes.Text(f"{verb} in ")
    for k, index in enumerate(cells):
        if k:
            p += nodes.Text(" and ")
        p += nodes.reference("", f"notebook cell {index + 1}", refid=_cell_id(docname, index))
    for piece in extra:
        p += nodes.Text("; ")
        p.extend(piece)
    p += nodes.Text(".")
    return p


def _glue_outputs(cells) -> tuple[dict, dict]:
    """Glue key -> index of the cell that glued it; ``KEY.file`` values (the figures' SVG paths)."""
    where, files = {}, {}
    for i, cell in enumerate(cells):
        for out in cell.get("outputs", []) if cell.get("cell_type") == "code" else ():
            glue = (out.get("metadata") or {}).get("scrapbook", {})
            key = glue.get("name")
            if not key:
                continue
            where.setdefault(key, i)
            if key.endswith(".file"):
                text = "".join(out.get("data", {}).get(glue.get("mime_prefix", "") + "text/plain", ""))
                try:
                    files[key[:-5]] = ast.literal_eval(text)
                except (ValueError, SyntaxError):
                    pass
    return where, files


def _figure_keys(cells) -> dict:
    """Figure label (``:name:``) -> glue key, from the ``{glue:figure}`` directives."""
    out = {}
    for cell in cells:
        if cell.get("cell_type") != "markdown":
            continue
        for key, options in _GLUE_FIGURE.findall(_source(cell)):
            m = _NAME_OPTION.search(options)
            if m:
                out[m.group(1)] = key
    return out


def _functions_near(cells, index, imports, reach=3):
    """The functions of cell ``index``; if it calls none, of the nearest earlier code cell that does."""
    used = []
    for i in range(index, max(-1, index - reach - 1), -1):
        if cells[i].get("cell_type") != "code":
            continue
        used.append(i)
        found = cell_functions(_source(cells[i]), imports)
        if found:
            return found, sorted(used)
    return [], [index]


def _has_table(node) -> bool:
    if any(True for _ in node.findall(nodes.table)):
        return True
    return any("<table" in n.astext() for n in node.findall(nodes.raw))


def _site_file(name: str, docname: str, text: str | None = None) -> nodes.reference:
    """A link to a file at the site's root (written next to the pages by the build driver)."""
    return nodes.reference("", "", nodes.literal("", text or name), refuri=_root_prefix(docname) + name)


def _commands(lines: list[str], kind: str) -> nodes.literal_block:
    """A block of shell commands (highlighted as bash, with the theme's copy button)."""
    text = "\n".join(lines)
    return nodes.literal_block(text, text, language="bash", classes=[f"ppps-rerun-{kind}"])


def _setup_link() -> addnodes.pending_xref:
    """A reference to the appendix's setup commands (:data:`ppps.book.rerun.SETUP_LABEL`), resolved by Sphinx."""
    from .rerun import SETUP_LABEL

    return addnodes.pending_xref("", nodes.inline("", "Reproducibility appendix"), refdomain="std", reftype="ref",
                                 reftarget=SETUP_LABEL, refexplicit=True, refwarn=True)


def _paragraph(*parts) -> nodes.paragraph:
    p = nodes.paragraph()
    for part in parts:
        p += nodes.Text(part) if isinstance(part, str) else part
    return p


def _table(header: list[str], rows: list[tuple], classes: list[str], widths: list[int]) -> nodes.table:
    table = nodes.table(classes=classes)
    group = nodes.tgroup(cols=len(header))
    table += group
    group.extend(nodes.colspec(colwidth=w) for w in widths)
    head, body = nodes.thead(), nodes.tbody()
    group += head
    group += body
    for target, cells in ((head, [header]), (body, rows)):
        for cells_of_row in cells:
            row = nodes.row()
            for k, cell in enumerate(cells_of_row):
                entry = nodes.entry()
                entry += nodes.paragraph("", "", nodes.literal("", cell) if k == 0 and target is body else nodes.Text(cell))
                row += entry
            target += row
    return table


def _rerun_box(app, docname: str, source: Path) -> nodes.container | None:
    runs = _plan(app)
    run = next((r for r in runs if r.output == Path(docname).name), None)
    if run is None:
        return None
    from . import rerun
    from .package import sdist_name, wheel_name
    from .rerun import archive_name
    from .plan import ROOT
    from .site import repository_url

    try:
        url = repository_url(ROOT / "_config.yml")
    except (OSError, ValueError):
        url = ""
    template = Path(run.template)
    template = template if template.is_absolute() else ROOT / template
    doc_dir = posixpath.dirname(docname)
    book_rel = lambda path: posixpath.relpath(Path(path).relative_to(ROOT).as_posix(), posixpath.join("book", doc_dir))
    change = rerun.example_change(run)
    box = nodes.container(classes=["ppps-rerun"])
    box += nodes.paragraph("", "Rerun this page", classes=["ppps-rerun-title"])
    box += _paragraph("Everything needed to execute this page again is published with it: the pinned environment, "
                      "the study's package ppps, the page's template and its parameters, on this site and in the "
                      "archive of the book; none of it needs the repository.")
    details = nodes.container(classes=["ppps-rerun-details"])
    box += details
    details += _paragraph(
        "From this site: download ", _site_file("environment.txt", docname), " (the pinned environment), ",
        _site_file(wheel_name(), docname), " (the package; its source distribution: ",
        _site_file(sdist_name(), docname), "), this page's template ",
        _download(template.name, book_rel(template), docname), " and its parameters ",
        _download(rerun.parameter_file_name(run), book_rel(rerun.parameter_file(run)), docname),
        " into one folder, and set it up once, with the three commands of the ", _setup_link(),
        " (a virtual environment for Python 3.11, the pinned packages, then ppps from the wheel).")
    env, argv = rerun.papermill_command(run)
    if run.atlas == "profile":
        written = [" with its profile in ", nodes.literal("", env[rerun.PROFILE_FILE]), " (its entry of the list atlas "
                   "of ", _site_file("results.json", docname), ")"]
    elif run.paper:
        written = [" with its verdicts in ", nodes.literal("", env[rerun.RECORD_FILE]), " (those of ",
                   _site_file("results.json", docname), ")"]
    else:
        written = [" with its records in ", nodes.literal("", env[rerun.RECORD_FILE])]
    details += _paragraph("There, execute the page as published, into ", nodes.literal("", argv[2]), *written, ":")
    details += _commands([rerun.shell(argv, env, rerun.COMMAND_WIDTH)], "page")
    if run.atlas == "summary":
        details += _paragraph("This page reads the records of the design pages: rerun them first in the same folder "
                              "(each one's command writes its ", nodes.literal("", "atlas-NAME.profile.json"), ").")
    if change:
        env, argv = rerun.papermill_command(run, change)
        details += _paragraph(
            "To change a parameter, add ", nodes.literal("", "-p NAME VALUE"), " (a number), ",
            nodes.literal("", "-r NAME TEXT"), " (a text) or ", nodes.literal("", "-y 'NAME: [A, B, C]'"),
            " (a list) after the parameters file; for example, with another seed of the random test points:")
        details += _commands([rerun.shell(argv, env, rerun.COMMAND_WIDTH)], "example")
    details += _paragraph("The parameters of this page, as ", nodes.literal("", "ppps.book.params"), " defines them "
                          "(a value it does not accept stops the run with one line naming the parameter):")
    details += _table(["parameter", "this page", "meaning", "type", "accepted values"], rerun.parameter_rows(run),
                      ["ppps-rerun-parameters"], [16, 16, 30, 16, 22])
    details += _paragraph(
        "From the archive ", nodes.literal("", f"{archive_name()}.zip"), " (made by make dist): unzip it and set up "
        "its folder, which holds the same files, in the same way. Its folder ",
        nodes.literal("", rerun.SOURCE + "/"), " holds the study's sources, where the build driver executes this page; "
        "with ", nodes.literal("", "--no-html"), " it only executes, without it it also rebuilds the book, which needs "
        "every page executed first (", nodes.literal("", f"../{rerun.VENV}/bin/python -m ppps.book"), "):")
    details += _commands([rerun.shell(["cd", rerun.SOURCE]), rerun.shell(rerun.driver_command(run, runs), width=rerun.COMMAND_WIDTH)], "archive")
    variant = rerun.variant_example(run, runs)
    if variant:
        details += _paragraph(
            "With ", nodes.literal("", "--variant NAME --set KEY=VALUE"), " (values in YAML, a list quoted: ",
            nodes.literal("", rerun.shell(["--set", "leg_angles_deg=[0, 90, -90]"])), ") the driver executes the "
            "chapter for another design and lists it under Variants; for example, with another seed:")
        details += _commands([rerun.shell(variant, width=rerun.COMMAND_WIDTH)], "variant")
    elif run.atlas:
        details += _paragraph(
            "The atlas has no variants: a design is added to it as an entry of ",
            nodes.literal("", f"{rerun.SOURCE}/book/atlas.yml"), " (name, one sentence, leg angles, edge), and ",
            nodes.literal("", f"../{rerun.VENV}/bin/python -m ppps.book --no-html"),
            " executes its page and the summary, the others staying as they are.")
    d = nodes.paragraph(classes=["ppps-rerun-downloads"])
    d += nodes.Text("The executed notebook of this page: ")
    d += _download(source.name, source.name, docname)
    if url:
        d += nodes.Text(". The study is developed in its repository, ")
        d += nodes.reference("", url, refuri=url)
        d += nodes.Text(", its development home.")
    else:
        d += nodes.Text(".")
    details += d
    return box


def _doctree_read(app, doctree):
    env = app.env
    docname = env.docname
    source = Path(env.doc2path(docname))
    if source.suffix != ".ipynb":
        return
    cells = json.loads(source.read_text(encoding="utf-8")).get("cells", [])
    imports = notebook_imports(cells)
    glued, files = _glue_outputs(cells)
    keys = _figure_keys(cells)
    doc_dir = posixpath.dirname(docname)
    # anchors on the code cells, and a provenance line under each output that holds a table
    for cell in doctree.findall(nodes.container):
        if cell.get("nb_element") != "cell_code" or cell.get("cell_index") is None:
            continue
        index = cell["cell_index"]
        cell["ids"].append(_cell_id(docname, index))
        if _has_table(cell) and index < len(cells):
            functions, used = _functions_near(cells, index, imports)
            cell += _provenance_line("Computed", functions, docname, used)
    # a provenance line under each glued figure, with its SVG file
    for fig in list(doctree.findall(nodes.figure)):
        key = next((keys[i] for i in fig["ids"] + fig["names"] if i in keys), None)
        if key is None or key not in glued:
            continue
        index = glued[key]
        extra = []
        if key in files:
            extra.append([nodes.Text("figure file: "),
                          _download("SVG", posixpath.relpath(files[key], doc_dir or "."), docname)])
        functions = cell_functions(_source(cells[index]), imports)
        figures_first = sorted(functions, key=lambda n: not n.startswith("ppps.figures."))
        line = _provenance_line("Drawn", figures_first, docname, [index], extra)
        caption = next(iter(fig.findall(nodes.caption)), None)
        fig.insert(fig.index(caption) + 1 if caption is not None else len(fig), line)
    box = _rerun_box(app, docname, source)
    if box is not None:
        top = next(iter(doctree.findall(nodes.section)), doctree)
        top += box


def _reexported(app, env, node, contnode):
    """Resolve a reference to a name that ``ppps`` re-exports (``ppps.rotation_matrix``) to its entry."""
    target = node.get("reftarget", "")
    if node.get("refdomain") != "py" or not target.startswith("ppps."):
        return None
    obj = _resolve(target)
    module, qualname = getattr(obj, "__module__", None), getattr(obj, "__qualname__", None)
    if not module or not qualname or f"{module}.{qualname}" == target:
        return None
    return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, node["reftype"], f"{module}.{qualname}",
                                             node, contnode)


def setup(app):
    app.connect("doctree-read", _doctree_read, priority=400)  # before the collector of download files
    app.connect("missing-reference", _reexported)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
