"""Learned policies: models trained by ``python -m terraclean train``.

>>> import gymnasium, terraclean
>>> from terraclean.policies import learned
>>> policy = learned.load(learned.shipped_model_path())              # doctest: +SKIP
>>> env = gymnasium.make("terraclean/TerritoryCleaningMacro-v0", **policy.env_kwargs)  # doctest: +SKIP
>>> policy.bind(env)                                                 # doctest: +SKIP
>>> observation, info = env.reset(seed=0)                            # doctest: +SKIP
>>> action = policy.act(observation, info)                           # doctest: +SKIP

``terraclean.policies.make("ppo", env)`` does the same with the shipped
model; ``"ppo:model.zip"`` (macro) and ``"ppo-velocity:model.zip"`` load
saved ones.

## The model file
The algorithm's own .zip with terraclean's record of the policy in it
(``terraclean.policies.model_file``): the algorithm (``maskable-ppo`` or
``ppo``), the action mode, the env settings (``env_kwargs``), the
observation and action spaces, the training distribution and settings, and,
for PPO on the velocity env, the VecNormalize statistics (observation mean
and variance, clip, epsilon), so that one file is the whole policy.

## The slot network
``SlotPolicy`` / ``MaskableSlotPolicy`` (below): the macro policies' network,
one MLP shared by the object slots (docs/learning.md); ``RelationSlotPolicy``
/ ``MaskableRelationSlotPolicy`` add each slot's neighbours.

torch, stable-baselines3 and sb3-contrib are imported when a model is
loaded, not when terraclean is.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from terraclean.distributions import distribution_kwargs
from terraclean.policies.model_file import METADATA_ENTRY, read_metadata
from terraclean.policies.registry import register

__all__ = ["LearnedPolicy", "load", "read_metadata", "shipped_model_path"]

_SHIPPED = "macro_v1_maskable_ppo.zip"


def shipped_model_path() -> Path:
    """The MaskablePPO policy for TerritoryCleaningMacro-v1 installed with the package (docs/learning.md;
    the earlier v0 model, macro_maskable_ppo.zip beside it, still loads by path)."""
    return Path(__file__).resolve().parent.parent / "models" / _SHIPPED


class LearnedPolicy:
    """A trained SB3 model with the policy interface (``act``, ``reset``, ``action_mode``).

    ``act`` predicts deterministically. A MaskablePPO policy needs the env's
    action masks, so it acts only once bound to its env (``bind(env)``, or
    ``load(path, env=env)``); a PPO policy acts on observations alone.

    Attributes:
        action_mode: ``"macro"`` or ``"velocity"``, as trained.
        algo: ``"maskable-ppo"`` or ``"ppo"``.
        env_kwargs: the env settings it was trained with (``action_mode``,
            ``observation``, ...), for ``gymnasium.make(id, **env_kwargs)``.
        metadata: the whole ``terraclean.json`` record.
    """

    def __init__(self, model: Any, metadata: dict[str, Any], env: gymnasium.Env | None = None):
        self.model = model
        self.metadata = metadata
        self.algo: str = metadata["algo"]
        self.action_mode: str = metadata["action_mode"]
        self.env_kwargs: dict[str, Any] = dict(metadata["env_kwargs"])
        normalize = metadata.get("vec_normalize")
        self._obs_mean = self._obs_scale = None
        if normalize is not None and normalize.get("norm_obs", True):
            self._obs_mean = np.asarray(normalize["obs_mean"], dtype=np.float64)
            self._obs_scale = 1.0 / np.sqrt(np.asarray(normalize["obs_var"], dtype=np.float64) + normalize["epsilon"])
            self._clip_obs = float(normalize["clip_obs"])
        self._env = None
        if env is not None:
            self.bind(env)

    @property
    def masked(self) -> bool:
        """True for MaskablePPO: ``act`` passes the env's action masks."""
        return self.algo == "maskable-ppo"

    def bind(self, env: gymnasium.Env) -> "LearnedPolicy":
        """Acts in ``env`` from now on (its masks for MaskablePPO); checks the spaces. Returns self."""
        unwrapped = env.unwrapped
        mode = getattr(unwrapped, "action_mode", None)
        if mode != self.action_mode:
            raise ValueError(f"this {self.algo} policy was trained on the {self.action_mode} env, got a {mode} env")
        expected = tuple(self.model.observation_space.shape)
        if tuple(env.observation_space.shape) != expected:
            raise ValueError(
                f"the env's observations have shape {tuple(env.observation_space.shape)}, the model's {expected}: "
                f"make the env with the policy's env_kwargs {self.env_kwargs}"
            )
        if env.action_space != self.model.action_space:
            raise ValueError(
                f"the env's action space {env.action_space} is not the model's {self.model.action_space}: "
                f"make the env with the policy's env_kwargs {self.env_kwargs}"
            )
        self._env = unwrapped
        return self

    def reset(self, seed: int | None = None) -> None:
        """Nothing to forget: the policy is a function of the observation (and mask)."""

    def normalize(self, observation: np.ndarray) -> np.ndarray:
        """The observation as the model saw it in training (VecNormalize's statistics, where used)."""
        if self._obs_mean is None:
            return observation
        scaled = (np.asarray(observation, dtype=np.float64) - self._obs_mean) * self._obs_scale
        return np.clip(scaled, -self._clip_obs, self._clip_obs).astype(np.float32)

    def act(self, observation: Any, info: dict[str, Any] | None = None):
        """The model's deterministic action: an ``np.int64`` (macro) or wheel speeds (velocity).

        The forward pass runs on one torch thread: for one observation, more
        threads only wait for each other (on a busy 2-core machine, 30 ms a
        decision against 1 ms). The caller's thread count is restored."""
        import torch

        observation = self.normalize(observation)
        threads = torch.get_num_threads()
        torch.set_num_threads(1)
        try:
            if self.masked:
                if self._env is None:
                    raise RuntimeError(
                        "a MaskablePPO policy needs its env's action masks: call policy.bind(env) first")
                masks = self._env.action_masks()
                action, _ = self.model.predict(observation, deterministic=True, action_masks=masks)
            else:
                action, _ = self.model.predict(observation, deterministic=True)
        finally:
            torch.set_num_threads(threads)
        if self.action_mode == "macro":
            return np.int64(action)
        return np.asarray(action, dtype=np.float32)

    def training_env_kwargs(self, *, held_out: bool = False, count: int | None = None) -> dict[str, Any]:
        """``env_kwargs`` plus the episodes it was trained on (``scenario=`` or ``generator=``).

        ``held_out=True`` gives, for the default gap-mix distribution, scenarios
        of the same distribution that were not in the training pool.
        """
        distribution = self.metadata["training"]["distribution"]
        return {**self.env_kwargs, **distribution_kwargs(distribution, held_out=held_out, count=count)}

    def __repr__(self) -> str:
        return f"LearnedPolicy({self.algo}, {self.action_mode})"


