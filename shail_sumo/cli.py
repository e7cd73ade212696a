"""The ``shail-sumo`` command line: one subcommand per step of the pipeline.

Each subcommand imports what it needs when it runs (``convert-scenario`` never imports torch), so
``--help``, ``--version`` and bad-argument errors come back at once.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Sequence

from shail_sumo.commands import (
    add_evaluate_arguments,
    add_model_source,
    add_traffic,
    add_train_arguments,
    evaluate_command,
    model_of,
    reactive,
    run_model,
    sumo_traffic,
    train_command,
)
from shail_sumo.errors import ShailSumoError
from shail_sumo.paths import run_path

DESCRIPTION = """\
shail-sumo converts INTERACTION drone recordings (Lanelet2 maps and vehicle tracks) into SUMO
scenarios and co-simulates them with libsumo: the ego follows a driving policy, the other vehicles
replay their recordings or react through SUMO car following. On these scenes it trains and
evaluates driving policies (Expert, IDM, the SUMO driver, BC, GAIL, HAIL and SHAIL) and writes
the SHAIL paper's metrics, results tables, figures and SUMO traces."""

EPILOG = """\
typical workflow:
  shail-sumo convert-scenario --scene DR_USA_Roundabout_FT --recordings 0-4 --out out/FT
  shail-sumo train --model shail --options smooth --experiment A --scenario out/FT --seed 1 --out runs/shail_A_1
  shail-sumo evaluate --experiment A --run runs/shail_A_1 --scenario out/FT --out runs/eval_A_shail_1
  shail-sumo evaluate --experiment A --model idm --scenario out/FT --out runs/eval_A_idm
  shail-sumo table runs/eval_A_shail_1 runs/eval_A_idm --figure results.png
  shail-sumo render --scenario out/FT --recording 0 --ego 13 --run runs/shail_A_1 --out ego13.gif
  shail-sumo export-fcd --scenario out/FT --recording 0 --ego 13 --run runs/shail_A_1 --out ego13_fcd.xml

'shail-sumo demo' runs the whole pipeline on the embedded synthetic roundabout (sumo_nets/SYN_Roundabout)
in a few minutes; 'shail-sumo SUBCOMMAND --help' shows a subcommand's options and examples.

documentation:
  README.md                 what the tool is, set-up, a quick start, the headline results
  docs/getting-started.md   install, the embedded scene, a first conversion, training and evaluation
  docs/converting.md        convert-scenario's options, the scenario format, the fidelity report
  docs/simulation.md        replayed and reactive traffic, the ego, collisions, FCD
  docs/training.md          the models, their options, sweeps on one machine or a Ray cluster
  docs/evaluation.md        the metrics, experiments A/B/C, zero-shot tests
  docs/results.md           the results tables and figures, with their commands
  docs/api.md               the Python API: convert_scenario, ShailSumo-v0, policies, evaluation
  docs/design.md            the architecture and the measured reasons for its decisions"""


class HelpFormatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
    """Descriptions and epilogs: paragraphs (split by blank lines) of plain text are wrapped to the
    terminal, indented blocks (examples, lists) keep their line breaks. An option's help ends with
    ``(default: X)`` where X says something: not for on/off flags, empty lists or None (the help then
    says in words what happens without the option, as ``(default: ...)``)."""

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        import textwrap

        paragraphs = []
        for para in text.split("\n\n"):
            lines = para.splitlines()
            if any(line.startswith(" ") for line in lines) or (lines and lines[0].endswith(":")):
                paragraphs.append("\n".join(indent + line for line in lines))
            else:
                paragraphs.append(textwrap.fill(" ".join(para.split()), width, initial_indent=indent,
                                                subsequent_indent=indent))
        return "\n\n".join(paragraphs)

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        d = action.default
        if ("%(default)" in text or "(default:" in text or d is None or d is argparse.SUPPRESS
                or isinstance(d, bool) or (isinstance(d, list) and not d)
                or (not action.option_strings and action.nargs not in ("?", "*"))):
            return text
        return f"{text} (default: %(default)s)" if text else "(default: %(default)s)"

    def _format_action(self, action: argparse.Action) -> str:
        text = super()._format_action(action)
        if isinstance(action, argparse._SubParsersAction):  # the list of subcommands, without a SUBCOMMAND line
            text = text.split("\n", 1)[1]
        return text


def version_text() -> str:
    """``shail-sumo X.Y.Z (SUMO A.B.C)``, from the installed packages' metadata (SUMO is not started)."""
    from importlib import metadata

    def installed(*names: str) -> str | None:
        for name in names:
            try:
                return metadata.version(name)
            except metadata.PackageNotFoundError:
                continue
        return None

    from shail_sumo import __version__

    sumo = installed("eclipse-sumo", "sumolib", "libsumo")
    return f"shail-sumo {installed('shail-sumo') or __version__} ({f'SUMO {sumo}' if sumo else 'SUMO not installed'})"


class _VersionAction(argparse.Action):
    def __init__(self, option_strings: Sequence[str], dest: str = argparse.SUPPRESS,
                 default: object = argparse.SUPPRESS, help: str | None = None) -> None:
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        print(version_text())
        parser.exit()


