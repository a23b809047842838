"""Rerunning from what is published, as a reader would: the site alone, the archive alone.

The built site is served on 127.0.0.1.  A fresh virtual environment is made by the rerun box's own
commands from the served ``environment.txt`` and the served wheel of ``ppps`` (once per session; see
``reader_environment`` in ``conftest.py``).  In a fresh folder holding only the files the box links,
the box's papermill command with one parameter changed executes the chapter ``01-geometry``; from the
unpacked ``make dist`` archive, the box's ``python -m ppps.book --variant`` command does the same in
the archive's ``source/`` folder.  Both notebooks must run without an error and record the verdicts
that ``results.json`` publishes.  Every command on every page (and in the archive's README) must
be valid shell, its arguments the ones meant; ``atlas.csv`` and ``results.json`` must load as data.
"""
from __future__ import annotations

import json
import os
import re
import shlex
import subprocess
import sys
import urllib.request
import zipfile
from pathlib import Path

import pandas as pd
import pytest
import yaml
from bs4 import BeautifulSoup

from ppps.book import HTML, ROOT, atlas_records, ledger, load_plan, package, rerun
from ppps.book.params import SPECIFICATIONS
from ppps.book.site import repository_url

CHAPTER = "01-geometry"
#: the fields of a verdict record that do not depend on the random test points
VERDICT_FIELDS = ("verdict", "constant", "derived", "reason", "remark", "anchor")


@pytest.fixture(scope="session")
def served(built_book, tools):
    with tools.serve(HTML) as url:
        yield url


def fetch(url: str) -> bytes:
    with urllib.request.urlopen(url, timeout=60) as response:
        return response.read()


_BOX_START = '<div class="ppps-rerun docutils container">'


def rerun_box(page_html: str):
    """The page's rerun box, parsed (only it: a chapter's page holds megabytes of figures)."""
    start = page_html.find(_BOX_START)
    assert start >= 0, "the page has no rerun box"
    end = page_html.index("</section>", start)  # the box ends the page's top section
    return BeautifulSoup(page_html[start:end], "html.parser").find("div", class_="ppps-rerun")


def blocks(box) -> dict[str, str]:
    """The box's command blocks by kind (``setup``, ``page``, ``example``, ``archive``, ``variant``)."""
    out = {}
    for div in box.find_all("div", class_=re.compile(r"^ppps-rerun-")):
        if "highlight-bash" in div["class"]:
            kind = next(c for c in div["class"] if c.startswith("ppps-rerun-"))[len("ppps-rerun-"):]
            out[kind] = div.find("pre").get_text()
    return out


def downloads_of_the_site_route(box) -> list[str]:
    """The links of the paragraph that lists what to download from the site."""
    para = next(p for p in box.find_all("p") if p.get_text().startswith("From this site"))
    # the paragraph also links the appendix's setup commands (a page of the book, not a download)
    return [a["href"] for a in para.find_all("a", href=True) if ".html" not in a["href"]]


def run_shell(script: str, cwd: Path, tools, timeout: float = 900) -> subprocess.CompletedProcess:
    proc = subprocess.run(["bash", "-e", "-c", script], cwd=cwd, env=tools.reader_env(), capture_output=True,
                          text=True, timeout=timeout)
    assert proc.returncode == 0, f"{script}\n{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}"
    return proc


@pytest.fixture(scope="session")
def chapter_box(served):
    return rerun_box(fetch(f"{served}/{CHAPTER}.html").decode())


@pytest.fixture(scope="session")
def setup_block(served):
    """The setup commands, given once in the reproducibility appendix (every rerun box links to them)."""
    page = BeautifulSoup(fetch(f"{served}/reproducibility.html").decode(), "html.parser")
    section = page.find(id=rerun.SETUP_LABEL)
    assert section is not None, f"the appendix has no section #{rerun.SETUP_LABEL}"
    found = [div for div in section.find_all("div", class_="ppps-rerun-setup")]
    assert len(found) == 1, f"{len(found)} setup blocks in the appendix's section #{rerun.SETUP_LABEL}"
    return found[0].find("pre").get_text()


