"""The evaluation protocol on the synthetic scene (the FT runs are in docs and benchmarks)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from shail_sumo.errors import ConfigError
from shail_sumo.evaluation.evaluate import EvalConfig, evaluate
from shail_sumo.evaluation.metrics import read_episodes_csv
from shail_sumo.paths import SYNTHETIC_SCENARIO

REPO = Path(__file__).resolve().parents[1]


def test_evaluate_reproduces_a_saved_summary_bit_for_bit(tmp_path: Path) -> None:
    cfg = EvalConfig(str(SYNTHETIC_SCENARIO), "A", "idm", max_egos=6)
    first = evaluate(cfg, tmp_path / "a")
    second = evaluate(cfg, tmp_path / "b")
    assert (tmp_path / "a" / "summary.json").read_bytes() == (tmp_path / "b" / "summary.json").read_bytes()
    assert first == second and first["n_episodes"] == 6
    eps = read_episodes_csv(tmp_path / "a" / "episodes.csv")
    assert len(eps) == 6 and all(e.n_steps > 0 for e in eps)
    assert set(json.loads((tmp_path / "a" / "summary.json").read_text())) >= {
        "success_rate", "travel_distance", "rmse_10s", "delta_v_avg", "accel_jsd"}


def test_expert_scores_itself_perfectly(tmp_path: Path) -> None:
    s = evaluate(EvalConfig(str(SYNTHETIC_SCENARIO), "A", "expert", max_egos=8), tmp_path)
    assert s["success_rate"] == 1.0  # measured: the recorded drivers do not crash in the reactive replay
    assert s["rmse_10s"] == 0.0 and s["delta_v_avg"] == 0.0 and s["accel_jsd"] == 0.0


def test_config_errors_and_cli(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="experiment 'C'"):
        EvalConfig(str(SYNTHETIC_SCENARIO), "C")
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "evaluate", "--model", "idm", "--scenario",
                           str(SYNTHETIC_SCENARIO), "--out", str(tmp_path / "o"), "--max-egos", "3"],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert "success_rate" in proc.stdout and (tmp_path / "o" / "summary.json").is_file()