def _subparser(sub: argparse._SubParsersAction, name: str, help: str, description: str,
               examples: Sequence[str]) -> argparse.ArgumentParser:
    """A subcommand with the shared formatter and an epilog of examples (lines starting with '#'
    are comments, the others whole ``shail-sumo NAME ...`` command lines)."""
    epilog = "examples:\n" + "\n".join(f"  {line}" for line in examples)
    return sub.add_parser(name, help=help, description=description, epilog=epilog, formatter_class=HelpFormatter)


def _add_convert(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "convert-scenario",
        help="convert an INTERACTION map (+ recordings) into a SUMO scenario directory",
        description="Converts an INTERACTION Lanelet2 map and its recordings (vehicle_tracks_NNN.csv) into a SUMO "
                    "scenario directory: the network (NAME.net.xml), per recording a route file, the recorded "
                    "tracks and a SUMO config (recordings/NNN.*), and manifest.json (sources, counts, match "
                    "quality, warnings). Give either --scene NAME (map and recordings from the data root) or "
                    "--map FILE.osm [--tracks CSV ...]. The output directory is replaced atomically: a failed "
                    "conversion leaves an earlier one intact.",
        examples=(
            "# a scene of the dataset, recordings 000-004 (data root: $SHAIL_SUMO_DATA_ROOT or ../shared/interaction)",
            "shail-sumo convert-scenario --scene DR_USA_Roundabout_FT --recordings 0-4 --out out/FT",
            "# any Lanelet2 map with recording files",
            "shail-sumo convert-scenario --map maps/DR_USA_Roundabout_EP.osm --tracks vehicle_tracks_000.csv "
            "vehicle_tracks_001.csv --out out/EP",
            "# the lanelets' own centre lines instead of the lines the traffic drives",
            "shail-sumo convert-scenario --scene DR_USA_Roundabout_FT --recordings 0 --lane-geometry lanelet "
            "--out out/FT_lanelet",
            "# then look at it: sumo-gui -c out/FT/recordings/000.sumocfg",
        ))
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--scene", metavar="NAME", help="scene name, e.g. DR_USA_Roundabout_FT (read from the data root)")
    src.add_argument("--map", type=Path, metavar="FILE.osm", help="a Lanelet2 .osm map file")
    p.add_argument("--data-root", metavar="DIR",
                   help="dataset root (maps/, recorded_trackfiles/) (default: $SHAIL_SUMO_DATA_ROOT, else "
                        "../shared/interaction)")
    p.add_argument("--recordings", default=None, metavar="LIST",
                   help="with --scene: recording numbers, e.g. 0-4 or 0,2 (default: all found)")
    p.add_argument("--tracks", type=Path, nargs="*", default=[], metavar="CSV",
                   help="with --map: vehicle_tracks_NNN.csv files (default: none, the map alone)")
    p.add_argument("--origin", default="0,0", metavar="LAT,LON",
                   help="map origin 'lat,lon' (INTERACTION's maps use 0,0)")
    p.add_argument("--out", type=Path, required=True, metavar="DIR",
                   help="output scenario directory (replaced atomically)")
    p.add_argument("--strict", action="store_true", help="refuse a map with a defective regulatory element "
                                                         "(without it the member or element is dropped, with a "
                                                         "warning)")
    p.add_argument("--no-inferred-connections", dest="infer_connections", action="store_false",
                   help="do not add connections the map lacks where recorded vehicles drove from one edge's end to "
                        "another's start through a junction (without it they are added, listed in the manifest as "
                        "inferred from traffic)")
    p.add_argument("--lane-geometry", choices=("auto", "lanelet", "traffic"), default="auto",
                   help="lane centre lines where the recorded traffic drives within each lanelet (traffic; needs "
                        "recordings) or on the lanelets' centre lines (lanelet); auto: traffic where recordings "
                        "are converted, else lanelet")
    p.add_argument("--join-short-roads", type=float, default=None, metavar="M",
                   help="road pieces shorter than M metres between two junctions become part of them, one junction; "
                        "with the traffic geometry its passages then follow each stream where streams cross a short "
                        "piece at different places; 0 = off (default: 6 with the traffic geometry, 0 with lanelet)")
    p.add_argument("--stream-junctions", type=float, default=None, metavar="M",
                   help="with the traffic geometry: where the streams through one lanelet (grouped by where they go "
                        "on to, or came from) drive lines more than M metres apart, that stretch becomes junction, "
                        "with a passage per stream; 0 = off (default: 3 with the traffic geometry)")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary table")
    p.set_defaults(func=cmd_convert)


def _parse_origin(text: str):
    from converters.lanelet2 import Origin
    from shail_sumo.errors import InputError

    try:
        lat, lon = (float(v) for v in text.split(","))
    except ValueError:
        raise InputError(f"--origin {text!r} is not 'lat,lon'; use e.g. --origin 0,0") from None
    return Origin(lat, lon)


def _network_config(args: argparse.Namespace):
    from converters.network import NetworkConfig

    return None if args.join_short_roads is None else NetworkConfig(join_short_roads=args.join_short_roads)


