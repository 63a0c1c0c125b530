#!/usr/bin/env python3
"""The package as a ROS user meets it, by package name and from an install space alone.

Run by `make test` after `make install PREFIX=<prefix>`, with the workspace's devel space sourced.
Each check is one test case in a JUnit file that test/summarize_results.py counts with the rest:
  - launch_by_name, demo_by_name, rostest_by_name, rosrun_by_name: roslaunch, rostest and rosrun
    find the package's files once (no "multiple files", no "File system loop" warning);
  - node_parameters: the node's private parameters are exactly those of the README's table, and
    the table lists exactly the parameters the node's sources read;
  - install_plan, install_launch, downstream_package: in a mount namespace where the checkout
    (and so the devel space) is hidden, the installed `rearrange plan` and planner.launch work,
    and a downstream package builds against the install and plans one instance.
"""
import argparse
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

PKG = "shelf_rearrangement"
HERE = os.path.dirname(os.path.abspath(__file__))
CHECKOUT = os.path.dirname(os.path.dirname(HERE))
PYTHON = "/usr/bin/python3"
BAD_OUTPUT = ("multiple files named", "File system loop", "Traceback")
ROADMAP_NODES = "300"  # a roadmap that builds in seconds; the rostests share its cache


class CheckFailed(Exception):
    pass


def require(condition, message):
    if not condition:
        raise CheckFailed(message)


def require_clean(output, what):
    for bad in BAD_OUTPUT:
        require(bad not in output, f"{what} printed '{bad}':\n{tail(output)}")


def tail(text, lines=25):
    return "\n".join(text.splitlines()[-lines:])


