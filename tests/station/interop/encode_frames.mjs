// Encodes the station's uplink messages with node-mavlink's serializer, an independent MAVLink
// implementation, so that our own decoder can be checked against frames it did not write.
//
//   node encode_frames.mjs OUT.bin
//
// OUT.bin: the frames back to back (MAVLink v2, system 255 component 190, seq 0, 1, 2, ...).
// OUT.bin.json: per frame, in order, {name, msgid, seq, offset, length, fields}, the fields named
// as in the MAVLink XML, with float fields as the float32 value that went on the wire.
import { writeFileSync } from 'node:fs'
import { MavLinkProtocolV2, minimal, common } from 'node-mavlink'

const { MavType, MavAutopilot, MavState, MavModeFlag } = minimal
const { MavParamType, MavCmd, MavFrame, PositionTargetTypemask: TM } = common

// Setpoint of depth (z) and heading (yaw) only: every other position/velocity/acceleration term
// and the yaw rate ignored. = 0x09FB (bits 0, 1, 3-8, 11).
const DEPTH_YAW_ONLY = TM.X_IGNORE | TM.Y_IGNORE | TM.VX_IGNORE | TM.VY_IGNORE | TM.VZ_IGNORE |
  TM.AX_IGNORE | TM.AY_IGNORE | TM.AZ_IGNORE | TM.YAW_RATE_IGNORE

const TARGET = { target_system: 1, target_component: 1 }

// Every field is set: node-mavlink's constructors default enum fields to their *names* (strings),
// which its serializer silently writes as 0.
const FRAMES = [
  [minimal.Heartbeat, { custom_mode: 0, type: MavType.GCS, autopilot: MavAutopilot.INVALID,
    base_mode: 0, system_status: MavState.ACTIVE, mavlink_version: 3 }],
  [common.ParamSet, { ...TARGET, param_id: 'HV_KP', param_value: 420.0, param_type: MavParamType.REAL32 }],
  [common.ParamRequestRead, { ...TARGET, param_id: 'YAW_KI', param_index: -1 }],
  [common.ParamRequestList, { ...TARGET }],
  [common.CommandLong, { ...TARGET, command: MavCmd.COMPONENT_ARM_DISARM, confirmation: 0,
    param1: 1, param2: 0, param3: 0, param4: 0, param5: 0, param6: 0, param7: 0 }],
  [common.CommandLong, { ...TARGET, command: MavCmd.DO_SET_MODE, confirmation: 0,
    param1: 1, param2: 4, param3: 0, param4: 0, param5: 0, param6: 0, param7: 0 }],
  [common.ManualControl, { target: 1, x: 0, y: 0, z: 300, r: 200, buttons: 0 }],
  [common.SetPositionTargetLocalNed, { ...TARGET, time_boot_ms: 0, coordinate_frame: MavFrame.LOCAL_NED,
    type_mask: DEPTH_YAW_ONLY, x: 0, y: 0, z: 1.2, vx: 0, vy: 0, vz: 0, afx: 0, afy: 0, afz: 0,
    yaw: 0.3, yaw_rate: 0 }],
]

// Builds the message from MAVLink (XML) field names; returns it and the fields as sent.
function build(cls, fields) {
  const message = new cls()
  const sent = {}
  for (const [source, value] of Object.entries(fields)) {
    const field = cls.FIELDS.find(f => f.source === source)
    if (!field) throw new Error(`${cls.MSG_NAME} has no field ${source}`)
    message[field.name] = value
    sent[source] = field.type === 'float' ? Math.fround(value) : value
  }
  return { message, sent }
}

const out = process.argv[2]
if (!out) {
  console.error('usage: node encode_frames.mjs OUT.bin')
  process.exit(1)
}
const protocol = new MavLinkProtocolV2(255, 190)
const buffers = []
const index = []
let offset = 0
FRAMES.forEach(([cls, fields], seq) => {
  const { message, sent } = build(cls, fields)
  const frame = protocol.serialize(message, seq)
  index.push({ name: cls.MSG_NAME, msgid: cls.MSG_ID, seq, offset, length: frame.length, fields: sent })
  buffers.push(frame)
  offset += frame.length
})
writeFileSync(out, Buffer.concat(buffers))
writeFileSync(`${out}.json`, JSON.stringify(index, null, 2) + '\n')
