"""Thesis tables and figures recomputed from run directories (DESIGN §1, §3).

``make_tables.py`` and ``make_figures.py`` are the entry points; ``collect.py`` finds finished
runs, groups them per thesis table and method (never pooling runs whose configs differ) and
holds the statistics and the thesis's own numbers. Only ``gaitlab.runs`` (and, for Figure 3.7,
the pure-numpy ``gaitlab.cpg``) is imported from gaitlab: never pybullet or torch. The one
exception is at run time, not import: ``falls.py`` regenerates slope paths with
``gaitlab.sim.terrain.slope_path``, whose module imports pybullet (never torch).
"""
