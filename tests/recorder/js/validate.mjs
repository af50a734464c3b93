// Reads an MCAP recording the way Foxglove does and fails on anything it cannot read:
//   node validate.mjs FILE.mcap [--expect-topic TOPIC]... [--min-messages N] [--sample TOPIC]
// - @mcap/core McapIndexedReader: footer, summary and its CRC, Data End; every message read
//   through the chunk indexes; the Statistics record checked against what was read.
// - @mcap/core McapStreamReader (CRCs on): the file from start to end, record by record.
// - every message decoded against its channel's embedded schema with @foxglove/omgidl-parser
//   and @foxglove/omgidl-serialization, as Foxglove decodes cdr + omgidl.
//   --foreign-xcdr2 TOPIC: a topic of another application whose types are @appendable or
//   @mutable with sequences of structs or strings: Cyclone sends them in XCDR2, whose length
//   headers before such sequences @foxglove/omgidl-serialization 1.0.3 does not read (it reads
//   the fleet's own topics, @final and XCDR1, as published). Its messages must fail to decode
//   with the library as published and decode whole with that one rule added, so the recording
//   is shown to hold what the application sent; they are counted as `foreignXcdr2`.
// Prints a JSON summary on stdout; exit 0 if all is well, 1 otherwise (reasons on stderr).
import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { CdrReader, EncapsulationKind } from "@foxglove/cdr";
import { readFileSync } from "node:fs";

// The XCDR2 rule @foxglove/omgidl-serialization 1.0.3 (the newest on npm) lacks: a DHEADER before
// a sequence or array of non-primitive elements (structs, strings), DDS-XTypes 1.3, 7.4.3.5.3.
// Used only for --foreign-xcdr2 topics; every other message is decoded by the library as
// published. (The RTPS_* kinds are the identifiers DDS puts in its encapsulation header.)
const XCDR2_KINDS = new Set([
  EncapsulationKind.CDR2_BE, EncapsulationKind.CDR2_LE,
  EncapsulationKind.DELIMITED_CDR2_BE, EncapsulationKind.DELIMITED_CDR2_LE,
  EncapsulationKind.PL_CDR2_BE, EncapsulationKind.PL_CDR2_LE,
  EncapsulationKind.RTPS_CDR2_BE, EncapsulationKind.RTPS_CDR2_LE,
  EncapsulationKind.RTPS_DELIMITED_CDR2_BE, EncapsulationKind.RTPS_DELIMITED_CDR2_LE,
  EncapsulationKind.RTPS_PL_CDR2_BE, EncapsulationKind.RTPS_PL_CDR2_LE,
]);
class Xcdr2CollectionReader extends MessageReader {
  readMemberFieldValue(field, reader, emHeaderOptions, childOptions) {
    if (field.isArray === true && (field.isComplex === true || field.type === "string") &&
        XCDR2_KINDS.has(reader.kind) && !emHeaderOptions.readMemberHeader) {
      reader.dHeader();
    }
    return super.readMemberFieldValue(field, reader, emHeaderOptions, childOptions);
  }
}
// Decodes one message and checks that it used every byte (up to the final alignment padding).
function decodeWhole(messageReader, data) {
  const reader = new CdrReader(data);
  const value = messageReader.readAggregatedType(messageReader.rootDefinition, reader, {
    usesDelimiterHeader: reader.usesDelimiterHeader,
    usesMemberHeader: reader.usesMemberHeader,
  });
  const left = reader.byteLength - reader.decodedBytes;
  if (left < 0 || left > 3) throw new Error(`${left} bytes left after decoding`);
  return value;
}
const args = process.argv.slice(2);
const file = args[0];
const expectTopics = [];
const foreignXcdr2 = new Set();
let minMessages = 1;
let sampleTopic;
for (let i = 1; i < args.length; ++i) {
  if (args[i] === "--expect-topic") expectTopics.push(args[++i]);
  else if (args[i] === "--min-messages") minMessages = Number(args[++i]);
  else if (args[i] === "--sample") sampleTopic = args[++i];
  else if (args[i] === "--foreign-xcdr2") foreignXcdr2.add(args[++i]);
  else {
    console.error(`validate.mjs: unknown argument ${args[i]}`);
    process.exit(2);
  }
}

const problems = [];
const fail = (what) => problems.push(what);
const bytes = readFileSync(file);
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
};

