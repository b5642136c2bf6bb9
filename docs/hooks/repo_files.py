"""MkDocs hooks (mkdocs.yml): the site's home page is the README and its pictures are renders/, both outside
docs/. They are added to the site as files, and the links between them and the pages are rewritten: the
README's `docs/x.md` to `x.md`, the pages' `../README.md` to `index.md` and `../renders/` to `renders/`."""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parents[2]


def on_files(files, config):
    files.append(File.generated(config, "index.md", abs_src_path=str(ROOT / "README.md")))
    for p in sorted((ROOT / "renders").iterdir()):
        if p.suffix in (".png", ".html"):
            files.append(File.generated(config, f"renders/{p.name}", abs_src_path=str(p)))
    return files


def on_page_markdown(markdown, page, config, files):
    if page.file.src_uri == "index.md":
        return re.sub(r"\]\(docs/", "](", markdown)
    markdown = re.sub(r"\]\(\.\./README\.md", "](index.md", markdown)
    return re.sub(r"\]\(\.\./renders/", "](renders/", markdown)
