// What a client of the live view received (foxglove_client.js), against the run's report: every
// channel advertised and heard from; the UAVs and targets of every scene where trajectories.csv
// has them at that tick; each target's age against visits.csv; tau so far, ending at the
// report's tau; the links' delivery; the time.
//   node check_live_view.js RECEIVED.jsonl REPORT_DIR
"use strict";
const fs = require("fs");

const [received, reportDir] = process.argv.slice(2);
let failures = 0;
const fail = (what) => {
  if (failures < 20) console.error(`FAIL: ${what}`);
  failures += 1;
};
const near = (a, b, tolerance, what) => {
  if (!(Math.abs(a - b) <= tolerance)) fail(`${what}: ${a} against ${b}`);
};

function readCsv(path) {
  const [head, ...rows] = fs.readFileSync(path, "utf8").trim().split("\n");
  const keys = head.split(",");
  return rows.map((line) => Object.fromEntries(line.split(",").map((v, i) => [keys[i], v])));
}

const lines = fs.readFileSync(received, "utf8").trim().split("\n").map((l) => JSON.parse(l));
const report = JSON.parse(fs.readFileSync(`${reportDir}/report.json`, "utf8"));
const dt = report.dt_s;
const tickOf = (ns) => Math.round(Number(BigInt(ns)) / 1e9 / dt);
const rows = new Map();
for (const row of readCsv(`${reportDir}/trajectories.csv`)) {
  rows.set(`${Math.round(Number(row.time_s) / dt)}/${row.entity}/${row.id}`, row);
}
const visits = readCsv(`${reportDir}/visits.csv`).map((v) => ({
  target: Number(v.target_id), start: Number(v.start_s), end: Number(v.end_s) }));

const advertised = lines.find((l) => l.op === "advertise");
if (!lines.length || lines[0].op !== "serverInfo") fail("the server did not say who it is first");
const topics = ["uavcov/view/scene", "uavcov/view/tau", "uavcov/view/target_age", "uavcov/view/links"];
for (const topic of topics) {
  if (!advertised || !advertised.channels.some((c) => c.topic === topic)) fail(`${topic} not advertised`);
}
const messages = lines.filter((l) => l.op === "message");
const on = (topic) => messages.filter((m) => m.topic === topic);
for (const topic of topics) if (on(topic).length === 0) fail(`nothing on ${topic}`);

// The scenes: each UAV and target where the run had it at that tick.
const CSV = 0.5e-4 * (1 + 1e-9) + 1e-9;
let compared = 0;
for (const scene of on("uavcov/view/scene")) {
  if (scene.schemaName !== "foxglove.SceneUpdate") fail(`scene schema ${scene.schemaName}`);
  const tick = tickOf(scene.timestamp);
  for (const e of scene.body.entities) {
    const [kind, id] = e.id.split("/");
    if (kind === "uav") {
      const row = rows.get(`${tick}/uav/${id}`);
      if (!row) fail(`UAV ${id} in the scene at tick ${tick}, not in trajectories.csv`);
      else {
        const p = e.arrows[0].pose.position;
        near(p.x, Number(row.x_m), CSV, `UAV ${id} x at tick ${tick}`);
        near(p.y, Number(row.y_m), CSV, `UAV ${id} y at tick ${tick}`);
        near(p.z, Number(row.z_m), CSV, `UAV ${id} z at tick ${tick}`);
        compared += 1;
      }
    } else if (kind === "target") {
      const row = rows.get(`${tick}/target/${id}`);
      if (!row) fail(`target ${id} in the scene at tick ${tick}, not in trajectories.csv`);
      else {
        const p = e.spheres[0].pose.position;
        near(p.x, Number(row.x_m), CSV, `target ${id} x at tick ${tick}`);
        near(p.y, Number(row.y_m), CSV, `target ${id} y at tick ${tick}`);
        near(p.z - 1, Number(row.z_m), CSV, `target ${id} z at tick ${tick}`);
        compared += 1;
      }
    }
  }
  const uavs = scene.body.entities.filter((e) => e.id.startsWith("uav/")).length;
  const cells = scene.body.entities.filter((e) => e.id.startsWith("partition/")).length;
  if (uavs === 0 || cells !== uavs) fail(`scene at tick ${tick}: ${uavs} UAVs, ${cells} partition cells`);
}

// Ages: 0 inside a visit, else the time since the last visit ended (or since observation began).
const slack = dt / 2 + 1e-6;  // visits.csv rounds its times to the ms; a tick is dt
for (const m of on("uavcov/view/target_age")) {
  const t = m.body.time_s;
  for (const { id, age_s, covered } of m.body.targets) {
    const mine = visits.filter((v) => v.target === id);
    const inside = mine.some((v) => v.start - slack <= t && t <= v.end + slack);
    const ended = mine.filter((v) => v.end <= t + slack).map((v) => v.end);
    const expected = covered ? 0 : t - (ended.length ? Math.max(...ended) : report.observed_from_s);
    if (covered && !inside) fail(`target ${id} covered at ${t} s, outside every visit`);
    near(age_s, expected, slack, `target ${id}'s age at ${t} s`);
  }
}

// tau so far never falls and ends at the report's tau (which has one decimal).
const taus = on("uavcov/view/tau").map((m) => m.body.tau_so_far_s);
for (let i = 1; i < taus.length; ++i) if (taus[i] < taus[i - 1]) fail(`tau so far fell at message ${i}`);
near(taus[taus.length - 1], report.max_revisit_s, 0.05 + 1e-9, "the last tau so far against the report");

// Links: received against expected, as the report counts them at the end. In flight, received
// counts samples as they arrive and expected the ticks recorded, so received may run ahead by the
// ticks the monitor holds but has not recorded yet.
for (const m of on("uavcov/view/links")) {
  for (const l of m.body.links) {
    if (!(l.expected > 0 && l.received >= 0 && Math.abs(l.delivery - l.received / l.expected) < 1e-12)) {
      fail(`link ${l.topic}: ${l.received}/${l.expected}, delivery ${l.delivery}`);
    }
  }
}
const lastLinks = on("uavcov/view/links").at(-1).body.links;
const clock = lastLinks.find((l) => l.topic === "clock");
if (!clock || clock.expected !== report.topics.clock.expected || clock.received !== report.topics.clock.received) {
  fail(`the last clock link ${JSON.stringify(clock)} against the report's ${JSON.stringify(report.topics.clock)}`);
}

// The time: never back, ending at the report's end.
const times = lines.filter((l) => l.op === "time").map((l) => BigInt(l.timestamp));
for (let i = 1; i < times.length; ++i) if (times[i] < times[i - 1]) fail("the time went back");
near(Number(times.at(-1)) / 1e9, report.observed_to_s, 0.05 + 1e-9, "the last time against the report's end");

if (compared === 0) fail("no UAV or target of a scene was compared");
console.log(`live view ok: ${messages.length} messages, ${on("uavcov/view/scene").length} scenes, ` +
            `${compared} poses equal to trajectories.csv`);
process.exit(failures > 0 ? 1 : 0);
