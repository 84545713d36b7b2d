// Server-choice probe (tools/bench/websocket_server_choice): receives COUNT frames from ws://127.0.0.1:PORT (subprotocol foxglove.websocket.v1) and prints the
// time from the first to the last frame and the rate.   node tools/node/ws_throughput.mjs PORT COUNT
import WebSocket from "ws";
const [port, count] = process.argv.slice(2).map(Number);
const ws = new WebSocket(`ws://127.0.0.1:${port}/`, ["foxglove.websocket.v1"]);
let n = 0, bytes = 0, first = 0;
ws.on("message", (data) => {
  if (n === 0) first = performance.now();
  n++;
  bytes += data.length;
  if (n === count) {
    const s = (performance.now() - first) / 1000;
    console.log(JSON.stringify({ frames: n, megabytes: bytes / 1e6, seconds: s, megabytes_per_s: bytes / 1e6 / s }));
    ws.close();
  }
});
