"""gaitlab: learning quadruped gaits with a Central Pattern Generator and PPO."""
