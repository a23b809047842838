"""Tests of ppps.groebner: the elimination of Eq. (23), its engines, certificates and components."""
import inspect
import shutil

import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import groebner as gb
from ppps import orientations as so
from ppps import paper
from ppps import symbols as S
from ppps.algebra import unit_norm

DESIGN = ppps.paper_design()
R = sp.Rational


@pytest.fixture(scope="module")
def orientations():
    return so.self_motion_orientations(DESIGN)


@pytest.fixture(scope="module")
def elimination():
    return so.self_motion_elimination(DESIGN)


def _random_pose_on_circle(rng):
    phi = rng.uniform(0, 2 * np.pi)
    x, y, z = rng.normal(size=3)
    return dict(x=x, y=y, z=z, q1=0.0, q2=np.cos(phi), q3=np.sin(phi), q4=0.0)


# --- the elimination itself ------------------------------------------------------------
def test_basis_is_in_q2_q3_q4_lex(orientations):
    assert orientations.gens == (S.q2, S.q3, S.q4)
    assert str(orientations.order) == "lex"
    assert all(e.free_symbols <= {S.q2, S.q3, S.q4} for e in orientations.exprs)
    assert gb.basis_properties(orientations.exprs, gb.KEPT)["is_reduced"]


def test_basis_elements_lie_in_the_full_ideal(orientations):
    """Each element is a combination of the system's polynomials (division by the full lex basis)."""
    full = gb.groebner_timed(so.self_motion_system(DESIGN), gb.ELIMINATION_ORDER)
    for e in orientations.exprs:
        assert gb.vanishes_on(e, full.exprs, gb.ELIMINATION_ORDER)


def test_basis_vanishes_at_poses_satisfying_the_conditions(orientations):
    """Numerically: at random poses with q on the circle, the joints meet the conditions and the basis vanishes."""
    rng = np.random.default_rng(5)
    conditions = ppps.self_motion_conditions(DESIGN)[0].generators
    for _ in range(20):
        pose = _random_pose_on_circle(rng)
        joints = ppps.inverse_kinematics(DESIGN, pose)
        subs = {S.by_name(k): v for k, v in joints.items()}
        assert all(abs(float(c.subs(subs))) < 1e-12 for c in conditions)
        q = {S.q2: pose["q2"], S.q3: pose["q3"], S.q4: pose["q4"]}
        assert all(abs(float(e.subs(q))) < 1e-12 for e in orientations.exprs)


def test_generic_orientation_violates_the_conditions():
    rng = np.random.default_rng(7)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    pose = dict(x=0.1, y=0.2, z=0.3, q1=abs(q[0]), q2=q[1], q3=q[2], q4=q[3])
    joints = ppps.inverse_kinematics(DESIGN, pose)
    subs = {S.by_name(k): v for k, v in joints.items()}
    assert max(abs(float(c.subs(subs))) for c in ppps.self_motion_conditions(DESIGN)[0].generators) > 1e-3


def test_conditions_on_pose_are_position_free():
    conds = so.self_motion_conditions_on_pose(DESIGN)
    assert all(not (c.free_symbols & {S.x, S.y, S.z}) for c in conds)
    expected = [S.q1 * S.q4, S.q1 * S.q3 - S.q2 * S.q4, S.q1 * S.q2 + S.q3 * S.q4]
    cmp = gb.compare_ideals(conds, expected, S.quaternion)
    assert cmp.same_ideal and cmp.same_reduced_basis


# --- comparison with the paper ------------------------------------------------------------
def test_same_ideal_as_printed(orientations):
    printed = paper.printed_self_motion_orientations()
    cmp = gb.compare_ideals(printed, orientations.exprs, gb.KEPT)
    assert cmp.same_reduced_basis
    assert cmp.same_ideal
    assert all(c.holds for c in cmp.first_in_second + cmp.second_in_first)


def test_printed_set_is_groebner_but_not_reduced():
    props = gb.basis_properties(paper.printed_self_motion_orientations(), gb.KEPT)
    assert props["is_groebner"] and not props["is_minimal"] and not props["is_reduced"]
    assert 5 in props["redundant"]
    cert = props["redundant"][5]
    assert cert.holds and cert.remainder == 0
    # every certificate is an identity, checked independently of the class
    for i, c in props["redundant"].items():
        assert sp.expand(c.f - sum(a * g for a, g in zip(c.cofactors, c.generators))) == 0


def test_lift_certificate_finds_what_division_misses():
    a, b = sp.symbols("a b")
    assert not gb.membership_certificate(b, [a * b - b, a], [a, b]).holds
    c = gb.lift_certificate(b, [a * b - b, a], [a, b])
    assert c is not None and c.holds
    assert gb.lift_certificate(a + 1, [a * b, b], [a, b], max_degree=2) is None


