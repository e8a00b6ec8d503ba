"""Simulated physics cached on disk, keyed by everything that determines it.

The physics of a batch of grasps (every grasp's settled pad forces, encoder angles and
diagnostics, before any sensor or encoder noise) is a pure function of the catalogue (its
poses, sections and materials), the hand (its parameters), each grasp's object, height and
drawn approach angle and offset, the simulator's own source code, and the versions of
MuJoCo and of contourpy (which turns the catalogue's sections into polygons).
:func:`cache_key` hashes all of them (the drawn values through :func:`array_digest`);
:func:`load` and :func:`store` read and write one pickle per key in a cache folder.
:func:`hapnb.sim.simulate_grasps` uses the folder named by the environment variable
``HAPNB_SIM_CACHE`` when it is set (``nox -s reproduce`` sets it to
``data/interim/sim-cache``), so a second run reuses every batch, and two batches drawn
from the same seed that differ only in their sensor or encoder noise share one. The sensor
models and their noise are applied after, on every call.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import tempfile
import warnings
from dataclasses import asdict
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import contourpy
import mujoco
import numpy as np

from .catalogue import CATALOGUES, Catalogue
from .hands import Hand

__all__ = ["ENV_VAR", "array_digest", "cache_dir", "cache_key", "load", "store"]

#: Environment variable naming the cache folder.
ENV_VAR = "HAPNB_SIM_CACHE"


@lru_cache(maxsize=1)
def _source_digest() -> str:
    digest = hashlib.sha256()
    package = resources.files("hapnb.sim")
    for name in sorted(p.name for p in package.iterdir() if p.name.endswith((".py", ".toml"))):
        digest.update(name.encode())
        digest.update(package.joinpath(name).read_bytes())
    for name in sorted(CATALOGUES.values()):
        digest.update(package.joinpath("catalogues", name).read_bytes())
    return digest.hexdigest()


def cache_dir() -> Path | None:
    """The cache folder named by ``HAPNB_SIM_CACHE``, or None.

    Raises
    ------
    ValueError
        If the variable names an existing file (or a path below one): found before any
        simulation, not when its result is stored.
    """
    value = os.environ.get(ENV_VAR)
    if not value:
        return None
    folder = Path(value)
    existing = folder
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ValueError(
            f"{ENV_VAR}={value!r} cannot be a cache folder: {str(existing)!r} is a file"
        )
    return folder


def _describe(catalogue: Catalogue) -> list[Any]:
    return [
        catalogue.name,
        catalogue.band,
        catalogue.mount,
        [asdict(p) for p in catalogue.poses],
        [
            [
                str(o.id),
                [s.spec for s in o.sections],
                [asdict(m) for m in o.materials],
                o.sphere_mm,
            ]
            for o in catalogue.objects
        ],
    ]


def array_digest(*arrays: np.ndarray) -> str:
    """A hex digest of the arrays' dtypes, shapes and bytes, in order."""
    digest = hashlib.sha256()
    for array in arrays:
        a = np.ascontiguousarray(array)
        digest.update(f"{a.dtype.str}{a.shape}".encode())
        digest.update(a.tobytes())
    return digest.hexdigest()


def cache_key(catalogue: Catalogue, hand: Hand, **inputs: Any) -> str:
    """A hex digest of every input of a simulated dataset.

    Parameters
    ----------
    catalogue : Catalogue
        The loaded catalogue (its poses, sections and materials enter the key).
    hand : Hand
        The hand.
    **inputs
        The rest of the inputs (JSON-serialisable).
    """
    payload = {
        "catalogue": _describe(catalogue),
        "hand": repr(hand),
        "mujoco": mujoco.__version__,
        "contourpy": contourpy.__version__,  # the catalogue's sections are contoured with it
        "source": _source_digest(),
        **inputs,
    }
    text = json.dumps(payload, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def load(folder: Path, key: str) -> Any | None:
    """The cached value for ``key``, or None (also, with a warning, for a damaged entry)."""
    path = folder / f"{key}.pkl"
    if not path.is_file():
        return None
    try:
        with path.open("rb") as handle:
            return pickle.load(handle)
    except (EOFError, pickle.UnpicklingError, AttributeError, ImportError, ValueError) as err:
        warnings.warn(
            f"simulation cache entry {str(path)!r} is damaged ({type(err).__name__}: "
            f"{str(err)[:80]}); it is simulated again and replaced",
            RuntimeWarning,
            stacklevel=2,
        )
        return None


def store(folder: Path, key: str, value: Any) -> Path:
    """Write ``value`` for ``key`` atomically, readable by others (mode 0644)."""
    folder.mkdir(parents=True, exist_ok=True)
    dest = folder / f"{key}.pkl"
    fd, tmp = tempfile.mkstemp(prefix=f".{dest.name}.", dir=folder)
    try:
        with os.fdopen(fd, "wb") as handle:
            pickle.dump(value, handle, protocol=pickle.HIGHEST_PROTOCOL)
        Path(tmp).chmod(0o644)
        Path(tmp).replace(dest)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return dest
