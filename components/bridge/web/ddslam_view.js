// ddslam live view: subscribes to /map, /scan, /pose, /trajectory, /landmark_map and /tf_static over
// the Foxglove WebSocket protocol (foxglove.websocket.v1) of the page's own server and draws them on
// a canvas. Messages arrive as CDR (XCDR1, little endian), decoded here for the few types drawn.
"use strict";

// Reads plain CDR: primitives aligned to their size from the end of the 4-byte encapsulation header.
class CdrReader {
  constructor(bytes) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.little = bytes[1] === 1;  // encapsulation 0x0001: CDR little endian
    this.pos = 4;
  }
  align(n) { this.pos += (n - ((this.pos - 4) % n)) % n; }
  u8() { return this.view.getUint8(this.pos++); }
  i8() { return this.view.getInt8(this.pos++); }
  u32() { this.align(4); const v = this.view.getUint32(this.pos, this.little); this.pos += 4; return v; }
  i32() { this.align(4); const v = this.view.getInt32(this.pos, this.little); this.pos += 4; return v; }
  f32() { this.align(4); const v = this.view.getFloat32(this.pos, this.little); this.pos += 4; return v; }
  f64() { this.align(8); const v = this.view.getFloat64(this.pos, this.little); this.pos += 8; return v; }
  string() {
    const n = this.u32();
    const s = new TextDecoder().decode(new Uint8Array(this.view.buffer, this.view.byteOffset + this.pos, Math.max(0, n - 1)));
    this.pos += n;
    return s;
  }
  header() { return { sec: this.i32(), nanosec: this.u32(), frame: this.string() }; }
  pose() {
    const p = { x: this.f64(), y: this.f64(), z: this.f64() };
    const q = { x: this.f64(), y: this.f64(), z: this.f64(), w: this.f64() };
    p.yaw = Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    return p;
  }
  f32s() { const n = this.u32(); const a = new Float32Array(n); for (let i = 0; i < n; i++) a[i] = this.f32(); return a; }
}

const decoders = {
  "nav_msgs/msg/OccupancyGrid": (r) => {
    const header = r.header();
    r.i32(); r.u32();  // map_load_time
    const resolution = r.f32(), width = r.u32(), height = r.u32();
    const origin = r.pose();
    const n = r.u32();
    const data = new Int8Array(r.view.buffer, r.view.byteOffset + r.pos, n);
    return { header, resolution, width, height, origin, data };
  },
  "sensor_msgs/msg/LaserScan": (r) => {
    const header = r.header();
    const angleMin = r.f32(); r.f32(); const increment = r.f32();
    r.f32(); r.f32(); const rangeMin = r.f32(), rangeMax = r.f32();
    return { header, angleMin, increment, rangeMin, rangeMax, ranges: r.f32s() };
  },
  "geometry_msgs/msg/PoseWithCovarianceStamped": (r) => ({ header: r.header(), pose: r.pose() }),
  "nav_msgs/msg/Path": (r) => {
    const header = r.header();
    const n = r.u32(), poses = [];
    for (let i = 0; i < n; i++) { r.header(); poses.push(r.pose()); }
    return { header, poses };
  },
  "ddslam_msgs/msg/LandmarkMap": (r) => {
    const header = r.header();
    const n = r.u32(), landmarks = [];
    for (let i = 0; i < n; i++) {
      const id = r.i32(), x = r.f64(), y = r.f64();
      const c = [r.f64(), r.f64(), r.f64(), r.f64()];
      r.u32();
      landmarks.push({ id, x, y, c });
    }
    return { header, landmarks };
  },
  "tf2_msgs/msg/TFMessage": (r) => {
    const n = r.u32(), transforms = [];
    for (let i = 0; i < n; i++) {
      const header = r.header(), child = r.string();
      transforms.push({ parent: header.frame, child, pose: r.pose() });
    }
    return { transforms };
  },
};

// path: the backend's /trajectory; trail: the /pose messages seen (drawn until a longer path arrives).
const state = { map: null, mapImage: null, scan: null, pose: null, path: [], trail: [], landmarks: [], mounts: {}, counts: {} };
const wanted = ["/map", "/scan", "/pose", "/trajectory", "/landmark_map", "/tf_static"];
const canvas = document.getElementById("view");
const status = document.getElementById("status");

