"""The computations and the wording behind chapter 2 (direct kinematics and self-motion), for several designs."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import dkm, selfmotion as sm, symbols as S
from ppps.book.chapters import direct_kinematics as words
from ppps.design import Design

PAPER = ppps.paper_design()
OTHER = Design(leg_angles_deg=(0, 100, -130), edge=1, name="other")
U_SHAPED = Design(leg_angles_deg=(0, 90, -90), edge=1, name="u")
RATIONAL = Design(leg_angles_deg=(0, 90, 180), edge=1.5, name="rational")  # its numbers are rational: a fast quartic


@pytest.mark.parametrize("design", [PAPER, RATIONAL], ids=["paper", "rational"])
def test_distance_equations_are_identities_and_the_quartic_has_no_extraneous_factor(design):
    rng = np.random.default_rng(7)
    check = dkm.distance_equation_check(design, rng, 4)
    assert check["remainders"] == [0, 0, 0] and check["monic"], check
    assert check["residual"] < 1e-12, check
    roots = dkm.quartic_root_check(design, rng, 4)
    assert roots["recovered"] == 4 and roots["vanish"] < 1e-9 and roots["matched"] == roots["four_mode_cases"], roots
    assert not words.quartic_failures(ppps.dkm_polynomial(design), roots, 4), roots


def test_same_pose_identifies_q_and_minus_q_only():
    p = dict(x=0.1, y=-0.2, z=0.3, q1=0.5, q2=0.5, q3=0.5, q4=0.5)
    assert dkm.same_pose(p, {k: (-v if k[0] == "q" else v) for k, v in p.items()})
    assert not dkm.same_pose(p, dict(p, q4=-0.5))
    assert not dkm.same_pose(p, dict(p, z=0.3 + 1e-6))


def test_equal_heights_at_the_paper_design_against_a_direct_substitution():
    q = sm.equal_height_polynomial(PAPER)
    P = ppps.dkm_polynomial(PAPER).as_expr()
    direct = sp.expand(P.subs({S.rho1z: 0, S.rho2z: 0, S.rho3z: 0}))
    assert sp.expand(q["polynomial"] - direct) == 0
    assert q["poly"].degree() == 2 and q["height_free"] and q["vanishes_on_concurrency"]
    # numeric: at a random common height the polynomial is the same
    f = sp.lambdify([S.rho1x, S.rho1y, S.rho2y, S.rho3y, sm.h], P.subs({S.rho1z: sm.h, S.rho2z: sm.h, S.rho3z: sm.h}) - direct)
    assert abs(f(0.3, 0.1, -0.4, 0.2, 0.77)) < 1e-12
    cof, at_zero = sm.sigma_cofactors(q["poly"])
    assert all(c == 0 for c in at_zero) and cof[0].is_number and cof[0] != 0, (cof, at_zero)
    b = dkm.equal_height_branches(PAPER)
    assert b["degenerate"] == ["flipped"] and b["r"][0] > 1, b
    assert not words.height_failures(q, b, sm.horizontal_component(PAPER))


def test_equal_height_branches_when_there_is_no_horizontal_self_motion():
    b = dkm.equal_height_branches(OTHER)
    assert b["degenerate"] == [] and min(b["r"]) > 1e-6, b
    assert sm.horizontal_component(OTHER) is None
    assert "Neither branch" in words.branches_text(b["r"], b["degenerate"], dkm.SELF_MOTION_TOLERANCE)


@pytest.mark.parametrize("design", [PAPER, RATIONAL], ids=["paper", "rational"])
def test_every_component_checked_and_concurrency_in_each(design):
    rng = np.random.default_rng(3)
    conditions = ppps.self_motion_conditions(design)
    checks = [sm.check_component(design, c, rng, n=2) for c in conditions]
    assert not words.component_failures(checks, conditions), checks
    assert all(ch["on"] == 2 for ch in checks if ch["real"]), checks
    assert all(r == 0 for r in sm.concurrency_remainders(design, conditions))
    table = words.component_table(checks).data
    assert table.count("\n| ") == len(conditions) + 1, table


def test_check_component_sees_a_point_off_the_component():
    """The fibre test is not vacuous: at a point moved off the component the solver's fibre is finite."""
    c = ppps.self_motion_conditions(PAPER)[0]
    A, b = sm.generator_matrix(PAPER, c)
    assert np.allclose(A.imag, 0) and np.linalg.matrix_rank(A.real) == 3
    off = dict.fromkeys(dkm.ACTUATED_NAMES, 0.0) | {"rho1z": 1e-3}
    assert abs(float(np.max(np.abs(A.real @ np.array([off[k] for k in dkm.ACTUATED_NAMES]) + b.real)))) > 1e-4
    assert not ppps.direct_kinematics(PAPER, off).positive_dimensional


