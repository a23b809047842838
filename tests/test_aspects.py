"""Aspects (ppps.aspects): the count and its proof's certificate, labels of assembly modes, paths, findings."""
import json
import math
import re
import time

import numpy as np
import pytest
import sympy as sp

import ppps
from ppps import Design, paper_design
from ppps import symbols as S
from ppps.aspects import (aspect_findings, aspect_path, aspect_pieces, aspects, figure_1_layout_factor,
                          figure_1_reach_law, general_uniqueness_identity, grid_components, home_reaches_self_motion,
                          hopf_grid, path_stays, reach_finding, vertical_transversality)
from ppps.singularity import jacobians
from ppps.dkm import ACTUATED_NAMES

DELTA = paper_design()
U_SHAPED = Design(leg_angles_deg=(0, 90, -90))
SKEW = Design(leg_angles_deg=(0, 100, -130))          # self-motions tilted downwards (R33 < 0)
UPWARD = Design(leg_angles_deg=(0, 60, -90))          # self-motions tilted upwards (R33 > 0)
DESIGNS = (DELTA, U_SHAPED, SKEW, UPWARD)


def unit(rng, n):
    q = rng.normal(size=(n, 4))
    return q / np.linalg.norm(q, axis=1, keepdims=True)


@pytest.mark.parametrize("design", DESIGNS, ids=lambda d: d.name)
def test_count_standing_and_certificate(design):
    a = aspects(design)
    assert a.count == 4 and a.standing == "proved"
    failed = [k for k, v in a.certificate.items() if v is False or v == 0]
    assert not failed, f"{design.name}: certificate entries fail: {failed}"
    assert [x.index for x in a.aspects] == [1, 2, 3, 4]
    assert [(x.signs[0], x.det_sign) for x in a.aspects] == [(1, 1), (1, -1), (-1, 1), (-1, -1)]
    # the union-find finds exactly four components once the exhibited paths have joined the wedge points
    assert a.grid["components"] == 4 and a.grid["per_pattern"] == [1, 1, 1, 1]
    assert a.grid["largest_share"] > 0.99


def test_general_lemmas_exact():
    r = general_uniqueness_identity()
    assert r["upright"] is True and r["flipped"] is True
    v = vertical_transversality()
    assert v["holds"] is True and v["values_vanish"] is True


@pytest.mark.parametrize("design", [SKEW, Design(leg_angles_deg=(0, 100, -130), edge=sp.Rational(3, 2))],
                         ids=["edge 1", "edge 3/2"])
def test_det_A_is_R33_times_D_numerically(design):
    """Back-up of the identities at random unit quaternions: det A = c R33 P and P = r D, D from K_1, K_2."""
    from ppps.selfmotion import planar_invariants
    from ppps.singularity import jacobian_function
    K = design.field
    inv = planar_invariants(design)
    K1 = complex(*(float(sp.N(K.numeric(c))) for c in inv.K_upright))
    K2 = complex(*(float(sp.N(K.numeric(c))) for c in inv.K_flipped))
    qs = unit(np.random.default_rng(3), 20)
    z1, z2 = qs[:, 0] + 1j * qs[:, 3], qs[:, 1] + 1j * qs[:, 2]
    D = np.imag(K1 * np.conj(z1**2) + K2 * np.conj(z2**2))
    R33 = np.abs(z1)**2 - np.abs(z2)**2
    det = np.array([np.linalg.det(jacobian_function(design)(q)) for q in qs])
    ratio = det / (R33 * D)
    e = float(design.edge)
    # det A = (e^3 / 4) R33 L and L = (2 sqrt(3) / e) D
    assert np.allclose(ratio, e**2 * np.sqrt(3) / 2, rtol=1e-9), ratio[:3]


