"""Studies beyond the thesis: tables (and the figures make_figures.py draws from them) over the
runs of experiments the thesis does not have.

Each module reads its own experiments' runs: ``ablation`` the ``experiment=ablation_*`` sweeps,
``slope_screen`` the slope env screen (``experiment=ablation_slope_screen``), ``vision`` the
blind against seeing runs (``experiment=vision_ablation*``), ``pairs`` and ``robustness`` the
energy and robustness presets and evaluations, ``algorithms`` the SAC and TD3 runs beside PPO.
The thesis's own tables and the extra views of its runs (``gaits``, ``terrain_gaits``, ``falls``,
``training_episodes``) stay in :mod:`analysis`; a study may import from there, never the reverse.
"""
