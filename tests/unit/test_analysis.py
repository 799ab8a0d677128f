"""analysis/: golden tables on the committed fixture (DomainBed style), every figure, edge cases.

The fixture (tests/fixtures/analysis/multirun) is real gaitlab runs on tiny budgets, made by
tests/fixtures/analysis/make_fixture.sh, which also rewrites the expected tables.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Sequence

import pandas as pd
import pytest
import yaml
from scipy import stats

from analysis import (falls, formatting, gait_summary, gaits, make_figures, make_tables, terrain_gaits,
                      training_episodes)
from analysis.collect import Run, load_runs
from analysis.grouping import group_runs, table_of
from analysis.studies import ablation, algorithms, pairs, robustness, slope_screen, vision
from analysis.summary_stats import bootstrap_ci, wilson_ci
from gaitlab import runs
from gaitlab.gaits import GAIT_COLUMNS, TERRAIN_COLUMNS

REPO = Path(__file__).resolve().parents[2]
FIXTURE = REPO / "tests" / "fixtures" / "analysis"
RUNS = FIXTURE / "multirun"
EXPECTED = FIXTURE / "expected"
FIXTURE_ARGS = ["--reward-threshold", "-140", "--success-threshold", "0.5", "--success-window", "3",
                "--fall-margin", "0.01"]  # = make_fixture.sh


def test_tables_reproduce_the_committed_golden_tables_exactly(tmp_path, capsys):
    assert make_tables.main([str(RUNS), "--out", str(tmp_path), *FIXTURE_ARGS]) == 0
    stdout = capsys.readouterr().out
    expected = sorted(p.name for p in EXPECTED.iterdir() if p.name != "stdout.md")
    assert sorted(p.name for p in tmp_path.iterdir()) == expected
    for name in expected:
        assert (tmp_path / name).read_text() == (EXPECTED / name).read_text(), f"{name} differs from the golden copy"
    assert stdout == (EXPECTED / "stdout.md").read_text()


def test_golden_tables_cover_every_table_and_both_evaluation_policies():
    for key in ("table_3_2", "table_4_3", "table_4_5", "table_4_7", "sample_efficiency", "ablation_cpg",
                "falls_by_terrain", "gaits"):
        assert (EXPECTED / f"{key}.csv").exists(), key
    plain = pd.read_csv(EXPECTED / "table_4_3.csv")
    cpg = plain[plain["method"] == "cpg"]
    # plain-cpg-stochastic: config.yaml says deterministic, meta.json's re-evaluation does not
    assert sorted(cpg["policy"]) == ["deterministic", "stochastic"]
    assert cpg["split"].isna().all() and set(cpg["label"]) == {"PPO+CPG"}  # the policy column tells them apart
    assert (plain["n_seeds"] == 2).all()
    assert plain["thesis_success_rate"].tolist() == [0.0, 0.98, 0.98, 0.78]


def test_every_figure_is_drawn_from_the_fixture(tmp_path):
    made = make_figures.make_figures([RUNS], tmp_path)
    assert set(made) == set(make_figures.FIGURES)
    assert made.pop("fig_algorithms") is None  # the fixture is PPO only (drawn from ppo_and_sac below)
    assert made.pop("fig_slope_screen") is None  # no screen runs in the fixture (drawn from slope_screen_runs below)
    assert made.pop("fig_slope_screen_standing") is None
    assert made.pop("fig_vision_vs_blind") is None  # the fixture's runs are all blind (drawn from blind runs below)
    missing = [name for name, path in made.items() if path is None]
    assert not missing, f"figures skipped on the fixture: {missing}"
    for name, path in made.items():
        assert path == tmp_path / f"{name}.png" and path.stat().st_size > 5000, name


def test_only_selects_figures_and_missing_data_is_skipped_with_exit_0(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    assert make_figures.main([str(empty), "--out", str(tmp_path / "out"), "--only", "fig_4_1", "fig_3_7"]) == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["fig_3_7.png"]  # 3.7 needs no runs
    assert "python -m gaitlab --multirun experiment=table_4_3" in capsys.readouterr().err


def test_tables_without_runs_name_their_command_and_exit_0(tmp_path):
    result = subprocess.run(
        [sys.executable, "analysis/make_tables.py", str(tmp_path), "--out", str(tmp_path / "out")],
        cwd=REPO, capture_output=True, text=True, timeout=120,
    )
    assert result.returncode == 0, result.stderr
    for table in ("table_3_2", "table_4_3", "table_4_5", "table_4_7"):
        assert f"python -m gaitlab --multirun experiment={table}" in result.stdout
    assert not list((tmp_path / "out").glob("*.csv"))


@pytest.mark.slow  # nine interpreter starts, each importing matplotlib and pandas
@pytest.mark.parametrize("entry", ["make_tables", "make_figures", "run_status"])
def test_entry_points_run_as_modules_and_as_files_from_any_directory(entry, tmp_path):
    as_module = [sys.executable, "-m", f"analysis.{entry}", "--help"]
    as_file = [sys.executable, str(REPO / "analysis" / f"{entry}.py"), "--help"]
    for command, cwd in ((as_module, REPO), (as_file, REPO), (as_file, tmp_path)):
        result = subprocess.run(command, cwd=cwd, capture_output=True, text=True, timeout=120,
                                env={**os.environ, "MPLBACKEND": "Agg"})
        assert result.returncode == 0 and result.stdout.startswith("usage:"), (command, cwd, result.stderr)


def _copy_run(source: str, target: Path) -> Path:
    shutil.copytree(RUNS / source, target)
    return target


def _edit_config(root: Path, dotted: str, value) -> None:
    config = yaml.safe_load((root / "config.yaml").read_text())
    node = config
    *parents, last = dotted.split(".")
    for part in parents:
        node = node[part]
    node[last] = value
    (root / "config.yaml").write_text(yaml.safe_dump(config))


def test_runs_whose_configs_differ_are_split_into_labelled_rows(tmp_path):
    _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "a" / "seed=0")
    other = _copy_run("table_4_3/plain-cpg/seed=1", tmp_path / "b" / "seed=1")
    _edit_config(other, "ppo.learning_rate", 0.001)
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    rows = pd.read_csv(tmp_path / "out" / "table_4_3.csv")
    assert set(rows["split"]) == {"ppo.learning_rate=0.001", "ppo.learning_rate=0.0003"}
    assert (rows["n_seeds"] == 1).all()


def test_rows_split_by_many_keys_are_labelled_by_their_sweep_directory(tmp_path):
    _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "table_4_3" / "plain-cpg" / "seed=0")
    old = _copy_run("table_4_3/plain-cpg/seed=1", tmp_path / "table_4_3_v1" / "plain-cpg" / "seed=1")
    for dotted, value in (("ppo.learning_rate", 0.001), ("method.action_mapping", "affine"),
                          ("env.clip_observations", True), ("cpg.init_ranges", None)):
        _edit_config(old, dotted, value)
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    rows = pd.read_csv(tmp_path / "out" / "table_4_3.csv")
    assert set(rows["label"]) == {"PPO+CPG (table_4_3)", "PPO+CPG (table_4_3_v1)"}
    assert rows["split"].str.contains("method.action_mapping=affine").any()  # the keys stay in the table


def test_seed_and_bookkeeping_keys_do_not_split_rows(tmp_path):
    a = _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "x" / "seed=0")
    b = _copy_run("table_4_3/plain-cpg/seed=1", tmp_path / "y" / "seed=1")
    _edit_config(a, "experiment_name", "somewhere")
    _edit_config(b, "train.progress_bar", False)
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    rows = pd.read_csv(tmp_path / "out" / "table_4_3.csv")
    assert len(rows) == 1 and rows.loc[0, "n_seeds"] == 2 and pd.isna(rows.loc[0, "split"])


def test_an_evaluation_with_the_final_statistics_is_a_row_of_its_own(tmp_path):
    """eval.normalizer=final is recorded in the summary, not config.yaml: it must not pool with own-statistics runs."""
    _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "x" / "seed=0")
    final = _copy_run("table_4_3/plain-cpg/seed=1", tmp_path / "x" / "seed=1")
    meta = json.loads((final / "meta.json").read_text())
    meta["evaluation"]["normalizer"] = "final"
    (final / "meta.json").write_text(json.dumps(meta))
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    rows = pd.read_csv(tmp_path / "out" / "table_4_3.csv")
    assert set(rows["split"]) == {"eval.normalizer=own", "eval.normalizer=final"}
    assert (rows["n_seeds"] == 1).all()


def test_runs_without_done_are_not_read(tmp_path):
    run = _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "plain-cpg" / "seed=0")
    (run / "done").unlink()
    assert load_runs([tmp_path]) == []


def test_wilson_interval_and_seeded_bootstrap():
    low, high = wilson_ci(0, 50)
    assert low == 0.0 and high == pytest.approx(0.0713, abs=1e-3)
    low, high = wilson_ci(49, 50)
    assert low == pytest.approx(0.8950, abs=1e-3) and high == pytest.approx(0.9965, abs=1e-3)
    first = bootstrap_ci([8.0, 9.5, 9.9])
    assert first == bootstrap_ci([8.0, 9.5, 9.9]) and 8.0 <= first[0] < first[1] <= 9.9
    assert all(v != v for v in bootstrap_ci([9.0]))  # one seed: no interval (NaN)


def test_simulated_hours_count_action_repeat():
    run = Run(root=Path("."), base=Path("."), config={"control": {"action_repeat": 4},
                                                               "sim": {"frequency_hz": 500}}, meta={})
    assert run.sim_hours_per_timestep * 10_000_000 == pytest.approx(10_000_000 * 4 / 500 / 3600)
    table_4_7 = pd.read_csv(EXPECTED / "sample_efficiency.csv")
    slope = table_4_7[(table_4_7["table"] == "table_4_7") & (table_4_7["reward_seeds_reached"] > 0)]
    assert not slope.empty  # the fixture's Table 4.7 runs use control.action_repeat=4
    ratio = slope["reward_sim_hours"] / slope["reward_timesteps"]
    assert ratio.to_numpy() == pytest.approx(4 / 500 / 3600, rel=1e-3)


def test_analysis_imports_neither_pybullet_nor_torch():
    code = ("import sys; import analysis.make_tables, analysis.make_figures; "
            "bad = [m for m in ('torch', 'pybullet', 'stable_baselines3') if m in sys.modules]; "
            "sys.exit(f'imported {bad}' if bad else 0)")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=120,
                            env={**os.environ, "MPLBACKEND": "Agg"})
    assert result.returncode == 0, result.stderr


def test_ablation_rows_name_the_switch_they_change_and_stay_out_of_table_4_3():
    rows = pd.read_csv(EXPECTED / "ablation_cpg.csv", keep_default_na=False)
    assert set(zip(rows["variant"], rows["policy"])) == {
        ("default", "deterministic"), ("default", "stochastic"),
        ("mapping_affine", "deterministic"), ("mapping_affine", "stochastic")}
    assert set(rows.loc[rows["variant"] == "default", "differs_in"]) == {""}
    assert set(rows.loc[rows["variant"] == "mapping_affine", "differs_in"]) == {"method.action_mapping=affine"}
    assert set(rows.loc[rows["variant"] == "default", "n_seeds"]) == {2}
    plain = pd.read_csv(EXPECTED / "table_4_3.csv")
    assert not plain["runs"].str.contains("ablation").any()


def test_slope_ablation_rows_are_compared_with_table_4_7s_own_runs(tmp_path, capsys, monkeypatch):
    for seed in (0, 1):
        _copy_run(f"table_4_7/slope-cpg_mod/seed={seed}", tmp_path / "table_4_7" / f"seed={seed}")
    row = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "ablation_slope" / "code_86pct_run" / "seed=0")
    _edit_config(row, "experiment_name", "ablation_slope")
    _edit_config(row, "variant", "code_86pct_run")
    _edit_config(row, "ppo.n_steps", 512)
    extended = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "budget_1e7" / "seed=0")  # another budget
    _edit_config(extended, "train.total_timesteps", 10_000)
    _copy_run("table_4_7/slope-cpg_mod/seed=1", tmp_path / "copies" / "seed=1")  # seed 1 twice: table_4_7's kept
    row_extended = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "ablation_copy" / "seed=0")
    for key, value in (("experiment_name", "ablation_slope"), ("variant", "code_86pct_run"), ("ppo.n_steps", 512),
                       ("train.total_timesteps", 10_000)):  # the row's seed 0 again, at the extended budget
        _edit_config(row_extended, key, value)
    shutil.copytree(row, tmp_path / "fork" / "seed=0")  # a copy not yet extended: the sweep's own run is kept
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert "two table_4_7 runs of seed 1 (table_4_7/seed=1, copies/seed=1); keeping the first" in err
    assert err.count("ablation_slope code_86pct_run has two runs of seed 0 at one budget "
                     "(ablation_slope/code_86pct_run/seed=0, fork/seed=0); keeping the first") == 1
    rows = pd.read_csv(tmp_path / "out" / "ablation_slope.csv", keep_default_na=False)
    deterministic = rows[rows["policy"] == "deterministic"]
    # each budget is a row of its own, compared with the baseline at that budget
    assert list(zip(deterministic["variant"], deterministic["n_seeds"], deterministic["runs"])) == [
        ("default", 2, "table_4_7/seed=0;table_4_7/seed=1"), ("default", 1, "budget_1e7/seed=0"),
        ("code_86pct_run", 1, "ablation_slope/code_86pct_run/seed=0"), ("code_86pct_run", 1, "ablation_copy/seed=0")]
    assert list(deterministic["differs_in"]) == ["", "", "ppo.n_steps=512", "ppo.n_steps=512"]
    assert "table_4_7's own runs" in (tmp_path / "out" / "ablation_slope.md").read_text()
    table_4_7 = pd.read_csv(tmp_path / "out" / "table_4_7.csv")
    assert not table_4_7["runs"].str.contains("ablation").any()  # the row stays out of the thesis table

    drawn = []
    original_save = make_figures._save
    monkeypatch.setattr(make_figures, "_save", lambda fig, path: (drawn.append(
        [(ax.get_title(), [t.get_text() for t in ax.get_legend().get_texts()]) for ax in fig.axes]),
        original_save(fig, path))[1])
    make_figures.make_figures([tmp_path], tmp_path / "figures", only=["fig_ablation"])
    (panels,) = drawn
    assert panels == [("ablation_slope: PPO+CPG+mod, slope environment",  # no thesis-code plain curves
                       ["default, 1,024 steps (2 seeds)", "default, 10,000 steps (1 seed)",  # the fixture's budget
                        "code_86pct_run, 1,024 steps (1 seed)", "code_86pct_run, 10,000 steps (1 seed)"])]


def test_robustness_table_sets_each_perturbation_beside_the_nominal_evaluation():
    rows = pd.read_csv(EXPECTED / "robustness.csv")
    cpg_mod = rows[(rows["table"] == "table_4_3") & (rows["method"] == "cpg_mod")]
    assert set(cpg_mod["evaluation"]) == {"nominal", "imu_noise", "push"}
    assert list(cpg_mod.loc[cpg_mod["evaluation"] == "nominal", "policy"]) == ["deterministic"]
    noise = cpg_mod[cpg_mod["evaluation"] == "imu_noise"]
    assert set(noise["policy"]) == {"deterministic", "stochastic"}
    assert set(noise["evaluated_with"]) == {"imu_angle_std_rad=0.05, imu_rate_std_radps=0.2"}
    push = cpg_mod[cpg_mod["evaluation"] == "push"]
    assert list(push["evaluated_with"]) == ["push=15Ns@90.0deg"] and list(push["policy"]) == ["deterministic"]
    assert set(cpg_mod["seeds"]) == {"0, 1"} and set(cpg_mod["trials"]) == {6}
    assert set(cpg_mod["trained_with"]) == {"none"}


def test_robustness_rows_by_seed_split_the_pooled_rows_without_losing_a_trial():
    loaded = load_runs([RUNS])
    pooled = {(r["evaluation"], r["policy"]): r for r in robustness.robustness_rows(loaded) if r["method"] == "cpg_mod"}
    per_seed = [r for r in robustness.robustness_rows(loaded, by_seed=True) if r["method"] == "cpg_mod"]
    assert {r["seeds"] for r in per_seed} == {"0", "1"}
    for key, row in pooled.items():
        parts = [r for r in per_seed if (r["evaluation"], r["policy"]) == key]
        assert len(parts) == 2 and sum(r["trials"] for r in parts) == row["trials"] == 6
        assert sum(r["successes"] for r in parts) == row["successes"]


def test_robustness_pivot_puts_each_evaluation_in_a_column_of_its_training_setting():
    base = {"table": "table_4_3", "method": "cpg_mod", "policy": "stochastic", "seeds": "3, 4", "trials": 40}
    rows = [{**base, "trained_with": "none", "evaluation": "nominal", "success_rate": 0.95, "mean_final_x_m": 9.62},
            {**base, "trained_with": "none", "evaluation": "target", "success_rate": 0.85, "mean_final_x_m": -0.04},
            {**base, "trained_with": "imu=0.05", "evaluation": "target", "success_rate": 1.0, "mean_final_x_m": 10.0}]
    lines = robustness.robustness_pivot_markdown(rows).splitlines()
    assert "| Table | Method | Trained with | Policy | Seeds | nominal | target |" in lines
    assert "| table_4_3 | PPO+CPG+mod | none | stochastic | 3, 4 | 95 % (9.6 m, n=40) | 85 % (0.0 m, n=40) |" in lines
    assert "| table_4_3 | PPO+CPG+mod | imu=0.05 | stochastic | 3, 4 | — | 100 % (10.0 m, n=40) |" in lines


def test_robustness_training_setting_names_reward_terms_so_energy_runs_stay_apart():
    # an energy-weighted run (experiment=energy_plain) must not pool with the default run of its seed
    assert robustness.describe({"reward": {"energy_weight": 0.0, "v_max_mps": None}}) == "none"
    assert robustness.describe({"reward": {"energy_weight": 5.0, "v_max_mps": None}}) == "energy_weight=5"
    assert robustness.describe({"noise": {"imu_angle_std_rad": 0.05}, "reward": {"energy_weight": 5.0, "v_max_mps": 1.2}}) \
        == "imu_angle_std_rad=0.05, energy_weight=5, v_max_mps=1.2"
    # the clip of motor-target noise is a shape: named only with the noise it cuts
    assert robustness.describe({"noise": {"motor_target_std_rad": 0.0, "motor_target_clip_rad": 0.1}}) == "none"
    assert robustness.describe({"noise": {"motor_target_std_rad": 0.08, "motor_target_clip_rad": 0.1},
                                "residuals": "zero"}) == "motor_target_std_rad=0.08, motor_target_clip_rad=0.1, residuals=zero"


def test_robustness_rows_keep_a_run_of_an_ablation_row_apart_from_the_default_run_of_its_seed(tmp_path):
    # table_4_7_code_env's runs (variant code_env_slope) are Table 4.7 runs of another env: not to be pooled
    _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "table_4_3" / "plain-cpg_mod" / "seed=0")
    code_env = _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "table_4_3_code_env" / "plain-cpg_mod" / "seed=0")
    _edit_config(code_env, "variant", "code_env_mod")
    rows = [r for r in robustness.robustness_rows(load_runs([tmp_path])) if r["evaluation"] == "imu_noise"]
    assert sorted(r["trained_with"] for r in rows if r["policy"] == "deterministic") == ["ablation=code_env_mod", "none"]
    assert {r["seeds"] for r in rows} == {"0"} and {r["trials"] for r in rows} == {3}


def test_issue_13_runs_are_paired_with_the_default_run_of_their_seed_and_policy(tmp_path):
    header = "trial,seed,final_x_m,final_y_m,reached_goal,goal_time_s,fell,duration_s,return,cost_of_transport\n"
    default = _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "table_4_3" / "plain-cpg_mod" / "seed=0")
    (default / "eval" / "trials.csv").write_text(header + "0,1,10.0,0,True,10.0,False,10.0,1,1.0\n"
                                                           "1,2,3.0,0,False,,True,4.0,1,2.0\n")
    energy = _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "energy_plain" / "plain-cpg_mod" / "seed=0")
    _edit_config(energy, "experiment_name", "energy_plain")
    _edit_config(energy, "env.reward.energy_weight", 5.0)
    (energy / "eval" / "trials.csv").write_text(header + "0,1,10.0,0,True,11.0,False,11.0,1,0.9\n"
                                                          "1,2,10.0,0,True,13.0,False,13.0,1,0.6\n"
                                                          "2,3,0.05,0,False,,True,1.0,1,\n")
    unpaired = _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "energy_plain" / "plain-cpg_mod" / "seed=7")
    _edit_config(unpaired, "experiment_name", "energy_plain")
    _edit_config(unpaired, "seed", 7)

    rows = pairs.paired_rows(load_runs([tmp_path]))
    assert len(rows) == 1  # seed 7 has no default run to compare with
    row = rows[0]
    assert (row["experiment"], row["paired_with"], row["seed"], row["policy"]) == ("energy_plain", "table_4_3", 0, "deterministic")
    assert (row["success_rate_default"], row["success_rate_variant"]) == (0.5, pytest.approx(2 / 3))
    assert (row["goal_time_s_default"], row["goal_time_s_variant"]) == (10.0, 12.0)
    assert (row["cost_of_transport_default"], row["cost_of_transport_variant"]) == (1.5, 0.75)  # the NaN trial left out
    assert row["cost_of_transport_change"] == pytest.approx(-0.5)
    assert "| energy_plain | table_4_3 | PPO+CPG+mod | 0 | deterministic | 50 % → 67 % | 10.00 → 12.00 | 1.50 → 0.75 | -50 % |" \
        in pairs.paired_markdown(rows)


TRIALS_HEADER = "trial,seed,final_x_m,final_y_m,reached_goal,goal_time_s,fell,duration_s,return,cost_of_transport\n"


def _slope_run(root: Path, experiment: str, seed: int, vision: bool, final_x: Sequence[float],
               path_seeds: Sequence[int] = (1, 2, 3, 4)) -> Path:
    """A copy of the fixture's Table 4.7 PPO+CPG+mod run with the given vision switch and trials
    (a trial reaching 10 m reached the goal)."""
    run = _copy_run("table_4_7/slope-cpg_mod/seed=0", root / experiment / "slope-cpg_mod" / f"seed={seed}")
    _edit_config(run, "experiment_name", experiment)
    _edit_config(run, "seed", seed)
    _edit_config(run, "env.vision", vision)
    lines = [f"{k},{s},{x},0,{x >= 10},{'20.0' if x >= 10 else ''},{x < 10},20.0,1,1.0"
             for k, (s, x) in enumerate(zip(path_seeds, final_x))]
    (run / "eval" / "trials.csv").write_text(TRIALS_HEADER + "\n".join(lines) + "\n")
    return run


def test_blind_runs_are_set_beside_the_seeing_runs_of_the_same_config_path_by_path(tmp_path):
    _slope_run(tmp_path, "table_4_7", 0, True, [2.0, 3.0, 10.0, 1.0])
    _slope_run(tmp_path, "table_4_7", 1, True, [1.0, 1.0, 4.0, 1.0])
    _slope_run(tmp_path, "vision_ablation", 0, False, [1.0, 2.0, 3.0, 1.0])
    other = _slope_run(tmp_path, "vision_ablation", 5, False, [9.0, 9.0, 9.0, 9.0])
    _edit_config(other, "ppo.learning_rate", 0.001)  # differs in more than env.vision: no seeing row to pair with

    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    pooled, by_seed = vision.vision_rows(groups)
    assert len(pooled) == 1
    row = pooled[0]
    assert (row["blind"], row["seeing"]) == ("PPO+CPG+mod (vision_ablation)", "PPO+CPG+mod (table_4_7)")
    assert (row["blind_seeds"], row["seeing_seeds"], row["paths"]) == ("0", "0, 1", 4)
    # per path, seeing's mean over its seeds is [1.5, 2, 7, 1] against blind's [1, 2, 3, 1]
    assert (row["seeing_farther"], row["ties"]) == (2, 2)
    assert row["seeing_mean_final_x_m"] == pytest.approx(2.875) and row["blind_mean_final_x_m"] == pytest.approx(1.75)
    assert (row["seeing_successes"], row["seeing_trials"], row["blind_successes"], row["blind_trials"]) == (1, 8, 0, 4)
    assert row["fisher_p"] == pytest.approx(1.0)
    assert row["wilcoxon_p"] == pytest.approx(stats.wilcoxon([1.5, 2, 7, 1], [1, 2, 3, 1]).pvalue)
    # seed means: seeing 4.00 and 1.75 against blind 1.75 (one seed against two: p = 1 with this tie)
    assert (row["seeing_seed_means_m"], row["blind_seed_means_m"]) == ("4.00, 1.75", "1.75")
    assert row["seed_mannwhitney_p"] == pytest.approx(1.0)

    assert [(r["blind_seed"], r["seeing_seed"], r["seeing_farther"], r["ties"]) for r in by_seed] == [(0, 0, 3, 1),
                                                                                                    (0, 1, 1, 2)]
    assert math.isfinite(by_seed[0]["wilcoxon_p"])

    out = tmp_path / "out"
    make_tables.main([str(tmp_path), "--out", str(out)])
    assert "| table_4_7 | PPO+CPG+mod (vision_ablation) | PPO+CPG+mod (table_4_7) | deterministic, best model | " \
           "0 / 0, 1 | 0/4 | 1/8 | 1.00 | 1.75 | 2.88 | 2/4, 2 tied |" in (out / "vision_vs_blind.md").read_text()
    assert len(pd.read_csv(out / "vision_vs_blind_seeds.csv")) == 2
    drawn = make_figures.make_figures([tmp_path], out, only=["fig_vision_vs_blind"])["fig_vision_vs_blind"]
    assert drawn == out / "fig_vision_vs_blind.png" and drawn.stat().st_size > 5000


def test_runs_that_walked_other_paths_are_not_compared_seed_by_seed(tmp_path, capsys):
    _slope_run(tmp_path, "table_4_7", 0, True, [2.0, 3.0, 4.0, 1.0])
    _slope_run(tmp_path, "table_4_7", 1, True, [2.0, 3.0, 4.0, 1.0], path_seeds=(5, 6, 7, 8))
    _slope_run(tmp_path, "vision_ablation", 0, False, [1.0, 2.0, 3.0, 1.0])
    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    pooled, by_seed = vision.vision_rows(groups)
    assert [(r["blind_seed"], r["seeing_seed"]) for r in by_seed] == [(0, 0)]
    assert pooled[0]["paths"] == 0  # no path was walked by all three runs
    err = capsys.readouterr().err
    assert "walked different paths" in err and "8 path(s) not walked by every run" in err


# ------------------------------------------------------------------------------------------
# Several algorithms (PPO, SAC, TD3)


def _write(path: Path, text: str) -> None:
    path.write_text(text.lstrip())


def _sac_copy(source: str, target: Path, trials: str, monitor: str, progress: str, timesteps: int,
              seconds: float) -> Path:
    """A copy of a fixture run relabelled as SAC, with hand-written trials, training episodes,
    training-reward log and timing."""
    run = _copy_run(source, target)
    _edit_config(run, "algo.name", "sac")
    _write(run / "eval" / "trials.csv", trials)
    _write(run / "train" / "monitor.csv", monitor)
    _write(run / "train" / "progress.csv", progress)
    meta = json.loads((run / "meta.json").read_text())
    meta.update(timesteps_done=timesteps, train_seconds=seconds)
    (run / "meta.json").write_text(json.dumps(meta))
    return run


def test_training_episodes_are_bucketed_by_the_timestep_they_ended_at(tmp_path):
    run = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "slope" / "seed=0")
    _copy_run("table_4_3/plain-cpg_mod/seed=0", tmp_path / "plain" / "seed=0")  # plain: left out
    _write(run / "train" / "monitor.csv", MONITOR_HEADER + "100.0,400,1.0,400,0.5,False,True\n"
                                                           "300.0,800,2.0,1200,1.5,False,True\n"
                                                           "900.0,2000,5.0,3200,10.2,True,False\n"
                                                           "500.0,1000,7.0,3900,3.0,False,False\n")
    rows = training_episodes.episode_rows(load_runs([tmp_path]), bucket_steps=2000)
    assert [(r["run"], r["from_timesteps"], r["episodes"]) for r in rows] == [
        ("slope/seed=0", 0, 2), ("slope/seed=0", 2000, 2)]
    first, second = rows
    assert (first["mean_length_steps"], first["mean_return"], first["mean_final_x_m"]) == (600, 200, 1.0)
    assert (first["max_final_x_m"], first["fell_share"], first["reached_goal_share"]) == (1.5, 1.0, 0.0)
    assert (second["max_final_x_m"], second["fell_share"], second["reached_goal_share"]) == (10.2, 0.0, 0.5)
    markdown = training_episodes.episodes_markdown(rows, bucket_steps=2000)
    assert "| slope/seed=0 | PPO+CPG+mod | 0.002-0.004M | 2 | 1,500 | 700 | 6.60 | 10.20 | 50 % | 0 % |" in markdown
    with pytest.raises(ValueError, match="bucket_steps"):
        training_episodes.episode_rows([], bucket_steps=0)
    copy = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "copy" / "seed=0")  # extended from 1,200 on
    shutil.copy(run / "train" / "monitor.csv", copy / "train" / "monitor.csv")
    meta = json.loads((copy / "meta.json").read_text())
    (copy / "meta.json").write_text(json.dumps({**meta, "copied_from": {"run_dir": "slope/seed=0", "timesteps": 1200}}))
    rows = training_episodes.episode_rows(load_runs([tmp_path]), bucket_steps=2000)
    assert [(r["run"], r["from_timesteps"], r["episodes"]) for r in rows] == [
        ("copy/seed=0", 2000, 2), ("slope/seed=0", 0, 2), ("slope/seed=0", 2000, 2)]


TRIALS_HEADER = "trial,seed,final_x_m,final_y_m,reached_goal,goal_time_s,fell,duration_s,return,cost_of_transport\n"
MONITOR_HEADER = "r,l,t,timesteps,x_m,reached_goal,fell\n"
PROGRESS_HEADER = "rollout/ep_rew_mean,time/total_timesteps\n"


@pytest.fixture
def ppo_and_sac(tmp_path: Path) -> Path:
    """Table 4.3 PPO+CPG+mod (the fixture's seeds 0 and 1) beside two hand-made SAC+CPG+mod seeds."""
    for seed in (0, 1):
        _copy_run(f"table_4_3/plain-cpg_mod/seed={seed}", tmp_path / "ppo" / f"seed={seed}")
    _sac_copy("table_4_3/plain-cpg_mod/seed=0", tmp_path / "sac" / "seed=0",
              TRIALS_HEADER + "0,1000000,10.0,0.1,True,20.0,False,20.0,1.0,0.5\n"
                              "1,1000001,4.0,0.1,False,,True,8.0,1.0,0.9\n",
              MONITOR_HEADER + "1,100,10.0,1000,0.5,False,True\n1,100,20.0,2000,10.0,True,False\n"
                               "1,100,30.0,3000,10.0,True,False\n",
              PROGRESS_HEADER + "-900.0,1000\n-130.0,2500\n-100.0,3000\n",
              timesteps=4000, seconds=40.0)
    _sac_copy("table_4_3/plain-cpg_mod/seed=1", tmp_path / "sac" / "seed=1",
              TRIALS_HEADER + "0,1000000,10.0,0.1,True,30.0,False,30.0,1.0,0.6\n"
                              "1,1000001,10.0,0.1,True,40.0,False,40.0,1.0,0.7\n"
                              "2,1000002,4.0,-0.3,False,,True,8.0,1.0,\n",
              MONITOR_HEADER + "1,100,15.0,1000,0.5,False,True\n1,100,30.0,2000,0.5,False,True\n"
                               "1,100,45.0,3000,10.0,True,False\n1,100,60.0,4000,10.0,True,False\n",
              PROGRESS_HEADER + "-500.0,1000\n-150.0,2000\n-145.0,4000\n",
              timesteps=6000, seconds=30.0)
    return tmp_path


def test_runs_of_two_algorithms_get_an_algorithm_column_and_rows_of_their_own(ppo_and_sac):
    out = ppo_and_sac / "out"
    make_tables.main([str(ppo_and_sac), "--out", str(out), "--success-threshold", "0.5", "--success-window", "2"])
    rows = pd.read_csv(out / "table_4_3.csv")
    assert list(zip(rows["algo"], rows["label"], rows["n_seeds"])) == [("ppo", "PPO+CPG+mod", 2),
                                                                       ("sac", "SAC+CPG+mod", 2)]
    assert rows["split"].isna().all()  # labelled by the algorithm, not by the keys of the algo sections
    sac = rows[rows["algo"] == "sac"].iloc[0]
    assert (sac["trials"], sac["successes"]) == (5, 3)
    assert sac["mean_final_x_m"] == pytest.approx((7.0 + 8.0) / 2)  # seed means (10+4)/2 and (10+10+4)/3
    assert sac["mean_goal_time_s"] == pytest.approx((20.0 + 35.0) / 2)
    assert sac["median_cost_of_transport"] == pytest.approx(0.65)  # pooled finite values 0.5, 0.9, 0.6, 0.7
    assert sac["mean_abs_final_y_m"] == pytest.approx((0.1 + (0.1 + 0.1 + 0.3) / 3) / 2, abs=1e-6)  # |y|, seed means
    assert "| Method | Algorithm | Eval policy |" in (out / "table_4_3.md").read_text()
    assert "| SAC+CPG+mod | SAC | deterministic, best model |" in (out / "table_4_3.md").read_text()
    assert "| Method | Algorithm | Seeds |" in (out / "sample_efficiency.md").read_text()
    assert set(pd.read_csv(out / "sample_efficiency.csv")["algo"]) == {"ppo", "sac"}


def test_algorithm_comparison_adds_training_cost_to_the_evaluation_numbers(ppo_and_sac):
    out = ppo_and_sac / "out"
    make_tables.main([str(ppo_and_sac), "--out", str(out), "--reward-threshold", "-140", "--success-threshold", "0.5",
                      "--success-window", "2"])
    rows = pd.read_csv(out / "algorithms.csv")
    assert list(rows["algo"]) == ["ppo", "sac"] and set(rows["env"]) == {"plain"}
    sac = rows[rows["algo"] == "sac"].iloc[0]
    assert sac["success_rate"] == pytest.approx(3 / 5)
    # Wilson, z = 1.96: (0.6 + z^2/10) / (1 + z^2/5) -+ z sqrt(0.6 * 0.4 / 5 + z^2/100) / (1 + z^2/5)
    assert (sac["success_rate_ci_low"], sac["success_rate_ci_high"]) == pytest.approx((0.2307, 0.8824), abs=1e-4)
    assert sac["mean_final_x_m"] == pytest.approx(7.5) and sac["mean_goal_time_s"] == pytest.approx(27.5)
    # rolling reached_goal rate over 2 episodes first reaches 0.5 at 2000 steps / 20 s (seed 0), 3000 / 45 s (seed 1)
    assert sac["success_per_seed"] == "2000;3000" and sac["success_seeds_reached"] == 2
    assert sac["success_timesteps"] == pytest.approx(2500) and sac["success_wall_clock_s"] == pytest.approx(32.5)
    assert sac["steps_per_s"] == pytest.approx((4000 / 40 + 6000 / 30) / 2)
    # ep_rew_mean first reaches -140 at 2500 steps (seed 0; the episode ending there, at 3000, has t = 30 s);
    # seed 1 peaks at -145 and never does
    assert sac["reward_per_seed"] == "2500;never" and sac["reward_seeds_reached"] == 1
    assert sac["reward_timesteps"] == pytest.approx(2500) and sac["reward_wall_clock_s"] == pytest.approx(30.0)
    markdown = (out / "algorithms.md").read_text()
    assert "| table_4_3 | plain | SAC+CPG+mod | SAC | deterministic, best model | 0, 1 | 5 | 60% (3/5)" in markdown
    assert "| ep_rew_mean >= -140: seeds | timesteps | wall-clock [s] | First training success: seeds |" in markdown
    assert "| 1/2 | 2,500 | 30 | 2/2 | 2,500 | 32 | 150 |" in markdown  # 32.5 s rounds half to even
    # the verdict: fixture PPO 0/6 at 0.00 m after 1,024 steps in 5.6 s (meta.json), so it compares final poses
    assert "SAC 60 % of 5 (deterministic), 7.50 m, after 5,000 steps / 35 s" in markdown
    assert "the farthest other algorithm, SAC, ends farther than PPO with 4.88x its steps and 6.25x its wall-clock" \
        in markdown


def _verdict_input(algo: str, config: str, policy: str, success: float, final_x: float, steps: float,
                   seconds: float) -> dict:
    """One algorithms.csv row with only what the verdict reads."""
    return {"table": "table_4_3", "env": "plain", "method": "cpg_mod", "algo": algo, "config": config,
            "label": f"{algo.upper()}+CPG+mod ({config})", "policy": policy, "seeds": "0, 1", "trials": 100,
            "successes": round(100 * success), "success_rate": success, "mean_final_x_m": final_x,
            "train_timesteps": steps, "train_seconds": seconds}


def test_the_verdict_names_the_algorithm_reaching_ppos_rate_in_the_fewest_steps_and_seconds():
    rows = [_verdict_input("ppo", "energy_plain", "stochastic", 0.97, 9.9, 3e6, 4000.0),  # not the table's own run
            _verdict_input("ppo", "table_4_3", "deterministic", 0.29, 3.6, 3e6, 4215.0),
            _verdict_input("ppo", "table_4_3", "stochastic", 0.40, 4.7, 3e6, 4215.0),
            _verdict_input("sac", "offpolicy", "deterministic", 0.45, 5.0, 1e6, 5586.0),
            _verdict_input("sac", "offpolicy", "stochastic", 0.10, 2.0, 1e6, 5586.0),
            _verdict_input("td3", "offpolicy", "deterministic", 0.40, 4.0, 2e6, 2964.0)]
    verdicts = algorithms.verdict_rows(rows)
    assert [(v["algo"], v["policy"], v["reaches_ppo_rate"]) for v in verdicts] == [
        ("sac", "deterministic", True), ("td3", "deterministic", True)]  # 40 % reaches 40 %
    assert {v["ppo_success_rate"] for v in verdicts} == {0.40}  # table_4_3's best, not energy_plain's 97 %
    text = algorithms.verdicts_markdown(verdicts)
    assert "PPO+CPG+mod (table_4_3), stochastic: 40 % of 100 trials, 4.70 m, after 3,000,000 steps / 4,215 s" in text
    assert "fewest steps: SAC (at most 1,000,000); in the least wall-clock: TD3 (at most 2,964 s)." in text
    rows[3]["success_rate"] = rows[5]["success_rate"] = 0.39
    assert "No other algorithm reaches PPO's success rate" in algorithms.verdicts_markdown(algorithms.verdict_rows(rows))
    assert algorithms.verdict_rows([r for r in rows if r["algo"] != "ppo"]) == []  # nothing to compare against


def test_algorithm_figure_draws_each_algorithm_of_a_table_and_method(ppo_and_sac, tmp_path, capsys):
    made = make_figures.make_figures([ppo_and_sac], tmp_path / "out", only=["fig_algorithms"])
    assert made["fig_algorithms"].stat().st_size > 5000
    groups = [g for g in group_runs(load_runs([ppo_and_sac]), training_only=True)["table_4_3"]]
    assert sorted(g.algo for g in groups) == ["ppo", "sac"]
    # the wall-clock panel's curve: the mean reward of the last 100 episodes against monitor t in hours
    clock = make_figures._rolling_reward_over_time(next(g for g in groups if g.algo == "sac").runs[0])
    assert clock["hours"].tolist() == pytest.approx([10 / 3600, 20 / 3600, 30 / 3600])
    assert clock["reward"].tolist() == pytest.approx([1.0, 1.0, 1.0])
    make_figures.make_figures([RUNS], tmp_path / "ppo_only", only=["fig_algorithms"])
    assert "experiment=offpolicy" in capsys.readouterr().err


def test_only_ppo_runs_write_no_algorithm_table(tmp_path):
    make_tables.main([str(RUNS), "--out", str(tmp_path), *FIXTURE_ARGS])
    assert not (tmp_path / "algorithms.md").exists()
    assert "algo" not in pd.read_csv(tmp_path / "table_4_3.csv").columns


def test_off_policy_hyperparameters_split_rows_and_ppos_unread_algo_keys_do_not(ppo_and_sac):
    _edit_config(ppo_and_sac / "sac" / "seed=1", "algo.learning_rate", 0.0003)
    _edit_config(ppo_and_sac / "ppo" / "seed=1", "algo.learning_rate", 0.0003)  # PPO reads ppo.*, not algo.*
    groups = group_runs(load_runs([ppo_and_sac]))["table_4_3"]
    assert [(g.label, len(g.runs)) for g in groups] == [
        ("PPO+CPG+mod", 2), ("SAC+CPG+mod (algo.learning_rate=0.0003)", 1),
        ("SAC+CPG+mod (algo.learning_rate=0.00073)", 1)]


# ------------------------------------------------------------------------------------------
# Falls by terrain (slope reproduction)


def _trace(xs, kinds, dt_s: float = 0.002) -> pd.DataFrame:
    return pd.DataFrame({"t_s": [dt_s * (i + 1) for i in range(len(xs))], "x_m": xs, "terrain": kinds})


def _walk(x_end: float, ramp=(2.0, 4.0), step: float = 0.01) -> pd.DataFrame:
    """A trace walking from x = 0 to ``x_end`` over flat ground with one ramp on ``ramp``."""
    xs = [round(step * i, 6) for i in range(int(round(x_end / step)) + 1)]
    return _trace(xs, ["ramp" if ramp[0] <= x < ramp[1] else "flat" for x in xs])


def test_trace_changes_are_the_terrain_changes_the_walk_crossed():
    changes = falls.trace_changes(_walk(5.0))
    assert [(c.lower, c.upper) for c in changes] == [("flat", "ramp"), ("ramp", "flat")]
    assert [c.x_m for c in changes] == pytest.approx([1.995, 3.995])
    back = _trace([2.05, 2.01, 1.99, 1.95], ["ramp", "ramp", "flat", "flat"])  # walking backwards off a ramp
    assert [(c.x_m, c.lower, c.upper) for c in falls.trace_changes(back)] == [(pytest.approx(2.0), "flat", "ramp")]


@pytest.mark.parametrize("x_m, place", [
    (1.0, "start pad"), (1.7, "ramp start"), (2.3, "ramp start"), (3.0, "ramp middle"),
    (3.6, "ramp end"), (4.4, "ramp end"), (4.8, "platform"),
])
def test_failed_trial_is_placed_by_the_nearest_terrain_change(x_m, place):
    assert falls.place_of(x_m, falls.trace_changes(_walk(5.0))) == place


def test_fall_margin_is_a_parameter_and_a_trace_that_stops_on_a_ramp_has_no_ramp_end():
    stopped = falls.trace_changes(_walk(3.8))  # fell on the ramp, 0.2 m before its end: the trace never saw it
    assert falls.place_of(3.8, stopped) == "ramp middle"
    assert falls.place_of(2.3, stopped, margin_m=0.2) == "ramp middle"
    assert falls.place_of(2.3, stopped, margin_m=0.4) == "ramp start"


def test_regenerated_slope_path_is_the_one_the_evaluation_env_walked():
    from gaitlab.config import load_config
    from gaitlab.envs.locomotion import LocomotionEnv

    # randomised ramp pitches: other pitches, the same segment lengths
    cfg = load_config(["env=slope", "env.vision=false", "method=cpg", "env.randomize.ramp_pitch_deg=[1.0,2.0]"])
    saved_terrain = dataclasses.asdict(cfg.env.terrain)
    env = LocomotionEnv(cfg, evaluation=True)
    try:
        for seed in (1_000_000, 1_000_007):
            env.reset(seed=seed)
            regenerated = falls.regenerated_path(saved_terrain, seed)
            assert falls.path_changes(env.segments) == falls.path_changes(regenerated)
            assert 1.0 <= env.segments[1].pitch_deg <= 2.0 and 5.0 <= regenerated[1].pitch_deg <= 10.0
            assert len(falls.path_changes(regenerated)) >= 4
    finally:
        env.close()


def test_golden_falls_table_places_every_failed_trial_on_a_path_its_trace_confirms():
    rows = pd.read_csv(EXPECTED / "falls_by_terrain.csv")
    assert set(rows["table"]) == {"table_4_5", "table_4_7"}
    places = ["start_pad", "ramp_start", "ramp_middle", "ramp_end", "platform"]
    assert (rows[places].sum(axis=1) == rows["failed"]).all() and (rows["unplaced"] == 0).all()
    assert rows["traces_checked"].sum() == 2 and rows["traces_disagreeing"].sum() == 0  # the two cpg_mod traces
    # plain PPO+CPG ends 0.025-0.034 m out, on the first 3 cm ramp [0.005, 0.035) within 1 cm of its end
    assert (rows.loc[rows["method"] == "cpg", "ramp_end"] == rows.loc[rows["method"] == "cpg", "failed"]).all()


def test_a_trial_that_ends_past_the_corridor_without_falling_left_the_path(tmp_path):
    run_dir = _copy_run("table_4_7/slope-cpg/seed=0", tmp_path / "table_4_7" / "slope-cpg" / "seed=0")
    (run_dir / "eval" / "trials.csv").write_text(TRIALS_HEADER + "0,1000000,6.2,-1.0003,False,,False,17.4,1,1.0\n"
                                                                 "1,1000001,3.1,1.2,False,,True,9.0,1,1.0\n"  # fell over the edge
                                                                 "2,1000002,2.5,0.4,False,,False,40.0,1,1.0\n"  # ran out of time
                                                                 "3,1000003,10.0,0.99,True,30.0,False,30.0,1,1.0\n")
    _edit_config(run_dir, "env.corridor_half_width_m", 1.0)
    (run,) = [r for r in load_runs([tmp_path]) if r.evaluation is None]
    assert falls.corridor_of(run) == 1.0
    assert falls.run_places(run).off_path == 1
    _edit_config(run_dir, "eval.ignore_corridor", True)  # the trials ran without a corridor: none left by it
    (run,) = [r for r in load_runs([tmp_path]) if r.evaluation is None]
    assert falls.corridor_of(run) is None and falls.run_places(run).off_path == 0


def test_a_trace_that_disagrees_with_the_regenerated_path_places_only_its_own_trial(tmp_path):
    run = _copy_run("table_4_5/slope-cpg_mod/seed=0", tmp_path / "slope-cpg_mod" / "seed=0")
    trace = _walk(4.3)  # a 2-4 m ramp: not the fixture's 3 cm segments
    trace.to_csv(run / "eval" / "trace.csv", index=False)
    last_t = float(trace["t_s"].iloc[-1])
    _write(run / "eval" / "trials.csv", TRIALS_HEADER + f"0,1000000,1.0,0.0,False,,True,1.0,1.0,1.0\n"
                                                        f"1,1000001,4.3,0.0,False,,True,{last_t},1.0,1.0\n"
                                                        f"2,1000002,10.0,0.0,True,30.0,False,30.0,1.0,1.0\n")
    [loaded] = load_runs([tmp_path])
    placed = falls.run_places(loaded)
    assert (placed.trials, placed.places, placed.fell, placed.checked) == (3, ["unplaced", "ramp end"], 2, False)


def test_slope_gait_figures_take_a_successful_trial_from_any_table(tmp_path):
    """Figures 4.7/4.8 prefer Table 4.5's runs, but not a failed one over Table 4.7's success."""
    for table in ("table_4_5", "table_4_7"):
        _copy_run(f"{table}/slope-cpg_mod/seed=0", tmp_path / table / "slope-cpg_mod" / "seed=0")
    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    run, _, success = make_figures.best_trace(groups, ("table_4_5", "table_4_7"))
    assert table_of(run) == "table_4_5" and not success  # both failed: the first table's
    trials_csv = tmp_path / "table_4_7" / "slope-cpg_mod" / "seed=0" / "eval" / "trials.csv"
    trials = pd.read_csv(trials_csv)
    trials.loc[1, ["reached_goal", "goal_time_s"]] = [True, 0.2]
    trials.to_csv(trials_csv, index=False)
    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    run, _, success = make_figures.best_trace(groups, ("table_4_5", "table_4_7"))
    assert table_of(run) == "table_4_7" and success


def test_slope_gait_figures_show_a_successful_ppo_cpg_trial_only_when_no_ppo_cpg_mod_trial_succeeded(tmp_path):
    """The thesis draws Figures 4.7/4.8 from a successful PPO+CPG+mod trial; PPO+CPG stands in only with a success."""
    mod = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "table_4_7" / "slope-cpg_mod" / "seed=0")
    plain = _copy_run("table_4_7/slope-cpg/seed=0", tmp_path / "table_4_7" / "slope-cpg" / "seed=0")
    shutil.copy(mod / "eval" / "trace.csv", plain / "eval" / "trace.csv")  # the fixture keeps cpg_mod's trace only

    def chosen() -> tuple[str, bool]:
        groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
        run, _, success = make_figures.best_trace(groups, ("table_4_5", "table_4_7"))
        return str(run.get("method.name")), success

    def succeed(run_dir: Path) -> None:
        trials = pd.read_csv(run_dir / "eval" / "trials.csv")
        trials["reached_goal"] = False
        trials.loc[0, ["reached_goal", "goal_time_s"]] = [True, 0.2]
        trials.to_csv(run_dir / "eval" / "trials.csv", index=False)

    for run_dir in (mod, plain):
        trials = pd.read_csv(run_dir / "eval" / "trials.csv")
        trials.assign(reached_goal=False).to_csv(run_dir / "eval" / "trials.csv", index=False)
    assert chosen() == ("cpg_mod", False)  # nobody succeeded: PPO+CPG+mod's longest trial
    succeed(plain)
    assert chosen() == ("cpg", True)
    succeed(mod)
    assert chosen() == ("cpg_mod", True)
    made = make_figures.make_figures([tmp_path], tmp_path / "figures", only=["fig_4_7", "fig_4_8"])
    assert all(path is not None and path.stat().st_size > 0 for path in made.values())


