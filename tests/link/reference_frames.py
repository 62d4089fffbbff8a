#!/usr/bin/env python3
"""Reference MAVLink v2 frames for link_tests, computed from the protocol specification alone.

Independent of the C++ encoder: field lists are transcribed from common.xml (already in wire
order: base fields sorted by type size, largest first, extensions last in XML order), CRC_EXTRA is
recomputed from those lists with the generator's algorithm, and each frame is built, truncated
and checksummed here. The output is reference_frames.hpp:

    python3 tests/link/reference_frames.py > tests/link/reference_frames.hpp
"""
import struct

SIZES = {"uint8_t": 1, "int8_t": 1, "char": 1, "uint16_t": 2, "int16_t": 2,
         "uint32_t": 4, "int32_t": 4, "float": 4}
PACK = {"uint8_t": "<B", "int8_t": "<b", "uint16_t": "<H", "int16_t": "<h",
        "uint32_t": "<I", "int32_t": "<i", "float": "<f"}

# (name, id, published CRC_EXTRA, [(type, name, array_length, extension)]) in wire order.
MESSAGES = [
    ("HEARTBEAT", 0, 50, [("uint32_t", "custom_mode", 0, False), ("uint8_t", "type", 0, False),
                          ("uint8_t", "autopilot", 0, False), ("uint8_t", "base_mode", 0, False),
                          ("uint8_t", "system_status", 0, False), ("uint8_t", "mavlink_version", 0, False)]),
    ("PARAM_REQUEST_READ", 20, 214, [("int16_t", "param_index", 0, False), ("uint8_t", "target_system", 0, False),
                                     ("uint8_t", "target_component", 0, False), ("char", "param_id", 16, False)]),
    ("PARAM_REQUEST_LIST", 21, 159, [("uint8_t", "target_system", 0, False), ("uint8_t", "target_component", 0, False)]),
    ("PARAM_VALUE", 22, 220, [("float", "param_value", 0, False), ("uint16_t", "param_count", 0, False),
                              ("uint16_t", "param_index", 0, False), ("char", "param_id", 16, False),
                              ("uint8_t", "param_type", 0, False)]),
    ("PARAM_SET", 23, 168, [("float", "param_value", 0, False), ("uint8_t", "target_system", 0, False),
                            ("uint8_t", "target_component", 0, False), ("char", "param_id", 16, False),
                            ("uint8_t", "param_type", 0, False)]),
    ("SCALED_PRESSURE", 29, 115, [("uint32_t", "time_boot_ms", 0, False), ("float", "press_abs", 0, False),
                                  ("float", "press_diff", 0, False), ("int16_t", "temperature", 0, False),
                                  ("int16_t", "temperature_press_diff", 0, True)]),
    ("ATTITUDE", 30, 39, [("uint32_t", "time_boot_ms", 0, False)] +
     [("float", n, 0, False) for n in ("roll", "pitch", "yaw", "rollspeed", "pitchspeed", "yawspeed")]),
    ("LOCAL_POSITION_NED", 32, 185, [("uint32_t", "time_boot_ms", 0, False)] +
     [("float", n, 0, False) for n in ("x", "y", "z", "vx", "vy", "vz")]),
    ("SERVO_OUTPUT_RAW", 36, 222, [("uint32_t", "time_usec", 0, False)] +
     [("uint16_t", "servo%d_raw" % i, 0, False) for i in range(1, 9)] + [("uint8_t", "port", 0, False)] +
     [("uint16_t", "servo%d_raw" % i, 0, True) for i in range(9, 17)]),
    ("MANUAL_CONTROL", 69, 243, [("int16_t", n, 0, False) for n in ("x", "y", "z", "r")] +
     [("uint16_t", "buttons", 0, False), ("uint8_t", "target", 0, False),
      ("uint16_t", "buttons2", 0, True), ("uint8_t", "enabled_extensions", 0, True), ("int16_t", "s", 0, True),
      ("int16_t", "t", 0, True)] + [("int16_t", "aux%d" % i, 0, True) for i in range(1, 7)]),
    ("COMMAND_LONG", 76, 152, [("float", "param%d" % i, 0, False) for i in range(1, 8)] +
     [("uint16_t", "command", 0, False), ("uint8_t", "target_system", 0, False),
      ("uint8_t", "target_component", 0, False), ("uint8_t", "confirmation", 0, False)]),
    ("COMMAND_ACK", 77, 143, [("uint16_t", "command", 0, False), ("uint8_t", "result", 0, False),
                              ("uint8_t", "progress", 0, True), ("int32_t", "result_param2", 0, True),
                              ("uint8_t", "target_system", 0, True), ("uint8_t", "target_component", 0, True)]),
    ("SET_POSITION_TARGET_LOCAL_NED", 84, 143, [("uint32_t", "time_boot_ms", 0, False)] +
     [("float", n, 0, False) for n in ("x", "y", "z", "vx", "vy", "vz", "afx", "afy", "afz", "yaw", "yaw_rate")] +
     [("uint16_t", "type_mask", 0, False), ("uint8_t", "target_system", 0, False),
      ("uint8_t", "target_component", 0, False), ("uint8_t", "coordinate_frame", 0, False)]),
    ("NAMED_VALUE_FLOAT", 251, 170, [("uint32_t", "time_boot_ms", 0, False), ("float", "value", 0, False),
                                     ("char", "name", 10, False)]),
    ("STATUSTEXT", 253, 83, [("uint8_t", "severity", 0, False), ("char", "text", 50, False),
                             ("uint16_t", "id", 0, True), ("uint8_t", "chunk_seq", 0, True)]),
]


