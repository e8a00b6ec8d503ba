"""Where the project's inputs and outputs live.

Every path is derived from one project root, passed in explicitly or found by
walking up from a start folder; nothing is resolved at import time.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

__all__ = ["ProjectPaths", "find_project_root"]

_MARKER = Path("data") / "external" / "xia2021_table1_labels.csv"


def find_project_root(start: str | Path | None = None) -> Path:
    """Return the first folder at or above ``start`` that holds the project's data.

    Parameters
    ----------
    start : str or Path, optional
        Folder to start from; the current working directory by default.

    Returns
    -------
    Path
        The project root (the folder with ``pyproject.toml`` and ``data/external``).

    Raises
    ------
    FileNotFoundError
        If no folder at or above ``start`` contains ``data/external``.
    """
    here = Path.cwd() if start is None else Path(start)
    here = here.resolve()
    for folder in (here, *here.parents):
        if (folder / _MARKER).is_file() and (folder / "pyproject.toml").is_file():
            return folder
    raise FileNotFoundError(
        f"no hapnb project root (a folder with pyproject.toml and {_MARKER}) at or above {here}"
    )


@dataclass(frozen=True)
class ProjectPaths:
    """The project's folders, all below one root.

    Parameters
    ----------
    root : Path
        The project root.
    """

    root: Path

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", Path(self.root))  # accept a str as well

    @classmethod
    def discover(cls, start: str | Path | None = None) -> ProjectPaths:
        """Build the paths from the root found at or above ``start``."""
        return cls(find_project_root(start))

    def resolve(self, path: str | Path) -> Path:
        """An output path: absolute as given, relative ones below the project root.

        So ``reports/results`` means the project's folder wherever the command
        runs from (the repository root, ``notebooks/`` or elsewhere).
        """
        path = Path(path).expanduser()
        return path if path.is_absolute() else self.root / path

    def find_input(self, path: str | Path, *, cwd: str | Path | None = None) -> Path:
        """An input file: absolute as given; relative ones against the working
        directory first (``cwd``, the process's by default), then the project root.

        Raises
        ------
        FileNotFoundError
            If the file is in neither place, naming both.
        """
        path = Path(path).expanduser()
        first = Path.cwd() if cwd is None else Path(cwd)
        candidates = [path] if path.is_absolute() else [first / path, self.root / path]
        for candidate in candidates:
            if candidate.is_file():
                return candidate
        raise FileNotFoundError(
            f"no file {str(path)!r}: looked in " + " and ".join(str(c) for c in candidates)
        )

    @property
    def external(self) -> Path:
        """Third-party data, read only (``data/external``)."""
        return self.root / "data" / "external"

    @property
    def processed(self) -> Path:
        """Generated data (``data/processed``)."""
        return self.root / "data" / "processed"

    @property
    def notebooks(self) -> Path:
        """The committed notebooks, without outputs."""
        return self.root / "notebooks"

    @property
    def reports(self) -> Path:
        """Report sources (Typst) and the built PDFs."""
        return self.root / "reports"

    @property
    def results(self) -> Path:
        """Numbers the reports cite, as CSV or JSON (generated)."""
        return self.reports / "results"

    @property
    def figures(self) -> Path:
        """Figures the reports show (generated)."""
        return self.reports / "figures"

    @property
    def executed(self) -> Path:
        """Executed copies of the notebooks (generated)."""
        return self.reports / "executed"
