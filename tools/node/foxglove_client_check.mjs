// An independent Foxglove WebSocket client (@foxglove/ws-protocol's FoxgloveClient over `ws`):
// connects with the foxglove.websocket.v1 subprotocol, subscribes to /map and /pose when they are
// advertised, decodes their CDR with @foxglove/cdr, and prints what it got as JSON once it has a map
// and POSES poses (exit 1 after the timeout, with what it had).
//   node tools/node/foxglove_client_check.mjs ws://HOST:PORT [POSES] [TIMEOUT_S]
import wsProtocol from "@foxglove/ws-protocol";
import cdr from "@foxglove/cdr";

const { FoxgloveClient } = wsProtocol;
const { CdrReader } = cdr;
import WebSocket from "ws";

const [url, posesWanted = "20", timeoutS = "90"] = process.argv.slice(2);
const out = { url, subprotocol: null, serverName: null, advertised: {}, maps: 0, poses: 0, map: null, pose: null, errors: [] };
const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
const client = new FoxgloveClient({ ws });
const subscriptions = new Map();

function header(r) {
  return { sec: r.int32(), nanosec: r.uint32(), frame: r.string() };
}
function pose(r) {
  return { x: r.float64(), y: r.float64(), z: r.float64(), qx: r.float64(), qy: r.float64(), qz: r.float64(), qw: r.float64() };
}
const decoders = {
  "/map": (r) => {
    const h = header(r);
    r.int32();
    r.uint32();
    const resolution = r.float32(), width = r.uint32(), height = r.uint32();
    const origin = pose(r);
    const data = r.int8Array();
    const known = data.filter((v) => v >= 0).length;
    return { frame: h.frame, resolution, width, height, origin, dataLength: data.length, knownCells: known };
  },
  "/pose": (r) => {
    const h = header(r);
    const p = pose(r);
    const covariance = r.float64Array(36);
    return { frame: h.frame, stamp: h.sec + h.nanosec * 1e-9, ...p, covarianceXX: covariance[0] };
  },
};

function finish(code) {
  console.log(JSON.stringify(out));
  client.close();
  process.exit(code);
}
const timer = setTimeout(() => finish(1), Number(timeoutS) * 1000);

ws.on("open", () => { out.subprotocol = ws.protocol; });
client.on("serverInfo", (info) => { out.serverName = info.name; });
client.on("error", (e) => out.errors.push(String(e?.message ?? e)));
client.on("advertise", (channels) => {
  for (const ch of channels) {
    out.advertised[ch.topic] = { schemaName: ch.schemaName, encoding: ch.encoding, schemaEncoding: ch.schemaEncoding };
    if (decoders[ch.topic] && ![...subscriptions.values()].includes(ch.topic)) subscriptions.set(client.subscribe(ch.id), ch.topic);
  }
});
client.on("message", ({ subscriptionId, data }) => {
  const topic = subscriptions.get(subscriptionId);
  try {
    const decoded = decoders[topic](new CdrReader(data));
    if (topic === "/map") { out.maps++; out.map = decoded; } else { out.poses++; out.pose = decoded; }
  } catch (e) {
    out.errors.push(`${topic}: ${e.message}`);
  }
  if (out.maps > 0 && out.poses >= Number(posesWanted)) {
    clearTimeout(timer);
    finish(0);
  }
});