def test_seed_level_fisher_p_matches_the_hypergeometric_tail():
    # 3 of 3 seeds learn against 0 of 5: only this table is as extreme, P = 1 / C(8, 3)
    assert ablation.seeds_fisher_p(3, 3, 0, 5) == pytest.approx(1 / 56)
    # 2 of 3 against 0 of 5: P(X = 2) = C(3, 2) C(5, 0) / C(8, 2) = 3/28; X = 0, 1 are likelier
    assert ablation.seeds_fisher_p(2, 3, 0, 5) == pytest.approx(3 / 28)
    assert ablation.seeds_fisher_p(1, 1, 2, 2) == pytest.approx(1.0)
    # ranks: 3 seeds all above 2 others is 1 of the C(5, 2) = 10 orderings, 2 of 10 two-sided
    assert ablation.seeds_rank_p([3.0, 4.0, 5.0], [1.0, 2.0]) == pytest.approx(0.2)
    assert ablation.seeds_rank_p([math.nan, 3.0], [1.0]) == pytest.approx(1.0)  # a seed without episodes is left out
    assert math.isnan(ablation.seeds_rank_p([math.nan], [1.0]))
    assert [formatting.fmt_p(v) for v in (0.4545, 0.01, 0.004079, math.nan)] == ["0.45", "0.01", "0.004", "—"]
    rows = pd.read_csv(EXPECTED / "ablation_cpg.csv")
    assert rows.loc[rows["variant"] == "default", "reward_seeds_fisher_p_vs_default"].isna().all()
    assert (rows.loc[rows["variant"] == "mapping_affine", "reward_seeds_fisher_p_vs_default"] == 1.0).all()


