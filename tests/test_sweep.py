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

from shared_data import made_once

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


SLOW_TIMEOUT = 1800  # the slow tests' guard against a hang (the C test took 490 s on a machine ~3x slower than usual)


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


@pytest.fixture(scope="session")
def broken_scenario(tmp_path_factory) -> Path:
    """The synthetic scenario without recording 000's route file: every training env raises."""
    def make(d: Path) -> None:
        shutil.copytree(SYNTHETIC_SCENARIO, d / "SYN_broken")
        (d / "SYN_broken" / "recordings" / "000.rou.xml").unlink()

    return made_once(tmp_path_factory, "sweep_broken_scenario", make) / "SYN_broken"


@pytest.fixture(scope="session")
def one_node(tmp_path_factory, broken_scenario) -> tuple[Path, subprocess.CompletedProcess, float]:
    """expert + bc (seeds 1, 2) + a gail whose env raises, on a local Ray of two CPUs; made once per
    test run (the tests that take it read it; the one that sweeps again works on a copy)."""
    def make(tmp: Path) -> None:
        cfg = write(tmp, "sweep.toml", FAST + f"""
[models.gail_broken]
model = "gail"
steps = 4096
seeds = [1]
scenario = "{broken_scenario}"
""")
        t0 = time.time()
        res = sweep("--config", cfg, "--out", tmp / "out", "--cpus", 2)
        (tmp / "result.json").write_text(json.dumps({"returncode": res.returncode, "stdout": res.stdout,
                                                     "stderr": res.stderr, "seconds": time.time() - t0}))

    tmp = made_once(tmp_path_factory, "sweep_one_node", make)
    r = json.loads((tmp / "result.json").read_text())
    return tmp / "out", subprocess.CompletedProcess(["sweep"], r["returncode"], r["stdout"], r["stderr"]), r["seconds"]


@pytest.mark.integration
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


@pytest.mark.integration
def test_second_run_skips_what_is_done(one_node, tmp_path) -> None:
    first, _, _ = one_node
    out = tmp_path / "out"
    shutil.copytree(first, out)  # the copy is swept again: the other tests read the first run as it was
    done = out / "A" / "bc" / "seed_1"
    before = snapshot(done, skip_eval=False)
    res = sweep("--config", first.parent / "sweep.toml", "--out", out, "--cpus", 2)
    assert res.returncode == 1  # the broken run fails again, the rest is skipped untouched
    assert snapshot(done, skip_eval=False) == before
    assert len([a for a in map(json.loads, (out / "A" / "gail_broken" / "seed_1" / "attempts.jsonl").read_text()
                                .splitlines()) if a["event"] == "start"]) == 2


@pytest.mark.heavy
@pytest.mark.integration
def test_two_node_cluster_gives_the_same_summaries(one_node, tmp_path) -> None:
    from ray.cluster_utils import Cluster

    ref, _, _ = one_node
    cfg = write(tmp_path, "sweep.toml", FAST.replace("seeds = [1, 2]", "seeds = [1]"))  # the expert and bc at once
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
    assert set(got) == {"A/expert/eval", "A/bc/seed_1/eval"}
    want = {k: v for k, v in summaries(ref).items() if k in got}
    assert got == want
    nodes = {a["node"] for f in (tmp_path / "out").rglob("attempts.jsonl")
             for a in map(json.loads, f.read_text().splitlines()) if a["event"] == "start"}
    assert len(nodes) == 2 and None not in nodes  # the tasks ran on both nodes
    print(f"two-node cluster sweep (3 tasks): {seconds:.1f} s")


