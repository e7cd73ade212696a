"""The evaluation protocol on the synthetic scene (the FT runs are in docs and benchmarks)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest
from shared_data import cli_in_process

from shail_sumo.errors import ConfigError
from shail_sumo.evaluation.evaluate import EvalConfig, evaluate
from shail_sumo.evaluation.metrics import read_episodes_csv
from shail_sumo.paths import SYNTHETIC_SCENARIO

REPO = Path(__file__).resolve().parents[1]


@pytest.mark.integration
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


@pytest.mark.integration
def test_expert_scores_itself_perfectly(tmp_path: Path) -> None:
    s = evaluate(EvalConfig(str(SYNTHETIC_SCENARIO), "A", "expert", max_egos=8), tmp_path)
    assert s["success_rate"] == 1.0  # measured: the recorded drivers do not crash in the reactive replay
    assert s["rmse_10s"] == 0.0 and s["delta_v_avg"] == 0.0 and s["accel_jsd"] == 0.0


@pytest.mark.integration
def test_config_errors_and_cli(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="experiment 'D'"):
        EvalConfig(str(SYNTHETIC_SCENARIO), "D")
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "evaluate", "--model", "idm", "--scenario",
                           str(SYNTHETIC_SCENARIO), "--out", str(tmp_path / "o"), "--max-egos", "3"],
                          capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    assert "success_rate" in proc.stdout and (tmp_path / "o" / "summary.json").is_file()


@pytest.mark.integration
def test_train_bc_then_evaluate_the_run(tmp_path: Path) -> None:
    import shutil

    scn = tmp_path / "scn"
    shutil.copytree(SYNTHETIC_SCENARIO, scn)
    run = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "train", "--model", "bc", "--experiment", "A",
                           "--scenario", str(scn), "--seed", "3", "--max-epochs", "4", "--out", str(run)], capture_output=True,
                          text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    run_cfg = json.loads((run / "config.json").read_text())
    assert (run / "policy.pt").is_file() and run_cfg["model"] == "bc" and run_cfg["bc"]["max_epochs"] == 4
    out = tmp_path / "ev"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "evaluate", "--run", str(run), "--scenario", str(scn),
                           "--out", str(out), "--max-egos", "10"], capture_output=True, text=True, cwd=REPO)
    assert proc.returncode == 0, proc.stderr
    s = json.loads((out / "summary.json").read_text())
    assert s["n_episodes"] == 10 and 0.0 <= s["success_rate"] <= 1.0 and s["travel_distance"] > 10.0
    proc = cli_in_process("evaluate", "--run", tmp_path, "--scenario", scn, "--out", out)
    assert proc.returncode == 2 and "not a training run" in proc.stderr


def test_table_aggregates_seeds(tmp_path: Path) -> None:
    from shail_sumo.evaluation.table import collect, render

    base = {"success_rate": 0.5, "travel_distance": 60.0, "rmse_10s": 10.0, "rmse_10s_survivors": 9.0,
            "delta_v_avg": 1.0, "accel_jsd": 0.02}
    for seed, sr in ((1, 0.6), (2, 0.8)):
        d = tmp_path / f"bc{seed}"
        d.mkdir()
        (d / "summary.json").write_text(json.dumps({**base, "success_rate": sr}))
        (d / "config.json").write_text(json.dumps({"experiment": "A", "model": "bc"}))
    d = tmp_path / "idm"
    d.mkdir()
    (d / "summary.json").write_text(json.dumps(base))
    (d / "config.json").write_text(json.dumps({"experiment": "A", "model": "idm"}))
    res = collect(sorted(tmp_path.iterdir()))
    assert res["A"]["bc"]["success_rate"] == {"mean": 0.7, "two_sigma": pytest.approx(0.2), "n_seeds": 2}
    md = render(res, "md")
    assert "| A | IDM | 50.0 | 60.0 | 10.0 | 1.00 | 0.020 |" in md
    assert "70.0 ± 20.0" in md and md.index("IDM") < md.index("BC")
    assert r"70.0 $\pm$ 20.0" in render(res, "latex")
    # --merge keeps the rows of an earlier results JSON that these runs do not have
    old = tmp_path.parent / f"{tmp_path.name}_old.json"
    old.write_text(json.dumps({"A": {"gail": res["A"]["bc"], "idm": {**res["A"]["idm"], "n": "old"}},
                               "B": {"bc": res["A"]["bc"]}}))
    proc = cli_in_process("table", *sorted(tmp_path.iterdir()), "--merge", old)
    assert proc.returncode == 0 and "| A | GAIL | 70.0 ± 20.0" in proc.stdout and "| B | BC |" in proc.stdout
    assert proc.stdout.count("| A | IDM | 50.0") == 1
    proc = cli_in_process("table", tmp_path)
    assert proc.returncode == 2 and "not an evaluation directory" in proc.stderr


@pytest.mark.integration
def test_table_figure_draws_the_pooled_accelerations(tmp_path: Path) -> None:
    import numpy as np

    from shail_sumo.evaluation.figures import pooled_accelerations, results_figure
    from shail_sumo.evaluation.table import collect

    run = tmp_path / "idm"
    evaluate(EvalConfig(str(SYNTHETIC_SCENARIO), "A", "idm", max_egos=3), run)
    acc = pooled_accelerations([run])
    eps = read_episodes_csv(run / "episodes.csv")
    assert np.array_equal(acc[("A", "idm")], np.concatenate([e.step_accel for e in eps]))
    assert acc[("A", "expert")].size > 0  # the expert replays stored beside the run
    out = results_figure(collect([run]), [run], tmp_path / "fig" / "results.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 10_000


@pytest.mark.heavy
@pytest.mark.integration
def test_demo_converts_replays_trains_evaluates_and_draws(tmp_path: Path) -> None:
    """The whole demo with the smallest budgets (make demo runs it with the defaults)."""
    out = tmp_path / "demo"
    proc = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "demo", "--out", str(out), "--steps", "2048",
                           "--egos", "2", "--envs", "2"], capture_output=True, text=True, cwd=REPO, timeout=1200)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (out / "scenario" / "manifest.json").is_file()
    assert "headless SUMO replay of recording 000" in proc.stdout
    rows = [line for line in proc.stdout.splitlines() if line.startswith("| A |")]
    assert [r.split("|")[2].strip() for r in rows] == ["Expert", "IDM", "SUMO", "GAIL", "SHAIL (smooth, 2048)"]
    assert rows[0].split("|")[3].strip() == "100.0"  # the expert never crashes on these egos
    for fig in ("results.png", "training_curves.png", "shail_safety.png"):
        assert (out / "figures" / fig).stat().st_size > 10_000, fig
    assert list((out / "figures").glob("episode_ego*.gif")) and (out / "table.json").is_file()
    assert "everything is in" in " ".join(proc.stdout.split())


@pytest.mark.integration
def test_expert_from_reuses_the_expert_episodes_and_gives_the_same_summary(tmp_path: Path) -> None:
    from shail_sumo.errors import InputError

    expert = EvalConfig(str(SYNTHETIC_SCENARIO), "A", "expert", max_egos=3)
    evaluate(expert, tmp_path / "expert")
    idm = EvalConfig(str(SYNTHETIC_SCENARIO), "A", "idm", max_egos=4)
    evaluate(idm, tmp_path / "plain")
    evaluate(idm, tmp_path / "reused", expert_from=tmp_path / "expert")  # 3 egos reused, the 4th run
    for name in ("summary.json", "episodes.csv", "expert_episodes.csv"):
        assert (tmp_path / "plain" / name).read_bytes() == (tmp_path / "reused" / name).read_bytes(), name
    assert json.loads((tmp_path / "reused" / "config.json").read_text())["expert_episodes_from"] == str(
        tmp_path / "expert")
    assert "expert_episodes_from" not in json.loads((tmp_path / "plain" / "config.json").read_text())
    # an evaluation of the model also carries the expert's episodes: reusable in turn
    evaluate(idm, tmp_path / "again", expert_from=tmp_path / "reused")
    assert (tmp_path / "plain" / "summary.json").read_bytes() == (tmp_path / "again" / "summary.json").read_bytes()
    with pytest.raises(InputError, match="reactive=True"):
        evaluate(EvalConfig(str(SYNTHETIC_SCENARIO), "A", "idm", reactive=False, max_egos=2), tmp_path / "x",
                 expert_from=tmp_path / "expert")
    with pytest.raises(InputError, match="no readable config.json"):
        evaluate(idm, tmp_path / "y", expert_from=tmp_path / "nowhere")
    assert not (tmp_path / "x").exists() and not (tmp_path / "y").exists()
