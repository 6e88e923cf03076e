"""Episode seeds: a pure function of the study's seed, the scenario and the
episode's index, so that every policy meets the same episodes, whatever the
executor, the number of workers or the chunking."""

from __future__ import annotations

import hashlib

__all__ = ["episode_seed"]


def episode_seed(seed: int, scenario_key: str, episode: int, attempt: int = 0) -> int:
    """A 32-bit seed for episode ``episode`` of the scenario with ``scenario_key``.

    ``attempt`` > 0 gives the seeds tried when the generator cannot pack a
    scenario for the previous ones (rare, at the widest gaps).
    """
    text = f"terraclean.experiments|{int(seed)}|{scenario_key}|{int(episode)}|{int(attempt)}"
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=4).digest(), "little")
