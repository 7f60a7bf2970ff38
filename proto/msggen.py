#!/usr/bin/env python3
"""msggen: message code from the schema (lcmtypes/*.lcm) and the radio table.

Python 3 standard library only. `make` runs it into build/proto/:

  msg_<type>.h      every type: its LCM fingerprint (MSG_<TYPE>_HASH, the
                    first 8 bytes on the wire), its constants (the kind
                    enums: MSG_<TYPE>_<CONST>), the limits its fields carry
                    (MSG_<TYPE>_<FIELD>_MIN/_MAX), its field checks (one
                    code per check, MSG_BAD_<TYPE>_<FIELD>, named by
                    msg_<type>_why()), and for a fixed-size type a struct
                    msg_<type>_t and heap-free encode / decode (proto/msg.h's
                    pack and unpack with the type's field descriptor)
  msg_<type>_lcm.h  host side: the same checks on lcm-gen's ftb_<type>_t,
                    and for a type with variable arrays msg_<type>_fits():
                    every count held to the bytes left and to its limit
                    before lcm-gen's decoder allocates anything, and
                    msg_<type>_decode_lcm(), the one checked decoder
  msg_radio.h       the radio table's rows (proto/radio_table.h): per row
                    RADIO_LEN_<NAME> (encoded length), RADIO_HASH_HI/LO_<NAME>
  the doc           the text of docs/channels.md (the channel and message table)

Annotations, in a field's comment in the .lcm, in brackets:
  [range LO..HI]        an integer field (each element of an array) in LO..HI
  [finite]              a float that is neither NaN nor infinite
  [finite if FLAG]      ... when the int8 field FLAG is non-zero
  [one of PREFIX*]      one of the type's constants named PREFIX... ([one of *]: any)
  [max N]               a count field (the size of variable arrays): 0..N
and in the comment lines before the struct:
  @channel NAME         the channel the type travels on (Rnn: a robot's id)
  @from PATH[, PATH]    the source files that publish it
  @to PATH[, PATH]      the source files that read it

  msggen.py --out DIR LCM_FILES... --radio-table proto/radio_table.h
  msggen.py --check-doc docs/channels.md ...   (same inputs): exit 1 if the
            committed doc differs from the generated one or a path it
            lists does not exist
"""
import argparse
import os
import re
import sys

PRIM = {  # lcm type -> (C type, wire size)
    'int8_t': ('int8_t', 1), 'int16_t': ('int16_t', 2), 'int32_t': ('int32_t', 4),
    'int64_t': ('int64_t', 8), 'float': ('float', 4), 'double': ('double', 8),
    'byte': ('uint8_t', 1), 'boolean': ('int8_t', 1),
}
INT_TYPES = ('int8_t', 'int16_t', 'int32_t', 'int64_t', 'byte', 'boolean')
ANNOT = re.compile(r'\[(range|finite|one of|max)\b([^\]]*)\]')


class SchemaError(Exception):
    pass


def mask64(v):
    return v & 0xFFFFFFFFFFFFFFFF


def hash_update(v, c):
    # lcm-gen: v = ((v<<8) ^ (v>>55)) + c on a signed int64 (the right
    # shift is arithmetic), c a (signed) char
    if c > 127:
        c -= 256
    sv = v - (1 << 64) if v >> 63 else v
    return mask64(((v << 8) ^ mask64(sv >> 55)) + c)


def hash_string(v, s):
    v = hash_update(v, len(s))
    for ch in s.encode():
        v = hash_update(v, ch)
    return v


class Field:
    def __init__(self, type_, name, dims, comment, where):
        self.type, self.name, self.dims, self.comment, self.where = type_, name, dims, comment, where
        self.checks = []   # (kind, args)
        for m in ANNOT.finditer(comment):
            self.checks.append((m.group(1), m.group(2).strip()))

    @property
    def prim(self):
        return self.type in PRIM

    def count(self):
        """elements of a fixed array, 1 for a scalar, None if variable"""
        n = 1
        for d in self.dims:
            if not d.isdigit():
                return None
            n *= int(d)
        return n


class Struct:
    def __init__(self, name, path):
        self.name, self.path = name, path
        self.fields, self.consts = [], []
        self.channels, self.senders, self.readers = [], [], []
        self.doc = ''

    @property
    def short(self):
        return self.name[:-2] if self.name.endswith('_t') else self.name

    @property
    def up(self):
        return self.short.upper()

    def hash_base(self):
        v = 0x12345678
        for f in self.fields:
            v = hash_string(v, f.name)
            if f.prim:
                v = hash_string(v, f.type)
            v = hash_update(v, len(f.dims))
            for d in f.dims:
                v = hash_update(v, 0 if d.isdigit() else 1)
                v = hash_string(v, d)
        return v


