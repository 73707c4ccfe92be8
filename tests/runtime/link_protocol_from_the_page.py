#!/usr/bin/env python3
"""An implementation of docs/link-protocol.md written from the page alone (Python's standard
library, no wheeltwin code): every example frame must carry a valid HMAC-SHA512-256 tag under
the page's key, parse by the page's layout, and hold the values the page's prose states.
Exit 0 when all hold, 1 otherwise, 77 when the page cannot be read."""
import hashlib
import hmac
import re
import struct
import sys

page_path = sys.argv[1]
try:
    page = open(page_path, encoding="utf-8").read()
except OSError as e:
    print(f"{page_path}: {e}")
    sys.exit(77)

KEY = bytes(range(32))
MAIN, SUB = 0x0123456789ABCDEF, 0xFEDCBA9876543210
HOST, MAIN_HOST = 0x1122334455667788, 0x8877665544332211
NONCE = 0x0F1E2D3C4B5A6978
SENSORS = (1.25, -0.5, 2.0, 2.0, 0.1, 0.0, 9.81, 0.0, 0.0, 0.0, 0.0, 0.0, 0.5,
           6.0, 6.0, 1.5, 6.0, 31.5, 30.0, 0.0, 0.0, 0, 1)
# name: (type, session, seq, send_time_ns, payload format, payload values), from the prose
EXPECTED = {
    "sensors_unbound": (5, SUB, 1, 1_000_000_000, "<21dBB", SENSORS),
    "hello": (1, MAIN, 1, 5_000_000_000, "<QQ", (NONCE, MAIN)),
    "hello_ack": (2, SUB, 2, 1_000_400_000, "<QQ", (NONCE, SUB)),
    "sensors": (5, SUB, 3, 1_005_000_000, "<21dBB", SENSORS),
    "actuation": (6, MAIN, 2, 5_005_000_000, "<2dB", (47.5, 47.5, 1)),
    "command": (3, HOST, 7, 2_000_000_000, "<2d", (0.25, 0.1)),
    "telemetry": (4, MAIN_HOST, 9, 5_010_000_000, "<5dIIiId",
                  (12.5, 47.5, 47.5, 0.25, 0.0, 0, 1, 0, 1, 0.25)),
    "reference": (7, HOST, 8, 2_005_000_000, "<BBBBId3d16d",
                  (1, 2, 0, 0, 3, 1.0, 0.0, 0.0, 0.0,
                   1.25, 0.5, 0.0, 0.0, 0.5, 0.25, 0.0, 0.5,
                   1.255, 0.5025, 0.0, 0.00125, 0.5, 0.2525, 0.0, 0.5)),
}

frames = {}
for m in re.finditer(r"<!-- example-frame: (\w+) -->\n```text\n(.*?)```", page, re.S):
    data = bytearray()
    for line in m.group(2).splitlines():
        data += bytes(int(b, 16) for b in line.split(":", 1)[1].split())
    frames[m.group(1)] = bytes(data)

failures = []
for name, (typ, session, seq, t_ns, fmt, values) in EXPECTED.items():
    frame = frames.get(name)
    if frame is None:
        failures.append(f"{name}: no example frame on the page")
        continue
    body, tag = frame[:-32], frame[-32:]
    if hmac.new(KEY, body, hashlib.sha512).digest()[:32] != tag:
        failures.append(f"{name}: the tag is not HMAC-SHA-512 truncated to 32 bytes")
    version, ftype, key_id, n, reserved, fsession, fseq, ft = struct.unpack("<BBHHHQQq", body[:32])
    got = (version, ftype, key_id, n, reserved, fsession, fseq, ft)
    want = (1, typ, 1, struct.calcsize(fmt), 0, session, seq, t_ns)
    if got != want or len(body) != 32 + n:
        failures.append(f"{name}: header {got}, the page says {want}")
    elif struct.unpack(fmt, body[32:]) != values:
        failures.append(f"{name}: payload {struct.unpack(fmt, body[32:])}, the page says {values}")
for name in frames.keys() - EXPECTED.keys():
    failures.append(f"{name}: an example frame this check does not know")

for f in failures:
    print(f"{page_path}: {f}")
failed = {f.split(":", 1)[0] for f in failures}
print(f"{len(EXPECTED.keys() - failed)} of {len(EXPECTED)} example frames agree with the page")
sys.exit(1 if failures else 0)
