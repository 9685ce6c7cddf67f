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


LOSO = {"fit 3 mm/s, score 27 mm/s": "{name}_fit-3mm_s_on-27mm_s.json",
        "fit 27 mm/s, score 3 mm/s": "{name}_fit-27mm_s_on-3mm_s.json"}


def _runs(name: str) -> dict[str, dict]:
    runs = {"in-sample (both speeds)": _load(OUT / f"in-sample_{name}.json")}
    runs.update({label: _load(OUT / "loso" / pattern.format(name=name)) for label, pattern in LOSO.items()})
    return {label: r for label, r in runs.items() if r is not None}


def main() -> int:
    results = {name: _runs(name) for name in MODELS}
    if not any(results.values()):
        print("no results in docs/validation: run scripts/validate.sh", file=sys.stderr)
        return 1
    print("| model | fit / score | mean R^2 stretch | mean R^2 hold | mean R^2 stimulated |")
    print("|---|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            m = result["mean"]
            print(f"| {name} | {label} | {_f(m['r2_stretch'])} | {_f(m['r2_hold'])} | {_f(m['r2_stimulated'])} |")
    # Force enhancement, in-sample: one row per active stretch, one column per model.
    names = [n for n in MODELS if "in-sample (both speeds)" in results[n]]
    rows = {n: {t["trial"]: t for t in results[n]["in-sample (both speeds)"]["trials"]} for n in names}
    first = rows[names[0]]
    stretches = [k for k, t in first.items() if t["fe_measured_N"] is not None]
    for key, label in (("fe", "FE"), ("pfe", "PFE")):
        print()
        print(f"| trial | speed [mm/s] | {label} measured [N] | " + " | ".join(f"{n} [N]" for n in names) + " |")
        print("|---|---|---|" + "---|" * len(names))
        for k in stretches:
            t = first[k]
            sims = " | ".join(_f(rows[n][k][f"{key}_simulated_N"], ".2f") for n in names)
            print(f"| {k} | {t['speed_mm_s']:.1f} | {_f(t[f'{key}_measured_N'], '.2f')} | {sims} |")
    # Force enhancement on the held-out speed: the target is within 2 N of measured.
    print()
    print("| model | fit / score | max abs FE error [N] | mean abs FE error [N] |")
    print("|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            if label not in LOSO:
                continue
            errors = [abs(t["fe_simulated_N"] - t["fe_measured_N"]) for t in result["trials"]
                      if t["fe_measured_N"] is not None and t["fe_simulated_N"] is not None]
            if errors:
                print(f"| {name} | {label} | {max(errors):.2f} | {sum(errors) / len(errors):.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