def parse_lcm(path):
    text = open(path, encoding='utf-8').read()
    lines = text.split('\n')
    s, header, follows_field = None, [], False
    for no, raw in enumerate(lines, 1):
        code, _, comment = raw.partition('//')
        code = code.strip()
        where = '%s:%d' % (path, no)
        if s is None:
            if code.startswith('package'):
                continue
            m = re.match(r'struct\s+(\w+)', code)
            if m:
                s = Struct(m.group(1), path)
                for h in header:
                    a = re.match(r'@(channel|from|to)\s+(.*)', h)
                    if a:
                        vals = [x.strip() for x in a.group(2).split(',') if x.strip()]
                        {'channel': s.channels, 'from': s.senders, 'to': s.readers}[a.group(1)].extend(vals)
                    else:
                        s.doc += h + ' '
                continue
            if comment.strip():
                header.append(comment.strip())
            continue
        if code in ('{', '}', ''):
            if not code and comment.strip() and s.fields and follows_field:
                # a comment line continuing the field's comment above
                f = s.fields[-1]
                f.comment += ' ' + comment.strip()
                f.checks += [(m.group(1), m.group(2).strip()) for m in ANNOT.finditer(comment)]
            else:
                follows_field = False
            continue
        m = re.match(r'const\s+(\w+)\s+(\w+)\s*=\s*(-?\w+)\s*;$', code)
        if m:
            s.consts.append((m.group(1), m.group(2), int(m.group(3), 0)))
            follows_field = False
            continue
        m = re.match(r'(\w+)\s+(\w+)\s*((?:\[\s*\w+\s*\]\s*)*);$', code)
        if not m:
            raise SchemaError('%s: cannot read this line: %s' % (where, code))
        dims = re.findall(r'\[\s*(\w+)\s*\]', m.group(3))
        s.fields.append(Field(m.group(1), m.group(2), dims, comment.strip(), where))
        follows_field = True
    if s is None:
        raise SchemaError('%s: no struct' % path)
    return s


class Schema:
    def __init__(self, paths):
        self.types = {}
        for p in paths:
            s = parse_lcm(p)
            self.types[s.name] = s
        for s in self.types.values():
            for f in s.fields:
                if not f.prim and f.type not in self.types:
                    raise SchemaError('%s: %s: unknown type %s' % (f.where, f.name, f.type))
                if f.type in ('string',):
                    raise SchemaError('%s: strings are not supported' % f.where)
                for kind, args in f.checks:
                    self.check_annotation(s, f, kind, args)

    def check_annotation(self, s, f, kind, args):
        if kind == 'range':
            if not re.match(r'^-?\d+\s*\.\.\s*-?\d+$', args) or f.type not in INT_TYPES:
                raise SchemaError('%s: %s: [range LO..HI] on an integer field' % (f.where, f.name))
        elif kind == 'finite':
            if f.type not in ('float', 'double'):
                raise SchemaError('%s: %s: [finite] on a float' % (f.where, f.name))
            if args and not re.match(r'^if\s+\w+$', args):
                raise SchemaError('%s: %s: [finite] or [finite if FIELD]' % (f.where, f.name))
        elif kind == 'one of':
            if not self.one_of(s, args):
                raise SchemaError('%s: %s: [one of %s]: no such constants' % (f.where, f.name, args))
        elif kind == 'max':
            if not args.isdigit():
                raise SchemaError('%s: %s: [max N]' % (f.where, f.name))

    @staticmethod
    def one_of(s, args):
        prefix = args.rstrip('*').strip()
        return sorted(v for _, n, v in s.consts if n.startswith(prefix))

    def fixed(self, s):
        for f in s.fields:
            if f.count() is None:
                return False
            if not f.prim and not self.fixed(self.types[f.type]):
                return False
        return True

    def wire_size(self, s):
        """encoded size of the fields (no hash) of a fixed type"""
        n = 0
        for f in s.fields:
            n += f.count() * (PRIM[f.type][1] if f.prim else self.wire_size(self.types[f.type]))
        return n

    def hash(self, s, parents=()):
        if s.name in parents:
            return 0
        v = s.hash_base()
        for f in s.fields:
            if not f.prim:
                v = mask64(v + self.hash(self.types[f.type], parents + (s.name,)))
        return mask64((v << 1) + ((v >> 63) & 1))

    def flat(self, s):
        """(size, count) runs of a fixed type's primitives in wire order"""
        out = []
        for f in s.fields:
            if f.prim:
                out.append((PRIM[f.type][1], f.count()))
            else:
                for _ in range(f.count()):
                    out.extend(self.flat(self.types[f.type]))
        return out


