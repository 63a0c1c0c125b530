# The commands of the README. Every target works on a fresh Debian 12 machine.
SHELL := /bin/bash
.DEFAULT_GOAL := build
.PHONY: deps workspace build install test demo snapshot bench clean test-sanitize fuzz-build fuzz format format-check

PKG    := shelf_rearrangement
WS     := $(CURDIR)/build_ws
PYTHON := /usr/bin/python3
JOBS   ?= 2
PREFIX ?= $(WS)/install
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
RUN    := source $(WS)/devel/setup.bash &&
CATKIN := catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=$(PYTHON)

# Debian's packages, ROS 1 included. What each is for is in the README.
DEBS := build-essential cmake catkin python3-catkin python3-catkin-pkg ros-core-dev \
  libroscpp-dev python3-rostest python3-rosunit rosbash python3-roslaunch python3-rosparam \
  python3-rosnode python3-rosservice python3-rostopic python3-trajectory-msgs python3-geometry-msgs \
  python3-std-srvs rospack-tools libtf2-ros-dev libactionlib-dev libactionlib-msgs-dev python3-actionlib \
  python3-actionlib-msgs \
  libtf2-geometry-msgs-dev librviz-dev rviz libinteractive-markers-dev python3-interactive-markers \
  libvisualization-msgs-dev libtrajectory-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev \
  libstd-msgs-dev libstd-srvs-dev ros-std-srvs ros-robot-state-publisher ros-message-generation \
  ros-message-runtime libompl-dev libbullet-dev liburdfdom-dev liburdfdom-tools \
  liborocos-kdl-dev libeigen3-dev libyaml-cpp-dev libxxhash-dev libgtest-dev googletest libbenchmark-dev \
  python3-matplotlib parallel xvfb xauth imagemagick util-linux clang libclang-rt-14-dev clang-format

