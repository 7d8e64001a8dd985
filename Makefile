# Reproduction of Wang & Menon (arXiv:0710.3758). See README.md.
CARGO  ?= cargo
REPRO  := target/release/repro
JOBS   ?=
JOBSFLAG := $(if $(JOBS),--jobs $(JOBS),)

.PHONY: all figures calibrate height-long quick test test-slurm bench stress stress-long report clean

all: figures

$(REPRO): FORCE
	$(CARGO) build --release --locked

FORCE:

## Rebuild every figure at paper quality, then the numbers in the report.
figures: $(REPRO)
	$(REPRO) run --all --quality paper $(JOBSFLAG)
	$(REPRO) report

## Error bars against the seed-to-seed scatter: every target rerun at 7
## further seeds at paper quality into calibration/ (resumable: a seed
## already done by the same code is skipped). Run after `make figures`,
## whose summaries are seed 0; then the report's seed column.
calibrate: $(REPRO)
	$(REPRO) calibrate --all $(JOBSFLAG)
	if [ -d figures/height_long.parts ]; then $(REPRO) calibrate height_long --from-parts figures/height_long.parts --groups $(LONG_GROUPS); fi
	$(REPRO) report

## The height study run to decide whether the boundary is forgotten
## (about 9 core-hours): the scene's 216 paper replicas in shards of
## 4, each written to figures/height_long.parts/ as it finishes (a cut-off
## session loses one shard; a shard already there is skipped), then merged
## into figures/height_long.*, its errors calibrated from 12 independent
## groups of its replicas (calibration/height_long.*), then the report. The
## shards are kept: they are the calibration's input. Shards computed by
## earlier code are vouched for in the merge by recomputing one replica of
## each code version (about 3 core-minutes each). After an edit of the
## scene the kept shards stay: the merge computes, for every replica, only
## the jobs the edit changed (a point's `reruns` entry, say) and takes the
## rest from the shards.
LONG_REPLICAS := 216
LONG_SHARD := 4
LONG_GROUPS := 12
height-long: $(REPRO)
	mkdir -p figures/height_long.parts
	for a in $$(seq 0 $(LONG_SHARD) $$(($(LONG_REPLICAS) - 1))); do \
	  b=$$((a + $(LONG_SHARD))); \
	  test -f figures/height_long.parts/height_long.partial-$$a-$$b.json && continue; \
	  $(REPRO) run height_long --replicas $$a..$$b --out figures/height_long.parts $(JOBSFLAG) || exit 1; \
	done
	$(REPRO) merge --rerun-changed --out figures figures/height_long.parts
	$(REPRO) calibrate height_long --from-parts figures/height_long.parts --groups $(LONG_GROUPS)
	$(REPRO) report

## The same at quick quality into target/quick (nothing committed changes).
quick: $(REPRO)
	$(REPRO) run --all --quality quick --out target/quick $(JOBSFLAG)

## Regression and physics tests (what CI runs).
test:
	$(CARGO) test --locked

## A real one-node SLURM cluster: 4-shard job array + merge vs a local run.
## INSTALLS slurm-wlm and munge with apt-get if missing (needs root).
test-slurm: $(REPRO)
	scripts/test-slurm.sh $(REPRO)

## Engine benchmarks.
bench: $(REPRO)
	$(REPRO) bench model2
	$(REPRO) bench model2 --selection relative-speed --collisions 50000000
	$(REPRO) bench edmd --collisions 5000000
	$(REPRO) bench edmd --n 2000 --collisions 5000000
	$(REPRO) bench edmd --n 20000 --collisions 2000000
	$(REPRO) bench edmd --n 200000 --collisions 2000000
	$(REPRO) bench accuracy
	$(REPRO) bench sampling
	$(REPRO) report

## Numerical stress suite: Markdown table on stdout, figures/stress.csv.
stress: $(REPRO)
	$(REPRO) stress $(JOBSFLAG)

## The long run: 1e9 collisions of the paper scene, checked every 1e5
## (about an hour on one core; not in CI), into figures/stress_long.csv.
stress-long: $(REPRO)
	$(REPRO) stress --long

## Rewrite the generated numbers of paper/REPRODUCTION.md and paper/ENGINEERING.md from figures/.
report: $(REPRO)
	$(REPRO) report

## Remove build output (not the committed figures).
clean:
	$(CARGO) clean
