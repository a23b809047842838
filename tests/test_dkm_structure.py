"""The structure of the direct kinematics (ppps.dkm_structure, ppps.galois).

Every structural claim is checked against direct factorizations (SymPy's ``factor_list`` over the
design's field, SymPy's ``galois_group`` over Q) at random rational actuations with fixed seeds,
and the layout theorem's key identity is backed by the numeric closed-form solver.
"""
import json
import time

import numpy as np
import pytest
import sympy as sp
from sympy.polys.numberfields.galoisgroups import galois_group

import ppps
from ppps import Design, paper_design
from ppps import symbols as S
from ppps.dkm import direct_kinematics, dkm_polynomial, tilt_equation_coefficients, ACTUATED_NAMES
from ppps.dkm_structure import (DKMStructure, dkm_structure, dkm_structure_findings, dkm_structure_map,
                                generic_structure, kept_joint_polynomial, layout_plane_theorem, no_common_zero,
                                random_actuations, u_shaped_claim)
from ppps.galois import FieldPolynomials

X = sp.Symbol("x")
ATLAS = {  # book/atlas.yml, the designs of the atlas
    "delta": ((0, 120, -120), 1), "u-shaped": ((0, 90, -90), 1), "t-like": ((0, 90, 180), 1),
    "rotated-delta": ((15, 135, -105), 1), "skew-100-130": ((0, 100, -130), 1), "skew-75-150": ((0, 75, -150), 1),
    "delta-edge2": ((0, 120, -120), 2), "skew-100-130-edge15": ((0, 100, -130), sp.Rational(3, 2)),
}


def design(name):
    angles, edge = ATLAS[name]
    return Design(leg_angles_deg=angles, edge=edge, name=name)


def sympy_pattern(poly, extension):
    """Degrees and multiplicities of the irreducible factors by SymPy's factor_list over the extension."""
    _, factors = sp.factor_list(poly.as_expr(), poly.gen, extension=extension)
    return tuple(sorted((sp.degree(f, poly.gen), m) for f, m in factors))


# ---------------------------------------------------------------------------------------------------
# The classifier against SymPy
# ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("f, expected", [
    (X**4 - 2, "D4"), (X**4 + 1, "V4"), (X**4 + X**3 + X**2 + X + 1, "C4"), (X**4 + X + 1, "S4"),
    (X**4 + 8 * X + 12, "A4"), (X**4 - 5 * X**2 + 5, "C4"), (X**4 + 3 * X + 3, "D4"), (X**4 - 10 * X**2 + 1, "V4"),
])
def test_galois_group_over_q_matches_sympy(f, expected):
    Q = FieldPolynomials(None)
    group, _ = galois_group(sp.Poly(f, X), by_name=True)
    assert {"V": "V4"}.get(group.name, group.name) == expected
    assert Q.galois_group(Q.from_sympy(f, X)) == expected


def test_galois_group_over_q_random_quartics_match_sympy():
    rng = np.random.default_rng(7)
    Q = FieldPolynomials(None)
    checked = 0
    for _ in range(12):
        f = sp.Poly([1] + [int(c) for c in rng.integers(-9, 10, size=4)], X)
        if not f.is_irreducible:
            continue
        group, _ = galois_group(f, by_name=True)
        assert Q.galois_group(Q.from_sympy(f.as_expr(), X)) == {"V": "V4"}.get(group.name, group.name), f
        checked += 1
    assert checked >= 8


def test_factorization_over_a_field_matches_sympy():
    K = FieldPolynomials(paper_design().field)        # Q(sqrt 3)
    for f in [X**4 - 9, X**4 - 2, (X**2 - 3)**2 * (X + 1), X**4 - 10 * X**2 + 1, X**3 - 3 * sp.sqrt(3) * X + 2]:
        pattern = tuple(K.factor_degrees(K.from_sympy(f, X)))
        assert pattern == sympy_pattern(sp.Poly(f, X), [sp.sqrt(3)]), f
        # the factors multiply back to the monic polynomial, exactly
        prod = [K.element(1)]
        for g, m in K.factor(K.from_sympy(f, X)):
            for _ in range(m):
                prod = K.pmul(prod, g)
        assert prod == K.monic(K.from_sympy(f, X))


