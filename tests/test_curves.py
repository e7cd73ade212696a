"""Training curves from TensorBoard logs (``shail_sumo.evaluation.curves``), on hand-written logs."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import InputError
from shail_sumo.evaluation.curves import CURVES_FILE, curves_figure, read_scalars, run_curves, save_curves, seed_band


def _run(folder: Path, model: str, seed: int, rewards: list[float], ll_per_step: int | None = None,
         free: list[float] | None = None, files: int = 2) -> Path:
    """A run directory with config.json and TensorBoard scalars logged at steps 100, 200, ... over
    ``files`` event files (as SB3 writes several)."""
    from torch.utils.tensorboard import SummaryWriter

    folder.mkdir(parents=True)
    cfg = {"model": model, "experiment": "A", "seed": seed}
    if model in ("hail", "shail"):
        cfg["options_env"] = {"options": {"family": "smooth", "speeds": [0, 1, 2, 4, 6, 8, 10]}, "predictor": "fixed",
                              "early_termination": True}
    (folder / "config.json").write_text(json.dumps(cfg))
    chunks = np.array_split(np.arange(len(rewards)), files)
    for c, idx in enumerate(chunks):
        w = SummaryWriter(str(folder / "tensorboard" / f"{model.upper()}_1"), filename_suffix=f".{c}")
        for k in idx:
            step = 100 * (k + 1)
            w.add_scalar("gail/mean_reward", rewards[k], step)
            if ll_per_step:
                w.add_scalar("options/low_level_steps", step * ll_per_step, step)
            if free is not None:
                w.add_scalar("train/collision_free", free[k], step)
        w.close()
    return folder


def test_scalars_are_read_from_every_event_file_in_step_order(tmp_path: Path) -> None:
    run = _run(tmp_path / "g", "gail", 1, [1.0, 2.0, 3.0, 4.0], files=3)
    got = read_scalars(run, ["gail/mean_reward", "train/collision_free"])
    assert list(got) == ["gail/mean_reward"]  # a tag nobody logged is left out
    steps, values = got["gail/mean_reward"]
    assert steps.tolist() == [100, 200, 300, 400] and values.tolist() == [1.0, 2.0, 3.0, 4.0]


def test_options_runs_are_drawn_against_low_level_steps(tmp_path: Path) -> None:
    run = _run(tmp_path / "s", "shail", 1, [1.0, 2.0, 3.0], ll_per_step=5, free=[0.5, 0.6, 0.7])
    exp, row, curves = run_curves(run)
    assert (exp, row) == ("A", "shail-smooth")
    x, y = curves["gail/mean_reward"]
    assert x.tolist() == [500, 1000, 1500] and y.tolist() == [1.0, 2.0, 3.0]
    assert curves["train/collision_free"][1].tolist() == pytest.approx([0.5, 0.6, 0.7])


def test_curves_figure_groups_seeds(tmp_path: Path) -> None:
    runs = [_run(tmp_path / f"g{s}", "gail", s, [s * 1.0, s + 1.0, s + 2.0]) for s in (1, 2, 3)]
    runs.append(_run(tmp_path / "h1", "hail", 1, [0.5, 0.6, 0.7], ll_per_step=5, free=[0.2, 0.3, 0.4]))
    out = curves_figure(runs, tmp_path / "fig" / "curves.png")
    assert out.is_file() and out.stat().st_size > 10_000


def test_seed_band_is_mean_and_two_sigma_and_a_share_band_stays_in_zero_one() -> None:
    x = np.array([0.0, 10.0])
    seeds = [(x, np.array([0.0, 1.0])), (x, np.array([1.0, 1.0])), (np.array([0.0, 20.0]), np.array([0.5, 0.5]))]
    grid, mean, low, high = seed_band(seeds, points=3)
    assert grid.tolist() == [0.0, 5.0, 10.0]  # the shortest run's end
    assert mean.tolist() == pytest.approx([0.5, 2.0 / 3.0, 2.5 / 3.0])
    sigma0 = np.std([0.0, 1.0, 0.5])
    assert low[0] == pytest.approx(0.5 - 2 * sigma0) and high[0] == pytest.approx(0.5 + 2 * sigma0)
    assert low[0] < 0.0 and high[0] > 1.0  # unclipped: a reward can go anywhere
    _, mean_s, low_s, high_s = seed_band(seeds, points=3, share=True)
    assert mean_s.tolist() == mean.tolist()
    assert low_s.min() >= 0.0 and high_s.max() <= 1.0 and low_s[0] == 0.0 and high_s[0] == 1.0


def test_a_folder_without_logs_is_bad_input(tmp_path: Path) -> None:
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "config.json").write_text(json.dumps({"model": "gail", "experiment": "A"}))
    with pytest.raises(InputError, match="no TensorBoard logs"):
        run_curves(tmp_path / "r")
    with pytest.raises(InputError, match="no config.json"):
        run_curves(tmp_path)


def test_saved_curves_stand_in_for_the_logs(tmp_path: Path) -> None:
    run = _run(tmp_path / "s", "shail", 1, [1.0, 2.0, 3.0], ll_per_step=5, free=[0.5, 0.6, 0.7])
    saved = save_curves(run)
    assert saved == run / CURVES_FILE and saved.stat().st_size < 2_000
    # a committed policy folder: config and curves, no logs
    kept = tmp_path / "kept"
    kept.mkdir()
    for name in ("config.json", CURVES_FILE):
        (kept / name).write_text((run / name).read_text())
    want, got = run_curves(run), run_curves(kept)
    assert got[:2] == want[:2] and set(got[2]) == set(want[2]) == {"gail/mean_reward", "train/collision_free"}
    for tag in want[2]:
        assert got[2][tag][0].tolist() == want[2][tag][0].tolist() and got[2][tag][1].tolist() == want[2][tag][1].tolist()
    # where the logs are there, they are read (a stale curves.json does not hide them)
    (run / CURVES_FILE).write_text('{"format": "shail-sumo-curves/1", "curves": {}}')
    assert run_curves(run)[2]["gail/mean_reward"][1].tolist() == [1.0, 2.0, 3.0]
    # a broken file is bad input that says how to write it again
    (kept / CURVES_FILE).write_text('{"format": "other"}')
    with pytest.raises(InputError, match="not a curves file.*--save"):
        run_curves(kept)
    (kept / CURVES_FILE).write_text('{"format": "shail-sumo-curves/1", "curves": {"x": {"steps": [1], "values": []}}}')
    with pytest.raises(InputError, match="differ in length"):
        run_curves(kept)


def test_cli_curves_save_writes_curves_beside_the_figure(tmp_path: Path) -> None:
    from shail_sumo.cli import main

    runs = [_run(tmp_path / f"g{s}", "gail", s, [s * 1.0, s + 1.0]) for s in (1, 2)]
    assert main(["curves", *map(str, runs), "--save", "--out", str(tmp_path / "c.png")]) == 0
    assert all((r / CURVES_FILE).is_file() for r in runs) and (tmp_path / "c.png").is_file()