# ------------------------------------------------------------------------------------------
# Table 3.2 with the latent probe (what the VAE's latent says about the path ahead)


def _probe_file(run: Path, accuracy: float, majority: float, pose_r2: tuple[float, float] | None = None) -> None:
    ahead = {"positive_fraction": majority, "majority_rate": majority, "latent_accuracy": accuracy,
             "pixels_16x16_accuracy": 0.9}
    probe = {"checkpoint": str(run / "encoder.pt"), "data_dir": "data/vae_probe_seed1", "labels": {"ramp_ahead": ahead}}
    if pose_r2 is not None:  # written by task=probe from the pose probe on
        probe["pose"] = {name: {"latent_r2": r2} for name, r2 in zip(("base_y_m", "yaw_deg"), pose_r2)}
    (run / "probe-vae_probe_seed1.json").write_text(json.dumps(probe))


def test_table_3_2_gains_the_latent_probe_of_the_rows_that_were_probed(tmp_path):
    root = tmp_path / "runs"
    shutil.copytree(RUNS / "table_3_2", root / "table_3_2")
    _probe_file(root / "table_3_2" / "table_3_2_row3" / "seed=0", 0.90, 0.594)
    _probe_file(root / "table_3_2" / "table_3_2_row3" / "seed=1", 0.80, 0.594)
    make_tables.main([str(root), "--out", str(tmp_path / "out"), *FIXTURE_ARGS])
    rows = pd.read_csv(tmp_path / "out" / "table_3_2.csv").set_index("row")
    assert rows.loc["table_3_2_row3", "probe_seeds"] == 2
    assert rows.loc["table_3_2_row3", "probe_ramp_ahead_accuracy"] == pytest.approx(0.85)  # mean over seeds
    assert rows.loc["table_3_2_row3", "probe_data_dirs"] == "vae_probe_seed1"
    assert rows.loc["table_3_2_row4", "probe_seeds"] == 0
    markdown = (tmp_path / "out" / "table_3_2.md").read_text()
    assert "| Best epoch | Latent probe: ramp 1 m ahead (majority class) |" in markdown
    assert "| 85.0 % (59.4 %) |" in markdown and "| not run |" in markdown
    assert "R²" not in markdown  # probe files from before the pose probe: no pose column
    # without any probe the column is left out (the golden table above)
    assert "Latent probe" not in (EXPECTED / "table_3_2.md").read_text()
    _probe_file(root / "table_3_2" / "table_3_2_row3" / "seed=0", 0.90, 0.594, pose_r2=(0.40, 0.50))
    _probe_file(root / "table_3_2" / "table_3_2_row3" / "seed=1", 0.80, 0.594, pose_r2=(0.60, 0.70))
    make_tables.main([str(root), "--out", str(tmp_path / "out"), *FIXTURE_ARGS])
    rows = pd.read_csv(tmp_path / "out" / "table_3_2.csv").set_index("row")
    assert rows.loc["table_3_2_row3", "probe_base_y_m_r2"] == pytest.approx(0.5)  # mean over the seeds
    assert rows.loc["table_3_2_row3", "probe_yaw_deg_r2"] == pytest.approx(0.6)
    markdown = (tmp_path / "out" / "table_3_2.md").read_text()
    assert "| Latent probe R²: lateral offset / heading |" in markdown and "| 0.50 / 0.60 |" in markdown


