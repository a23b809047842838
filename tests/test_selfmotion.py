"""Self-motion: computed conditions, detection, the Cardanic family (paper, section 2.2)."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import dkm, paper, selfmotion as sm
from ppps import symbols as S

DESIGN = ppps.paper_design()
ZERO = dict.fromkeys(dkm.ACTUATED_NAMES, 0.0)


def on_locus(rng):
    a, b, h = rng.uniform(-0.8, 0.8, 3)
    return dict(rho1y=a, rho2y=b, rho3y=-a - b, rho1z=h, rho2z=h, rho3z=h)


def test_conditions_span_the_printed_ones():
    (component,) = ppps.self_motion_conditions(DESIGN)
    assert component.real and component.branch == "flipped" and component.dimension == 3
    derived = list(component.generators)
    printed = paper.printed_self_motion_conditions()
    G = sp.groebner(derived, *S.actuated, order="grevlex")
    H = sp.groebner(printed, *S.actuated, order="grevlex")
    assert G.exprs == H.exprs


def test_conditions_for_a_bigger_platform():
    assert ([c.generators for c in ppps.self_motion_conditions(ppps.Design(edge=2))]
            == [c.generators for c in ppps.self_motion_conditions(DESIGN)])


def test_polynomial_vanishes_identically_on_locus():
    coeffs = ppps.dkm_polynomial(DESIGN).all_coeffs()
    (component,) = ppps.self_motion_conditions(DESIGN)
    subs = sp.solve(list(component.generators), [S.rho3y, S.rho1z, S.rho2z], dict=True)[0]
    assert all(sp.expand(c.subs(subs)) == 0 for c in coeffs)


def test_each_condition_is_needed():
    rng = np.random.default_rng(1)
    for drop in range(3):
        for _ in range(5):
            act = on_locus(rng)
            if drop == 0:
                act["rho1y"] += 0.1
            elif drop == 1:
                act["rho1z"] += 0.1
            else:
                act["rho3z"] += 0.1
            sol = ppps.direct_kinematics(DESIGN, act)
            assert not sol.positive_dimensional and len(sol.poses) <= 4


def test_self_motion_detected_at_home_and_on_locus():
    assert ppps.direct_kinematics(DESIGN, ZERO).positive_dimensional
    rng = np.random.default_rng(2)
    for _ in range(20):
        act = on_locus(rng)
        sol = ppps.direct_kinematics(DESIGN, act)
        assert sol.positive_dimensional
        for phi in np.linspace(0, 2 * np.pi, 7):
            pose = sol.families[0].pose(phi)
            ik = ppps.inverse_kinematics(DESIGN, pose)
            assert max(abs(ik[k] - act[k]) for k in act) < 1e-9
        assert int(dkm.count_real_solutions(DESIGN, act)) == -1


def test_not_detected_off_locus():
    rng = np.random.default_rng(4)
    for _ in range(30):
        act = {k: rng.uniform(-1, 1) for k in dkm.ACTUATED_NAMES}
        assert not ppps.direct_kinematics(DESIGN, act).positive_dimensional


def test_home_solution_set():
    exact = dict.fromkeys(dkm.ACTUATED_NAMES, 0)
    comps = sm.solution_components(DESIGN, exact)
    dims = sorted(c["dimension"] for c in comps)
    assert dims == [0, 0, 1]
    points = [p for c in comps for p in c["points"]]
    home = ppps.home_pose(DESIGN)
    assert any(all(sp.simplify(p[k] - home[k]) == 0 for k in home) for p in points)
    family = [c for c in comps if c["dimension"] == 1][0]["basis"]
    assert S.q1 in family and S.q4 in family        # the family is the flipped platform


def test_cardanic_family_and_geometry():
    assert all(r == 0 for r in sm.family_residuals(DESIGN))
    g = sm.cardanic_geometry(DESIGN)
    assert g["kind"] == "flipped"
    assert g["centre_radius2"] == g["circumradius2"]
    assert g["fixed_centrode_radius2"] == 4 * g["circumradius2"]
    assert g["moving_centrode_radius2"] == g["circumradius2"]
    assert g["axis_offsets"] == [0, 0, 0] and g["third_normal_check"] == 0


def test_cardanic_numeric_matches():
    num = sm.cardanic_numeric(DESIGN, ZERO, np.linspace(0.1, 6.0, 9))
    rc = num["circumradius"]
    O = np.asarray(num["O"])
    assert np.allclose(np.linalg.norm(num["G"] - O, axis=1), rc, atol=1e-9)
    assert np.allclose(np.linalg.norm(num["I"] - O, axis=1), 2 * rc, atol=1e-6)
    assert np.allclose(np.linalg.norm(num["I_moving"] - num["Vbar"], axis=1), rc, atol=1e-6)
    assert np.abs(num["axis_offsets"]).max() < 1e-12


def test_real_zero_set_of_form_rejects_indefinite():
    a, b = sp.symbols("a b")
    assert sm.real_zero_set_of_form(a**2 - b**2, [a, b]) is None
    assert sm.real_zero_set_of_form(a**2 + b**2, [a, b]) == [a, b]


def test_bad_design_type():
    with pytest.raises(TypeError):
        ppps.self_motion_conditions("paper")
