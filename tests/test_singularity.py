"""Jacobians and parallel singularities (ppps.singularity; paper section 3)."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import paper
from ppps import symbols as S
from ppps import singularity as sg
from ppps.algebra import reduce_unit_norm, unit_norm
from ppps.geometry import platform_points, rotation_matrix, leg_frame

DESIGNS = [ppps.paper_design(), ppps.Design((0, 90, -90), 1, name="legs90"), ppps.Design(edge=2, name="edge2")]
IDS = [d.name for d in DESIGNS]


def _random_poses(n, seed):
    rng = np.random.default_rng(seed)
    qs = sg.random_unit_quaternions(n, seed)
    return [dict(zip("xyz", rng.uniform(-1, 1, 3)), q1=q[0], q2=q[1], q3=q[2], q4=q[3]) for q in qs]


@pytest.mark.parametrize("design", DESIGNS, ids=IDS)
def test_symbolic_jacobians_match_finite_differences(design):
    A_of = sg.jacobian_function(design)
    _, B = sg.jacobians(design)
    Bn = np.array(B, dtype=float)
    for pose in _random_poses(6, 11):
        J = sg.finite_difference_jacobian(design, pose)
        A = A_of([pose["q1"], pose["q2"], pose["q3"], pose["q4"]])
        # A t + B rho_dot = 0 for every twist t, with rho_dot = J t
        assert np.allclose(A + Bn @ J, 0, atol=1e-7)


@pytest.mark.parametrize("design", DESIGNS, ids=IDS)
def test_angular_part_is_the_cross_product_form_on_unit_quaternions(design):
    """Rows of A are -[e, (R V_i) x e] for the leg directions e (rigid-body velocity of C_i)."""
    A, _ = sg.jacobians(design)
    R = rotation_matrix(S.quaternion)
    rows = []
    for i, V in zip((1, 2, 3), platform_points(design)):
        r = R * V
        for k in (1, 2):
            e = leg_frame(design, i)[:, k]
            rows.append(list(-e.T) + list(-(r.cross(e)).T))
    assert all(reduce_unit_norm(a - b) == 0 for a, b in zip(A, sp.Matrix(rows)))


@pytest.mark.parametrize("design", DESIGNS, ids=IDS)
def test_serial_jacobian_is_the_identity(design):
    _, B = sg.jacobians(design)
    assert B == sp.eye(6) and B.det() == 1


@pytest.mark.parametrize("design", DESIGNS, ids=IDS)
def test_factor_product_equals_det_A(design):
    A, _ = sg.jacobians(design)
    det = sp.expand(A.det(method="berkowitz"))
    c, factors = sg.parallel_singularity(design)
    product = c * sp.Mul(*(f**m for f, m in factors))
    assert reduce_unit_norm(det - product) == 0
    assert not (det.free_symbols - set(S.quaternion))
    f_det = sp.lambdify(S.quaternion, det)
    f_prod = sp.lambdify(S.quaternion, product)
    for q in sg.random_unit_quaternions(20, 3):
        assert np.isclose(f_det(*q), f_prod(*q), atol=1e-12)
        assert np.isclose(np.linalg.det(sg.jacobian_function(design)(q)), f_det(*q), atol=1e-12)


def test_paper_factors_are_the_printed_ones():
    c, factors = sg.parallel_singularity(ppps.paper_design())
    printed = paper.printed_det_A_factors()
    assert sorted(map(str, (f for f, _ in factors))) == sorted(map(str, printed))
    assert c == 3 * sp.sqrt(3) / 4


def test_surfaces_reduce_from_the_factors():
    surfaces = sg.singularity_surfaces(ppps.paper_design())
    c, factors = sg.parallel_singularity(ppps.paper_design())
    # on each surface (q1 >= 0 from the unit norm) some factor of det A vanishes; off them, none does
    prod = sp.lambdify(S.quaternion, sp.Mul(*(f**m for f, m in factors)))
    for surface in surfaces:
        Q2, Q3, Q4 = (a.ravel() for a in sg.surface_mesh(surface, 10))
        keep = ~np.isnan(Q2)
        Q2, Q3, Q4 = Q2[keep], Q3[keep], Q4[keep]
        Q1 = np.sqrt(np.clip(1 - Q2**2 - Q3**2 - Q4**2, 0, None))
        assert np.allclose(prod(Q1, Q2, Q3, Q4), 0, atol=1e-12)
    surf = sp.lambdify(S.quaternion, sp.Mul(*surfaces))
    for q in sg.random_unit_quaternions(50, 5):
        # (q1^2 - q4^2)(q1^2 - q2^2 - q3^2 + q4^2) = (q2^2 + q3^2 + 2 q4^2 - 1)(2 q2^2 + 2 q3^2 - 1) if |q| = 1
        assert np.isclose(prod(*q), surf(*q), atol=1e-12)
    for s, printed in zip(surfaces, paper.printed_singularity_surfaces()):
        assert sp.expand(s - printed) == 0


@pytest.mark.parametrize("design", DESIGNS, ids=IDS)
def test_rank_drops_on_each_factor(design):
    surfaces = sg.singularity_surfaces(design)
    for surface in surfaces:
        Q2, Q3, Q4 = sg.surface_mesh(surface, 12)
        pts = np.stack([Q2, Q3, Q4], axis=-1).reshape(-1, 3)
        pts = pts[~np.isnan(pts).any(axis=1)]
        q1 = np.sqrt(np.clip(1 - np.sum(pts**2, axis=1), 0, None))
        q = np.column_stack([q1, pts])
        s = sg.smallest_singular_value(design, q)
        assert np.all(s < 1e-9)
        A = sg.jacobian_function(design)(q)
        assert np.all(np.linalg.matrix_rank(A, tol=1e-8) == 5)
    # away from every surface the rank is full
    q = sg.random_unit_quaternions(200, 9)
    values = np.array([[float(f.subs(dict(zip(S.quaternion, row)))) for f in surfaces] for row in q])
    far = np.min(np.abs(values), axis=1) > 0.05
    assert far.sum() > 50
    assert np.all(sg.smallest_singular_value(design, q[far]) > 1e-3)


def test_classification_of_the_paper_surfaces():
    ell, cyl = sg.singularity_surfaces(ppps.paper_design())
    e, c = sg.classify_quadric(ell), sg.classify_quadric(cyl)
    assert e["type"] == "spheroid (oblate)"
    assert sorted(s for s, _ in e["semi_axes"]) == [sp.sqrt(2) / 2, 1, 1]
    assert c["type"] == "circular cylinder" and c["axis"] == [0, 0, 1]
    assert [s for s, _ in c["semi_axes"]] == [sp.sqrt(2) / 2] * 2


def test_family_orientations_are_singular_and_unit():
    for design in DESIGNS:
        surfaces = sg.singularity_surfaces(design)
        for surface, q in zip(surfaces, sg.singular_family_orientations(design)):
            assert sp.expand(sum(c**2 for c in q) - 1) == 0
            assert sp.expand(surface.subs(dict(zip(S.quaternion, q)))) == 0
            assert sg.smallest_singular_value(design, [float(c) for c in q]) < 1e-12


def test_inputs_are_validated():
    with pytest.raises(TypeError):
        sg.jacobians("paper")
    with pytest.raises(ValueError):
        sg.surface_mesh(S.q2**2 - 1, 3)
    with pytest.raises(ValueError):
        sg.classify_quadric(S.x - 1)
    with pytest.raises(ValueError):
        sg.jacobian_function(ppps.paper_design())([1.0, np.nan, 0, 0])
    with pytest.raises(ValueError):
        sg.eliminate_q1(S.x)
    with pytest.raises(ValueError):
        sg.finite_difference_jacobian(ppps.paper_design(), dict(x=0, y=0, z=0, q1=2, q2=0, q3=0, q4=0))
    assert unit_norm() != 0
