import pytest

from ppps.book.params import ParameterError, validate


def test_defaults_give_the_paper_design():
    p = validate(seed=1)
    assert p.design.name == "paper" and p.seed == 1


@pytest.mark.parametrize("kwargs, name", [
    (dict(edge=-1), "edge"), (dict(edge="a"), "edge"), (dict(seed=-1), "seed"),
    (dict(seed=1.5), "seed"), (dict(leg_angles_deg=[0, 1]), "leg_angles_deg"),
    (dict(n_random=0), "n_random"), (dict(nonsense=1), "nonsense"),
])
def test_bad_parameters_give_one_line_naming_the_parameter(kwargs, name):
    with pytest.raises(ParameterError) as exc:
        validate(**kwargs)
    msg = str(exc.value)
    assert f"'{name}'" in msg and "\n" not in msg