def test_every_box_links_the_setup_once_and_does_not_repeat_it(built_book):
    """The install commands stand once, in the appendix; each page's box links to them."""
    pages = [p for p in sorted(HTML.glob("*.html")) if _BOX_START in p.read_text(encoding="utf-8")]
    assert len(pages) > 5, pages
    for page in pages:
        box = rerun_box(page.read_text(encoding="utf-8"))
        assert "setup" not in blocks(box), f"{page.name}: the box repeats the setup commands"
        links = [a["href"] for a in box.find_all("a", href=True)]
        assert any(h.endswith(f"reproducibility.html#{rerun.SETUP_LABEL}") for h in links), f"{page.name}: {links}"


@pytest.fixture(scope="session")
def reader_venv(reader_environment, chapter_box, setup_block, served, tools):
    """The reader's venv: the appendix's setup commands, with the served environment.txt and the served wheel."""
    folder, script = reader_environment
    setup = rerun.logical_lines(setup_block)
    assert setup == [rerun.shell(c) for c in rerun.setup_commands()], setup
    assert script.splitlines() == setup[:2], "the environment was made by other commands than the appendix's"
    assert fetch(f"{served}/environment.txt") == (folder / "environment.txt").read_bytes(), \
        "the served environment.txt is not the file the environment was made from"
    wheel = next(h for h in downloads_of_the_site_route(chapter_box) if h.endswith(".whl"))
    (folder / Path(wheel).name).write_bytes(fetch(f"{served}/{wheel}"))
    run_shell(setup[2], folder, tools)
    venv = folder / rerun.VENV
    where = subprocess.run([str(venv / "bin" / "python"), "-c", "import ppps; print(ppps.__file__)"], cwd=folder,
                           env=tools.reader_env(), capture_output=True, text=True)
    assert where.returncode == 0 and where.stdout.startswith(str(venv)), where.stdout + where.stderr
    return venv


def _check_executed(notebook: Path, changed: dict) -> None:
    nb = json.loads(notebook.read_text(encoding="utf-8"))
    errors = [o for c in nb["cells"] for o in c.get("outputs", []) if o.get("output_type") == "error"]
    assert not errors, errors[0].get("evalue")
    injected = [c for c in nb["cells"] if "injected-parameters" in c["metadata"].get("tags", [])]
    assert injected, "papermill injected no parameters"
    source = "".join(injected[0]["source"])
    for k, v in changed.items():
        assert f"{k} = {v!r}" in source, source


def _check_records(records: list[dict], results: dict, run_parameters: dict, changed: dict) -> None:
    """The rerun's verdicts are the published ones: same items, same verdict, constant, derivation."""
    published = next(r for r in results["runs"] if r["run"] == CHAPTER)
    differing = {k for k in set(run_parameters) | set(published["parameters"])
                 if run_parameters.get(k) != published["parameters"].get(k)}
    assert differing <= set(changed) | {"design_name"}, differing  # the parameters are the same but these
    items = {i["id"]: i for i in results["items"] if i["run"] == CHAPTER}
    assert items and {r["item"] for r in records} == set(items), sorted(items)
    for r in records:
        for field in VERDICT_FIELDS:
            assert r[field] == items[r["item"]][field], (r["item"], field)


def test_a_chapter_reruns_from_the_served_site_alone(reader_venv, chapter_box, served, tools, tmp_path):
    folder = tmp_path / "reader"
    folder.mkdir()
    for href in downloads_of_the_site_route(chapter_box):
        (folder / Path(href).name).write_bytes(fetch(f"{served}/{href}"))
    names = sorted(p.name for p in folder.iterdir())
    assert names == sorted(["environment.txt", package.wheel_name(), package.sdist_name(), f"{CHAPTER}.ipynb",
                            f"{CHAPTER}.parameters.yaml"]), names
    (folder / rerun.VENV).symlink_to(reader_venv, target_is_directory=True)
    command = blocks(chapter_box)["example"].strip()
    changed = {"seed": 7}
    assert command.endswith("-p seed 7"), command
    run_shell(command, folder, tools)
    _check_executed(folder / f"{CHAPTER}.rerun.ipynb", changed)
    assert list((folder / "figures").glob("*.svg")), "the chapter wrote no figure file"
    records = json.loads((folder / f"{CHAPTER}.records.json").read_text())
    parameters = {**yaml.safe_load((folder / f"{CHAPTER}.parameters.yaml").read_text()), **changed}
    _check_records(records, json.loads(fetch(f"{served}/results.json")), parameters, changed)


