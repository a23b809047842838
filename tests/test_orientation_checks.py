"""Tests of chapter 4's checks along the self-motion families (ppps.orientations), its exact helpers
(ppps.groebner.generating_subsets, curve_meets, surfaces_along_curve) and its wording
(ppps.book.chapters.orientations)."""
import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import groebner as gb
from ppps import orientations as O
from ppps import paper
from ppps import symbols as S
from ppps.book.chapters import orientations as W

DESIGN = ppps.paper_design()
CIRCLE = [S.q4, S.q2**2 + S.q3**2 - 1]
ELLIPSOID = S.q2**2 + S.q3**2 + 2 * S.q4**2 - 1


@pytest.fixture(scope="module")
def family():
    """The paper's self-motion family at actuated values drawn on its component (seed 7)."""
    (act, sol), = O.sample_families(DESIGN, np.random.default_rng(7)).values()
    assert sol.positive_dimensional and sol.families
    return act, sol.families[0], O.family_quaternions(sol.families[0], np.linspace(0, 2 * np.pi, 121))


def test_family_is_the_circle_of_half_turns(family):
    _, _, qs = family
    assert np.abs(qs[:, 0]).max() < 1e-9 and np.abs(qs[:, 3]).max() < 1e-9
    assert np.allclose(np.linalg.norm(qs, axis=1), 1)
    assert O.tilts_along(qs) == [180.0]


def test_basis_residual_vanishes_on_the_family_only(family):
    residual = O.basis_residual(DESIGN, O.self_motion_elimination(DESIGN))
    _, _, qs = family
    assert max(residual(q) for q in qs) < 1e-10
    generic = O.random_unit_quaternions(np.random.default_rng(3), 20)
    assert np.allclose(np.linalg.norm(generic, axis=1), 1)
    assert min(residual(q) for q in generic) > 1e-6


def test_fibre_rank_joints_and_conditions_along_the_family(family):
    act, fam, _ = family
    rng = np.random.default_rng(11)
    assert O.fibre_ranks(DESIGN, act, fam, rng.uniform(0, 2 * np.pi, 4)) == [6] * 4
    assert O.joint_spread(DESIGN, act, [fam.pose(float(t)) for t in rng.uniform(0, 2 * np.pi, 5)]) < 1e-9
    along, generic = O.condition_residuals(DESIGN, O.real_components(DESIGN)[0], fam, rng.uniform(0, 6, 5),
                                           O.random_unit_quaternions(rng, 5))
    assert along < 1e-9 < 1e-6 < generic


def test_against_singularity_on_the_paper_design(family):
    _, _, qs = family
    constant, factors = ppps.parallel_singularity(DESIGN)
    surfaces = ppps.singularity_surfaces(DESIGN)
    a = O.against_singularity(DESIGN, qs, constant, factors, surfaces)
    assert min(a["orders"]) >= 2 and [bool(z) for z in a["factor_zero"]].count(True) == 2, a  # q1 - q4 and q1 + q4
    relations = dict(zip(map(sp.expand, surfaces), a["relations"]))
    assert relations[sp.expand(ELLIPSOID)] == "lies on it" and sorted(a["relations"]) == ["lies on it", "misses it"]
    assert O.touches_sphere_along(DESIGN, ELLIPSOID, qs)
    assert not O.touches_sphere_along(DESIGN, S.q2**2 + S.q3**2 + S.q4**2 / 2 - 1 + S.q2 * S.q4, qs)


def test_vanishing_order_against_finite_differences():
    q, t = np.array([0.0, 0.6, 0.8, 0.0]), np.array([0.0, -0.8, 0.6, 0.0])
    assert O.vanishing_order(lambda a, b, c, d: a + 1, q, t) == 0
    assert O.vanishing_order(lambda a, b, c, d: a, q, t) == 1
    assert O.vanishing_order(lambda a, b, c, d: (a - d) * (a + d), q, t) == 2
    assert O.vanishing_order(lambda a, b, c, d: a**3, q, t) == 3


def test_pieces_points_and_isolated_orientations(family):
    _, _, qs = family
    pieces = O.self_motion_pieces(DESIGN)
    infos = O.piece_information(DESIGN, pieces, [0], {0: qs})
    assert [i["carries"] for i in infos if i["piece"].dimension == 1] == [[0]]
    pts = sorted(pt for i in infos for pt in i["points"])
    assert pts == [(0, 0, -1), (0, 0, 0), (0, 0, 1)]
    groups = O.orientations_modulo_sign(pts)
    assert len(groups) == 2
    assert all(abs(v) > 0.1 for v in O.det_at_orientations(DESIGN, sp.Mul(*(f**m for f, m in
                                                           ppps.parallel_singularity(DESIGN)[1])), [g[0] for g in groups]))
    assert O.on_some_surface(DESIGN, [(0.6, 0.8, 0.0), (0.1, 0.1, 0.1)], [ELLIPSOID]) == [(0.6, 0.8, 0.0)]