def test_no_common_zero_detects_a_vanishing_layout():
    c, s = sp.symbols("c s")
    assert not no_common_zero([c * (c - 1)], (c, s))         # vanishes at c = 0 and at c = 1
    assert no_common_zero([c**2 + s**2 + 1], (c, s)) is True


# ---------------------------------------------------------------------------------------------------
# The DKM quartic of each kept joint
# ---------------------------------------------------------------------------------------------------
def test_kept_joint_polynomial_is_dkm_polynomial_at_the_values():
    d = paper_design()
    F = FieldPolynomials(d.field)
    act = random_actuations(1, seed=11)[0]
    subs = {S.by_name(k): v for k, v in act.items()}
    p = [F.element(c) for c in kept_joint_polynomial(d, act, 1).all_coeffs()]
    q = [F.element(sp.expand(c.subs(subs))) for c in dkm_polynomial(d).all_coeffs()]
    assert len(p) == len(q) == 5
    assert all(F.mul(a, q[0]) == F.mul(b, p[0]) for a, b in zip(p, q))      # proportional in K


@pytest.mark.parametrize("name, extension, samples", [
    ("delta", [sp.sqrt(3)], 3), ("u-shaped", [sp.sqrt(3)], 3), ("t-like", [sp.sqrt(3)], 3),
    ("delta-edge2", [sp.sqrt(3)], 2), ("rotated-delta", [sp.sqrt(2), sp.sqrt(3)], 1),
    ("skew-75-150", [sp.sqrt(2), sp.sqrt(3)], 1)])
def test_structure_matches_sympy_factorizations_at_the_samples(name, extension, samples):
    d = design(name)
    st = dkm_structure(d, seed=2018, samples=samples)
    for act, row in zip(random_actuations(samples, seed=2018), st.sample_structures):
        for k, (pattern, _group) in zip((1, 2, 3), row):
            assert pattern == sympy_pattern(kept_joint_polynomial(d, act, k), extension), (name, act, k)
    assert st.standing == "proved" and st.samples_agreeing >= 1
    assert tuple((j.factor_degrees, j.group) for j in st.joints) == \
        tuple((g.factor_degrees, g.group) for g in generic_structure(d))


def frobenius_patterns(design, act, kept, primes=40):
    """Factor degrees of the quartic modulo primes p = +-1 mod N, at each root of the minimal polynomial mod p.

    By Chebotarev these are the cycle types of Frobenius elements of the Galois group over K: a
    4-cycle and a transposition together force order 8 inside D4. Independent of the Trager factorization.
    """
    import flint
    from ppps.dkm_structure import _kept_joint_coefficients

    K = design.field
    coeffs = _kept_joint_coefficients(design, act, kept)
    mcoeffs = [int(c) for c in sp.Poly(K.minimal_polynomial, K.generator).all_coeffs()[::-1]]
    seen, p = set(), 2
    while primes:
        p = int(sp.nextprime(p))
        if p % K.N not in (1, K.N - 1) or any(int(c.q) % p == 0 for a in coeffs for c in a.coeffs()):
            continue
        primes -= 1
        _, facs = flint.nmod_poly(mcoeffs, p).factor()
        for root in (int(-f[0]) % p for f, _ in facs):
            reduced = [sum(int(c.p) * pow(int(c.q), -1, p) * pow(root, i, p) for i, c in enumerate(a.coeffs())) % p
                       for a in coeffs]
            f = flint.nmod_poly(reduced, p)
            if f.degree() == 4 and f.gcd(f.derivative()).degree() == 0:
                seen.add(tuple(sorted(g.degree() for g, _ in f.factor()[1])))
    return seen


def test_skew_layout_over_gamma36_frobenius_cycle_types():
    d = design("skew-100-130")
    st = dkm_structure(d, seed=2018, samples=2)
    assert st.cpu_seconds < 10, st.cpu_seconds
    act = random_actuations(1, seed=2018)[0]
    for k in (1, 2, 3):
        assert st.sample_structures[0][k - 1] == (((4, 1),), "D4")
        seen = frobenius_patterns(d, act, k)
        assert (4,) in seen and (1, 1, 2) in seen, seen        # a 4-cycle and a transposition: D4
        assert seen <= {(4,), (2, 2), (1, 1, 2), (1, 1, 1, 1)}