def run(cmd, env, timeout):
    """Runs a shell command in its own process group (all of it is ended on a timeout); returns
    (exit code, stdout and stderr together)."""
    p = subprocess.Popen(["bash", "-c", cmd], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        raise CheckFailed(f"no answer within {timeout} s from: {cmd}\n{tail(out)}")
    return p.returncode, out


class Launch:
    """roslaunch in the background on its own master port, ended by SIGINT to its process group."""

    def __init__(self, args, env, port, log_path):
        self.env = dict(env, ROS_MASTER_URI=f"http://localhost:{port}")
        self.log_path = log_path
        self.log = open(log_path, "w")
        cmd = f"roslaunch -p {port} {args}"
        self.proc = subprocess.Popen(["bash", "-c", cmd], env=self.env, stdout=self.log, stderr=subprocess.STDOUT,
                                     start_new_session=True)

    def output(self):
        if not self.log.closed:
            self.log.flush()
        with open(self.log_path) as f:
            return f.read()

    def wait_for(self, text, timeout):
        end = time.time() + timeout
        while time.time() < end:
            out = self.output()
            if text in out:
                return out
            if self.proc.poll() is not None:
                raise CheckFailed(f"roslaunch ended (exit {self.proc.returncode}) before '{text}':\n{tail(out)}")
            time.sleep(0.5)
        raise CheckFailed(f"no '{text}' within {timeout} s:\n{tail(self.output())}")

    def call(self, cmd, timeout=120):
        return run(cmd, self.env, timeout)

    def stop(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGINT)
            try:
                self.proc.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait()
        self.log.close()


class Checks:
    def __init__(self, prefix, workspace, scratch):
        self.prefix = prefix
        self.workspace = workspace
        self.scratch = scratch
        self.cache = os.path.join(scratch, f"roadmap_{ROADMAP_NODES}.bin")
        self.devel_env = dict(os.environ)
        self.devel_env.pop("SHELF_REARRANGEMENT_DIR", None)
        self.devel_env["ROS_HOME"] = os.path.join(scratch, "ros_home")
        self.devel_env["ROS_TEST_RESULTS_DIR"] = os.path.join(scratch, "rostest_results")
        # The install space starts from a bare environment: nothing of the devel space leaks in.
        # Its own ROS_HOME too: rospack's cache there would still point into the hidden checkout.
        self.bare_env = {"PATH": "/usr/sbin:/usr/bin:/sbin:/bin", "HOME": os.environ.get("HOME", "/root"),
                         "ROS_HOME": os.path.join(scratch, "ros_home_install"), "LANG": "C.UTF-8"}
        self.port = 11470

    def next_port(self):
        self.port += 1
        return self.port

    def hidden(self, cmd):
        """cmd in a mount namespace where the checkout is an empty folder, after sourcing the install."""
        inner = f"mount -t tmpfs none '{CHECKOUT}' && cd / && source '{self.prefix}/setup.bash' && {{ {cmd}; }}"
        return f"unshare -m bash -c {shlex.quote(inner)}"

    # ---- by package name, from the devel space ----
    def launch_by_name(self):
        launch = Launch(f"{PKG} planner.launch roadmap_nodes:={ROADMAP_NODES} roadmap_cache:={self.cache}",
                        self.devel_env, self.next_port(), os.path.join(self.scratch, "planner_launch.log"))
        try:
            launch.wait_for("start-up complete", 300)
            code, out = launch.call("rosservice call /planner_node/generate_instance 4 2")
            require(code == 0 and "success: True" in out, f"generate_instance failed:\n{out}")
            code, out = launch.call("rosparam list /planner_node")
            require(code == 0, f"rosparam list failed:\n{out}")
            self.launched_params = sorted(p[len("/planner_node/"):] for p in out.split())
            code, out = launch.call("rosparam get /planner_node/objects")
            require(code == 0 and out.strip() == "8", f"/planner_node/objects is not the integer 8:\n{out}")
        finally:
            launch.stop()
        require_clean(launch.output(), "roslaunch shelf_rearrangement planner.launch")

    def demo_by_name(self):
        launch = Launch(f"{PKG} demo.launch rviz:=false objects:=3 playback_rate:=8 "
                        f"roadmap_nodes:={ROADMAP_NODES} roadmap_cache:={self.cache}",
                        self.devel_env, self.next_port(), os.path.join(self.scratch, "demo_launch.log"))
        try:
            launch.wait_for("carrying object", 300)
        finally:
            launch.stop()
        require_clean(launch.output(), "roslaunch shelf_rearrangement demo.launch")

    def rostest_by_name(self):
        code, out = run(f"rostest {PKG} scene_markers.test", self.devel_env, 300)
        require(code == 0, f"rostest {PKG} scene_markers.test exited {code}:\n{tail(out)}")
        require_clean(out, "rostest")

    def rosrun_by_name(self):
        path = os.path.join(self.scratch, "instance.yaml")
        code, out = run(f"rosrun {PKG} rearrange generate --objects 5 --seed 3 --out {path}", self.devel_env, 120)
        require(code == 0 and os.path.exists(path), f"rosrun {PKG} rearrange generate exited {code}:\n{out}")
        require_clean(out, "rosrun")
        code, out = run(f"rosrun {PKG} rearrange check --instance {path}", self.devel_env, 120)
        require(code == 0, f"rosrun {PKG} rearrange check exited {code}:\n{out}")

    # ---- the ROS API table ----
    def node_parameters(self):
        with open(os.path.join(CHECKOUT, "README.md")) as f:
            documented = readme_parameters(f.read())
        read = node_source_parameters(os.path.join(CHECKOUT, "src", "ros"))
        require(documented, "the README has no parameter table (a '| `~name` | type | default | meaning |' table)")
        require(documented == read, f"README parameters {sorted(documented)} != parameters the node reads "
                f"{sorted(read)}: missing from the README {sorted(read - documented)}, "
                f"not read by the node {sorted(documented - read)}")
        launched = set(getattr(self, "launched_params", []))
        require(launched, "launch_by_name did not list the node's parameters")
        require(launched <= documented, f"planner.launch sets parameters the README does not list: "
                f"{sorted(launched - documented)}")

    # ---- the install space alone ----
    def install_layout(self):
        share = os.path.join(self.prefix, "share", PKG)
        lib = os.path.join(self.prefix, "lib", PKG)
        expected = [os.path.join(lib, "rearrange"), os.path.join(lib, "planner_node"),
                    os.path.join(lib, "plot_results.py"), os.path.join(self.prefix, "lib", "libshelf_rearrangement_core.so"),
                    os.path.join(self.prefix, "include", PKG, "task", "planning.h"),
                    os.path.join(self.prefix, "include", PKG, "util", "yaml_reader.h"),
                    os.path.join(self.prefix, "include", PKG, "collision", "motion_checker.h"),
                    os.path.join(self.prefix, "include", PKG, "validation", "solution_validator.h"),
                    os.path.join(self.prefix, "include", PKG, "Plan.h"),
                    os.path.join(share, "config", "shelf_scene.yaml"), os.path.join(share, "config", "rviz", "shelf.rviz"),
                    os.path.join(share, "launch_files", "planner.launch"), os.path.join(share, "urdf", "robot.urdf"),
                    os.path.join(share, "srv", "Plan.srv"), os.path.join(share, "package.xml"),
                    os.path.join(share, "cmake", f"{PKG}Config.cmake")]
        missing = [p[len(self.prefix) + 1:] for p in expected if not os.path.exists(p)]
        require(not missing, f"missing from the install space {self.prefix}: {missing}")
        links_out = [os.path.join(d, n) for d, dirs, files in os.walk(self.prefix) for n in dirs + files
                     if os.path.islink(os.path.join(d, n))
                     and not os.path.realpath(os.path.join(d, n)).startswith(self.prefix + os.sep)]
        require(not links_out, f"the install space links out of itself: {links_out[:5]}")
        leaked = [d for d in ("ros", "tools") if os.path.exists(os.path.join(self.prefix, "include", PKG, d))]
        require(not leaked, f"the install exports non-library headers: {leaked}")

    def install_plan(self):
        code, out = run(self.hidden(
            f"test ! -e '{CHECKOUT}/package.xml' && rospack find {PKG} && "
            f"rosrun {PKG} rearrange plan --objects 3 --seed 1 --nodes {ROADMAP_NODES} --cache {self.cache} --json"),
            self.bare_env, 600)
        require(code == 0, f"rearrange plan from the install space exited {code}:\n{tail(out)}")
        lines = out.splitlines()
        require(lines and lines[0] == os.path.join(self.prefix, "share", PKG),
                f"rospack finds the package elsewhere than the install: {lines[:1]}")
        require('"solved": true' in out and '"validated": true' in out, f"not solved and validated:\n{tail(out)}")

    def install_launch(self):
        port = self.next_port()
        log_path = os.path.join(self.scratch, "install_launch.log")
        env = dict(self.bare_env, ROS_MASTER_URI=f"http://localhost:{port}")
        script = (f"roslaunch -p {port} {PKG} planner.launch roadmap_nodes:={ROADMAP_NODES} "
                  f"roadmap_cache:={self.cache} > '{log_path}' 2>&1 & pid=$!; "
                  f"for i in $(seq 1 480); do grep -q 'start-up complete' '{log_path}' && break; "
                  f"kill -0 $pid 2>/dev/null || break; sleep 0.5; done; "
                  f"timeout 120 rosservice call /planner_node/plan '{{objects: 3, seed: 1, time_limit: 60}}' | head -3; "
                  f"kill -INT $pid; timeout 30 tail --pid=$pid -f /dev/null || kill -KILL $pid")
        code, out = run(self.hidden(script), env, 480)
        with open(log_path) as f:
            log = f.read()
        require("success: True" in out, f"~plan from the installed planner.launch failed:\n{out}\n{tail(log)}")
        require(os.path.join(self.prefix, "share", PKG, "config", "shelf_scene.yaml") in log,
                f"the installed node did not load the installed scene:\n{tail(log)}")
        require_clean(log, "the installed planner.launch")

    def downstream_package(self):
        ws = os.path.join(self.scratch, "downstream_ws")
        shutil.copytree(os.path.join(HERE, "downstream_consumer"), os.path.join(ws, "src", "downstream_consumer"))
        code, out = run(self.hidden(
            f"cd '{ws}' && catkin_make -DPYTHON_EXECUTABLE={PYTHON} > build.log 2>&1 || {{ tail -30 build.log; exit 1; }}; "
            f"source devel/setup.bash && rosrun shelf_rearrangement_consumer plan_one '{self.cache}'"),
            self.bare_env, 900)
        require(code == 0 and "solved" in out, f"the downstream package failed (exit {code}):\n{tail(out)}")


def readme_parameters(text):
    """Names in the README's parameter table: rows whose first cell is `~name`."""
    return set(re.findall(r"^\|\s*`~([a-z_]+)`\s*\|\s*(?:int|double|string|bool)\s*\|", text, re.MULTILINE))


def node_source_parameters(folder):
    """Private parameter names the node's sources read with param()/getParam()."""
    names = set()
    for name in os.listdir(folder):
        if name.endswith((".cpp", ".h")):
            with open(os.path.join(folder, name)) as f:
                names |= set(re.findall(r"\b(?:param|getParam|hasParam)\s*(?:<[^>]*>)?\s*\(\s*\"([a-z_]+)\"", f.read()))
    return names


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--prefix", required=True, help="the install prefix `make install` filled")
    ap.add_argument("--workspace", required=True)
    ap.add_argument("--xml", required=True, help="JUnit result file to write")
    ap.add_argument("--only", help="comma-separated checks to run (default: all)")
    args = ap.parse_args()
    scratch = tempfile.mkdtemp(prefix=f"{PKG}_packaging.")
    checks = Checks(os.path.abspath(args.prefix), args.workspace, scratch)
    order = ["rosrun_by_name", "launch_by_name", "node_parameters", "demo_by_name", "rostest_by_name",
             "install_layout", "install_plan", "install_launch", "downstream_package"]
    if args.only:
        order = [name for name in order if name in args.only.split(",")]
    suite = ET.Element("testsuite", name="Packaging", tests=str(len(order)))
    failed = 0
    for name in order:
        t0 = time.time()
        case = ET.SubElement(suite, "testcase", classname="Packaging", name=name)
        try:
            getattr(checks, name)()
            verdict = "ok"
        except (CheckFailed, OSError) as e:
            failed += 1
            ET.SubElement(case, "failure", message=str(e)).text = str(e)
            verdict = "FAILED\n" + str(e)
        case.set("time", f"{time.time() - t0:.1f}")
        print(f"[packaging] {name}: {verdict} ({time.time() - t0:.1f} s)", flush=True)
    suite.set("failures", str(failed))
    os.makedirs(os.path.dirname(args.xml), exist_ok=True)
    ET.ElementTree(suite).write(args.xml)
    shutil.rmtree(scratch, ignore_errors=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