def _slope_copy(target: Path, edits: dict, monitor: str, timesteps: int) -> Path:
    """Table 4.7's fixture run relabelled by ``edits`` (dotted config keys), with hand-written
    training episodes and trained timesteps."""
    run = _copy_run("table_4_7/slope-cpg_mod/seed=0", target)
    for dotted, value in edits.items():
        _edit_config(run, dotted, value)
    _write(run / "train" / "monitor.csv", MONITOR_HEADER + monitor)
    meta = json.loads((run / "meta.json").read_text())
    (run / "meta.json").write_text(json.dumps({**meta, "timesteps_done": timesteps}))
    return run


@pytest.fixture
def slope_screen_runs(tmp_path: Path) -> Path:
    """A screen row (budget 4,000) beside code_env_slope's and Table 4.7's longer runs of its seed."""
    bundle = {"experiment_name": "ablation_slope", "variant": "code_env_slope", "env.start_pose": "stand",
              "env.time_limit_terminal": True}
    _slope_copy(tmp_path / "table_4_7" / "slope-cpg_mod" / "seed=0", {"env.start_pose": "pattern"},
                "1,100,1.0,1000,0.5,False,True\n2,100,2.0,3000,1.0,False,False\n3,100,3.0,3500,2.0,False,True\n"
                "9,100,4.0,6000,9.0,False,False\n", timesteps=10_000)
    _slope_copy(tmp_path / "ablation_slope" / "code_env_slope" / "slope-cpg_mod" / "seed=0", bundle,
                "4,100,1.0,1500,0.2,False,True\n5,100,2.0,2500,4.0,False,False\n6,100,3.0,3900,10.5,True,False\n"
                "7,100,4.0,4100,0.1,False,True\n", timesteps=10_000)
    _slope_copy(tmp_path / "ablation_slope_screen" / "code_env_slope_minus_stand" / "slope-cpg_mod" / "seed=0",
                {**bundle, "experiment_name": "ablation_slope_screen", "variant": "code_env_slope_minus_stand",
                 "env.start_pose": "pattern", "train.total_timesteps": 4000},
                "8,100,1.0,2100,3.0,False,True\n10,100,2.0,3999,2.0,False,False\n", timesteps=4000)
    return tmp_path


