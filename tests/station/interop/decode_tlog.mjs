// Decodes a station telemetry log (.tlog) with node-mavlink, an independent MAVLink implementation,
// to show that the frames our own link library writes are accepted byte for byte.
//
//   node decode_tlog.mjs FILE.tlog
//
// A .tlog is a sequence of records: an 8-byte big-endian timestamp (microseconds since the UNIX
// epoch) followed by exactly one MAVLink frame. We walk the records ourselves (the frame length
// comes from its header) and hand each frame, alone, to node-mavlink's splitter, which checks the
// CRC with the CRC_EXTRA of mavlink-mappings, and to its parser; the payload is then deserialized
// into the dialect's message class. Prints a JSON summary; exits 1 on any CRC error, any frame
// node-mavlink does not parse, or a malformed file (a torn last record is skipped, and said).
import { readFileSync } from 'node:fs'
import { Readable } from 'node:stream'
import {
  MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV1, MavLinkProtocolV2,
  minimal, standard, common,
} from 'node-mavlink'

// The common dialect includes standard and minimal: HEARTBEAT lives in minimal.REGISTRY only.
const REGISTRY = { ...minimal.REGISTRY, ...standard.REGISTRY, ...common.REGISTRY }
// CRC_EXTRA per message id of exactly this dialect, so an id outside it counts as unparsed.
const MAGIC = Object.fromEntries(Object.entries(REGISTRY).map(([id, cls]) => [id, cls.MAGIC_NUMBER]))

const SIGNATURE_LENGTH = 13
const TIMESTAMP_LENGTH = 8

function fail(message) {
  console.error(`decode_tlog: ${message}`)
  process.exit(1)
}

// Splits the file into frames, checking the record structure; throws naming the byte offset. A
// last record cut short (a writer killed mid-record) is skipped and its bytes counted.
function records(data) {
  const frames = []
  let offset = 0
  while (offset < data.length) {
    const start = offset + TIMESTAMP_LENGTH
    if (start + 3 > data.length) return { frames, torn: data.length - offset }
    const stx = data[start]
    let length
    if (stx === MavLinkProtocolV2.START_BYTE) {
      const signed = (data[start + 2] & MavLinkProtocolV2.IFLAG_SIGNED) !== 0
      length = MavLinkProtocolV2.PAYLOAD_OFFSET + data[start + 1] + 2 + (signed ? SIGNATURE_LENGTH : 0)
    } else if (stx === MavLinkProtocolV1.START_BYTE) {
      length = MavLinkProtocolV1.PAYLOAD_OFFSET + data[start + 1] + 2
    } else {
      throw new Error(`bad STX 0x${stx.toString(16).padStart(2, '0')} at byte offset ${start}`)
    }
    if (start + length > data.length) return { frames, torn: data.length - offset }
    frames.push({ offset: start, frame: data.subarray(start, start + length) })
    offset = start + length
  }
  return { frames, torn: 0 }
}

// One frame through a fresh splitter and parser, so a bad frame cannot desynchronise the next.
async function parse(frame) {
  let crcError = false
  const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { crcError = true }, magicNumbers: MAGIC })
  const packets = []
  for await (const packet of Readable.from([frame]).pipe(splitter).pipe(new MavLinkPacketParser())) {
    packets.push(packet)
  }
  return { packets, crcError }
}

// A message's fields under their MAVLink (XML) names, as encode_frames.mjs writes them; 64-bit
// fields come back as BigInt, which JSON cannot hold.
const fields = (cls, message) => Object.fromEntries(cls.FIELDS.map(({ source, name }) => {
  const v = message[name]
  return [source, typeof v === 'bigint' ? (Number.isSafeInteger(Number(v)) ? Number(v) : v.toString()) : v]
}))

async function main() {
  const file = process.argv[2]
  if (!file) fail('usage: node decode_tlog.mjs FILE.tlog')
  let data
  try {
    data = readFileSync(file)
  } catch (e) {
    fail(`cannot read ${file}: ${e.message}`)
  }
  let frames, torn
  try {
    ({ frames, torn } = records(data))
  } catch (e) {
    fail(`${file}: ${e.message}`)
  }
  if (torn > 0) console.error(`${file}: the last record is torn (${torn} bytes at byte offset ${data.length - torn}): skipped`)

  const summary = { records: frames.length, torn_tail_bytes: torn, frames: 0, crc_errors: 0, unparsed: 0, by_name: {}, by_system: {}, samples: {} }
  const sampled = new Set(['PARAM_VALUE', 'COMMAND_ACK', 'SERVO_OUTPUT_RAW'])
  for (const { offset, frame } of frames) {
    const { packets, crcError } = await parse(frame)
    const msgid = frame[0] === MavLinkProtocolV2.START_BYTE ? frame.readUIntLE(7, 3) : frame[5]
    if (crcError) {
      summary.crc_errors++
      console.error(`CRC error: msgid ${msgid} at byte offset ${offset}: ${frame.toString('hex')}`)
      continue
    }
    // The splitter must hand back exactly the frame we gave it, as one packet.
    const packet = packets.length === 1 && packets[0].buffer.equals(frame) ? packets[0] : null
    const cls = packet && REGISTRY[packet.header.msgid]
    let message
    try {
      message = cls && packet.protocol.data(packet.payload, cls)
    } catch (e) {
      console.error(`cannot deserialize msgid ${msgid} at byte offset ${offset}: ${e.message}`)
    }
    if (!message) {
      summary.unparsed++
      console.error(`unparsed: msgid ${msgid} at byte offset ${offset}: ${frame.toString('hex')}`)
      continue
    }
    summary.frames++
    const name = cls.MSG_NAME
    summary.by_name[name] = (summary.by_name[name] ?? 0) + 1
    summary.by_system[packet.header.sysid] = (summary.by_system[packet.header.sysid] ?? 0) + 1
    if (sampled.has(name) && !(name in summary.samples)) summary.samples[name] = fields(cls, message)
  }
  console.log(JSON.stringify(summary, null, 2))
  process.exit(summary.crc_errors > 0 || summary.unparsed > 0 ? 1 : 0)
}

main().catch(e => fail(e.stack))
