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


# --- what the singularities mean: rotation entries, tilt-and-torsion angles, uncontrolled twists
MEANING_DESIGNS = [ppps.paper_design(), ppps.Design((0, 90, -90), 1, name="legs90"),
                   ppps.Design((15, 135, -105), 1, name="rotated-delta"),
                   ppps.Design((0, 90, 180), sp.Rational(3, 2), name="t-like")]


def test_common_factor_is_R33_and_upright_block_is_half_the_trace_of_the_plan_block():
    R = rotation_matrix(S.quaternion)
    q1, q2, q3, q4 = S.quaternion
    for f, g in [(q1**2 - q2**2 - q3**2 + q4**2, R[2, 2]), (q1**2 - q4**2, (R[0, 0] + R[1, 1]) / 2)]:
        holds, err = sg.unit_quaternion_identity(f, g, n=300, seed=5)
        assert holds and err < 1e-13, (f, g, holds, err)
        assert reduce_unit_norm(sp.expand(f - g)) == 0
        # and not without the unit norm: the identity needs |q| = 1
        assert sp.expand(f - g) != 0


def test_quadratic_forms_are_combinations_of_rotation_entries():
    rng = np.random.default_rng(3)
    R = rotation_matrix(S.quaternion)
    monos = [a * b for i, a in enumerate(S.quaternion) for b in S.quaternion[i:]]
    for _ in range(5):
        f = sum(int(c) * m for c, m in zip(rng.integers(-4, 5, len(monos)), monos))
        C, c = sg.quadratic_form_in_rotation(f)
        g = sum((C[i, j] * R[i, j] for i in range(3) for j in range(3)), c * (unit_norm() + 1))
        # exact: with R's constants read as -|q|^2 the combination is f itself
        assert reduce_unit_norm(sp.expand(f - g)) == 0, f


def test_tilt_torsion_quaternion_gives_bonev_rotation():
    Rq = rotation_matrix(sg.tilt_torsion_quaternion())
    Ra = sg.tilt_torsion_rotation()
    f = sp.lambdify((sg.AZIMUTH, sg.TILT, sg.TORSION), Rq - Ra, "numpy")
    for ang in np.random.default_rng(1).uniform(-np.pi, np.pi, (20, 3)):
        assert np.abs(np.array(f(*ang), dtype=float)).max() < 1e-13


def test_paper_det_A_in_tilt_torsion_angles():
    e = sg.det_A_tilt_torsion(ppps.paper_design())
    b, t = sg.TILT, sg.TORSION
    assert sp.simplify(e - 3 * sp.sqrt(3) / 8 * sp.cos(b) * (1 + sp.cos(b)) * sp.cos(t)) == 0
    # the double zero at the half-turns: d/dbeta vanishes at beta = pi, the second derivative does not
    assert sp.diff(e, b).subs(b, sp.pi) == 0 and sp.diff(e, b, 2).subs({b: sp.pi, t: 0}) != 0


@pytest.mark.parametrize("design", MEANING_DESIGNS, ids=[d.name for d in MEANING_DESIGNS])
def test_tilt_torsion_det_A_matches_numeric_det_A(design):
    assert sg.layout_factor_tilt_torsion()["holds"]
    K = design.field
    f = sp.lambdify((sg.AZIMUTH, sg.TILT, sg.TORSION), K.numeric(sg.det_A_tilt_torsion(design)), "numpy")
    A_of = sg.jacobian_function(design)
    for ang in np.random.default_rng(2).uniform(-np.pi, np.pi, (20, 3)):
        q = np.array([float(c) for c in sp.Matrix(sg.tilt_torsion_quaternion(*ang)).evalf()])
        assert abs(float(f(*ang)) - np.linalg.det(A_of(q))) < 1e-9


@pytest.mark.parametrize("design", MEANING_DESIGNS, ids=[d.name for d in MEANING_DESIGNS])
def test_uncontrolled_twists_span_the_kernel_on_every_surface(design):
    for q in sg.singular_family_orientations(design):
        qf = [float(sp.N(c)) for c in q]
        tws = sg.uncontrolled_twists(design, qf)
        assert tws, f"no kernel at {qf}"
        A = sg.jacobian_function(design)(qf)
        for t in tws:
            assert np.abs(A @ np.r_[t.v, t.omega]).max() < 1e-9
    # a regular orientation has none
    assert sg.uncontrolled_twists(design, [1.0, 0.0, 0.0, 0.0]) == [] or abs(
        np.linalg.det(sg.jacobian_function(design)([1.0, 0, 0, 0]))) < 1e-12


def test_paper_uncontrolled_motions():
    d = ppps.paper_design()
    pose = dict(x=0.0, y=0.0, z=0.0, q1=2**-0.5, q2=0.0, q3=0.0, q4=2**-0.5)     # torsion 90 degrees
    g = sg.twist_geometry(sg.uncontrolled_twists(d, [pose[k] for k in ("q1", "q2", "q3", "q4")])[0], d, pose)
    assert g["kind"] == "rotation" and g["vertical"] and g["through_centroid"], g
    pose = dict(x=0.0, y=0.0, z=0.0, q1=2**-0.5, q2=2**-0.5, q3=0.0, q4=0.0)     # platform vertical
    g = sg.twist_geometry(sg.uncontrolled_twists(d, [pose[k] for k in ("q1", "q2", "q3", "q4")])[0], d, pose)
    assert g["kind"] == "screw" and g["horizontal"] and g["in_platform_plane"], g
    assert abs(g["pitch"] - 1 / (2 * np.sqrt(3))) < 1e-12, g["pitch"]


@pytest.mark.parametrize("angles", [(0, 120, -120), (0, 75, 150)])
def test_the_guard_of_the_factorization_tells_det_A_from_another_sextic(angles):
    """The exact comparison accepts det A itself (in either form) and rejects a changed sextic."""
    design = ppps.Design(angles)
    K = design.field
    det = K.to_generator(sg._det_A(design))
    q1 = S.quaternion[0]
    assert sg._is_det_A(design, det)
    assert not sg._is_det_A(design, 2 * det)
    assert not sg._is_det_A(design, det + q1**4 * (q1**2 + S.quaternion[1]**2))


@pytest.mark.parametrize("angles", [(0, 120, -120), (0, 100, -130), (0, 90, 180)])
def test_det_A_over_the_polynomial_ring_is_berkowitz_expansion(angles):
    """det A from the polynomial ring is the expression matrix's Berkowitz determinant, reduced in the
    field, and agrees with it numerically at a random orientation."""
    design = ppps.Design(angles)
    K = design.field
    A = sg.jacobians(design)[0].applyfunc(K.to_generator)
    berkowitz = K.reduce(A.det(method="berkowitz"))
    assert K.reduce(sg._det_A_in_generator(design) - berkowitz) == 0
    rng = np.random.default_rng(7)
    q = dict(zip(S.quaternion, rng.normal(size=4)))
    numeric = float(K.numeric(sg._det_A(design).xreplace(q)))
    direct = float(np.linalg.det(np.array(K.numeric(sg.jacobians(design)[0].xreplace(q)).evalf(), dtype=float)))
    assert abs(numeric - direct) < 1e-9 * max(1, abs(direct)), (numeric, direct)
