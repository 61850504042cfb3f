"""``--set KEY=VALUE``: the value read as a configuration file is (one line naming the set and
what is allowed, never a traceback), its size bounded, YAML 1.2's floats read as floats, and the
set file the launcher hands its node processes."""

from __future__ import annotations

import math
from itertools import pairwise
from pathlib import Path

import pytest

from auv_config.errors import ConfigError
from auv_config.overrides import MAX_FILE_BYTES, parse_set, read_set_file, write_set_file
from auv_config.scenario import load_scenario

SCENARIO = 'guo2003_square'
#: a mapping whose aliases expand to 10^9 nodes (each level nine of the one before)
ALIAS_BOMB = ('{a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol], '
              + ', '.join(f'{c}: &{c} [{", ".join([f"*{p}"] * 9)}]' for p, c in pairwise('abcdefghi')) + '}')


def _refused(*sets: str) -> str:
    """The one-line error of loading the scenario with ``sets``."""
    with pytest.raises(ConfigError) as info:
        load_scenario(SCENARIO, sets=sets)
    message = str(info.value)
    assert '\n' not in message
    return message


@pytest.mark.parametrize(('text', 'message'), [
    ('seed=' + '9' * 5000,
     "--set 'seed=999999999999...999999999999999999': invalid YAML value: line 1, column 1: "
     "cannot read '99999999999999999...999999999999999999' as tag:yaml.org,2002:int"),
    ('route.waypoints=' + '[' * 2000 + ']' * 2000,
     "--set 'route.waypoints=[...]]]]]]]]]]]]]]]]]]': invalid YAML value: line 1, column 33: "
     'nested too deeply (more than 32 levels)'),
    ('controllers.heading={type: guo2003_heading, g_u: 1, g_u: 2}',
     "--set 'controllers.headi...g, g_u: 1, g_u: 2}': invalid YAML value: line 1, column 33: "
     "duplicate key 'g_u' (first at line 1)"),
    ('controllers.heading=' + ALIAS_BOMB,
     "--set 'controllers.headi..., *h, *h, *h, *h]}': invalid YAML value: line 1, column 278: "
     'aliases expand the document to more than 1000000 nodes'),
    ('controllers.heading.g_u=[1',
     "--set 'controllers.heading.g_u=[1': invalid YAML value: line 1, column 3: while parsing a flow sequence: "
     "expected ',' or ']', but got '<stream end>'"),
    ('description=' + 'x' * (64 * 1024 + 1),
     "--set 'description=xxxxx...xxxxxxxxxxxxxxxxxx': the value must be at most 64 KiB (65536 bytes), "
     'got 65537 bytes'),
    ('description=' + 'é' * (32 * 1024 + 1),     # two UTF-8 bytes a character
     "--set 'description=ééééé...éééééééééééééééééé': the value must be at most 64 KiB (65536 bytes), "
     'got 65538 bytes'),
    ('duration=1e300', 'scenario.command_source.duration: must be <= time_limit (1000 s), got 1e+300'),
    ('duration=-1E-3', 'scenario.command_source.duration: must be a finite number > 0, got -0.001'),
    ('duration=.inf', 'scenario.command_source.duration: must be a finite number > 0, got inf'),
])
def test_a_bad_value_is_refused_in_one_line(text: str, message: str) -> None:
    assert _refused(text) == message


def test_a_value_of_64_kib_is_read() -> None:
    assert load_scenario(SCENARIO, sets=['description=' + 'x' * 64 * 1024]).description == 'x' * 64 * 1024


def test_the_sets_of_a_run_are_bounded_together() -> None:
    sets = ['description=' + 'x' * 60_000] * 5
    assert _refused(*sets) == ('--set: the 5 KEY=VALUE together must be at most 256 KiB (262144 bytes), '
                               'got 300060 bytes')
    assert load_scenario(SCENARIO, sets=sets[:4]).description == 'x' * 60_000