def load(path: str | Path, env: gymnasium.Env | None = None) -> LearnedPolicy:
    """The policy saved in ``path`` by ``python -m terraclean train``, bound to ``env`` if given."""
    metadata = read_metadata(path)
    algo = metadata.get("algo")
    if algo == "maskable-ppo":
        from sb3_contrib import MaskablePPO as Algorithm
    elif algo == "ppo":
        from stable_baselines3 import PPO as Algorithm
    else:
        raise ValueError(f"{str(path)!r}: unknown algorithm {algo!r} in {METADATA_ENTRY}")
    model = Algorithm.load(str(path), device="cpu")
    return LearnedPolicy(model, metadata, env)


# -- the slot network -----------------------------------------------------------------
#
# A policy network for the macro env's vector observation that treats the K object
# slots alike: one small MLP embeds each slot (the object as the robot and the
# territory see it), the embeddings are pooled over the present objects, and one
# shared linear layer turns each slot's embedding and the pool into that slot's D
# direction logits. The critic pools its own slot embeddings. Sharing the weights
# across slots makes it learn from every object at once and lets it act on any
# object count up to K, unlike a flat MLP, whose weights for slots never filled in
# training stay untrained. The classes need torch, so they are made on first use
# (module __getattr__); saved models name them as terraclean.policies.learned.SlotPolicy
# (PPO) and MaskableSlotPolicy (MaskablePPO).

