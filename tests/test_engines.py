"""The independent engine (python-flint) agrees with SymPy on the study's symbolic steps."""
import sympy as sp

import ppps
from ppps import engines, singularity
from ppps.algebra import proportionality


def test_flint_resultant_matches_the_dkm_polynomial():
    d = ppps.paper_design()
    flint_poly = engines.flint_dkm_resultant(d)
    sympy_poly = ppps.dkm_polynomial(d).as_expr()
    assert proportionality(flint_poly, sympy_poly) is not None


def test_flint_det_matches_sympy_det_A():
    d = ppps.paper_design()
    A = singularity.jacobians(d)[0]
    assert sp.expand(engines.flint_det(A) - A.det(method="berkowitz")) == 0


def test_flint_det_on_a_matrix_needing_a_pivot_swap():
    M = sp.Matrix([[0, 1, 2], [1, ppps.symbols.q1, 0], [2, 0, sp.sqrt(3)]])
    assert sp.expand(engines.flint_det(M) - M.det()) == 0


def test_the_benchmark_lists_every_symbolic_step_with_both_engines():
    """The Groebner steps' agreement between engines is tested in test_groebner.py."""
    steps = engines.benchmark_steps(ppps.paper_design())
    names = [name for name, _, _ in steps]
    assert any("resultant" in n for n in names) and any("det A" in n for n in names)
    assert sum("Groebner" in n for n in names) == 2
    assert all(flint_step is not None for name, _, flint_step in steps
               if "factorization" not in name and "components" not in name)


def test_flint_agrees_with_sympy_for_a_layout_outside_15_degree_multiples():
    d = ppps.Design(leg_angles_deg=(0, 100, -130))
    K = d.field
    A = ppps.jacobians(d)[0]
    assert K.reduce(K.to_generator(engines.flint_det(A, field=K) - ppps.singularity._det_A(d))) == 0