def desc_bytes(runs):
    """the field descriptor proto/msg.h reads: one byte per run of equal
    sizes, bits 0-1 log2(size), bits 2-7 count - 1 (1..64)"""
    merged = []
    for size, n in runs:
        if merged and merged[-1][0] == size:
            merged[-1][1] += n
        else:
            merged.append([size, n])
    out = []
    for size, n in merged:
        code = {1: 0, 2: 1, 4: 2, 8: 3}[size]
        while n > 0:
            k = min(n, 64)
            out.append(code | ((k - 1) << 2))
            n -= k
    return out


def layout(schema, s, maxalign):
    """(offset, size) of each field and the struct size, C's rules with
    alignment min(size, maxalign)"""
    def walk(t):
        off, align, fields = 0, 1, []
        for f in t.fields:
            if f.prim:
                size = PRIM[f.type][1]
                a = min(size, maxalign)
                esize = size
            else:
                esize, a, _ = walk(schema.types[f.type])
            off = (off + a - 1) // a * a
            fields.append((f.name, off))
            off += esize * f.count()
            align = max(align, a)
        off = (off + align - 1) // align * align
        return off, align, fields
    return walk(s)


def prim_offsets_c(schema, s, maxalign):
    """offset of every primitive element in C's layout"""
    out = []

    def walk(t, base):
        off = 0
        for f in t.fields:
            if f.prim:
                size = PRIM[f.type][1]
                a = min(size, maxalign)
                off = (off + a - 1) // a * a
                for i in range(f.count()):
                    out.append(base + off + i * size)
                off += size * f.count()
            else:
                sub = schema.types[f.type]
                esize, a, _ = layout(schema, sub, maxalign)
                off = (off + a - 1) // a * a
                for i in range(f.count()):
                    walk(sub, base + off + i * esize)
                off += esize * f.count()
    walk(s, 0)
    return out


def prim_offsets_walk(schema, s, maxalign):
    """offset of every primitive element as proto_unpack() places it"""
    out, off = [], 0
    for size, n in schema.flat(s):
        a = min(size, maxalign)
        off = (off + a - 1) // a * a
        for i in range(n):
            out.append(off)
            off += size
    return out


def checks_of(schema, s):
    """[(code name, field, kind, args)] of one type, in field order"""
    out = []
    for f in s.fields:
        for kind, args in f.checks:
            out.append(('MSG_BAD_%s_%s' % (s.up, f.name.upper()), f, kind, args))
    return out


def check_body(schema, s, ptr):
    """C statements returning the first failing check's code, else 0"""
    lines = []
    checks = checks_of(schema, s)
    run = []   # a run of plain [finite] float fields side by side: one loop (small on the AVR)

    def plain_finite(c):
        f = c[1]
        return c[2] == 'finite' and not c[3] and f.type == 'float' and not f.dims and len(f.checks) == 1

    def flush():
        if len(run) > 1:
            lines.append('    for (i = 0; i < %d; i++)   /* %s..%s, side by side */\n'
                         '        if (!proto_finite((&%s->%s)[i]))\n'
                         '            return %s + i;' % (len(run), run[0][1].name, run[-1][1].name, ptr,
                                                        run[0][1].name, run[0][0]))
        elif run:
            lines.append('    if (!proto_finite(%s->%s))\n        return %s;' % (ptr, run[0][1].name, run[0][0]))
        del run[:]
    for c in checks:
        if plain_finite(c) and (not run or s.fields.index(c[1]) == s.fields.index(run[-1][1]) + 1):
            run.append(c)
            continue
        flush()
        if plain_finite(c):
            run.append(c)
            continue
        code, f, kind, args = c
        n = f.count()
        var = f.name if n is None else None
        if f.dims:
            cnt = f.dims[0] if not f.dims[0].isdigit() else f.dims[0]
            cnt = ('%s->%s' % (ptr, cnt)) if not cnt.isdigit() else cnt
            elem = '%s->%s[i]' % (ptr, f.name)
            pre = '    for (i = 0; i < %s; i++)\n    ' % cnt
            ind = '    '
        else:
            elem = '%s->%s' % (ptr, f.name)
            pre = ''
            ind = ''
        if kind == 'range':
            lo, hi = [int(x) for x in args.split('..')]
            cond = '%s < %d || %s > %d' % (elem, lo, elem, hi)
        elif kind == 'finite':
            cond = '!proto_finite(%s)' % elem
            if args:
                cond = '%s->%s && %s' % (ptr, args.split()[1], cond)
        elif kind == 'one of':
            vals = schema.one_of(s, args)
            if vals == list(range(vals[0], vals[-1] + 1)):
                cond = '%s < %d || %s > %d' % (elem, vals[0], elem, vals[-1])
            else:
                cond = ' && '.join('%s != %d' % (elem, v) for v in vals)
        elif kind == 'max':
            cond = '%s < 0 || %s > %s' % (elem, elem, args)
        lines.append('%s    if (%s)\n        %sreturn %s;' % (pre, cond, ind, code))
    flush()
    return lines


