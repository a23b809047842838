"""The wording of chapter 2, the direct kinematics and the self-motion: sentences made from its computed results."""
from __future__ import annotations

__all__: list[str] = []
