# pre-commit install   (then these run on every commit; `pre-commit run --all-files` by hand)
# Local hooks on the project's own .venv (bash scripts/setup.sh): the same pinned ruff
# and mypy the test suite runs, nothing fetched from the network.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint)
        entry: .venv/bin/python -m ruff check
        language: system
        types: [python]
      - id: mypy
        name: mypy (wfm_core, wfm_ros)
        entry: .venv/bin/python -m mypy
        language: system
        pass_filenames: false
        files: ^wfm_(core|ros)/
      - id: library-tests
        name: library tests (no ROS)
        entry: .venv/bin/python -m pytest -q -x -m "not ros" tests/core
        language: system
        pass_filenames: false
        stages: [pre-push]
