# `make docs` builds this site into build/site with --strict: every warning (a broken link, a page missing
# from the nav) fails the build, and a test runs it. The README is the home page and renders/ the pictures,
# both from outside docs/ (docs/hooks/repo_files.py brings them in and fixes their links).
site_name: pipetool
site_description: Automatic 3D layout of building pipes, from the command line
docs_dir: docs
site_dir: build/site
use_directory_urls: false
theme:
  name: mkdocs
hooks:
  - docs/hooks/repo_files.py
exclude_docs: |
  hooks/
nav:
  - Home: index.md
  - User guide:
      - Scene and layout formats: formats.md
      - Commands: commands.md
      - Methods: methods.md
      - Many pipes: many-pipes.md
      - Branched networks: networks.md
      - Slopes, hangers and ordering: order.md
      - A whole storey: storey.md
      - IFC in and out: ifc.md
      - Pictures and the view: rendering.md
      - Ray: ray.md
      - Errors and limits: errors.md
  - The paper:
      - Reproducing the paper: reproduce.md
      - The learned router: learned-router.md
  - Benchmarks: performance.md
  - Contributing: development.md