_ROBOT, _SLOT, _TERRITORY = 6, 5, 4     # the vector observation's layout (docs/environments.md)
_SLOT_FEATURES = 13 + 4 + _TERRITORY    # per slot: slot_features' 13, robot heading and speeds, territory
_NETWORK_CLASSES = ("SlotPolicy", "MaskableSlotPolicy", "RelationSlotPolicy", "MaskableRelationSlotPolicy")
_RELATION_FEATURES = 5                  # per pair of slots: relation_features'
_RELATION_WIDTH = 32                    # the pair network's width


def __getattr__(name: str):
    if name in _NETWORK_CLASSES:
        _make_network_classes()
        return globals()[name]
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _make_network_classes() -> None:
    import torch
    from sb3_contrib.common.maskable.policies import MaskableActorCriticPolicy
    from stable_baselines3.common.policies import ActorCriticPolicy
    from torch import nn

    def slot_features(observation: torch.Tensor, slots: int) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, K, _SLOT_FEATURES) features of each slot and its (B, K) present flag."""
        batch = observation.shape[0]
        robot = observation[:, :_ROBOT]
        objects = observation[:, _ROBOT:_ROBOT + _SLOT * slots].reshape(batch, slots, _SLOT)
        territory = observation[:, _ROBOT + _SLOT * slots:]
        rx, ry, cos, sin = (robot[:, i:i + 1] for i in range(4))
        ox, oy, radius, present, boundary = (objects[..., i] for i in range(_SLOT))
        dx, dy = ox - rx, oy - ry
        # The object seen from the robot (its frame), and the robot seen from the object in
        # the object's radial frame (along which T_min points on a circle).
        ahead, left = cos * dx + sin * dy, -sin * dx + cos * dy
        distance = torch.sqrt(dx * dx + dy * dy + 1e-8)
        norm = torch.sqrt(ox * ox + oy * oy + 1e-8)
        ux, uy = ox / norm, oy / norm
        back, side = -(dx * ux + dy * uy), dx * uy - dy * ux
        heading_out, heading_side = cos * ux + sin * uy, -sin * ux + cos * uy
        per_slot = torch.stack([ahead, left, distance, ox, oy, norm, back, side, heading_out, heading_side,
                                radius, present, boundary], dim=-1)
        shared = torch.cat([robot[:, 2:_ROBOT], territory], dim=-1).unsqueeze(1).expand(batch, slots, -1)
        return torch.cat([per_slot, shared], dim=-1), present

    def mlp(sizes: list[int]) -> nn.Sequential:
        layers: list[nn.Module] = []
        for a, b in zip(sizes[:-1], sizes[1:]):
            layers += [nn.Linear(a, b), nn.Tanh()]
        return nn.Sequential(*layers)

    def pool(embedding: torch.Tensor, present: torch.Tensor) -> torch.Tensor:
        weight = present.unsqueeze(-1)
        return (embedding * weight).sum(1) / weight.sum(1).clamp(min=1.0)

    class SlotExtractor(nn.Module):
        """The mlp_extractor: per-slot actor latents (B, K*h) and a pooled critic latent (B, h)."""

        def __init__(self, slots: int, hidden: list[int]):
            super().__init__()
            self.slots, self.width = slots, hidden[-1]
            self.embed_pi = mlp([_SLOT_FEATURES, *hidden])
            self.mix_pi = mlp([2 * self.width, self.width])
            self.embed_vf = mlp([_SLOT_FEATURES, *hidden])
            self.head_vf = mlp([self.width + 1 + _ROBOT + _TERRITORY, self.width])
            self.latent_dim_pi = slots * self.width
            self.latent_dim_vf = self.width

        def forward_actor(self, observation, features=None):
            features, present = features or slot_features(observation, self.slots)
            embedding = self.embed_pi(features)
            context = pool(embedding, present).unsqueeze(1).expand_as(embedding)
            return self.mix_pi(torch.cat([embedding, context], dim=-1)).reshape(observation.shape[0], -1)

        def forward_critic(self, observation, features=None):
            features, present = features or slot_features(observation, self.slots)
            pooled = pool(self.embed_vf(features), present)
            robot = observation[:, :_ROBOT]
            territory = observation[:, _ROBOT + _SLOT * self.slots:]
            return self.head_vf(torch.cat([pooled, present.mean(1, keepdim=True), robot, territory], dim=-1))

        def forward(self, observation):
            features = slot_features(observation, self.slots)
            return self.forward_actor(observation, features), self.forward_critic(observation, features)

    def relation_features(observation: torch.Tensor, slots: int) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, K, K, 5) features of slot j seen from slot i (in i's radial frame, along which
        T_min points on a circle: along, across, distance, j's radius, 1 / distance) and the
        (B, K, K) weight of each pair (1 where both are present and j is not i)."""
        batch = observation.shape[0]
        objects = observation[:, _ROBOT:_ROBOT + _SLOT * slots].reshape(batch, slots, _SLOT)
        ox, oy, radius, present = (objects[..., i] for i in range(4))
        dx = ox.unsqueeze(1) - ox.unsqueeze(2)  # [b, i, j] = x_j - x_i
        dy = oy.unsqueeze(1) - oy.unsqueeze(2)
        norm = torch.sqrt(ox * ox + oy * oy + 1e-8)
        ux, uy = (ox / norm).unsqueeze(2), (oy / norm).unsqueeze(2)
        distance = torch.sqrt(dx * dx + dy * dy + 1e-8)
        features = torch.stack([dx * ux + dy * uy, dx * uy - dy * ux, distance,
                                radius.unsqueeze(1).expand_as(dx), 1.0 / (distance + 0.05)], dim=-1)
        others = 1.0 - torch.eye(slots, dtype=observation.dtype, device=observation.device)
        return features, present.unsqueeze(1) * present.unsqueeze(2) * others

    class RelationSlotExtractor(SlotExtractor):
        """The slot network with each slot's neighbours: a pair network over every other
        present slot, pooled (max and mean) into the slot's actor latent, so that a slot
        sees what blocks its corridors and what a push would carry."""

        def __init__(self, slots: int, hidden: list[int]):
            super().__init__(slots, hidden)
            self.pair_pi = mlp([_RELATION_FEATURES, _RELATION_WIDTH, _RELATION_WIDTH])
            self.mix_pi = mlp([2 * self.width + 2 * _RELATION_WIDTH, self.width])

        def forward_actor(self, observation, features=None):
            features, present = features or slot_features(observation, self.slots)
            embedding = self.embed_pi(features)
            context = pool(embedding, present).unsqueeze(1).expand_as(embedding)
            pairs, weight = relation_features(observation, self.slots)
            encoded = self.pair_pi(pairs)  # (B, K, K, w)
            mask = weight.unsqueeze(-1)
            strongest = torch.where(mask > 0, encoded, torch.full_like(encoded, -1.0)).max(dim=2).values
            mean = (encoded * mask).sum(2) / mask.sum(2).clamp(min=1.0)
            latent = torch.cat([embedding, context, strongest, mean], dim=-1)
            return self.mix_pi(latent).reshape(observation.shape[0], -1)

    class SlotHead(nn.Module):
        """The action_net: one linear layer shared by the slots, (B, K*h) -> (B, K*D) logits."""

        def __init__(self, slots: int, bins: int, width: int):
            super().__init__()
            self.slots, self.bins, self.width = slots, bins, width
            self.linear = nn.Linear(width, bins)
            nn.init.orthogonal_(self.linear.weight, gain=0.01)  # as SB3 initialises its action_net
            nn.init.zeros_(self.linear.bias)

        def forward(self, latent):
            batch = latent.shape[0]
            return self.linear(latent.reshape(batch, self.slots, self.width)).reshape(batch, self.slots * self.bins)

    class SlotMixin:
        """Builds the slot network in place of SB3's MLP; ``net_arch`` is the per-slot embedding."""

        _extractor = SlotExtractor

        def _build_mlp_extractor(self) -> None:
            size = self.observation_space.shape[0]
            slots, remainder = divmod(size - _ROBOT - _TERRITORY, _SLOT)
            if remainder or not hasattr(self.action_space, "n") or self.action_space.n % slots:
                raise ValueError("the slot network needs the macro env's vector observation and Discrete actions")
            if not isinstance(self.net_arch, list) or not self.net_arch:
                raise ValueError(f"the slot network's net_arch must be a list of layer sizes, got {self.net_arch!r}")
            self.slots, self.bins = slots, self.action_space.n // slots
            self.mlp_extractor = self._extractor(slots, list(self.net_arch))

        def _build(self, lr_schedule) -> None:
            super()._build(lr_schedule)
            self.action_net = SlotHead(self.slots, self.bins, self.mlp_extractor.width)
            self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)

    class SlotPolicy(SlotMixin, ActorCriticPolicy):
        """The slot network for PPO on the macro env."""

    class MaskableSlotPolicy(SlotMixin, MaskableActorCriticPolicy):
        """The slot network for MaskablePPO on the macro env."""

    class RelationSlotPolicy(SlotMixin, ActorCriticPolicy):
        """The slot network with neighbours (``--policy relations``) for PPO."""

        _extractor = RelationSlotExtractor

    class MaskableRelationSlotPolicy(SlotMixin, MaskableActorCriticPolicy):
        """The slot network with neighbours (``--policy relations``) for MaskablePPO."""

        _extractor = RelationSlotExtractor

    for cls in (SlotPolicy, MaskableSlotPolicy, RelationSlotPolicy, MaskableRelationSlotPolicy):
        cls.__module__ = __name__
        globals()[cls.__name__] = cls


