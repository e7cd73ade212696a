"""What the suite shares: the INTERACTION data root, the shared scenes converted once per test
process, and the markers.

Markers (``pyproject.toml``): ``dataset`` (reads ``../shared/interaction`` or ``$SHAIL_SUMO_DATA_ROOT``;
skipped with the reason when it is absent), ``integration`` (whole pipelines: training, CLI child
processes, Ray, whole episodes), ``slow`` (the longer checks ``.ci/run`` runs after ``make test``).
``make test-fast`` runs what is none of them: unit tests on hand-made inputs.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Callable, Sequence

# One OpenMP thread in the test processes, set before torch is imported: a test process forks children
# (evaluation episodes, training workers), and a child forked after OpenMP started its threads in
# the parent waits forever on their lock (GNU OpenMP is not fork-safe).
os.environ.setdefault("OMP_NUM_THREADS", "1")

import pytest  # noqa: E402

from shared_data import DATA, HAVE_DATA, SKIP_REASON, made_once  # noqa: E402


@pytest.fixture(scope="session")
def shared_scenario(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str, Sequence[int]], Path]:
    """``shared_scenario(scene, recordings)``: the scene of the data root converted with the default
    conversion and those recordings, into a temporary directory, once per test run (:func:`made_once`).
    The directory is shared: tests read it and leave it as it is (the Expert demonstrations that
    :func:`~shail_sumo.training.expert_data.expert_data` caches in it are shared too)."""

    def get(scene: str, recordings: Sequence[int]) -> Path:
        recs = sorted(recordings)
        if not HAVE_DATA:
            pytest.skip(SKIP_REASON)

        def convert(d: Path) -> None:
            from converters.scenario import ConvertRequest, convert_scenario, recordings_from_root

            map_path, csvs = recordings_from_root(DATA, scene, recs)
            convert_scenario(ConvertRequest(map_path, d / scene, csvs, scene=scene))

        return made_once(tmp_path_factory, f"{scene}_{'-'.join(map(str, recs))}", convert) / scene

    return get


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """A test that takes ``shared_scenario`` reads the dataset; the longest tests (``heavy``) run
    first, then the long ones (``integration``, ``dataset``), so that parallel workers finish together
    (a stable sort: the order within each kind is the files'; the Makefile hands tests to the workers
    one at a time, ``--maxschedchunk 1``)."""
    for item in items:
        if "shared_scenario" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.dataset)

    def kind(item: pytest.Item) -> int:
        if item.get_closest_marker("heavy") is not None:
            return 0
        return 1 if item.get_closest_marker("integration") or item.get_closest_marker("dataset") else 2

    items.sort(key=kind)
