"""The SHAIL policy shipped with the package (``--run pretrained``): it loads and drives the embedded
synthetic scene and the first egos of every shared scene with recordings."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from shail_sumo.evaluation.evaluate import EvalConfig, evaluate
from shail_sumo.paths import PRETRAINED_RUN, SYNTHETIC_SCENARIO, run_path
from shared_data import cli_in_process

SHARED_SCENES = ("DR_USA_Roundabout_FT", "DR_USA_Roundabout_EP", "DR_USA_Intersection_EP0", "DR_USA_Intersection_MA")


def _drives(scenario: Path, out: Path, egos: int) -> dict:
    cfg = EvalConfig(str(scenario), model="shail", run_dir=str(PRETRAINED_RUN), max_egos=egos, test_recordings=(0,))
    summary = evaluate(cfg, out)
    assert summary["n_episodes"] == egos  # every ego's episode ran to its end
    return summary


def test_the_pretrained_run_is_shipped_and_named_by_the_word_pretrained() -> None:
    assert run_path("pretrained") == PRETRAINED_RUN and run_path("runs/x") == Path("runs/x")
    cfg = json.loads((PRETRAINED_RUN / "config.json").read_text())
    assert cfg["model"] == "shail" and (PRETRAINED_RUN / "policy.zip").is_file()
    assert (PRETRAINED_RUN / "README.md").read_text().count("shail-sumo") >= 1  # how it was made, how it scores


def test_the_pretrained_policy_drives_the_embedded_scene_and_export_fcd_takes_it(tmp_path: Path) -> None:
    summary = _drives(SYNTHETIC_SCENARIO, tmp_path / "eval", 3)
    assert summary["success_rate"] > 0.0
    trace = tmp_path / "ego.xml"
    res = cli_in_process("export-fcd", "--scenario", SYNTHETIC_SCENARIO, "--recording", "0", "--ego", "13", "--run",
                         "pretrained", "--out", trace)
    assert res.returncode == 0, res.stderr
    assert trace.is_file() and "<timestep" in trace.read_text()


@pytest.mark.parametrize("scene", SHARED_SCENES)
def test_the_pretrained_policy_drives_the_first_egos_of_every_shared_scene(scene: str, shared_scenario,
                                                                            tmp_path: Path) -> None:
    _drives(shared_scenario(scene, [0]), tmp_path / "eval", 2)
