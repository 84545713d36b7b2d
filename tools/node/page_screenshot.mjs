// Opens a page in headless Chromium through the DevTools protocol, waits until the page reports
// (document.body.dataset) that it has drawn a map and some scans, then saves a screenshot (PNG).
// With --landmarks it also waits for a landmark map.
//   node tools/node/page_screenshot.mjs URL OUT.png [TIMEOUT_S] [--landmarks]
import { spawn } from "node:child_process";
import { mkdtempSync, readFileSync, existsSync, writeFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import WebSocket from "ws";

const args = process.argv.slice(2).filter((a) => a !== "--landmarks");
const needLandmarks = process.argv.includes("--landmarks");
const [url, output, timeoutS = "90"] = args;
const profile = mkdtempSync(join(tmpdir(), "ddslam_chromium_"));
const browser = spawn(
  process.env.CHROMIUM ?? "chromium",
  ["--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
   "--disable-component-update", "--disable-dev-shm-usage", "--hide-scrollbars", "--window-size=900,700",
   `--user-data-dir=${profile}`, "--remote-debugging-port=0", "about:blank"],
  // Chromium's own temporary files (its singleton socket) go into the profile, removed with it.
  // Its own process group, so that stopping it stops its helper processes too.
  { stdio: ["ignore", "ignore", "pipe"], env: { ...process.env, TMPDIR: profile }, detached: true },
);
let stderr = "";
browser.stderr.on("data", (d) => { stderr += d; });
const deadline = Date.now() + Number(timeoutS) * 1000;
const exited = new Promise((resolve) => browser.on("exit", resolve));
// Stops the browser and removes its profile once it has exited.
const stop = async (code) => {
  try {
    process.kill(-browser.pid, "SIGKILL");
  } catch {
    browser.kill("SIGKILL");
  }
  await exited;
  try {
    // A helper process may still be writing for a moment after the browser itself has gone.
    rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 });
  } catch (e) {
    console.error(`page_screenshot: could not remove ${profile}: ${e.message}`);
  }
  process.exit(code);
};
const fail = async (why) => {
  console.error(`page_screenshot: ${why}\n${stderr.slice(-2000)}`);
  await stop(1);
};
const until = async (what, check) => {
  while (Date.now() < deadline) {
    const v = await check();
    if (v) return v;
    await new Promise((r) => setTimeout(r, 100));
  }
  await fail(`timed out waiting for ${what}`);
};

// The DevTools port is written to the profile once the browser listens.
const portFile = join(profile, "DevToolsActivePort");
const port = await until("the DevTools port", () => existsSync(portFile) && readFileSync(portFile, "utf8").split("\n")[0]);
const targets = await until("a page target", async () => {
  try {
    const list = await (await fetch(`http://127.0.0.1:${port}/json/list`)).json();
    return list.find((t) => t.type === "page");
  } catch { return undefined; }
});
const cdp = new WebSocket(targets.webSocketDebuggerUrl);
await new Promise((resolve, reject) => { cdp.on("open", resolve); cdp.on("error", reject); });
let nextId = 1;
const pending = new Map();
cdp.on("message", (m) => {
  const msg = JSON.parse(m);
  if (msg.id && pending.has(msg.id)) { pending.get(msg.id)(msg); pending.delete(msg.id); }
});
const call = (method, params = {}) =>
  new Promise((resolve) => { const id = nextId++; pending.set(id, resolve); cdp.send(JSON.stringify({ id, method, params })); });

await call("Page.enable");
await call("Page.navigate", { url });
const state = await until(needLandmarks ? "the page to draw a map, scans and landmarks" : "the page to draw a map and scans", async () => {
  const r = await call("Runtime.evaluate", {
    expression: "JSON.stringify({maps: +document.body.dataset.maps || 0, scans: +document.body.dataset.scans || 0, poses: +document.body.dataset.poses || 0, landmarks: +document.body.dataset.landmarks || 0, status: document.getElementById('status') && document.getElementById('status').textContent})",
    returnByValue: true,
  });
  const s = r.result?.result?.value ? JSON.parse(r.result.result.value) : null;
  return s && s.maps > 0 && s.scans >= 5 && s.poses >= 15 && (!needLandmarks || s.landmarks >= 3) ? s : null;
});
// A draw after that check (the page redraws on each message), so the picture holds what was counted.
const drawn = async () =>
  Number((await call("Runtime.evaluate", { expression: "document.body.dataset.drawn", returnByValue: true })).result?.result?.value);
const drawnAtCheck = await drawn();
await until("a draw after the check", async () => (await drawn()) > drawnAtCheck);
const shot = await call("Page.captureScreenshot", { format: "png" });
writeFileSync(output, Buffer.from(shot.result.data, "base64"));
console.log(JSON.stringify({ output, ...state }));
cdp.close();
await stop(0);
