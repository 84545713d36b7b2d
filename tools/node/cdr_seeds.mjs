// Writes fuzz seeds for tests/fuzz's cdr_walker target from a recording: for each channel, the first
// message of at most MAX bytes as "<schema name>\n<CDR bytes>" in OUT_DIR/<topic>.bin.
//   node tools/node/cdr_seeds.mjs FILE.mcap OUT_DIR [MAX=16384]
import { readFile, writeFile, mkdir } from "node:fs/promises";
import { McapStreamReader } from "@mcap/core";
import zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

const [file, outDir, maxArg] = process.argv.slice(2);
if (!file || !outDir) {
  console.error("usage: node cdr_seeds.mjs FILE.mcap OUT_DIR [MAX]");
  process.exit(2);
}
const max = Number(maxArg ?? 16384);
await zstd.isLoaded;
await lz4.isLoaded;
const stream = new McapStreamReader({
  decompressHandlers: {
    zstd: (data, size) => zstd.decompress(data, Number(size)),
    lz4: (data, size) => lz4(data, Number(size)),
  },
});
stream.append(new Uint8Array(await readFile(file)));
const schemas = new Map();
const channels = new Map();
const written = new Set();
await mkdir(outDir, { recursive: true });
for (let record; (record = stream.nextRecord()); ) {
  if (record.type === "Schema") schemas.set(record.id, record.name);
  if (record.type === "Channel") channels.set(record.id, record);
  if (record.type !== "Message" || record.data.length > max) continue;
  const channel = channels.get(record.channelId);
  if (!channel || written.has(channel.topic)) continue;
  written.add(channel.topic);
  const name = schemas.get(channel.schemaId);
  const seed = Buffer.concat([Buffer.from(name + "\n"), Buffer.from(record.data)]);
  const out = `${outDir}/${channel.topic.replace(/^\//, "").replace(/\//g, "_")}.bin`;
  await writeFile(out, seed);
  console.log(`${out}: ${name}, ${record.data.length} bytes`);
}