deps:
	@missing=""; for p in $(DEBS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing:$$missing"; \
	  $(SUDO) apt-get update && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; \
	else echo "All $(words $(DEBS)) Debian packages are installed."; fi

# The workspace's source space holds the package as a folder of links to the checkout's entries,
# all but build_ws itself: a link to the whole checkout would put the workspace inside its own
# package, and roslaunch, rostest and rosrun would find every file again in an endless
# build_ws/src/shelf_rearrangement/build_ws/... chain.
workspace:
	@pkg=$(WS)/src/$(PKG); mkdir -p $(WS)/src; \
	if [ -L $$pkg ]; then rm $$pkg; fi; mkdir -p $$pkg; \
	find $$pkg -maxdepth 1 -type l ! -exec test -e {} \; -delete; \
	for f in $(CURDIR)/* $(CURDIR)/.[!.]*; do \
	  case "$${f##*/}" in build_ws|.git|'.[!.]*') continue;; esac; ln -sfn "$$f" "$$pkg/$${f##*/}"; \
	done

build: workspace
	cd $(WS) && $(CATKIN) -DCMAKE_INSTALL_PREFIX=$(WS)/install -j$(JOBS)

# The catkin install space: node, CLI, library and headers, launch files, config, URDF, srv files
# and scripts under PREFIX (default build_ws/install); source PREFIX/setup.bash to use it.
install: build
	cd $(WS) && $(CATKIN) -DCMAKE_INSTALL_PREFIX=$(abspath $(PREFIX)) -j$(JOBS) install

# The unit-test binaries and the rostests on the default scene share one small roadmap: `make test`
# builds it afresh in its first binary that needs it, `make test-sanitize` loads it when it is there.
SMALL_ROADMAP := SHELF_TEST_SMALL_ROADMAP_CACHE=$(WS)/test_small_roadmap.bin
# The gtest binaries run JOBS at a time (each has its own temporary folder, and the small
# roadmap's cache is written atomically); the rostests one at a time, each planner_node on all
# cores.
RUN_TESTS = $(1) -j$(JOBS) run_tests_$(PKG)_gtest; $(1) -j1 run_tests_$(PKG)_rostest

# Unit tests (gtest), integration tests (rostest) and the packaging checks (launch by package
# name, the install space alone, a downstream package). catkin_make run_tests exits 0 even on
# failures, so the verdict comes from catkin_test_results.
test: deps build
	@rm -rf $(WS)/build/test_results $(WS)/test_small_roadmap.bin
	cd $(WS) && $(CATKIN) -j$(JOBS) tests
	cd $(WS) && $(RUN) export $(SMALL_ROADMAP) && $(call RUN_TESTS,$(CATKIN))
	@prefix=$$(mktemp -d /tmp/$(PKG)_install.XXXXXX); \
	$(MAKE) --no-print-directory install PREFIX=$$prefix > $(WS)/test_install.log 2>&1 \
	  || { tail -30 $(WS)/test_install.log; echo "make install failed"; }; \
	$(RUN) $(PYTHON) test/packaging/check_packaging.py --prefix $$prefix --workspace $(WS) \
	  --xml $(WS)/build/test_results/$(PKG)/packaging.xml; \
	rm -rf $$prefix; \
	cd $(WS) && $(CATKIN) -DCMAKE_INSTALL_PREFIX=$(WS)/install -j$(JOBS) > /dev/null
	@$(RUN) $(PYTHON) test/summarize_results.py $(WS)/build/test_results

demo: deps build
	$(RUN) rosrun $(PKG) rearrange demo

snapshot: deps build
	$(RUN) bash test/snapshot.sh

bench: deps build
	$(RUN) rosrun $(PKG) rearrange bench --micro

clean:
	rm -rf $(WS)

# ---- Sanitizers: every unit test and rostest built with AddressSanitizer + UndefinedBehavior-
# Sanitizer (LeakSanitizer comes with ASan) in build_ws/build_sanitize and devel_sanitize, so the
# Release build is untouched. Each report stops its process and leaves a file in SAN_REPORTS;
# the run fails when any test fails or any report was written.
SAN_BUILD    := $(WS)/build_sanitize
SAN_DEVEL    := $(WS)/devel_sanitize
SAN_REPORTS  := $(WS)/sanitize_reports
SAN_CXXFLAGS := -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
SAN_ENV      := ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:exitcode=66:log_path=$(SAN_REPORTS)/asan \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:exitcode=66:log_path=$(SAN_REPORTS)/ubsan
# -O1 -g1, as AddressSanitizer advises: reports keep their file and line, and the build takes
# half the time of -O2 -g.
SAN_MAKE     := catkin_make --build $(SAN_BUILD) -DCATKIN_DEVEL_PREFIX=$(SAN_DEVEL) \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCMAKE_CXX_FLAGS="$(SAN_CXXFLAGS)" -DPYTHON_EXECUTABLE=$(PYTHON)

test-sanitize: deps workspace
	@rm -rf $(SAN_BUILD)/test_results $(SAN_REPORTS) && mkdir -p $(SAN_REPORTS)
	@t0=$$(date +%s); \
	( cd $(WS) && $(SAN_MAKE) -j$(JOBS) && $(SAN_MAKE) -j$(JOBS) tests ) || exit 1; \
	t1=$$(date +%s); \
	( cd $(WS) && source $(SAN_DEVEL)/setup.bash && \
	  export $(SAN_ENV) $(SMALL_ROADMAP) && $(call RUN_TESTS,$(SAN_MAKE)) ); \
	t2=$$(date +%s); \
	$(PYTHON) test/summarize_results.py $(SAN_BUILD)/test_results; tests=$$?; \
	reports=$$(find $(SAN_REPORTS) -type f | wc -l); \
	for f in $$(find $(SAN_REPORTS) -type f); do echo "== $$f"; cat "$$f"; done; \
	echo "test-sanitize: build $$((t1 - t0)) s, tests $$((t2 - t1)) s, $$reports sanitizer reports"; \
	[ $$tests = 0 ] && [ $$reports = 0 ]

# ---- Fuzzing: a libFuzzer harness per file reader (test/fuzz/), built with clang, ASan and
# UBSan in build_ws/fuzz/build. Each runs FUZZ_SECONDS from its seed corpus in
# test/fuzz/corpus/<harness>/ (new inputs go to build_ws/fuzz/corpus/), JOBS harnesses at a time; a
# crash, leak, timeout or huge allocation fails the run and its input stays in build_ws/fuzz/crashes/.
FUZZ_SECONDS   ?= 60
FUZZ_DIR       := $(WS)/fuzz
FUZZ_HARNESSES := fuzz_instance fuzz_scene fuzz_solution fuzz_roadmap_cache
FUZZ_FLAGS     := -timeout=10 -malloc_limit_mb=512 -print_final_stats=1

fuzz-build: deps
	cmake -S test/fuzz -B $(FUZZ_DIR)/build -DCMAKE_CXX_COMPILER=clang++ >/dev/null
	cmake --build $(FUZZ_DIR)/build -j$(JOBS)

fuzz: fuzz-build
	@mkdir -p $(FUZZ_DIR)/crashes; running=0; \
	for h in $(FUZZ_HARNESSES); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$h; \
	  ( $(FUZZ_DIR)/build/$$h $(FUZZ_FLAGS) -max_total_time=$(FUZZ_SECONDS) -artifact_prefix=$(FUZZ_DIR)/crashes/$$h- \
	      $(FUZZ_DIR)/corpus/$$h test/fuzz/corpus/$$h > $(FUZZ_DIR)/$$h.log 2>&1; echo $$? > $(FUZZ_DIR)/$$h.rc ) & \
	  running=$$((running + 1)); if [ $$running -ge $(JOBS) ]; then wait -n; running=$$((running - 1)); fi; \
	done; wait; failed=0; \
	for h in $(FUZZ_HARNESSES); do \
	  rc=$$(cat $(FUZZ_DIR)/$$h.rc); \
	  execs=$$(sed -n 's/^stat::number_of_executed_units: *//p' $(FUZZ_DIR)/$$h.log | tail -1); \
	  if [ $$rc = 0 ]; then echo "$$h: $${execs:-?} executions in $(FUZZ_SECONDS) s, no crash"; \
	  else failed=1; echo "$$h: FAILED (exit $$rc), see $(FUZZ_DIR)/$$h.log"; grep -a -m3 -E "ERROR|SUMMARY|Test unit written|does not name" $(FUZZ_DIR)/$$h.log; fi; \
	done; exit $$failed

# ---- Style: .clang-format over every C++ file git tracks (Debian's clang-format 14).
# format-check fails, naming each file and line, where a file differs from the style.
FORMAT_FILES = $(shell git ls-files '*.cpp' '*.h')

format: deps
	clang-format -i $(FORMAT_FILES)

format-check: deps
	@clang-format --dry-run -Werror $(FORMAT_FILES) && echo "format-check: $(words $(FORMAT_FILES)) files follow .clang-format"
