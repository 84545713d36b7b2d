// Rewrites an MCAP file with the reference TypeScript writer (@mcap/core McapWriter): the same
// schemas, channels and messages in a layout of that writer's choosing, so ddslam's reader is
// checked against files it did not write.
//   node tools/node/mcap_rewrite.mjs IN OUT [--compression zstd|none] [--unchunked] [--no-index]
//                                    [--topics /a,/b] [--max-per-topic N]
// --topics keeps only those channels and --max-per-topic the first N messages of each (small files,
// e.g. the fuzz seeds of tests/fuzz/corpus/rosbag).
import { readFile, writeFile } from "node:fs/promises";
import { McapStreamReader, McapWriter } from "@mcap/core";
import zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

const [input, output, ...flags] = process.argv.slice(2);
if (!input || !output) {
  console.error("usage: node mcap_rewrite.mjs IN OUT [--compression zstd|none] [--unchunked] [--no-index] [--topics /a,/b] [--max-per-topic N]");
  process.exit(2);
}
const flag = (name) => flags.includes(name);
const compressionAt = flags.indexOf("--compression");
const compression = compressionAt >= 0 ? flags[compressionAt + 1] : "zstd";
const topicsAt = flags.indexOf("--topics");
const keptTopics = topicsAt >= 0 ? new Set(flags[topicsAt + 1].split(",")) : undefined;
const maxAt = flags.indexOf("--max-per-topic");
const maxPerTopic = maxAt >= 0 ? Number(flags[maxAt + 1]) : Infinity;
const perTopic = new Map();
await zstd.isLoaded;
await lz4.isLoaded;

const reader = new McapStreamReader({
  decompressHandlers: { zstd: (d, n) => zstd.decompress(d, Number(n)), lz4: (d, n) => lz4(d, Number(n)) },
});
reader.append(new Uint8Array(await readFile(input)));
// The output as a list of the writer's pieces (appending to one growing buffer would copy it each time).
const pieces = [];
let written = 0n;
const sink = {
  position: () => written,
  write: async (data) => {
    pieces.push(data.slice());
    written += BigInt(data.byteLength);
  },
};
const indexed = !flag("--no-index");
const writer = new McapWriter({
  writable: sink,
  useChunks: !flag("--unchunked"),
  useChunkIndex: indexed,
  useMessageIndex: indexed,
  useStatistics: indexed,
  useSummaryOffsets: indexed,
  repeatSchemas: indexed,
  repeatChannels: indexed,
  chunkSize: 64 * 1024,
  compressChunk:
    compression === "zstd" ? (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) }) : undefined,
});
let header;
const schemaIds = new Map();
const channelIds = new Map();
let messages = 0;
for (let record; (record = reader.nextRecord()); ) {
  if (record.type === "Header") {
    header = record;
    await writer.start({ profile: record.profile, library: "mcap_rewrite.mjs" });
  } else if (record.type === "Schema" && !schemaIds.has(record.id)) {
    schemaIds.set(record.id, await writer.registerSchema({ name: record.name, encoding: record.encoding, data: record.data }));
  } else if (record.type === "Channel" && !channelIds.has(record.id) && (!keptTopics || keptTopics.has(record.topic))) {
    channelIds.set(
      record.id,
      await writer.registerChannel({
        topic: record.topic,
        schemaId: schemaIds.get(record.schemaId) ?? 0,
        messageEncoding: record.messageEncoding,
        metadata: record.metadata,
      }),
    );
  } else if (record.type === "Message" && channelIds.has(record.channelId)) {
    const count = perTopic.get(record.channelId) ?? 0;
    if (count >= maxPerTopic) continue;
    perTopic.set(record.channelId, count + 1);
    await writer.addMessage({ ...record, channelId: channelIds.get(record.channelId) });
    messages++;
  }
}
if (!header) throw new Error(`${input}: no header`);
await writer.end();
await writeFile(output, Buffer.concat(pieces));
console.log(JSON.stringify({ output, messages, compression, chunked: !flag("--unchunked"), indexed }));
