"""The command line explains itself: --version, the top-level help, every subcommand's examples (they
parse as the CLI's own options) and defaults. Fast: nothing here converts, simulates or trains."""

from __future__ import annotations

import argparse
import json
import re
import shlex
from importlib import metadata
from pathlib import Path

import pytest

from shail_sumo.cli import HelpFormatter, build_parser, main
from shail_sumo.errors import InputError
from shail_sumo.paths import SYNTHETIC_SCENARIO


def _subparsers(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    (action,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(action.choices)


SUBCOMMANDS = sorted(_subparsers(build_parser()))


@pytest.fixture(autouse=True)
def _wide(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("COLUMNS", "1000")  # no wrapping: a help text reads as one line per option


def _command_lines(text: str) -> list[str]:
    return [line.strip() for line in text.splitlines() if line.strip().startswith("shail-sumo ")]


def _parse(line: str) -> argparse.Namespace:
    try:
        return build_parser().parse_args(shlex.split(line)[1:])
    except SystemExit:
        pytest.fail(f"the example does not parse: {line}")


def test_version(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code in (0, None)
    out = capsys.readouterr().out.strip()
    assert out == f"shail-sumo {metadata.version('shail-sumo')} (SUMO {metadata.version('eclipse-sumo')})"


def test_top_level_help_describes_the_tool_and_names_every_subcommand() -> None:
    parser = build_parser()
    text = parser.format_help()
    assert "Heavy imports" not in text and "``" not in text
    assert "INTERACTION" in text and "libsumo" in text and "SHAIL" in text
    for name in SUBCOMMANDS:
        assert re.search(rf"^\s+{re.escape(name)}\s", text, re.M), name
    assert "typical workflow:" in text and "README.md" in text and "docs/" in text
    lines = _command_lines(parser.epilog)
    assert [shlex.split(line)[1] for line in lines][:3] == ["convert-scenario", "train", "evaluate"]
    for line in lines:
        _parse(line)


@pytest.mark.parametrize("name", SUBCOMMANDS)
def test_every_subcommand_has_examples_that_parse(name: str) -> None:
    sub = _subparsers(build_parser())[name]
    assert sub.formatter_class is HelpFormatter
    assert sub.description
    text = sub.format_help()
    assert "\nexamples:\n" in text
    examples = text.split("\nexamples:\n", 1)[1]
    lines = _command_lines(examples)
    assert lines, f"{name}: no example"
    for line in examples.splitlines():  # every line of the section is an example or a '#' comment
        assert (line.strip() + " ").startswith(("#", f"shail-sumo {name} ")), line
    for line in lines:
        args = _parse(line)
        assert args.command == name and callable(args.func)


@pytest.mark.parametrize("name", SUBCOMMANDS)
def test_every_option_with_a_default_shows_it(name: str) -> None:
    """Options with a default say it as '(default: X)'; on/off flags are off unless given and say what
    they do instead; None defaults say in words what happens without them, where they say anything."""
    sub = _subparsers(build_parser())[name]
    for action in sub._actions:
        if not action.option_strings or action.help == argparse.SUPPRESS or action.default is argparse.SUPPRESS:
            continue
        fmt = sub._get_formatter()
        fmt.add_argument(action)
        text = " ".join(fmt.format_help().split())
        assert "(default: None)" not in text and "(default: False)" not in text and "(default: True)" not in text
        if action.default is None or isinstance(action.default, bool):
            continue
        shown = "none" if action.default == [] else str(action.default)
        assert f"default: {shown}" in text, f"{name} {action.option_strings[0]}: {text}"


def test_render_gui_watches_one_model(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    calls: list[tuple] = []

    def watch_gui(scenario, recording, ego, model, run_dir=None, delay_ms=100):
        calls.append((scenario, recording, ego, model, run_dir, delay_ms))

    monkeypatch.setattr("shail_sumo.evaluation.render.watch_gui", watch_gui, raising=False)
    scn = str(SYNTHETIC_SCENARIO)
    assert main(["render", "--scenario", scn, "--ego", "13", "--gui"]) == 0
    assert calls[-1] == (Path(scn), 0, 13, "expert", None, 100)
    assert main(["render", "--scenario", scn, "--recording", "2", "--ego", "7", "--models", "idm,expert", "--gui",
                 "--delay-ms", "40"]) == 0
    assert calls[-1] == (Path(scn), 2, 7, "idm", None, 40)
    run = tmp_path / "shail_A_1"
    run.mkdir()
    (run / "config.json").write_text(json.dumps({"model": "shail"}))
    assert main(["render", "--scenario", scn, "--ego", "13", "--run", str(run), "--gui"]) == 0
    assert calls[-1] == (Path(scn), 0, 13, "shail", run, 100)
    assert len(calls) == 3


@pytest.mark.parametrize("argv, words", [
    (["--gui", "--out", "x.gif"], "--out x.gif"),
    (["--gui", "--run", "a", "--run", "b"], "one --run"),
    (["--gui", "--delay-ms", "-5"], "--delay-ms -5"),
    (["--gui", "--models", ""], "nothing to watch"),
    (["--gui", "--run", "no_such_run"], "not a training run"),
    ([], "needs --out"),
])
def test_render_bad_input_is_one_line_and_exit_2(argv: list[str], words: str, monkeypatch: pytest.MonkeyPatch,
                                                 capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr("shail_sumo.evaluation.render.watch_gui", lambda *a, **k: pytest.fail("watched"),
                        raising=False)
    assert main(["render", "--scenario", str(SYNTHETIC_SCENARIO), "--ego", "13", *argv]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and words in err and err.startswith("shail-sumo render: error:")


def test_render_gui_without_a_display_is_one_line_and_exit_2(monkeypatch: pytest.MonkeyPatch,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    def watch_gui(*args, **kwargs):
        raise InputError("sumo-gui needs a display (DISPLAY is not set); run it on a desktop, or render a GIF "
                         "with --out")

    monkeypatch.setattr("shail_sumo.evaluation.render.watch_gui", watch_gui, raising=False)
    assert main(["render", "--scenario", str(SYNTHETIC_SCENARIO), "--ego", "13", "--gui"]) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "needs a display" in err
