# Thin front doors; the logic lives in scripts/.
.PHONY: test demo bootstrap plugin clean

test: bootstrap
	bash scripts/run-tests.sh

bootstrap:
	bash scripts/bootstrap.sh

plugin:
	bash scripts/build-plugin.sh

clean:
	rm -rf build

# The report's 2-D Noh implosion (radius 113 to t = 60) at 4x the report's resolution
# (about 160,000 particles, a few minutes on 2 cores), with its figure.
demo: bootstrap
	.venv/bin/magisph run noh2d --np 2 --var dx=0.25 --outdir runs/noh2d --analyze