def _traffic_config(args: argparse.Namespace):
    from converters.traffic_lanes import TrafficLaneConfig

    return None if args.stream_junctions is None else TrafficLaneConfig(stream_tolerance=args.stream_junctions)


def cmd_convert(args: argparse.Namespace) -> int:
    import re

    from converters.scenario import ConvertRequest, recordings_from_root
    from shail_sumo.errors import InputError
    from shail_sumo.paths import parse_recordings, resolve_data_root

    origin = _parse_origin(args.origin)
    if args.scene:
        if args.tracks:
            raise InputError("--tracks goes with --map; with --scene use --recordings")
        root = resolve_data_root(args.data_root)
        if args.recordings is None:
            folder = root / "recorded_trackfiles" / args.scene
            numbers = sorted(int(m.group(1)) for f in folder.glob("vehicle_tracks_*.csv")
                             if (m := re.fullmatch(r"vehicle_tracks_(\d{3})\.csv", f.name))) if folder.is_dir() else []
        else:
            numbers = parse_recordings(args.recordings)
        map_path, recs = recordings_from_root(root, args.scene, numbers)
        req = ConvertRequest(map_path, args.out, recs, scene=args.scene, origin=origin, strict=args.strict,
                             infer_connections=args.infer_connections, lane_geometry=args.lane_geometry,
                             network=_network_config(args), traffic=_traffic_config(args))
    else:
        if args.recordings is not None:
            raise InputError("--recordings goes with --scene; with --map list the CSV files after --tracks")
        if not args.map.is_file():
            raise InputError(f"{args.map}: map file not found; pass an existing Lanelet2 .osm file")
        recs = {}
        for k, path in enumerate(args.tracks):
            m = re.search(r"(\d{3})\.csv$", path.name)
            n = int(m.group(1)) if m else k
            if n in recs:
                raise InputError(f"{path}: recording number {n:03d} given twice; name files vehicle_tracks_NNN.csv")
            recs[n] = path
        req = ConvertRequest(args.map, args.out, recs, origin=origin, strict=args.strict,
                             infer_connections=args.infer_connections, lane_geometry=args.lane_geometry,
                             network=_network_config(args), traffic=_traffic_config(args))
    manifest = _run_with_progress(req, args.quiet)
    if not args.quiet:
        print_summary(manifest, args.out)
    return 0


def _run_with_progress(req, quiet: bool) -> dict:
    from converters.scenario import convert_scenario

    if quiet:
        return convert_scenario(req)
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    with Progress(TextColumn("{task.description}"), BarColumn(), TimeElapsedColumn(), transient=True) as bar:
        task = bar.add_task("converting", total=1.0)
        return convert_scenario(req, lambda msg, frac: bar.update(task, description=msg, completed=frac))


