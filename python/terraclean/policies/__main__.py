"""``python -m terraclean.policies``: one episode of the paper's model, as LunarLander's demo."""

from terraclean.policies.primitive import demo_heuristic

demo_heuristic(seed=0)