def why_text(schema, s, f, kind, args):
    if kind == 'range':
        return '%s out of %s' % (f.name, args.replace(' ', ''))
    if kind == 'finite':
        return '%s not finite%s' % (f.name, (' (with %s)' % args.split()[1]) if args else '')
    if kind == 'one of':
        vals = schema.one_of(s, args)
        return '%s not one of %s' % (f.name, ' '.join(str(v) for v in vals))
    return '%s over %s' % (f.name, args)


def emit_type(schema, s, code_base):
    """msg_<type>.h; its check codes are code_base, code_base + 1, ..."""
    up, short = s.up, s.short
    h = ['/* generated by proto/msggen.py from %s: do not edit */' % s.path,
         '#ifndef MSG_%s_H' % up, '#define MSG_%s_H' % up, '',
         '#include <stdint.h>', '', '#include "msg.h"', '']
    fp = schema.hash(s)
    h += ['/* LCM fingerprint: the first 8 bytes of an encoded %s, big-endian */' % s.name,
          '#define MSG_%s_HASH 0x%016xULL' % (up, fp),
          '#define MSG_%s_HASH_HI 0x%08xUL' % (up, fp >> 32),
          '#define MSG_%s_HASH_LO 0x%08xUL' % (up, fp & 0xFFFFFFFF)]
    for t, n, v in s.consts:
        h.append('#define MSG_%s_%s %d' % (up, n, v))
    for f in s.fields:
        for kind, args in f.checks:
            if kind == 'range':
                lo, hi = args.split('..')
                h += ['#define MSG_%s_%s_MIN %s' % (up, f.name.upper(), lo.strip()),
                      '#define MSG_%s_%s_MAX %s' % (up, f.name.upper(), hi.strip())]
            elif kind == 'max':
                h.append('#define MSG_%s_%s_MAX %s' % (up, f.name.upper(), args))
            elif kind == 'one of':
                vals = schema.one_of(s, args)
                h += ['#define MSG_%s_%s_MIN %d' % (up, f.name.upper(), vals[0]),
                      '#define MSG_%s_%s_MAX %d' % (up, f.name.upper(), vals[-1])]
    checks = checks_of(schema, s)
    if checks:
        h += ['', '/* check codes: what msg_%s_check() returns for a bad field */' % short, 'enum {']
        for i, (code, f, kind, args) in enumerate(checks):
            h.append('    %s = %d,   /* %s */' % (code, code_base + i, why_text(schema, s, f, kind, args)))
        h += ['};']
    h += ['', '/* Why check code c (one of this type\'s) failed, or 0. */',
          'static inline const char *msg_%s_why(int c)' % short, '{', '    switch (c) {']
    for code, f, kind, args in checks:
        h.append('    case %s: return "%s: %s";' % (code, s.name, why_text(schema, s, f, kind, args)))
    h += ['    default: return 0;', '    }', '}']

    if schema.fixed(s):
        size = schema.wire_size(s) + 8
        desc = desc_bytes(schema.flat(s))
        l1 = layout(schema, s, 1)
        l8 = layout(schema, s, 8)
        h += ['', '/* encoded length [bytes], the hash included */',
              '#define MSG_%s_SIZE %du' % (up, size)]
        off = 8
        for f in s.fields:
            h.append('#define MSG_%s_AT_%s %du   /* wire offset of %s */' % (up, f.name.upper(), off, f.name))
            off += f.count() * (PRIM[f.type][1] if f.prim else schema.wire_size(schema.types[f.type]))
        for ma in (1, 4, 8):
            if prim_offsets_c(schema, s, ma) != prim_offsets_walk(schema, s, ma):
                raise SchemaError('%s: %s: a nested type whose C layout proto_unpack() cannot follow '
                                  '(put its widest field first)' % (s.path, s.name))
        h += ['', 'typedef struct {']
        for f in s.fields:
            ctype = PRIM[f.type][0] if f.prim else 'msg_%s_t' % schema.types[f.type].short
            dims = ''.join('[%s]' % d for d in f.dims)
            h.append('    %s %s%s;' % (ctype, f.name, dims))
        h += ['} msg_%s_t;' % short, '']
        h += ['/* the struct is the wire layout C gives it (proto/msg.h: PROTO_MAX_ALIGN) */',
              'typedef char msg_%s_layout_ok[sizeof(msg_%s_t) == (PROTO_MAX_ALIGN == 1 ? %d : %d) ? 1 : -1];'
              % (short, short, l1[0], l8[0]),
              'typedef char msg_%s_fields_ok[%s ? 1 : -1];' % (short, ' &&\n    '.join(
                  'offsetof(msg_%s_t, %s) == (PROTO_MAX_ALIGN == 1 ? %d : %d)' % (short, n1, o1, o8)
                  for (n1, o1), (_, o8) in zip(l1[2], l8[2])))]
        h += ['', '#define MSG_%s_NDESC %du' % (up, len(desc)),
              'static const uint8_t msg_%s_desc[MSG_%s_NDESC] PROTO_ROM = { %s };'
              % (short, up, ', '.join('0x%02x' % b for b in desc)), '']
        h += ['/* The fields of a message whose length and hash were checked; in',
              ' * place where the struct is the wire layout (PROTO_IN_PLACE: buf then',
              ' * holds the struct after its hash), else into *m. Returns the struct. */',
              'static inline msg_%s_t *msg_%s_unpack(msg_%s_t *m, uint8_t *buf)' % (short, short, short),
              '{',
              '#if PROTO_IN_PLACE',
              '    m = (msg_%s_t *)(void *)(buf + 8);' % short,
              '#endif',
              '    proto_unpack(m, buf + 8, msg_%s_desc, MSG_%s_NDESC, MSG_%s_SIZE - 8u);' % (short, up, up),
              '    return m;',
              '}', '',
              '/* Where to fill a message to send from buf (in place or *m). */',
              'static inline msg_%s_t *msg_%s_out(msg_%s_t *m, uint8_t *buf)' % (short, short, short),
              '{',
              '#if PROTO_IN_PLACE',
              '    (void)m;',
              '    return (msg_%s_t *)(void *)(buf + 8);' % short,
              '#else',
              '    (void)buf;',
              '    return m;',
              '#endif',
              '}', '',
              '/* Encode *m into buf (MSG_%s_SIZE bytes; m may be msg_%s_out(buf)). */' % (up, short),
              'static inline uint16_t msg_%s_pack(uint8_t *buf, const msg_%s_t *m)' % (short, short),
              '{',
              '    proto_put_be(proto_put_be(buf, MSG_%s_HASH_HI, 4), MSG_%s_HASH_LO, 4);' % (up, up),
              '    proto_pack(buf + 8, m, msg_%s_desc, MSG_%s_NDESC, MSG_%s_SIZE - 8u);' % (short, up, up),
              '    return MSG_%s_SIZE;' % up,
              '}', '']
        body = check_body(schema, s, 'm')
        loops = any('for (i' in b for b in body)
        h += ['/* 0, or the code of the first field check *m fails. */',
              'static inline int msg_%s_check(const msg_%s_t *m)' % (short, short), '{']
        if loops:
            h.append('    int i;')
        h += body if body else ['    (void)m;']
        h += ['    return 0;', '}', '',
              '/* Decode and check len bytes (trailing bytes after the message are',
              ' * allowed: an envelope\'s); 0, PROTO_BAD_LENGTH, PROTO_BAD_HASH or a',
              ' * check code. *m is filled from a copy, buf is left as it is. */',
              'static inline int msg_%s_decode(msg_%s_t *m, const uint8_t *buf, int len)' % (short, short),
              '{',
              '    if (len < (int)MSG_%s_SIZE)' % up,
              '        return PROTO_BAD_LENGTH;',
              '    if (!proto_hash_is(buf, MSG_%s_HASH_HI, MSG_%s_HASH_LO))' % (up, up),
              '        return PROTO_BAD_HASH;',
              '    proto_unpack(m, buf + 8, msg_%s_desc, MSG_%s_NDESC, MSG_%s_SIZE - 8u);' % (short, up, up),
              '    return msg_%s_check(m);' % short,
              '}', '']
    h += ['#endif', '']
    return '\n'.join(h)