@pytest.mark.heavy
@pytest.mark.integration
def test_killed_driver_resumes_interrupted_run_and_leaves_finished_ones(tmp_path) -> None:
    cfg = write(tmp_path, "sweep.toml", FAST.replace("seeds = [1, 2]", "seeds = [1]") + """
[models.gail]
model = "gail"
steps = 20480   # 2 envs x 256 a rollout: a checkpoint every 4 rollouts (2,048 steps), done at 20,480
args = ["--envs", "2", "--checkpoint-every", "4"]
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
    assert 0 < killed_at < 20480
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
    assert "resumed and trained gail to 20480 steps" in (gail / "train.log").read_text()
    assert json.loads((gail / "checkpoint" / "state.json").read_text())["steps"] >= 20480
    for d in (gail, gail / "eval", bc, bc / "eval", expert):
        assert status(d) == "done", d
    assert (out / "table.md").is_file()


@pytest.mark.parametrize("extra, needle", [
    ("[models.gail]\nmodel = \"gail\"\nstep = 4096\n", "models.gail: unknown key 'step'; did you mean 'steps'?"),
    ("[models.foo]\nmodel = \"ppo\"\n", "models.foo.model: 'ppo' is unknown"),
    ("[models.bc2]\nmodel = \"bc\"\nsteps = 10\n", "models.bc2.steps: bc trains to early stopping"),
    ("[models.idm]\nseeds = [1]\n", "models.idm.seeds: idm is a baseline"),
    ("[models.g]\nmodel = \"gail\"\nargs = [\"--max-epochs\", \"5\"]\n",
     "models.g.args: --max-epochs is for bc; gail trains for a number of steps"),
    ("[models.b]\nmodel = \"bc\"\nargs = [\"--max-epochs\", \"0\"]\n", "models.b.args: --max-epochs 0: give a positive"),
    ("[models.h]\nmodel = \"hail\"\nargs = [\"--options\", \"wobbly\"]\n", "not valid for 'shail-sumo train'"),
    ("[models.h]\nmodel = \"hail\"\nargs = [\"--seed\", \"3\"]\n",
     "--seed is set by the sweep; set it with the key seeds"),
    ("[[zero_shot]]\nexperiment = \"A\"\nscenario = \"{scenario}\"\nrecording = \"0-4\"\n",
     "[[zero_shot]] #1: unknown key 'recording'; did you mean 'recordings'?"),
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
    with pytest.raises(ConfigError, match=r"experiments: \['D'\]: give a non-empty list of distinct experiments out "
                                          "of A, B, C"):
        load_config(write(tmp_path, "b.toml", FAST.replace('["A"]', '["D"]')))
    with pytest.raises(ConfigError, match="not valid TOML"):
        load_config(write(tmp_path, "c.toml", "scenario = "))
    with pytest.raises(ConfigError, match="Ray takes fractions of a CPU only below 1"):
        load_config(write(tmp_path, "d.toml", FAST.replace("cpus = 1\n[eval]", "cpus = 1.5\n[eval]")))
    with pytest.raises(InputError, match="cannot be read"):
        load_config(tmp_path / "missing.toml")


def test_configs_in_the_repository_are_valid(tmp_path: Path) -> None:
    from shail_sumo.training.sweep import load_config, plan

    tiny = load_config(TINY)
    assert [m.name for m in tiny.models] == ["expert", "bc", "gail"]
    # paper.toml names out/FT and out/EP; the plan depends on the config alone, so the embedded scene
    # (five recordings too) stands in for both
    text = PAPER.read_text()
    assert '"out/FT"' in text and '"out/EP"' in text
    for scene in ("FT", "EP"):
        shutil.copytree(SYNTHETIC_SCENARIO, tmp_path / scene, ignore=shutil.ignore_patterns("expert"))
        text = text.replace(f'"out/{scene}"', f'"{tmp_path / scene}"')
    (tmp_path / "paper.toml").write_text(text)
    jobs = plan(load_config(tmp_path / "paper.toml"), Path("/tmp/paper"))
    trains = [j for j in jobs if j.kind == "train"]
    evals = [j for j in jobs if j.kind == "eval"]
    # A: bc, gail, hail, shail smooth x 5; shail constant and three ablations x 3; B: bc, gail, hail, shail x 5;
    # SHAIL smooth at 2 M steps, A, B and C x 5; C: bc, gail, hail x 5
    assert len(trains) == 4 * 5 + 4 * 3 + 4 * 5 + 3 * 5 + 3 * 5
    ab = [j for j in evals if j.experiment in ("A", "B") and j.test is None]
    c = [j for j in evals if j.experiment == "C"]
    zero = [j for j in evals if Path(j.dir).name.startswith("zero_shot_")]
    assert len(ab) == len(trains) - 4 * 5 + 6  # A and B: one per training run, expert, idm, sumo once each
    assert len(c) == 2 * (4 * 5 + 3)  # C: FT and EP of BC, GAIL, HAIL, SHAIL (smooth, 2M) x 5 and of 3 baselines
    assert len(zero) == 3 + 5 * 5  # B on EP 0-4: 3 baselines, BC, GAIL, HAIL, SHAIL smooth, SHAIL 2M x 5
    assert len(evals) == len(ab) + len(c) + len(zero)
    assert {Path(j.dir).name for j in c} == {"eval_FT", "eval_EP"}
    assert {Path(j.dir).name for j in zero} == {"zero_shot_EP_0-4"}
    # [eval] reuse_expert: every other evaluation reuses the expert's episodes of its own test
    experts = {j.dir: j for j in evals if j.model == "expert"}
    assert len(experts) == 2 + 2 + 1 and all(j.expert_dir is None for j in experts.values())
    for j in evals:
        if j.model != "expert":
            e = experts[j.expert_dir]
            assert j.argv[-2:] == ("--expert-from", e.dir) and j.experiment == e.experiment and j.test == e.test
            assert j.argv[j.argv.index("--scenario") + 1] == e.argv[e.argv.index("--scenario") + 1]


# ------------------------------------------------------- experiment C and [[zero_shot]]: the plan only

C_AND_ZERO_SHOT = """
scenario = "{scenario}"
c_scenarios = ["{scenario}", "{second}"]
experiments = ["A"]
seeds = [1, 2]
[eval]
args = ["--max-egos", "3"]
[table]
figure = false
[models.expert]
model = "expert"
experiments = ["A", "C"]
[models.bc]
model = "bc"
experiments = ["C"]
seeds = [1]
[models.gail]
model = "gail"
steps = 4096
[[zero_shot]]
experiment = "A"
scenario = "{second}"
recordings = "1,3"
"""


@pytest.fixture(scope="session")
def second_scene(tmp_path_factory) -> Path:
    """A copy of the synthetic scene under another directory name: experiment C's second scene."""
    d = tmp_path_factory.mktemp("scenes") / "SYN_Copy"
    shutil.copytree(SYNTHETIC_SCENARIO, d)
    return d


def write_config(tmp: Path, text: str, second: Path, name: str = "c_zero_shot.toml") -> Path:
    p = tmp / name
    p.write_text(text.replace("{scenario}", str(SYNTHETIC_SCENARIO)).replace("{second}", str(second)))
    return p


def argvs(jobs) -> list[tuple[str, ...]]:
    return [j.argv for j in jobs]


def test_plan_without_c_or_zero_shot_keys(tmp_path) -> None:
    """tiny_sweep.toml, without c_scenarios and [[zero_shot]], plans experiment A only: these jobs in this
    order, with these argv, directories, dependencies, keys and sweep_run.json specs, and no test scene."""
    from shail_sumo.training.sweep import load_config, plan

    out = tmp_path / "out"
    cfg = load_config(TINY)
    assert cfg.c_scenarios == () and cfg.zero_shot == ()
    jobs = plan(cfg, out)
    s, o = str(SYNTHETIC_SCENARIO), str(out.resolve())
    want = [
        ("train", "--model", "gail", "--experiment", "A", "--scenario", s, "--seed", "1", "--steps", "4096",
         "--out", f"{o}/A/gail/seed_1"),
        ("train", "--model", "gail", "--experiment", "A", "--scenario", s, "--seed", "2", "--steps", "4096",
         "--out", f"{o}/A/gail/seed_2"),
        ("train", "--model", "bc", "--experiment", "A", "--scenario", s, "--seed", "1", "--out", f"{o}/A/bc/seed_1"),
        ("train", "--model", "bc", "--experiment", "A", "--scenario", s, "--seed", "2", "--out", f"{o}/A/bc/seed_2"),
        ("evaluate", "--experiment", "A", "--model", "expert", "--scenario", s, "--out", f"{o}/A/expert/eval",
         "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/bc/seed_1", "--scenario", s, "--out",
         f"{o}/A/bc/seed_1/eval", "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/bc/seed_2", "--scenario", s, "--out",
         f"{o}/A/bc/seed_2/eval", "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/gail/seed_1", "--scenario", s, "--out",
         f"{o}/A/gail/seed_1/eval", "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/gail/seed_2", "--scenario", s, "--out",
         f"{o}/A/gail/seed_2/eval", "--max-egos", "3"),
    ]
    assert argvs(jobs) == want
    assert [j.dir for j in jobs] == [a[a.index("--out") + 1] for a in want]
    assert [j.train_dir for j in jobs] == [None] * 5 + [f"{o}/A/bc/seed_1", f"{o}/A/bc/seed_2",
                                                        f"{o}/A/gail/seed_1", f"{o}/A/gail/seed_2"]
    assert [j.key for j in jobs] == ["A gail seed 1 train", "A gail seed 2 train", "A bc seed 1 train",
                                     "A bc seed 2 train", "A expert eval", "A bc seed 1 eval", "A bc seed 2 eval",
                                     "A gail seed 1 eval", "A gail seed 2 eval"]
    assert all(j.test is None and "test" not in j.record() for j in jobs)  # sweep.json lists no test for them
    assert jobs[5].spec() == {"kind": "eval", "experiment": "A", "name": "bc", "model": "bc", "seed": 1,
                              "argv": ["evaluate", "--experiment", "A", "--run", "<TRAIN>", "--scenario", s,
                                       "--out", "<RUN>", "--max-egos", "3"]}


def test_plan_of_experiment_c(tmp_path, second_scene) -> None:
    from shail_sumo.training.sweep import load_config, plan

    cfg = load_config(write_config(tmp_path, C_AND_ZERO_SHOT, second_scene))
    s1, s2 = str(SYNTHETIC_SCENARIO), str(second_scene.resolve())
    assert cfg.c_scenarios == (s1, s2)
    out = tmp_path / "out"
    o = str(out.resolve())
    jobs = [j for j in plan(cfg, out) if j.experiment == "C"]
    assert [(j.kind, j.name, j.seed) for j in jobs] == [("train", "bc", 1)] + [("eval", "expert", None)] * 2 \
        + [("eval", "bc", 1)] * 2
    train = jobs[0]
    assert train.argv == ("train", "--model", "bc", "--experiment", "C", "--scenario", s1, s2, "--seed", "1",
                          "--out", f"{o}/C/bc/seed_1")
    assert train.dir == f"{o}/C/bc/seed_1" and train.test is None
    assert argvs(jobs[1:]) == [
        ("evaluate", "--experiment", "C", "--model", "expert", "--scenario", s1, "--out",
         f"{o}/C/expert/eval_SYN_Roundabout", "--max-egos", "3"),
        ("evaluate", "--experiment", "C", "--model", "expert", "--scenario", s2, "--out",
         f"{o}/C/expert/eval_SYN_Copy", "--max-egos", "3"),
        ("evaluate", "--experiment", "C", "--run", f"{o}/C/bc/seed_1", "--scenario", s1, "--out",
         f"{o}/C/bc/seed_1/eval_SYN_Roundabout", "--max-egos", "3"),
        ("evaluate", "--experiment", "C", "--run", f"{o}/C/bc/seed_1", "--scenario", s2, "--out",
         f"{o}/C/bc/seed_1/eval_SYN_Copy", "--max-egos", "3"),
    ]
    assert [j.dir for j in jobs[1:]] == [f"{o}/C/expert/eval_SYN_Roundabout", f"{o}/C/expert/eval_SYN_Copy",
                                         f"{o}/C/bc/seed_1/eval_SYN_Roundabout", f"{o}/C/bc/seed_1/eval_SYN_Copy"]
    assert [j.train_dir for j in jobs[1:]] == [None, None, train.dir, train.dir]
    assert [j.test for j in jobs[1:]] == ["SYN_Roundabout 004", "SYN_Copy 004"] * 2
    assert jobs[4].key == "C bc seed 1 eval on SYN_Copy 004"
    # A is planned on the one scenario
    a = [j for j in plan(cfg, out) if j.experiment == "A" and j.kind == "train"]
    assert [j.argv[j.argv.index("--scenario") + 1:j.argv.index("--seed")] for j in a] == [(s1,), (s1,)]
    from shail_sumo.cli import build_parser

    for j in plan(cfg, out):  # every command parses as the CLI's
        build_parser().parse_args(list(j.argv))


def test_plan_of_zero_shot_tests(tmp_path, second_scene) -> None:
    from shail_sumo.training.sweep import load_config, plan

    cfg = load_config(write_config(tmp_path, C_AND_ZERO_SHOT, second_scene))
    (z,) = cfg.zero_shot
    assert (z.experiment, z.recordings, z.numbers, z.models, z.tag) == ("A", "1,3", (1, 3), ("expert", "gail"),
                                                                         "SYN_Copy_1,3")
    out = tmp_path / "out"
    o, s2 = str(out.resolve()), str(second_scene.resolve())
    jobs = plan(cfg, out)
    zero = [j for j in jobs if Path(j.dir).name.startswith("zero_shot_")]
    assert jobs[-len(zero):] == zero  # after every other evaluation
    assert argvs(zero) == [
        ("evaluate", "--experiment", "A", "--model", "expert", "--scenario", s2, "--recordings", "1,3", "--out",
         f"{o}/A/expert/zero_shot_SYN_Copy_1,3", "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/gail/seed_1", "--scenario", s2, "--recordings", "1,3",
         "--out", f"{o}/A/gail/seed_1/zero_shot_SYN_Copy_1,3", "--max-egos", "3"),
        ("evaluate", "--experiment", "A", "--run", f"{o}/A/gail/seed_2", "--scenario", s2, "--recordings", "1,3",
         "--out", f"{o}/A/gail/seed_2/zero_shot_SYN_Copy_1,3", "--max-egos", "3"),
    ]
    trains = {j.dir: j for j in jobs if j.kind == "train"}
    assert zero[0].train_dir is None and zero[0].seed is None
    for j, seed in zip(zero[1:], (1, 2)):  # waits for its training run, as the run's own evaluation does
        assert j.train_dir == f"{o}/A/gail/seed_{seed}" and trains[j.train_dir].argv[:3] == ("train", "--model", "gail")
        assert j.seed == seed and j.dir.startswith(j.train_dir + "/")
    assert {j.test for j in zero} == {"SYN_Copy 001,003 (zero-shot)"}
    # models = [...] picks (in the config's order); an entry for C tests C's runs
    extra = C_AND_ZERO_SHOT + "[[zero_shot]]\nexperiment = \"C\"\nscenario = \"{scenario}\"\nrecordings = \"0 - 2\"\n" \
                  "models = [\"bc\", \"expert\"]\n"
    cfg = load_config(write_config(tmp_path, extra, second_scene, "more.toml"))
    assert cfg.zero_shot[1].models == ("expert", "bc") and cfg.zero_shot[1].tag == "SYN_Roundabout_0-2"
    more = [j.dir for j in plan(cfg, out) if Path(j.dir).name == "zero_shot_SYN_Roundabout_0-2"]
    assert more == [f"{o}/C/expert/zero_shot_SYN_Roundabout_0-2", f"{o}/C/bc/seed_1/zero_shot_SYN_Roundabout_0-2"]


def test_plan_reusing_the_expert(tmp_path, second_scene) -> None:
    """[eval] reuse_expert = true: each evaluation of a test set the expert evaluates (same scenario,
    recordings, evaluate arguments) gets --expert-from that evaluation and waits for it."""
    from shail_sumo.training.sweep import load_config, plan

    text = C_AND_ZERO_SHOT.replace('args = ["--max-egos", "3"]', 'args = ["--max-egos", "3"]\nreuse_expert = true') \
        + '[models.idm]\nmodel = "idm"\neval_args = ["--no-reactive"]\n'
    cfg = load_config(write_config(tmp_path, text, second_scene))
    assert cfg.reuse_expert
    out = tmp_path / "out"
    o = str(out.resolve())
    jobs = plan(cfg, out)
    by_dir = {j.dir: j for j in jobs}
    reusing = {j.dir: j.expert_dir for j in jobs if j.expert_dir}
    assert reusing == {
        f"{o}/A/gail/seed_1/eval": f"{o}/A/expert/eval", f"{o}/A/gail/seed_2/eval": f"{o}/A/expert/eval",
        f"{o}/C/bc/seed_1/eval_SYN_Roundabout": f"{o}/C/expert/eval_SYN_Roundabout",
        f"{o}/C/bc/seed_1/eval_SYN_Copy": f"{o}/C/expert/eval_SYN_Copy",
        f"{o}/A/gail/seed_1/zero_shot_SYN_Copy_1,3": f"{o}/A/expert/zero_shot_SYN_Copy_1,3",
        f"{o}/A/gail/seed_2/zero_shot_SYN_Copy_1,3": f"{o}/A/expert/zero_shot_SYN_Copy_1,3",
    }  # idm evaluates with other arguments (--no-reactive): it runs its own expert episodes
    for d, src in reusing.items():
        j = by_dir[d]
        assert j.argv[-2:] == ("--expert-from", src) and j.deps == (j.train_dir, src)
        assert j.spec()["argv"][-2:] == ["--expert-from", "<EXPERT>"] and j.record()["expert_dir"] == src
    assert "expert_dir" not in by_dir[f"{o}/A/expert/eval"].record()
    from shail_sumo.cli import build_parser

    for j in jobs:
        build_parser().parse_args(list(j.argv))
    plain = plan(load_config(write_config(tmp_path, C_AND_ZERO_SHOT, second_scene, "plain.toml")), out)
    assert all(j.expert_dir is None and "--expert-from" not in j.argv for j in plain)
    bad = C_AND_ZERO_SHOT.replace('args = ["--max-egos", "3"]', 'args = ["--max-egos", "3"]\nreuse_expert = "yes"')
    with pytest.raises(Exception, match="reuse_expert.*not true or false"):
        load_config(write_config(tmp_path, bad, second_scene, "bad.toml"))


def test_status_says_not_run_where_the_reused_expert_evaluation_failed(tmp_path, second_scene) -> None:
    """An evaluation waiting for the expert evaluation it reuses is pending while that may still come,
    and not run once it failed (its training run done or not)."""
    import io

    from rich.console import Console

    from shail_sumo.training.sweep import load_config, plan, print_status, run_sweep, status_rows

    text = C_AND_ZERO_SHOT.replace('args = ["--max-egos", "3"]', 'args = ["--max-egos", "3"]\nreuse_expert = true')
    cfg_path = write_config(tmp_path, text, second_scene)
    out = tmp_path / "out"
    jobs = plan(load_config(cfg_path), out)
    _fake_done(jobs)
    assert run_sweep(cfg_path, out, console=Console(file=io.StringIO())) == 0
    expert = out / "A" / "expert" / "eval"
    shutil.rmtree(out / "A" / "gail" / "seed_1" / "eval")  # reuses A's expert evaluation
    for state, shown in ((None, "pending"), ("running", "pending"), ("failed: no SUMO", "not run")):
        shutil.rmtree(expert, ignore_errors=True)
        if state:
            expert.mkdir(parents=True)
            (expert / "status").write_text(state + "\n")
        rows = {(r["model"], r["seed"], r["test"]): r["eval"] for r in status_rows(out) if r["experiment"] == "A"}
        assert rows[("gail", 1, "SYN_Roundabout 000")] == shown, state
        assert rows[("gail", 2, "SYN_Roundabout 000")] == "done"  # already evaluated: as it is
    buf = io.StringIO()
    print_status(out, Console(file=buf, width=200))
    assert "1 not run" in buf.getvalue()


@pytest.mark.integration
def test_sweep_reusing_the_expert_gives_the_same_summary(tmp_path) -> None:
    """A baseline's evaluation waits for the expert's and reuses its episodes: the same summary as a
    plain evaluate."""
    cfg = write(tmp_path, "reuse.toml", """
scenario = "{scenario}"
experiments = ["A"]
seeds = [1]
[eval]
args = ["--max-egos", "3"]
reuse_expert = true
[table]
figure = false
[models.idm]
model = "idm"
[models.expert]
model = "expert"
""")
    res = sweep("--config", cfg, "--out", tmp_path / "out", "--cpus", 2)
    assert res.returncode == 0, res.stdout + res.stderr
    idm = tmp_path / "out" / "A" / "idm" / "eval"
    assert json.loads((idm / "config.json").read_text())["expert_episodes_from"] == str(
        (tmp_path / "out" / "A" / "expert" / "eval").resolve())
    plain = subprocess.run([sys.executable, "-m", "shail_sumo.cli", "evaluate", "--model", "idm", "--scenario",
                            str(SYNTHETIC_SCENARIO), "--max-egos", "3", "--out", str(tmp_path / "plain")],
                           capture_output=True, text=True, cwd=REPO_ROOT)
    assert plain.returncode == 0, plain.stderr
    assert (idm / "summary.json").read_bytes() == (tmp_path / "plain" / "summary.json").read_bytes()


def _fake_done(jobs) -> None:
    """Every job ``done``, evaluations with a summary.json and config.json as evaluate writes them."""
    from shail_sumo.training.sweep import tested_on

    for j in jobs:
        d = Path(j.dir)
        d.mkdir(parents=True, exist_ok=True)
        (d / "status").write_text("done\n")
        if j.kind == "eval":
            scene, recs = tested_on(j).removesuffix(" (zero-shot)").split(" ")
            own = j.test is None  # A and B on their one test: no tested_on, as evaluate writes it
            (d / "config.json").write_text(json.dumps({"model": j.model, "experiment": j.experiment,
                                                       "tested_on": None if own else
                                                       f"{j.experiment} on {scene} {recs}"}))
            (d / "summary.json").write_text(json.dumps({"success_rate": 0.5, "travel_distance": 1.0,
                                                        "rmse_10s": 2.0, "delta_v_avg": 0.1, "accel_jsd": 0.2}))


def test_status_and_table_list_c_and_zero_shot_evaluations(tmp_path, second_scene) -> None:
    """A sweep with everything done (so no Ray) writes a table of every evaluation, C's and the zero-shot
    tests' included; --status names what every evaluation tests, and which are not run."""
    import io

    from rich.console import Console

    from shail_sumo.training.sweep import load_config, plan, run_sweep, status_rows

    cfg_path = write_config(tmp_path, C_AND_ZERO_SHOT, second_scene)
    out = tmp_path / "out"
    jobs = plan(load_config(cfg_path), out)
    _fake_done(jobs)
    buf = io.StringIO()
    assert run_sweep(cfg_path, out, console=Console(file=buf, width=200)) == 0
    assert f"{len(jobs)} already done, 0 to run" in buf.getvalue()
    table = json.loads((out / "table.json").read_text())
    assert set(table) == {"A", "C on SYN_Roundabout 004", "C on SYN_Copy 004", "A on SYN_Copy 001,003"}
    assert set(table["C on SYN_Copy 004"]) == {"expert", "bc"}
    assert table["A on SYN_Copy 001,003"]["gail"]["success_rate"]["n_seeds"] == 2
    assert "| A on SYN_Copy 001,003 | GAIL |" in (out / "table.md").read_text()
    sweep_json = json.loads((out / "sweep.json").read_text())
    assert sweep_json["c_scenarios"] == [str(SYNTHETIC_SCENARIO), str(second_scene.resolve())]
    assert [(z["experiment"], z["recordings"]) for z in sweep_json["zero_shot"]] == [("A", "1,3")]
    assert sum(1 for j in sweep_json["jobs"] if j.get("test")) == 3 + 4  # zero-shot and C's evaluations

    gail2 = out / "A" / "gail" / "seed_2"  # its training run failed: neither evaluation is run
    (gail2 / "status").write_text("failed: it broke\n")
    for sub in ("eval", "zero_shot_SYN_Copy_1,3"):
        shutil.rmtree(gail2 / sub)

    rows = [(r["experiment"], r["model"], r["seed"], r["train"], r["test"], r["eval"]) for r in status_rows(out)]
    assert rows == [
        ("A", "expert", None, None, "SYN_Roundabout 000", "done"),
        ("A", "expert", None, None, "SYN_Copy 001,003 (zero-shot)", "done"),
        ("A", "gail", 1, "done", "SYN_Roundabout 000", "done"),
        ("A", "gail", 1, None, "SYN_Copy 001,003 (zero-shot)", "done"),
        ("A", "gail", 2, "failed: it broke", "SYN_Roundabout 000", "not run"),
        ("A", "gail", 2, None, "SYN_Copy 001,003 (zero-shot)", "not run"),
        ("C", "expert", None, None, "SYN_Roundabout 004", "done"),
        ("C", "expert", None, None, "SYN_Copy 004", "done"),
        ("C", "bc", 1, "done", "SYN_Roundabout 004", "done"),
        ("C", "bc", 1, None, "SYN_Copy 004", "done"),
    ]
    from shail_sumo.training.sweep import print_status

    buf = io.StringIO()
    print_status(out, Console(file=buf, width=200))
    shown = buf.getvalue()
    assert "tested on" in shown and "SYN_Copy 001,003 (zero-shot)" in shown and "SYN_Copy 004" in shown
    assert "2 failed" not in shown and "1 failed" in shown and "2 not run" in shown  # each training run counted once

    plain = tmp_path / "plain"  # without C and zero-shot tests: no 'tested on' column
    _fake_done(plan(load_config(TINY), plain))
    assert run_sweep(TINY, plain, console=Console(file=io.StringIO())) == 0
    buf = io.StringIO()
    print_status(plain, Console(file=buf, width=200))
    assert "tested on" not in buf.getvalue() and "9 done" in buf.getvalue()


BAD_C_AND_ZERO_SHOT = [
    # (what C_AND_ZERO_SHOT becomes, the message)
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]\n', ""),
     "models.expert: runs experiment C, which trains on several scenes, but the config has no 'c_scenarios'; add "
     "e.g. c_scenarios = [\"out/FT\", \"out/EP\"]"),
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]', 'c_scenarios = ["{second}"]'),
     "c_scenarios: ['{second}'] is not a list of two or more scenes"),
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]', 'c_scenarios = "{second}"'),
     "c_scenarios: '{second}' is not a list of two or more scenes"),
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]', 'c_scenarios = ["{second}", "{second}/."]'),
     "c_scenarios: '{second}/.' is {second}, given twice"),
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]', 'c_scenarios = ["{scenario}", "{dup}"]'),
     "c_scenarios: {scenario} and {dup} have the same directory name 'SYN_Roundabout'"),
    (lambda t: t.replace('c_scenarios = ["{scenario}", "{second}"]', 'c_scenarios = ["{scenario}", "{short}"]'),
     "c_scenarios: {short} lacks recordings 003; experiment C needs recordings 000-004 of every scene"),
    (lambda t: t.replace('model = "bc"\n', 'model = "bc"\nscenario = "{scenario}"\n'),
     "models.bc.scenario: '{scenario}' would be the scene of A and B only (C trains and tests on c_scenarios)"),
    (lambda t: t.replace('recordings = "1,3"', 'recording = "1,3"'),
     "[[zero_shot]] #1: unknown key 'recording'; did you mean 'recordings'?"),
    (lambda t: t.replace('recordings = "1,3"\n', ""), "[[zero_shot]] #1: no 'recordings'; add e.g. recordings = \"0-4\""),
    (lambda t: t.replace('experiment = "A"\nscenario = "{second}"', 'experiment = "D"\nscenario = "{second}"'),
     "[[zero_shot]] #1 experiment: 'D' is not an experiment; use \"A\", \"B\" or \"C\""),
    (lambda t: t.replace('scenario = "{second}"\nrecordings', 'scenario = "{short}"\nrecordings')
     .replace('"1,3"', '"0-4"'),
     "[[zero_shot]] #1 recordings: {short} lacks recordings 003; convert them (--recordings 0-4) or test fewer"),
    (lambda t: t.replace('"1,3"', '"1-x"'), "[[zero_shot]] #1 recordings: '1-x' is not a string of recordings"),
    (lambda t: t.replace('"1,3"', "3"), "[[zero_shot]] #1 recordings: 3 is not a string of recordings"),
    (lambda t: t.replace('"1,3"', '"1000"'), "[[zero_shot]] #1 recordings: '1000': give recordings between 0 and 999"),
    (lambda t: t + 'models = ["gial"]\n', "[[zero_shot]] #1 models: 'gial' is not a model of this config; did you "
                                          "mean 'gail'?"),
    (lambda t: t + 'models = ["bc"]\n', "[[zero_shot]] #1 models: 'bc' does not run experiment A"),
    (lambda t: t + 'models = []\n', "[[zero_shot]] #1 models: []: give a non-empty list of distinct model names"),
    (lambda t: t + '[[zero_shot]]\nexperiment = "A"\nscenario = "{second}"\nrecordings = "3, 1"\n',
     "[[zero_shot]] #2: tests experiment A on SYN_Copy 001,003 (zero-shot) as #1 does"),
    (lambda t: t + '[[zero_shot]]\nexperiment = "A"\nscenario = "{dup2}"\nrecordings = "1,3"\n',
     "[[zero_shot]] #2: its directory zero_shot_SYN_Copy_1,3 is #1's too"),
    (lambda t: t.replace('[[zero_shot]]', '[zero_shot]'), "[[zero_shot]]: must be an array of tables"),
    (lambda t: t.replace("experiments = [\"A\", \"C\"]", "experiments = [\"A\"]")
     .replace('"1,3"\n', '"1,3"\n[[zero_shot]]\nexperiment = "C"\nscenario = "{second}"\nrecordings = "1"\n')
     .replace('experiments = ["C"]\nseeds = [1]\n', 'experiments = ["A"]\n'),
     "[[zero_shot]] #2: no model runs experiment C"),
    (lambda t: t.replace('args = ["--max-egos", "3"]', 'args = ["--recordings", "0-4"]'),
     "--recordings is set by the sweep; set it with the key [[zero_shot]] recordings, not in args"),
]


