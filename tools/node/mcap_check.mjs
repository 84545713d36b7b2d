// Reads an MCAP file with the reference TypeScript reader (@mcap/core) twice, front to back
// (McapStreamReader: every record, chunk CRCs) and through its index (McapIndexedReader: summary,
// chunk indexes, message indexes), recomputes the data section and summary CRCs with @foxglove/crc,
// and prints what it found as JSON. Exit 1 with the reader's error on any problem.
//   node tools/node/mcap_check.mjs FILE
import { readFile } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { crc32 } from "@foxglove/crc";
import zstd from "@foxglove/wasm-zstd";
import lz4 from "@foxglove/wasm-lz4";

const file = process.argv[2];
if (!file) {
  console.error("usage: node mcap_check.mjs FILE");
  process.exit(2);
}
await zstd.isLoaded;
await lz4.isLoaded;
const decompressHandlers = {
  zstd: (data, size) => zstd.decompress(data, Number(size)),
  lz4: (data, size) => lz4(data, Number(size)),
};

try {
  const bytes = new Uint8Array(await readFile(file));
  const out = { file, records: {}, topics: {}, schemas: {}, compressions: [], crcs: {} };
  const stream = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let offset = 8; // after the leading magic
  let dataEndOffset = -1;
  let summaryStart = -1;
  const channels = new Map();
  for (let record; (record = stream.nextRecord()); ) {
    out.records[record.type] = (out.records[record.type] ?? 0) + 1;
    if (record.type === "Header") out.profile = record.profile;
    if (record.type === "Schema") out.schemas[record.name] = { encoding: record.encoding, text: new TextDecoder().decode(record.data) };
    if (record.type === "Channel") {
      channels.set(record.id, record);
      out.topics[record.topic] ??= { messages: 0, messageEncoding: record.messageEncoding, metadata: Object.fromEntries(record.metadata) };
    }
    if (record.type === "Chunk" && !out.compressions.includes(record.compression)) out.compressions.push(record.compression);
    if (record.type === "Message") out.topics[channels.get(record.channelId).topic].messages++;
    if (record.type === "DataEnd") out.crcs.dataSectionDeclared = record.dataSectionCrc;
    if (record.type === "Footer") {
      summaryStart = Number(record.summaryStart);
      out.crcs.summaryDeclared = record.summaryCrc;
    }
  }
  if (!stream.done()) throw new Error("the stream reader did not reach a valid footer and trailing magic");
  // The data end record sits just before the summary: opcode, length 4, crc.
  dataEndOffset = summaryStart - 13;
  if (bytes[dataEndOffset] !== 0x0f) throw new Error(`no data end record before summary_start ${summaryStart}`);
  out.crcs.dataSectionComputed = crc32(bytes.subarray(0, dataEndOffset));
  const footerOffset = bytes.length - 8 - 29;
  out.crcs.summaryComputed = crc32(bytes.subarray(summaryStart, footerOffset + 9 + 16));
  out.crcs.ok = out.crcs.dataSectionComputed === out.crcs.dataSectionDeclared && out.crcs.summaryComputed === out.crcs.summaryDeclared;

  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (at, size) => bytes.subarray(Number(at), Number(at + size)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  out.indexed = {
    chunkIndexes: indexed.chunkIndexes.length,
    statisticsMessages: Number(indexed.statistics?.messageCount ?? -1n),
    messages: 0,
  };
  let last = -1n;
  let ordered = true;
  for await (const m of indexed.readMessages({ validateCrcs: true })) {
    out.indexed.messages++;
    if (m.logTime < last) ordered = false;
    last = m.logTime;
  }
  out.indexed.logTimeOrdered = ordered;
  offset = 0;
  console.log(JSON.stringify(out, null, 1));
} catch (e) {
  console.error(`mcap_check: ${file}: ${e.message ?? e}`);
  process.exit(1);
}
