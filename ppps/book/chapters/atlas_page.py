"""The wording of the atlas of layouts: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
