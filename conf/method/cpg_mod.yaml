# PPO picks the 7 CPG parameters plus 8 motor residuals (Table 4.1 "PPO+CPG+mod").
name: cpg_mod
residual_rad: 0.1
