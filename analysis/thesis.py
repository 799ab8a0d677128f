"""The thesis's results tables: which runs make each one, and the numbers the thesis prints in it.

The printed numbers live in one data file, ``analysis/reference/thesis_tables.json``, read by
:func:`reference_numbers`; everything else here says where a table's runs come from.
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Optional

if TYPE_CHECKING:
    from analysis.collect import Run

REFERENCE_FILE = Path(__file__).resolve().parent / "reference" / "thesis_tables.json"

# (mean final pose [m], mean goal time [s] or None, success rate) of one method in Tables 4.3 / 4.5 / 4.7
ResultRow = tuple[float, Optional[float], float]
# (learning rate, kld weight, batch size, output activation, lowest loss) of one row of Table 3.2
VaeRow = tuple[float, float, int, str, float]


@dataclass(frozen=True)
class ReferenceNumbers:
    """The thesis's printed numbers: Table 3.2's rows in order, and per results table and method its row."""

    table_3_2: tuple[VaeRow, ...]
    results: dict[str, dict[str, ResultRow]]


@functools.lru_cache(maxsize=None)
def reference_numbers(path: Path = REFERENCE_FILE) -> ReferenceNumbers:
    """The thesis's numbers from ``path`` (the repository's thesis_tables.json)."""
    data: dict[str, Any] = json.loads(Path(path).read_text())
    results = {key: {method: tuple(values) for method, values in rows.items()}
               for key, rows in data["results"].items() if key.startswith("table_")}
    return ReferenceNumbers(tuple(tuple(row) for row in data["table_3_2"]["rows"]), results)


@dataclass(frozen=True)
class TableSpec:
    """One of the thesis's results tables and where its runs come from."""

    key: str
    title: str
    env: str
    ppo: str
    command: str

    @property
    def number(self) -> str:
        """The thesis's table number: "4.3" for ``table_4_3``."""
        return self.key[len("table_"):].replace("_", ".")

    @property
    def thesis(self) -> dict[str, ResultRow]:
        """The thesis's row of each method (registry name) in this table."""
        return reference_numbers().results[self.key]


RL_TABLES = (
    TableSpec("table_4_3", "Table 4.3: performance metrics of 50 trials in the plain environment", "plain", "plain",
              "python -m gaitlab --multirun experiment=table_4_3"),
    TableSpec("table_4_5", "Table 4.5: performance metrics of 50 trials in the slope environment", "slope", "slope",
              "python -m gaitlab --multirun experiment=table_4_5"),
    TableSpec("table_4_7", "Table 4.7: performance metrics of 50 trials in the slope environment, smaller policy "
              "updates", "slope", "slope_small", "python -m gaitlab --multirun experiment=table_4_7"),
)
TABLES = {spec.key: spec for spec in RL_TABLES}

VAE_COMMAND = "python -m gaitlab --multirun experiment=table_3_2   (after: python -m gaitlab task=collect env=slope)"
VAE_ROW_PREFIX = "table_3_2_row"  # vae.name of the presets reproducing one row: table_3_2_row1 ... row7


def thesis_rows_3_2(run: Run) -> list[int]:
    """Table 3.2 row numbers (1-7) this VAE run reproduces: by name, else by hyperparameters."""
    rows = reference_numbers().table_3_2
    name = str(run.get("vae.name", ""))
    if name.startswith(VAE_ROW_PREFIX) and name[len(VAE_ROW_PREFIX):].isdigit():
        number = int(name[len(VAE_ROW_PREFIX):])
        if 1 <= number <= len(rows):
            return [number]
    wanted = (run.get("vae.lr"), run.get("vae.kld_weight"), run.get("vae.batch_size"), run.get("vae.output_activation"))
    return [i + 1 for i, row in enumerate(rows) if tuple(row[:4]) == wanted]