def test_slope_screen_rows_sit_between_the_bundle_and_gaitlabs_run_cut_to_the_screens_budget(slope_screen_runs):
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    assert [r["row"] for r in rows] == ["all five switches (code_env_slope)", "none (gaitlab's slope defaults, Table 4.7)",
                                        "code_env_slope_minus_stand"]
    bundle, gaitlab, row = rows
    # episodes ending in (2000, 4000]: bundle 4.0 and 10.5 m; gaitlab 1.0 and 2.0 m (6,000 is past the budget)
    assert (bundle["episodes"], bundle["mean_final_x_m"], bundle["reached_goal_share"]) == (2, 7.25, 0.5)
    assert (gaitlab["episodes"], gaitlab["mean_final_x_m"], gaitlab["fell_share"]) == (2, 1.5, 0.5)
    assert (row["episodes"], row["mean_final_x_m"], row["max_final_x_m"], row["mean_return"]) == (2, 2.5, 3.0, 9.0)
    assert row["kept"] == pytest.approx((2.5 - 1.5) / (7.25 - 1.5)) and (bundle["kept"], gaitlab["kept"]) == (1.0, 0.0)
    assert row["restores"] == "env.start_pose=pattern"  # the one switch put back; the budget is not a difference
    assert row["eval_trials"] > 0 and bundle["eval_trials"] == 0  # references were evaluated at another budget
    markdown = slope_screen.screen_markdown(rows)
    assert "| code_env_slope_minus_stand | env.start_pose=pattern | 0 | 2 | 2.50 | 0.17 | 3.00 | 0 % | 50 % | 9 |" in markdown
    with pytest.raises(ValueError, match="window"):
        slope_screen.screen_rows([], window=0)


