"""The README's quick start works as written.

The fast tests check that its commands exist: every ``shail-sumo`` line parses with the CLI's own
parser and every option of the ``sumo-gui`` line is one sumo-gui knows. The slow test runs the whole
quick start on the embedded synthetic roundabout (``tests/quickstart.py``: about 4 minutes on two
busy cores) and checks every file the README says appears.
"""

from __future__ import annotations

import csv
import json
import re
import shlex
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import quickstart  # tests/quickstart.py (pytest puts tests/ on sys.path)

REPO = Path(__file__).resolve().parents[1]
BIN = REPO / ".venv" / "bin"


def _script(out: Path) -> str:
    return quickstart.script(quickstart.README.read_text(encoding="utf-8"), out, steps=3000)


def _commands(script: str) -> list[list[str]]:
    """The script's commands with its variables expanded (a command substitution stands for ``1``)."""
    env: dict[str, str] = {}

    def expand(text: str) -> str:
        return re.sub(r"\$\{?([A-Za-z_][A-Za-z0-9_]*)\}?", lambda m: env.get(m.group(1), m.group(0)), text)

    cmds = []
    for ln in script.splitlines():
        m = re.match(r"^\s*(?:export\s+)?([A-Za-z_][A-Za-z0-9_]*)=(.*)$", ln)
        if m:
            value = m.group(2).split(" #", 1)[0].strip()
            env[m.group(1)] = "1" if value.startswith("$(") else expand(value)
            continue
        if ln.startswith(("set ", "cd ", "PS4=")) or not ln.strip():
            continue
        cmds.append(shlex.split(expand(ln), comments=True))
    return cmds


def test_the_quick_start_has_the_users_lines_and_runs_on_the_synthetic_scene(tmp_path: Path) -> None:
    text = _script(tmp_path)
    assert f"export SHAIL_SUMO_DATA_ROOT={quickstart.SYNTHETIC_ROOT}" in text
    assert "SCENE=SYN_Roundabout" in text and "STEPS=3000" in text and f"OUT={tmp_path}" in text
    assert "~/" not in text and "sumo-gui" not in text
    assert any(c[0] == "sumo" and "--fcd-output" in c for c in _commands(text))
    section = quickstart.quick_start_section(quickstart.README.read_text(encoding="utf-8"))
    assert "https://interaction-dataset.com" in section and "--data-root" in section


def test_every_shail_sumo_command_of_the_quick_start_parses(tmp_path: Path) -> None:
    from shail_sumo.cli import build_parser

    cmds = [c for c in _commands(_script(tmp_path)) if c[0] == "shail-sumo"]
    used = {c[1] for c in cmds}
    assert {"convert-scenario", "train", "evaluate", "table", "render", "export-fcd"} <= used
    for c in cmds:
        build_parser().parse_args(c[1:])  # exits (SystemExit) on an unknown option


def test_the_sumo_gui_options_of_the_quick_start_exist() -> None:
    (line,) = [ln for b in quickstart.shell_blocks(quickstart.quick_start_section(quickstart.README.read_text()))
               for ln in quickstart.logical_lines(b) if ln.lstrip().startswith("sumo-gui")]
    helptext = subprocess.run([str(BIN / "sumo"), "--help"], capture_output=True, text=True, check=True).stdout
    for opt in re.findall(r"(?<!\S)(--?[a-z][\w.-]*)", line):
        assert re.search(rf"(?<![\w.-]){re.escape(opt)}(?![\w.-])", helptext), f"sumo does not know {opt}"


@pytest.mark.slow
def test_the_quick_start_runs_and_writes_what_the_readme_says(tmp_path: Path) -> None:
    out = tmp_path / "quickstart"
    assert quickstart.run(out, steps=3000) == 0
    scn = out / "scenario"
    manifest = json.loads((scn / "manifest.json").read_text())
    assert manifest["scene"] == "SYN_Roundabout" and "000" in manifest["recordings"]
    assert (scn / "SYN_Roundabout.net.xml").is_file() and (scn / "recordings" / "000.sumocfg").is_file()
    run = json.loads((out / "shail" / "config.json").read_text())
    assert run["model"] == "shail" and (out / "shail" / "policy.zip").stat().st_size > 0
    assert (out / "shail" / "status").read_text().strip() == "done"
    for name in ("expert", "idm", "shail"):
        summary = json.loads((out / f"eval_{name}" / "summary.json").read_text())
        assert summary["n_episodes"] > 0 and 0.0 <= summary["success_rate"] <= 1.0
    assert (out / "eval_shail" / "decisions.csv").is_file()
    table = json.loads((out / "table.json").read_text())
    assert {"expert", "idm"} <= set(table["A"]) and any(k.startswith("shail") for k in table["A"]), table["A"].keys()
    for name in ("table.png", "episode.png", "episode.gif"):
        assert (out / name).stat().st_size > 0, name
    fcd = ET.parse(out / "fcd.xml").getroot()
    steps = fcd.findall("timestep")
    with (out / "eval_shail" / "episodes.csv").open(newline="") as fh:
        ego = next(csv.DictReader(fh))["ego"]
    assert len(steps) > 10 and any(v.get("id") == ego for v in steps[0])
    # the headless stand-in for sumo-gui replayed the trace: the ego is where the trace has it
    replay = {(ts.get("time"), v.get("id")): (float(v.get("x")), float(v.get("y")))
              for ts in ET.parse(out / quickstart.REPLAY_FCD).getroot().iter("timestep") for v in ts}
    ego_pts = [((ts.get("time"), ego), (float(v.get("x")), float(v.get("y")))) for ts in steps[1:]
               for v in ts if v.get("id") == ego]
    close = [k for k, (x, y) in ego_pts if k in replay and abs(replay[k][0] - x) + abs(replay[k][1] - y) < 0.5]
    assert len(close) >= 0.9 * len(ego_pts)
