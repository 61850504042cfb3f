"""Bad command lines: one line naming the option and what is allowed, exit 2, nothing started or written."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from repo_paths import CONFIG

from auv_sim.cli import main


def _files(root: Path) -> list[Path]:
    return sorted(root.rglob('*'))


@pytest.fixture
def place(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """A working directory holding one file and one non-empty directory."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / 'a_file').write_text('x')
    (tmp_path / 'full').mkdir()
    (tmp_path / 'full' / 'something').write_text('x')
    return tmp_path


@pytest.mark.parametrize(('args', 'message'), [
    (['--bag', ''], "--bag: must name a new directory, got ''"),
    (['--bag', '.'], "--bag: must name a new directory, got '.'"),
    (['--bag', 'a_file'], '--bag a_file: is a file, not a directory; choose a new directory'),
    (['--bag', 'a_file/below'], '--bag a_file/below: cannot create it: '),
    (['--bag', 'full'], '--bag full: already exists and is not empty; choose a new directory'),
    (['--bag', 'x\0y'], "--bag 'x\\x00y': not a usable path"),
    (['--headless', '--bag', 'new'], '--headless records no bag: drop --bag/--analyze, or run the node graph'),
    (['--headless', '--analyze'], '--headless records no bag: drop --bag/--analyze, or run the node graph'),
])
def test_bad_run_options(place: Path, capsys: pytest.CaptureFixture[str], args: list[str], message: str) -> None:
    before = _files(place)
    assert main(['run', 'turning_circle', *args]) == 2
    out = capsys.readouterr()
    assert out.out == ''
    assert out.err.startswith(f'auv-sim: {message}') and out.err.count('\n') == 1, out.err
    assert _files(place) == before


def test_reindex_of_no_bag_is_one_line(place: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(['bag', 'reindex', 'full']) == 2
    err = capsys.readouterr().err
    assert err.startswith('auv-sim: ') and err.count('\n') == 1 and 'full' in err


def test_check_says_valid_in_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(['check', 'gao2012_3d', '--sea', 'current+waves']) == 0
    assert capsys.readouterr().out == ('gao2012_3d: valid (nps_auv2, sea current+waves, seed 1, sensors tactical: '
                                       'imu, dvl, depth, nodes plant, navigator, waypoint_switcher, guidance, '
                                       'heading_controller, depth_controller, limiter, recorder)\n')


def test_list_names_the_scenarios_and_the_sensor_suites(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(['list']) == 0
    out = capsys.readouterr().out
    assert out.startswith('drift ') and '\nsensor suites (config/sensors.yaml' in out
    suites = out.split('sensor suites')[1].splitlines()[1:]
    assert [line.split()[0] for line in suites] == ['low_cost', 'nav_grade', 'tactical']
    assert suites[1].split(maxsplit=1)[1].startswith("Navigation grade, the AUV-HM1's class")


def test_a_diverging_plant_is_one_line_not_a_traceback(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Positive roll damping (K_p = +0.9, inside the data bounds) makes the hull roll away within a
    second: headless, the run ends with the plant's reason."""
    root = CONFIG
    vehicle = tmp_path / 'unstable.yaml'
    vehicle.write_text((root / 'vehicles' / 'nps_auv2.yaml').read_text().replace('Kp: -1.1e-2', 'Kp: 0.9'))
    data = yaml.safe_load((root / 'scenarios' / 'turning_circle.yaml').read_text())
    data['vehicle'] = str(vehicle)
    data['initial']['velocity'] = [1.5, 0.0, 0.0, 0.3, 0.0, 0.0]
    scenario = tmp_path / 's.yaml'
    scenario.write_text(yaml.safe_dump(data))
    assert main(['run', str(scenario), '--headless']) == 2
    err = capsys.readouterr().err
    assert err.startswith('auv-sim: plant state diverged at t = ') and err.count('\n') == 1, err


@pytest.mark.parametrize(('sets', 'message'), [
    (['controllers.heading.g_u=-5'], 'scenario.command_source.controllers.heading.g_u: must be a finite number > 0'),
    (['timing.control_period=0.055'], 'scenario.timing.control_period: must be a whole multiple of dt'),
    (['g_u'], "--set 'g_u': must be KEY=VALUE with KEY a dotted path"),
    (['colour=red'], "--set 'colour=red': 'colour' is not a scenario field; known: name,"),
    (['seed.x=1'], "--set 'seed.x=1': scenario.seed is 1, not a mapping"),
    (['controllers.heading.g_u=[1'], "--set 'controllers.heading.g_u=[1': invalid YAML value: line 1, column 3: "
                                     "while parsing a flow sequence: expected ',' or ']', but got '<stream end>'"),
])
def test_set_errors_are_the_fields_own(sets: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ['check', 'guo2003_square']
    for s in sets:
        argv += ['--set', s]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(f'auv-sim: {message}') and err.count('\n') == 1, err


def test_set_changes_the_field_it_names() -> None:
    from auv_config.scenario import load_scenario

    sets = ['controllers.heading.g_u=120', 'controllers.heading.allow_unstable=true', 'route.switching.threshold=8',
            'command_source.duration=500']
    gnc = load_scenario('guo2003_square', sets=sets).gnc
    assert gnc.controllers['heading'].params.params.g_u == 120.0
    assert gnc.route.switching.threshold == 8.0 and gnc.duration == 500.0
    # G_u = 120 N·m lowers the slope bound (23) to 4.3, under the design's 5.35: refused unless allowed
    assert main(['check', 'guo2003_square', '--set', 'controllers.heading.g_u=120']) == 2
    assert main(['check', 'guo2003_square', *(a for s in sets for a in ('--set', s))]) == 0


@pytest.mark.parametrize(('sets', 'message'), [
    (['description=' + 'x' * 70_000, 'name=' + 'y' * 70_000],
     "--set 'description=xxxxx...xxxxxxxxxxxxxxxxxx': the value must be at most 64 KiB (65536 bytes), got 70000 bytes"),
    (['description=' + 'x' * 60_000] * 5,
     '--set: the 5 KEY=VALUE together must be at most 256 KiB (262144 bytes), got 300060 bytes'),
])
def test_oversize_sets_are_refused_before_a_run_starts(place: Path, capsys: pytest.CaptureFixture[str],
                                                       sets: list[str], message: str) -> None:
    before = _files(place)
    assert main(['run', 'turning_circle', '--bag', 'new', *(a for s in sets for a in ('--set', s))]) == 2
    out = capsys.readouterr()
    assert out.out == '' and out.err == f'auv-sim: {message}\n'
    assert _files(place) == before
