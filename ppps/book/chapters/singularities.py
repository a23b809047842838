"""The wording of chapter 3, the parallel singularities: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