def test_u_shaped_frobenius_cycle_types():
    d = design("u-shaped")
    act = random_actuations(1, seed=2018)[0]
    seen = frobenius_patterns(d, act, 2)
    assert (2, 2) in seen and seen <= {(2, 2), (1, 1, 1, 1)}    # V4: no 4-cycle, no transposition


def test_u_shaped_symbolic_quartic_is_a_square():
    """Proved without sampling for the U-shaped base: the symbolic DKM polynomial in rho1x is c q^2."""
    import flint
    from ppps.dkm import _dkm_resultant

    d = design("u-shaped")
    r2, _ = _dkm_resultant(d)
    expr = sp.expand(r2.as_expr().subs(d.field.generator, d.field.value))   # rational coefficients
    gens = (S.rho1x,) + S.actuated
    ctx = flint.fmpq_mpoly_ctx.get(tuple(str(g) for g in gens), "lex")
    poly = ctx.from_dict({m: flint.fmpq(int(c.p), int(c.q)) for m, c in sp.Poly(expr, *gens).terms()})
    _, factors = poly.factor()
    assert sp.Poly(expr, S.rho1x).degree() == 4
    assert [(f.degrees()[0], k) for f, k in factors if f.degrees()[0] > 0] == [(2, 2)]


def test_rational_coefficient_layouts_use_sympy_galois_group():
    for name in ("u-shaped", "t-like"):
        st = dkm_structure(design(name), samples=3)
        for j in st.joints:
            assert j.group_over_rationals == (None if j.degree == 2 else "V4"), (name, j)


# ---------------------------------------------------------------------------------------------------
# Numeric backing with the closed-form solver
# ---------------------------------------------------------------------------------------------------
def test_branch_discriminants_differ_by_the_lambda_product():
    """Delta_+ - Delta_- = 2 sqrt(3) e^2 lambda1 lambda2 lambda3 R33 (tilt discriminants lemma)."""
    rng = np.random.default_rng(3)
    for angles, edge in [((0, 120, -120), 1), ((0, 100, -130), 1.5), ((0, 90, -90), 1), ((0, 75, -150), 2)]:
        d = Design(leg_angles_deg=angles, edge=edge)
        act = {k: rng.uniform(-0.3, 0.3, size=20) for k in ACTUATED_NAMES}
        t = tilt_equation_coefficients(d, act)
        disc = t["a"]**2 + t["b"]**2 - t["d"][..., None]**2
        th = np.radians(np.array([float(a) for a in angles]))
        n = np.stack([-np.sin(th), np.cos(th)], 1)
        def cross(u, v):  # the plane's cross product, a number
            return u[0] * v[1] - u[1] * v[0]
        lam = [cross(n[1], n[2]), cross(n[2], n[0]), cross(n[0], n[1])]
        expected = 2 * np.sqrt(3) * float(edge)**2 * np.prod(lam) * t["r3"][..., 0, 2]
        assert np.allclose(disc[..., 0] - disc[..., 1], expected, atol=1e-9), angles


def test_u_shaped_rho1x_pairs_and_rho2x_separates():
    """Numeric: at real actuations with four real modes, rho1x takes two values (twice each), rho2x four."""
    d = design("u-shaped")
    rng = np.random.default_rng(5)
    seen = 0
    for _ in range(200):
        act = {k: float(v) for k, v in zip(ACTUATED_NAMES, rng.uniform(-0.3, 0.3, size=6))}
        sol = direct_kinematics(d, act)
        if len(sol.joints) != 4:
            continue
        r1 = np.sort([j["rho1x"] for j in sol.joints])
        r2 = np.sort([j["rho2x"] for j in sol.joints])
        assert abs(r1[0] - r1[1]) < 1e-8 and abs(r1[2] - r1[3]) < 1e-8 and r1[2] - r1[1] > 1e-6
        assert np.min(np.diff(r2)) > 1e-6
        seen += 1
    assert seen >= 5


