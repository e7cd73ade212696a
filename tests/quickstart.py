"""Run the README's quick start on the embedded synthetic roundabout.

The quick start is the section of README.md that starts with the heading ``## Quick start`` and ends
at the next ``## `` heading. Its ``bash`` code blocks are joined, in order, into one bash script run
with ``set -eo pipefail`` from the repository root, exactly as a user types them there, except for
the lines that are the user's own:

* ``export SHAIL_SUMO_DATA_ROOT=...`` becomes the embedded scene's data root (``scenarios/synthetic``,
  laid out as the dataset: ``maps/``, ``recorded_trackfiles/SYN_Roundabout/``);
* ``SCENE=...`` becomes ``SCENE=SYN_Roundabout``;
* ``STEPS=...`` becomes a small training budget (``--steps``, default 3000);
* ``OUT=...`` becomes a folder of the caller's (``--out``, default a new temporary folder);
* a line starting with ``sumo-gui`` runs the same command with the headless ``sumo`` binary, with
  ``--fcd-output $OUT/sumo_replay.fcd.xml`` added so that a test can see what SUMO played.

Each of the four assignment lines must appear exactly once, so a quick start that changes them
fails here instead of running on the user's paths.

    python tests/quickstart.py [--out DIR] [--steps N] [--print]

``--print`` writes the script instead of running it. The exit code is the script's.
"""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
README = REPO / "README.md"
HEADING = "## Quick start"
SYNTHETIC_ROOT = REPO / "scenarios" / "synthetic"
SYNTHETIC_SCENE = "SYN_Roundabout"
DEFAULT_STEPS = 3000
#: where the headless replay of a ``sumo-gui`` line writes what it played (under $OUT)
REPLAY_FCD = "sumo_replay.fcd.xml"

#: the user's lines: variable -> pattern of its assignment line
USER_LINES = {
    "SHAIL_SUMO_DATA_ROOT": re.compile(r"^\s*export\s+SHAIL_SUMO_DATA_ROOT=\S*"),
    "SCENE": re.compile(r"^\s*SCENE=\S*"),
    "STEPS": re.compile(r"^\s*STEPS=\S*"),
    "OUT": re.compile(r"^\s*OUT=\S*"),
}


def quick_start_section(text: str) -> str:
    """The README's quick-start section: from its heading to the next ``## `` heading."""
    lines = text.splitlines()
    start = next((i for i, ln in enumerate(lines) if ln.startswith(HEADING)), None)
    if start is None:
        raise ValueError(f"README.md has no section starting with {HEADING!r}")
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    return "\n".join(lines[start:end])


def shell_blocks(section: str) -> list[str]:
    """The ``bash`` (or ``sh``, ``shell``) fenced code blocks of ``section``, in order."""
    return re.findall(r"^```(?:bash|sh|shell)[ \t]*\n(.*?)^```", section, flags=re.MULTILINE | re.DOTALL)


def logical_lines(block: str) -> list[str]:
    """The block's lines with backslash continuations joined."""
    out, cur = [], ""
    for ln in block.splitlines():
        if ln.rstrip().endswith("\\"):
            cur += ln.rstrip()[:-1] + " "
            continue
        out.append(cur + ln)
        cur = ""
    if cur:
        out.append(cur)
    return out


def script(readme: str, out: Path, steps: int = DEFAULT_STEPS) -> str:
    """The quick start as a bash script for the synthetic scene (see the module docstring)."""
    values = {"SHAIL_SUMO_DATA_ROOT": f"export SHAIL_SUMO_DATA_ROOT={SYNTHETIC_ROOT}",
              "SCENE": f"SCENE={SYNTHETIC_SCENE}", "STEPS": f"STEPS={int(steps)}", "OUT": f"OUT={out}"}
    seen = dict.fromkeys(USER_LINES, 0)
    body = []
    for block in shell_blocks(quick_start_section(readme)):
        for ln in logical_lines(block):
            for name, pat in USER_LINES.items():
                if pat.match(ln):
                    seen[name] += 1
                    ln = values[name]
                    break
            else:
                if ln.lstrip().startswith("sumo-gui"):
                    code = ln.split(" #", 1)[0].rstrip()
                    ln = "sumo" + code.lstrip()[len("sumo-gui"):] + f' --fcd-output "$OUT/{REPLAY_FCD}"'
                elif re.match(r"^\s*(?:source|\.)\s", ln):
                    ln = f"set +x; {ln}; set -x"  # no trace of the activation script
            body.append(ln)
    wrong = {k: n for k, n in seen.items() if n != 1}
    if wrong:
        raise ValueError(f"the quick start must assign each of {', '.join(USER_LINES)} once on a line of its "
                         f"own; found {wrong}")
    return "\n".join(["set -eo pipefail", "PS4='+ [${SECONDS} s] '", "set -x", f"cd {REPO}", *body, ""])


def run(out: Path, steps: int = DEFAULT_STEPS) -> int:
    """Run the quick start into ``out``; returns the script's exit code."""
    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    text = script(README.read_text(encoding="utf-8"), out, steps)
    (out / "quickstart.sh").write_text(text)
    return subprocess.run(["bash", str(out / "quickstart.sh")], cwd=REPO).returncode


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=Path, default=None, help="the quick start's OUT (default: a new temporary folder)")
    p.add_argument("--steps", type=int, default=DEFAULT_STEPS, help=f"STEPS (default {DEFAULT_STEPS})")
    p.add_argument("--print", action="store_true", help="print the script instead of running it")
    args = p.parse_args(argv)
    out = args.out or Path(tempfile.mkdtemp(prefix="shail-sumo-quickstart-"))
    if args.print:
        print(script(README.read_text(encoding="utf-8"), out.resolve(), args.steps), end="")
        return 0
    code = run(out, args.steps)
    print(f"quick start: exit {code}; outputs in {out}")
    return code


if __name__ == "__main__":
    sys.exit(main())