def test_a_chapter_reruns_from_the_unpacked_archive_alone(reader_venv, built_archive, chapter_box, served, tools,
                                                         tmp_path):
    with zipfile.ZipFile(built_archive) as zf:
        zf.extractall(tmp_path)
    top = tmp_path / rerun.archive_name()
    # the environment made from the site is the archive's: the same pinned file, the same wheel
    assert (top / "environment.txt").read_bytes() == fetch(f"{served}/environment.txt")
    assert (top / package.wheel_name()).read_bytes() == fetch(f"{served}/{package.wheel_name()}")
    (top / rerun.VENV).symlink_to(reader_venv, target_is_directory=True)
    found = blocks(chapter_box)
    cd, page = rerun.logical_lines(found["archive"])
    assert cd == f"cd {rerun.SOURCE}" and page.endswith(f"--only {CHAPTER} --no-html"), found["archive"]
    variant = found["variant"].strip()
    args = shlex.split(" ".join(rerun.logical_lines(variant)))
    name = args[args.index("--variant") + 1]
    assert args[args.index("--set") + 1] == "seed=7", args
    proc = run_shell(f"{cd}\n{variant}", top, tools)
    assert f"{CHAPTER}--{name}" in proc.stdout, proc.stdout
    book = top / rerun.SOURCE / "book"
    _check_executed(book / f"{CHAPTER}--{name}.ipynb", {"seed": 7})
    sidecar = json.loads((book / f"{CHAPTER}--{name}.records.json").read_text())
    assert sidecar["variant"] == name and sidecar["parameters"]["seed"] == 7
    _check_records(sidecar["records"], json.loads((top / "results.json").read_text()), sidecar["parameters"],
                   {"seed": 7})
    assert name in (book / "variants.yml").read_text()


# ---------------------------------------------------------------------------------------------
# The packages the site and the archive serve
# ---------------------------------------------------------------------------------------------
def test_the_site_serves_the_wheel_and_the_source_distribution(built_book):
    wheel, sdist = HTML / package.wheel_name(), HTML / package.sdist_name()
    assert wheel.read_bytes() == (package.PACKAGE / wheel.name).read_bytes()
    with zipfile.ZipFile(wheel) as zf:
        inside = set(zf.namelist())
        assert {i.date_time for i in zf.infolist()} == {(1980, 1, 1, 0, 0, 0)}  # reproducible: no build time
    modules = {p.relative_to(ROOT).as_posix() for p in (ROOT / "ppps").rglob("*.py")}
    assert modules <= inside and "ppps/book/results.schema.json" in inside, sorted(modules - inside)
    assert not any(n.startswith(("tests/", "notebooks/", "book/")) for n in inside)
    import tarfile

    with tarfile.open(sdist) as tar:
        members = {m.name.split("/", 1)[1] for m in tar.getmembers() if m.isfile()}
        assert {(m.mtime, m.uid, m.gid) for m in tar.getmembers()} == {(package.EPOCH, 0, 0)}
    assert sdist.read_bytes()[4:8] == package.EPOCH.to_bytes(4, "little")  # the gzip header's date
    assert set(package.source_files()) <= members
    # the source distribution holds what the repository tracks, except its tests and forge tooling
    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    if tracked.returncode == 0:
        tracked = {f for f in tracked.stdout.splitlines() if (ROOT / f).exists()}
        outside = ("tests/", "tools/", ".ci/", ".github/", ".gitignore")
        assert set(package.source_files()) == {f for f in tracked if not f.startswith(outside)}


def test_the_package_build_is_skipped_when_nothing_changed(built_book):
    before = [(p, p.stat().st_mtime_ns) for p in package.build()]
    assert [(p, p.stat().st_mtime_ns) for p in package.build()] == before


# ---------------------------------------------------------------------------------------------
# Every printed command is valid shell
# ---------------------------------------------------------------------------------------------
#: inline code that is a command for a reader to type
_COMMAND_START = re.compile(r"^(?:\.\./|\.)?(?:venv/bin/|python3?(?:\.11)? |pip |papermill |make |cd |sha256sum |"
                            r"PPPS_RECORD_FILE=|git |unzip |tar )")


