"""``shail-sumo sweep``: Ray tasks for training runs and evaluations, skipping what is done, resuming
what was interrupted, recording what failed; on one node and on a two-node local cluster.

Everything runs on the synthetic scene with tiny settings. The fast tests use expert + bc (+ a
broken gail, + one gail run with a checkpoint for the kill test); ``-m slow`` adds the whole
``scenarios/tiny_sweep.toml`` (gail included) on one node and on a two-node cluster.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from shail_sumo.paths import REPO_ROOT, SYNTHETIC_SCENARIO

TINY = REPO_ROOT / "scenarios" / "tiny_sweep.toml"
PAPER = REPO_ROOT / "scenarios" / "paper.toml"

FAST = """
scenario = "{scenario}"
experiments = ["A"]
seeds = [1, 2]
[train]
cpus = 1
[eval]
cpus = 1
args = ["--max-egos", "3"]
[table]
figure = false
[models.expert]
model = "expert"
[models.bc]
model = "bc"
"""


def sweep(*args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "shail_sumo.cli", "sweep", *map(str, args)], capture_output=True,
                          text=True, timeout=timeout, cwd=REPO_ROOT)


def write(tmp: Path, name: str, text: str) -> Path:
    p = tmp / name
    p.write_text(text.format(scenario=SYNTHETIC_SCENARIO))
    return p


def status(d: Path) -> str | None:
    f = d / "status"
    return f.read_text().strip() if f.is_file() else None


def summaries(out: Path) -> dict[str, str]:
    return {str(p.parent.relative_to(out)): p.read_text() for p in sorted(out.rglob("eval/summary.json"))}


def snapshot(d: Path, skip_eval: bool) -> dict[str, tuple[str, int]]:
    """Every file under ``d``: (sha256, mtime_ns); ``skip_eval``: leave out ``d/eval/``."""
    return {str(p.relative_to(d)): (hashlib.sha256(p.read_bytes()).hexdigest(), p.stat().st_mtime_ns)
            for p in sorted(d.rglob("*")) if p.is_file() and not (skip_eval and p.relative_to(d).parts[0] == "eval")}


def session_pids(sid: int) -> list[int]:
    """Processes of session ``sid`` (the killed driver's: its Ray, its workers, their children)."""
    pids = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[3]) == sid and fields[0] != "Z":
            pids.append(int(stat.parent.name))
    return pids


@pytest.fixture(scope="module")
def broken_scenario(tmp_path_factory) -> Path:
    """The synthetic scenario without recording 000's route file: every training env raises."""
    d = tmp_path_factory.mktemp("broken") / "SYN_broken"
    shutil.copytree(SYNTHETIC_SCENARIO, d)
    (d / "recordings" / "000.rou.xml").unlink()
    return d


@pytest.fixture(scope="module")
def one_node(tmp_path_factory, broken_scenario) -> tuple[Path, subprocess.CompletedProcess, float]:
    """expert + bc (seeds 1, 2) + a gail whose env raises, on a local Ray of two CPUs."""
    tmp = tmp_path_factory.mktemp("one_node")
    cfg = write(tmp, "sweep.toml", FAST + f"""
[models.gail_broken]
model = "gail"
steps = 4096
seeds = [1]
scenario = "{broken_scenario}"
""")
    t0 = time.time()
    res = sweep("--config", cfg, "--out", tmp / "out", "--cpus", 2)
    return tmp / "out", res, time.time() - t0


def test_failed_run_is_recorded_and_the_others_finish(one_node) -> None:
    out, res, seconds = one_node
    assert res.returncode == 1, res.stdout + res.stderr
    broken = out / "A" / "gail_broken" / "seed_1"
    st = status(broken)
    assert st.startswith("failed: ") and "000.rou.xml" in st, st  # the env's own message, one line
    assert "\n" not in st
    assert not (broken / "eval").exists()  # its evaluation is not run
    for d in (out / "A" / "expert" / "eval", out / "A" / "bc" / "seed_1", out / "A" / "bc" / "seed_1" / "eval",
              out / "A" / "bc" / "seed_2", out / "A" / "bc" / "seed_2" / "eval"):
        assert status(d) == "done", d
    assert (out / "A" / "bc" / "seed_1" / "eval" / "summary.json").is_file()
    table = (out / "table.md").read_text()
    assert "| A | Expert |" in table and "| A | BC |" in table
    assert json.loads((out / "table.json").read_text())["A"]["bc"]["success_rate"]["n_seeds"] == 2
    assert json.loads((out / "sweep.json").read_text())["jobs"]
    print(f"one-node sweep (5 tasks + 1 failing): {seconds:.1f} s")

    shown = sweep("--status", out)
    assert shown.returncode == 0
    assert "gail_broken" in shown.stdout and "failed" in shown.stdout and "done" in shown.stdout