def print_summary(manifest: dict, out: Path) -> None:
    """The summary table of a conversion."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    con = Console()
    net = manifest["network"]
    failing = {"inverted", "unordered", "not_foes", "missing"}
    rows = net["right_of_way"]
    row_ok = sum(1 for r in rows if r["junction"] and not any(p["verdict"] in failing for p in r.get("pairs", [])))
    explicit = sum(1 for r in rows if r.get("explicit"))
    con.print(f"[bold]{manifest['scene']}[/] -> {out}  ({manifest['elapsed_s']:.2f} s)")
    con.print(f"network: {net['counts']['edges']} edges, {net['counts']['junctions']} junctions, "
              f"{net['counts']['connections']} connections; right of way {row_ok}/{len(rows)} elements carried"
              + (f" ({explicit} with explicit prohibitions)" if explicit else "")
              + f"; {len(net['netconvert_warnings'])} netconvert warnings (in manifest.json)")
    for stop in net.get("all_way_stops", []):
        where = ", ".join(stop["junctions"]) or "no junction (its approaches end nowhere shared)"
        con.print(f"all-way stop {stop['id']} (lanelets {', '.join(map(str, stop['lanelets']))}): "
                  f"SUMO allway_stop junction {where}")
    kept = net.get("right_of_way_kept_roads", [])
    if kept:
        con.print(f"junctions kept apart for the right of way: the short roads of lanelets "
                  f"{', '.join(map(str, kept))} stay roads (--join-short-roads would join them)")
    geo = net.get("lane_geometry", {})
    if geo:
        chosen = ""
        if geo.get("requested") == "auto":
            chosen = " (default: recordings given)" if geo["kind"] == "traffic" else " (default: no recordings)"
        extra = (f"; short roads joined below {net.get('join_short_roads_m', 0):g} m, stream junctions at "
                 f"{net.get('stream_tolerance_m', 0):g} m ({len(net.get('stream_junctions', {}))} found)"
                 if geo["kind"] == "traffic" else "")
        con.print(f"lane geometry: {geo['kind']}{chosen}{extra}")
    for w in net.get("map_warnings", [])[:5]:
        con.print(f"[yellow]map warning:[/] {w}")
    for c in net.get("inferred_connections", []):
        con.print(f"[cyan]inferred from traffic:[/] connection {c['from']}_{c['fromLane']} -> {c['to']}_{c['toLane']} "
                  f"at junction {c['junction']} ({len(c['tracks'])} tracks drove it, the map has no lanelet for it)")
    if len(net.get("map_warnings", [])) > 5:
        con.print(f"[yellow]... {len(net['map_warnings']) - 5} more map warnings in manifest.json[/]")
    for w in net.get("right_of_way_warnings", []):
        con.print(f"[yellow]right of way not carried:[/] {escape(w)}", highlight=False)
    if manifest["recordings"]:
        t = Table(title="recordings")
        for col in ("rec", "vehicle tracks", "matched", "failed", "skipped agents", "points in lanes"):
            t.add_column(col, justify="right")
        for tag, r in manifest["recordings"].items():
            q = r["match_quality"].values()
            frac = sum(v["in_lane_fraction"] for v in q) / max(1, len(r["match_quality"]))
            c = r["counts"]
            t.add_row(tag, str(c["vehicle_tracks"]), str(c["matched"]), str(c["failed"]),
                      str(sum(c["skipped_agents"].values())), f"{100 * frac:.1f} %")
        con.print(t)


def _add_demo(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "demo",
        help="the whole pipeline on the embedded synthetic roundabout: convert, train GAIL and SHAIL briefly, "
             "evaluate them against the Expert, IDM and the SUMO driver, the table, figures and one rendered episode",
        description="Runs the whole pipeline on the embedded synthetic roundabout (sumo_nets/SYN_Roundabout): "
                    "converts it, trains GAIL and SHAIL briefly, evaluates them against the Expert, IDM and the "
                    "SUMO driver on experiment A, and writes the results table (table.json), the figures and one "
                    "rendered episode into --out. With the defaults it takes about six minutes on two cores.",
        examples=(
            "shail-sumo demo",
            "# a longer training and more test egos, into another folder",
            "shail-sumo demo --steps 100000 --egos 50 --out demo_long",
        ))
    p.add_argument("--out", type=Path, default=Path("demo_out"), metavar="DIR", help="output folder")
    p.add_argument("--steps", type=int, default=30_000, metavar="N", help="training steps of GAIL and SHAIL")
    p.add_argument("--egos", type=int, default=20, metavar="N", help="test egos of experiment A evaluated")
    p.add_argument("--seed", type=int, default=1, metavar="N", help="the training seed")
    p.add_argument("--envs", type=int, default=None, metavar="N",
                   help="training environments of GAIL and SHAIL, a SUMO worker process each (default: train's, 8)")
    p.set_defaults(func=cmd_demo)


def cmd_demo(args: argparse.Namespace) -> int:
    from shail_sumo.demo import run_demo

    return run_demo(args.out, steps=args.steps, egos=args.egos, seed=args.seed, envs=args.envs)


def _add_export_fcd(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "export-fcd",
        help="run the evaluation's episodes of any model and write SUMO floating-car data (FCD) of every vehicle: "
             "one ego into a file, or many (--egos) into a directory",
        description="Runs the episodes 'evaluate' runs (same environment, model, time limit and --traffic), each in "
                    "a SUMO session of its own, and writes SUMO's floating-car data (its --fcd-output) of every "
                    "vehicle: with --ego one trace file, with --egos a directory of one trace per ego "
                    "(fcd_rNNN_eID.xml) and summary.csv. The ego is driven by --model, a training run (--run) or "
                    "a bare checkpoint (--policy). With --egos the exit code is 1 when an ego failed (the others "
                    "are written; summary.csv says which and why).",
        examples=(
            "shail-sumo export-fcd --scenario sumo_nets/SYN_Roundabout --recording 0 --ego 13 --model expert "
            "--out trace.xml",
            "# every test ego of FT recording 004, driven by the committed SHAIL run, two at a time",
            "shail-sumo export-fcd --scenario out/FT --recording 4 --egos all --run docs/runs/shail_smooth2M_B_1 "
            "--jobs 2 --out fcd_FT4",
            "shail-sumo export-fcd --scenario out/FT --recording 0 --egos 1-20,35 --model idm --traffic replay "
            "--geo --out fcd_FT0_idm",
        ))
    p.add_argument("--scenario", type=Path, required=True, metavar="DIR", help="converted scenario directory")
    p.add_argument("--recording", type=int, default=0, metavar="N", help="recording number")
    who = p.add_mutually_exclusive_group(required=True)
    who.add_argument("--ego", type=int, metavar="ID", help="track id of the ego (--out is then a trace file)")
    who.add_argument("--egos", metavar="LIST",
                     help="'all' (the evaluation's test egos of the recording), a list or ranges, e.g. 1-20,35 (--out "
                          "is then a directory: one trace per ego and summary.csv)")
    src = add_model_source(p, required=False, extra=("idle",), default="expert")
    src.add_argument("--policy", metavar="ZIP",
                     help="a bare continuous-action Stable-Baselines3 checkpoint (.zip) acting on the 'shail' "
                          "observation")
    p.add_argument("--out", type=Path, required=True, metavar="PATH",
                   help="trace file (.xml), or with --egos a directory")
    p.add_argument("--jobs", type=int, default=1, metavar="N", help="with --egos: worker processes")
    p.add_argument("--geo", action="store_true", help="lon/lat instead of x/y")
    add_traffic(p)
    p.set_defaults(func=cmd_export_fcd)


def cmd_export_fcd(args: argparse.Namespace) -> int:
    from shail_sumo.errors import InputError
    from shail_sumo.evaluation.evaluate import EvalConfig
    from shail_sumo.evaluation.fcd_export import IDLE, check_model, export_one
    from shail_sumo.sim.data import load_recording, scenario_manifest

    model, run = model_of(args, default="expert")
    policy = None
    if args.policy is not None:
        if not Path(args.policy).is_file():
            raise InputError(f"--policy {args.policy}: no such checkpoint file; pass a .zip saved by Stable-Baselines3 "
                             "(or --run RUN for a training run)")
        model, policy = "expert", args.policy
    elif model == IDLE:
        model, policy = "expert", IDLE
    scenario_manifest(args.scenario)
    if not 0 <= args.recording <= 999:
        raise InputError(f"--recording {args.recording}: give a recording number 0-999")
    cfg = EvalConfig(str(args.scenario), model=model, reactive=reactive(args), sumo_traffic=sumo_traffic(args),
                     traffic_scale=args.traffic_scale, run_dir=run, test_recordings=(args.recording,))
    rec = load_recording(args.scenario, args.recording)
    if args.ego is not None:
        rec.index_of(args.ego)
        if args.ego not in rec.vehicles:
            raise InputError(f"--ego {args.ego}: track {args.ego} of recording {args.recording:03d} has no route "
                             "(map matching failed); choose a matched track")
        if args.out.suffix != ".xml":
            raise InputError(f"--out {args.out}: give an .xml file name")
        check_model(cfg, policy)
        row = export_one(cfg, args.ego, args.out, geo=args.geo, policy=policy)
        print(f"wrote {args.out}: {row['steps']} steps, t = {row['t_start']:.1f}..{row['t_end']:.1f} s, "
              f"collided={row['collided']}, reached end={row['reached_end']}, handovers={row['handovers']}, "
              f"induced collision={row['induced_collision']}")
        return 0
    return _export_fcd_many(args, cfg, policy, rec)


def _export_fcd_many(args: argparse.Namespace, cfg, policy: str | None, rec) -> int:
    from rich.console import Console
    from rich.progress import Progress
    from rich.table import Table

    from shail_sumo.envs.shail_env import EnvConfig
    from shail_sumo.errors import InputError
    from shail_sumo.evaluation.fcd_export import check_model, export_batch
    from shail_sumo.paths import parse_numbers

    if args.out.suffix in (".xml", ".gz") or args.out.is_file():
        raise InputError(f"--out {args.out}: with --egos give a directory (one trace per ego goes into it)")
    if args.jobs < 1:
        raise InputError(f"--jobs {args.jobs}: run at least one episode at a time")
    egos = [int(e) for e in rec.egos(EnvConfig().min_ego_frames)] if args.egos.strip() == "all" else \
        parse_numbers(args.egos, "--egos", 10**9, "all, 1-20 or 1,5,9")
    for ego in egos:  # every ego checked before anything is written
        rec.index_of(int(ego))
        if int(ego) not in rec.vehicles:
            raise InputError(f"--egos: track {ego} of recording {args.recording:03d} has no route (map matching "
                             "failed); leave it out or use --egos all (routed tracks only)")
    check_model(cfg, policy)  # a corrupt run or checkpoint is bad input: found before any episode
    con = Console()
    failed: list[dict] = []
    with Progress(console=con, transient=True) as bar:
        task = bar.add_task(f"FCD, recording {args.recording:03d}, {len(egos)} egos", total=len(egos))

        def advance(done: int, total: int, row: dict) -> None:
            bar.update(task, completed=done)
            if row["status"] != "ok":
                failed.append(row)
                bar.console.print(f"[red]ego {row['ego']} failed:[/] {row['error']}")

        rows = export_batch(cfg, egos, args.out, geo=args.geo, policy=policy, jobs=args.jobs, progress=advance)
    t = Table(title=f"FCD traces in {args.out}")
    for col in ("ego", "status", "steps", "collided", "reached end", "handovers", "induced"):
        t.add_column(col, justify="right")
    for r in rows:
        t.add_row(str(r["ego"]), r["status"] if r["status"] == "ok" else f"[red]{r['status']}[/]", str(r["steps"]),
                  str(r["collided"]), str(r["reached_end"]), str(r["handovers"]), str(r["induced_collision"]))
    con.print(t)
    ok = len(rows) - len(failed)
    con.print(f"{ok} of {len(rows)} traces written to {args.out} (summary.csv)"
              + (f"; {len(failed)} failed: egos {', '.join(str(r['ego']) for r in failed)}" if failed else ""))
    return 0 if not failed else 1


def _add_evaluate(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "evaluate",
        help="evaluate a model on every test ego of an experiment (A: FT 000, B: FT 004, C: recording 004 of the "
             "--scenario given), or on any recordings of any scene",
        description="Evaluates a model on every test ego of an experiment (A: FT recording 000; B: FT 004; C: "
                    "recording 004 of the --scenario given) or on any recordings of any converted scene "
                    "(--recordings), drives the expert on the same egos, and prints the paper's metrics. OUT gets "
                    "summary.json, episodes.csv, expert_episodes.csv, config.json and, for hail/shail, "
                    "decisions.csv; an episode whose SUMO crashes is listed in OUT/failed_episodes.csv and left "
                    "out of the metrics. 'shail-sumo table' reads OUT.",
        examples=(
            "shail-sumo evaluate --experiment A --model idm --scenario out/FT --out runs/eval_A_idm",
            "# run the deterministic expert once, then reuse its episodes for every model tested on A",
            "shail-sumo evaluate --experiment A --model expert --scenario out/FT --out runs/eval_A_expert",
            "shail-sumo evaluate --experiment A --run runs/shail_A_1 --scenario out/FT --expert-from "
            "runs/eval_A_expert --out runs/eval_A_shail_1",
            "# zero-shot: the committed B-trained SHAIL run on the EP roundabout, recordings 000-004 pooled",
            "shail-sumo evaluate --experiment B --run docs/runs/shail_smooth2M_B_1 --scenario out/EP --recordings "
            "0-4 --out runs/eval_zs_EP",
            "# a quick check on the embedded synthetic roundabout, pure replay",
            "shail-sumo evaluate --model sumo --scenario sumo_nets/SYN_Roundabout --max-egos 5 --traffic replay "
            "--out runs/eval_syn_sumo",
        ))
    add_evaluate_arguments(p)
    p.set_defaults(func=evaluate_command)


def _add_train(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "train",
        help="train a learned model (bc, gail, hail or shail) on an experiment's training recordings",
        description="Trains a learned model on an experiment's training recordings (A: FT 000; B: FT 000-003; C: "
                    "000-003 of every --scenario): bc (behaviour cloning), gail, hail or shail. The run directory "
                    "(--out) gets config.json and the policy; for gail, hail and shail also status (running, done "
                    "or failed: REASON), TensorBoard logs and a checkpoint every 5 rollouts, from which --resume RUN "
                    "continues an interrupted run.",
        examples=(
            "shail-sumo train --model shail --options smooth --experiment A --scenario out/FT --seed 1 "
            "--out runs/shail_A_1",
            "shail-sumo train --model bc --experiment B --scenario out/FT --seed 1 --out runs/bc_B_1",
            "# experiment C: several scenes at once",
            "shail-sumo train --model shail --options smooth --experiment C --scenario out/FT out/EP --seed 1 "
            "--out runs/shail_C_1",
            "# a short GAIL run on the embedded synthetic roundabout",
            "shail-sumo train --model gail --steps 30000 --scenario sumo_nets/SYN_Roundabout --out runs/gail_syn",
            "# continue an interrupted run to its full step count",
            "shail-sumo train --resume runs/shail_A_1",
        ))
    add_train_arguments(p)
    p.set_defaults(func=train_command)


def _add_table(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "table",
        help="the paper's results table from evaluation directories",
        description="Prints the paper's results table from evaluation directories: per experiment and model each "
                    "metric's mean and 2 sigma over seeds (and, in Markdown, both traffic modes where both were "
                    "evaluated). --json and --figure also write it as JSON and draw it.",
        examples=(
            "shail-sumo table runs/eval_A_expert runs/eval_A_idm runs/eval_A_shail_1",
            "shail-sumo table runs/eval_A_idm runs/eval_A_shail_1 --format latex --json results.json "
            "--figure results.png",
            "# new rows on top of the committed results",
            "shail-sumo table runs/eval_A_shail_1 --merge docs/results_traffic_modes.json",
        ))
    p.add_argument("runs", type=Path, nargs="+", help="directories written by 'shail-sumo evaluate --out'")
    p.add_argument("--format", choices=("md", "latex"), default="md", help="Markdown or LaTeX")
    p.add_argument("--json", type=Path, metavar="FILE",
                   help="also write experiment -> model -> metric -> {mean, two_sigma, n_seeds}")
    p.add_argument("--figure", type=Path, metavar="PNG",
                   help="also draw the metrics and acceleration distributions into this PNG")
    p.add_argument("--merge", type=Path, metavar="JSON",
                   help="a results JSON (as --json writes) whose rows are kept where RUNS have none (e.g. rows whose "
                        "evaluation directories are elsewhere)")
    p.set_defaults(func=cmd_table)


def cmd_table(args: argparse.Namespace) -> int:
    import json

    from shail_sumo.evaluation.table import collect, render, render_modes

    results = collect(args.runs)
    if args.merge:
        from shail_sumo.errors import InputError

        try:
            kept = json.loads(args.merge.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(f"--merge {args.merge}: not a results JSON ({type(exc).__name__}); pass a file "
                             "written by 'shail-sumo table --json'") from None
        for exp, rows in kept.items():
            for model, stats in rows.items():
                results.setdefault(exp, {}).setdefault(model, stats)
    print(render(results, args.format), end="")
    if args.format == "md" and render_modes(results):
        print("\nUnder both traffic modes (replay | reactive):\n")
        print(render_modes(results), end="")
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, sort_keys=True) + "\n")
    if args.figure:
        from shail_sumo.evaluation.figures import results_figure

        results_figure(results, args.runs, args.figure)
    return 0


def _add_safety_figure(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "safety-figure",
        help="draw SHAIL's safety layer at work from evaluations of hail/shail runs",
        description="Draws SHAIL's safety layer at work from evaluations of hail or shail runs (their "
                    "decisions.csv): per option the share of decisions at which it was masked and at which it was "
                    "chosen, the share of options cut short by early termination, and one episode on the map with "
                    "the option executed at every step.",
        examples=(
            "shail-sumo safety-figure runs/eval_A_shail_1 --scenario out/FT --out shail_safety.png",
            "shail-sumo safety-figure runs/eval_A_shail_1 runs/eval_A_shail_2 --scenario out/FT --ego 13 "
            "--out shail_safety_ego13.png",
        ))
    p.add_argument("evals", type=Path, nargs="+", help="directories written by 'shail-sumo evaluate --run RUN'")
    p.add_argument("--scenario", type=Path, required=True, metavar="DIR",
                   help="the converted scenario they were evaluated on")
    p.add_argument("--ego", type=int, default=None, metavar="ID",
                   help="track id of the episode drawn on the map (default: of the first evaluation, the one that used "
                        "the most different options, then masked the most)")
    p.add_argument("--out", type=Path, required=True, metavar="PNG", help="PNG file")
    p.set_defaults(func=cmd_safety_figure)


def cmd_safety_figure(args: argparse.Namespace) -> int:
    from shail_sumo.evaluation.figures import safety_figure

    print(f"wrote {safety_figure(args.evals, args.scenario, args.out, args.ego)}")
    return 0


def _add_curves(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "curves",
        help="training curves of gail/hail/shail runs from their TensorBoard logs: per model and experiment, mean "
             "and 2 sigma over seeds",
        description="Draws training curves of gail, hail and shail runs from their TensorBoard logs (or "
                    "RUN/curves.json): the discriminator's reward and the share of training episodes without a "
                    "collision, per model and experiment, mean and 2 sigma over seeds.",
        examples=(
            "shail-sumo curves runs/gail_A_1 runs/gail_A_2 runs/shail_A_1 runs/shail_A_2 --out training_curves.png",
            "# keep the curves (kilobytes) beside the runs, to draw them again without the logs",
            "shail-sumo curves runs/shail_A_1 runs/shail_A_2 --save --out shail_curves.png",
        ))
    p.add_argument("runs", type=Path, nargs="+", help="training run directories (shail-sumo train --out)")
    p.add_argument("--out", type=Path, required=True, metavar="PNG", help="PNG file")
    p.add_argument("--save", action="store_true",
                   help="also write each run's curves into RUN/curves.json (kilobytes; read in place of the logs where "
                        "a folder has no TensorBoard logs)")
    p.set_defaults(func=cmd_curves)


def cmd_curves(args: argparse.Namespace) -> int:
    from shail_sumo.evaluation.curves import curves_figure, save_curves

    if args.save:
        for run in args.runs:
            print(f"wrote {save_curves(run)}")
    print(curves_figure(args.runs, args.out))
    return 0


def _add_render(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "render",
        help="one ego's episode driven by several models side by side on the map: a PNG strip of frames and a GIF "
             "(options models: executed and masked options), or live in sumo-gui (--gui)",
        description="Drives one ego's episode with several models and draws them side by side on the map with the "
                    "other vehicles (hail/shail: the executed and masked options): a GIF, and a PNG strip of frames "
                    "beside it. With --gui one model's episode plays live in sumo-gui instead (the first of --models, "
                    "or the --run), and no files are written; that needs a display.",
        examples=(
            "shail-sumo render --scenario sumo_nets/SYN_Roundabout --recording 0 --ego 13 --out episode_ego13.gif",
            "shail-sumo render --scenario out/FT --recording 4 --ego 27 --models expert,idm --run "
            "docs/runs/shail_smooth2M_B_1 --out ft4_ego27.gif",
            "# watch it live in sumo-gui",
            "shail-sumo render --scenario sumo_nets/SYN_Roundabout --recording 0 --ego 13 --models idm --gui",
            "shail-sumo render --scenario out/FT --recording 4 --ego 27 --run docs/runs/shail_smooth2M_B_1 --gui "
            "--delay-ms 50",
        ))
    p.add_argument("--scenario", type=Path, required=True, metavar="DIR", help="converted scenario directory")
    p.add_argument("--recording", type=int, default=0, metavar="N", help="recording number")
    p.add_argument("--ego", type=int, required=True, metavar="ID", help="track id of the ego")
    p.add_argument("--models", default="expert,idm", metavar="LIST",
                   help="baselines to draw: expert, idm, sumo (comma separated; '' for none)")
    p.add_argument("--run", type=run_path, action="append", default=[], help="a training run to draw (repeatable; "
                                                                             "'pretrained': the shipped SHAIL; "
                                                                             "default: none)")
    p.add_argument("--out", type=Path, metavar="GIF",
                   help="the GIF (the strip goes beside it as .png); needed unless --gui")
    p.add_argument("--gui", action="store_true", help="watch the episode live in sumo-gui instead of writing files")
    p.add_argument("--delay-ms", type=int, default=100, metavar="MS", help="with --gui: sumo-gui's delay per "
                                                                           "simulation step in milliseconds")
    p.set_defaults(func=cmd_render)


def cmd_render(args: argparse.Namespace) -> int:
    from shail_sumo.errors import InputError

    if not (args.scenario / "manifest.json").is_file():
        raise InputError(f"--scenario {args.scenario}: no manifest.json; pass a directory written by convert-scenario")
    models = [m for m in args.models.split(",") if m]
    if args.gui:
        return _watch(args, models)
    if args.out is None:
        raise InputError("render needs --out FILE.gif (or --gui to watch the episode live)")
    if not models and not args.run:
        raise InputError("nothing to draw: give --models and/or --run")
    from shail_sumo.evaluation.render import render_models

    png, gif = render_models(args.scenario, args.recording, args.ego, models, args.run, args.out)
    print(f"{png}\n{gif}")
    return 0


def _watch(args: argparse.Namespace, models: list[str]) -> int:
    """``render --gui``: one model's episode live in sumo-gui."""
    from shail_sumo.errors import InputError

    if args.out is not None:
        raise InputError(f"--out {args.out}: --gui shows the episode live and writes no files; leave out --out "
                         "(or leave out --gui to write the GIF)")
    if len(args.run) > 1:
        raise InputError(f"--gui shows one model, got {len(args.run)} --run; give one --run RUN (or none and "
                         "--models MODEL)")
    if args.delay_ms < 0:
        raise InputError(f"--delay-ms {args.delay_ms}: give a delay of 0 or more milliseconds, e.g. 100")
    if args.run:
        model, run_dir = run_model(args.run[0]), args.run[0]
    elif models:
        model, run_dir = models[0], None
    else:
        raise InputError("nothing to watch: give --models MODEL or --run RUN")
    from shail_sumo.evaluation.render import watch_gui

    watch_gui(args.scenario, args.recording, args.ego, model, run_dir, delay_ms=args.delay_ms)
    return 0


