"""Gymnasium and PettingZoo environments over the world, registered on import."""

from __future__ import annotations

import gymnasium as gym

from vicarious.envs import forage_pair_v0
from vicarious.envs.forage import ForageEnv
from vicarious.envs.go_to_green import GO_TO_GREEN_ACTIONS, GoToGreenEnv

__all__ = ["ENV_IDS", "GO_TO_GREEN_ACTIONS", "ForageEnv", "GoToGreenEnv", "forage_pair_v0"]

#: The Gymnasium ids this package registers.
ENV_IDS = ("vicarious/GoToGreen-v0", "vicarious/Forage-v0")

if "vicarious/GoToGreen-v0" not in gym.registry:
    gym.register("vicarious/GoToGreen-v0", entry_point="vicarious.envs.go_to_green:GoToGreenEnv")
if "vicarious/Forage-v0" not in gym.registry:
    gym.register("vicarious/Forage-v0", entry_point="vicarious.envs.forage:ForageEnv")
