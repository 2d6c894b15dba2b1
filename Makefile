# RATTLE workspace. `make demo` and `make test` are the only commands a new user needs: each installs
# the Debian packages (scripts/setup.sh), builds the workspace in Release, then runs.
SHELL := /bin/bash
.SHELLFLAGS := -e -o pipefail -c
.DEFAULT_GOAL := build

WS := $(CURDIR)
BUILD_TYPE ?= Release
JOBS ?= 2
SCENARIO ?= scenarios/iss_default.yaml
DEMO_OUT ?= results/demo
DEMO_RTF ?= 5

# Trap 1 (two Pythons): ROS lives in Debian's /usr/bin/python3, so /usr/bin goes first on PATH and
# both CMake Python variables point at it.
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export ROS_HOME := $(WS)/logs/ros
# Numeric loopback everywhere: no dependence on /etc/hosts resolving "localhost".
export ROS_IP := 127.0.0.1
export ROS_MASTER_URI := http://127.0.0.1:11311
unexport ROS_HOSTNAME
export ROSCONSOLE_STDOUT_LINE_BUFFERED := 1
export PYTHONDONTWRITEBYTECODE := 1
CMAKE_ARGS := -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DPYTHON_EXECUTABLE=/usr/bin/python3 \
              -DPython3_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON
ENV := source $(WS)/devel/setup.bash

.PHONY: setup setup-gui build lint test test-fast demo bench bench-missions memcheck install check-catkin-build check-install clean

setup:
	sh scripts/setup.sh

setup-gui:
	sh scripts/setup.sh --gui

build: setup
	@# Trap 2: create the devel Python folder before the first configure, or catkin caches an
	@# empty PYTHONPATH and rostests cannot import the workspace's messages.
	mkdir -p devel/lib/python3/dist-packages logs/ros
	catkin_make -j$(JOBS) $(CMAKE_ARGS)

# catkin_lint over every package at -W2 (any error or warning fails; notices are printed as advice), the C++
# against .clang-format, the Python through black and flake8 (scripts/lint.sh; --fix rewrites in place).
lint: build
	sh scripts/lint.sh

# Every test; `make test-fast` leaves out the slow rostests (whole stack, long closed loops).
test: SLOW_TESTS = ON
test-fast: SLOW_TESTS = OFF
test test-fast: lint
	rm -rf build/test_results
	catkin_make -j$(JOBS) $(CMAKE_ARGS) -DRATTLE_SLOW_TESTS=$(SLOW_TESTS) tests
	@# Trap 3: run_tests exits 0 even when tests fail; catkin_test_results is the gate.
	$(ENV) && catkin_make -j1 $(CMAKE_ARGS) run_tests
	@$(ENV) && set +e && catkin_test_results --verbose build/test_results > build/test_summary.txt; rc=$$?; \
	  cat build/test_summary.txt; \
	  awk '/^Summary:/ {printf "%d passed, %d failed, %d skipped\n", $$2-$$4-$$6-$$8, $$4+$$6, $$8}' build/test_summary.txt; \
	  exit $$rc

demo: build
	$(ENV) && ./rattle run $(SCENARIO) --out $(DEMO_OUT) --rtf $(DEMO_RTF)

# An install space (what Astrobee deploys to the robot) in install/.
install: build
	catkin_make -j$(JOBS) $(CMAKE_ARGS) install

# catkin-tools builds the workspace too (no build type, isolated packages), and estimator and
# control configure without astrobee_sim_lite when tests are off (scripts/catkin_build_check.sh).
check-catkin-build: setup
	bash scripts/catkin_build_check.sh

# `rattle run iss_default` from the install space alone (scripts/install_space_check.sh).
check-install: build
	bash scripts/install_space_check.sh

# The local planner's unit tests under valgrind's memcheck (uninitialised reads, invalid accesses,
# definite leaks and any failing test fail it; the solver's CPU limit scaled by RATTLE_TEST_TIME_SCALE so
# solves take their full-speed paths): Ipopt's warm start once read multipliers nobody set. Not in
# `make test` (about 6 minutes here); MEMCHECK_FILTER='*' runs every planner test (far longer).
MEMCHECK_FILTER ?= Local*
memcheck: build
	catkin_make -j$(JOBS) $(CMAKE_ARGS) rattle_planner_core_test
	$(ENV) && RATTLE_TEST_TIME_SCALE=100 valgrind --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite \
	  --track-origins=yes --gen-suppressions=all \
	  devel/lib/rattle_planner/rattle_planner_core_test --gtest_filter='$(MEMCHECK_FILTER)' \
	  2>&1 | tee build/memcheck.txt

bench: build
	$(ENV) && ./rattle bench --out results/bench

# The generalisation benchmark (issue 31): 4 scenario families x DRAWS draws x both modes, deterministic.
DRAWS ?= 25
bench-missions: build
	$(ENV) && ./rattle missions --out results/missions --draws $(DRAWS)

clean:
	rm -rf build devel install logs results
