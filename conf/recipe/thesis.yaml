# @package _global_
# The thesis setup: its code's semantics (conf/method/, conf/env/, the Table 4.2 / 4.4 / 4.6 PPO
# values in conf/ppo/), every lever beyond the thesis off. Every experiment=table_* preset pins it.
# A recipe that goes beyond the thesis is a file beside this one that sets the levers it chose
# (README: "Levers beyond the thesis"); the search that chooses it is hparams_search=plain_recipe.
