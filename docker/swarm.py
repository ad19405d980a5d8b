#!/usr/bin/env python3
"""Runs a compose file's swarm with podman until one service ends, as
`docker compose up --exit-code-from monitor` does with Docker.

For the podman of Debian 12 (4.3), which has no `podman compose`, and whose podman-compose
(1.0.3) neither waits for depends_on conditions nor has healthchecks run without systemd.

    docker/swarm.py -f FILE [--exit-code-from monitor] [--timeout 900] [--loss uav1=20] [--logs DIR]

What it reads of the compose file: `name`, `networks` (`internal`), and of each service `image`,
`command`, `entrypoint`, `environment`, `volumes` (bind mounts), `networks`, `depends_on` (a list,
or conditions service_started, service_healthy, service_completed_successfully), `healthcheck`
(test, interval, timeout, retries, start_period), `stop_signal` and `stop_grace_period`;
${VAR}, ${VAR:-default}, ${VAR-default} and $$ as compose reads them. Anything else is an error,
not ignored.

Services start in depends_on order, each once its conditions hold. Each container gets a fixed
address on its networks and every other service's name in /etc/hosts (podman's CNI networks have
no DNS here). This script runs the healthchecks itself (`podman healthcheck run`) and says when
each service is first healthy. --loss SERVICE=P drops P % of the packets in and out of SERVICE's
container at random (nftables in its network namespace): a lossy link of its own.

The swarm ends when the exit service does, or --failure-grace seconds (30) after another service
failed (exited non-zero) if the exit service has not ended by then: a world that crashed would
leave the monitor waiting, while a UAV that failed only in its teardown, after the mission, must
not fail the swarm. The rest are then stopped (their stop_signal, SIGKILL after their
stop_grace_period, 10 s by default), their logs kept (--logs), the containers and networks
removed. Exit status: the exit service's; 1 when the failure grace ran out or the file is bad;
124 on --timeout; 130 or 143 when interrupted.
"""

import argparse
import ipaddress
import json
import os
import re
import shlex
import signal
import subprocess
import sys
import time

import yaml

PODMAN = shlex.split(os.environ.get("PODMAN", "podman"))
STOP_SECONDS = 10


class SwarmError(Exception):
    pass


class Interrupted(Exception):
    def __init__(self, status):
        super().__init__(f"signal: exit {status}")
        self.status = status


started_at = time.monotonic()


def say(text):
    print(f"swarm: [{time.monotonic() - started_at:6.1f} s] {text}", file=sys.stderr, flush=True)


def podman(*args, check=True, timeout=120):
    done = subprocess.run([*PODMAN, *args], capture_output=True, text=True, timeout=timeout)
    if check and done.returncode != 0:
        raise SwarmError(f"podman {' '.join(args[:3])} ...: {done.stderr.strip() or done.stdout.strip()}")
    return done


# ---- the compose file ---------------------------------------------------------------------------

VARIABLE = re.compile(r"\$\$|\$\{([A-Za-z_][A-Za-z0-9_]*)(?:(:?-)([^}]*))?\}|\$([A-Za-z_][A-Za-z0-9_]*)")


def interpolate(value):
    if isinstance(value, dict):
        return {k: interpolate(v) for k, v in value.items()}
    if isinstance(value, list):
        return [interpolate(v) for v in value]
    if not isinstance(value, str):
        return value

    def one(m):
        if m.group(0) == "$$":
            return "$"
        name = m.group(1) or m.group(4)
        found = os.environ.get(name)
        if m.group(2) == ":-" and not found:
            return m.group(3)
        if m.group(2) == "-" and found is None:
            return m.group(3)
        return found or ""

    return VARIABLE.sub(one, value)


SERVICE_KEYS = {"image", "command", "entrypoint", "environment", "volumes", "networks", "depends_on",
                "healthcheck", "stop_signal", "stop_grace_period"}
CONDITIONS = {"service_started", "service_healthy", "service_completed_successfully"}