def test_second_run_skips_what_is_done(one_node) -> None:
    out, _, _ = one_node
    done = out / "A" / "bc" / "seed_1"
    before = snapshot(done, skip_eval=False)
    res = sweep("--config", out.parent / "sweep.toml", "--out", out, "--cpus", 2)
    assert res.returncode == 1  # the broken run fails again, the rest is skipped untouched
    assert snapshot(done, skip_eval=False) == before
    assert len([a for a in map(json.loads, (out / "A" / "gail_broken" / "seed_1" / "attempts.jsonl").read_text()
                                .splitlines()) if a["event"] == "start"]) == 2


def test_two_node_cluster_gives_the_same_summaries(one_node, tmp_path) -> None:
    from ray.cluster_utils import Cluster

    ref, _, _ = one_node
    cfg = write(tmp_path, "sweep.toml", FAST)
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "include_dashboard": False})
    try:
        cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        t0 = time.time()
        res = sweep("--config", cfg, "--out", tmp_path / "out", "--address", cluster.address)
        seconds = time.time() - t0
    finally:
        cluster.shutdown()
    assert res.returncode == 0, res.stdout + res.stderr
    got = summaries(tmp_path / "out")
    assert set(got) == {"A/expert/eval", "A/bc/seed_1/eval", "A/bc/seed_2/eval"}
    want = {k: v for k, v in summaries(ref).items() if k in got}
    assert got == want
    nodes = {a["node"] for f in (tmp_path / "out").rglob("attempts.jsonl")
             for a in map(json.loads, f.read_text().splitlines()) if a["event"] == "start"}
    assert len(nodes) == 2 and None not in nodes  # the tasks ran on both nodes
    print(f"two-node cluster sweep (5 tasks): {seconds:.1f} s")


def test_killed_driver_resumes_interrupted_run_and_leaves_finished_ones(tmp_path) -> None:
    cfg = write(tmp_path, "sweep.toml", FAST.replace("seeds = [1, 2]", "seeds = [1]") + """
[models.gail]
model = "gail"
steps = 30720   # checkpoints at 10,240 and 20,480 (every 5 rollouts), done at 30,720
""")
    out = tmp_path / "out"
    gail, expert, bc = out / "A" / "gail" / "seed_1", out / "A" / "expert" / "eval", out / "A" / "bc" / "seed_1"
    with (tmp_path / "driver.log").open("w") as log:
        driver = subprocess.Popen([sys.executable, "-m", "shail_sumo.cli", "sweep", "--config", str(cfg), "--out",
                                   str(out), "--cpus", "3"], stdout=log, stderr=subprocess.STDOUT, cwd=REPO_ROOT,
                                  start_new_session=True)
    try:
        deadline = time.time() + 300
        while time.time() < deadline:
            if driver.poll() is not None:
                pytest.fail(f"the sweep ended before it could be killed: {(tmp_path / 'driver.log').read_text()}")
            if status(expert) == status(bc) == "done" and (gail / "checkpoint" / "state.json").is_file():
                break
            time.sleep(0.2)
        else:
            pytest.fail("no checkpoint within 300 s")
        assert status(gail) == "running", "gail finished before the kill: raise its steps"
        os.killpg(driver.pid, signal.SIGKILL)
    finally:
        if driver.poll() is None:
            os.killpg(driver.pid, signal.SIGKILL)
        driver.wait()
    deadline = time.time() + 60
    while session_pids(driver.pid) and time.time() < deadline:  # Ray, its workers, the trainings: all die
        time.sleep(0.5)
    assert session_pids(driver.pid) == []
    killed_at = json.loads((gail / "checkpoint" / "state.json").read_text())["steps"]
    assert 0 < killed_at < 30720
    finished = {d: snapshot(d, skip_eval=d.name != "eval")
                for d in [p.parent for p in out.rglob("status")] if status(d) == "done"}
    assert expert in finished and bc in finished

    res = sweep("--config", cfg, "--out", out, "--cpus", 3)
    assert res.returncode == 0, res.stdout + res.stderr
    for d, snap in finished.items():  # same bytes, same mtimes
        assert snapshot(d, skip_eval=d.name != "eval") == snap, d
    starts = [a for a in map(json.loads, (gail / "attempts.jsonl").read_text().splitlines()) if a["event"] == "start"]
    assert [a["mode"] for a in starts] == ["fresh", f"resume from checkpoint at {killed_at} low-level steps"]
    assert starts[1]["resumed_from"] == killed_at
    assert "resumed and trained gail to 30720 steps" in (gail / "train.log").read_text()
    assert json.loads((gail / "checkpoint" / "state.json").read_text())["steps"] >= 30720
    for d in (gail, gail / "eval", bc, bc / "eval", expert):
        assert status(d) == "done", d
    assert (out / "table.md").is_file()


