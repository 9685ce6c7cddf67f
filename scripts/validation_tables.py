"""Print the README's validation tables from what scripts/validate.sh wrote
(docs/validation/in-sample_*.json and docs/validation/loso/*_on-*.json, each the JSON
of `wfm evaluate --json`). Run: .venv/bin/python scripts/validation_tables.py"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "validation"
MODELS = ["wfm-exp_parallel", "wfm-linear_parallel", "wfm-exp_literal", "series-titin", "hill"]
WINDOWS = ("r2_stretch", "r2_hold", "r2_stimulated")


def _load(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


def _f(x, spec=".3f") -> str:
    return "-" if x is None else format(x, spec)


def main() -> int:
    rows = []
    fe_rows = []
    for name in MODELS:
        runs = {"in-sample (both speeds)": _load(OUT / f"in-sample_{name}.json"),
                "fit 3 mm/s, score 27 mm/s": _load(OUT / "loso" / f"{name}_fit-3mm_s_on-27mm_s.json"),
                "fit 27 mm/s, score 3 mm/s": _load(OUT / "loso" / f"{name}_fit-27mm_s_on-3mm_s.json")}
        for label, result in runs.items():
            if result is None:
                continue
            m = result["mean"]
            rows.append(f"| {name} | {label} | {_f(m['r2_stretch'])} | {_f(m['r2_hold'])} | "
                        f"{_f(m['r2_stimulated'])} |")
            for t in result["trials"]:
                if t["fe_measured_N"] is not None:
                    fe_rows.append(f"| {name} | {label} | {t['trial']} | {t['speed_mm_s']:.1f} | "
                                   f"{_f(t['fe_measured_N'], '.2f')} | {_f(t['fe_simulated_N'], '.2f')} | "
                                   f"{_f(t['pfe_measured_N'], '.2f')} | {_f(t['pfe_simulated_N'], '.2f')} |")
    if not rows:
        print("no results in docs/validation: run scripts/validate.sh", file=sys.stderr)
        return 1
    print("| model | fit / score | mean R^2 stretch | mean R^2 hold | mean R^2 stimulated |")
    print("|---|---|---|---|---|")
    print("\n".join(rows))
    print()
    print("| model | fit / score | trial | speed [mm/s] | FE measured [N] | FE simulated [N] | PFE measured [N] | "
          "PFE simulated [N] |")
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(fe_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
