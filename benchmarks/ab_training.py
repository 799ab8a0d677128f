"""Interleaved A/B of end-to-end PPO training throughput under config overrides.

This machine is shared and one training measurement varies by about 10 % from run to run,
so comparing two settings from separate runs is unreliable. This script runs each variant
in turn, ``--repeats`` times, and prints every rate and the median per variant:

    python benchmarks/ab_training.py --set env=slope train.n_envs=16 train.n_envs=32

``--set`` overrides apply to every variant; each positional argument is one variant
(comma-separated overrides; an empty string is the default config). The rates come from
``gaitlab.learn.throughput.training_rate``, the function behind ``task=bench``'s training rows.
"""

from __future__ import annotations

import argparse
import statistics

from gaitlab.config import load_config
from gaitlab.learn.throughput import training_rate


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--timesteps", type=int, default=49152, help="policy steps per measurement")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override for every variant")
    parser.add_argument("variants", nargs="+", help="one variant each: comma-separated overrides")
    args = parser.parse_args()
    variants = args.variants
    common = ["method=cpg_mod", *args.set]
    rates: dict[str, list[float]] = {variant: [] for variant in variants}
    for repeat in range(args.repeats):
        for variant in variants:
            cfg = load_config(common + [item for item in variant.split(",") if item])
            rates[variant].append(training_rate(cfg, args.timesteps))
            print(f"repeat {repeat}: {variant or '(defaults)'}: {rates[variant][-1]:.0f} steps/s", flush=True)
    print(f"\n{'variant':<48} {'median steps/s':>14}  runs")
    for variant, values in rates.items():
        print(f"{variant or '(defaults)':<48} {statistics.median(values):14.0f}  {[round(v) for v in values]}")


if __name__ == "__main__":
    main()
