"""The wording of chapter 1, the geometry and the constraint equations: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
