"""gonio: goniometric light profiles (IES LM-63, EULUMDAT) from Python.

A thin layer over the Rust crate ``gonio``::

    import gonio
    p = gonio.read("fixtures/downlight.ies")
    p.summary()["total_lumens"]            # what `gonio info --json` says
    p.sample(numpy.array([[0, 0, -1.0]]))  # candela toward the nadir

Refusals raise :class:`GonioError` (a ``ValueError``) with ``file``,
``line`` and ``column``; warnings found while reading are issued through
:mod:`warnings` as :class:`GonioWarning`.
"""

from __future__ import annotations

import os
from typing import Iterable, List, Union

from ._gonio import (  # noqa: F401
    GonioError,
    GonioWarning,
    Photometry,
    __version__,
    batch_parquet,
    catalogue_row,
    read,
)

__all__ = [
    "GonioError",
    "GonioWarning",
    "Photometry",
    "batch",
    "batch_parquet",
    "catalogue_row",
    "convert",
    "find_files",
    "read",
    "__version__",
]

PathLike = Union[str, "os.PathLike[str]"]

#: File name endings gonio reads when it searches a folder (any case); other
#: ``.xml`` files are not searched for (folders hold many that are not TM-33).
EXTENSIONS = (".ies", ".ldt", ".eul", ".tm33", ".tm33.xml", ".gldf")


def _is_photometric(name: str) -> bool:
    """gonio's rule for a file name found in a folder (``inputs.rs``): the
    extension, as ``os.path.splitext`` and Rust's ``Path::extension`` both
    see it (none for ``.ies`` alone), is one of :data:`EXTENSIONS`, and an
    ``.xml`` counts only as ``.tm33.xml``."""
    stem, ext = os.path.splitext(name)
    ext = ext.lower()
    if ext == ".xml":
        return os.path.splitext(stem)[1].lower() == ".tm33"
    return ext in EXTENSIONS


def find_files(inputs: Iterable[PathLike]) -> List[str]:
    """Expands files and folders (searched recursively) into photometric
    files, as ``gonio batch`` does: files are kept as given, folders yield
    their photometric files (:data:`EXTENSIONS`) joined onto the folder's
    path, in gonio's order: sorted component by component, so that a
    subfolder ``b/`` comes before a file ``b.ies`` beside it."""
    found: List[str] = []
    for item in inputs:
        item = os.fspath(item)
        if os.path.isdir(item):
            here = [
                os.path.join(root, name)
                for root, _dirs, files in os.walk(item)
                for name in files
                if _is_photometric(name)
            ]
            here.sort(key=lambda p: os.path.relpath(p, item).split(os.sep))
            found.extend(here)
        else:
            found.append(item)
    return found


def batch(paths: Iterable[PathLike]):
    """The catalogue table of ``paths`` (files or folders) as a
    ``pyarrow.Table``, with the schema and values of
    ``gonio batch --format parquet``.

    The Rust side writes Parquet into memory and pyarrow reads those bytes
    (no Arrow C data interface involved), so the table is exactly what the
    command line writes. Needs ``pyarrow`` (``pip install gonio[arrow]``).
    """
    import io

    import pyarrow.parquet as pq

    data = batch_parquet(find_files(paths))
    return pq.read_table(io.BytesIO(data))


def convert(source: PathLike, destination: PathLike, ies_version: str | None = None) -> Photometry:
    """Reads ``source`` and writes it to ``destination`` in the format its
    extension names (``gonio convert IN OUT``); returns what was written."""
    return read(source).write(destination, ies_version=ies_version)
