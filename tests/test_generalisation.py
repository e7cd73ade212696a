"""Generalisation: training on several scenes (experiment C), zero-shot tests on pooled recordings."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.evaluation.evaluate import EvalConfig, recordings_label
from shail_sumo.paths import SYNTHETIC_SCENARIO
from shail_sumo.training.vec import scenario_list, scenario_value, training_venv


@pytest.fixture(scope="session")
def second_scene(tmp_path_factory) -> Path:
    """A second converted scene: a copy of the synthetic one in another directory."""
    from shail_sumo.training.expert_data import expert_data

    expert_data(SYNTHETIC_SCENARIO, 0)  # cached in the scene, so that the copy has it too
    d = tmp_path_factory.mktemp("scenes") / "SYN_copy"
    shutil.copytree(SYNTHETIC_SCENARIO, d)  # with its expert cache (valid: the same manifest)
    return d


@pytest.mark.integration
def test_one_scene_workers_are_make_vec_env_s() -> None:
    """Single-scene runs are unchanged: the same observations, seed for seed, as SB3's make_vec_env."""
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import SubprocVecEnv

    from shail_sumo.envs.shail_env import ShailSumoEnv

    kw = {"scenario": str(SYNTHETIC_SCENARIO), "recordings": [0, 1], "reactive": True, "time_limit_s": 5.0}
    ref = make_vec_env(ShailSumoEnv, n_envs=2, seed=3, vec_env_cls=SubprocVecEnv, env_kwargs=kw,
                       vec_env_kwargs={"start_method": "fork"})
    ours = training_venv([str(SYNTHETIC_SCENARIO)], [0, 1], 2, 3, 5.0)
    try:
        a, b = ref.reset(), ours.reset()
        np.testing.assert_array_equal(a, b)
        for k in range(30):
            act = np.full((2, 1), 0.3 if k % 3 else -0.5, np.float32)
            (oa, ra, da, _), (ob, rb, db, _) = ref.step(act), ours.step(act)
            np.testing.assert_array_equal(oa, ob)
            np.testing.assert_array_equal(ra, rb)
            np.testing.assert_array_equal(da, db)
    finally:
        ref.close()
        ours.close()


@pytest.mark.integration
def test_several_scenes_alternate_over_the_workers(second_scene: Path) -> None:
    venv = training_venv([str(SYNTHETIC_SCENARIO), str(second_scene)], [0], 4, 0, 5.0)
    try:
        scenes = venv.get_attr("scenario_dir")
    finally:
        venv.close()
    assert scenes == [str(SYNTHETIC_SCENARIO), str(second_scene)] * 2


def test_scenario_lists_are_checked(second_scene: Path) -> None:
    assert scenario_list("out/FT") == ["out/FT"] and scenario_value(["out/FT"]) == "out/FT"
    assert scenario_value(["a", "b"]) == ["a", "b"]
    with pytest.raises(ConfigError, match="twice"):
        scenario_list([str(second_scene), str(second_scene) + "/"])
    with pytest.raises(ConfigError, match="at least"):
        scenario_list([])
    with pytest.raises(ConfigError, match="n_envs=1"):
        training_venv([str(SYNTHETIC_SCENARIO), str(second_scene)], [0], 1, 0, 5.0)


def test_eval_config_recordings() -> None:
    from shail_sumo.evaluation.evaluate import EXPERIMENT_TRAIN_RECORDINGS

    assert EXPERIMENT_TRAIN_RECORDINGS["C"] == (0, 1, 2, 3)  # of every training scene
    assert EvalConfig("s", "C").recordings == (4,) and EvalConfig("s", "A").recording == 0
    assert EvalConfig("s", "B", test_recordings=(0, 1, 2)).recordings == (0, 1, 2)
    assert recordings_label([4]) == "004" and recordings_label([2, 0, 1]) == "000-002"
    assert recordings_label([0, 2]) == "000,002"
    for bad in ((), (1, 1), (1000,)):
        with pytest.raises(ConfigError, match="test_recordings"):
            EvalConfig("s", "A", test_recordings=bad)
    with pytest.raises(ConfigError, match="A, B or C"):
        EvalConfig("s", "D")


