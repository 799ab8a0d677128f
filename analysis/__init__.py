"""Thesis tables and figures recomputed from the committed run directories (multirun/).

``make_tables.py`` and ``make_figures.py`` are the entry points, run as modules
(``python -m analysis.make_tables``) or as files (:mod:`analysis.as_module`). ``collect.py``
reads finished runs, ``grouping.py`` groups them per thesis table and method (never pooling
runs whose configs differ), ``summary_stats.py`` holds the statistics, ``thesis.py`` the
thesis's own numbers, ``training_logs.py`` and ``vae_runs.py`` read a run's training logs and
VAE files. From gaitlab, analysis imports run files, configs and the pure models only
(``gaitlab.runs``, ``gaitlab.config``, ``gaitlab.methods``, the pure-numpy ``gaitlab.cpg``; the
import-linter contract in pyproject.toml): never pybullet or torch. The one exception is at run
time, not import: ``falls.py`` regenerates slope paths with ``gaitlab.sim.terrain.slope_path``,
whose module imports pybullet (never torch).
"""
