"""The README is what a newcomer reads first: at most 200 lines, the two commands that matter
(`make demo`, `make test`), and links into the docs that resolve to pages of the site."""

from __future__ import annotations

import re

from repo_paths import ROOT

README = (ROOT / 'README.md').read_text(encoding='utf-8')


def test_the_readme_is_short_and_shows_the_two_commands() -> None:
    assert len(README.splitlines()) <= 200
    assert 'make demo' in README and 'make test' in README


def test_the_readmes_links_into_the_docs_name_existing_pages() -> None:
    links = re.findall(r'\]\((docs/[^)#]+)(?:#[^)]*)?\)', README)
    assert links
    for link in links:
        assert (ROOT / link).is_file(), link
