"""Count the bad-input table's outcomes: tried / clear / raw / silent.

    python benchmarks/count_bad_inputs.py            # the package in this checkout
    PYTHONPATH=/path/to/old/checkout python benchmarks/count_bad_inputs.py --before

``--before`` leaves out the cases marked ``new`` (functions added with the fix).
Pass ``-v`` to print every case's outcome. Needs the test environment (scikit-learn,
papermill, pyarrow): e.g. ``.nox/tests/bin/python benchmarks/count_bad_inputs.py``.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

from bad_inputs import all_cases, classify


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--before", action="store_true", help="leave out the cases marked new")
    parser.add_argument("-v", "--verbose", action="store_true")
    args = parser.parse_args()
    import hapnb  # noqa: PLC0415 - imported after sys.path is set, to report which one

    counts: Counter[str] = Counter()
    cases = [c for c in all_cases() if not (args.before and c.new)]
    with tempfile.TemporaryDirectory() as tmp:
        for case in cases:
            where = Path(tmp) / case.id
            where.mkdir()
            verdict, detail = classify(case, where)
            counts[verdict] += 1
            if args.verbose or verdict != "clear":
                print(f"{verdict:6s} {case.id}: {detail}")
    print(f"package: {Path(hapnb.__file__).parent}")
    print(
        f"tried {len(cases)}, clear {counts['clear']}, raw {counts['raw']}, "
        f"silent {counts['silent']}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
