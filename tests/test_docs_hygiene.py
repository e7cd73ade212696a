"""The repository's text describes the code as it is, for users: no numbered periods of development
(a work session, stop or issue with its number), no work session named by "this", "previous", "same"
and the like, no dates of work and no phrases that only make sense as history (what the default was,
what held before a fix). A running SUMO simulation is a session too: "SUMO session", ``SumoSession``,
"a session of its own", a session "per process" and "session settings" pass. History lives in git.

The patterns and the examples below are built from pieces, so that this file does not match them
itself (it is also left out of the search).
"""

from __future__ import annotations

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

#: Where to look: files, and folders searched recursively.
SEARCHED = ("README.md", "docs", "shail_sumo", "converters", "benchmarks", "tests", "scenarios")
#: Text files by suffix.
SUFFIXES = {".py", ".md", ".json", ".toml", ".sh", ".txt", ".yaml", ".yml", ".csv"}
#: Larger files are data (track CSVs), not prose.
MAX_BYTES = 2 * 1024 * 1024
SKIPPED_DIRS = {"__pycache__", ".pytest_cache", ".ipynb_checkpoints"}

README_MAX_LINES = 150

_S = "sess" + "ion"
_ISSUE = "iss" + "ue"
_WORK_PERIOD = [
    rf"\b{_S}s? ?\d",  # a numbered work session, or a range of them
    rf"\b{_S}-\d",
    # a work session named by this, previous, ...; not a SUMO one (per process, its settings, of its own)
    rf"\b(?:this|previous|last|next|earlier|later|same|one|that) {_S}\b"
    rf"(?!s? (?:per process|settings|of (?:its|their) own))",
    rf"\bbefore {_S}\b",
    r"\bstops? \d+(?:\.\d+)?(?!\d|\.\d)(?! ?(?:m|s|cm|mm|km|%|m/s)\b)",  # a numbered stop, not a distance or a time
    rf"\b{_ISSUE}s? #?\d",  # numbered work items, not upstream links
    r"\b20\d\d-[01]\d-[0-3]\d\b",  # a date
    r"\bthe default bef" r"ore\b",
    r"\bearlier traffic mod" r"el\b",
    r"\b(?:before|after) the f" r"ix(?:es)?\b",
    r"\bretrain" r"ed in\b",
    r"\bprevious" r"ly\b",
    r"\bformer" r"ly\b",
]
PATTERN = re.compile("|".join(f"(?:{p})" for p in _WORK_PERIOD), re.IGNORECASE)


def _files() -> list[Path]:
    me = Path(__file__).resolve()
    out = []
    for name in SEARCHED:
        root = REPO / name
        found = [root] if root.is_file() else sorted(root.rglob("*")) if root.is_dir() else []
        for p in found:
            if (not p.is_file() or p.suffix not in SUFFIXES or p.resolve() == me
                    or SKIPPED_DIRS & set(p.relative_to(REPO).parts) or p.stat().st_size > MAX_BYTES):
                continue
            out.append(p)
    return out


def work_period_hits(files: list[Path] | None = None) -> list[str]:
    """``file:line: text`` of every line that names a period of work (binary files skipped)."""
    hits = []
    for p in _files() if files is None else files:
        data = p.read_bytes()
        if b"\0" in data:
            continue
        text = data.decode("utf-8", errors="replace")
        for n, line in enumerate(text.splitlines(), 1):
            m = PATTERN.search(line)
            if m:
                hits.append(f"{p.relative_to(REPO)}:{n}: {m.group(0)!r} in {line.strip()[:160]}")
    return hits


def test_no_references_to_periods_of_work() -> None:
    hits = work_period_hits()
    assert not hits, (f"{len(hits)} lines name a period of work or a date; describe the code as it is "
                      f"(history lives in git):\n" + "\n".join(hits))


def test_the_readme_is_short() -> None:
    n = len((REPO / "README.md").read_text(encoding="utf-8").splitlines())
    assert n <= README_MAX_LINES, f"README.md has {n} lines, more than {README_MAX_LINES}; move detail to docs/"


def test_the_pattern_finds_work_periods_and_lets_sumo_sessions_pass() -> None:
    s = "sess" + "ion"
    stop, issue, n = "st" + "op", "iss" + "ue", "1" + "7"
    for bad in (f"measured in {s} {n}", f"{s}s 9-{n}", f"the same {s} fixed it", f"before {s} {n}",
                f"{stop} {n}", f"{s}-{n}", f"20{n[::-1]}-05-01", "the default bef" + "ore it", f"{issue} {n}",
                "retrain" + "ed in it", "before the f" + "ix", f"the previous {s}"):
        assert PATTERN.search(bad), bad
    for fine in (f"one {s} per process", f"a SUMO {s} of its own", f"the same {s} settings",
                 "SumoSession", f"each episode opens its own {s}", f"{stop} 5 m before the line", f"a {stop} 12.5 m on",
                 f"loaded once per {s}", "the vehicle stops 3 s later"):
        assert not PATTERN.search(fine), fine


def _anchor(heading: str) -> str:
    """GitHub's anchor of a Markdown heading: lower case, punctuation dropped, spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_relative_links_in_the_docs_resolve() -> None:
    """Every relative link of README.md, CONTRIBUTING.md, docs/*.md and benchmarks/README.md names a
    file that exists and, for a Markdown target with ``#anchor``, one of its headings."""
    pages = [REPO / "README.md", REPO / "CONTRIBUTING.md", REPO / "benchmarks" / "README.md",
             *sorted((REPO / "docs").glob("*.md"))]
    bad = []
    for page in pages:
        for m in re.finditer(r"\]\(([^)\s]+)\)", page.read_text(encoding="utf-8")):
            target = m.group(1)
            if target.startswith(("http://", "https://", "mailto:")):
                continue
            path, _, anchor = target.partition("#")
            dest = (page.parent / path) if path else page
            if not dest.exists():
                bad.append(f"{page.relative_to(REPO)}: {target} (no such file)")
            elif anchor and dest.suffix == ".md":
                heads = {_anchor(h) for h in re.findall(r"^#+\s+(.*)$", dest.read_text(encoding="utf-8"), re.M)}
                if anchor not in heads:
                    bad.append(f"{page.relative_to(REPO)}: {target} (no such heading)")
    assert not bad, "broken links:\n" + "\n".join(bad)
