"""The benchmark's table (``make bench``): every measured step gets a row with its target."""
from __future__ import annotations

from ppps.book import bench


def test_the_table_lists_the_hard_layout_and_the_findings_steps():
    results = {
        "hard layout": [{"step": "checks of the elimination basis (reduced, in the ideal)", "cpu (s)": 30.2,
                         "over budget": True, "budget (s)": 30, "layout": [0, 95, -125]}],
        "findings": [{"step": "aspects: count, home modes, borders, reachability", "layout": [0, 100, -130],
                      "cpu (s)": 2.5, "target": 10},
                     {"step": "DKM structure: the layout-plane theorem", "layout": None, "cpu (s)": 4.0, "target": None}],
    }
    rows = bench.markdown(results).splitlines()
    assert any("0°, 95°, −125°" in r and "past the budget after 30.2" in r for r in rows), rows
    assert any("aspects: count" in r and "at legs 0°, 100°, −130°" in r and "| 2.5 |" in r and "≤ 10" in r
               for r in rows), rows
    assert any("layout-plane theorem (once, for every layout)" in r and r.endswith("| 4 |  |") for r in rows), rows

