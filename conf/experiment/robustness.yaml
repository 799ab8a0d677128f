# @package _global_
# Issue 13's robustness evaluations of one finished run: each conf/perturb/ setting in turn,
# 50 trials per policy, kept in <run_dir>/robustness/<tag>/ (clean: no perturbation at all, which
# for a run trained with noise differs from its nominal evaluation), where analysis/make_tables.py's
# robustness table reads them beside the run's nominal evaluation. Every job's Hydra directory is
# the run itself (as for a single task=evaluate), so the job resolves the run it evaluates.
#   python -m gaitlab --multirun experiment=robustness "run_dir='multirun/table_4_3/plain-cpg/seed=0'"
#   ... perturb=target,push_30        # a subset
task: evaluate
eval:
  # every setting exactly as conf/perturb/ gives it: a run trained with noise is evaluated under
  # friction 0.3 alone, as a default run is (its training noise is not kept on top)
  inherit_perturbations: false
hydra:
  sweep:
    dir: ${run_dir}
    subdir: .
  sweeper:
    params:
      perturb: clean,imu_noise,imu_noise_x2,friction,friction_low,payload,latency,push_15,push_30,target