function mapToImage(m) {
  const image = document.createElement("canvas");
  image.width = m.width;
  image.height = m.height;
  const g = image.getContext("2d");
  const pixels = g.createImageData(m.width, m.height);
  for (let row = 0; row < m.height; row++) {
    for (let col = 0; col < m.width; col++) {
      const v = m.data[row * m.width + col];
      const shade = v < 0 ? 200 : Math.round(255 - 2.55 * Math.min(100, v));
      const at = ((m.height - 1 - row) * m.width + col) * 4;  // row 0 is the bottom of the map
      pixels.data[at] = pixels.data[at + 1] = pixels.data[at + 2] = shade;
      pixels.data[at + 3] = 255;
    }
  }
  g.putImageData(pixels, 0, 0);
  return image;
}

// The world window shown: the map, else what has been seen of the robot.
function worldBounds() {
  if (state.map) {
    const m = state.map;
    return { x0: m.origin.x, y0: m.origin.y, x1: m.origin.x + m.width * m.resolution, y1: m.origin.y + m.height * m.resolution };
  }
  const points = state.trail.length ? state.trail : [{ x: 0, y: 0 }];
  const xs = points.map((p) => p.x), ys = points.map((p) => p.y);
  return { x0: Math.min(...xs) - 5, y0: Math.min(...ys) - 5, x1: Math.max(...xs) + 5, y1: Math.max(...ys) + 5 };
}

function draw() {
  const w = (canvas.width = canvas.clientWidth), h = (canvas.height = canvas.clientHeight);
  const g = canvas.getContext("2d");
  g.fillStyle = "#8c8c8c";
  g.fillRect(0, 0, w, h);
  const b = worldBounds();
  const scale = Math.min(w / (b.x1 - b.x0), h / (b.y1 - b.y0));
  const ox = (w - scale * (b.x1 - b.x0)) / 2, oy = (h - scale * (b.y1 - b.y0)) / 2;
  const sx = (x) => ox + (x - b.x0) * scale, sy = (y) => h - oy - (y - b.y0) * scale;
  if (state.mapImage) {
    g.imageSmoothingEnabled = false;
    g.drawImage(state.mapImage, sx(b.x0), sy(b.y1), (b.x1 - b.x0) * scale, (b.y1 - b.y0) * scale);
  }
  const path = state.path.length >= state.trail.length ? state.path : state.trail;
  if (path.length > 1) {
    g.strokeStyle = "#e0301e";
    g.lineWidth = 3;
    g.beginPath();
    path.forEach((p, i) => (i ? g.lineTo(sx(p.x), sy(p.y)) : g.moveTo(sx(p.x), sy(p.y))));
    g.stroke();
  }
  if (state.scan && state.pose) {
    const s = state.scan, mount = state.mounts[s.header.frame] || { x: 0, y: 0, yaw: 0 }, p = state.pose;
    const lx = p.x + Math.cos(p.yaw) * mount.x - Math.sin(p.yaw) * mount.y;
    const ly = p.y + Math.sin(p.yaw) * mount.x + Math.cos(p.yaw) * mount.y;
    g.fillStyle = "#12a84b";
    for (let i = 0; i < s.ranges.length; i++) {
      const r = s.ranges[i];
      if (!(r >= s.rangeMin && r <= s.rangeMax)) continue;
      const a = p.yaw + mount.yaw + s.angleMin + i * s.increment;
      g.fillRect(sx(lx + r * Math.cos(a)) - 1, sy(ly + r * Math.sin(a)) - 1, 3, 3);
    }
  }
  for (const l of state.landmarks) {
    // The 3-sigma ellipse of the 2x2 covariance: eigenvalues and the major axis angle.
    const [a, bb, , d] = l.c, t = (a + d) / 2, q = Math.sqrt(Math.max(0, ((a - d) * (a - d)) / 4 + bb * bb));
    const major = 3 * Math.sqrt(Math.max(0, t + q)), minor = 3 * Math.sqrt(Math.max(0, t - q));
    const angle = 0.5 * Math.atan2(2 * bb, a - d);
    g.strokeStyle = "#f08c00";
    g.lineWidth = 1.5;
    g.beginPath();
    g.ellipse(sx(l.x), sy(l.y), Math.max(2, major * scale), Math.max(2, minor * scale), -angle, 0, 2 * Math.PI);
    g.stroke();
    g.fillStyle = "#f08c00";
    g.fillRect(sx(l.x) - 2, sy(l.y) - 2, 5, 5);
  }
  if (state.pose) {
    const p = state.pose, x = sx(p.x), y = sy(p.y);
    g.fillStyle = "#1f5fd6";
    g.beginPath();
    g.moveTo(x + 12 * Math.cos(-p.yaw), y + 12 * Math.sin(-p.yaw));
    g.lineTo(x + 6 * Math.cos(-p.yaw + 2.5), y + 6 * Math.sin(-p.yaw + 2.5));
    g.lineTo(x + 6 * Math.cos(-p.yaw - 2.5), y + 6 * Math.sin(-p.yaw - 2.5));
    g.fill();
  }
  const c = state.counts;
  status.textContent = `ddslam · map ${state.map ? state.map.width + "x" + state.map.height : "–"} · scans ${c["/scan"] || 0}` +
    ` · poses ${c["/pose"] || 0} · landmarks ${state.landmarks.length}`;
  document.body.dataset.maps = c["/map"] || 0;
  document.body.dataset.scans = c["/scan"] || 0;
  document.body.dataset.poses = c["/pose"] || 0;
  document.body.dataset.landmarks = state.landmarks.length;
  document.body.dataset.drawn = (Number(document.body.dataset.drawn) || 0) + 1;
}