@pytest.mark.integration
def test_experiment_c_trains_on_two_scenes_and_tests_on_each(tmp_path: Path, second_scene: Path, capsys,
                                                             monkeypatch) -> None:
    """``train --experiment C --scenario X Y``: the expert data of both scenes, the run's config names
    both; ``evaluate --experiment C`` tests 004 of the scene given, and the table groups each scene's
    test apart. (C trains on 000-003; here on 000 only, so that the test makes no new demonstrations.)"""
    from shail_sumo.cli import main
    from shail_sumo.evaluation import evaluate as ev
    from shail_sumo.evaluation.table import collect, render
    from shail_sumo.training import expert_data as ed

    monkeypatch.setitem(ev.EXPERIMENT_TRAIN_RECORDINGS, "C", (0,))
    used = []
    real = ed.expert_data
    monkeypatch.setattr(ed, "expert_data", lambda sc, r, *a, **k: used.append((Path(sc).name, r)) or real(sc, r, *a, **k))

    run = tmp_path / "shail_C"
    assert main(["train", "--model", "shail", "--options", "smooth", "--experiment", "C", "--steps", "300",
                 "--scenario", str(SYNTHETIC_SCENARIO), str(second_scene), "--seed", "1", "--out", str(run)]) == 0
    cfg = json.loads((run / "config.json").read_text())
    assert cfg["experiment"] == "C" and cfg["scenario"] == [str(SYNTHETIC_SCENARIO), str(second_scene)]
    assert cfg["train_recordings"] == [0] and (run / "status").read_text() == "done\n"
    assert used == [(SYNTHETIC_SCENARIO.name, 0), (second_scene.name, 0)]
    outs = []
    for scene in (SYNTHETIC_SCENARIO, second_scene):
        out = tmp_path / f"eval_C_{scene.name}"
        assert main(["evaluate", "--experiment", "C", "--run", str(run), "--scenario", str(scene),
                     "--max-egos", "2", "--out", str(out)]) == 0
        ecfg = json.loads((out / "config.json").read_text())
        assert ecfg["tested_on"] == "C on SYN_Roundabout 004"
        with open(out / "episodes.csv") as fh:
            assert {int(r["recording"]) for r in csv.DictReader(fh)} == {4}
        outs.append(out)
    md = render(collect(outs[:1]))
    assert "| C on SYN_Roundabout 004 | SHAIL (smooth, 300) |" in md, md
    # one scene for C, several for A, one scene twice: refused, nothing written
    for argv, says in ((["--experiment", "C", "--scenario", str(SYNTHETIC_SCENARIO)], "two or more"),
                       (["--experiment", "A", "--scenario", str(SYNTHETIC_SCENARIO), str(second_scene)],
                        "--experiment C"),
                       (["--experiment", "C", "--scenario", str(second_scene), str(second_scene)], "twice")):
        bad = tmp_path / "bad"
        assert main(["train", "--model", "gail", "--steps", "300", "--out", str(bad)] + argv) == 2
        assert says in capsys.readouterr().err and not bad.exists()


@pytest.mark.integration
def test_zero_shot_evaluation_pools_recordings(tmp_path: Path) -> None:
    """``evaluate --recordings 1-3``: every test ego of each recording once, pooled in one summary,
    grouped in the table as where it was tested."""
    from shail_sumo.cli import main
    from shail_sumo.evaluation.table import collect

    out = tmp_path / "eval_idm_123"
    assert main(["evaluate", "--experiment", "B", "--model", "idm", "--scenario", str(SYNTHETIC_SCENARIO),
                 "--recordings", "1-3", "--max-egos", "2", "--out", str(out)]) == 0
    cfg = json.loads((out / "config.json").read_text())
    assert cfg["test_recordings"] == [1, 2, 3] and cfg["tested_on"] == "B on SYN_Roundabout 001-003"
    with open(out / "episodes.csv") as fh:
        eps = {(int(r["recording"]), int(r["ego"])) for r in csv.DictReader(fh)}
    assert sorted({r for r, _ in eps}) == [1, 2, 3] and len(eps) == 6
    summary = json.loads((out / "summary.json").read_text())
    assert summary["n_episodes"] == 6
    # the pooled summary's episodes are those of the single-recording evaluations
    one = tmp_path / "eval_idm_2"
    assert main(["evaluate", "--experiment", "B", "--model", "idm", "--scenario", str(SYNTHETIC_SCENARIO),
                 "--recording", "2", "--max-egos", "2", "--out", str(one)]) == 0
    with open(one / "episodes.csv") as fh:
        rows_one = [r for r in csv.DictReader(fh)]
    with open(out / "episodes.csv") as fh:
        rows_all = [r for r in csv.DictReader(fh) if r["recording"] == "2"]
    drop = ("episode",)
    assert [{k: v for k, v in r.items() if k not in drop} for r in rows_all] == \
        [{k: v for k, v in r.items() if k not in drop} for r in rows_one]
    assert "B on SYN_Roundabout 001-003" in collect([out])
    assert main(["evaluate", "--model", "idm", "--scenario", str(SYNTHETIC_SCENARIO), "--recordings", "3-9",
                 "--out", str(tmp_path / "x")]) == 2
    assert not (tmp_path / "x").exists()