def test_axes_angles():
    a = sm.axes_angles(OTHER)
    assert a["directed"] == [100, 130, 130] and a["lines"] == [80, 50, 50] and not a["parallel"], a
    assert sm.axes_angles(U_SHAPED)["parallel"]


def test_home_solution_set_of_the_paper_and_its_words():
    home = sm.home_solution_set(PAPER)
    assert len(home["families"]) == 1 and len(home["isolated"]) == 2 and home["home_isolated"], home
    assert not words.home_failures(home)
    rows, md = words.home_pieces(home, S.pose)
    assert [r[0] for r in rows].count("isolated") == 2 and sum(r[3] for r in rows) == 1, rows
    assert md.count("Piece ") == 3 and "the home pose of Figure 1" in md
    assert "is one of the isolated solutions" in words.home_text(home, rows)


def test_motions_of_the_paper_are_cardanic_exactly_and_numerically():
    rng = np.random.default_rng(5)
    conditions = ppps.self_motion_conditions(PAPER)
    phis = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    motions = sm.measured_motions(PAPER, conditions, rng, phis)
    assert len(motions) == 1 and motions[0]["cardanic"], motions
    assert abs(motions[0]["r"] - 1 / np.sqrt(3)) < 1e-6 and abs(motions[0]["R"] - 2 / np.sqrt(3)) < 1e-6, motions[0]
    horizontal = sm.horizontal_component(PAPER)
    exact = sm.exact_cardanic_motion(PAPER, horizontal)
    assert exact["holds"] and exact["kind"] == "flipped"
    assert not words.motion_failures(motions, exact, horizontal)
    assert max(sm.cardanic_deviation(PAPER, dict.fromkeys(dkm.ACTUATED_NAMES, 0.0), phis).values()) < 1e-6
    text = words.exact_family_text(exact, horizontal, sm.c_t, sm.s_t)
    assert r"\vartheta" in text and "c_t" not in text and "psi" not in text, text


def test_figure_base_and_the_solution_maps():
    rng = np.random.default_rng(11)
    c = ppps.self_motion_conditions(PAPER)[0]
    home = ppps.direct_kinematics(PAPER, dict.fromkeys(dkm.ACTUATED_NAMES, 0.0))
    at_home, base = sm.figure_base(PAPER, c, home, rng)
    assert at_home and base == dict.fromkeys(dkm.ACTUATED_NAMES, 0.0)
    slices = sm.solution_map_slices(PAPER, base, [c], 21)
    assert [s["counts"].shape for s in slices] == [(21, 21)] * 2
    # the slice (rho1y, rho1z) meets the component rho1y + rho2y + rho3y = 0, equal heights in one point
    (u, v), = slices[0]["locus"]
    assert np.allclose(u, 0) and np.allclose(v, 0), (u, v)
    assert slices[0]["counts"][10, 10] == -1
    agree = sm.solution_map_agreement(PAPER, base, slices[0], rng, 10)
    assert agree == 10
    assert not words.map_failures(slices, 21, agree, 10, True, -1)
    assert words.map_failures(slices, 21, 9, 10, True, 2)  # a disagreement and a wrong base count are reported


def test_perturbation_text_and_tables_cite_the_same_condition_numbers():
    base = dict.fromkeys(dkm.ACTUATED_NAMES, 0.0)
    eps = np.logspace(-1, -5, 9)
    label = r"heights ($\rho_{1z}=\varepsilon$)"
    studies = {label: dkm.perturbation_study(PAPER, base, {"rho1z": 1.0}, eps)}
    at_zero = dkm.perturbation_study(PAPER, base, {"rho1y": 1.0}, [0.0])[0]
    counts = sorted({r["count"] for r in studies[label] if not r["positive_dimensional"]})
    text = words.perturbation_text(studies, counts, at_zero)
    table = words.perturbation_table(label, studies[label], dkm.real_root_count).data
    top = max(max(r["conditions"]) for r in studies[label] if not r["positive_dimensional"] and r["conditions"])
    cited = words.scientific(top)
    assert cited in text and cited in table, (cited, text)
    assert not words.perturbation_failures(studies, counts, at_zero)
    assert dkm.real_root_count(studies[label][0]) == 4


