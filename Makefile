# raptor_viz: `make demo` runs the live pipeline, `make test` runs every test.
# Both first install what is missing (tools/ensure-deps) and build the catkin workspace
# build/.ws, in which this repository is linked as src/raptor_viz. The dot keeps it out of
# sight of roslaunch's file search (roslib's find_resource walks a package's folders but
# those starting with "."), so a workspace that holds this checkout does not see the
# package's launch files twice; build/CATKIN_IGNORE keeps catkin out of build/.
SHELL := /bin/bash
TOP := $(abspath .)
BUILD := $(TOP)/build
WS := $(BUILD)/.ws
RUN := /bin/bash $(TOP)/tools/with-ros

.PHONY: all deps link-package build shell docs test test-long unit-test rostest noetic-check lint demo screenshot \
        bench meshes meshes-check dh-symbolic collision-geometry collision-geometry-check clean

all: build

deps:
	@/bin/sh $(TOP)/tools/ensure-deps

# The package in the workspace is a folder of links to the repository's top-level
# entries but build/ itself, so that tools that walk it (rosrun's find) find no loop.
PACKAGE_LINKS := $(WS)/src/raptor_viz
link-package:
	@mkdir -p $(PACKAGE_LINKS)
	@touch $(BUILD)/CATKIN_IGNORE
	@# the workspace was build/ws before it was hidden: an old one would be found twice
	@[ ! -d $(BUILD)/ws ] || rm -rf $(BUILD)/ws
	@for entry in $(TOP)/* $(TOP)/.ci; do \
	  name=$${entry##*/}; [ "$$name" = build ] || ln -sfn "$$entry" $(PACKAGE_LINKS)/$$name; \
	done
	@for link in $(PACKAGE_LINKS)/*; do [ -e "$$link" ] || rm -f "$$link"; done

# catkin_make only when a build input is newer than the workspace's stamp. The scripts'
# interpreter is build/venv's python3: /usr/bin/python3 with Debian's ROS modules and the
# venv's PyPI packages (xacro; coal, which the clearance node needs).
BUILD_INPUTS := package.xml CMakeLists.txt setup.py $(wildcard scripts/* test/*.test msg/*.msg)
$(WS)/.built: $(BUILD_INPUTS) | deps link-package
	@cd $(WS) && catkin_make -DPYTHON_EXECUTABLE=$(BUILD)/venv/bin/python3 -DCATKIN_ENABLE_TESTING=ON \
	    > $(BUILD)/catkin_make.log 2>&1 || { tail -40 $(BUILD)/catkin_make.log; exit 1; }
	@touch $@

build: deps link-package $(WS)/.built

# An interactive shell in the workspace's environment (tools/with-ros): the workspace
# sourced and build/venv first on PATH, whose PyPI xacro the launch files run; sourcing
# build/.ws/devel/setup.bash alone leaves xacro out. No ~/.bashrc: one that puts another
# python3 first on PATH (pyenv) would hide the venv's.
shell: build
	@echo "make shell: roslaunch and rosrun find raptor_viz here; 'exit' leaves"
	@$(RUN) bash --norc -i

# The docs' tables that restate the code (raptor_viz_dev/doc_tables.py), written again;
# test/dev/test_doc_tables.py fails when one is stale.
docs: build
	@$(RUN) python3 -m raptor_viz_dev.doc_tables

test: build
	@$(RUN) python3 $(TOP)/tools/run-tests

# The same tests with the randomized sweeps at the counts that look for rare cases
# (test/sweeps.py, fuzz_topics.test): several times as long.
test-long: build
	@RAPTOR_TEST_LONG=1 $(RUN) python3 $(TOP)/tools/run-tests

unit-test: build
	@$(RUN) python3 $(TOP)/tools/run-tests --unit

rostest: build
	@$(RUN) python3 $(TOP)/tools/run-tests --rostest

# Part of make test (tools/run-tests): the pytests that need no ROS under Python 3.8 with
# Ubuntu 20.04's library versions (tools/requirements-noetic.txt), in build/noetic-venv.
noetic-check: build
	@$(RUN) python3 $(TOP)/tools/noetic-check

lint: build
	@$(RUN) catkin_lint --strict -W2 --offline $(PACKAGE_LINKS)
	@$(RUN) python3 $(TOP)/tools/run-flake8

# Offscreen pictures of rviz (and the console) at known poses, for a person to look at.
screenshot: build
	@$(RUN) rostest raptor_viz rviz_render.test
	@$(RUN) rostest raptor_viz console.test
	@$(RUN) rostest raptor_viz clearance_render.test
	@echo "screenshots in $(BUILD)/screenshots/"

# Benchmarks (not part of make test): build/bench/results.json and docs/performance.md.
# QUICK=1 runs a shorter set, in under 2 minutes.
bench: build
	@/bin/sh $(TOP)/tools/ensure-deps --bench
	@$(RUN) python3 $(TOP)/bench/run_all.py $(if $(QUICK),--quick)

# Development tools (dev/raptor_viz_dev, not installed): regenerate or verify the meshes
# and config/raptor/collision.yaml; print the closed-form T06 derived with sympy.
meshes: build
	@$(RUN) python3 -m raptor_viz_dev.meshgen
meshes-check: build
	@$(RUN) python3 -m raptor_viz_dev.meshgen --check
dh-symbolic: build
	@$(RUN) python3 -m raptor_viz_dev.dh_symbolic
# The clearance check's generated data (docs/clearance.md): the hulls of the visual meshes
# (meshes/collision/*.stl) and, from them, config/raptor/allowed_collisions.yaml (about
# 10 s of sampling). Run both after `make meshes`; the -check targets write nothing.
collision-geometry: build
	@$(RUN) python3 -m raptor_viz_dev.collision_geometry
	@$(RUN) python3 -m raptor_viz_dev.allowed_collisions
collision-geometry-check: build
	@$(RUN) python3 -m raptor_viz_dev.collision_geometry --check
	@$(RUN) python3 -m raptor_viz_dev.allowed_collisions --check

demo: build
	@$(RUN) python3 $(TOP)/tools/demo

clean:
	rm -rf $(BUILD)