let drawPending = false;
function requestDraw() {
  if (drawPending) return;
  drawPending = true;
  setTimeout(() => { drawPending = false; draw(); }, 50);
}

function handle(topic, message) {
  state.counts[topic] = (state.counts[topic] || 0) + 1;
  if (topic === "/map") { state.map = message; state.mapImage = mapToImage(message); }
  else if (topic === "/scan") state.scan = message;
  else if (topic === "/pose") { state.pose = message.pose; state.trail.push(message.pose); }
  else if (topic === "/trajectory") state.path = message.poses;
  else if (topic === "/landmark_map") state.landmarks = message.landmarks;
  else if (topic === "/tf_static") for (const t of message.transforms) state.mounts[t.child] = t.pose;
  requestDraw();
}

function connect() {
  const ws = new WebSocket(`ws://${location.host}/`, ["foxglove.websocket.v1"]);
  ws.binaryType = "arraybuffer";
  const channels = new Map(), subscriptions = new Map();
  let nextSubscription = 0;
  ws.onopen = () => { status.textContent = "connected"; };
  ws.onclose = () => { status.textContent = "disconnected: reconnecting…"; setTimeout(connect, 1000); };
  ws.onmessage = (event) => {
    if (typeof event.data === "string") {
      const msg = JSON.parse(event.data);
      if (msg.op !== "advertise") return;
      const subscribe = [];
      for (const ch of msg.channels) {
        channels.set(ch.id, ch);
        if (wanted.includes(ch.topic) && decoders[ch.schemaName]) {
          const id = nextSubscription++;
          subscriptions.set(id, ch);
          subscribe.push({ id, channelId: ch.id });
        }
      }
      if (subscribe.length) ws.send(JSON.stringify({ op: "subscribe", subscriptions: subscribe }));
      return;
    }
    const bytes = new Uint8Array(event.data);
    if (bytes[0] !== 1) return;  // message data
    const view = new DataView(event.data);
    const ch = subscriptions.get(view.getUint32(1, true));
    if (!ch) return;
    try {
      handle(ch.topic, decoders[ch.schemaName](new CdrReader(bytes.subarray(13))));
    } catch (e) {
      status.textContent = `${ch.topic}: cannot decode (${e.message})`;
    }
  };
}

window.addEventListener("resize", requestDraw);
connect();