def _pages() -> list[Path]:
    skip = {"_static", "_sources", "_modules", "_downloads", "_images"}
    return sorted(p for p in HTML.rglob("*.html") if not skip & set(p.relative_to(HTML).parts)
                  and p.name not in ("genindex.html", "search.html", "py-modindex.html", "api.html"))


#: a highlighted shell block (the rerun box's too), and an inline literal of the prose
_SHELL_BLOCK = re.compile(r'<div class="[^"]*\bhighlight-(?:bash|sh|shell|console)\b[^"]*">.*?</pre>', re.S)
_INLINE_CODE = re.compile(r'<code class="docutils literal notranslate">(.*?)</code>', re.S)


def printed_commands(html: str) -> list[str]:
    """Every shell block of a page (bash, shell, console, the rerun box) and every inline command."""
    found = [BeautifulSoup(m.group(0), "html.parser").find("pre").get_text() for m in _SHELL_BLOCK.finditer(html)]
    for m in _INLINE_CODE.finditer(html):
        text = BeautifulSoup(m.group(1), "html.parser").get_text()
        if _COMMAND_START.match(text):
            found.append(text)
    return found


def _bash_n(text: str) -> str:
    proc = subprocess.run(["bash", "-n"], input=text, capture_output=True, text=True)
    return proc.stderr if proc.returncode else ""


def test_every_printed_command_is_valid_shell(built_book, built_archive):
    seen, bad = {}, {}
    for page in _pages():
        for text in printed_commands(page.read_text(encoding="utf-8")):
            seen.setdefault(page.name, []).append(text)
            problem = _bash_n(text)
            for line in rerun.logical_lines(text):
                try:
                    shlex.split(line, comments=True)
                except ValueError as exc:
                    problem += f"{line}: {exc}"
            if problem:
                bad.setdefault(page.name, []).append((text[:200], problem))
    with zipfile.ZipFile(built_archive) as zf:
        readme = zf.read(f"{rerun.archive_name()}/README.md").decode()
    for block in re.findall(r"^```bash\n(.*?)^```", readme, re.S | re.M):
        seen.setdefault("README.md of the archive", []).append(block)
        if _bash_n(block):
            bad.setdefault("README.md of the archive", []).append((block[:200], _bash_n(block)))
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for block in re.findall(r"^ *```bash\n(.*?)^ *```", readme, re.S | re.M):
        seen.setdefault("README.md", []).append(block)
        if _bash_n(block):
            bad.setdefault("README.md", []).append((block[:200], _bash_n(block)))
    assert bad == {}, bad
    plan = load_plan()
    kinds = {"chapter": [r.output for r in plan if r.paper], "variant": [r.output for r in plan if r.variant],
             "profile": [r.output for r in plan if r.atlas == "profile"], "atlas": ["atlas"],
             "other": ["cite", "reproducibility", "intro"]}
    for kind, outputs in kinds.items():
        for out in outputs:
            assert seen.get(f"{out}.html"), f"no command found on the {kind} page {out}"
    # nothing a reader runs names the repository
    url = repository_url()
    assert not [t for texts in seen.values() for t in texts if url in t]


def test_the_printed_arguments_are_the_parameters_meant(built_book):
    """Each rerun box's commands, split as a shell splits them, give the run's own values back."""
    plan = load_plan()
    for run in plan:
        found = blocks(rerun_box((HTML / f"{run.output}.html").read_text(encoding="utf-8")))
        env, argv = rerun.papermill_command(run)
        assert shlex.split(" ".join(rerun.logical_lines(found["page"]))) == [f"{k}={v}" for k, v in env.items()] + argv, \
            run.output
        archive = rerun.logical_lines(found["archive"])
        args = shlex.split(archive[1])
        assert args == rerun.driver_command(run, plan), run.output
        values = {}
        for i, a in enumerate(args):
            if a == "--set":
                k, v = args[i + 1].split("=", 1)
                values[k] = yaml.safe_load(v)
        assert all(run.parameters[k] == v for k, v in values.items()), (run.output, values)
        assert (run.variant is None) == ("--variant" not in args), run.output
        shipped = yaml.safe_load(rerun.parameter_file(run).read_text(encoding="utf-8"))
        assert shipped == run.parameters, run.output