def crc_accumulate(data, crc=0xFFFF):
    for b in data:
        tmp = b ^ (crc & 0xFF)
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


def crc_extra(name, fields):
    # The generator hashes the name and the base fields (type, name, array length) in wire order.
    crc = crc_accumulate((name + " ").encode())
    for ftype, fname, n, ext in fields:
        if ext:
            break
        crc = crc_accumulate((ftype + " ").encode(), crc)
        crc = crc_accumulate((fname + " ").encode(), crc)
        if n:
            crc = crc_accumulate([n], crc)
    return (crc & 0xFF) ^ (crc >> 8)


def payload(fields, values):
    out = b""
    for ftype, fname, n, _ in fields:
        v = values.get(fname, "" if ftype == "char" else 0)
        if ftype == "char":
            out += v.encode().ljust(n, b"\0")[:n]
        else:
            out += struct.pack(PACK[ftype], v)
    return out


def frame(msg, values, seq, sysid=1, compid=1, incompat=0):
    name, msgid, extra, fields = msg
    p = payload(fields, values)
    n = len(p)
    while n > 1 and p[n - 1] == 0:  # v2 truncation keeps at least one byte
        n -= 1
    body = bytes([n, incompat, 0, seq, sysid, compid]) + struct.pack("<I", msgid)[:3] + p[:n]
    crc = crc_accumulate(bytes([extra]), crc_accumulate(body))
    return bytes([0xFD]) + body + struct.pack("<H", crc)