def emit_lcm_side(schema, s):
    """msg_<type>_lcm.h: checks on lcm-gen's struct, and the count walk"""
    up, short = s.up, s.short
    h = ['/* generated by proto/msggen.py from %s: do not edit (host only) */' % s.path,
         '#ifndef MSG_%s_LCM_H' % up, '#define MSG_%s_LCM_H' % up, '',
         '#include "ftb_%s.h"' % s.name, '#include "msg_%s.h"' % short]
    for f in s.fields:
        if not f.prim:
            h.append('#include "msg_%s_lcm.h"' % schema.types[f.type].short)
    body = check_body(schema, s, 'm')
    loops = any('for (i' in b for b in body)
    h += ['', '/* The field checks of %s on lcm-gen\'s decoded struct (nested' % s.name,
          ' * types are checked by their own msg_<type>_check_lcm()). */',
          'static inline int msg_%s_check_lcm(const ftb_%s *m)' % (short, s.name), '{']
    if loops:
        h.append('    int i;')
    h += body if body else ['    (void)m;']
    h += ['    return 0;', '}', '']
    # the walk: bytes of the fields from pos; -1 if a count is negative,
    # over its limit, or more than the bytes left
    h += ['/* Walk the encoded fields of a %s from pos (after any hash): the new' % s.name,
          ' * position, or -1 if a count is negative, over its [max] or beyond the',
          ' * size bytes. */',
          'static inline long msg_%s_walk(const uint8_t *d, long pos, long size)' % short, '{']
    if schema.fixed(s):
        n = schema.wire_size(s)
        h += ['    (void)d;', '    return pos + %d > size ? -1 : pos + %d;' % (n, n), '}', '']
        counts = None
    else:
        counts = [f.name for f in s.fields if any(f.name in g.dims for g in s.fields)]
    fields = [] if counts is None else s.fields
    if counts:
        h.append('    long %s;' % ', '.join('n_%s' % c for c in counts))
    if any(not f.prim and not schema.fixed(schema.types[f.type]) for f in fields):
        h.append('    long i;')
    for f in fields:
        fixed_elem = f.prim or schema.fixed(schema.types[f.type])
        esize = PRIM[f.type][1] if f.prim else (schema.wire_size(schema.types[f.type]) if fixed_elem else None)
        cnt = ' * '.join(('n_%s' % d) if not d.isdigit() else d for d in f.dims) or '1'
        if esize is not None:
            h += ['    if (pos + %d * (%s) > size)' % (esize, cnt), '        return -1;']
            if f.name in counts:
                mx = [a for k, a in f.checks if k == 'max']
                h.append('    n_%s = %s;' % (f.name, 'proto_get_be_signed(d + pos, %d)' % esize))
                h += ['    if (n_%s < 0%s)' % (f.name, (' || n_%s > %s' % (f.name, mx[0])) if mx else ''),
                      '        return -1;']
            h.append('    pos += %d * (%s);' % (esize, cnt))
        else:
            sub = schema.types[f.type].short
            h += ['    for (i = 0; i < %s; i++)' % cnt,
                  '        if ((pos = msg_%s_walk(d, pos, size)) < 0)' % sub,
                  '            return -1;']
    if counts is not None:
        h += ['    return pos;', '}', '']
    h += ['/* 1 if the size bytes at d are a %s whose counts fit: what must hold' % s.name,
          ' * before ftb_%s_decode() runs (lcm-gen 1.3 allocates each array before' % s.name,
          ' * it checks its bytes and leaks on a later failure). */',
          'static inline int msg_%s_fits(const uint8_t *d, long size)' % short, '{',
          '    return size >= 8 && proto_hash_is(d, MSG_%s_HASH_HI, MSG_%s_HASH_LO) &&' % (up, up),
          '           msg_%s_walk(d, 8, size) >= 0;' % short, '}', '']
    if not schema.fixed(s):
        h += ['/* The one checked decoder of a %s for every host: the counts first' % s.name,
              ' * (msg_%s_fits), then lcm-gen\'s decoder; 0, or -1 with nothing' % short,
              ' * allocated. Trailing bytes after the message are allowed. Free a',
              ' * decoded one with ftb_%s_decode_cleanup(). */' % s.name,
              'static inline int msg_%s_decode_lcm(ftb_%s *m, const void *data, int len)' % (short, s.name), '{',
              '    if (len < 0 || !msg_%s_fits((const uint8_t *)data, len))' % short,
              '        return -1;',
              '    return ftb_%s_decode(data, 0, len, m) < 0 ? -1 : 0;' % s.name, '}', '']
    h += ['#endif', '']
    return '\n'.join(h)