def seconds(text, where):
    """A compose duration (1s, 500ms, 1m30s, 2) in seconds."""
    if isinstance(text, (int, float)):
        return float(text)
    parts = re.fullmatch(r"(?:(\d+(?:\.\d+)?)h)?(?:(\d+(?:\.\d+)?)m(?!s))?(?:(\d+(?:\.\d+)?)s)?(?:(\d+)ms)?",
                         str(text))
    if not text or not parts or not any(parts.groups()):
        raise SwarmError(f"{where}: expected a duration like 1s or 500ms, got {text!r}")
    h, m, s, ms = (float(g) if g else 0.0 for g in parts.groups())
    return h * 3600 + m * 60 + s + ms / 1000


class Service:
    def __init__(self, project, name, spec, folder):
        where = f"services.{name}"
        if not isinstance(spec, dict):
            raise SwarmError(f"{where}: expected a mapping")
        unknown = set(spec) - SERVICE_KEYS
        if unknown:
            raise SwarmError(f"{where}: not supported here: {', '.join(sorted(unknown))}")
        if "image" not in spec:
            raise SwarmError(f"{where}.image: required")
        self.name = name
        self.container = f"{project}-{name}"
        self.image = str(spec["image"])
        self.command = self._argv(spec.get("command"), f"{where}.command")
        self.entrypoint = self._argv(spec.get("entrypoint"), f"{where}.entrypoint")
        env = spec.get("environment") or {}
        self.environment = ([f"{k}={'' if v is None else v}" for k, v in env.items()]
                            if isinstance(env, dict) else [str(e) for e in env])
        self.volumes = [self._volume(v, folder, f"{where}.volumes") for v in spec.get("volumes") or []]
        self.networks = list(spec.get("networks") or ["default"])
        deps = spec.get("depends_on") or {}
        if isinstance(deps, list):
            deps = {d: {"condition": "service_started"} for d in deps}
        self.depends_on = {}
        for dep, how in deps.items():
            condition = (how or {}).get("condition", "service_started")
            if condition not in CONDITIONS:
                raise SwarmError(f"{where}.depends_on.{dep}.condition: expected one of "
                                 f"{', '.join(sorted(CONDITIONS))}, got {condition!r}")
            self.depends_on[dep] = condition
        self.health = self._health(spec.get("healthcheck"), f"{where}.healthcheck")
        self.stop_signal = spec.get("stop_signal")
        self.stop_seconds = seconds(spec.get("stop_grace_period", f"{STOP_SECONDS}s"),
                                    f"{where}.stop_grace_period")
        self.addresses = {}  # network -> address
        self.healthy_at = None
        self.failed_checks = 0
        self.next_check = 0.0
        self.started_at = None

    @staticmethod
    def _argv(value, where):
        if value is None:
            return None
        if isinstance(value, str):
            return shlex.split(value)
        if isinstance(value, list):
            return [str(v) for v in value]
        raise SwarmError(f"{where}: expected a list or a string")

    @staticmethod
    def _volume(text, folder, where):
        parts = str(text).split(":")
        if len(parts) not in (2, 3) or not parts[0]:
            raise SwarmError(f"{where}: expected HOST:CONTAINER[:ro], got {text!r}")
        host = parts[0]
        if not (host.startswith("/") or host.startswith(".") or host.startswith("~")):
            raise SwarmError(f"{where}: named volumes are not supported, only bind mounts: {text!r}")
        host = os.path.normpath(os.path.join(folder, os.path.expanduser(host)))
        if not os.path.exists(host):
            os.makedirs(host)  # as Docker does for a bind mount's missing host folder
        return ":".join([host, *parts[1:]])

    @staticmethod
    def _health(spec, where):
        if not spec:
            return None
        test = spec.get("test")
        if isinstance(test, str):
            argv = ["/bin/sh", "-c", test]
        elif isinstance(test, list) and test and test[0] == "CMD" and len(test) > 1:
            argv = [str(t) for t in test[1:]]
        elif isinstance(test, list) and len(test) == 2 and test[0] == "CMD-SHELL":
            argv = ["/bin/sh", "-c", str(test[1])]
        elif isinstance(test, list) and test == ["NONE"]:
            return None
        else:
            raise SwarmError(f"{where}.test: expected [CMD, ...], [CMD-SHELL, text] or text")
        return {
            "argv": argv,
            "interval": seconds(spec.get("interval", "30s"), f"{where}.interval"),
            "timeout": seconds(spec.get("timeout", "30s"), f"{where}.timeout"),
            "retries": int(spec.get("retries", 3)),
            "start_period": seconds(spec.get("start_period", "0s"), f"{where}.start_period"),
        }


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            data = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise SwarmError(f"{path}: {e}")
    if not isinstance(data, dict) or not isinstance(data.get("services"), dict):
        raise SwarmError(f"{path}: expected a compose file with services")
    data = interpolate({k: v for k, v in data.items() if not str(k).startswith("x-")})
    # As compose: the file's folder's name, lowercase, without what a project name cannot hold.
    project = str(data.get("name") or
                  re.sub(r"[^a-z0-9_-]", "", os.path.basename(os.path.dirname(os.path.abspath(path))).lower()))
    if not re.fullmatch(r"[a-z0-9][a-z0-9_-]*", project):
        raise SwarmError(f"{path}: name: expected lowercase letters, digits, '-' and '_', got {project!r}")
    folder = os.path.dirname(os.path.abspath(path))
    services = {n: Service(project, n, s, folder) for n, s in data["services"].items()}
    networks = data.get("networks") or {}
    for s in services.values():
        for dep in s.depends_on:
            if dep not in services:
                raise SwarmError(f"services.{s.name}.depends_on: no service {dep!r}")
        for net in s.networks:
            if net != "default" and net not in networks:
                raise SwarmError(f"services.{s.name}.networks: no network {net!r}")
    return project, services, {n: (v or {}) for n, v in networks.items()}