@pytest.mark.parametrize("edit, needle", BAD_C_AND_ZERO_SHOT, ids=range(len(BAD_C_AND_ZERO_SHOT)))
def test_bad_c_and_zero_shot_configs(tmp_path, second_scene, edit, needle: str) -> None:
    from shail_sumo.errors import ConfigError
    from shail_sumo.training.sweep import load_config

    dup = tmp_path / "elsewhere" / "SYN_Roundabout"  # another scene under the synthetic scene's directory name
    dup2 = tmp_path / "elsewhere" / "SYN_Copy"
    short = tmp_path / "SYN_short"  # recording 003 missing
    for d in (dup, dup2, short):
        d.mkdir(parents=True)
        (d / "manifest.json").write_text((SYNTHETIC_SCENARIO / "manifest.json").read_text())
        (d / "recordings").mkdir()
        for n in range(5):
            if d != short or n != 3:
                (d / "recordings" / f"{n:03d}.tracks.npz").touch()
    paths = {"{scenario}": str(SYNTHETIC_SCENARIO), "{second}": str(second_scene), "{dup}": str(dup),
             "{dup2}": str(dup2), "{short}": str(short)}

    def fill(t: str) -> str:
        for k, v in paths.items():
            t = t.replace(k, v)
        return t

    cfg = tmp_path / "bad.toml"
    cfg.write_text(fill(edit(C_AND_ZERO_SHOT)))
    with pytest.raises(ConfigError) as exc:
        load_config(cfg)
    msg = str(exc.value)
    assert "\n" not in msg
    assert msg.startswith("bad.toml: ") and fill(needle) in msg, msg


