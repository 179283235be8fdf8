#!/usr/bin/env python3
# Writes the hand-built Level-5 seeds of tests/fuzz/corpus/mat_file (seed_{stored,compressed}_{le,be}.mat):
# struct, sparse, UTF-8 and UTF-16 char, nested cell, int16 and logical variables in both byte orders,
# stored and zlib-compressed, so that the fuzzer starts from every branch of the MAT structure check.
# Usage: make_mat_seeds.py OUTPUT_DIR
import struct, zlib, sys
def W(le):
    e = '<' if le else '>'
    u32 = lambda v: struct.pack(e+'I', v)
    i32 = lambda v: struct.pack(e+'i', v)
    def el(t, data):
        return u32(t) + u32(len(data)) + data + b'\0' * ((8 - len(data) % 8) % 8)
    def small(t, data):
        return struct.pack(e+'I', (len(data) << 16) | t) + data + b'\0' * (4 - len(data))
    def mat(cls, dims, name, body, flags=0):
        return el(14, el(6, u32(cls | flags) + u32(0)) + el(5, b''.join(i32(d) for d in dims)) + (small(1, name) if 0 < len(name) <= 4 else el(1, name)) + body)
    def dbl(vals): return el(9, b''.join(struct.pack(e+'d', v) for v in vals))
    def hdr(): return (b'MATLAB 5.0 MAT-file, handforge fuzz seed').ljust(116, b' ') + b'\0' * 8 + ((b'\x00\x01IM') if le else (b'\x01\x00MI'))
    return u32, el, small, mat, dbl, hdr
out = {}
for le in (True, False):
    u32, el, small, mat, dbl, hdr = W(le)
    tag = 'le' if le else 'be'
    # struct 1x2 with fields 'a','bb'
    fl = small(5, u32(8))
    names = b'a'.ljust(8, b'\0') + b'bb'.ljust(8, b'\0')
    fields = b''.join(mat(6, [1, 1], b'', dbl([float(k)])) for k in range(4))
    st = mat(2, [1, 2], b's', fl + el(1, names) + fields)
    # sparse 3x3 with 2 nonzeros
    sp = mat(5, [3, 3], b'sp', el(5, u32(0) + u32(2)) + el(5, u32(0) + u32(1) + u32(1) + u32(2)) + dbl([4.0, 5.0]))
    # char 1x5 UTF-8 and uint16
    ch8 = mat(4, [1, 5], b'c8', el(16, b'hello'))
    ch16 = mat(4, [1, 3], b'c16', el(4, b''.join(struct.pack((('<' if le else '>')+'H'), ord(c)) for c in 'abc')))
    # nested cell {{1, 'x'}, []}
    inner = mat(1, [1, 2], b'', mat(6, [1, 1], b'', dbl([1.0])) + mat(4, [1, 1], b'', el(4, struct.pack((('<' if le else '>')+'H'), 120))))
    cell = mat(1, [1, 2], b'nest', inner + el(14, b''))
    # int16 matrix and logical
    i16 = mat(10, [2, 2], b'i16', el(3, b''.join(struct.pack((('<' if le else '>')+'h'), v) for v in (1, -2, 3, -4))))
    lg = mat(9, [1, 3], b'lg', el(2, b'\x01\x00\x01'), flags=0x0200)
    body = st + sp + ch8 + ch16 + cell + i16 + lg
    out['seed_stored_' + tag + '.mat'] = hdr() + body
    # the same variables compressed, one stream each
    z = b''
    for v in (st, sp, ch8, ch16, cell, i16, lg):
        c = zlib.compress(v)
        z += u32(15) + u32(len(c)) + c
    out['seed_compressed_' + tag + '.mat'] = hdr() + z
for k, v in out.items():
    open(sys.argv[1] + '/' + k, 'wb').write(v)
    print(k, len(v))
