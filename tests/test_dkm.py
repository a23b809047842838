"""Direct kinematics: the univariate polynomial and the closed-form solver (paper, section 2.2)."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import dkm
from ppps import symbols as S

DESIGN = ppps.paper_design()
ZERO = dict.fromkeys(dkm.ACTUATED_NAMES, 0.0)


def random_pose(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    q *= np.sign(q[0]) or 1.0
    return dict(x=rng.uniform(-1, 1), y=rng.uniform(-1, 1), z=rng.uniform(-1, 1),
                q1=q[0], q2=q[1], q3=q[2], q4=q[3])


def actuated_of(design, pose):
    ik = ppps.inverse_kinematics(design, pose)
    return {k: ik[k] for k in dkm.ACTUATED_NAMES}


def test_distance_equations_vanish_on_inverse_kinematics():
    rng = np.random.default_rng(3)
    eqs = ppps.distance_equations(DESIGN)
    f = sp.lambdify(S.joints, eqs)
    for _ in range(20):
        ik = ppps.inverse_kinematics(DESIGN, random_pose(rng))
        assert np.allclose(f(*(ik[str(s)] for s in S.joints)), 0, atol=1e-12)


def test_dkm_polynomial_degree_four_at_generic_inputs():
    P = ppps.dkm_polynomial(DESIGN)
    assert P.degree() == 4
    rng = np.random.default_rng(5)
    values = dict(zip(S.actuated, rng.uniform(-1, 1, 6)))
    lc = float(P.all_coeffs()[0].subs(values))
    assert abs(lc) > 1e-6


def test_leading_coefficient_and_degree_drop_at_equal_heights():
    coeffs = ppps.dkm_polynomial(DESIGN).all_coeffs()
    z1, z2, z3 = S.rho1z, S.rho2z, S.rho3z
    form = z1**2 + z2**2 + z3**2 - z1*z2 - z1*z3 - z2*z3
    assert sp.expand(coeffs[0] - 9 * form**2) == 0
    equal = {z1: S.rho3z, z2: S.rho3z}
    restricted = [sp.expand(c.subs(equal)) for c in coeffs]
    assert restricted[0] == 0 and restricted[1] == 0 and restricted[2] != 0   # quartic -> quadratic


def test_dkm_polynomial_vanishes_at_every_assembly_mode():
    rng = np.random.default_rng(7)
    for _ in range(10):
        pose = random_pose(rng)
        ik = ppps.inverse_kinematics(DESIGN, pose)
        coeffs = dkm.dkm_polynomial_coefficients(DESIGN, actuated_of(DESIGN, pose))
        value = np.polyval(coeffs, ik["rho1x"])
        assert abs(value) < 1e-8 * max(1.0, np.abs(coeffs).max())


def test_monic_quadratic_resultant_matches_sympy():
    a, b, t = sp.symbols("a b t")
    p = sp.Poly(t**2 + a*t + b, t, a, b)
    q = sp.Poly(t**3 - 2*a*t + b**2, t, a, b)
    assert sp.expand(dkm.monic_quadratic_resultant(p, q, t).as_expr() - sp.resultant(p.as_expr(), q.as_expr(), t)) == 0


@pytest.mark.parametrize("seed", range(4))
def test_round_trips_at_random_poses(seed):
    rng = np.random.default_rng(100 + seed)
    for _ in range(25):
        pose = random_pose(rng)
        act = actuated_of(DESIGN, pose)
        sol = ppps.direct_kinematics(DESIGN, act)
        assert not sol.positive_dimensional
        assert any(dkm._same_pose(pose, p, 1e-7) for p in sol.poses)
        assert 1 <= len(sol.poses) <= 4
        for p in sol.poses:
            assert p["q1"] >= 0
            ik = ppps.inverse_kinematics(DESIGN, p)
            assert max(abs(ik[k] - act[k]) for k in act) < 1e-9


def test_round_trips_for_another_design():
    design = ppps.Design(leg_angles_deg=(0, 90, 200), edge=1.5)
    rng = np.random.default_rng(11)
    for _ in range(20):
        pose = random_pose(rng)
        sol = ppps.direct_kinematics(design, actuated_of(design, pose))
        assert any(dkm._same_pose(pose, p, 1e-7) for p in sol.poses)


def test_equal_heights_are_handled():
    act = dict(ZERO, rho1y=0.2, rho2y=-0.1, rho3y=0.3, rho1z=0.4, rho2z=0.4, rho3z=0.4)
    sol = ppps.direct_kinematics(DESIGN, act)
    assert len(sol.poses) == 2 and not sol.positive_dimensional
    for p in sol.poses:   # upright platforms
        assert abs(p["q2"]) < 1e-12 and abs(p["q3"]) < 1e-12


def test_no_real_assembly_gives_empty_list():
    assert ppps.direct_kinematics(DESIGN, dict(ZERO, rho2z=3.0)).poses == []
    assert ppps.direct_kinematics(DESIGN, dict(ZERO, rho1y=3.0)).poses == []


def test_vectorized_count_agrees_with_scalar_solver():
    rng = np.random.default_rng(13)
    grid = {k: rng.uniform(-1.2, 1.2, 300) for k in dkm.ACTUATED_NAMES}
    counts = dkm.count_real_solutions(DESIGN, grid)
    for j in range(0, 300, 3):
        sol = ppps.direct_kinematics(DESIGN, {k: grid[k][j] for k in grid})
        assert counts[j] == len(sol.poses)


def test_input_validation():
    with pytest.raises(TypeError):
        ppps.direct_kinematics(DESIGN, [0] * 6)
    with pytest.raises(ValueError):
        ppps.direct_kinematics(DESIGN, dict(ZERO, rho1y=float("nan")))
    with pytest.raises(ValueError):
        ppps.direct_kinematics(DESIGN, dict(ZERO, rho4y=0.0))
    with pytest.raises(TypeError):
        ppps.direct_kinematics("paper", ZERO)
    with pytest.raises(TypeError):
        ppps.dkm_polynomial(None)
