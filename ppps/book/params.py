"""Validation of the notebooks' papermill parameters.

Every notebook passes its parameters through :func:`validate` before it
computes anything.  A bad value raises :class:`ParameterError`, whose message
is one line naming the parameter and what is accepted; the build driver
prints that line.

Examples
--------
>>> p = validate(edge=1, leg_angles_deg=[0, 120, -120], seed=1)
>>> p.design.edge
1
>>> validate(edge=-1)
Traceback (most recent call last):
...
ppps.book.params.ParameterError: parameter 'edge' = -1 is not accepted: must be positive; expected a number, positive (the platform's edge length)
"""
from __future__ import annotations

import numbers
from dataclasses import dataclass
from typing import Callable

from ..design import Design
from ..kinematics import validate_pose

__all__ = ["ParameterError", "RunParameters", "Specification", "validate", "check", "SPECIFICATIONS"]


class ParameterError(ValueError):
    """A notebook parameter has a bad value; the message is one line."""


def _integer(low, high=None):
    def check(v):
        if isinstance(v, bool) or not isinstance(v, numbers.Integral):
            raise ValueError(f"must be an integer, got {type(v).__name__}")
        if v < low or (high is not None and v > high):
            raise ValueError(f"must be an integer from {low}" + (f" to {high}" if high is not None else " up"))
        return int(v)
    return check


def _real(positive=False):
    def check(v):
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise ValueError(f"must be a number, got {type(v).__name__}")
        if v != v or v in (float("inf"), float("-inf")):
            raise ValueError("must be finite")
        if positive and not v > 0:
            raise ValueError("must be positive")
        return v
    return check


def _pose(v):
    """A pose ``[x, y, z, q1, q2, q3, q4]`` with a unit quaternion (checked by ``validate_pose``)."""
    if isinstance(v, (str, bytes)) or not isinstance(v, (list, tuple)) or len(v) != 7:
        raise ValueError("must be a list of seven numbers")
    try:
        checked = validate_pose(dict(zip(("x", "y", "z", "q1", "q2", "q3", "q4"), v)))
    except TypeError as exc:
        raise ValueError(str(exc)) from None
    return list(checked.values())


def _name(v):
    """A design's name; ``None`` or ``""`` name it from its parameters (:class:`~ppps.Design`)."""
    if v is None or v == "":
        return ""
    if not isinstance(v, str) or not v.strip():
        raise ValueError("must be a non-empty string, or empty to name the design from its parameters")
    return v


def _sentence(v):
    if not isinstance(v, str) or not v.strip().endswith("."):
        raise ValueError("must be one sentence ending with a full stop")
    return v


def _key_or_empty(v):
    if not isinstance(v, str):
        raise ValueError(f"must be a string, got {type(v).__name__}")
    return v


def _base_angles(v):
    if isinstance(v, (str, bytes)) or not isinstance(v, (list, tuple)) or len(v) not in (0, 3):
        raise ValueError("must be [] or a list of three angles")
    return list(v)


def _map_step(v):
    if isinstance(v, bool) or not isinstance(v, numbers.Real) or not (0 < v <= 5 and (360 / v).is_integer()):
        raise ValueError("must be a step of at most 5 degrees dividing 360")
    return v


def _run_names(v):
    if not isinstance(v, list) or not v or not all(isinstance(p, str) for p in v):
        raise ValueError("must be a non-empty list of run names")
    return v


@dataclass(frozen=True)
class Specification:
    """One parameter of the chapters: its check, what it means, its type and the values it accepts.

    ``meaning``, ``kind`` and ``accepted`` are prose for readers (the rerun box of every page shows
    them); a rejected value's message is ``expected <kind>, <accepted> (<meaning>)``.
    """

    check: Callable | None
    meaning: str
    kind: str
    accepted: str

    @property
    def expected(self) -> str:
        """What a rejected value's message says is expected.

        Examples
        --------
        >>> SPECIFICATIONS["seed"].expected
        'an integer, from 0 to 4294967295 (the seed of the random test points)'
        """
        return f"{self.kind}, {self.accepted} ({self.meaning})"


