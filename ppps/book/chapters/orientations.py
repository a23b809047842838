"""The wording of chapter 4, the self-motion orientations: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
