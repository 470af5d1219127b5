"""Stability suite: hard scenes run to completion with their invariants
checked every few steps (docs/stability.md).

    python examples/stability/stability.py [SCENE ...] [--every N] [--list] [--out runs/stability]

The scenes, the checks and the driver are magisph.stability (the installed
package; `python -m magisph.stability` is the same command line). This
script is its command line, and every name of it is importable from here
too: SCENES, TUBE, BLOCK, BAR, TAIL, build_tube, build_input, build_block,
build_bar, run_scene, line, main, ...
"""

from magisph.stability import *  # noqa: F401,F403  (SCENES, build_*, run_scene, ...)
from magisph.stability import main

if __name__ == "__main__":
    main()
