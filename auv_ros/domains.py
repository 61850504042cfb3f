"""ROS_DOMAIN_ID leases: concurrent runs on one host never share a DDS domain.

A run holds an exclusive ``flock`` on ``<lock dir>/<id>.lock`` for its whole life; the kernel
releases it when the last holder exits, however it exits, so a crashed run never leaks a domain;
the launcher hands the lock's descriptor to its node processes (``fileno``), so a domain whose
nodes outlive their launcher is not leased again while they live.
Domains 1..101 are leased (0 is every other ROS user's default; Fast DDS on Linux maps
domains up to 232 to ports, ROS 2 recommends 0..101), starting at a random one so that
independent hosts' runs rarely collide either. Localhost-only discovery keeps runs on other
hosts apart anyway. A run may ask for a domain of its own (``--domain N``, or ``ROS_DOMAIN_ID``
set in its environment): any of 0..232, leased the same way and refused while another run holds
it. The lock directory is ``$AUV_GNC_DOMAIN_LOCKS`` or
``<tmp>/auv_gnc_domains`` (shared by every user of the host: files are created 0666).
"""

from __future__ import annotations

import fcntl
import os
import random
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

FIRST, LAST = 1, 101
#: the domains a run may ask for (Fast DDS on Linux maps 0..232 to ports)
ASKED_FIRST, ASKED_LAST = 0, 232


class DomainError(Exception):
    """No domain is free, or the lock directory is unusable."""


def lock_dir() -> Path:
    """Where the domain locks live."""
    return Path(os.environ.get('AUV_GNC_DOMAIN_LOCKS') or Path(tempfile.gettempdir()) / 'auv_gnc_domains')


@dataclass
class DomainLease:
    """An exclusively held domain id; ``release()`` (or leaving the ``with``) frees it."""

    domain_id: int
    _fd: int = field(repr=False)

    def fileno(self) -> int:
        """The lock's descriptor, for child processes to inherit (``Popen(pass_fds=...)``)."""
        return self._fd

    def release(self) -> None:
        """Give the domain back (idempotent)."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1

    def __enter__(self) -> DomainLease:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def _try_lock(path: Path) -> int | None:
    old = os.umask(0)
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    finally:
        os.umask(old)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None
    return fd


def requested_domain(option: int | None, environ: dict[str, str] | os._Environ[str]) -> int | None:
    """The domain a run asks for: ``option`` (``--domain``), else a non-empty ``ROS_DOMAIN_ID`` of
    ``environ``; None: any free one. DomainError for one outside 0..232."""
    if option is not None:
        where, value = '--domain', str(option)
    else:
        where, value = 'ROS_DOMAIN_ID', environ.get('ROS_DOMAIN_ID', '')
        if not value.strip():
            return None
    if not value.strip().isdigit() or not ASKED_FIRST <= int(value) <= ASKED_LAST:
        raise DomainError(f'{where}: must be an integer in [{ASKED_FIRST}, {ASKED_LAST}], got {value!r}')
    return int(value)


def lease_domain(first: int = FIRST, last: int = LAST, *, asked: int | None = None) -> DomainLease:
    """Lease a free domain in [first, last], or exactly ``asked``; DomainError when it is (they
    all are) held."""
    directory = _lock_directory()
    if asked is not None:
        fd = _lock(directory, asked)
        if fd is None:
            raise DomainError(f'ROS domain {asked} is held by another auv_gnc run (locks in {directory}): '
                              'choose another --domain (or ROS_DOMAIN_ID), or leave it out for a free one')
        return DomainLease(asked, fd)
    ids = list(range(first, last + 1))
    start = random.SystemRandom().randrange(len(ids))
    for domain in ids[start:] + ids[:start]:
        fd = _lock(directory, domain)
        if fd is not None:
            return DomainLease(domain, fd)
    raise DomainError(f'no free ROS domain: all of {first}..{last} are held by running auv_gnc runs '
                      f'(locks in {directory}); wait for one to end')


def _lock_directory() -> Path:
    directory = lock_dir()
    try:
        directory.mkdir(mode=0o777, parents=True, exist_ok=True)
        if directory.stat().st_uid == os.getuid():
            os.chmod(directory, 0o1777)
    except OSError as exc:
        raise DomainError(f'ROS domain locks: cannot use {directory}: {exc.strerror} '
                          '(set AUV_GNC_DOMAIN_LOCKS to a writable directory)') from exc
    return directory


def _lock(directory: Path, domain: int) -> int | None:
    """The descriptor holding ``domain``'s lock, or None if another holds it."""
    try:
        return _try_lock(directory / f'{domain}.lock')
    except OSError as exc:
        raise DomainError(f'ROS domain locks: cannot open {directory / f"{domain}.lock"}: {exc.strerror}') from exc