@pytest.mark.parametrize("value", [
    "The paper's Delta-shaped base.", 'A "quoted" base; $HOME `x` \\ back.', "Légère — ü, 90° ∠ 𝛼.",
    "it's \"both\" ' and \"", "-p seed 7", "", " two  spaces ", "new\nline", "[0, 90, -90]",
])
def test_quoting_round_trips_through_the_shell(value):
    """What bash passes to the program is each argument exactly, whatever a description holds."""
    from ppps.book.plan import Run

    run = Run(ROOT / "notebooks" / "05-layout.ipynb", "atlas-x", {"description": value, "seed": 3,
                                                                  "leg_angles_deg": [0, 90, -90]}, atlas="profile")
    env, argv = rerun.papermill_command(run, {"description": value, "rotated_from": [0, 120, -120]})
    line = rerun.shell(argv, env)
    assert shlex.split(line) == [f"{k}={v}" for k, v in env.items()] + argv
    assert _bash_n(line) == ""
    printed = subprocess.run(["bash", "-c", "printf '%s\\0' " + rerun.shell(argv)], capture_output=True)
    assert printed.stdout.decode().split("\0")[:-1] == argv
    assert argv[argv.index("-r") + 2] == value
    assert yaml.safe_load(argv[argv.index("-y") + 1]) == {"rotated_from": [0, 120, -120]}


def test_the_readme_shows_the_commands_the_book_prints():
    plan = load_plan()
    first = next(r for r in plan if r.paper)
    lines = [line.strip() for line in (ROOT / "README.md").read_text(encoding="utf-8").splitlines()]
    expected = [rerun.shell(c) for c in rerun.setup_commands()] + [rerun.shell(*reversed(rerun.papermill_command(first)))]
    at = lines.index(expected[0])
    assert lines[at:at + len(expected)] == expected, lines[at:at + len(expected)]
    assert rerun.shell(rerun.driver_command(first, plan)) in " ".join(lines)
    assert rerun.shell(rerun.variant_example(first, plan)) in " ".join(lines)


# ---------------------------------------------------------------------------------------------
# The rerun box explains the parameters
# ---------------------------------------------------------------------------------------------
def test_every_template_parameter_is_specified_once(built_book):
    import papermill

    for template in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for name in papermill.inspect_notebook(str(template)):
            spec = SPECIFICATIONS.get(name)
            assert spec and spec.meaning and spec.kind and spec.accepted, f"{template.name}: {name}"


def test_the_rerun_box_explains_every_parameter_and_the_variant_form(built_book):
    plan = load_plan()
    for run in plan:
        box = rerun_box((HTML / f"{run.output}.html").read_text(encoding="utf-8"))
        table = box.find("table", class_="ppps-rerun-parameters")
        rows = [[td.get_text(" ", strip=True) for td in tr.find_all("td")] for tr in table.find("tbody").find_all("tr")]
        assert [r[0] for r in rows] == list(run.parameters), run.output
        for name, shown, meaning, kind, accepted in rows:
            spec = SPECIFICATIONS[name]
            assert (meaning, kind, accepted) == (spec.meaning, spec.kind, spec.accepted), (run.output, name)
        text = re.sub(r"\s+", " ", box.get_text())
        if run.atlas:
            assert "atlas.yml" in text, run.output
        else:
            assert "--variant NAME --set KEY=VALUE" in text and "--variant" in blocks(box)["variant"], run.output
        assert "development home" in text and "git clone" not in text, run.output


