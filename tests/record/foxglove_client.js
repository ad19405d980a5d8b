// A client of the monitor's live view with @foxglove/ws-protocol's FoxgloveClient: connects
// (retrying until the monitor listens), subscribes to every channel advertised, and writes what
// arrives as JSON lines until the server closes the connection.
//   node foxglove_client.js URL OUT.jsonl SECONDS
// Prints "subscribed N channels" once subscribed; exits 0 when the server closed normally, 1 on
// an error or after SECONDS.
"use strict";
const fs = require("fs");
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");

const [url, out, seconds] = process.argv.slice(2);
const lines = [];
const deadline = Date.now() + Number(seconds) * 1000;
setTimeout(() => {
  console.error(`FAIL: no normal close from ${url} within ${seconds} s`);
  process.exit(1);
}, Number(seconds) * 1000);

function connect() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  let opened = false;
  const client = new FoxgloveClient({ ws });
  const channels = new Map();
  const subscriptions = new Map();
  client.on("open", () => {
    opened = true;
  });
  client.on("serverInfo", (info) => lines.push({ op: "serverInfo", info }));
  client.on("advertise", (advertised) => {
    for (const channel of advertised) {
      channels.set(channel.id, channel);
      subscriptions.set(client.subscribe(channel.id), channel);
    }
    lines.push({ op: "advertise", channels: advertised });
    console.log(`subscribed ${advertised.length} channels`);
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const channel = subscriptions.get(subscriptionId);
    const body = JSON.parse(new TextDecoder().decode(data));
    lines.push({ op: "message", topic: channel.topic, schemaName: channel.schemaName,
                 timestamp: timestamp.toString(), body });
  });
  client.on("time", ({ timestamp }) => lines.push({ op: "time", timestamp: timestamp.toString() }));
  client.on("status", (status) => lines.push({ op: "status", status }));
  client.on("error", () => {});
  client.on("close", (event) => {
    if (!opened) {  // not listening yet: try again shortly
      if (Date.now() < deadline) setTimeout(connect, 100);
      return;
    }
    fs.writeFileSync(out, lines.map((l) => JSON.stringify(l)).join("\n") + "\n");
    console.log(`closed with code ${event.code}: ${lines.length} messages`);
    process.exit(event.code === 1000 ? 0 : 1);
  });
}
connect();