def test_slope_screen_is_a_table_and_a_figure_and_a_missing_gap_gives_no_kept_share(slope_screen_runs, tmp_path):
    out = tmp_path / "out"
    make_tables.main([str(slope_screen_runs), "--out", str(out)])
    assert list(pd.read_csv(out / "slope_screen.csv")["row"])[-1] == "code_env_slope_minus_stand"
    made = make_figures.make_figures([slope_screen_runs], out, only=["fig_slope_screen", "fig_slope_screen_standing"])
    assert made["fig_slope_screen"].stat().st_size > 5000 and made["fig_slope_screen_standing"].stat().st_size > 5000
    curves = {c["role"]: c for c in slope_screen.screen_curves(load_runs([slope_screen_runs]), bucket_steps=2000)}
    assert curves["bundle"]["curve"]["mean_final_x_m"].tolist() == [0.2, 7.25]  # 4,100 is past the budget
    assert curves["gaitlab"]["curve"]["from_timesteps"].tolist() == [0, 2000]
    assert (curves["row"]["label"], curves["row"]["seed"]) == ("code_env_slope_minus_stand", 0)
    assert math.isnan(slope_screen.kept_share(2.0, 1.0, 1.0)) and math.isnan(slope_screen.kept_share(2.0, 1.0, 3.0))


def test_a_screen_row_says_how_long_it_replays_the_bundle_s_run_of_its_seed(slope_screen_runs):
    late = {"experiment_name": "ablation_slope_screen", "variant": "code_env_slope_minus_time_limit_terminal",
            "env.start_pose": "stand", "env.time_limit_terminal": False, "train.total_timesteps": 4000}
    # the bundle's first two episodes (100 steps, 0.2 m; 100 steps, 4.0 m), then a time-limit episode of its own
    _slope_copy(slope_screen_runs / "ablation_slope_screen" / late["variant"] / "slope-cpg_mod" / "seed=0", late,
                "4,100,1.0,1500,0.2,False,True\n5,100,2.0,2500,4.0,False,False\n6,100,3.0,3950,4.2,False,False\n",
                timesteps=4000)
    rows = {r["row"]: r for r in slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)}
    assert rows[late["variant"]]["replays_bundle_until"] == 2500
    assert rows["code_env_slope_minus_stand"]["replays_bundle_until"] == 0  # its first episode ends at 3.0 m, not 0.2
    assert math.isnan(rows["all five switches (code_env_slope)"]["replays_bundle_until"])
    markdown = slope_screen.screen_markdown(list(rows.values()))
    assert "| env.time_limit_terminal=false | 0 | 2 | 4.10 |" in markdown and markdown.count("| 2,500 |") == 1
    summary = {r["row"]: r for r in slope_screen.seed_summary(list(rows.values()))}
    assert summary[late["variant"]]["replaying_seeds"] == 1 and summary["code_env_slope_minus_stand"]["replaying_seeds"] == 0


def test_the_screen_history_says_window_by_window_how_training_episodes_ended(slope_screen_runs, tmp_path):
    # the fixture's runs: 0.2-s episodes at 500 Hz, 4 physics steps per action: a 100-step episode lasted the limit (25)
    row = slope_screen_runs / "ablation_slope_screen" / "code_env_slope_minus_stand" / "slope-cpg_mod" / "seed=0"
    _edit_config(row, "env.time_limit_s", 2.0)  # 250 steps: its second episode (100 steps, 2.0 m) ended otherwise
    history = slope_screen.screen_history(load_runs([slope_screen_runs]), window=2000)
    assert [(r["row"], r["from_timesteps"]) for r in history][::2] == [
        ("all five switches (code_env_slope)", 0), ("none (gaitlab's slope defaults, Table 4.7)", 0),
        ("code_env_slope_minus_stand", 0)]
    bundle_late = history[1]  # (2000, 4000]: 4.0 m (lasted the limit) and 10.5 m (goal); 4,100 is past the budget
    assert (bundle_late["episodes"], bundle_late["mean_final_x_m"], bundle_late["goal_share"],
            bundle_late["time_limit_share"], bundle_late["time_limit_mean_final_x_m"]) == (2, 7.25, 0.5, 0.5, 4.0)
    early, late = history[4:]
    assert early["episodes"] == 0 and math.isnan(early["fell_share"])  # no episode ended in its first 2,000 steps
    assert (late["fell_share"], late["other_share"], late["time_limit_share"]) == (0.5, 0.5, 0.0)
    out = tmp_path / "out"
    make_tables.main([str(slope_screen_runs), "--out", str(out)])
    markdown = (out / "slope_screen_history.md").read_text()  # 250,000-step windows: the 4,000-step budget is one
    assert "| all five switches (code_env_slope) | 0 | 0–4,000 | 3 | 4.90 | 10.50 | 33 % | 33 % (4.00 m) | 33 % | 0 % |" in markdown
    assert "| code_env_slope_minus_stand | 0 | 0–4,000 | 2 | 2.50 | 3.00 | 50 % | 0 % | 0 % | 50 % |" in markdown
    assert len(pd.read_csv(out / "slope_screen_history.csv")) == 3
    with pytest.raises(ValueError, match="window"):
        slope_screen.screen_history([], window=0)
    # stood: some window with >= 10 % of its episodes lasting the limit (the bundle's 50 %, Table 4.7's 1.0-m one)
    standing = slope_screen.stood(history)
    assert standing == {("all five switches (code_env_slope)", 0): True, ("code_env_slope_minus_stand", 0): False,
                        ("none (gaitlab's slope defaults, Table 4.7)", 0): True}
    assert not any(slope_screen.stood(history, time_limit_share=0.6).values())
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    summary = {r["row"]: r for r in slope_screen.seed_summary(rows, history=history)}
    assert (summary["code_env_slope_minus_stand"]["stood"], summary["all five switches (code_env_slope)"]["stood"]) == (0, 1)
    assert summary["code_env_slope_minus_stand"]["stood_fisher_p_vs_bundle"] == pytest.approx(1.0)  # 0/1 against 1/1
    assert "| Stood | Fisher p (stood) |" in slope_screen.seed_summary_markdown(list(summary.values()))
    assert summary["code_env_slope_minus_stand"]["rank_p_vs_bundle"] == pytest.approx(1.0)  # one seed against one
    assert math.isnan(summary["all five switches (code_env_slope)"]["rank_p_vs_bundle"])
    assert "Stood" not in slope_screen.seed_summary_markdown(slope_screen.seed_summary(rows))  # no history given


def test_the_time_limit_in_monitor_steps_follows_the_policy_rate(slope_screen_runs):
    run = slope_screen_runs / "ablation_slope_screen" / "code_env_slope_minus_stand" / "slope-cpg_mod" / "seed=0"
    _edit_config(run, "env.time_limit_s", 20.0)
    _edit_config(run, "control.action_repeat", 1)
    assert slope_screen.time_limit_steps(load_runs([run])[0]) == 10_000  # 20 s at 500 Hz, one step per action
    _edit_config(run, "control.action_repeat", 4)
    assert slope_screen.time_limit_steps(load_runs([run])[0]) == 2_500
    episodes = pd.DataFrame({"l": [2_500, 2_500, 2_500, 900], "fell": [False, True, False, False],
                             "reached_goal": [False, False, True, False]})
    assert slope_screen.episode_ends(episodes, 2_500).tolist() == ["time_limit", "fell", "goal", "other"]


def test_the_blind_bundle_s_long_run_stands_in_for_its_screen_row_cut_to_the_budget(slope_screen_runs):
    _edit_config(slope_screen_runs / "ablation_slope" / "code_env_slope" / "slope-cpg_mod" / "seed=0", "env.vision", True)
    bundle = {"experiment_name": "vision_ablation_code_env", "variant": "code_env_slope", "env.start_pose": "stand",
              "env.time_limit_terminal": True, "env.vision": False}
    _slope_copy(slope_screen_runs / "vision_ablation_code_env" / "slope-cpg_mod" / "seed=0", bundle,
                "1,100,1.0,1000,0.1,False,True\n2,100,2.0,2500,0.3,False,True\n3,100,3.0,3900,0.6,False,False\n"
                "4,100,4.0,8000,9.0,False,False\n", timesteps=10_000)
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    assert [r["row"] for r in rows][2:] == ["code_env_slope_blind", "code_env_slope_minus_stand"]
    blind = rows[2]
    # episodes ending in (2000, 4000]: 0.3 m (fell) and 0.6 m; the 9 m one at 8,000 is past the screen's budget
    assert (blind["episodes"], blind["mean_final_x_m"], blind["fell_share"]) == (2, pytest.approx(0.45), 0.5)
    assert blind["restores"] == "env.vision=false" and blind["eval_trials"] == 0  # evaluated at 10,000, not here
    assert blind["run"] == "vision_ablation_code_env/slope-cpg_mod/seed=0"
    summary = {r["row"]: r for r in slope_screen.seed_summary(rows)}
    assert (summary["code_env_slope_blind"]["escaped"], summary["code_env_slope_blind"]["n_seeds"]) == (0, 1)
    curves = [c for c in slope_screen.screen_curves(load_runs([slope_screen_runs]), bucket_steps=2000)
              if c["label"] == "code_env_slope_blind"]
    assert len(curves) == 1 and curves[0]["curve"]["mean_final_x_m"].tolist() == pytest.approx([0.1, 0.45])


def _screen_seed_1(root: Path) -> None:
    """Seed 1 of the screen with no long runs: its own code_env_slope row (one episode, 6 m, standing)
    and a minus_stand row (one episode, 1.5 m, fell), both ending at 3,000 of a 4,000-step budget."""
    screen = root / "ablation_slope_screen"
    own = {"experiment_name": "ablation_slope_screen", "train.total_timesteps": 4000, "seed": 1}
    _slope_copy(screen / "code_env_slope" / "slope-cpg_mod" / "seed=1", {**own, "variant": "code_env_slope",
                "env.start_pose": "stand"}, "1,100,1.0,3000,6.0,False,False\n", timesteps=4000)
    _slope_copy(screen / "code_env_slope_minus_stand" / "slope-cpg_mod" / "seed=1", {**own,
                "variant": "code_env_slope_minus_stand", "env.start_pose": "pattern"},
                "1,100,1.0,3000,1.5,False,True\n", timesteps=4000)


