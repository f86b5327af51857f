#!/usr/bin/env python3
"""Writes the seed corpus of net_decoders_fuzz (corpus/), from the formats as documented in
engine/net (no recorded data is copied). Run it again only to change the seeds."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus")


def i32(v):
    return struct.pack("<i", v)


def s(x):
    b = x.encode()
    return i32(len(b)) + b


def bottle(items, homogeneous=None):
    """items: list of (tag, raw bytes)"""
    if homogeneous is not None:
        return i32(256 | homogeneous) + i32(len(items)) + b"".join(raw for _, raw in items)
    return i32(256) + i32(len(items)) + b"".join(i32(t) + raw for t, raw in items)


def doubles(vals):
    return b"".join(struct.pack("<d", v) for v in vals)


def message(blocks):
    head = b"YA" + i32(10) + b"RP" + bytes([len(blocks), 1]) + b"\xff" * 8
    return head + b"".join(i32(len(b)) for b in blocks) + i32(0) + b"".join(blocks)


def command(key=None, text=None):
    if text is None:
        return i32(0) + b"~" + key.encode() + b"\x00\x01"
    t = text.encode() + b"\x00"
    return i32(len(t)) + b"~\x00\x00\x01" + t


seeds = {}
# decoder 0: binary Bottles
seeds["bottle_empty"] = b"\x00" + bottle([])
seeds["bottle_ints"] = b"\x00" + bottle([(1, i32(1)), (1, i32(-2))], homogeneous=1)
seeds["bottle_mixed"] = b"\x00" + bottle([(4, s("hello")), (10, doubles([2.5])), (9, b"ok\x00\x00"),
                                          (17, struct.pack("<q", 5000000000)), (128, struct.pack("<f", 1.5)),
                                          (12, i32(3) + b"\x00\x01\xff"), (32, b"\x07"), (64, b"\x01\x02")])
seeds["bottle_nested"] = b"\x00" + bottle([(256 | 1, i32(2) + i32(1) + i32(2)),
                                           (256, i32(2) + i32(4) + s("deep") + i32(256) + i32(0))])
seeds["bottle_dict"] = b"\x00" + bottle([(0x300, bottle([(256, i32(2) + i32(4) + s("a") + i32(1) + i32(1))])),
                                         (1, i32(2))])
seeds["bottle_tag20"] = b"\x00" + bottle([(20, doubles([1.5]))])
seeds["bottle_vector"] = b"\x00" + i32(256 | 10) + i32(3) + doubles([1.0, -2.5, 0.125])
seeds["bottle_skin"] = b"\x00" + i32(256 | 10) + i32(384) + doubles([i * 0.25 for i in range(384)])
# decoders 1 and 2: streams (first byte after the selector = chunk size)
header_tcp = b"YA" + i32(7777 + 131) + b"RP" + i32(8) + b"/writer\x00"
header_fast = b"YA" + i32(7777 + 3) + b"RP" + i32(6) + b"/skin\x00"
vec = i32(256 | 10) + i32(4) + doubles([3, 3.25, 3.5, 3.75])
seeds["stream_writer"] = b"\x01\x07" + header_tcp + message([command("D"), bottle([(1, i32(1))], 1)]) + \
    message([command(text="q")])
seeds["stream_vector"] = b"\x01\x03" + header_fast + message([command(text="D 3 1797090462.36413"), vec[:8], vec[8:]])
seeds["stream_reverse"] = b"\x01\x01" + header_fast + message([command("r")])
seeds["stream_request"] = b"\x01\x05" + header_tcp + message([command("d"), bottle([(9, b"get\x00"), (9, b"axes")], 9)])
seeds["stream_reply"] = b"\x02\x04" + b"YA" + i32(10002) + b"RP" + message([command("d"), bottle([])]) + \
    bottle([(9, b"ok\x00\x00")], 9) + b"YA" + i32(0) + b"RP"
seeds["stream_text_reply"] = b"\x02\x09" + b"YA" + i32(10000) + b"RP" + message([command("d"), bottle([])]) + \
    b"registration name /x ip 127.0.0.1 port 10002 type tcp\r\n*** end of message\r\n" + b"YA" + i32(0) + b"RP"
# decoder 3: text
for i, t in enumerate(['1 -2 5000000000 2.5 word "two words" [set] {1 2 255} (nested (deep)) ()',
                       '[is] [axes] 5 [tsta] 0 1797090422.88787293434 [ok]',
                       '0 "Added connection from /a to tcp://r\\r\\n"', '((1848 4 2 6) (0.06 -0.029 0.009) (47) 9.3)']):
    seeds["text_%d" % i] = b"\x03" + t.encode()
# decoder 4: number vectors
seeds["numbers_vector"] = b"\x04" + vec
seeds["numbers_mixed"] = b"\x04" + bottle([(1, i32(3)), (10, doubles([0.5]))])
# decoder 5: dumper logs (info, \x01, data)
seeds["dumper"] = b"\x05" + b"Type: Bottle;\n[1.5] /skin_events:o [connected]\n\x01" + \
    b"1 2.000000 \n2 2.020000 ((7 4 2 6) (0.1 0.2 0.3) (3 4) 12.5)\n"

os.makedirs(OUT, exist_ok=True)
for name, data in seeds.items():
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)
print("wrote %d seeds to %s" % (len(seeds), OUT))
