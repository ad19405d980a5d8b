// A uavcov recording read with the field's own readers: @mcap/core (indexed and streaming) reads
// the file, its summary and every channel; @foxglove/omgidl-serialization decodes every sample
// with the IDL embedded as its schema; and what the samples say equals the run's report (poses at
// each tick against trajectories.csv, sample counts against report.json's topics).
//   node check_recording.js FILE.mcap REPORT_DIR TOPIC...
// TOPIC...: the bus topics the recording must have a channel for.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const { crc32 } = require("@foxglove/crc");

const [file, reportDir, ...topics] = process.argv.slice(2);
let failures = 0;
const fail = (what) => {
  console.error(`FAIL: ${what}`);
  failures += 1;
};
const expectEqual = (actual, expected, what) => {
  if (actual !== expected) fail(`${what}: ${actual} instead of ${expected}`);
};

function readCsv(path) {
  const [head, ...rows] = fs.readFileSync(path, "utf8").trim().split("\n");
  const keys = head.split(",");
  return rows.map((line) => Object.fromEntries(line.split(",").map((v, i) => [keys[i], v])));
}

async function main() {
  const bytes = fs.readFileSync(file);
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  // The indexed reader checks the summary's CRC as it opens the file.
  const reader = await McapIndexedReader.Initialize({ readable });
  expectEqual(reader.header.library, "uavcov-monitor", "the header's library");
  const stats = reader.statistics;
  if (!stats) throw new Error("no statistics in the summary");
  if (reader.dataSectionCrc === undefined) fail("no data section CRC");
  else expectEqual(crc32(bytes.subarray(0, Number(reader.dataEndOffset))), reader.dataSectionCrc, "the data section's CRC");

  // Every channel: its schema, its encodings; the bus topics asked for are there.
  const byTopic = new Map();
  for (const channel of reader.channelsById.values()) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) {
      fail(`channel ${channel.topic} has no schema`);
      continue;
    }
    const text = new TextDecoder().decode(schema.data);
    let decode;
    if (channel.messageEncoding === "cdr") {
      expectEqual(schema.encoding, "omgidl", `${channel.topic}'s schema encoding`);
      const definitions = parseIDL(text);
      const messageReader = new MessageReader(schema.name, definitions);
      decode = (data) => messageReader.readMessage(data);
    } else {
      expectEqual(channel.messageEncoding, "json", `${channel.topic}'s message encoding`);
      JSON.parse(text);  // a JSON Schema
      decode = (data) => JSON.parse(new TextDecoder().decode(data));
    }
    byTopic.set(channel.topic, { channel, schema, decode, messages: [] });
  }
  for (const topic of [...topics, "uavcov/monitor_events"]) {
    if (!byTopic.has(topic)) fail(`no channel for ${topic}`);
  }
  expectEqual(stats.channelCount, reader.channelsById.size, "the statistics' channel count");
  expectEqual(stats.schemaCount, reader.schemasById.size, "the statistics' schema count");
  expectEqual(stats.chunkCount, reader.chunkIndexes.length, "the statistics' chunk count");

  // Every message through the chunk indexes, CRCs checked, decoded with its schema.
  const counts = new Map();
  let total = 0n;
  let first, last;
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const channel = reader.channelsById.get(m.channelId);
    const entry = byTopic.get(channel.topic);
    counts.set(m.channelId, (counts.get(m.channelId) ?? 0n) + 1n);
    total += 1n;
    first = first === undefined || m.logTime < first ? m.logTime : first;
    last = last === undefined || m.logTime > last ? m.logTime : last;
    try {
      entry.messages.push({ logTime: m.logTime, value: entry.decode(m.data) });
    } catch (e) {
      fail(`message ${m.sequence} on ${channel.topic} does not decode: ${e.message}`);
    }
  }
  expectEqual(total, stats.messageCount, "messages read against the statistics");
  expectEqual(first, stats.messageStartTime, "the first log time");
  expectEqual(last, stats.messageEndTime, "the last log time");
  for (const [id, channel] of reader.channelsById) {
    expectEqual(counts.get(id) ?? 0n, stats.channelMessageCounts.get(id) ?? 0n, `messages on ${channel.topic}`);
  }

  // The streaming reader, record by record from the magic to the footer, meets the same messages.
  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  let streamed = 0n;
  for (let record; (record = stream.nextRecord()); ) if (record.type === "Message") streamed += 1n;
  if (!stream.done()) fail("the streaming reader did not reach the end of the file");
  expectEqual(streamed, total, "messages the streaming reader met");

  // What the samples say, against the report of the run.
  const report = JSON.parse(fs.readFileSync(`${reportDir}/report.json`, "utf8"));
  const mission = byTopic.get("uavcov/mission").messages[0].value;
  expectEqual(mission.scenario_name, report.scenario, "the mission's scenario");
  expectEqual(BigInt(mission.seed), BigInt(report.seed), "the mission's seed");
  expectEqual(mission.dt_s, report.dt_s, "the mission's tick");
  const dt = mission.dt_s;
  const rows = new Map();
  for (const row of readCsv(`${reportDir}/trajectories.csv`)) {
    rows.set(`${Math.round(Number(row.time_s) / dt)}/${row.entity}/${row.id}`, row);
  }
  const close = (value, text, decimals, what) => {
    if (!(Math.abs(value - Number(text)) <= 0.5 * 10 ** -decimals * (1 + 1e-9))) {
      fail(`${what}: ${value} in the recording, ${text} in trajectories.csv`);
    }
  };
  const matched = new Set();
  for (const { value: clock } of byTopic.get("uavcov/clock").messages) {
    for (const s of clock.states) {
      const key = `${clock.tick}/uav/${s.uav_id}`;
      const row = rows.get(key);
      if (!row) continue;
      matched.add(key);
      close(s.position_m.x, row.x_m, 4, `UAV ${s.uav_id} x at tick ${clock.tick}`);
      close(s.position_m.y, row.y_m, 4, `UAV ${s.uav_id} y at tick ${clock.tick}`);
      close(Math.atan2(s.heading.y, s.heading.x), row.heading_rad, 5, `UAV ${s.uav_id} heading at tick ${clock.tick}`);
      close(s.speed_mps, row.speed_mps, 4, `UAV ${s.uav_id} speed at tick ${clock.tick}`);
      expectEqual(String(s.pursuit_target), row.pursuit_target, `UAV ${s.uav_id} pursuit at tick ${clock.tick}`);
    }
  }
  for (const { value: truth } of byTopic.get("uavcov/target_truth").messages) {
    for (const t of truth.targets) {
      const key = `${truth.tick}/target/${t.target_id}`;
      const row = rows.get(key);
      if (!row) continue;
      matched.add(key);
      close(t.x_m, row.x_m, 4, `target ${t.target_id} x at tick ${truth.tick}`);
      close(t.y_m, row.y_m, 4, `target ${t.target_id} y at tick ${truth.tick}`);
      close(t.z_m, row.z_m, 4, `target ${t.target_id} z at tick ${truth.tick}`);
    }
  }
  expectEqual(matched.size, rows.size, "trajectory rows found in the recording");
  // Every sample the monitor received of a topic is in the recording (and the malformed ones);
  // on the UAVs' topics also those it did not count (a UAV's state from before its briefing).
  for (const [topic, name, exact] of [["uavcov/clock", "clock", true],
                                      ["uavcov/target_truth", "target_truth", true],
                                      ["uavcov/team_belief", "team_belief", false],
                                      ["uavcov/uav_state", "uav_state", false]]) {
    const account = report.topics[name];
    if (!account || !byTopic.has(topic)) continue;
    const recorded = byTopic.get(topic).messages.length;
    const counted = account.received + account.dropped_malformed;
    if (exact ? recorded !== counted : recorded < counted) {
      fail(`${topic}: ${recorded} samples recorded, the report counts ${counted}`);
    }
  }
  const events = byTopic.get("uavcov/monitor_events").messages.map((m) => m.value.event);
  expectEqual(events[0], "start", "the monitor's first event");
  console.log(`recording ok: ${total} messages on ${reader.channelsById.size} channels in ` +
              `${reader.chunkIndexes.length} chunks, ${matched.size} trajectory rows equal`);
}

main().then(
  () => process.exit(failures > 0 ? 1 : 0),
  (e) => {
    console.error(`FAIL: ${e.stack ?? e}`);
    process.exit(1);
  },
);