# ---------------------------------------------------------------------------------------------
# Data files a program can read
# ---------------------------------------------------------------------------------------------
def test_atlas_csv_loads_with_numeric_columns_and_the_values_of_results_json(built_book):
    csv = pd.read_csv(HTML / atlas_records.CSV_NAME)
    assert list(csv.columns) == list(atlas_records.CSV_COLUMNS)
    text = (HTML / atlas_records.CSV_NAME).read_text(encoding="utf-8")
    assert text.isascii() and "−" not in text
    numeric = ["leg_angle_1_deg", "leg_angle_2_deg", "leg_angle_3_deg", "edge", "dkm_degree", "home_isolated_modes",
               "self_motion_components", "real_self_motion_components", "tilt_r33_min", "tilt_r33_max",
               "det_a_factors", "singularity_surfaces"]
    for col in numeric:
        assert pd.api.types.is_numeric_dtype(csv[col]) and not pd.api.types.is_bool_dtype(csv[col]), (col, csv[col].dtype)
    for col in ("dkm_degree", "home_isolated_modes", "self_motion_components", "det_a_factors"):
        assert pd.api.types.is_integer_dtype(csv[col]), col
    for col in ("home_on_self_motion", "home_pose_singular", "dkm_by_square_roots", "self_motion_reachable",
                "non_singular_mode_change"):
        assert pd.api.types.is_bool_dtype(csv[col]), (col, csv[col].dtype)
    for col in ("aspects", "home_pose_aspect"):
        assert pd.api.types.is_integer_dtype(csv[col]), (col, csv[col].dtype)
    for col in ("design", "platform_along_self_motion", "motion", "surface_types"):
        assert pd.api.types.is_string_dtype(csv[col]) or csv[col].dtype == object, col
    atlas = json.loads((HTML / "results.json").read_text())["atlas"]
    assert list(csv["design"]) == [a["name"] for a in atlas]
    for row, a in zip(csv.to_dict("records"), atlas):
        assert [row[f"leg_angle_{i}_deg"] for i in (1, 2, 3)] == a["leg_angles_deg"]
        assert row["edge"] == a["edge"] and row["dkm_degree"] == a["dkm_degree"]
        assert row["home_on_self_motion"] == (a["home_modes"] == "self-motion")
        assert row["home_isolated_modes"] == a["home_isolated_modes"]
        if a["home_modes"] != "self-motion":
            assert a["home_modes"] == a["home_isolated_modes"]
        real = [c for c in a["self_motion_components"] if c["real"]]
        assert row["self_motion_components"] == len(a["self_motion_components"])
        assert row["real_self_motion_components"] == len(real)
        tilts = [c["r33"] for c in real]
        if tilts:
            assert (row["tilt_r33_min"], row["tilt_r33_max"]) == (min(tilts), max(tilts)), a["name"]
        else:
            assert pd.isna(row["tilt_r33_min"]) and pd.isna(row["tilt_r33_max"])
        assert row["det_a_factors"] == len(a["singularity_factors"])
        assert row["singularity_surfaces"] == len(a["surfaces"])
        assert row["surface_types"] == "; ".join(s["type"] for s in a["surfaces"])
        assert row["home_pose_singular"] == a["home_singular"]
        assert set(row["platform_along_self_motion"].split(", ")) == ({c["branch"] for c in real} or {"none"})
        # the findings beyond the paper: mechanism, DKM structure, aspects and reachability
        assert row["mechanism"] == a["mechanism"]["id"], a["name"]
        assert (row["dkm_galois_group"], row["dkm_by_square_roots"]) == (
            a["dkm_structure"]["system_group"], a["dkm_structure"]["square_roots"]), a["name"]
        asp = a["aspects"]
        assert (row["aspects"], row["home_pose_aspect"], row["self_motion_reachable"], row["non_singular_mode_change"]) \
            == (asp["count"], asp["home_aspect"], asp["reachable"], asp["non_singular_assembly_mode_change"]), a["name"]


def test_results_json_is_valid_against_its_published_schema_and_linked(built_book):
    schema, results = HTML / ledger.RESULTS_SCHEMA.name, HTML / ledger.RESULTS_FILE
    assert schema.read_bytes() == ledger.RESULTS_SCHEMA.read_bytes()
    exe = Path(sys.executable).parent / "check-jsonschema"
    proc = subprocess.run([str(exe), "--schemafile", str(schema), str(results)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    for page in ("key-results.html", "atlas.html", "cite.html"):
        html = (HTML / page).read_text(encoding="utf-8")
        assert 'href="results.json"' in html and 'href="results.schema.json"' in html, page
    assert 'href="atlas.csv"' in (HTML / "cite.html").read_text(encoding="utf-8")
