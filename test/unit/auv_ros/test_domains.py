"""ROS_DOMAIN_ID leases: held domains are never leased again until every holder has exited."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from auv_ros.domains import DomainError, lease_domain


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