@pytest.mark.parametrize("extra, needle", [
    ("[models.gail]\nmodel = \"gail\"\nstep = 4096\n", "models.gail: unknown key 'step'; did you mean 'steps'?"),
    ("[models.foo]\nmodel = \"ppo\"\n", "models.foo.model: 'ppo' is unknown"),
    ("[models.bc2]\nmodel = \"bc\"\nsteps = 10\n", "models.bc2.steps: bc trains to early stopping"),
    ("[models.idm]\nseeds = [1]\n", "models.idm.seeds: idm is a baseline"),
    ("[models.h]\nmodel = \"hail\"\nargs = [\"--options\", \"wobbly\"]\n", "not valid for 'shail-sumo train'"),
    ("[models.h]\nmodel = \"hail\"\nargs = [\"--seed\", \"3\"]\n",
     "--seed is set by the sweep; set it with the key seeds"),
])
def test_bad_config_exits_2_with_one_line(tmp_path, extra: str, needle: str) -> None:
    cfg = write(tmp_path, "bad.toml", FAST + extra)
    res = sweep("--config", cfg, "--out", tmp_path / "out")
    assert res.returncode == 2
    assert res.stderr.count("\n") == 1 and res.stderr.startswith("shail-sumo sweep: error: "), res.stderr
    assert needle in res.stderr, res.stderr
    assert not (tmp_path / "out").exists()


def test_bad_config_cases_in_process(tmp_path) -> None:
    from shail_sumo.errors import ConfigError, InputError
    from shail_sumo.training.sweep import load_config

    with pytest.raises(ConfigError, match="scenario: 'nowhere' is not a converted scenario"):
        load_config(write(tmp_path, "a.toml", FAST.replace("{scenario}", "nowhere")))
    with pytest.raises(ConfigError, match=r"experiments: \['C'\]"):
        load_config(write(tmp_path, "b.toml", FAST.replace('["A"]', '["C"]')))
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(write(tmp_path, "c.toml", "scenario = "))
    with pytest.raises(ConfigError, match="Ray takes fractions of a CPU only below 1"):
        load_config(write(tmp_path, "d.toml", FAST.replace("cpus = 1\n[eval]", "cpus = 1.5\n[eval]")))
    with pytest.raises(InputError, match="cannot be read"):
        load_config(tmp_path / "missing.toml")


def test_configs_in_the_repository_are_valid() -> None:
    from shail_sumo.training.sweep import load_config, plan

    tiny = load_config(TINY)
    assert [m.name for m in tiny.models] == ["expert", "bc", "gail"]
    if not (REPO_ROOT / "out" / "FT" / "manifest.json").is_file():
        pytest.skip("scenarios/paper.toml needs the converted FT scenario in out/FT")
    jobs = plan(load_config(PAPER), Path("/tmp/paper"))
    trains = [j for j in jobs if j.kind == "train"]
    # A: bc, gail, hail, shail smooth x 5; shail constant and three ablations x 3; B: bc, gail, hail, shail x 5;
    # SHAIL smooth at 2 M steps, A and B x 5
    assert len(trains) == 4 * 5 + 4 * 3 + 4 * 5 + 2 * 5
    assert len([j for j in jobs if j.kind == "eval"]) == len(trains) + 6


@pytest.mark.slow
def test_tiny_sweep_on_one_node_and_on_a_two_node_cluster(tmp_path) -> None:
    """The whole of scenarios/tiny_sweep.toml (gail included) to completion, then on a cluster."""
    from ray.cluster_utils import Cluster

    t0 = time.time()
    res = sweep("--config", TINY, "--out", tmp_path / "one", "--cpus", 2)
    one_s = time.time() - t0
    assert res.returncode == 0, res.stdout + res.stderr
    jobs = json.loads((tmp_path / "one" / "sweep.json").read_text())["jobs"]
    assert len(jobs) == 9 and all(status(Path(j["dir"])) == "done" for j in jobs)
    assert (tmp_path / "one" / "table.md").is_file()
    cluster = Cluster(initialize_head=True, head_node_args={"num_cpus": 1, "include_dashboard": False})
    try:
        cluster.add_node(num_cpus=1)
        cluster.wait_for_nodes()
        t0 = time.time()
        res = sweep("--config", TINY, "--out", tmp_path / "two", "--address", cluster.address)
        two_s = time.time() - t0
    finally:
        cluster.shutdown()
    assert res.returncode == 0, res.stdout + res.stderr
    assert summaries(tmp_path / "two") == summaries(tmp_path / "one") and len(summaries(tmp_path / "one")) == 5
    print(f"tiny sweep: one node (2 CPUs) {one_s:.1f} s, two-node cluster (1 + 1 CPUs) {two_s:.1f} s")


def test_failure_reason_picks_the_real_error() -> None:
    from shail_sumo.training.sweep import failure_reason

    env = "OSError: Error reading file 'x/000.rou.xml': No such file or directory"
    pipe = "BrokenPipeError: [Errno 32] Broken pipe"  # the trainer's, after its env worker died of the above
    assert failure_reason(["Traceback (most recent call last):", env, "  File ...", pipe], 1) == env
    assert failure_reason(["Traceback", env, "shail-sumo train: error: --steps 0: give a positive number"], 2) \
        == "--steps 0: give a positive number"
    assert failure_reason(["shail_sumo.sim.session.SimulationError: SUMO died"], 1) \
        == "shail_sumo.sim.session.SimulationError: SUMO died"
    assert failure_reason(["some output", "last words"], 3) == "last words"
    assert failure_reason([], 4) == "the command exited with code 4 and no message"
    assert failure_reason(["x"], -9) == "the command was killed by SIGKILL; last: x"