@pytest.mark.parametrize("design", DESIGNS, ids=lambda d: d.name)
def test_random_actuations_modes_fill_distinct_aspects(design):
    """Every assembly mode of a random actuation in its own aspect; four modes fill the four aspects."""
    a = aspects(design)
    rng = np.random.default_rng(11)
    four = 0
    for pose in ppps.random_poses(rng, 40):
        ik = ppps.inverse_kinematics(design, pose)
        sol = ppps.direct_kinematics(design, {k: ik[k] for k in ACTUATED_NAMES})
        qs = np.array([[p[k] for k in ("q1", "q2", "q3", "q4")] for p in sol.poses])
        labels = a.aspect_of(qs)
        assert labels.min() > 0, f"{design.name}: a random actuation's mode is singular"
        assert len(set(labels.tolist())) == len(labels), f"{design.name}: two modes share an aspect: {labels}"
        # the mode reached from the drawn pose carries the pose's aspect
        assert a.aspect_of(pose) in labels.tolist()
        # modes with one sign of R33 (one tilt branch) have opposite signs of det A
        r33 = qs[:, 0]**2 - qs[:, 1]**2 - qs[:, 2]**2 + qs[:, 3]**2
        for side in (1, -1):
            same = labels[np.sign(r33) == side]
            if len(same) == 2:
                assert sorted(same.tolist()) == ([1, 2] if side > 0 else [3, 4])
        if len(qs) == 4:
            four += 1
            assert sorted(labels.tolist()) == [1, 2, 3, 4]
    assert four > 0
    assert a.shared_aspect is False and a.sharing["shared"] == 0 and a.sharing["singular_modes"] == 0
    assert a.sharing["all_four"] == a.sharing["modes"]["4"] > 0


def test_paper_design():
    a = aspects(DELTA)
    assert aspect_pieces(DELTA) == (S.q1**2 - S.q2**2 - S.q3**2 + S.q4**2, S.q1**2 - S.q4**2)
    assert a.home == 1 and a.aspect_of(ppps.home_pose(DELTA)) == 1
    isolated = [m for m in a.home_modes if m["kind"] == "isolated"]
    families = [m for m in a.home_modes if m["kind"] == "self-motion"]
    assert sorted(m["aspect"] for m in isolated) == [1, 2]
    assert [m["figure_1"] for m in isolated if m["aspect"] == 1] == [True]
    assert len(families) == 1 and families[0]["borders"] == [3, 4] and families[0]["reachable"] is False
    (s,) = a.self_motions
    assert s.branch == "flipped" and s.side == -1 and s.borders == (3, 4) and s.reachable is False
    assert s.sampled["observed"] == [3, 4] and s.sampled["posture_value"] < 1e-12
    assert a.reachable is False
    assert a.self_motion_holes == {"up": 0, "down": 1}
    # the aspects' sign patterns at chosen orientations (q and -q alike)
    assert a.aspect_of([0, 0, 0, 1]) == 2 and a.aspect_of([0, 0, 0, -1]) == 2
    assert a.aspect_of([0.0, 0.6, 0.0, 0.8]) == 2 and a.aspect_of([0.0, 0.8, 0.0, 0.6]) == 3
    assert a.aspect_of([0.6, 0.8, 0.0, 0.0]) == 4 and a.aspect_of([0, 1, 0, 0]) == 0


def test_other_layouts():
    u = aspects(U_SHAPED)
    assert [s.branch for s in u.self_motions] == ["vertical", "vertical"]
    assert all(s.borders == (1, 2, 3, 4) and s.reachable for s in u.self_motions) and u.reachable is True
    assert sorted(m["aspect"] for m in u.home_modes) == [1, 2, 3, 4]
    for s in u.self_motions:
        path = s.sampled["path_from_figure_1"]
        assert path["stays"] and path["arrives_singular"] and path["closest_distance"] < 1e-6
    k = aspects(SKEW)
    assert k.home == 1 and k.reachable is False and all(s.borders == (3, 4) for s in k.self_motions)
    assert k.self_motion_holes == {"up": 0, "down": 2}
    w = aspects(UPWARD)
    assert w.reachable is True and all(s.borders == (1, 2) and s.side == 1 for s in w.self_motions)
    assert all(s.sampled["agrees"] and s.sampled["path_from_figure_1"]["stays"] for s in w.self_motions)
    assert w.self_motion_holes == {"up": 2, "down": 0}


