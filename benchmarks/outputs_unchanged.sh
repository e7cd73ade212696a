#!/usr/bin/env bash
# Outputs of a revision against the working tree's: the conversion of every shared scene (FT, EP, EP0, MA with
# recordings 0-4; GL map only) and the Expert and IDM evaluations of experiments A and B, each made by both
# codes with the same virtual environment. Prints, per scene, whether every file is byte-identical (manifest.json:
# all but its elapsed_s), and per evaluation whether episodes.csv and summary.json are. Nothing is written into
# the repository; the revision is checked out with `git worktree` into a temporary folder.
#
#   bash benchmarks/outputs_unchanged.sh REV        # e.g. the commit before a refactoring
#
# Data root: $SHAIL_SUMO_DATA_ROOT, else ../shared/interaction next to the repository.
set -euo pipefail
REV=${1:?give the revision to compare with, e.g. HEAD~3}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
PY=${PY:-$ROOT/.venv/bin/python}
DATA=${SHAIL_SUMO_DATA_ROOT:-$(cd "$ROOT/.." && pwd)/shared/interaction}
W=$(mktemp -d)
trap 'git -C "$ROOT" worktree remove --force "$W/src" >/dev/null 2>&1 || true; rm -rf "$W"' EXIT
git -C "$ROOT" worktree add --detach "$W/src" "$REV" >/dev/null
for V in rev now; do
  SRC=$([ $V = rev ] && echo "$W/src" || echo "$ROOT")
  echo "== $V ($SRC)"
  for s in FT:DR_USA_Roundabout_FT EP:DR_USA_Roundabout_EP EP0:DR_USA_Intersection_EP0 MA:DR_USA_Intersection_MA; do
    (cd "$SRC" && PYTHONPATH="$SRC" "$PY" -m shail_sumo.cli convert-scenario --scene "${s#*:}" --data-root "$DATA" \
       --recordings 0-4 --out "$W/work/${s%%:*}" --quiet)
  done
  (cd "$SRC" && PYTHONPATH="$SRC" "$PY" -m shail_sumo.cli convert-scenario --map "$DATA/maps/DR_USA_Intersection_GL.osm" \
     --out "$W/work/GL" --quiet)
  for e in A B; do for m in expert idm; do
    (cd "$SRC" && PYTHONPATH="$SRC" "$PY" -m shail_sumo.cli evaluate --experiment $e --model $m --scenario "$W/work/FT" \
       --out "$W/work/eval_${e}_$m" > /dev/null)
  done; done
  rm -rf "$W/work/FT/expert"  # the expert demonstrations cached by the evaluations, not conversion output
  mv "$W/work" "$W/$V"
done
"$PY" - "$W" <<'PYEOF'
import filecmp, json, sys
from pathlib import Path
w = Path(sys.argv[1])
def files(d): return sorted(p.relative_to(d) for p in d.rglob("*") if p.is_file())
for s in ("FT", "EP", "EP0", "MA", "GL"):
    a, b = w / "rev" / s, w / "now" / s
    fa, fb = files(a), files(b)
    bad = [] if fa == fb else ["the file lists differ"]
    for f in set(fa) & set(fb):
        if f.name == "manifest.json":
            ja, jb = (json.loads((d / f).read_text()) for d in (a, b))
            ja.pop("elapsed_s", None); jb.pop("elapsed_s", None)
            bad += [str(f)] if ja != jb else []
        elif not filecmp.cmp(a / f, b / f, shallow=False):
            bad.append(str(f))
    print(f"{s}: {len(fa)} files, " + ("byte-identical (manifest.json: all but elapsed_s)" if not bad else f"DIFFER: {bad[:5]}"))
for e in "AB":
    for m in ("expert", "idm"):
        for f in ("episodes.csv", "summary.json"):
            same = filecmp.cmp(w / "rev" / f"eval_{e}_{m}" / f, w / "now" / f"eval_{e}_{m}" / f, shallow=False)
            print(f"{e} {m} {f}: {'identical' if same else 'DIFFERS'}")
PYEOF