VALUES = {
    "HEARTBEAT": dict(custom_mode=3, type=12, autopilot=0, base_mode=129, system_status=4, mavlink_version=3),
    "PARAM_REQUEST_READ": dict(target_system=1, target_component=1, param_id="DEPTH_KP", param_index=-1),
    "PARAM_REQUEST_LIST": dict(target_system=1, target_component=1),
    "PARAM_VALUE": dict(param_id="HEAVE_KI_LONGNAM", param_value=104.5, param_type=9, param_count=12, param_index=3),
    "PARAM_SET": dict(target_system=1, target_component=1, param_id="YAW_KP", param_value=270.0, param_type=9),
    "SCALED_PRESSURE": dict(time_boot_ms=123456, press_abs=1113.25, press_diff=-0.5, temperature=1875,
                            temperature_press_diff=-12),
    "ATTITUDE": dict(time_boot_ms=1000, roll=0.01, pitch=-0.02, yaw=1.5707964, rollspeed=0.001, pitchspeed=-0.002,
                     yawspeed=0.25),
    "LOCAL_POSITION_NED": dict(time_boot_ms=2000, z=1.25, vz=-0.1),
    "SERVO_OUTPUT_RAW": dict(time_usec=5000000, servo1_raw=1500, servo2_raw=1600, servo3_raw=1400, port=0),
    "MANUAL_CONTROL": dict(target=1, x=500, y=-200, z=700, r=-1000, buttons=3),
    "COMMAND_LONG": dict(target_system=1, target_component=1, command=400, confirmation=0, param1=1.0, param2=2.5,
                         param3=-3.0, param7=7.0),
    "COMMAND_ACK": dict(command=400, result=0, target_system=255, target_component=190),
    "SET_POSITION_TARGET_LOCAL_NED": dict(time_boot_ms=3000, target_system=1, target_component=1, coordinate_frame=1,
                                          type_mask=0x9FB, z=2.0, yaw=0.785398),
    "NAMED_VALUE_FLOAT": dict(time_boot_ms=4000, name="depth_err", value=-0.125),
    "STATUSTEXT": dict(severity=6, text="microrov: armed"),
}


def cxx(name, data):
    hexes = ", ".join("0x%02X" % b for b in data)
    lines, line = [], "   "
    for h in hexes.split(" "):
        if len(line) + len(h) + 1 > 100:
            lines.append(line)
            line = "   "
        line += " " + h
    lines.append(line)
    return "constexpr uint8_t %s[] = {\n%s};" % (name, "\n".join(lines))


def main():
    print("// Generated by tests/link/reference_frames.py (MAVLink v2 implemented from the specification,")
    print("// independently of the library); the unsigned frames are byte-identical to node-mavlink 2.3.0's")
    print("// MavLinkProtocolV2.serialize for the same field values. Values: see VALUES in the script.")
    print("#ifndef MICROROV_TESTS_LINK_REFERENCE_FRAMES_HPP")
    print("#define MICROROV_TESTS_LINK_REFERENCE_FRAMES_HPP")
    print()
    print("#include <cstdint>")
    print()
    print("namespace reference {")
    print()
    for name, msgid, extra, fields in MESSAGES:
        computed = crc_extra(name, fields)
        assert computed == extra, "%s: CRC_EXTRA %d computed, %d published" % (name, computed, extra)
        base = sum(SIZES[t] * (n or 1) for t, _, n, e in fields if not e)
        full = sum(SIZES[t] * (n or 1) for t, _, n, e in fields)
        print("// %s: id %d, CRC_EXTRA %d (recomputed from the field list), length %d base / %d full"
              % (name, msgid, extra, base, full))
    print()
    for seq, msg in enumerate(MESSAGES):
        print(cxx("k" + "".join(w.capitalize() for w in msg[0].split("_")), frame(msg, VALUES[msg[0]], seq)))
    # Signed: incompat flag 0x01 is covered by the CRC; 13 signature bytes (link id, 48-bit timestamp,
    # 48-bit signature) follow it. Receivers that skip the signature must not take the 0xFD and the
    # header-like bytes in it for a frame.
    signature = bytes([1, 0xFD, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x03, 0x00])
    print("// HEARTBEAT as above, seq 7, signed; the signature holds a fake header.")
    print(cxx("kSignedHeartbeat", frame(MESSAGES[0], VALUES["HEARTBEAT"], 7, incompat=1) + signature))
    print()
    print("}  // namespace reference")
    print()
    print("#endif")


if __name__ == "__main__":
    main()
