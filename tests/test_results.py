from __future__ import annotations

import json

import pandas as pd
from matplotlib.figure import Figure

from hapnb.results import save_figure, write_csv, write_json


def test_csv_is_byte_identical_and_leaves_no_temporary(tmp_path):
    frame = pd.DataFrame({"a": [1.0 / 3, 2.0], "b": ["x", "y"]})
    first = write_csv(frame, tmp_path / "out" / "t.csv").read_bytes()
    second = write_csv(frame, tmp_path / "out" / "t.csv").read_bytes()
    assert first == second
    assert first.decode().splitlines() == ["a,b", "0.333333333333,x", "2,y"]
    assert [p.name for p in (tmp_path / "out").iterdir()] == ["t.csv"]


def test_json_sorted_and_rounded(tmp_path):
    import numpy as np

    path = write_json({"b": np.float64(0.1 + 0.2), "a": [np.int64(3)]}, tmp_path / "r.json")
    assert json.loads(path.read_text()) == {"a": [3], "b": 0.3}
    assert path.read_text().index('"a"') < path.read_text().index('"b"')


def test_png_is_reproducible(tmp_path):
    fig = Figure()
    fig.add_subplot().plot([0, 1], [1, 0])
    a = save_figure(fig, tmp_path / "a.png").read_bytes()
    b = save_figure(fig, tmp_path / "b.png").read_bytes()
    assert a == b
