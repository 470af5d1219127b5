"""Build hook of the magisph package (metadata: pyproject.toml).

A copy of the package installed into another environment (``pip install
/path/to/checkout/python``, not editable) still needs the checkout it was
built from: the plugin build (build/magiplugin.so), the built-in cases'
input scripts (examples/) and the venv's lmp (.venv/bin/lmp). build_py
records that checkout in magisph/_checkout.py; magisph.env.checkout() reads
it (MAGISPH_ROOT overrides it, e.g. after the checkout moved).
"""

from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithCheckout(build_py):
    def run(self):
        super().run()
        root = Path(__file__).resolve().parent.parent
        if (root / "examples").is_dir() and not getattr(self, "editable_mode", False):
            target = Path(self.build_lib) / "magisph" / "_checkout.py"
            target.write_text("# written by python/setup.py: the checkout this copy was built from\n"
                              f"ROOT = {str(root)!r}\n")


setup(cmdclass={"build_py": BuildPyWithCheckout})