def test_wording_functions_say_what_the_numbers_say():
    assert words.yes(True) == "yes" and words.orientation(1.0) == "upright"
    assert words.checks_list({"a": True, "b": False}) == "- a: **holds**\n- b: **fails**"
    assert words.distance_failures({"remainders": [0, 1, 0], "residual": 0.0, "monic": True})
    assert "$R_{33} = -1$" in words.posture_text(-1.0, "flipped", False)
    assert "cannot reach" in words.posture_text(-1.0, "flipped", False)
    assert "can reach" in words.posture_text(0.5, "tilted", False)
    assert set(words.PRINTED) >= {"eq-18", "fig-2", "claim-numerical-miss"}


def test_the_remarks_on_the_print_follow_the_results():
    """The reasons and remarks of the verdicts against the print are generated from what the page computed."""
    eps = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5]
    heights = [dict(eps=e, positive_dimensional=e < 2e-5, conditions=[3.0] if e < 2e-5 else [6.0 / e**3], count=4)
               for e in eps]
    flat = [dict(eps=e, positive_dimensional=False, conditions=[3.4], count=2) for e in eps]
    studies = {"heights ($\\rho_{1z}=\\varepsilon$)": heights, "concurrency ($\\rho_{1y}=\\varepsilon$)": flat}
    text = words.numerical_miss_remark(studies, [2, 4], dict(coefficients=[0.0, 0.0]))
    assert "two or four" in text and "$1/\\varepsilon^{3}$ when $\\rho_{1z}=\\varepsilon$" in text, text
    assert "$\\varepsilon \\le 10^{-5}$" in text and "identically zero polynomial" in text, text
    calm = words.numerical_miss_remark({"concurrency ($x$)": flat}, [2], dict(coefficients=[1.0]))
    assert "ill-conditioned" not in calm and "tolerance" not in calm and "identically zero" not in calm, calm
    exact = dict(kind="flipped", geometry=dict(centre_radius2=sp.Rational(4, 3), fixed_centrode_radius2=sp.Rational(16, 3),
                                               moving_centrode_radius2=sp.Rational(4, 3), circumradius2=sp.Rational(4, 3)))
    assert "$r = \\frac{2 \\sqrt{3}}{3}$" in words.cardanic_reason(exact) and words.cardanic_derived(exact).endswith(
        "r=\\frac{2 \\sqrt{3}}{3}")
    assert "(here 120°)" in words.concurrent_axes_remark(dict(directed=[120, 120, 120], lines=[60, 60, 60]))
    P = sp.Poly(S.rho1x**4 + 1, S.rho1x)
    assert "degree 4" in words.quartic_reason(P, 9 * S.rho1z**2, dict(matched=7, four_mode_cases=7)) and "all 7 of the 7" \
        in words.quartic_reason(P, 9 * S.rho1z**2, dict(matched=7, four_mode_cases=7))
    assert "in 6 of the 7" in words.quartic_reason(P, 9 * S.rho1z**2, dict(matched=6, four_mode_cases=7))
    home = dict(isolated=[dict(exact=dict(x=2, q1=1, q2=0, q3=0, q4=0), is_home=True),
                          dict(exact=dict(x=-2, q1=0, q2=0, q3=0, q4=1), is_home=False)],
                home_pose={}, home_isolated=True,
                families=[dict(r33=[-1.0], basis=[S.x - 1, S.q1, S.q2**2 + S.q3**2 - 1])])
    text = words.fig2_remark(home)
    assert "$x = 2,\\ q = (1, 0, 0, 0)$" in text and "the half-turn about $z$" in text, text
    assert "q_{1} = 0" in text and "x - 1" not in text, text


def test_the_closing_sentence_on_the_paper_follows_the_results():
    """Each part of the summary's sentence on the paper's claims comes from a result of the run."""
    from ppps.book.chapters.direct_kinematics import paper_closing

    r = dict(same_ideal=True, motions=[{"cardanic": True}], n_families=2, home_isolated=True, eq19_constant=sp.Integer(-4))
    held = paper_closing(r)
    assert "confirms its three conditions and the Cardanic motion" in held and "$-4$ times" in held
    assert "are assembly modes at the home actuated values" in held and "isolated mode the motion never reaches" in held
    failed = paper_closing(dict(r, same_ideal=False, motions=[{"cardanic": False}], n_families=0, home_isolated=False))
    assert "does not confirm its three conditions, not the Cardanic motion" in failed
    assert "no moving platform is an assembly mode" in failed and "is not one of the isolated modes" in failed