// Indexed reading.
const reader = await McapIndexedReader.Initialize({ readable });
const stats = reader.statistics;
if (!stats) fail("no Statistics record in the summary");
const perChannel = new Map();
let count = 0;
let minLog, maxLog;
const byChannel = new Map();
for await (const m of reader.readMessages()) {
  ++count;
  perChannel.set(m.channelId, (perChannel.get(m.channelId) ?? 0n) + 1n);
  if (minLog === undefined || m.logTime < minLog) minLog = m.logTime;
  if (maxLog === undefined || m.logTime > maxLog) maxLog = m.logTime;
  if (!byChannel.has(m.channelId)) byChannel.set(m.channelId, []);
  byChannel.get(m.channelId).push(m);
}
if (stats) {
  if (stats.messageCount !== BigInt(count))
    fail(`Statistics.messageCount ${stats.messageCount} but ${count} messages read`);
  if (stats.channelCount !== reader.channelsById.size)
    fail(`Statistics.channelCount ${stats.channelCount} but ${reader.channelsById.size} channels`);
  if (stats.schemaCount !== reader.schemasById.size)
    fail(`Statistics.schemaCount ${stats.schemaCount} but ${reader.schemasById.size} schemas`);
  if (stats.chunkCount !== reader.chunkIndexes.length)
    fail(`Statistics.chunkCount ${stats.chunkCount} but ${reader.chunkIndexes.length} chunk indexes`);
  if (stats.metadataCount !== reader.metadataIndexes.length)
    fail(`Statistics.metadataCount ${stats.metadataCount} but ${reader.metadataIndexes.length} indexes`);
  if (stats.attachmentCount !== reader.attachmentIndexes.length)
    fail(`Statistics.attachmentCount ${stats.attachmentCount} but ${reader.attachmentIndexes.length} indexes`);
  if (count > 0 && (stats.messageStartTime !== minLog || stats.messageEndTime !== maxLog))
    fail(`Statistics time range ${stats.messageStartTime}..${stats.messageEndTime} but messages span ${minLog}..${maxLog}`);
  for (const [id, n] of perChannel)
    if (stats.channelMessageCounts.get(id) !== n)
      fail(`Statistics: channel ${id} has ${stats.channelMessageCounts.get(id)} messages, ${n} read`);
}

// Streamed reading, CRCs checked.
const stream = new McapStreamReader({ validateCrcs: true });
stream.append(bytes);
const records = {};
let streamed = 0;
let lastLog = -1n;
let ordered = true;
for (let rec; (rec = stream.nextRecord()); ) {
  records[rec.type] = (records[rec.type] ?? 0) + 1;
  if (rec.type === "Message") {
    ++streamed;
    if (rec.logTime < lastLog) ordered = false;
    lastLog = rec.logTime;
  }
}
if (!stream.done()) fail("the stream reader did not reach the end of the file");
if (streamed !== count) fail(`stream reader saw ${streamed} messages, indexed reader ${count}`);

// Decoding against the embedded schemas.
const topics = {};
let decoded = 0, foreignDecoded = 0, schemaless = 0;
let sample;
const toJson = (v) => JSON.stringify(v, (k, x) => (typeof x === "bigint" ? x.toString() : x instanceof Uint8Array ? `<${x.length} bytes>` : x));
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  const t = (topics[channel.topic] ??= { messages: 0, decoded: 0, foreignXcdr2: 0, type: schema?.name ?? "", channels: 0 });
  t.channels++;
  const msgs = byChannel.get(id) ?? [];
  t.messages += msgs.length;
  if (channel.messageEncoding !== "cdr") fail(`channel ${id} (${channel.topic}): encoding ${channel.messageEncoding}`);
  if (!schema || schema.encoding !== "omgidl") {
    // Recorded without a schema (the recorder says why in its metadata): nothing to decode with.
    t.schemaless = msgs.length;
    schemaless += msgs.length;
    continue;
  }
  let plain, withRule;
  try {
    const definitions = parseIDL(new TextDecoder().decode(schema.data));
    plain = new MessageReader(schema.name, definitions);
    withRule = new Xcdr2CollectionReader(schema.name, definitions);
  } catch (e) {
    fail(`schema ${schema.name}: ${e.message}`);
    continue;
  }
  const foreign = foreignXcdr2.has(channel.topic);
  for (const m of msgs) {
    try {
      let value;
      if (foreign) {
        let published = true;
        try {
          decodeWhole(plain, m.data);
        } catch {
          published = false;
        }
        if (published) throw new Error("decodes as published: not a --foreign-xcdr2 topic");
        value = decodeWhole(withRule, m.data);
        ++t.foreignXcdr2;
        ++foreignDecoded;
      } else {
        value = decodeWhole(plain, m.data);
      }
      ++t.decoded;
      ++decoded;
      if (sampleTopic === channel.topic && sample === undefined) sample = JSON.parse(toJson(value));
    } catch (e) {
      fail(`channel ${id} (${channel.topic}) message ${m.sequence}: ${e.message}`);
      if (problems.length > 20) break;
    }
  }
}
for (const topic of expectTopics)
  if (!topics[topic] || topics[topic].messages === 0) fail(`no messages on ${topic}`);
if (count < minMessages) fail(`${count} messages, fewer than ${minMessages}`);

const metadata = [];
for await (const m of reader.readMetadata()) metadata.push(m.name);
console.log(toJson({ file, messages: count, decoded, foreignXcdr2: foreignDecoded, schemaless, chunks: reader.chunkIndexes.length, ordered, records, topics, metadata: [...new Set(metadata)], sample, library: reader.header.library }));
for (const p of problems) console.error(`validate.mjs: ${file}: ${p}`);
process.exit(problems.length ? 1 : 0);
