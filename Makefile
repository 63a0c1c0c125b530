# The commands of the README. Every target works on a fresh Debian 12 machine.
SHELL := /bin/bash
.DEFAULT_GOAL := build
.PHONY: deps build install test demo snapshot bench clean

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
  python3-std-srvs rospack-tools libtf2-ros-dev \
  libtf2-geometry-msgs-dev librviz-dev rviz \
  libvisualization-msgs-dev libtrajectory-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev \
  libstd-msgs-dev libstd-srvs-dev ros-std-srvs ros-robot-state-publisher ros-message-generation \
  ros-message-runtime libompl-dev libbullet-dev liburdfdom-dev liburdfdom-tools \
  liborocos-kdl-dev libeigen3-dev libyaml-cpp-dev libgtest-dev googletest libbenchmark-dev \
  python3-matplotlib xvfb xauth imagemagick util-linux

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
build:
	@pkg=$(WS)/src/$(PKG); mkdir -p $(WS)/src; \
	if [ -L $$pkg ]; then rm $$pkg; fi; mkdir -p $$pkg; \
	find $$pkg -maxdepth 1 -type l ! -exec test -e {} \; -delete; \
	for f in $(CURDIR)/* $(CURDIR)/.[!.]*; do \
	  case "$${f##*/}" in build_ws|.git|'.[!.]*') continue;; esac; ln -sfn "$$f" "$$pkg/$${f##*/}"; \
	done
	cd $(WS) && $(CATKIN) -DCMAKE_INSTALL_PREFIX=$(WS)/install -j$(JOBS)

# The catkin install space: node, CLI, library and headers, launch files, config, URDF, srv files
# and scripts under PREFIX (default build_ws/install); source PREFIX/setup.bash to use it.
install: build
	cd $(WS) && $(CATKIN) -DCMAKE_INSTALL_PREFIX=$(abspath $(PREFIX)) -j$(JOBS) install

# Unit tests (gtest), integration tests (rostest) and the packaging checks (launch by package
# name, the install space alone, a downstream package). catkin_make run_tests exits 0 even on
# failures, so the verdict comes from catkin_test_results.
test: deps build
	@rm -rf $(WS)/build/test_results
	cd $(WS) && $(CATKIN) -j$(JOBS) tests
	cd $(WS) && $(RUN) $(CATKIN) -j1 run_tests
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
