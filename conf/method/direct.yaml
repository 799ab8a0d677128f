# PPO picks the 8 hip/knee targets directly (Table 4.1 "PPO"), within Table 3.4's ranges.
name: direct
hip_range_rad: [-1.0, 1.0]
knee_range_rad: [-1.7, 0.3]