def test_a_seed_without_long_runs_takes_the_screens_own_code_env_slope_row_as_its_bundle(slope_screen_runs):
    _screen_seed_1(slope_screen_runs)
    rows = [r for r in slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000) if r["seed"] == 1]
    assert [r["row"] for r in rows] == ["all five switches (code_env_slope)", "code_env_slope_minus_stand"]
    assert rows[0]["run"] == "ablation_slope_screen/code_env_slope/slope-cpg_mod/seed=1"
    assert rows[0]["eval_trials"] > 0  # a reference trained in the screen was evaluated at its budget
    assert rows[1]["restores"] == "env.start_pose=pattern" and rows[1]["mean_final_x_m"] == 1.5
    assert math.isnan(rows[1]["kept"])  # no run of gaitlab's defaults for seed 1: nothing to place it against


def test_the_screens_default_row_with_other_ppo_values_is_a_row_not_gaitlabs_reference(slope_screen_runs):
    _screen_seed_1(slope_screen_runs)
    screen = slope_screen_runs / "ablation_slope_screen"
    own = {"experiment_name": "ablation_slope_screen", "train.total_timesteps": 4000, "seed": 1,
           "env.start_pose": "pattern"}
    _slope_copy(screen / "default" / "slope-cpg_mod" / "seed=1", {**own, "variant": "default", "ppo.n_steps": 65536},
                "1,100,1.0,3000,0.2,False,True\n", timesteps=4000)
    rows = {r["row"]: r for r in slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
            if r["seed"] == 1}
    default = rows["default (gaitlab's slope env with Table 4.4's PPO values)"]
    assert "ppo.n_steps=65536" in default["restores"] and slope_screen.ROLES["gaitlab"] not in rows
    assert math.isnan(rows["code_env_slope_minus_stand"]["kept"])  # no reference of gaitlab's setup on seed 1
    _slope_copy(screen / "gaitlab_env_slope" / "slope-cpg_mod" / "seed=1", {**own, "variant": "gaitlab_env_slope"},
                "1,100,1.0,3000,0.5,False,True\n", timesteps=4000)
    rows = {r["row"]: r for r in slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
            if r["seed"] == 1}
    assert rows[slope_screen.ROLES["gaitlab"]]["run"] == "ablation_slope_screen/gaitlab_env_slope/slope-cpg_mod/seed=1"
    assert rows["code_env_slope_minus_stand"]["kept"] == pytest.approx((1.5 - 0.5) / (6.0 - 0.5))
    # the row that differs from gaitlab's only in its PPO values is ranked against gaitlab's seeds 0 (1.5 m)
    # and 1 (0.5 m): its one seed (0.2 m) below both, 1 of C(3, 1) = 3 orderings, doubled
    summary = {r["row"]: r for r in slope_screen.seed_summary(
        slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000))}
    assert summary[default["row"]]["rank_p_vs_gaitlab"] == pytest.approx(2 / 3)


def test_a_gaitlab_reference_trained_with_other_ppo_values_than_the_bundle_is_rejected(slope_screen_runs):
    _screen_seed_1(slope_screen_runs)
    _edit_config(slope_screen_runs / "table_4_7" / "slope-cpg_mod" / "seed=0", "ppo.learning_rate", 0.0002)
    own = {"experiment_name": "ablation_slope_screen", "train.total_timesteps": 4000, "seed": 1,
           "variant": "gaitlab_env_slope", "env.start_pose": "pattern", "ppo.batch_size": 8192}
    _slope_copy(slope_screen_runs / "ablation_slope_screen" / "gaitlab_env_slope" / "slope-cpg_mod" / "seed=1", own,
                "1,100,1.0,3000,0.5,False,True\n", timesteps=4000)
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    assert slope_screen.ROLES["gaitlab"] not in {r["row"] for r in rows}
    assert all(math.isnan(r["kept"]) for r in rows if r["row"] == "code_env_slope_minus_stand")
    mismatched = next(r for r in rows if r["row"] == "gaitlab_env_slope")  # shown as a row of its own
    assert mismatched["seed"] == 1 and "ppo.batch_size=8192" in mismatched["restores"]


def _plan(path: Path, entries: list[dict]) -> Path:
    path.write_text(yaml.safe_dump(entries))
    return path


@pytest.fixture
def status_runs(tmp_path: Path) -> Path:
    """table_4_5's evaluated cpg_mod seed 0, an unfinished seed 1 with a checkpoint, and a longer
    copy of seed 0 filed outside the preset's directory."""
    root = tmp_path / "multirun"
    _copy_run("table_4_5/slope-cpg_mod/seed=0", root / "table_4_5" / "slope-cpg_mod" / "seed=0")
    unfinished = _copy_run("table_4_5/slope-cpg_mod/seed=0", root / "table_4_5" / "slope-cpg_mod" / "seed=1")
    (unfinished / "done").unlink()
    _edit_config(unfinished, "seed", 1)
    meta = json.loads((unfinished / "meta.json").read_text())
    meta.update(status="running", timesteps_done=None, total_timesteps=4096, mean_steps_per_s=100.0,
                evaluation=None, evaluations=None)
    (unfinished / "meta.json").write_text(json.dumps(meta))
    (unfinished / "checkpoints").mkdir()
    for name in ("model_2048_steps.zip", "vecnormalize_2048_steps.pkl", "model_1024_steps.zip",
                 "vecnormalize_1024_steps.pkl", "model_3072_steps.zip"):  # 3072 lacks its VecNormalize: incomplete
        (unfinished / "checkpoints" / name).write_bytes(b"")
    copy = _copy_run("table_4_5/slope-cpg_mod/seed=0", root / "budget_1e7" / "slope-cpg_mod" / "seed=0")
    meta = json.loads((copy / "meta.json").read_text())
    meta.update(timesteps_done=8192, total_timesteps=8192)
    (copy / "meta.json").write_text(json.dumps(meta))
    return root


def test_run_status_shows_each_planned_run_evaluated_resumable_or_not_started(status_runs, tmp_path):
    from analysis import run_status

    plan = _plan(tmp_path / "plan.yaml", [
        {"issue": 11, "title": "Table 4.5", "experiment": "table_4_5", "env": "slope", "method": ["cpg_mod", "cpg"],
         "seed": [0, 1]}])
    markdown, rows = run_status.build_status([status_runs], plan)
    by_cell = {(r["method"], r["seed"]): r for r in rows}
    assert list(by_cell) == [("cpg_mod", 0), ("cpg_mod", 1), ("cpg", 0), ("cpg", 1)]
    done = by_cell[("cpg_mod", 0)]
    # the preset's own directory wins over the longer copy under budget_1e7/
    assert (done["state"], done["run_dir"], done["timesteps"], done["hours_left"]) == (
        "evaluated", "table_4_5/slope-cpg_mod/seed=0", 1024, 0.0)
    assert done["evaluation"].startswith("deterministic ") and "/" in done["evaluation"]
    resumable = by_cell[("cpg_mod", 1)]
    speed = (134.6 + 100.0 + 134.6) / 3  # the blind slope PPO runs' mean steps/s (meta.json)
    assert resumable["state"] == "resumable at 2,048" and resumable["budget"] == 4096
    assert resumable["hours_left"] == pytest.approx((4096 - 2048) / speed / 3600)
    fresh = by_cell[("cpg", 0)]
    assert fresh["state"] == "not started" and fresh["budget"] == 5_000_000  # experiment=table_4_5's budget
    # the preset sees, the fixture's runs are blind: the slope PPO speed stands in, marked as an estimate
    assert fresh["hours_left"] == pytest.approx(5_000_000 / speed / 3600) and fresh["speed_estimated"]
    assert not resumable["speed_estimated"]
    assert fresh["training"] == "—"
    assert "issue 11: 1 of 4 evaluated" in markdown


def test_run_status_shows_how_a_runs_last_training_episodes_ended(status_runs):
    from analysis import run_status

    unfinished = status_runs / "table_4_5" / "slope-cpg_mod" / "seed=1"
    (unfinished / "train" / "monitor.csv").write_text(
        "r,l,t,timesteps,x_m,reached_goal,fell\n1,100,0.1,1000,0.5,False,True\n"
        "1,100,0.2,2000,1.5,False,True\n1,100,0.3,3000,10.0,True,False\n")
    # the episodes ending after 3,000 - 1,500 timesteps: the last two
    assert run_status.training_window(unfinished, window=1500) == {
        "episodes": 2, "mean_final_x_m": 5.75, "max_final_x_m": 10.0, "reached_goal_share": 0.5,
        "fell_share": 0.5, "mean_return": 1.0, "to_timesteps": 3000}
    state = run_status.read_run(unfinished)  # the default 250,000-step window holds all three
    assert run_status._training_text(state.training) == (
        "to 3,000: 3 episodes, 4.00 m (farthest 10.00), 67 % fell, 33 % at the goal")
    (unfinished / "train" / "monitor.csv").write_text("r,l,t,timesteps,x_m,reached_goal,fell\n")
    assert run_status.training_window(unfinished) is None  # started, no episode ended yet


def test_run_status_cli_writes_its_table_and_names_a_malformed_plan(status_runs, tmp_path, capsys):
    from analysis import run_status

    plan = _plan(tmp_path / "plan.yaml", [{"issue": 14, "title": "SAC", "experiment": "offpolicy", "env": "slope",
                                           "method": "cpg_mod", "algo": "sac", "seed": 0}])
    out = tmp_path / "out"
    assert run_status.main([str(status_runs), "--plan", str(plan), "--out", str(out)]) == 0
    table = pd.read_csv(out / "run_status.csv")
    assert table[["state", "budget"]].values.tolist() == [["not started", 1_000_000]]
    assert table["hours_left"].isna().all()  # no SAC run measured anywhere: no estimate
    assert "| 14 | SAC | cpg_mod | sac | 0 | not started |" in (out / "run_status.md").read_text()
    bad = _plan(tmp_path / "bad.yaml", [{"issue": 11, "title": "no seed", "experiment": "table_4_5", "env": "slope",
                                         "method": "cpg"}])
    with pytest.raises(SystemExit):
        run_status.main([str(status_runs), "--plan", str(bad), "--out", str(out)])
    assert "entry 1 (no seed): missing seed" in capsys.readouterr().err


