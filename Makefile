# The commands of the README. Every target works on a fresh Debian 12 machine.
SHELL := /bin/bash
.DEFAULT_GOAL := build
.PHONY: deps build test demo snapshot bench clean

WS     := $(CURDIR)/build_ws
PYTHON := /usr/bin/python3
JOBS   ?= 2
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
RUN    := source $(WS)/devel/setup.bash && export SHELF_REARRANGEMENT_DIR=$(CURDIR) &&

# Debian's packages, ROS 1 included. What each is for is in the README.
DEBS := build-essential cmake catkin python3-catkin python3-catkin-pkg ros-core-dev \
  libroscpp-dev python3-rostest python3-rosunit rosbash python3-roslaunch python3-rosparam \
  python3-rosnode rospack-tools libtf2-ros-dev libtf2-geometry-msgs-dev librviz-dev rviz \
  libvisualization-msgs-dev libtrajectory-msgs-dev libsensor-msgs-dev libgeometry-msgs-dev \
  libstd-msgs-dev libstd-srvs-dev ros-std-srvs ros-robot-state-publisher ros-message-generation \
  ros-message-runtime libompl-dev libbullet-dev liburdfdom-dev liburdfdom-tools \
  liborocos-kdl-dev libeigen3-dev libyaml-cpp-dev libgtest-dev googletest libbenchmark-dev \
  python3-matplotlib xvfb xauth imagemagick

deps:
	@missing=""; for p in $(DEBS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing:$$missing"; \
	  $(SUDO) apt-get update && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends $$missing; \
	else echo "All $(words $(DEBS)) Debian packages are installed."; fi

build:
	@mkdir -p $(WS)/src
	@ln -sfn $(CURDIR) $(WS)/src/shelf_rearrangement
	cd $(WS) && catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=$(PYTHON) -j$(JOBS)

# Unit tests (gtest) and integration tests (rostest). catkin_make run_tests exits 0 even on
# failures, so the verdict comes from catkin_test_results.
test: deps build
	@rm -rf $(WS)/build/test_results
	cd $(WS) && catkin_make -DPYTHON_EXECUTABLE=$(PYTHON) -j$(JOBS) tests
	cd $(WS) && $(RUN) catkin_make -DPYTHON_EXECUTABLE=$(PYTHON) -j1 run_tests
	@$(RUN) $(PYTHON) test/summarize_results.py $(WS)/build/test_results

demo: deps build
	$(RUN) rosrun shelf_rearrangement rearrange demo

snapshot: deps build
	$(RUN) bash test/snapshot.sh

bench: deps build
	$(RUN) rosrun shelf_rearrangement rearrange bench --micro

clean:
	rm -rf $(WS)
