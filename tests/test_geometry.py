import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import symbols as S
from ppps.algebra import reduce_unit_norm, rotation_defect


def test_rotation_matrix_is_a_rotation_exactly_on_the_unit_sphere():
    R = ppps.rotation_matrix(S.quaternion)
    defect = rotation_defect(R)
    assert all(reduce_unit_norm(e) == 0 for e in defect)
    assert reduce_unit_norm(R.det() - 1) == 0
    # without the relation it is not orthogonal
    assert any(e != 0 for e in defect)


def test_rotation_matrix_numeric_matches_symbolic_and_is_orthogonal():
    rng = np.random.default_rng(3)
    R = ppps.rotation_matrix(S.quaternion)
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        Rn = ppps.rotation_matrix(tuple(q))
        Rs = np.array(R.subs(dict(zip(S.quaternion, q))).evalf(), dtype=float)
        assert np.allclose(Rn, Rs, atol=1e-14)
        assert np.allclose(Rn.T @ Rn, np.eye(3), atol=1e-12)
        assert np.isclose(np.linalg.det(Rn), 1.0)


def test_rotation_matrix_vectorizes():
    q = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]]).T
    out = ppps.rotation_matrix(tuple(q))
    assert out.shape == (2, 3, 3)
    assert np.allclose(out[1], np.diag([1.0, -1.0, -1.0]))


def test_quaternion_from_matrix_round_trip():
    rng = np.random.default_rng(4)
    for _ in range(50):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        q = q if q[0] >= 0 else -q
        assert np.allclose(ppps.quaternion_from_matrix(ppps.rotation_matrix(tuple(q))), q, atol=1e-12)


def test_leg_frames_rotate_about_z():
    d = ppps.paper_design()
    for i in (1, 2, 3):
        F = ppps.leg_frame(d, i)
        assert (F.T * F - sp.eye(3)).applyfunc(sp.simplify) == sp.zeros(3)
        assert F[2, 2] == 1 and F[0, 2] == 0 and F[1, 2] == 0


def test_bad_inputs():
    with pytest.raises(ValueError):
        ppps.rotation_matrix((1, 0, 0))
    with pytest.raises(ValueError):
        ppps.leg_frame(ppps.paper_design(), 4)
    with pytest.raises(ValueError):
        ppps.quaternion_from_matrix(np.eye(2))


def test_platform_is_equilateral_with_the_design_edge():
    d = ppps.Design(edge=sp.Rational(3, 2))
    V = ppps.platform_points(d)
    for i, j in ((0, 1), (0, 2), (1, 2)):
        assert sp.expand(((V[i] - V[j]).T * (V[i] - V[j]))[0] - d.edge**2) == 0