def _load_for(env: gymnasium.Env, argument: str | None, action_mode: str, name: str) -> LearnedPolicy:
    if argument is None:
        if action_mode != "macro":
            raise ValueError(f"policy {name!r} needs a model: {name}:PATH (a .zip from `python -m terraclean train`)")
        argument = str(shipped_model_path())
    metadata = read_metadata(argument)
    if metadata["action_mode"] != action_mode:
        other = "ppo" if metadata["action_mode"] == "macro" else "ppo-velocity"
        raise ValueError(
            f"{argument!r} holds a {metadata['action_mode']} policy; policy {name!r} is for {action_mode} models "
            f"(use {other}:PATH)"
        )
    return load(argument, env=env)


def _model_env_kwargs(argument: str | None) -> dict[str, Any]:
    """The env settings a saved model was trained with, but its action mode
    (``macro_actions`` says v0 or v1)."""
    path = str(shipped_model_path()) if argument is None else argument
    settings = dict(read_metadata(path)["env_kwargs"])
    settings.pop("action_mode", None)
    return settings


register(
    "ppo",
    "macro",
    lambda env, argument: _load_for(env, argument, "macro", "ppo"),
    "MaskablePPO macro policy shipped with terraclean (docs/learning.md); ppo:PATH loads a saved macro model",
    env_kwargs=_model_env_kwargs,
)
register(
    "ppo-velocity",
    "velocity",
    lambda env, argument: _load_for(env, argument, "velocity", "ppo-velocity"),
    "a PPO velocity policy saved by `python -m terraclean train --algo ppo --env velocity` (ppo-velocity:PATH)",
)