def test_map_reachability_matches_profiles():
    angles = [d.leg_angles_deg for d in DESIGNS] + [(0, 30, -120)]
    r = home_reaches_self_motion(np.array([[float(x) for x in a] for a in angles]))
    assert r["reachable"].tolist() == [aspects(d).reachable for d in DESIGNS] + [False]
    assert r["home_singular"].tolist() == [False] * len(DESIGNS) + [True]
    grid = np.stack(np.meshgrid(np.arange(-180, 180, 5.0), np.arange(-180, 180, 5.0)), -1).reshape(-1, 2)
    theta = np.column_stack([np.zeros(len(grid)), grid])
    m = home_reaches_self_motion(theta)
    assert m["reachable"].shape == (len(grid),) and 0 < m["reachable"].mean() < 1


def test_paths_and_grid():
    rng = np.random.default_rng(5)
    for design in (U_SHAPED, UPWARD):
        a = aspects(design)
        qs = unit(rng, 30)
        lab = a.aspect_of(qs)
        for i in range(0, 30, 2):
            j = next(j for j in range(30) if j != i and lab[j] == lab[i])
            path = aspect_path(design, qs[i], qs[j], 120)
            assert path_stays(design, path, int(lab[i]))
            assert min(np.linalg.norm(path[-1] - qs[j]), np.linalg.norm(path[-1] + qs[j])) < 1e-9
            assert np.allclose(path[0], qs[i]) and np.max(np.linalg.norm(np.diff(path, axis=0), axis=1)) < 0.2
        other = next(j for j in range(30) if lab[j] != lab[0])
        with pytest.raises(ValueError, match="no path joins them"):
            aspect_path(design, qs[0], qs[other])
    g = hopf_grid((4, 8, 8), seed=2)
    assert np.allclose(g["points"][g["antipode"]], -g["points"])
    assert np.allclose(np.linalg.norm(g["points"], axis=1), 1)
    coarse = grid_components(DELTA, (12, 24, 24), seed=1)
    assert coarse["grid_components"] == coarse["components"] == 4 and coarse["paths"] == 0


def test_records_and_findings():
    r = aspects(DELTA).record()
    text = json.dumps(r)
    assert r["count"] == 4 and r["home"] == 1 and r["reachable"] is False
    assert r["shared_aspect"] == {"value": False, "standing": "proved", "sampling": r["shared_aspect"]["sampling"]}
    assert r["aspects"][0]["latex"] == "R_{33} > 0,\\ \\det\\mathbf{A} > 0"
    assert "q1**2 - q4**2" in text
    fs = aspect_findings([DELTA, U_SHAPED, SKEW])
    assert [f.id for f in fs] == ["aspects-count", "aspects-uniqueness", "aspects-home-paper",
                                  "aspects-home-legs-0-90-m90-deg-edge-1", "aspects-home-legs-0-100-m130-deg-edge-1"]
    assert all(f.standing == "proved" for f in fs)
    for f in fs:
        json.dumps(f.record())
        for bad in ("**", "sqrt(", "True", "False"):
            assert bad not in f.statement, (f.id, bad)
        assert not re.search(r"\de-?\d", f.statement), f.id
    assert "exactly four aspects" in fs[0].statement
    assert "cannot reach a self-motion" in fs[2].statement and "aspect 2" in fs[2].statement
    assert "can reach every self-motion" in fs[3].statement
    assert "cannot reach" in fs[4].statement and "$R_{33} = -0.6881$" in fs[4].statement


