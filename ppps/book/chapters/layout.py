"""The wording of the atlas's profile of one layout: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