# --- the unit norm --------------------------------------------------------------------
def test_without_unit_norm_the_locus_is_a_plane_and_a_line():
    no_norm = so.self_motion_elimination(DESIGN, with_unit_norm=False)
    pieces = gb.components(no_norm.exprs, gb.KEPT)
    assert sorted(p.dimension for p in pieces) == [1, 2]
    # the circle's polynomial is not in the ideal without the unit norm
    assert not gb.vanishes_on(S.q2**3 + S.q2 * S.q3**2 - S.q2, no_norm.exprs, gb.KEPT)


# --- components and singularity -----------------------------------------------------------
def test_components(orientations):
    pieces = gb.components(orientations.exprs, gb.KEPT)
    curves = [p for p in pieces if p.dimension == 1]
    points = sorted(pt for p in pieces if p.dimension == 0 for pt in p.points)
    assert len(curves) == 1
    circle = curves[0]
    assert gb.vanishes_on(S.q4, circle.exprs, gb.KEPT)
    assert gb.vanishes_on(S.q2**2 + S.q3**2 - 1, circle.exprs, gb.KEPT)
    assert points == [(0, 0, -1), (0, 0, 0), (0, 0, 1)]
    for p in points:
        assert all(e.subs(dict(zip(gb.KEPT, p))) == 0 for e in orientations.exprs)


def test_circle_lies_on_ellipsoid_touching_the_sphere():
    ellipsoid, cylinder = ppps.singularity_surfaces(DESIGN)
    assert ppps.singularity.classify_quadric(cylinder)["type"] == "circular cylinder"
    circle = [S.q4, S.q2**2 + S.q3**2 - 1]
    assert gb.vanishes_on(ellipsoid, circle, gb.KEPT)
    assert gb.curve_tangent_in_surface(circle, ellipsoid)
    assert gb.gradients_parallel(ellipsoid, gb.sphere(), circle)
    assert not gb.gradients_parallel(ellipsoid, S.q2 + S.q3 + S.q4 - 1, circle)
    assert gb.groebner_timed(circle + [cylinder], gb.KEPT).is_one
    contact = gb.groebner_timed([ellipsoid, gb.sphere()], gb.KEPT)
    assert gb.vanishes_on(S.q4**2, contact.exprs, gb.KEPT)
    assert not gb.vanishes_on(S.q4, contact.exprs, gb.KEPT)


def test_det_a_vanishes_doubly_on_the_circle_and_not_at_the_points(orientations):
    constant, factors = ppps.parallel_singularity(DESIGN)
    det_a = constant * sp.Mul(*(f**m for f, m in factors))
    circle = [S.q1, S.q4, S.q2**2 + S.q3**2 - 1]
    square = gb.groebner_timed([a * b for a in circle for b in circle], S.quaternion)
    assert gb.vanishes_on(det_a, square.exprs, S.quaternion)
    for q in [(1, 0, 0, 0), (0, 0, 0, 1), (0, 0, 0, -1)]:
        assert det_a.subs(dict(zip(S.quaternion, q))) != 0
    # numerically, with the Jacobian itself at a random point of the circle
    A, _ = ppps.jacobians(DESIGN)
    phi = 0.7
    Anum = np.array(A.subs({S.q1: 0, S.q2: np.cos(phi), S.q3: np.sin(phi), S.q4: 0}).evalf(), dtype=float)
    assert np.linalg.svd(Anum, compute_uv=False)[-1] < 1e-12


def test_fibre_dimension():
    on_circle = dict(x=R(1, 3), y=R(-2, 7), z=R(5, 4), q1=0, q2=R(3, 5), q3=R(4, 5), q4=0)
    generic = dict(x=R(1, 3), y=R(-2, 7), z=R(5, 4), q1=R(1, 2), q2=R(1, 2), q3=R(1, 2), q4=R(1, 2))
    F1, F0 = gb.fibre(DESIGN, on_circle), gb.fibre(DESIGN, generic)
    assert gb.dimension(F1.exprs, F1.gens) == 1
    assert gb.dimension(F0.exprs, F0.gens) == 0


def test_rotation_of_lifted_components(orientations):
    pieces = gb.components(orientations.exprs, gb.KEPT)
    circle = [p for p in pieces if p.dimension == 1][0]
    (lifted,) = gb.lift_to_quaternion(circle)
    assert gb.rotation_of(lifted)["angle"] == sp.pi
    origin = [p for p in pieces if p.points == ((0, 0, 0),)][0]
    assert {gb.rotation_of(c)["angle"] for c in gb.lift_to_quaternion(origin)} == {0}


