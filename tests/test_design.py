import pytest
import sympy as sp

from ppps import Design, paper_design


def test_paper_design_values():
    d = paper_design()
    assert d.edge == 1 and d.base_radius == 2
    assert d.leg_angles == (0, 2 * sp.pi / 3, -2 * sp.pi / 3)


def test_floats_are_read_exactly():
    assert Design(leg_angles_deg=(0.0, 120.0, -120.0), edge=1.5).edge == sp.Rational(3, 2)
    assert Design(leg_angles_deg=(0.0, 120.0, -120.0)) == paper_design()


@pytest.mark.parametrize("kwargs, field", [
    (dict(edge=0), "edge"),
    (dict(edge=-1), "edge"),
    (dict(edge="one"), "edge"),
    (dict(edge=float("nan")), "edge"),
    (dict(edge=True), "edge"),
    (dict(leg_angles_deg=(0, 120)), "leg_angles_deg"),
    (dict(leg_angles_deg=(0, 120, 120)), "leg_angles_deg"),
    (dict(leg_angles_deg=(0, 120, "x")), "leg_angles_deg[2]"),
    (dict(leg_angles_deg=5), "leg_angles_deg"),
    (dict(base_radius=0), "base_radius"),
])
def test_invalid_design_names_the_field(kwargs, field):
    with pytest.raises(ValueError) as exc:
        Design(**kwargs)
    assert str(exc.value).startswith(field)
