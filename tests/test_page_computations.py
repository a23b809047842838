"""The computations behind chapter 1, the atlas profiles and the atlas page, and their wording."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import atlas, geometry, kinematics
from ppps import symbols as S
from ppps.book.chapters import atlas_page, geometry as geometry_words, layout as layout_words
from ppps.selfmotion import self_motion_conditions
from ppps.singularity import random_unit_quaternions

DESIGNS = [ppps.paper_design(), ppps.Design(leg_angles_deg=(0, 100, -130), edge=sp.Rational(3, 2)),
           ppps.Design(leg_angles_deg=(0, 90, -90))]


@pytest.mark.parametrize("design", DESIGNS, ids=lambda d: str(d.leg_angles_deg))
def test_base_radius_enters_nothing(design):
    assert kinematics.base_radius_independent(design, design.base_radius * 3 / 2 + 1)
    # numerically: the inverse kinematics at random poses are the same for another base radius
    import dataclasses
    moved = dataclasses.replace(design, base_radius=7)
    for pose in ppps.random_poses(np.random.default_rng(3), 3):
        a, b = ppps.inverse_kinematics(design, pose), ppps.inverse_kinematics(moved, pose)
        assert max(abs(a[k] - b[k]) for k in a) < 1e-12, (a, b)


@pytest.mark.parametrize("design", DESIGNS, ids=lambda d: str(d.leg_angles_deg))
def test_home_joints_exact_and_numeric(design):
    joints = kinematics.home_joints(design)
    home = {k: geometry.numeric_value(design, v) for k, v in ppps.home_pose(design).items()}
    numeric = ppps.inverse_kinematics(design, home)
    assert set(joints) == {str(s) for s in S.joints}
    assert max(abs(numeric[k] - geometry.numeric_value(design, v)) for k, v in joints.items()) < 1e-12
    if design == ppps.paper_design():
        assert all(joints[str(s)] == 0 for s in S.actuated), joints
        assert all(sp.expand(joints[f"rho{i}x"] - 1 / sp.sqrt(3)) == 0 for i in (1, 2, 3)), joints


@pytest.mark.parametrize("design", DESIGNS, ids=lambda d: str(d.leg_angles_deg))
def test_placement_is_rigid_and_edges_are_the_edge(design):
    edges, round_trip = geometry.placement_defects(design)
    assert edges == [0, 0, 0] and all(all(v == 0 for v in m) for m in round_trip), (edges, round_trip)
    assert all(sp.simplify(e - design.edge) == 0 for e in geometry.platform_edge_lengths(design))
    residuals, placement = kinematics.inverse_kinematics_errors(design, ppps.random_poses(np.random.default_rng(0), 4))
    assert len(residuals) == 4 and len(placement) == 12 and max(residuals + placement) < 1e-12


def test_double_cover():
    assert geometry.double_cover() == (True, True)
    # a quaternion with q1 != 0 and its negative: still one rotation (R is even in q), so the check is not vacuous
    q = (0.6, 0.0, 0.8, 0.0)
    assert np.allclose(ppps.rotation_matrix(q), ppps.rotation_matrix(tuple(-v for v in q)))
    assert not np.allclose(ppps.rotation_matrix(q), ppps.rotation_matrix((0.6, 0.0, -0.8, 0.0)))


def test_general_determinant_difference_tells_right_from_wrong():
    design = ppps.paper_design()
    profile = atlas.layout_profile(design)
    qs = random_unit_quaternions(10, 1)
    assert atlas.general_determinant_difference(design, profile.det_constant, profile.factors, qs) < 1e-12
    wrong = atlas.general_determinant_difference(design, 2 * profile.det_constant, profile.factors, qs)
    assert wrong > 1e-3, wrong
    f = atlas.factored_determinant_function(design, profile.det_constant, profile.factors)
    assert abs(float(f(1.0, 0.0, 0.0, 0.0)) - 3 * np.sqrt(3) / 4) < 1e-12


def test_component_family_checks_u_shaped():
    design = DESIGNS[2]
    on, off = atlas.component_family_checks(design, self_motion_conditions(design), np.random.default_rng(0))
    assert len(on) == 2 and all(on) and all(off), (on, off)


def test_wording_follows_the_results():
    comps = self_motion_conditions(ppps.Design(leg_angles_deg=(0, 100, -130)))
    first = layout_words.constants_sentence(comps[0])
    assert r"\delta = " in first and r"\xi_{+} = " in first and "discriminant" in first, first
    assert layout_words.constants_sentence(comps[1], set(comps[0].constants)) == ""
    # a symbol defined before with another value is defined again
    changed = type(comps[0])(**{**comps[0].__dict__, "constants": tuple((k, v + 1) for k, v in comps[0].constants)})
    assert layout_words.constants_sentence(changed, set(comps[0].constants)).count("$ is ") == len(comps[0].constants)
    assert layout_words.constants_sentence(comps[0], set()) == first
    assert atlas_page.gaps_of((50, 100)) == "50°, 50°, 80°"
    assert "$q_1 = 0$" in geometry_words.double_cover_sentence(True, True, (0.0, 0.6, 0.8, 0.0))
    paper = kinematics.home_joints(ppps.paper_design())
    assert geometry_words.home_sentence(paper, S.actuated).startswith("All six actuated joints vanish")
    for design in DESIGNS[1:]:
        joints = kinematics.home_joints(design)
        nonzero = sum(joints[str(s)] != 0 for s in S.actuated)
        sentence = geometry_words.home_sentence(joints, S.actuated)
        assert sentence.startswith(f"At the home pose {nonzero} of the six" if nonzero else "All six"), sentence


def test_general_factorization_form_detects_another_form():
    import dataclasses

    from ppps.singularity import general_parallel_singularity
    G = general_parallel_singularity()
    assert atlas.general_factorization_form(G) == (True, True)
    q1, q2 = S.quaternion[:2]
    other = dataclasses.replace(G, layout_factor=G.layout_factor + q1 * q2)
    assert atlas.general_factorization_form(other) == (False, False)
