"""ROS_DOMAIN_ID leases: held domains are never leased again until every holder has exited."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from auv_ros.domains import DomainError, lease_domain, requested_domain


@pytest.fixture
def locks(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    directory = tmp_path / 'locks'
    monkeypatch.setenv('AUV_GNC_DOMAIN_LOCKS', str(directory))
    return directory


def test_concurrent_leases_get_distinct_domains(locks: Path) -> None:
    leases = [lease_domain(1, 8) for _ in range(8)]
    try:
        assert sorted(lease.domain_id for lease in leases) == list(range(1, 9))
        with pytest.raises(DomainError, match=r'no free ROS domain: all of 1\.\.8 are held .* wait for one to end'):
            lease_domain(1, 8)
    finally:
        for lease in leases:
            lease.release()
    with lease_domain(1, 8) as again:   # released ones are free again
        assert 1 <= again.domain_id <= 8


def test_another_process_holding_a_domain_excludes_it(locks: Path) -> None:
    """A child holds domain 3 of 3..4 (as a run's nodes hold their launcher's lease): we get 4."""
    code = ('import sys; from auv_ros.domains import lease_domain; lease = lease_domain(3, 3); '
            'print(lease.domain_id, flush=True); sys.stdin.read()')
    child = subprocess.Popen([sys.executable, '-c', code], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == '3'
        with lease_domain(3, 4) as lease:
            assert lease.domain_id == 4
    finally:
        child.communicate('')
    with lease_domain(3, 3) as lease:   # the child exited: the kernel freed its lock
        assert lease.domain_id == 3


def test_an_inherited_lease_outlives_its_leaser(locks: Path) -> None:
    """The launcher hands its lease to node processes: while one lives, the domain stays held."""
    lease = lease_domain(5, 5)
    child = subprocess.Popen([sys.executable, '-c', 'import sys; sys.stdin.read()'], stdin=subprocess.PIPE,
                             pass_fds=(lease.fileno(),))
    lease.release()
    try:
        with pytest.raises(DomainError):
            lease_domain(5, 5)
    finally:
        child.communicate(b'')
    with lease_domain(5, 5) as again:
        assert again.domain_id == 5


def test_an_unusable_lock_directory_is_one_clear_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    blocker = tmp_path / 'file'
    blocker.write_text('')
    monkeypatch.setenv('AUV_GNC_DOMAIN_LOCKS', str(blocker / 'locks'))
    with pytest.raises(DomainError, match=r'ROS domain locks: cannot use .*set AUV_GNC_DOMAIN_LOCKS'):
        lease_domain()


def test_an_asked_domain_is_leased_as_any_other(locks: Path) -> None:
    with lease_domain(asked=0) as zero, lease_domain(asked=232) as last:
        assert (zero.domain_id, last.domain_id) == (0, 232)
        with pytest.raises(DomainError, match=rf'^ROS domain 0 is held by another auv_gnc run \(locks in {locks}\): '
                                              r'choose another --domain \(or ROS_DOMAIN_ID\), or leave it out for a '
                                              r'free one$'):
            lease_domain(asked=0)
        with lease_domain(1, 1) as free:              # an asked domain is not one of the free ones' to take
            assert free.domain_id == 1
    with lease_domain(asked=0) as again:
        assert again.domain_id == 0


@pytest.mark.parametrize(('option', 'environ', 'expected'), [
    (None, {}, None), (None, {'ROS_DOMAIN_ID': ''}, None), (None, {'ROS_DOMAIN_ID': '42'}, 42),
    (7, {'ROS_DOMAIN_ID': '42'}, 7), (0, {}, 0),
])
def test_the_domain_a_run_asks_for(option: int | None, environ: dict[str, str], expected: int | None) -> None:
    assert requested_domain(option, environ) == expected


@pytest.mark.parametrize(('option', 'environ', 'message'), [
    (233, {}, "--domain: must be an integer in [0, 232], got '233'"),
    (-1, {}, "--domain: must be an integer in [0, 232], got '-1'"),
    (None, {'ROS_DOMAIN_ID': 'x'}, "ROS_DOMAIN_ID: must be an integer in [0, 232], got 'x'"),
])
def test_a_domain_out_of_range_is_one_line(option: int | None, environ: dict[str, str], message: str) -> None:
    with pytest.raises(DomainError) as err:
        requested_domain(option, environ)
    assert str(err.value) == message
