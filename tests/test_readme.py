import re

from conftest import REPO


def _commands():
    text = (REPO / "README.md").read_text()
    block = re.search(r"```bash\n(.*?)```", text, re.S).group(1)
    return [line.strip() for line in block.splitlines() if line.strip() and not line.startswith("#")]


def test_readme_opens_with_the_two_setup_commands():
    install_and_run, install_and_test = _commands()[:2]
    assert install_and_run.startswith("python -m pip install -e . &&")
    assert install_and_test.startswith("python -m pip install -e '.[test]' &&")


def test_ci_runs_exactly_the_readme_test_command():
    ci = (REPO / ".ci" / "run").read_text().splitlines()
    assert _commands()[1] in [line.strip() for line in ci]