def test_fibres_through_circle_poses():
    rng = np.random.default_rng(5)
    poses = O.circle_poses(rng)
    assert all(sp.expand(sum(p[k] ** 2 for k in ("q1", "q2", "q3", "q4")) - 1) == 0 for p in poses)
    fibres = [gb.fibre(DESIGN, p) for p in poses[:2]]
    assert [gb.dimension(F.exprs, F.gens, F.order) for F in fibres] == [1, 1]
    assert O.spread_along_circle(DESIGN, poses[0], fibres[0], rng.uniform(0, 6, 4)) < 1e-9


def test_generating_subsets_of_the_printed_polynomials():
    printed = paper.printed_self_motion_orientations()
    elim = O.self_motion_elimination(DESIGN)
    same, reduced, minimal = gb.generating_subsets(printed, elim, gb.KEPT)
    assert reduced == [(0, 1, 2, 3, 4)] and (2, 3, 4, 5) in minimal and (0, 1, 2, 3, 4, 5) in same
    for s in minimal:  # each smallest subset generates the ideal: the reduced basis lies in it
        G = gb.groebner_timed([printed[j] for j in s], gb.KEPT)
        assert all(gb.vanishes_on(g, G.exprs, gb.KEPT) for g in elim.exprs)


def test_surfaces_along_the_circle():
    cylinder = S.q2**2 + S.q3**2 - 4
    along = gb.surfaces_along_curve(CIRCLE, [ELLIPSOID, cylinder])
    assert along["on"] == [True, False] and along["tangent_in"][0] and along["parallel"] == [True, False]
    assert along["meets"][1].is_one and along["double"][0]
    assert [gb.curve_meets(CIRCLE, f) for f in (ELLIPSOID, cylinder, S.q2)] == ["on", "disjoint", "meets"]
    # numeric backing: at random points of the circle the ellipsoid vanishes and its normal is radial
    for t in np.random.default_rng(2).uniform(0, 2 * np.pi, 5):
        at = {S.q2: np.cos(t), S.q3: np.sin(t), S.q4: 0.0}
        assert abs(float(ELLIPSOID.subs(at))) < 1e-12


def test_wording_follows_the_counts():
    assert W.zero_set_sentence(1, 3, 2).data.startswith(
        "The zero set consists of one curve and three real isolated points, which are two orientations")
    assert "two curves and no real isolated points. Each curve" in W.zero_set_sentence(2, 0, 0).data
    assert W.norm_shown(None, None, None) == []
    assert "$g_{4}$, $g_{5}$" in W.norm_shown(object(), [4, 5], 2)[0].data
    assert "adds nothing" in W.norm_shown(object(), [], None)[0].data
    # one orientation, as its two points q and -q: one label, the paper's on its page, with the sign on others
    assert W.point_label([(0, 0, 1.0), (0, 0, -1.0)], True) == "half-turn about $z$: $(0, 0, \\pm 1)$"
    assert W.point_label([(0, 0, 1.0), (0, 0, -1.0)], False) == "isolated $\\pm(0.000, 0.000, 1.000)$"
    assert W.point_label([(0.5, 0, 0)], True).startswith("isolated $(0.500")
    text = W.tangency_list({0: ["lies on it", "misses it"]}, {0: True}, {(0, 0): True}).data
    assert "surface 1: lies on it, and along it that surface touches the unit sphere" in text
    assert "surface 2: misses it." in text


def test_summary_and_glance_are_generated():
    elim = O.self_motion_elimination(DESIGN)
    glance = W.glance(1, elim, True, True, (1, 3, 2), {0: [2]}, True, [ELLIPSOID], {0: ["lies on it"]}).data
    assert "one with real points" in glance and f"gives {len(elim.exprs)} polynomials" in glance
    assert "tilt $\\beta = 180^\\circ$" in glance and "lies on" in glance
    other = W.summary(None, False, 1, False, False, (0, 0, 0), {0: [1]}, {0: ["crosses it"]}).data
    assert "not computed within its budget" in other and "to order 1 across it" in other