def start_order(services):
    order, state = [], {}

    def visit(name, path):
        if state.get(name) == "done":
            return
        if state.get(name) == "visiting":
            raise SwarmError(f"depends_on has a cycle: {' -> '.join(path + [name])}")
        state[name] = "visiting"
        for dep in services[name].depends_on:
            visit(dep, path + [name])
        state[name] = "done"
        order.append(name)

    for name in services:
        visit(name, [])
    return order


# ---- the swarm ------------------------------------------------------------------------------------

class Swarm:
    def __init__(self, project, services, networks, args):
        self.project, self.services, self.network_specs, self.args = project, services, networks, args
        self.networks = {}  # compose name -> podman name
        self.running = []   # containers started, in order
        self.losses = {}    # service -> percent
        self.dropped_counts = {}  # service -> [in, out], as last read while it ran
        self.next_count = 0.0

    def create_networks(self):
        used = sorted({n for s in self.services.values() for n in s.networks})
        for net in used:
            spec = self.network_specs.get(net, {})
            name = f"{self.project}_{net}"
            podman("network", "rm", "-f", name, check=False)
            podman("network", "create", *(["--internal"] if spec.get("internal") else []), name)
            self.networks[net] = name
            info = json.loads(podman("network", "inspect", name).stdout)[0]
            subnet = ipaddress.ip_network(info["subnets"][0]["subnet"])
            hosts = subnet.hosts()
            for _ in range(9):  # .1 is the gateway's; the services from .10 on
                next(hosts)
            for s in self.services.values():
                if net in s.networks:
                    s.addresses[net] = str(next(hosts))
            say(f"network {name} {subnet}{' (internal)' if spec.get('internal') else ''}")

    def run_container(self, s):
        podman("rm", "-f", s.container, check=False)
        first = s.networks[0]  # the others are connected once it runs
        argv = ["run", "-d", "--name", s.container, "--network", self.networks[first],
                "--ip", s.addresses[first]]
        for other in self.services.values():
            if other is not s:
                shared = [n for n in other.networks if n in s.networks]
                if shared:
                    argv += ["--add-host", f"{other.name}:{other.addresses[shared[0]]}"]
        for e in s.environment:
            argv += ["--env", e]
        for v in s.volumes:
            argv += ["--volume", v]
        if s.stop_signal:
            argv += ["--stop-signal", str(s.stop_signal)]
        argv += ["--stop-timeout", str(int(s.stop_seconds + 0.999))]
        if s.entrypoint is not None:
            argv += ["--entrypoint", json.dumps(s.entrypoint)]
        if s.health:
            # This script runs the checks: podman's own timers need systemd.
            argv += ["--health-cmd", json.dumps(s.health["argv"]), "--health-interval", "disable",
                     "--health-timeout", f"{s.health['timeout']}s"]
        argv += [s.image, *(s.command or [])]
        podman(*argv)
        self.running.append(s.name)
        s.started_at = time.monotonic()
        for net in s.networks[1:]:
            podman("network", "connect", "--ip", s.addresses[net], self.networks[net], s.container)
        if s.name in self.losses:
            self.make_lossy(s, self.losses[s.name])
        say(f"{s.name} started ({', '.join(s.addresses.values())})")

    def pid(self, s):
        return podman("inspect", "-f", "{{.State.Pid}}", s.container).stdout.strip()

    def make_lossy(self, s, percent):
        rules = (f"table inet uavcov_loss {{\n"
                 f" chain input {{ type filter hook input priority 0; policy accept;"
                 f" iifname \"eth0\" numgen random mod 100 < {percent} counter drop; }}\n"
                 f" chain output {{ type filter hook output priority 0; policy accept;"
                 f" oifname \"eth0\" numgen random mod 100 < {percent} counter drop; }}\n}}\n")
        done = subprocess.run(["nsenter", "-t", self.pid(s), "-n", "nft", "-f", "-"], input=rules,
                              capture_output=True, text=True, timeout=30)
        if done.returncode != 0:
            raise SwarmError(f"loss on {s.name}: nft: {done.stderr.strip()}")
        say(f"{s.name}: {percent} % of its link's packets dropped each way")

    def count_dropped(self, states):
        """Reads the loss rules' counters of the lossy services still running: they go with
        the container's network namespace when it exits."""
        for name in self.losses:
            if name not in self.running or states[name][0] != "running":
                continue
            done = subprocess.run(["nsenter", "-t", self.pid(self.services[name]), "-n", "nft", "list",
                                   "table", "inet", "uavcov_loss"], capture_output=True, text=True,
                                  timeout=30)
            counts = [int(n) for n in re.findall(r"counter packets (\d+)", done.stdout)]
            if len(counts) == 2:
                self.dropped_counts[name] = counts

    def states(self):
        out = podman("ps", "-a", "--filter", f"name=^{self.project}-", "--format", "json").stdout
        found = {}
        for c in json.loads(out or "[]"):
            for name in c["Names"]:
                found[name] = (c["State"], int(c["ExitCode"]))
        return {s.name: found.get(s.container, ("missing", -1)) for s in self.services.values()}

    def check_health(self, now):
        for s in self.services.values():
            if not s.health or s.healthy_at is not None or s.started_at is None or now < s.next_check:
                continue
            s.next_check = now + s.health["interval"]
            ok = podman("healthcheck", "run", s.container, check=False,
                        timeout=s.health["timeout"] + 30).returncode == 0
            if ok:
                s.healthy_at = now
                say(f"{s.name} healthy after {now - s.started_at:.1f} s")
            elif now - s.started_at > s.health["start_period"]:
                s.failed_checks += 1

    def unhealthy(self, s):
        return s.health and s.healthy_at is None and s.failed_checks >= s.health["retries"]

    def condition_met(self, dep, condition, states):
        s = self.services[dep]
        state, code = states[dep]
        if condition == "service_started":
            return True
        if condition == "service_completed_successfully":
            if state == "exited" and code != 0:
                raise SwarmError(f"{dep} exited with {code}, and others wait for it to succeed")
            return state == "exited"
        if not s.health:
            raise SwarmError(f"{dep} has no healthcheck, and others wait for it to be healthy")
        if self.unhealthy(s):
            raise SwarmError(f"{dep} is unhealthy ({s.failed_checks} failed checks)")
        if state == "exited":
            raise SwarmError(f"{dep} exited with {code} before it was healthy")
        return s.healthy_at is not None

    def up_and_wait(self, exit_service, deadline, failure_grace):
        order = start_order(self.services)
        self.create_networks()
        pending = list(order)
        failed = {}  # service -> when it was seen to have failed
        while True:
            now = time.monotonic()
            if now > deadline:
                say(f"timeout after {now - started_at:.0f} s")
                return 124
            states = self.states()
            self.check_health(now)
            if self.losses and now >= self.next_count:
                self.count_dropped(states)
                self.next_count = now + 1.0
            for name in list(pending):
                s = self.services[name]
                if all(d not in pending and self.condition_met(d, c, states) for d, c in s.depends_on.items()):
                    self.run_container(s)
                    pending.remove(name)
                else:
                    break  # keep the start order
            for name in self.running:
                state, code = states[name]
                if name == exit_service and state == "exited":
                    say(f"{name} exited with {code}")
                    return code
                if state == "exited" and code != 0 and name not in failed:
                    say(f"{name} failed (exit {code})")
                    failed[name] = now
            if failed and now - min(failed.values()) > failure_grace:
                say(f"{exit_service} has not ended {failure_grace:g} s after {min(failed, key=failed.get)} "
                    "failed: stopping the swarm")
                return 1
            time.sleep(0.2)

    def down(self, logs):
        if self.losses:
            self.count_dropped(self.states())
        for name, (into, out) in sorted(self.dropped_counts.items()):
            say(f"{name}: loss dropped {into} packets in, {out} out")
        live = [self.services[n].container for n in reversed(self.running)]
        if live:
            # Each with its own stop signal and grace period, then SIGKILL.
            grace = max(self.services[n].stop_seconds for n in self.running)
            podman("stop", *live, check=False, timeout=grace + 60)
        for name in self.running:
            s = self.services[name]
            state, code = self.states()[name]
            if logs:
                os.makedirs(logs, exist_ok=True)
                with open(os.path.join(logs, f"{name}.log"), "w", encoding="utf-8") as f:
                    out = podman("logs", s.container, check=False)
                    f.write(out.stdout + out.stderr)
            if s.health:
                health = f"healthy after {s.healthy_at - s.started_at:.1f} s" if s.healthy_at else "never healthy"
            else:
                health = "no healthcheck"
            say(f"{name}: exit {code}, {health}")
        if live:
            podman("rm", "-f", *live, check=False)
        for name in self.networks.values():
            podman("network", "rm", "-f", name, check=False)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("-f", "--file", default="compose.yaml", help="the compose file")
    parser.add_argument("--exit-code-from", default="monitor", metavar="SERVICE",
                        help="the service whose end ends the swarm (default: monitor)")
    parser.add_argument("--timeout", type=float, default=900, help="seconds before giving up (default 900)")
    parser.add_argument("--failure-grace", type=float, default=30, metavar="SECONDS",
                        help="how long the exit service may go on after another failed (default 30)")
    parser.add_argument("--loss", action="append", default=[], metavar="SERVICE=PERCENT",
                        help="drop PERCENT %% of SERVICE's packets each way (repeatable; needs nft)")
    parser.add_argument("--logs", metavar="DIR", help="keep every container's output in DIR/SERVICE.log")
    args = parser.parse_args()

    def interrupted(number, _frame):
        raise Interrupted(128 + number)

    signal.signal(signal.SIGINT, interrupted)
    signal.signal(signal.SIGTERM, interrupted)
    try:
        project, services, networks = load(args.file)
        if args.exit_code_from not in services:
            raise SwarmError(f"--exit-code-from {args.exit_code_from}: no such service in {args.file}")
        swarm = Swarm(project, services, networks, args)
        for loss in args.loss:
            name, _, percent = loss.partition("=")
            if name not in services or not percent.isdigit() or not 0 < int(percent) < 100:
                raise SwarmError(f"--loss {loss}: expected SERVICE=PERCENT, 1-99, of a service")
            swarm.losses[name] = int(percent)
    except SwarmError as e:
        print(f"swarm: {e}", file=sys.stderr)
        return 1
    except Interrupted as e:
        return e.status
    status = 1
    try:
        status = swarm.up_and_wait(args.exit_code_from, started_at + args.timeout, args.failure_grace)
    except SwarmError as e:
        say(str(e))
        status = 1
    except Interrupted as e:
        say("interrupted")
        status = e.status
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        swarm.down(args.logs)
    say(f"exit status {status}")
    return status


if __name__ == "__main__":
    sys.exit(main())
