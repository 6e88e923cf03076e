"""Behaviour cloning for the macro env: demonstrations of a scripted teacher,
and a MaskablePPO policy trained to take the teacher's actions.

``python -m terraclean train --clone ordered`` runs both before its
reinforcement learning (docs/learning.md): the policy starts from the
teacher's choices and MaskablePPO then tunes them for the reward.

- ``demonstrations``: episodes of the teacher (``ordered`` or ``extended``,
  through ``policy_action`` on TerritoryCleaningMacro-v1) on the training
  scenarios; every step's observation, action mask, action and discounted
  return.
- ``clone``: minimises the masked cross-entropy of the teacher's actions
  under the policy, and the squared error of the value head against the
  returns (so that the critic, too, starts where the actor does).
- DAgger rounds (``--dagger N``): the cloned policy drives, the teacher
  labels the states it reaches, and the policy is cloned again on all the
  rows so far, so that it learns to recover from its own mistakes.

Both are deterministic: the same scenarios, seeds and settings give the
same demonstrations and the same weights.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np

__all__ = ["Demonstrations", "demonstrations", "clone", "student", "TEACHERS"]

#: The scripted teachers: the executive's policies that v1's actions express.
TEACHERS = ("ordered", "extended")


@dataclass
class Demonstrations:
    """One row per step of the teacher's episodes."""

    observations: np.ndarray  # (N, observation size) float32
    masks: np.ndarray         # (N, actions) bool: the env's action_masks() at the step
    actions: np.ndarray       # (N,) int64: the teacher's action
    returns: np.ndarray       # (N,) float32: the discounted return from the step on
    episodes: int             # episodes played
    cleared: int              # of them, those the teacher cleared

    def __len__(self) -> int:
        return len(self.actions)

    def __add__(self, other: "Demonstrations") -> "Demonstrations":
        """Both sets of rows (DAgger aggregates each round's into the last)."""
        return Demonstrations(
            observations=np.concatenate([self.observations, other.observations]),
            masks=np.concatenate([self.masks, other.masks]),
            actions=np.concatenate([self.actions, other.actions]),
            returns=np.concatenate([self.returns, other.returns]),
            episodes=self.episodes + other.episodes,
            cleared=self.cleared + other.cleared,
        )


def demonstrations(
    teacher: str,
    episodes: int,
    *,
    env_kwargs: dict[str, Any],
    seed: int = 0,
    gamma: float = 0.99,
    progress: bool = True,
    driver: Callable[[np.ndarray, np.ndarray], int] | None = None,
) -> Demonstrations:
    """``episodes`` episodes of ``teacher`` (reset seeds ``seed``, ``seed + 1``,
    ...) in TerritoryCleaningMacro-v1 made with ``env_kwargs`` (its
    scenarios or generator, and settings).

    With ``driver(observation, mask) -> action`` (DAgger), the driver's
    actions are taken and the teacher's recorded: the teacher labels the
    states the student reaches, and the returns are the driver's. ``cleared``
    then counts the driver's episodes."""
    import gymnasium

    import terraclean  # noqa: F401  (registers the envs)
    from terraclean.policies import ExtendedPolicy, OrderedPolicy

    if teacher not in TEACHERS:
        raise ValueError(f"teacher must be one of {', '.join(TEACHERS)}, got {teacher!r}")
    if episodes < 1:
        raise ValueError(f"demonstrations need episodes >= 1, got {episodes}")
    env = gymnasium.make("terraclean/TerritoryCleaningMacro-v1", disable_env_checker=True, **env_kwargs)
    policy = (OrderedPolicy if teacher == "ordered" else ExtendedPolicy)(env)
    observations, masks, actions, returns = [], [], [], []
    cleared = 0
    bar = _bar(episodes, "teacher episodes", progress)
    try:
        for k in range(episodes):
            observation, info = env.reset(seed=seed + k)
            rewards = []
            done = False
            while not done:
                mask = env.unwrapped.action_masks()
                action = int(policy.act(observation, info))
                observations.append(observation)
                masks.append(mask)
                actions.append(action)
                taken = action if driver is None else int(driver(observation, mask))
                observation, reward, terminated, truncated, info = env.step(taken)
                rewards.append(float(reward))
                done = terminated or truncated
            cleared += int(terminated)
            to_go = 0.0
            episode_returns = []
            for reward in reversed(rewards):
                to_go = reward + gamma * to_go
                episode_returns.append(to_go)
            returns.extend(reversed(episode_returns))
            bar.update(1)
    finally:
        bar.close()
        env.close()
    return Demonstrations(
        observations=np.asarray(observations, dtype=np.float32),
        masks=np.asarray(masks, dtype=bool),
        actions=np.asarray(actions, dtype=np.int64),
        returns=np.asarray(returns, dtype=np.float32),
        episodes=episodes,
        cleared=cleared,
    )