@pytest.mark.parametrize(('value', 'read'), [
    ('1e3', 1000.0), ('1E-3', 0.001), ('-2.5e+4', -25000.0), ('.5', 0.5), ('+.5e3', 500.0), ('1.0e300', 1e300),
    ('1.', 1.0), ('1e400', math.inf), ('.inf', math.inf), ('-.Inf', -math.inf), ('1_000.5', 1000.5),
])
def test_yaml_1_2_floats_are_floats(value: str, read: float) -> None:
    path, parsed = parse_set(f'duration={value}')
    assert path == ('command_source', 'duration')
    assert type(parsed) is float and parsed == read


@pytest.mark.parametrize(('value', 'read'), [
    ('12', 12), ('-7', -7), ('+1', 1), ('1_000', 1000), ('0x1f', 31), ('0', 0),
    ('1e', '1e'), ('e3', 'e3'), ('.e3', '.e3'), ('1.5.3', '1.5.3'), ('"1e3"', '1e3'),
])
def test_integers_stay_integers_and_other_text_strings(value: str, read: object) -> None:
    parsed = parse_set(f'seed={value}')[1]
    assert type(parsed) is type(read) and parsed == read


def test_nan_is_a_float() -> None:
    assert math.isnan(parse_set('duration=.NaN')[1])


def test_1e3_is_a_duration_of_1000_s() -> None:
    gnc = load_scenario(SCENARIO, sets=['duration=1e3', 'time_limit=2e3']).gnc
    assert gnc is not None and gnc.duration == 1000.0


def test_a_set_file_gives_back_the_sets_written(tmp_path: Path) -> None:
    sets = ('seed=3', 'description="tab\there, é, 漢, \\u0001"', 'route.waypoints=[[0, 0], [1e3, 5]]', 'name=')
    write_set_file(tmp_path / 'sets.json', sets)
    assert read_set_file(tmp_path / 'sets.json') == sets
    write_set_file(tmp_path / 'none.json', ())
    assert read_set_file(tmp_path / 'none.json') == ()


@pytest.mark.parametrize(('content', 'message'), [
    (b'{"seed": 3}', "must be a JSON list of KEY=VALUE strings, got {'seed': 3}"),
    (b'["seed=3", 4]', "must be a JSON list of KEY=VALUE strings, got ['seed=3', 4]"),
    (b'["seed=3"', "must be a JSON list of KEY=VALUE strings (Expecting ',' delimiter: line 1 column 10 (char 9))"),
    (b'\xff\xfe\x00', "must be a JSON list of KEY=VALUE strings ('utf-16-le' codec can't decode byte 0x00 in "
                      'position 2: truncated data)'),
    (b'[' * 200_000, 'must be a JSON list of KEY=VALUE strings (maximum recursion depth exceeded while decoding '
                     'a JSON array from a unicode string)'),
])
def test_a_bad_set_file_is_refused_in_one_line(tmp_path: Path, content: bytes, message: str) -> None:
    path = tmp_path / 'sets.json'
    path.write_bytes(content)
    with pytest.raises(ConfigError) as info:
        read_set_file(path)
    assert str(info.value) == f'set_file {path}: {message}'


def test_a_set_file_too_large_is_one_line(tmp_path: Path) -> None:
    path = tmp_path / 'sets.json'
    path.write_bytes(b' ' * (MAX_FILE_BYTES + 1))
    with pytest.raises(ConfigError) as info:
        read_set_file(path)
    assert str(info.value) == f'set_file: {path} is larger than 1835008 bytes'


def test_a_missing_set_file_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(ConfigError) as info:
        read_set_file(tmp_path / 'gone.json')
    assert str(info.value) == f'set_file: cannot read {tmp_path / "gone.json"}: No such file or directory'


def test_an_unwritable_set_file_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(ConfigError) as info:
        write_set_file(tmp_path / 'no' / 'sets.json', ('seed=3',))
    assert str(info.value) == (f'--set: cannot write the set file {tmp_path / "no" / "sets.json"}: '
                               'No such file or directory')
