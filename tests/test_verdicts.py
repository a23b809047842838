"""The ledger's grouping by the book's own definitions: inputs apart, the slip printed, Figure 2 one item.

No build: the pages are generated from entries made here.
"""
from __future__ import annotations

from ppps.book import ledger
from ppps.paper import INPUT_ITEMS, ITEMS, VERDICTS, item


def _entries(overrides: dict | None = None) -> list[dict]:
    """One entry per registry item, as :func:`ppps.book.ledger.collect` makes them, every verdict exact."""
    out = []
    for it in ITEMS:
        e = {"id": it.id, "kind": it.kind, "location": it.location, "summary": it.summary, "printed": it.printed,
             "chapter": it.chapter, "role": it.role, "verdict": "exact", "constant": None, "derived": None,
             "remark": None, "reason": "It holds.", "anchor": "somewhere", "run": it.chapter, "evidence": {}}
        e.update((overrides or {}).get(it.id, {}))
        out.append(e)
    return out


def test_the_inputs_are_the_data_and_definitions_the_paper_restates():
    assert set(INPUT_ITEMS) == {"eq-01", "eq-02", "eq-03", "eq-04", "eq-07", "eq-08", "eq-09", "eq-11"}
    assert all(item(i).role == "input" for i in INPUT_ITEMS)
    assert item("eq-05").role == item("eq-10").role == "result"


def test_figure_2_is_one_item():
    fig2 = [it for it in ITEMS if "Figure 2" in it.location]
    assert [it.id for it in fig2] == ["fig-2"], [it.id for it in fig2]


def test_the_budget_verdict_is_kept():
    assert "not computed within the budget" in VERDICTS


def test_key_results_count_results_and_list_inputs_apart():
    entries = _entries()
    md = ledger.key_results_markdown(entries, [])
    n_inputs = len(INPUT_ITEMS)
    n_results = len(ITEMS) - n_inputs
    table = md[md.index("```{list-table}"):md.index("```", md.index("```{list-table}") + 3)]
    assert f"* - [exact]{{.ppps-badge .ppps-verdict-exact}}\n  - {n_results}\n" in table, table
    assert f"* - [{ledger.INPUT_LABEL}]{{.ppps-badge .ppps-input}}\n  - {n_inputs}\n" in table, table
    exact = md[md.index("## What holds exactly"):md.index("## Restated as input")]
    inputs = md[md.index("## Restated as input"):]
    for it in ITEMS:
        row = f"<ledger-{it.id}>"
        if it.role == "input":
            assert row in inputs and row not in exact, it.id
        else:
            assert row in exact and row not in inputs.split("## Out of scope")[0], it.id


def test_the_ledger_marks_inputs_and_counts_results():
    md = ledger.ledger_markdown(_entries())
    n_inputs = len(INPUT_ITEMS)
    assert f"(of {len(ITEMS) - n_inputs} results)" in md
    assert f"{n_inputs} items restate an input or a definition" in md
    assert md.count(f"[{ledger.INPUT_LABEL}]{{.ppps-badge .ppps-input}}") == n_inputs


def test_errata_print_the_slip_not_the_reason():
    slip = "The paper prints no constant. Its degree is six."
    entries = _entries({"eq-20": {"verdict": "holds with a remark", "reason": "Differentiating gives the form.",
                                  "remark": slip}})
    md = ledger.key_results_markdown(entries, [])
    errata = md[md.index("## Errata and remarks"):]
    line = next(ln for ln in errata.splitlines() if "<ledger-eq-20>" in ln)
    assert "Slip: The paper prints no constant" in line and "Its degree" not in line, line
    assert "Differentiating" not in line, line
    row = ledger.ledger_markdown(entries)
    assert "*Why:* Differentiating gives the form." in row and f"*Slip:* {slip}" in row


def test_out_of_scope_statements_cite_the_works_they_are_about():
    md = ledger.ledger_markdown(_entries())
    assert "{cite:p}`husty1994,karger2002,wohlhart2002`" in md
    assert "{cite:p}`siropa`" in md and "{cite:p}`bonev2006agile`" in md


def test_a_regenerated_figure_with_a_slip_is_graded_holds_with_a_remark():
    import pytest
    from ppps.book import record
    with pytest.raises(ValueError, match="holds with a remark"):
        record.verdict("fig-4", "regenerated", anchor="som-figure", reason="Redrawn.",
                       remark="The caption says workspace.")


def test_a_remark_is_recorded_as_a_sentence_with_its_full_stop():
    from ppps.book import record
    record.verdict("fig-4", "holds with a remark", anchor="som-figure", reason="Redrawn.",
                   remark="The caption says workspace (for the isolated points)")
    assert record.RECORDS[-1]["remark"] == "The caption says workspace (for the isolated points).", record.RECORDS[-1]
    record.RECORDS.pop()