def test_the_screen_counts_per_row_the_seeds_that_left_the_fall_basin_and_tests_them_against_the_bundle(
        slope_screen_runs, tmp_path):
    _screen_seed_1(slope_screen_runs)
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    summary = {r["row"]: r for r in slope_screen.seed_summary(rows)}
    bundle = summary["all five switches (code_env_slope)"]
    gaitlab = summary["none (gaitlab's slope defaults, Table 4.7)"]
    minus_stand = summary["code_env_slope_minus_stand"]
    # window (2000, 4000]: the bundle's seeds fell in 0 of 2 and 0 of 1 episodes; gaitlab's seed 0 in
    # 1 of 2 (half is not "fewer than half"); minus_stand's seed 0 in 1 of 2, seed 1 in 1 of 1
    assert (bundle["escaped"], bundle["n_seeds"], bundle["escaped_seeds"]) == (2, 2, "0, 1")
    assert (gaitlab["escaped"], gaitlab["n_seeds"]) == (0, 1) and (minus_stand["escaped"], minus_stand["seeds"]) == (0, "0, 1")
    assert math.isnan(bundle["fisher_p_vs_bundle"])
    # Fisher exact, [[0, 2], [2, 0]] and [[0, 1], [2, 0]]: each table's one more extreme arrangement is itself
    assert minus_stand["fisher_p_vs_bundle"] == pytest.approx(1 / 3)
    assert gaitlab["fisher_p_vs_bundle"] == pytest.approx(1 / 3)
    assert minus_stand["mean_final_x_m"] == pytest.approx((2.5 + 1.5) / 2)
    # the bundle escaped on both of minus_stand's seeds and on gaitlab's one (seed 0); it is not compared with itself
    assert (minus_stand["bundle_escaped_on_shared"], minus_stand["shared_seeds"]) == (2, 2)
    assert (gaitlab["bundle_escaped_on_shared"], gaitlab["shared_seeds"]) == (1, 1) and bundle["shared_seeds"] == 0
    assert list(summary) == ["all five switches (code_env_slope)", "none (gaitlab's slope defaults, Table 4.7)",
                             "code_env_slope_minus_stand"]
    markdown = slope_screen.seed_summary_markdown(list(summary.values()))
    # ranks: both of its seeds (2.5, 1.5 m) below both of the bundle's (7.25, 6.0 m): 2 of C(4, 2) = 6 orderings
    assert minus_stand["rank_p_vs_bundle"] == pytest.approx(1 / 3)
    # against gaitlab's one seed (1.5 m): the bundle's two above it, 2 of C(3, 1) = 3 orderings as extreme
    assert bundle["rank_p_vs_gaitlab"] == pytest.approx(2 / 3) and math.isnan(gaitlab["rank_p_vs_gaitlab"])
    assert "| code_env_slope_minus_stand | 0, 1 | 0/2 | — | 2.00 | 0.33 | 0.33 | 1.00 | 2/2 | 0 |" in markdown
    assert "| all five switches (code_env_slope) | 0, 1 | 2/2 | 0, 1 | 6.62 | — | — | 0.67 | — |" in markdown
    make_tables.main([str(slope_screen_runs), "--out", str(tmp_path / "out")])
    written = pd.read_csv(tmp_path / "out" / "slope_screen_seeds.csv").set_index("row")
    assert written.loc["code_env_slope_minus_stand", "escaped"] == 0


def test_gait_tables_say_which_evaluations_they_leave_out_for_want_of_a_trace(tmp_path):
    root = tmp_path / "multirun"
    _copy_run("table_4_3/plain-cpg_mod/seed=0", root / "table_4_3" / "plain-cpg_mod" / "seed=0")
    slope = _copy_run("table_4_7/slope-cpg_mod/seed=0", root / "table_4_7" / "slope-cpg_mod" / "seed=0")
    (slope / "eval" / "trace.csv").unlink()  # as on a clone: .gitignore kept it on the evaluating machine
    out = tmp_path / "out"
    make_tables.main([str(root), "--out", str(out), *FIXTURE_ARGS])
    gaits_table = (out / "gaits.md").read_text()
    assert "| table_4_3/plain-cpg_mod/seed=0 |" in gaits_table and "| table_4_7/slope-cpg_mod/seed=0 |" not in gaits_table
    assert "Left out for want of their recorded trial" in gaits_table and "1 evaluation(s), table_4_7 1." in gaits_table
    groups = [g for groups in group_runs(load_runs([root])).values() for g in groups]
    assert gaits.untraced_evaluations(groups) == ["table_4_7/slope-cpg_mod/seed=0 (deterministic)"]
    assert gaits.untraced_evaluations(groups, env="plain") == []
    assert gaits.untraced_note([]) == ""


def test_gait_tables_read_an_evaluations_gait_summary_where_its_trace_is_not_committed(tmp_path):
    root = tmp_path / "multirun"
    slope = _copy_run("table_4_7/slope-cpg_mod/seed=0", root / "table_4_7" / "slope-cpg_mod" / "seed=0")
    make_tables.main([str(root), "--out", str(tmp_path / "traced"), *FIXTURE_ARGS])
    traced = pd.read_csv(tmp_path / "traced" / "gaits.csv", keep_default_na=False)
    [run] = [r for r in load_runs([root]) if r.evaluation is None]
    assert set(gaits.trace_gait(run)) == set(GAIT_COLUMNS)
    summary = {**traced.iloc[0][list(GAIT_COLUMNS)].to_dict(),
               **dict.fromkeys(TERRAIN_COLUMNS)}  # the trial crossed too little of a ramp: empty
    pd.DataFrame([summary]).to_csv(slope / "eval" / "gait_summary.csv", index=False)
    (slope / "eval" / "trace.csv").unlink()  # as on a clone: .gitignore kept it on the evaluating machine
    make_tables.main([str(root), "--out", str(tmp_path / "summary"), *FIXTURE_ARGS])
    for name in ("gaits.csv", "gaits.md"):
        assert (tmp_path / "summary" / name).read_text() == (tmp_path / "traced" / name).read_text(), name
    assert not (tmp_path / "summary" / "terrain_gaits.csv").exists()


def test_a_gait_summary_with_terrain_columns_gives_the_flat_versus_ramp_row(tmp_path):
    slope = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "table_4_7" / "slope-cpg_mod" / "seed=0")
    (slope / "eval" / "trace.csv").unlink()
    terrain = {name: 0.25 for name in TERRAIN_COLUMNS}
    terrain["largest_shift"] = "A_st"
    gait = dict.fromkeys(GAIT_COLUMNS, 0.5) | {"traced_reached_goal": False, "on_bounds": ""}
    pd.DataFrame([gait | terrain]).to_csv(slope / "eval" / "gait_summary.csv", index=False)
    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    [row] = terrain_gaits.terrain_gait_rows(groups)
    assert {name: row[name] for name in terrain} == terrain
    [gait_row] = gaits.gait_rows(groups)
    assert gait_row["on_bounds"] == "" and gait_row["traced_reached_goal"] is False and gait_row["f"] == 0.5


def test_a_cpg_evaluation_without_trace_or_gait_summary_is_an_error_naming_the_run(tmp_path):
    slope = _copy_run("table_4_7/slope-cpg_mod/seed=0", tmp_path / "table_4_7" / "slope-cpg_mod" / "seed=0")
    (slope / "eval" / "trace.csv").unlink()
    [run] = [r for r in load_runs([tmp_path]) if r.evaluation is None]
    with pytest.raises(gait_summary.MissingGaitData, match="seed=0 .*neither trace.csv nor gait_summary.csv"):
        gaits.gait_row(run, "table_4_7", "PPO+CPG+mod")
    with pytest.raises(gait_summary.MissingGaitData):
        terrain_gaits.terrain_gait_row(run, "table_4_7", "PPO+CPG+mod")
    groups = [g for groups in group_runs(load_runs([tmp_path])).values() for g in groups]
    assert gaits.gait_rows(groups) == [] and gaits.untraced_evaluations(groups) == [gaits.evaluation_label(run)]


def test_run_status_matches_a_cell_that_names_an_ablation_row_to_that_row_only(slope_screen_runs, tmp_path):
    from analysis import run_status

    _screen_seed_1(slope_screen_runs)
    plan = _plan(tmp_path / "plan.yaml", [
        {"issue": 11, "title": "screen", "experiment": "ablation_slope_screen", "env": "slope", "method": "cpg_mod",
         "variant": ["code_env_slope_minus_stand", "code_env_slope_minus_rates_world"], "seed": [0, 1]},
        {"issue": 11, "title": "any row", "experiment": "ablation_slope_screen", "env": "slope", "method": "cpg_mod",
         "seed": 1}])
    markdown, rows = run_status.build_status([slope_screen_runs], plan)
    by_cell = {(r["title"], r["variant"], r["seed"]): r for r in rows}
    stand = by_cell[("screen", "code_env_slope_minus_stand", 0)]
    assert (stand["state"], stand["run_dir"]) == (
        "evaluated", "ablation_slope_screen/code_env_slope_minus_stand/slope-cpg_mod/seed=0")
    rates = by_cell[("screen", "code_env_slope_minus_rates_world", 0)]
    assert rates["state"] == "not started" and rates["budget"] == 1_500_000  # the screen preset with that row
    assert by_cell[("screen", "code_env_slope_minus_stand", 1)]["run_dir"].startswith(
        "ablation_slope_screen/code_env_slope_minus_stand/")
    assert by_cell[("any row", "", 1)]["state"] == "evaluated"  # no variant named: either seed-1 row matches
    assert "| 11 | screen (`ablation=code_env_slope_minus_rates_world`) | cpg_mod | ppo | 0 | not started |" in markdown


def test_the_screen_counts_the_seeds_whose_evaluation_reached_10_m_against_gaitlab_s_evaluated_seeds(
        slope_screen_runs):
    _screen_seed_1(slope_screen_runs)
    screen = slope_screen_runs / "ablation_slope_screen"
    own = {"experiment_name": "ablation_slope_screen", "train.total_timesteps": 4000, "seed": 1,
           "env.start_pose": "pattern"}
    _slope_copy(screen / "gaitlab_env_slope" / "slope-cpg_mod" / "seed=1", {**own, "variant": "gaitlab_env_slope"},
                "1,100,1.0,3000,0.5,False,True\n", timesteps=4000)
    started = _slope_copy(screen / "residual_start" / "slope-cpg_mod" / "seed=1",
                          {**own, "variant": "residual_start", "ppo.residual_std_init": 0.3},
                          "1,100,1.0,3000,0.5,False,True\n", timesteps=4000)
    trials = runs.load_trials(started)
    assert not trials["reached_goal"].astype(bool).any() and len(trials) == 3
    trials.loc[1, "reached_goal"] = True  # one of its three sampled trials reached 10 m
    trials.to_csv(runs.RunPaths(started).trials, index=False)
    summary = {r["row"]: r for r in slope_screen.seed_summary(
        slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000))}
    gaitlab, started_row = summary[slope_screen.ROLES["gaitlab"]], summary["residual_start"]
    # gaitlab's seed 0 is Table 4.7's longer run, evaluated at its own budget: only seed 1 counts
    assert (gaitlab["succeeded_seeds"], gaitlab["evaluated_seeds"]) == (0, 1)
    assert (started_row["succeeded_seeds"], started_row["evaluated_seeds"]) == (1, 1)
    # [[1, 0], [0, 1]]: two arrangements with these margins, each of probability 1/2, both as extreme (counting
    # Table 4.7's unevaluated seed 0 as a failure would give [[1, 0], [0, 2]] and p = 1/3)
    assert started_row["success_fisher_p_vs_gaitlab"] == pytest.approx(1.0)
    assert math.isnan(gaitlab["success_fisher_p_vs_gaitlab"])
    markdown = slope_screen.seed_summary_markdown(list(summary.values()))
    assert "| Seeds with an evaluation success | Fisher p (success) vs gaitlab's defaults |" in markdown
    assert markdown.count("| 1/1 | 1.00 |") == 1


def test_a_seed_s_own_screen_reference_row_wins_over_a_longer_run_of_that_seed(slope_screen_runs):
    own = {"experiment_name": "ablation_slope_screen", "train.total_timesteps": 4000, "env.start_pose": "pattern",
           "variant": "gaitlab_env_slope"}
    _slope_copy(slope_screen_runs / "ablation_slope_screen" / "gaitlab_env_slope" / "slope-cpg_mod" / "seed=0", own,
                "1,100,1.0,3000,0.25,False,True\n", timesteps=4000)
    rows = slope_screen.screen_rows(load_runs([slope_screen_runs]), window=2000)
    gaitlab = next(r for r in rows if r["row"] == slope_screen.ROLES["gaitlab"])
    # the screen's row, evaluated at the budget, and not Table 4.7's 10,000-step run cut to it (1.0 and 2.0 m)
    assert gaitlab["run"] == "ablation_slope_screen/gaitlab_env_slope/slope-cpg_mod/seed=0"
    assert gaitlab["mean_final_x_m"] == 0.25 and gaitlab["eval_trials"] > 0
    assert "gaitlab_env_slope" not in {r["row"] for r in rows}  # not also a row of its own
