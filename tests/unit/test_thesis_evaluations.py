"""Reading the thesis author's 50-trial evaluation files (analysis/reference/thesis_evaluations.py)."""

import numpy as np

from analysis.reference.thesis_evaluations import matching_row, summarize


def table_4_7_cpg_like() -> tuple[np.ndarray, np.ndarray]:
    """36 of 50 trials reach the goal in 11,880 steps (23.76 s at 500 Hz); 14 stop at 5.8597 m:
    mean final pose (36 * 9.999 + 14 * 5.8597) / 50 = 8.84 m, Table 4.7's PPO+CPG row."""
    last_pos = np.array([9.999] * 36 + [5.8597] * 14)
    return last_pos, np.full(36, 11_880)


def test_an_evaluation_reproducing_a_thesis_row_is_named():
    summary = summarize(*table_4_7_cpg_like())
    assert summary["success_rate"] == 0.72 and summary["mean_goal_time_s"] == 23.76
    assert summary["mean_final_x_m"] == 8.84 and summary["reached_goal"] == 36
    assert matching_row(summary) == "Table 4.7 PPO+CPG"


def test_one_trial_more_or_a_later_finish_matches_no_row():
    last_pos, finish = table_4_7_cpg_like()
    assert matching_row(summarize(last_pos, finish + 50)) == ""  # 23.86 s
    last_pos[-1] = 9.999
    assert matching_row(summarize(last_pos, np.append(finish, 11_880))) == ""  # 74 %


def test_trials_that_never_finish_have_no_goal_time():
    summary = summarize(np.full(50, 2.02), np.array([]))
    assert summary["success_rate"] == 0.0 and summary["mean_goal_time_s"] is None
    assert matching_row(summary) == "Table 4.5 PPO"