RADIO_ROW = re.compile(r'X\(\s*(\w+)\s*,\s*"([^"]*)"\s*,\s*(\w+)\s*,\s*(\w+)\s*,[^)]*\)')
DIR_TEXT = {'RADIO_FROM_CC': ('command center', 'one robot'), 'RADIO_TO_CC': ('a robot', 'command center'),
            'RADIO_PEER': ('a robot', 'its peers in range'), 'RADIO_FROM_CC_ALL': ('command center', 'every robot')}


def parse_radio_table(path):
    rows = []
    text = open(path, encoding='utf-8').read()
    for m in RADIO_ROW.finditer(text):
        if m.group(1) == 'NAME':
            continue
        rows.append({'name': m.group(1), 'prefix': m.group(2), 'type': m.group(3), 'dir': m.group(4)})
    if not rows:
        raise SchemaError('%s: no radio table rows X(NAME, "PREFIX", type, DIR, per_step, handler)' % path)
    return rows


def emit_radio(schema, rows, path):
    h = ['/* generated by proto/msggen.py from %s and lcmtypes/: do not edit */' % path,
         '#ifndef MSG_RADIO_H', '#define MSG_RADIO_H', '']
    for r in rows:
        s = schema.types.get(r['type'])
        if s is None:
            raise SchemaError('%s: row %s: no lcmtypes/%s.lcm' % (path, r['name'], r['type']))
        if not schema.fixed(s):
            raise SchemaError('%s: row %s: %s is not fixed-size' % (path, r['name'], r['type']))
        if not s.fields or (s.fields[0].name, s.fields[0].type) != ('utime', 'int64_t'):
            raise SchemaError('%s: row %s: %s does not start with int64_t utime (proto_get_utime)'
                              % (path, r['name'], s.path))
        h += ['#include "msg_%s.h"' % s.short]
    h.append('')
    for r in rows:
        s = schema.types[r['type']]
        h += ['#define RADIO_LEN_%s MSG_%s_SIZE' % (r['name'], s.up),
              '#define RADIO_HASH_HI_%s MSG_%s_HASH_HI' % (r['name'], s.up),
              '#define RADIO_HASH_LO_%s MSG_%s_HASH_LO' % (r['name'], s.up)]
    h += ['', '#endif', '']
    return '\n'.join(h)