def test_inputs():
    a = aspects(DELTA)
    with pytest.raises(ValueError, match="four components"):
        a.aspect_of([1, 0, 0])
    with pytest.raises(ValueError, match="q1, q2, q3, q4"):
        a.aspect_of({"q1": 1})
    with pytest.raises(ValueError, match="three integers"):
        aspects(DELTA, resolution=(8, 8))
    with pytest.raises(ValueError, match="seed"):
        aspects(DELTA, seed=-1)
    with pytest.raises(TypeError, match="ppps.Design"):
        aspects((0, 120, -120))
    with pytest.raises(ValueError, match="resolution"):
        hopf_grid((4, 7, 8))


def test_cpu_per_layout():
    """A new layout's aspects (its det A factors and self-motions computed before) within 10 s of CPU."""
    design = Design(leg_angles_deg=(0, 75, -150))
    ppps.parallel_singularity(design)
    ppps.self_motion_conditions(design)
    start = time.process_time()
    a = aspects(design, seed=1)
    spent = time.process_time() - start
    assert a.count == 4 and spent < 10, spent


def test_reach_law_is_proved_and_agrees_on_random_layouts():
    """The law (lambda_1 lambda_2 lambda_3 <= 0 and X_1 != 0) against the tilt and Im K_1 computed from K_1, K_2."""
    law = figure_1_reach_law()
    assert law.holds and len(law.steps) == 3, [(s.title, s.holds) for s in law.steps]
    rng = np.random.default_rng(29)
    angles = rng.uniform(-180, 180, size=(500, 3))
    t = np.radians(angles)
    lam = np.sin(t[:, 2] - t[:, 1]) * np.sin(t[:, 0] - t[:, 2]) * np.sin(t[:, 1] - t[:, 0])
    x1 = figure_1_layout_factor(angles)
    direct = home_reaches_self_motion(angles)
    assert np.array_equal((lam <= 0) & (np.abs(x1) > 1e-9), direct["reachable"])
    assert 0.2 < direct["reachable"].mean() < 0.8, direct["reachable"].mean()


@pytest.mark.parametrize("angles", [(0, 120, -120), (0, 100, -130), (10, 75, 200), (0, 30, -120), (-40, 95, 170)])
def test_figure_1_factor_is_det_A_at_the_flat_platform(angles):
    """det A at q = (1, 0, 0, 0), from the design's own Jacobian, is (sqrt 3 / 4) e^3 X_1, for a non-unit edge too."""
    d = Design(leg_angles_deg=angles, edge=sp.Rational(3, 2))
    A, _ = jacobians(d)
    at = dict(zip(S.quaternion, (1, 0, 0, 0)))
    det = float(sp.N(d.field.numeric(sp.expand(A.subs(at).det()))))
    expected = math.sqrt(3) / 4 * 1.5**3 * float(figure_1_layout_factor([angles])[0])
    assert abs(det - expected) < 1e-9, (angles, det, expected)


def test_reach_finding_counts_the_grid():
    f = reach_finding(5.0)
    assert f.standing == "proved" and f.function == "ppps.aspects.figure_1_reach_law"
    n, yes, singular = (int(x) for x in re.findall(r"(\d+) layouts: yes at (\d+), Figure 1's pose singular at (\d+)",
                                                   f.checks[0])[0])
    axis = np.arange(-180.0, 180.0, 5.0)
    T2, T3 = np.meshgrid(axis, axis)
    theta = np.stack([np.zeros_like(T2), T2, T3], axis=-1).reshape(-1, 3)
    ok = (theta[:, 1] % 360 != 0) & (theta[:, 2] % 360 != 0) & ((theta[:, 2] - theta[:, 1]) % 360 != 0)
    r = home_reaches_self_motion(theta[ok])
    assert (n, yes, singular) == (int(ok.sum()), int(r["reachable"].sum()), int(r["home_singular"].sum()))
    assert singular > 0 and 0 < yes < n
