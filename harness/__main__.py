import sys

from .cli import run

if __spec__ is not None and __spec__.name.startswith("harness.") and "shadergrade" in sys.modules:
    print("shadergrade: `python -m harness` is the old name (it goes in 0.3): run `shadergrade` or "
          "`python -m shadergrade`", file=sys.stderr)
run()