def emit_doc(schema, rows, table_path):
    out = ['# Channels and messages', '',
           '<!-- generated by proto/msggen.py from lcmtypes/*.lcm and %s;' % table_path,
           '     `make channels-doc` rewrites it, `make test` fails when it is stale -->', '',
           'Every LCM channel of a run, the type it carries (lcmtypes/), who sends',
           'and who reads it. `nn` is a robot id (`R07`, `R123`: channel_robot() of',
           '`common/channel.h`). The checks are the field annotations of the .lcm',
           '(below), generated once into build/proto/msg_<type>.h and run by every',
           'side that takes the message.',
           'Rows of the radio table (%s) are what a robot says or hears over its' % table_path,
           'radio: byte for byte the same on the bus, on an AVR\'s serial frames and on',
           'the ESP8266\'s UDP.', '',
           '| channel | type | bytes | sent by | read by | checks |', '|---|---|---|---|---|---|']
    radio_types = {r['type']: r for r in rows}
    for s in sorted(schema.types.values(), key=lambda t: t.name):
        size = '%d' % (schema.wire_size(s) + 8) if schema.fixed(s) else 'varies'
        checks = '; '.join(why_text(schema, s, f, k, a) for _, f, k, a in checks_of(schema, s)) or '-'
        chans = ['`%s`' % c for c in s.channels] or ['(inside %s)' % ', '.join(
            sorted(t.name for t in schema.types.values() if any(f.type == s.name for f in t.fields)))]
        for ch in chans:
            out.append('| %s | [%s](../%s) | %s | %s | %s | %s |' % (
                ch, s.name, s.path, size, ', '.join('`%s`' % p for p in s.senders) or '-',
                ', '.join('`%s`' % p for p in s.readers) or '-', checks))
    out += ['', '## The radio table', '',
            '| row | channel | type | direction |', '|---|---|---|---|']
    for r in rows:
        frm, to = DIR_TEXT.get(r['dir'], (r['dir'], ''))
        ch = r['prefix'] + ('' if r['dir'] == 'RADIO_FROM_CC_ALL' else 'Rnn')
        out.append('| %s | `%s` | %s | %s to %s |' % (r['name'], ch, r['type'], frm, to))
    out += ['', RECIPE.strip(), '']
    return '\n'.join(out)


