import re

from conftest import REPO

README = REPO / "README.md"


def _commands():
    """The shell commands of the README's bash blocks, in order."""
    text = README.read_text()
    blocks = re.findall(r"^```bash\n(.*?)^```", text, re.S | re.M)
    return [line.strip() for block in blocks for line in block.splitlines()
            if line.strip() and not line.lstrip().startswith("#")]


def test_readme_opens_with_the_two_setup_commands():
    install_and_run, install_and_test = _commands()[:2]
    assert install_and_run.startswith("python -m pip install -e . &&")
    assert install_and_test == "python -m pip install -e '.[test]' && python -m pytest"


def test_ci_runs_exactly_the_readme_test_command():
    ci = (REPO / ".ci" / "run").read_text().splitlines()
    assert _commands()[1] in [line.strip() for line in ci]


def test_readme_reads_in_five_minutes():
    """About 150-200 lines: what it is, the two commands, one picture, one snippet, a map of
    the docs; the rest is in docs/."""
    text = README.read_text()
    assert len(text.splitlines()) <= 200
    assert len(re.findall(r"^```python", text, re.M)) == 1
    pictures = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", text)
    assert pictures == ["docs/img/rerun_urban_corridor.png"]
    assert (REPO / pictures[0]).exists()
    for page in ("model", "controller", "batch", "prioritization", "your-scenario", "results",
                 "benchmarks", "architecture", "nomenclature", "errors", "physical-mode"):
        assert f"(docs/{page}.md)" in text, f"the README's map of the docs lacks docs/{page}.md"