#: name -> :class:`Specification`: every parameter of the templates is declared here, once.
SPECIFICATIONS = {
    "edge": Specification(_real(positive=True), "the platform's edge length", "a number", "positive"),
    "leg_angles_deg": Specification(
        None, "the directions of the three leg frames about the vertical axis, in degrees",
        "a list of three numbers", "three distinct angles, each a whole or rational number of degrees, "
        "e.g. [0, 120, -120]"),
    "base_radius": Specification(_real(positive=True), "the distance of the leg origins from the base centre",
                                 "a number", "positive"),
    "design_name": Specification(_name, "the design's name, shown in titles", "a text",
                                 "empty (named from its parameters) or any text; 'paper' only for the paper's design"),
    "seed": Specification(_integer(0, 2**32 - 1), "the seed of the random test points", "an integer",
                          "from 0 to 4294967295"),
    "n_random": Specification(_integer(1, 10_000), "the number of random test points of each check", "an integer",
                              "from 1 to 10000"),
    "check_pose": Specification(
        _pose, "a pose checked by hand against the equations", "a list of seven numbers [x, y, z, q1, q2, q3, q4]",
        "finite numbers whose quaternion (q1 the scalar part) has unit norm"),
    # chapter 02-direct-kinematics
    "map_resolution": Specification(_integer(20, 1000), "grid points per side of the solution map", "an integer",
                                    "from 20 to 1000"),
    "n_postures": Specification(_integer(2, 24), "postures drawn in Figure 2", "an integer", "from 2 to 24"),
    "animation_frames": Specification(_integer(2, 120), "frames of the self-motion animation", "an integer",
                                      "from 2 to 120"),
    "resolution": Specification(_integer(8, 400), "samples per surface parameter in the plots", "an integer",
                                "from 8 to 400"),
    # the design atlas: a design's profile (05-layout) and the summary (06-atlas)
    "description": Specification(_sentence, "what the design is, on its atlas page", "a text",
                                 "one sentence ending with a full stop"),
    "reference": Specification(_key_or_empty, "the work the design comes from", "a text",
                               "a key of the book's bibliography, or empty"),
    "rotated_from": Specification(_base_angles, "the leg angles of the design whose base this one turns",
                                  "a list of numbers", "empty, or three angles in degrees"),
    "map_step_deg": Specification(_map_step, "the step of the layout-plane map, in degrees", "a number",
                                  "at most 5, dividing 360"),
    "profiles": Specification(_run_names, "the design pages whose records the summary reads", "a list of texts",
                              "names of atlas runs (atlas-NAME)"),
}


def check(name: str, value):
    """Check one parameter against its :class:`Specification`; return the checked value.

    Examples
    --------
    >>> check("map_step_deg", 10)
    Traceback (most recent call last):
    ...
    ppps.book.params.ParameterError: parameter 'map_step_deg' = 10 is not accepted: must be a step of at most 5 degrees dividing 360; expected a number, at most 5, dividing 360 (the step of the layout-plane map, in degrees)
    """
    if name not in SPECIFICATIONS:
        raise ParameterError(
            f"unknown parameter {name!r}; accepted parameters: {', '.join(sorted(SPECIFICATIONS))}")
    spec = SPECIFICATIONS[name]
    if spec.check is None:
        return value
    try:
        return spec.check(value)
    except ValueError as exc:
        raise ParameterError(f"parameter {name!r} = {value!r} is not accepted: {exc}; expected {spec.expected}") from None


class RunParameters:
    """Validated parameters of a run, and the design they describe."""

    def __init__(self, values: dict, design: Design):
        self.values = values
        self.design = design

    def __getattr__(self, name):
        try:
            return self.__dict__["values"][name]
        except KeyError:
            raise AttributeError(name) from None

    @staticmethod
    def shown_value(name: str, value) -> str:
        """A parameter's value as a reader reads it: numbers with a true minus sign, lists without brackets.

        Examples
        --------
        >>> RunParameters.shown_value("leg_angles_deg", [0, 120, -120])
        '0°, 120°, −120°'
        >>> RunParameters.shown_value("check_pose", (0.2, -0.1))
        '0.2, −0.1'
        """
        unit = "°" if name.endswith("_deg") else ""

        def one(v):
            if isinstance(v, bool):
                return "yes" if v else "no"
            if isinstance(v, numbers.Real):
                return f"{v:g}".replace("-", "−") + unit
            return str(v)

        if isinstance(value, (list, tuple)):
            return ", ".join(one(v) for v in value)
        return one(value)

    def _repr_markdown_(self):
        """The parameters as a numbered table with its caption (:func:`ppps.book.record.table`)."""
        from .record import table

        # an empty design name means "named from the parameters": the row shows the name the design got
        shown = {k: (self.design.name if k == "design_name" and not v else v) for k, v in self.values.items()}
        rows = "\n".join(f"| `{k}` | {self.shown_value(k, v).replace('|', '&#124;')} |" for k, v in shown.items())
        return table("The parameters this page was computed with.", "| parameter | value |\n|---|---|\n" + rows,
                     css_class="ppps-parameters").data

    def __repr__(self):
        return "RunParameters(" + ", ".join(f"{k}={v!r}" for k, v in self.values.items()) + ")"


def validate(**values) -> RunParameters:
    """Check notebook parameters; return them with the :class:`~ppps.Design` they describe.

    The design fields (``edge``, ``leg_angles_deg``, ``base_radius``) default to the paper's
    values when not given; without ``design_name`` (or with an empty one) the design is named from
    its parameters, so a run is called "paper" only when its design is the paper's.

    Raises
    ------
    ParameterError
        For an unknown name or a bad value (one line naming the parameter and what is accepted).
    """
    clean = {name: check(name, v) for name, v in values.items()}
    design_fields = {k: clean[k] for k in ("edge", "leg_angles_deg", "base_radius") if k in clean}
    if "leg_angles_deg" in design_fields:
        a = design_fields["leg_angles_deg"]
        if isinstance(a, (list, tuple)):
            design_fields["leg_angles_deg"] = tuple(a)
    try:
        design = Design(**design_fields, name=clean.get("design_name") or None)
    except ValueError as exc:
        field_name = next((k for k in design_fields if str(exc).startswith(k)),
                          "design_name" if str(exc).startswith("name") else "design")
        raise ParameterError(
            f"parameter {field_name!r} = {values.get(field_name)!r} is not accepted: {exc}; "
            f"expected {SPECIFICATIONS[field_name].expected if field_name in SPECIFICATIONS else 'a valid design'}") from None
    return RunParameters(clean, design)