# --- independent engines ----------------------------------------------------------------
def _in_s(basis):
    """A basis over Q(sqrt 3) re-expressed over Q[..., s] with s**2 = 3, reduced, the relation s**2 - 3 left out."""
    polys = gb.lift_sqrt3(basis.exprs)
    gens = tuple(basis.gens) + (() if gb.SQRT3 in basis.gens else (gb.SQRT3,))
    key = gb.groebner_timed(polys + [gb.SQRT3**2 - 3], gens).key()
    return key - {gb.SQRT3**2 - 3}


@pytest.mark.parametrize("with_norm", [True, False])
def test_flint_agrees_with_sympy_on_the_elimination(with_norm):
    sym = so.self_motion_elimination(DESIGN, with_unit_norm=with_norm, engine="sympy")
    fl = so.self_motion_elimination(DESIGN, with_unit_norm=with_norm, engine="flint")
    assert fl.engine == "flint"
    assert _in_s(fl) == _in_s(sym)


def test_flint_agrees_with_sympy_on_the_full_basis():
    polys = so.self_motion_system(DESIGN)
    sym = gb.groebner_timed(polys, gb.ELIMINATION_ORDER, engine="sympy")
    fl = gb.groebner_timed(polys, gb.ELIMINATION_ORDER, engine="flint")
    assert _in_s(fl) == _in_s(sym)


def test_flint_agrees_on_a_fibre():
    pose = dict(x=R(1, 3), y=R(-2, 7), z=R(5, 4), q1=R(2, 3), q2=R(1, 3), q3=R(2, 3), q4=0)
    sym, fl = gb.fibre(DESIGN, pose), gb.fibre(DESIGN, pose, engine="flint")
    assert _in_s(fl) == _in_s(sym)


@pytest.mark.skipif(shutil.which("Singular") is None, reason="Singular is not installed")
@pytest.mark.parametrize("with_norm", [True, False])
def test_singular_agrees_with_sympy(with_norm):
    sym = so.self_motion_elimination(DESIGN, with_unit_norm=with_norm, engine="sympy")
    sing = so.self_motion_elimination(DESIGN, with_unit_norm=with_norm, engine="singular")
    assert _in_s(sing) == _in_s(sym)


@pytest.mark.skipif(shutil.which("Singular") is None, reason="Singular is not installed")
@pytest.mark.parametrize("angles", [(0, 75, 150)])
def test_singular_over_the_number_field_gives_the_basis_with_the_generator_a_variable(angles, monkeypatch):
    """Singular's elimination over Q(gamma_N) (``minpoly``) and over Q with gamma_N the smallest variable:
    the same reduced lex basis, for layouts whose field needs a generator of degree above two."""
    calls, singular = [], gb._singular_eliminate
    monkeypatch.setattr(gb, "_singular_eliminate", lambda *a, **k: calls.append(a) or singular(*a, **k))
    inspect.unwrap(so._elimination)(ppps.Design(angles), 0, True, "singular")  # uncached: the chapter's call
    (system, eliminated, kept, label), = calls
    assert any(str(v).startswith("gamma") for p in system for v in p.free_symbols), system
    over_field = singular(system, eliminated, kept, label)
    as_variable = singular(system, eliminated, kept, label, over_field=False)
    assert over_field.exprs and over_field.exprs == as_variable.exprs, (over_field.exprs, as_variable.exprs)
    assert over_field.gens == as_variable.gens


# --- input validation ----------------------------------------------------------------
def test_validation():
    a, b = sp.symbols("a b")
    with pytest.raises(TypeError):
        gb.groebner_timed("a - b", [a, b])
    with pytest.raises(ValueError):
        gb.groebner_timed([], [a, b])
    with pytest.raises(ValueError):
        gb.groebner_timed([a - S.x], [a, b])
    with pytest.raises(ValueError):
        gb.groebner_timed([a - b], [a, b], order="plex")
    with pytest.raises(ValueError):
        gb.groebner_timed([a - b], [a, b], engine="maple")
    with pytest.raises(ValueError):
        gb.groebner_timed([sp.pi * a - b], [a, b], engine="flint")
    with pytest.raises(ValueError):
        gb.groebner_timed([sp.sin(a)], [a, b])
    with pytest.raises(TypeError):
        so.self_motion_orientations("paper")
    with pytest.raises(ValueError):
        gb.fibre(DESIGN, dict(x=0, y=0, z=0, q1=1, q2=1, q3=0, q4=0))
    with pytest.raises(ValueError):
        gb.eliminate([a - b], [a], [a, b])


def test_last_four_printed_polynomials_generate_the_ideal(orientations):
    printed = paper.printed_self_motion_orientations()
    last_four = printed[2:]
    assert gb.groebner_timed(last_four, gb.KEPT).key() == frozenset(sp.expand(e) for e in orientations.exprs)
    for p in printed[:2]:
        cert = gb.lift_certificate(p, last_four, gb.KEPT)
        assert cert is not None and cert.holds
