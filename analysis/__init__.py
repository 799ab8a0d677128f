"""Thesis tables and figures recomputed from run directories (DESIGN §1, §3).

``make_tables.py`` and ``make_figures.py`` are the entry points; ``collect.py`` reads finished
runs, ``grouping.py`` groups them per thesis table and method (never pooling runs whose configs
differ), ``summary_stats.py`` holds the statistics and ``thesis.py`` the thesis's own numbers;
``training_logs.py`` and ``vae_runs.py`` read a run's training logs and VAE files. Only ``gaitlab.runs`` (and, for Figure 3.7,
the pure-numpy ``gaitlab.cpg``) is imported from gaitlab: never pybullet or torch. The one
exception is at run time, not import: ``falls.py`` regenerates slope paths with
``gaitlab.sim.terrain.slope_path``, whose module imports pybullet (never torch).
"""
