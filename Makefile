# Thin front doors; the logic lives in scripts/.
.PHONY: test bootstrap plugin clean

test: bootstrap
	bash scripts/run-tests.sh

bootstrap:
	bash scripts/bootstrap.sh

plugin:
	bash scripts/build-plugin.sh

clean:
	rm -rf build
