"""analysis/: golden tables on the committed fixture (DomainBed style), every figure, edge cases.

The fixture (tests/fixtures/analysis/multirun) is real gaitlab runs on tiny budgets, made by
tests/fixtures/analysis/make_fixture.sh, which also rewrites the expected tables.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import yaml

from analysis import collect, make_figures, make_tables

REPO = Path(__file__).resolve().parents[2]
FIXTURE = REPO / "tests" / "fixtures" / "analysis"
RUNS = FIXTURE / "multirun"
EXPECTED = FIXTURE / "expected"
FIXTURE_ARGS = ["--reward-threshold", "-140", "--success-threshold", "0.5", "--success-window", "3"]  # = make_fixture.sh


def test_tables_reproduce_the_committed_golden_tables_exactly(tmp_path, capsys):
    assert make_tables.main([str(RUNS), "--out", str(tmp_path), *FIXTURE_ARGS]) == 0
    stdout = capsys.readouterr().out
    expected = sorted(p.name for p in EXPECTED.iterdir() if p.name != "stdout.md")
    assert sorted(p.name for p in tmp_path.iterdir()) == expected
    for name in expected:
        assert (tmp_path / name).read_text() == (EXPECTED / name).read_text(), f"{name} differs from the golden copy"
    assert stdout == (EXPECTED / "stdout.md").read_text()


def test_golden_tables_cover_every_table_and_both_evaluation_policies():
    for key in ("table_3_2", "table_4_3", "table_4_5", "table_4_7", "sample_efficiency", "ablation_cpg"):
        assert (EXPECTED / f"{key}.csv").exists(), key
    plain = pd.read_csv(EXPECTED / "table_4_3.csv")
    cpg = plain[plain["method"] == "cpg"]
    # plain-cpg-stochastic: config.yaml says deterministic, meta.json's re-evaluation does not
    assert sorted(cpg["policy"]) == ["deterministic", "stochastic"]
    assert set(cpg["split"]) == {"eval.policy=deterministic", "eval.policy=stochastic"}
    assert (plain["n_seeds"] == 2).all()
    assert plain["thesis_success_rate"].tolist() == [0.0, 0.98, 0.98, 0.78]


def test_every_figure_is_drawn_from_the_fixture(tmp_path):
    made = make_figures.make_figures([RUNS], tmp_path)
    assert set(made) == set(make_figures.FIGURES)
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


def test_seed_and_bookkeeping_keys_do_not_split_rows(tmp_path):
    a = _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "x" / "seed=0")
    b = _copy_run("table_4_3/plain-cpg/seed=1", tmp_path / "y" / "seed=1")
    _edit_config(a, "experiment_name", "somewhere")
    _edit_config(b, "train.progress_bar", False)
    make_tables.main([str(tmp_path), "--out", str(tmp_path / "out")])
    rows = pd.read_csv(tmp_path / "out" / "table_4_3.csv")
    assert len(rows) == 1 and rows.loc[0, "n_seeds"] == 2 and pd.isna(rows.loc[0, "split"])


def test_runs_without_done_are_not_read(tmp_path):
    run = _copy_run("table_4_3/plain-cpg/seed=0", tmp_path / "plain-cpg" / "seed=0")
    (run / "done").unlink()
    assert collect.load_runs([tmp_path]) == []


def test_wilson_interval_and_seeded_bootstrap():
    low, high = collect.wilson_ci(0, 50)
    assert low == 0.0 and high == pytest.approx(0.0713, abs=1e-3)
    low, high = collect.wilson_ci(49, 50)
    assert low == pytest.approx(0.8950, abs=1e-3) and high == pytest.approx(0.9965, abs=1e-3)
    first = collect.bootstrap_ci([8.0, 9.5, 9.9])
    assert first == collect.bootstrap_ci([8.0, 9.5, 9.9]) and 8.0 <= first[0] < first[1] <= 9.9
    assert all(v != v for v in collect.bootstrap_ci([9.0]))  # one seed: no interval (NaN)


def test_simulated_hours_count_action_repeat():
    run = collect.Run(root=Path("."), base=Path("."), config={"control": {"action_repeat": 4},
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
    rows = pd.read_csv(EXPECTED / "ablation_cpg.csv").fillna("")
    assert set(zip(rows["variant"], rows["policy"])) == {
        ("default", "deterministic"), ("default", "stochastic"),
        ("mapping_affine", "deterministic"), ("mapping_affine", "stochastic")}
    assert set(rows.loc[rows["variant"] == "default", "differs_in"]) == {""}
    assert set(rows.loc[rows["variant"] == "mapping_affine", "differs_in"]) == {"method.action_mapping=affine"}
    assert set(rows.loc[rows["variant"] == "default", "n_seeds"]) == {2}
    plain = pd.read_csv(EXPECTED / "table_4_3.csv")
    assert not plain["runs"].str.contains("ablation").any()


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
