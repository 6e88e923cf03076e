"""``python -m terraclean train``: the command-line front end of
``terraclean.training``, which trains a policy with Stable-Baselines3 and
saves it.

    python -m terraclean train --algo maskable-ppo --env macro --timesteps 450000 --out model.zip

Every option is a field of ``terraclean.training.TrainConfig`` by the same
name (``--num-envs`` is ``num_envs``), with the same default; see that
module and docs/learning.md for what they do.
"""

from __future__ import annotations

import argparse
import json
import sys
from typing import Sequence

from terraclean.training import ALGOS, DISTRIBUTIONS, ENVS, POLICIES, TEACHERS, TrainConfig, train

__all__ = ["build_parser", "main"]

PROG = "python -m terraclean train"


def _whole_number(text: str, least: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
    if value < least:
        raise argparse.ArgumentTypeError(f"must be >= {least}, got {value}")
    return value


def _positive_int(text: str) -> int:
    return _whole_number(text, 1)


def _count(text: str) -> int:
    return _whole_number(text, 0)


def _seed(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be a whole number, got {text!r}") from None
    if not 0 <= value < 2**32:
        raise argparse.ArgumentTypeError(f"must be in [0, 2**32), got {value}")
    return value


def _net_arch(text: str) -> list[int]:
    try:
        sizes = [int(part) for part in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be layer sizes like 64,64, got {text!r}") from None
    if not sizes or any(size < 1 for size in sizes):
        raise argparse.ArgumentTypeError(f"layer sizes must be >= 1, got {text!r}")
    return sizes


def _generator(text: str) -> dict:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        raise argparse.ArgumentTypeError(f"must be a JSON object of terraclean.generate's arguments ({error})") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError(f"must be a JSON object of terraclean.generate's arguments, got {text!r}")
    if "seed" in value:
        raise argparse.ArgumentTypeError("must not give 'seed': each episode's reset seed picks the scenario")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Train a policy for terraclean's env with Stable-Baselines3 and save it as a .zip "
                    "that terraclean.policies.load reads.",
        epilog="Without --scenario or --generator, the episodes are the gap-mix distribution: 3 to 8 objects "
               "on the 0.5 m circle, their smallest gap 0.25 to 2 times 2 R_MR (docs/learning.md).",
    )
    parser.add_argument("--algo", choices=ALGOS, default=None,
                        help="maskable-ppo (sb3-contrib MaskablePPO, macro env only) or ppo "
                             "(default: maskable-ppo on the macro env, ppo on the velocity env)")
    parser.add_argument("--env", choices=ENVS, default=TrainConfig.env,
                        help="the env: macro (TerritoryCleaningMacro-v0), macro-v1 (TerritoryCleaningMacro-v1: "
                             "group, relocation and contact pushes too) or velocity (default: %(default)s)")
    parser.add_argument("--timesteps", type=_count, required=True,
                        help="env steps of reinforcement learning (rounded up to whole rollouts); 0 with --clone "
                             "keeps the cloned policy as it is")
    parser.add_argument("--out", required=True, help="the model file to write (.zip)")
    parser.add_argument("--seed", type=_seed, default=TrainConfig.seed,
                        help="random seed: the same arguments and seed give the same weights (default: %(default)s)")
    parser.add_argument("--num-envs", type=_positive_int, default=TrainConfig.num_envs,
                        help="parallel envs (default: %(default)s)")
    parser.add_argument("--threads", type=_positive_int, default=None,
                        help="C++ threads stepping the envs (default: min(num-envs, CPUs)); no effect on the result")
    parser.add_argument("--n-steps", type=_positive_int, default=None,
                        help="rollout length per env (default: 256)")
    parser.add_argument("--policy", choices=POLICIES, default=None,
                        help="the network: slots (one MLP shared by the object slots, macro env only), relations "
                             "(the same with each slot's neighbours, macro env only) or mlp (SB3's MlpPolicy) "
                             "(default: slots on the macro env, mlp on the velocity env)")
    parser.add_argument("--net-arch", type=_net_arch, default=list(TrainConfig.net_arch),
                        help="hidden layer sizes: of the per-slot embedding (slots) or of the policy and value "
                             "MLPs (mlp) (default: 64,64)")
    parser.add_argument("--tensorboard", metavar="DIR", default=None,
                        help="write TensorBoard logs under DIR (needs the tensorboard package)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    parser.add_argument("--clone", choices=TEACHERS, default=None,
                        help="first clone this scripted policy's actions (behaviour cloning), then run the "
                             "reinforcement learning from there (macro-v1 with maskable-ppo only)")
    parser.add_argument("--clone-episodes", type=_positive_int, default=TrainConfig.clone_episodes,
                        help="the teacher's episodes to clone (default: %(default)s)")
    parser.add_argument("--clone-epochs", type=_positive_int, default=TrainConfig.clone_epochs,
                        help="passes over the demonstrations (default: %(default)s)")
    parser.add_argument("--dagger", type=_count, default=TrainConfig.dagger, metavar="ROUNDS",
                        help="DAgger rounds after cloning: the policy drives --clone-episodes / 2 episodes, the "
                             "teacher labels them, the policy is cloned again on every row (default: %(default)s)")
    parser.add_argument("--learning-rate", type=float, default=None,
                        help="the reinforcement learning's learning rate (default: 3e-4, 1e-4 after --clone)")
    episodes = parser.add_mutually_exclusive_group()
    episodes.add_argument("--distribution", choices=DISTRIBUTIONS, default=None,
                          help="gap-mix (the default) or mixture: gap-mix, the hard sweep's families and "
                               "Kegelring-like clutter (docs/learning.md)")
    episodes.add_argument("--scenario", metavar="NAME|PATH", default=None,
                          help="train on one scenario: a built-in example name or a scenario file")
    episodes.add_argument("--generator", metavar="JSON", type=_generator, default=None,
                          help='train on generated episodes: terraclean.generate\'s arguments, e.g. '
                               '\'{"objects": 8, "min_gap": 0.11}\'')
    return parser


def _config(parser: argparse.ArgumentParser, args: argparse.Namespace) -> TrainConfig:
    """The parsed arguments as a resolved TrainConfig; a usage error (exit status 2) where they cannot be trained."""
    options = dict(vars(args))
    progress = not options.pop("no_progress")
    try:
        return TrainConfig(**options, progress=progress).resolved()
    except (ValueError, ImportError) as error:
        parser.error(str(error))


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        config = _config(parser, parser.parse_args(list(sys.argv[1:] if argv is None else argv)))
    except SystemExit as exit_:  # argparse's usage errors (status 2) and --help (0)
        return int(exit_.code or 0)
    try:
        record = train(config)
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted; {config.out} was not written", file=sys.stderr)
        return 130
    seconds = record["training"]["wall_seconds"]
    print(f"trained {config.algo} on the {config.env} env for {record['training']['timesteps_done']} steps "
          f"in {seconds:.0f} s; wrote {config.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
