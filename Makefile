# hairl's entry points. Each target installs what is missing and builds first.
#   make run     the main job: H-AIRL on Hopper through train.launch, short budget
#   make test    every test (library gtests and node rostests)
#   make bench   the benchmarks
#   make bench-learn  long learning runs (experts), results in bench/results/
#   make format  clang-format over every C++ file
SHELL := /bin/bash

.PHONY: all setup build test run bench bench-learn format
all: build

setup:
	@bash scripts/setup.sh

build: setup
	@bash scripts/build.sh

test: build
	@bash scripts/test.sh

run: build
	@bash scripts/run.sh

bench: build
	@bash bench/bench.sh

bench-learn: build
	@bash bench/train_experts.sh

format:
	@clang-format -i $$(find src include test -name '*.cpp' -o -name '*.h')