def clone(
    policy: Any,
    data: Demonstrations,
    *,
    epochs: int = 20,
    batch_size: int = 256,
    learning_rate: float = 1e-3,
    value_weight: float = 0.5,
    seed: int = 0,
    progress: bool = True,
) -> dict[str, float]:
    """Trains ``policy`` (a MaskableActorCriticPolicy) in place to take
    ``data``'s actions; returns the last epoch's mean losses and the share of
    the teacher's actions the policy now takes (its argmax, on the data)."""
    import torch

    generator = torch.Generator().manual_seed(seed)
    observations = torch.as_tensor(data.observations)
    masks = torch.as_tensor(data.masks)
    actions = torch.as_tensor(data.actions)
    returns = torch.as_tensor(data.returns)
    optimizer = torch.optim.Adam(policy.parameters(), lr=learning_rate)
    policy.set_training_mode(True)
    bar = _bar(epochs, "cloning epochs", progress)
    losses = {"action_loss": float("nan"), "value_loss": float("nan")}
    for _ in range(epochs):
        order = torch.randperm(len(actions), generator=generator)
        totals = np.zeros(2)
        for start in range(0, len(order), batch_size):
            rows = order[start:start + batch_size]
            values, log_prob, _ = policy.evaluate_actions(observations[rows], actions[rows], action_masks=masks[rows])
            action_loss = -log_prob.mean()
            value_loss = torch.nn.functional.mse_loss(values.flatten(), returns[rows])
            loss = action_loss + value_weight * value_loss
            optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(policy.parameters(), 0.5)
            optimizer.step()
            totals += np.array([action_loss.item(), value_loss.item()]) * len(rows)
        losses = {"action_loss": totals[0] / len(order), "value_loss": totals[1] / len(order)}
        bar.update(1)
        bar.set_postfix(loss=f"{losses['action_loss']:.3f}")
    bar.close()
    policy.set_training_mode(False)
    with torch.no_grad():
        agree = 0
        for start in range(0, len(actions), 4096):
            rows = slice(start, start + 4096)
            distribution = policy.get_distribution(observations[rows], action_masks=masks[rows].numpy())
            taken = distribution.get_actions(deterministic=True)
            agree += int((taken == actions[rows]).sum())
    return {**losses, "agreement": agree / len(actions)}


def student(policy: Any) -> Callable[[np.ndarray, np.ndarray], int]:
    """``policy`` (a MaskableActorCriticPolicy) as a DAgger driver: its deterministic
    masked action, on one torch thread."""
    import torch

    def act(observation: np.ndarray, mask: np.ndarray) -> int:
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            action, _ = policy.predict(observation, deterministic=True, action_masks=mask)
        finally:
            torch.set_num_threads(threads)
        return int(action)

    return act


def _bar(total: int, unit: str, progress: bool):
    """A tqdm bar to ``total`` (or a silent stand-in)."""
    if progress:
        try:
            from tqdm import tqdm

            return tqdm(total=total, desc=unit, file=sys.stderr, dynamic_ncols=True, mininterval=1.0)
        except ImportError:
            pass

    class Silent:
        def update(self, n: int) -> None:
            pass

        def set_postfix(self, **values: Any) -> None:
            pass

        def close(self) -> None:
            pass

    return Silent()