@pytest.mark.slow
def test_tiny_sweep_on_one_node_and_on_a_two_node_cluster(tmp_path) -> None:
    """The whole of scenarios/tiny_sweep.toml (gail included) to completion, then on a cluster."""
    from ray.cluster_utils import Cluster

    t0 = time.time()
    res = sweep("--config", TINY, "--out", tmp_path / "one", "--cpus", 2, timeout=SLOW_TIMEOUT)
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
        res = sweep("--config", TINY, "--out", tmp_path / "two", "--address", cluster.address, timeout=SLOW_TIMEOUT)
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


@pytest.mark.slow
def test_sweep_with_experiment_c_and_a_zero_shot_test(tmp_path) -> None:
    """A tiny sweep to completion: bc trained on two scenes (C), tested on 004 of each, and tested
    zero-shot on 003-004 of the second; expert likewise; the table groups them by where they were tested."""
    second = tmp_path / "SYN_Copy"
    shutil.copytree(SYNTHETIC_SCENARIO, second)
    manifest = json.loads((second / "manifest.json").read_text())
    (second / "manifest.json").write_text(json.dumps({**manifest, "scene": "SYN_Copy"}))  # its own table rows
    cfg = write_config(tmp_path, """
scenario = "{scenario}"
c_scenarios = ["{scenario}", "{second}"]
experiments = ["C"]
seeds = [1]
[eval]
args = ["--max-egos", "2"]
[table]
figure = false
[models.expert]
model = "expert"
[models.bc]
model = "bc"
args = ["--max-epochs", "20"]   # 316,086 pairs from the two scenes: 200 epochs alone take ~10 min
[[zero_shot]]
experiment = "C"
scenario = "{second}"
recordings = "3-4"
""", second)
    out = tmp_path / "out"
    t0 = time.time()
    res = sweep("--config", cfg, "--out", out, "--cpus", 2, timeout=SLOW_TIMEOUT)
    seconds = time.time() - t0
    assert res.returncode == 0, res.stdout + res.stderr
    jobs = json.loads((out / "sweep.json").read_text())["jobs"]
    assert len(jobs) == 1 + 2 + 2 + 2 and all(status(Path(j["dir"])) == "done" for j in jobs)
    run = out / "C" / "bc" / "seed_1"
    run_cfg = json.loads((run / "config.json").read_text())
    assert run_cfg["experiment"] == "C" and run_cfg["bc"]["max_epochs"] == 20
    for d in (run / "eval_SYN_Roundabout", run / "eval_SYN_Copy", run / "zero_shot_SYN_Copy_3-4",
              out / "C" / "expert" / "eval_SYN_Copy", out / "C" / "expert" / "zero_shot_SYN_Copy_3-4"):
        assert (d / "summary.json").is_file(), d
    table = json.loads((out / "table.json").read_text())
    assert set(table) == {"C on SYN_Roundabout 004", "C on SYN_Copy 004", "C on SYN_Copy 003,004"}
    assert all(set(rows) == {"expert", "bc"} for rows in table.values())
    shown = sweep("--status", out)
    assert shown.returncode == 0  # 80 columns here: the 'tested on' cell wraps before '(zero-shot)'
    assert "SYN_Copy 003,004" in shown.stdout and "(zero-shot)" in shown.stdout and "7 done" in shown.stdout
    print(f"sweep with C and a zero-shot test (7 tasks): {seconds:.1f} s")
