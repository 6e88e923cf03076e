"""Exceptions raised by terraclean, with enough detail to point at the fault."""

from __future__ import annotations

from typing import NamedTuple

__all__ = ["PreconditionError", "Problem", "ScenarioError"]


class Problem(NamedTuple):
    """One broken rule, e.g. ``/objects/3/radius: must be > 0, got -0.1``."""

    path: str
    """JSON pointer of the offending value ("" for the whole document)."""
    rule: str
    """What the value must be."""
    value: str
    """What it was, as JSON or a short description."""

    def __str__(self) -> str:
        text = f"{self.path}: {self.rule}" if self.path else self.rule
        return f"{text}, got {self.value}" if self.value else text


class ScenarioError(ValueError):
    """A scenario that cannot be read or breaks a rule.

    ``str(error)`` lists every problem, one per line, as
    ``SOURCE: /json/path: rule, got value``. ``problems`` holds them as
    :class:`Problem` tuples, and ``path`` is the first one's JSON path.
    """

    def __init__(self, message: str, source: str, problems: list[Problem]):
        super().__init__(message)
        self.source = source
        self.problems = list(problems)

    @property
    def path(self) -> str:
        return self.problems[0].path if self.problems else ""

    def __reduce__(self):
        return (type(self), (str(self), self.source, self.problems))


class PreconditionError(ValueError):
    """Algorithm 1 or 2 asked for where its precondition does not hold.

    ``precondition`` names it: ``"one_object"`` (Algorithm 1 needs exactly
    one object), ``"clear_minimal_corridors"`` or ``"spacing"`` (Algorithm 2
    needs every minimal corridor clear and the objects 2 R_MR apart). The
    message says which objects break it. Algorithm 3 has no precondition.
    """

    def __init__(self, message: str, precondition: str):
        super().__init__(message)
        self.precondition = precondition

    def __reduce__(self):
        return (type(self), (str(self), self.precondition))
