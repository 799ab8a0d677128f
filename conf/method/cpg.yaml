# PPO picks the 7 CPG parameters (Table 4.1 "PPO+CPG"), smoothed by Eq 3.2.
name: cpg