RECIPE = """
## Adding a radio message or a kind

A message a robot sends or takes:

1. `lcmtypes/<type>.lcm`: its fields, fixed size (no strings, no variable
   arrays), each field's checks as annotations in its comment
   (`[range LO..HI]`, `[finite]`, `[finite if FLAG]`, `[one of PREFIX*]`,
   `[max N]` for a count), and the `@channel`, `@from`, `@to` comment lines
   before `struct` that this page lists.
2. One row in `proto/radio_table.h`:
   `X(NAME, "PREFIX_", <type>, <direction>, MSG_<TYPE>_SIZE, <per step>, <handler>)`.
3. Its handler in `firmware/shell/robot_loop.c`: `msg_<type>_unpack()`,
   `msg_<type>_check()`, then what the robot does with it (or, for a message
   the robot sends, `msg_<type>_out()` / `_pack()`), and the sender's code.
4. `make channels-doc` rewrites this page (`make unit` fails while it is stale).

The rest follows from the table and the .lcm: the HAL channel and the AVR
frame's channel byte (`firmware/hal/hal.h`), the host HAL's subscription,
length, fingerprint and checks (`host/robot/hal_host.c`), the channels of the
bridge (`host/bridge/`) and of avrsim (`sim/avrsim/`), the fuzz target's
channels (`tests/fuzz/fuzz_radio.c`), and the length and fingerprint
constants (`build/proto/msg_radio.h`).

Counted on a scratch message (`ping_t`: utime and a seq `[range 0..100]`,
taken from the command center on `PING_Rnn`, its handler refusing a bad
seq): 3 files written by hand (the .lcm, one table row, a 9-line handler),
plus this page regenerated. The host robot, the bridge, avrsim, the
command center, the arena, test_robot_loop and test_hal_host built and
passed unchanged, and so did the ATmega16 image (generic: 14140 -> 14230 B).

A new kind of a message (`radio_msg_t.KIND_*`): one `const` line in its
.lcm, and the code that acts on it. The `[one of KIND_*]` check of every
side (the robot's shell, the host HAL, the arena's radio medium) follows.
"""


def doc_paths(doc):
    """the repository paths a doc lists (in backquotes or links)"""
    paths = set(re.findall(r'\]\(\.\./([^)]+)\)', doc))
    for p in re.findall(r'`([\w./-]+/[\w./-]+)`', doc):
        if not p.startswith('build/'):   # generated, not in the repository
            paths.add(p)
    return sorted(paths)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0],
                                 epilog='See the module docstring (proto/msggen.py) for the annotations.')
    ap.add_argument('lcm', nargs='+', help='lcmtypes/*.lcm')
    ap.add_argument('--radio-table', required=True, help='the radio table header (proto/radio_table.h)')
    ap.add_argument('--out', help='directory for the generated files (build/proto)')
    ap.add_argument('--check-doc', metavar='MD', help='compare this committed doc with the generated one')
    ap.add_argument('--root', default='.', help='repository root the doc\'s paths are relative to')
    a = ap.parse_args(argv)
    try:
        schema = Schema(a.lcm)
        rows = parse_radio_table(a.radio_table)
        doc = emit_doc(schema, rows, a.radio_table)
        if a.check_doc:
            bad = 0
            try:
                have = open(a.check_doc, encoding='utf-8').read()
            except OSError as e:
                print('msggen: %s: %s' % (a.check_doc, e.strerror), file=sys.stderr)
                return 1
            if have != doc:
                print('msggen: %s is stale: it differs from what lcmtypes/ and %s give '
                      '(make channels-doc rewrites it)' % (a.check_doc, a.radio_table), file=sys.stderr)
                bad = 1
            for p in doc_paths(doc):
                if not os.path.exists(os.path.join(a.root, p)):
                    print('msggen: %s lists %s, which does not exist' % (a.check_doc, p), file=sys.stderr)
                    bad = 1
            if not bad:
                print('msggen: %s is current (%d types, %d radio rows, %d paths exist)'
                      % (a.check_doc, len(schema.types), len(rows), len(doc_paths(doc))))
            return bad
        if not a.out:
            ap.error('--out or --check-doc')
        os.makedirs(a.out, exist_ok=True)
        files = {}
        code = 1
        for s in sorted(schema.types.values(), key=lambda t: t.name):
            # check codes unique over all types (100 per type), so a code
            # alone names its check (proto/frame_check.c)
            text = emit_type(schema, s, code)
            code += 100
            files['msg_%s.h' % s.short] = text
            files['msg_%s_lcm.h' % s.short] = emit_lcm_side(schema, s)
        files['msg_radio.h'] = emit_radio(schema, rows, a.radio_table)
        files[os.path.basename('docs/channels.md')] = doc   # build/proto/, for make channels-doc
        for name, text in files.items():
            p = os.path.join(a.out, name)
            old = open(p, encoding='utf-8').read() if os.path.exists(p) else None
            if old != text:   # unchanged files keep their time: no needless rebuilds
                with open(p + '.tmp', 'w', encoding='utf-8') as fh:
                    fh.write(text)
                os.replace(p + '.tmp', p)
        return 0
    except SchemaError as e:
        print('msggen: %s' % e, file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