def _add_sweep(sub: argparse._SubParsersAction) -> None:
    p = _subparser(
        sub, "sweep",
        help="run experiments x models x seeds (training, evaluation, the table) as Ray tasks; again: skip what "
             "is done, resume what was interrupted",
        description="Runs experiments x models x seeds (training, evaluation, the table) as Ray tasks, each the "
                    "ordinary shail-sumo command in its own process. Run it again after an interruption: done "
                    "runs are skipped, interrupted ones resume from their checkpoint, failed ones are recorded with "
                    "their reason. Either --config CONFIG.toml --out OUT, or --status OUT. The config format and "
                    "OUT's layout: shail_sumo/training/sweep/__init__.py (e.g. scenarios/paper.toml).",
        examples=(
            "# a tiny sweep on the embedded synthetic roundabout: about a minute on two cores",
            "shail-sumo sweep --config scenarios/tiny_sweep.toml --out runs/tiny_sweep",
            "shail-sumo sweep --config scenarios/paper.toml --out runs/paper --cpus 2",
            "# on a Ray cluster (ray start --head on one machine, ray start --address HEAD:6379 on the others)",
            "shail-sumo sweep --config scenarios/paper.toml --out runs/paper --address HEAD:6379",
            "shail-sumo sweep --status runs/paper",
        ))
    what = p.add_mutually_exclusive_group(required=True)
    what.add_argument("--config", type=Path, metavar="TOML", help="the sweep's TOML file, e.g. scenarios/paper.toml")
    what.add_argument("--status", type=Path, metavar="OUT", help="print the state of every run of the sweep in OUT")
    p.add_argument("--out", type=Path, metavar="DIR", help="the sweep's directory (with --config)")
    p.add_argument("--address", default=None, metavar="HOST:PORT",
                   help="a running Ray cluster (host:port, or auto) (default: a local Ray started for this sweep)")
    p.add_argument("--cpus", type=int, default=None, metavar="N",
                   help="CPUs of the local Ray (default: all of this machine's)")
    p.set_defaults(func=cmd_sweep)


def cmd_sweep(args: argparse.Namespace) -> int:
    from shail_sumo.errors import InputError
    from shail_sumo.training.sweep import print_status, run_sweep

    if args.status is not None:
        if args.out or args.address or args.cpus is not None:
            raise InputError("--status OUT only reads OUT; leave out --out, --address and --cpus")
        return print_status(args.status)
    if args.out is None:
        raise InputError("sweep --config needs --out DIR (the sweep's directory)")
    return run_sweep(args.config, args.out, address=args.address, cpus=args.cpus)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="shail-sumo", description=DESCRIPTION, epilog=EPILOG,
                                     formatter_class=HelpFormatter)
    parser.add_argument("--version", action=_VersionAction, help="print the version of shail-sumo and of SUMO, "
                                                                 "and exit")
    sub = parser.add_subparsers(dest="command", required=True, metavar="SUBCOMMAND", title="subcommands")
    _add_convert(sub)
    _add_demo(sub)
    _add_export_fcd(sub)
    _add_evaluate(sub)
    _add_train(sub)
    _add_table(sub)
    _add_safety_figure(sub)
    _add_curves(sub)
    _add_render(sub)
    _add_sweep(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except ShailSumoError as exc:
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        print(f"shail-sumo {args.command}: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