# ---------------------------------------------------------------------------------------------------
# The theorem and the map
# ---------------------------------------------------------------------------------------------------
def test_layout_theorem_is_proved():
    theorem = layout_plane_theorem()
    assert theorem.proved
    assert [lem.verified for lem in theorem.lemmas] == [True] * 4
    json.dumps(theorem.record())


def test_map_matches_factorizations_at_random_layouts_outside_the_atlas():
    rng = np.random.default_rng(2024)
    steps = [30, 60, 90, 120, 150, 180, 210, 240, 270, 300, 330]
    layouts = [(0, 60, 240), (0, 150, 180), (0, 180, 45)]            # a parallel pair in each
    while len(layouts) < 6:
        t2, t3 = (int(v) for v in rng.choice(steps, size=2, replace=False))
        if (t2, t3) not in layouts:
            layouts.append((0, t2, t3))
    m = dkm_structure_map([a[1] for a in layouts], [a[2] for a in layouts])
    for i, angles in enumerate(layouts):
        st = dkm_structure(Design(leg_angles_deg=angles), seed=99, samples=2)
        assert st.samples_agreeing >= 1, angles
        for k, row in zip((1, 2, 3), zip(*st.sample_structures)):
            assert any(g == m[f"group_rho{k}x"][i] for _, g in row), (angles, k, row)
        assert st.system_group == m["system_group"][i]
        assert (st.quadratic_joints == (f"rho{m['quadratic_leg'][i]}x",)) == bool(m["quadratic_leg"][i])


def test_map_on_a_grid():
    t2, t3 = np.meshgrid(np.arange(0, 360, 30.0), np.arange(-180, 180, 30.0))
    m = dkm_structure_map(t2, t3)
    assert m["valid"].shape == t2.shape
    assert not m["valid"][t2 == 0].any() and not m["valid"][np.isclose(np.mod(t3 - t2, 360), 0)].any()
    par = m["valid"] & (np.isclose(t2, 180) | np.isclose(np.mod(t3, 360), 180) | np.isclose(np.mod(t3 - t2, 360), 180))
    assert (m["parallel"] == par).all()
    assert set(m["system_group"][m["valid"] & ~par].tolist()) == {"D4"}
    assert set(m["system_group"][par].tolist()) == {"V4"}
    assert (m["nested"] == (m["valid"] & ~par)).all()


# ---------------------------------------------------------------------------------------------------
# Records, verdict, findings, time
# ---------------------------------------------------------------------------------------------------
def test_records_and_u_shaped_verdict():
    v = u_shaped_claim(samples=2)
    rec = v.record()
    json.dumps(rec)
    assert rec["verdict"] == "exact" and rec["verdict"] in ppps.paper.VERDICTS
    assert rec["group"] == "V4" and rec["quadratic_joints"] == ["rho1x"] and not rec["nested"]
    assert rec["delta_group"] == "D4" and rec["delta_nested"] and rec["every_layout_solvable_by_square_roots"]
    st = v.structure
    assert isinstance(st, DKMStructure) and st.depends_on_kept_joint and st.parallel_pair == (2, 3)
    assert not v.delta.depends_on_kept_joint


def test_findings_have_scope_standing_and_clean_statements():
    t = time.process_time()
    fs = dkm_structure_findings([paper_design(), design("t-like")], samples=2)
    assert time.process_time() - t < 20
    ids = [f.id for f in fs]
    assert ids == ["dkm-square-roots-every-layout", "dkm-nesting-parallel-axes", "dkm-structure-paper",
                   "dkm-structure-t-like", "dkm-u-shaped-quadratics"]
    for f in fs:
        assert f.standing == "proved" and f.scope
        for bad in ("**", "sqrt(", "True", "False", "e-0", "e+0"):
            assert bad not in f.statement, (f.id, bad)
        json.dumps(f.record())
    assert "$V_4$" in fs[3].statement and r"$\rho_{2x}$ is the square" in fs[3].statement
    assert "$D_4$" in fs[2].statement and "whichever passive joint is kept" in fs[2].statement
